#include "src/app/member_runs.h"

#include "src/app/cli.h"
#include "src/app/results_writer.h"
#include "src/base/binary_io.h"
#include "src/base/errors.h"
#include "src/base/stop_signals.h"
#include "src/coupling/checkpoint.h"
#include "src/coupling/coupled_simulation.h"
#include "src/coupling/scene.h"

#include <deal.II/base/mpi.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace graindamp
{
  int
  this_rank()
  {
    return static_cast<int>(dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD));
  }

  int
  rank_count()
  {
    return static_cast<int>(dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD));
  }

  int
  broadcast_from_root(int value)
  {
    MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return value;
  }

  namespace
  {
    const std::string member_file = "member.bin";
    const std::string member_tag  = "graindamp member 1";

    // --- member.bin: the outcome's bytes (native, as a checkpoint's) -----------------------
    std::string
    to_bytes(const MemberOutcome &o)
    {
      std::ostringstream out;
      binary::write_tag(out, member_tag);
      binary::write_vector(out, o.status);
      binary::write_vector(out, o.message);
      binary::write_vector(out, o.scene_text);
      binary::write_vector(out, checkpoint::build_version());
      const DecimatedRecord &r = o.record;
      binary::write(out, r.plate_step_s);
      binary::write(out, r.stride);
      binary::write(out, r.full_rate_steps);
      binary::write(out, r.first_sample);
      binary::write_vector(out, r.force_N);
      binary::write<std::size_t>(out, r.acceleration_m_s2.size());
      for (const auto &a : r.acceleration_m_s2)
        binary::write_vector(out, a);
      binary::write(out, o.dissipated_particles_J);
      binary::write(out, o.balance_error);
      binary::write(out, o.wall_time_s);
      binary::write(out, o.stop_signal);
      return out.str();
    }

    MemberOutcome
    from_bytes(const std::string &bytes)
    {
      std::istringstream in(bytes);
      binary::expect_tag(in, member_tag);
      MemberOutcome o;
      std::string   build;
      binary::read_vector(in, o.status);
      binary::read_vector(in, o.message);
      binary::read_vector(in, o.scene_text);
      binary::read_vector(in, build);
      DecimatedRecord &r = o.record;
      r.plate_step_s     = binary::read<double>(in);
      r.stride           = binary::read<long>(in);
      r.full_rate_steps  = binary::read<long>(in);
      r.first_sample     = binary::read<long>(in);
      binary::read_vector(in, r.force_N);
      r.acceleration_m_s2.resize(binary::read<std::size_t>(in));
      for (auto &a : r.acceleration_m_s2)
        binary::read_vector(in, a);
      o.dissipated_particles_J = binary::read<double>(in);
      o.balance_error          = binary::read<double>(in);
      o.wall_time_s            = binary::read<double>(in);
      o.stop_signal            = binary::read<int>(in);
      return o;
    }

    // Written beside its place and renamed over it: a member.bin is complete or absent.
    void
    save(const std::string &folder, const MemberOutcome &o)
    {
      const std::string path = folder + "/" + member_file, temporary = path + ".tmp";
      {
        std::ofstream     out(temporary, std::ios::binary);
        const std::string bytes = to_bytes(o);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        if (!out)
          throw std::runtime_error("cannot write " + temporary);
      }
      std::filesystem::rename(temporary, path);
    }

    // The bytes of `folder`'s member.bin, "" if it has none.
    std::string
    saved_bytes(const std::string &folder)
    {
      std::ifstream in(folder + "/" + member_file, std::ios::binary);
      if (!in)
        return "";
      std::ostringstream bytes;
      bytes << in.rdbuf();
      return bytes.str();
    }

    // --- one member ---------------------------------------------------------------------
    MemberOutcome
    run_one(const std::string &scene_file, const MemberTask &task, const std::string &resume_from)
    {
      MemberOutcome o;
      try
        {
          const Scene scene = Scene::load(scene_file, task.overrides);
          o.scene_text      = checkpoint::scene_text(*scene.parameters);
          CoupledSimulation simulation(scene);
          create_output_folder(task.folder);
          const RunResult r = simulation.simulate(RunFiles{task.folder + "/particles.csv",
                                                           task.folder + "/timeseries.csv",
                                                           task.folder,
                                                           resume_from,
                                                           task.folder + "/vtk"});
          if (r.status == "interrupted")
            {
              o.status = "interrupted", o.message = r.message, o.stop_signal = r.stop_signal;
              return o;
            }
          write_results(task.folder, scene, r, simulation.plate());
          checkpoint::remove_all(task.folder);
          o.status  = r.status == "ok" || r.status == "coupling unstable" ? r.status : "blow-up";
          o.message = r.message;
          o.record  = r.record.spectra;
          o.dissipated_particles_J = r.energy.dissipated_particles_J;
          o.balance_error          = r.energy.balance_error();
          o.wall_time_s            = r.wall_time_s + r.settle_wall_time_s;
        }
      catch (const InputError &e)
        {
          o.status = "refused", o.message = e.what();
        }
      catch (const std::exception &e)
        {
          o.status = "failed", o.message = e.what();
        }
      return o;
    }

    // What each task needs: kept (its outcome read back), continued from a checkpoint, or run
    // from the start. Every rank plans alike, so a refusal here stops every rank.
    struct Plan
    {
      std::vector<std::string>   resume_from; // per task: a checkpoint, or ""
      std::vector<MemberOutcome> kept;        // per task: status "not run" unless kept
    };

    Plan
    plan(const std::string &scene_file, const std::vector<MemberTask> &tasks, const bool resume)
    {
      Plan p{std::vector<std::string>(tasks.size()), std::vector<MemberOutcome>(tasks.size())};
      for (std::size_t k = 0; k < tasks.size(); ++k)
        {
          const MemberTask &t = tasks[k];
          if (!resume)
            continue; // rank 0 cleared the folders (prepare)
          const auto        parameters = Scene::read_parameters(scene_file, t.overrides);
          const std::string here       = checkpoint::scene_text(*parameters);
          MemberOutcome     o;
          if (const std::string bytes = saved_bytes(t.folder); !bytes.empty())
            o = from_bytes(bytes);
          // Kept: a member that ran to the end, blew up or lost its coupling, or was refused
          // for its scene (each would again); one that failed otherwise (a full disk, ...)
          // runs again.
          if (o.ok() || o.status == "blow-up" || o.status == "coupling unstable" ||
              (o.status == "refused" && !o.scene_text.empty()))
            {
              if (!o.scene_text.empty() && o.scene_text != here)
                throw InputError("--resume",
                                 t.folder,
                                 "an ensemble's folder of the same scene and --set values; " +
                                   t.folder + " was run with other scene parameters: " +
                                   checkpoint::scene_differences(o.scene_text, here));
              o.kept    = true;
              p.kept[k] = std::move(o);
            }
          else if (const std::string file = checkpoint::latest(t.folder); !file.empty())
            {
              checkpoint::resume_header(file, *parameters);
              p.resume_from[k] = file;
            }
        }
      return p;
    }

    // Rank 0 makes the output folder and, for a fresh start, clears the runs' folders of an
    // earlier run's members and checkpoints; every rank then refuses alike if it could not.
    void
    prepare(const std::string &folder, const std::vector<MemberTask> &tasks, const bool resume)
    {
      int         kind = 0; // 0 done, 2 an input error, 1 another
      std::string error;
      if (this_rank() == 0)
        try
          {
            create_output_folder(folder, resume ? "--resume" : "--output");
            if (!resume)
              for (const MemberTask &t : tasks)
                if (std::filesystem::is_directory(t.folder))
                  {
                    std::filesystem::remove(t.folder + "/" + member_file);
                    checkpoint::remove_all(t.folder);
                  }
          }
        catch (const InputError &e)
          {
            kind = 2, error = e.what();
          }
        catch (const std::exception &e)
          {
            kind = 1, error = e.what();
          }
      kind  = broadcast_from_root(kind);
      error = broadcast_text_from_root(error);
      if (kind == 2)
        throw InputError(error);
      if (kind == 1)
        throw std::runtime_error(error);
    }

    // Rank 0 receives every other rank's (task, bytes) pairs.
    std::vector<std::pair<int, std::string>>
    gather_on_root(const std::vector<std::pair<int, std::string>> &mine)
    {
      std::string packed;
      for (const auto &[task, bytes] : mine)
        {
          const long header[2] = {task, static_cast<long>(bytes.size())};
          packed.append(reinterpret_cast<const char *>(header), sizeof header);
          packed += bytes;
        }
      const int        ranks = rank_count();
      int              size  = static_cast<int>(packed.size());
      std::vector<int> sizes(ranks), offsets(ranks, 0);
      MPI_Gather(&size, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
      for (int r = 1; r < ranks; ++r)
        offsets[r] = offsets[r - 1] + sizes[r - 1];
      std::string all(this_rank() == 0 ? offsets.back() + sizes.back() : 0, '\0');
      MPI_Gatherv(packed.data(),
                  size,
                  MPI_CHAR,
                  all.data(),
                  sizes.data(),
                  offsets.data(),
                  MPI_CHAR,
                  0,
                  MPI_COMM_WORLD);
      std::vector<std::pair<int, std::string>> received;
      for (std::size_t at = 0; at < all.size();)
        {
          long header[2];
          std::copy_n(all.data() + at, sizeof header, reinterpret_cast<char *>(header));
          at += sizeof header;
          received.emplace_back(static_cast<int>(header[0]), all.substr(at, header[1]));
          at += header[1];
        }
      return received;
    }
  } // namespace

  std::string
  broadcast_text_from_root(std::string text)
  {
    int size = static_cast<int>(text.size());
    MPI_Bcast(&size, 1, MPI_INT, 0, MPI_COMM_WORLD);
    text.resize(size);
    MPI_Bcast(text.data(), size, MPI_CHAR, 0, MPI_COMM_WORLD);
    return text;
  }

  std::vector<MemberOutcome>
  run_members(const std::string             &scene_file,
              const std::vector<MemberTask> &tasks,
              const bool                     resume,
              const std::string             &folder)
  {
    // Rank 0 prepares the folders before any rank plans or runs (a collective step).
    prepare(folder, tasks, resume);
    const Plan p = plan(scene_file, tasks, resume);
    // The tasks left to run, dealt to the ranks in turn.
    std::vector<int> to_run;
    for (std::size_t k = 0; k < tasks.size(); ++k)
      if (!p.kept[k].kept)
        to_run.push_back(static_cast<int>(k));
    install_stop_signal_handlers();
    std::vector<std::pair<int, std::string>> mine;
    bool                                     stopped = false;
    for (std::size_t j = this_rank(); j < to_run.size() && !stopped; j += rank_count())
      {
        const int         k = to_run[j];
        const MemberTask &t = tasks[k];
        if (!p.resume_from[k].empty())
          std::cerr << "graindamp: " << t.folder << ": continuing from " << p.resume_from[k]
                    << "\n";
        const MemberOutcome o = run_one(scene_file, t, p.resume_from[k]);
        std::cerr << "graindamp: " << t.folder << " (rank " << this_rank() << "): " << o.status
                  << (o.message.empty() || o.ok() ? "" : ": " + o.message) << "\n";
        stopped             = o.status == "interrupted";
        MemberOutcome saved = o;
        if (!stopped)
          try
            {
              std::filesystem::create_directories(t.folder);
              save(t.folder, o);
            }
          catch (const std::exception &e) // every rank must reach the gather below
            {
              saved.status  = "failed";
              saved.message = std::string("its results could not be saved: ") + e.what();
              std::cerr << "graindamp: " << t.folder << ": " << saved.message << "\n";
            }
        mine.emplace_back(k, to_bytes(saved));
      }
    const auto received = gather_on_root(mine);
    if (this_rank() != 0)
      return {};
    std::vector<MemberOutcome> outcomes = p.kept;
    for (const auto &[task, bytes] : received)
      outcomes[task] = from_bytes(bytes);
    return outcomes;
  }
} // namespace graindamp
