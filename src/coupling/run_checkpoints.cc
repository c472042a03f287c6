#include "src/coupling/run_checkpoints.h"

#include "src/base/binary_io.h"
#include "src/base/errors.h"
#include "src/coupling/checkpoint.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace graindamp
{
  RunCheckpoints::RunCheckpoints(std::string folder, const long interval_steps)
    : folder_(std::move(folder))
    , interval_steps_(interval_steps)
  {}

  bool
  RunCheckpoints::due(const long step) const
  {
    return interval_steps_ > 0 && step > 0 && step % interval_steps_ == 0 && step != resumed_at_;
  }

  void
  RunCheckpoints::write(const RunStage stage,
                        const long     n,
                        const long     step,
                        RunParts       parts,
                        RunProgress   &progress,
                        RunResult     &result)
  {
    const auto start = std::chrono::steady_clock::now();
    // The CSV files as long as the checkpoint says, and on the disk before it is.
    const long         timeseries_bytes = parts.recorder.flush_timeseries();
    const long         particles_bytes  = parts.snapshots.flush_particles();
    std::ostringstream out(std::ios::binary);
    checkpoint::write_header(out,
                             {checkpoint::checkpoint_format,
                              checkpoint::build_version(),
                              checkpoint::scene_text(*parts.scene.parameters),
                              step,
                              parts.plate_key});
    binary::write_tag(out, "run");
    binary::write<int>(out, static_cast<int>(stage));
    for (const long v :
         {n, parts.settle_steps, parts.run_steps, result.steps, timeseries_bytes, particles_bytes})
      binary::write(out, v);
    // The wall time of the stage so far (only for summary.json's figures).
    binary::write(out, result.settle_wall_time_s);
    binary::write(out, progress.stage_wall_s());
    binary::write(out, result.timings.output_s);
    binary::write(out, progress.start_energy.as_array());
    binary::write(out, result.energy.stored_start_J);
    binary::write(out, result.energy.kinetic_start_J);
    binary::write(out, progress.dem_timings_at_start);
    parts.recorder.save(out, result.record);
    parts.coupler.save_state(out);
    parts.plate.save_state(out);
    if (parts.dem)
      parts.dem->save_state(out);
    binary::write_tag(out, "end");
    const std::string bytes = out.str();
    CheckpointFacts  &facts = result.checkpoints;
    facts.last              = checkpoint::write(folder_, step, bytes);
    facts.last_bytes        = static_cast<double>(bytes.size());
    facts.write_s +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++facts.written;
  }

  RunPosition
  RunCheckpoints::load(const std::string &file,
                       RunParts           parts,
                       RunProgress       &progress,
                       RunResult         &result)
  {
    const checkpoint::Header header = checkpoint::resume_header(file, *parts.scene.parameters);
    if (header.plate_backend != parts.plate_key)
      throw InputError("--resume",
                       file,
                       "a checkpoint of a plate on " + parts.plate_key +
                         ", the backend this run builds; it holds one on " + header.plate_backend);
    std::ifstream in(file, std::ios::binary);
    RunPosition   at;
    try
      {
        checkpoint::read_header(in);
        binary::expect_tag(in, "run");
        const int stage = binary::read<int>(in);
        at.stage =
          stage == static_cast<int>(RunStage::running) ? RunStage::running : RunStage::settling;
        at.step = binary::read<long>(in);
        if (binary::read<long>(in) != parts.settle_steps ||
            binary::read<long>(in) != parts.run_steps)
          throw std::runtime_error("another number of steps");
        result.steps              = binary::read<long>(in);
        at.timeseries_offset      = binary::read<long>(in);
        at.particles_offset       = binary::read<long>(in);
        result.settle_wall_time_s = binary::read<double>(in);
        progress.wall_before_s    = binary::read<double>(in);
        result.timings.output_s   = binary::read<double>(in);
        progress.start_energy     = StoredEnergyParts::from_array(
          binary::read<decltype(progress.start_energy.as_array())>(in));
        result.energy.stored_start_J  = binary::read<double>(in);
        result.energy.kinetic_start_J = binary::read<double>(in);
        progress.dem_timings_at_start = binary::read<DemTimings>(in);
        parts.recorder.load(in, result.record);
        parts.coupler.load_state(in);
        // The stage's damping (and a factorised matrix) first; then the state, which
        // overwrites what entering the phase derives from it.
        parts.plate.enter_phase(at.stage == RunStage::running && parts.settle_steps > 0 ? 1 : 0);
        parts.plate.load_state(in);
        if (parts.dem)
          parts.dem->load_state(in);
        binary::expect_tag(in, "end");
      }
    catch (const std::runtime_error &e)
      {
        throw InputError("--resume",
                         file,
                         std::string("a complete checkpoint; reading it: ") + e.what());
      }
    resumed_at_                          = header.step;
    result.checkpoints.resumed_from_step = header.step;
    return at;
  }
} // namespace graindamp
