// What a run records of its sensors, step by step: the plate's response at each sensor
// and the hammer's force, through the records' anti-alias filters (src/io/decimating_filter.h)
// into the spectra's record (the accelerance's A and F, kept with an excitation only) and
// into timeseries.csv's rows (the force and each sensor's w, v and a; written as they come,
// or kept in the record). Its state (the records and the filters') goes into a checkpoint.
#pragma once

#include "src/coupling/run_result.h"
#include "src/coupling/scene.h"
#include "src/io/decimating_filter.h"
#include "src/plate/plate_model.h"

#include <fstream>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace graindamp
{
  class RunRecorder
  {
  public:
    // The sensors of `scene` on `plate`, recorded every plate step of `plate_step_s`; the
    // spectra only if `with_spectra` (a force acts on the plate).
    RunRecorder(const Scene      &scene,
                const PlateModel &plate,
                double            plate_step_s,
                bool              with_spectra);
    ~RunRecorder();

    // The bytes the records of a run of `scene` will hold.
    static double
    record_bytes(const Scene &scene, double plate_step_s, bool with_spectra);
    // Plate steps per row of timeseries.csv (Output/Sample interval; 1 if it is 0).
    static long
    timeseries_stride(const Scene &scene, double plate_step_s);

    void
    start(long run_steps, RunRecord &record);
    // Opens timeseries.csv at `path` (with its header), or on resuming (offset >= 0) cuts it
    // back to `offset` bytes, refusing a shorter file as not the checkpoint's (`checkpoint`),
    // and appends. An empty path keeps the rows in the record.
    void
    open_timeseries(const std::string &path,
                    long               offset,
                    const std::string &checkpoint,
                    RunRecord         &record);
    // The plate's response now and the force of the step just taken, at `step` of the run.
    void
    record(double force, long step, RunRecord &record);
    // The records' last samples, whose filter windows run past the end (at rest there).
    void
    finish(RunRecord &record);
    // timeseries.csv flushed and on the disk: its bytes so far (-1 if none is written).
    long
    flush_timeseries();
    void
    close();

    void
    save(std::ostream &out, const RunRecord &record) const;
    void
    load(std::istream &in, RunRecord &record);

  private:
    void
    keep_spectra_sample(RunRecord &record);
    void
    keep_timeseries_row(RunRecord &record);

    const Scene                &scene_;
    const PlateModel           &plate_;
    double                      plate_step_s_;
    bool                        with_spectra_;
    LocatedPoints               sensor_points_;
    std::vector<ResponseSample> sensor_samples_;
    // The spectra's channels are the force and each sensor's acceleration, timeseries.csv's
    // the force and each sensor's w, v and a.
    std::unique_ptr<DecimatingFilter> spectra_filter_, timeseries_filter_;
    std::vector<double>               spectra_input_, timeseries_input_;
    std::ofstream                     timeseries_out_;
    std::string                       timeseries_path_;
  };

  // Cuts `path` back to `bytes` (a checkpoint's length of it), refusing a file that is
  // shorter: not the one the checkpoint `checkpoint` was written with (InputError --resume).
  void
  truncate_to(const std::string &path, long bytes, const std::string &checkpoint);
} // namespace graindamp
