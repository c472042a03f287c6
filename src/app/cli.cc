#include "src/app/cli.h"

#include "src/app/bare_plate_response.h"
#include "src/app/check_command.h"
#include "src/app/compare_command.h"
#include "src/app/ensemble_command.h"
#include "src/app/member_runs.h"
#include "src/app/modes_command.h"
#include "src/app/results_writer.h"
#include "src/app/sweep_command.h"
#include "src/app/validate_command.h"
#include "src/base/errors.h"
#include "src/base/parameters.h"
#include "src/base/stop_signals.h"
#include "src/base/text.h"
#include "src/base/threads.h"
#include "src/coupling/checkpoint.h"
#include "src/coupling/coupled_simulation.h"
#include "src/coupling/scene.h"

#include <csignal>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace graindamp
{
  namespace
  {
    constexpr int exit_input_error = 2;
    constexpr int exit_blow_up     = 3;

    const char *usage =
      "usage:\n"
      "  graindamp run SCENE [--set \"Section/Name=value\"]... [--output DIR | --resume DIR]\n"
      "      settle the particles, excite the plate at t = 0, step to the end time and write\n"
      "      timeseries.csv, accelerance.csv, summary.json (and plots) into DIR. With\n"
      "      Output/Checkpoint interval > 0 the state is saved in DIR as it goes; SIGINT\n"
      "      (Ctrl-C) or SIGTERM saves it and stops the run (exit status 130, 143); --resume\n"
      "      DIR continues from DIR's checkpoint, as the same scene and --set values, to the\n"
      "      results an uninterrupted run writes\n"
      "  graindamp check SCENE [--set \"Section/Name=value\"]... [--output DIR]\n"
      "      read and validate SCENE with every refusal run makes before running, and run\n"
      "      nothing: the backend, particles, time steps, plate steps and any warnings\n"
      "  graindamp modes SCENE [--count N] [--backend fem|fdtd] [--solver mumps|cholmod|petsc]\n"
      "                        [--sensors] [--set ...] [--output DIR]\n"
      "      the lowest eigenmodes of the scene's plate on its corner springs (SLEPc): modes.csv,\n"
      "      mode_shapes.csv, modes.vtu (ParaView), modes.png, modes.bin, summary.json; N\n"
      "      defaults to the modes below Simulation/Frequency band, at least 20\n"
      "  graindamp compare RESULT_DIR OTHER [--sensor NAME] [--curve NAME] [--band [LOW:]HIGH]\n"
      "                    [--no-plots] [--output DIR]\n"
      "      one accelerance of RESULT_DIR against OTHER (a results folder, a CSV of\n"
      "      frequency_Hz with NAME_dB or NAME_mag_m_s2_N and NAME_phase_rad, or a UFF58\n"
      "      file): dB RMS over the band (default: RESULT_DIR's frequency band), the peaks'\n"
      "      frequencies and levels; comparison.json, comparison.csv, comparison.png in DIR\n"
      "      (default RESULT_DIR/comparison)\n"
      "  graindamp ensemble SCENE --members N [--set ...] [--peak-band LOW:HIGH]\n"
      "                     [--rms-window S] [--no-bare-plate] [--output DIR | --resume DIR]\n"
      "      N runs that differ only in Particles/Seed (1 to N), in DIR/member-01, ..., and\n"
      "      the bare plate in DIR/bare-plate; the members' H1 accelerance with its\n"
      "      coherence and 10/50/90 % spread in DIR/accelerance.csv and accelerance.png;\n"
      "      each member's peak (the strongest in the peak band, default [20 Hz, band]),\n"
      "      particle dissipation, peak and RMS acceleration, with their mean and spread, and\n"
      "      the (1,1) peak in DIR/ensemble.json and ensemble.csv. Under mpirun -np P the\n"
      "      runs are spread over the ranks; --resume keeps the members done\n"
      "  graindamp sweep SCENE --over \"Section/Name=v1,v2,...\" [--members N] [--set ...]\n"
      "                  [--peak-band LOW:HIGH] [--no-bare-plate] [--output DIR | --resume DIR]\n"
      "      the scene at each value (each an ensemble of N members, default 1) in\n"
      "      DIR/<name>-<value>/; the accelerances overlaid in DIR/sweep.png, the (1,1)\n"
      "      peak's frequency and level per value in DIR/sweep.csv and sweep.json\n"
      "  graindamp validate [--quick | --full | --extremes] [--only CASE...] [--output DIR]\n"
      "                     [--jobs N] [--doc DOC]\n"
      "      the cross-method validation suite (validation/cases/): report.md, validation.json\n"
      "      and plots in DIR (default results/validation); exit status 1 if a tolerance\n"
      "      does not hold. --quick (the default) takes about 5 minutes on 2 cores; --extremes\n"
      "      runs the extremes matrix (validation/extremes/) at full size into DIR/extremes;\n"
      "      --doc DOC also writes the report as DOC/validation.md, its plots in\n"
      "      DOC/validation/ (doc/validation.md: graindamp validate --full --doc doc)\n"
      "  graindamp parameters [SCENE] [--json] [--set ...] [--output DIR]\n"
      "      print the documented template of every scene parameter, with the values of\n"
      "      SCENE and the --set overrides (the defaults otherwise), or write it to\n"
      "      DIR/parameters.prm (.json)\n"
      "every command that runs takes --threads N: the threads one scene runs on (default:\n"
      "the cores the process may use; under mpirun, the node's cores over its ranks); the\n"
      "results are the same to the bit for any N\n"
      "exit status: 0 success, 1 a validation tolerance does not hold, 2 input not accepted,\n"
      "3 numerical blow-up or a coupling that made or lost more than 1 % of the energy that\n"
      "moved (the results kept), 130 or 143 a run stopped by SIGINT or SIGTERM (its\n"
      "checkpoint written)\n";

    struct Options
    {
      std::string              command, scene, second, output, resume, over;
      std::vector<std::string> overrides;
      bool                     json = false, sensors = false;
      std::string              backend, solver       = "mumps";
      std::string              sensor, curve, band;
      bool                     plots   = true;
      int                      members = 0;
      std::string              peak_band;
      double                   rms_window_s = 0.05;
      int                      count        = 0;
      bool                     bare_plate   = true;
      int                      threads      = 0; // 0: threads::default_count()
    };

    // What parse_options() accepts, for its refusal.
    const char *accepted_options =
      "SCENE, --set \"Section/Name=value\", --output DIR, --json, --threads N, or for "
      "run --resume DIR, or for "
      "modes --count N, --backend NAME, --solver NAME, --sensors, or for "
      "ensemble --members N, --peak-band LOW:HIGH, --rms-window S, --resume DIR, --no-bare-plate, "
      "or for sweep those and --over \"Section/Name=v1,v2,...\", or "
      "for compare OTHER, --sensor NAME, --curve NAME, "
      "--band [LOW:]HIGH, --no-plots";

    // The most threads --threads accepts.
    constexpr long max_threads = 4096;

    // The value of an option that counts something, from 1 to `largest`.
    int
    whole_number(const std::string &option,
                 const std::string &value,
                 const long         largest,
                 const std::string &what)
    {
      char      *end = nullptr;
      const long n   = std::strtol(value.c_str(), &end, 10);
      if (end == value.c_str() || *end != '\0' || n < 1 || n > largest)
        throw InputError(option,
                         value,
                         "a whole number of " + what + " from 1 to " + std::to_string(largest));
      return static_cast<int>(n);
    }

    Options
    parse_options(int argc, char **argv)
    {
      Options                  o;
      std::vector<std::string> args(argv + 1, argv + argc);
      if (args.empty())
        throw InputError("command",
                         "",
                         "run, check, modes, ensemble, sweep, compare, validate or parameters\n" +
                           std::string(usage));
      o.command = args[0];
      for (std::size_t k = 1; k < args.size(); ++k)
        {
          const std::string &a    = args[k];
          auto               next = [&](const std::string &option) {
            if (k + 1 >= args.size())
              throw InputError(option, "", "a value after " + option);
            return args[++k];
          };
          if (a == "--set")
            o.overrides.push_back(next(a));
          else if (a.rfind("--set=", 0) == 0)
            o.overrides.push_back(a.substr(6));
          else if (a == "--output")
            o.output = next(a);
          else if (a.rfind("--output=", 0) == 0)
            o.output = a.substr(9);
          else if (a == "--resume")
            o.resume = next(a);
          else if (a.rfind("--resume=", 0) == 0)
            o.resume = a.substr(9);
          else if (a == "--json")
            o.json = true;
          else if (a == "--sensors")
            o.sensors = true;
          else if (a == "--backend")
            o.backend = next(a);
          else if (a == "--solver")
            o.solver = next(a);
          else if (a == "--count")
            o.count = whole_number(a, next(a), 100000, "modes");
          else if (a == "--sensor")
            o.sensor = next(a);
          else if (a == "--curve")
            o.curve = next(a);
          else if (a == "--band")
            o.band = next(a);
          else if (a == "--members")
            o.members = whole_number(a, next(a), 10000, "runs");
          else if (a == "--over")
            o.over = next(a);
          else if (a == "--peak-band")
            o.peak_band = next(a);
          else if (a == "--rms-window")
            {
              const std::string value = next(a);
              if (!parse_double(value, o.rms_window_s) || !(o.rms_window_s > 0))
                throw InputError("--rms-window", value, "a duration in s above 0");
            }
          else if (a == "--threads")
            o.threads = whole_number(a, next(a), max_threads, "threads");
          else if (a == "--no-bare-plate")
            o.bare_plate = false;
          else if (a == "--no-plots")
            o.plots = false;
          else if (!a.empty() && a[0] != '-' && o.scene.empty())
            o.scene = a;
          else if (!a.empty() && a[0] != '-' && o.command == "compare" && o.second.empty())
            o.second = a;
          else
            throw InputError("option", a, accepted_options);
        }
      return o;
    }

    void
    print_warnings(const std::vector<RunWarning> &warnings, const std::size_t first = 0)
    {
      for (std::size_t k = first; k < warnings.size(); ++k)
        std::cerr << "graindamp: warning (" << warnings[k].topic << "): " << warnings[k].message
                  << "\n";
    }

    // The newest checkpoint of the folder --resume names, its header checked against the
    // scene before anything is built, and the backend its plate is of.
    struct ResumePoint
    {
      std::string file, plate_backend;
    };
    ResumePoint
    checkpoint_to_resume(const std::string &folder, const Scene &scene)
    {
      if (!std::filesystem::is_directory(folder))
        throw InputError("--resume",
                         folder,
                         "the results folder of an interrupted run: no such folder");
      const std::string file = checkpoint::latest(folder);
      if (file.empty())
        throw InputError("--resume",
                         folder,
                         "a results folder holding a checkpoint (checkpoint-<step>.bin, "
                         "written with Output/Checkpoint interval > 0 or at SIGINT or SIGTERM); "
                         "there is none in " +
                           folder);
      return {file, checkpoint::resume_header(file, *scene.parameters).plate_backend};
    }

    // How to continue a stopped run: this command, with --resume in place of --output.
    std::string
    resume_command(const Options &o, const std::string &folder)
    {
      std::string command = "graindamp run " + shell_quote(o.scene);
      for (const std::string &value : o.overrides)
        command += " --set " + shell_quote(value);
      return command + " --resume " + shell_quote(folder);
    }

    // With particles and plots: the bare plate's accelerance beside the run's, on its bins
    // (bare_plate_response.h), which plot_results.py draws dashed.
    void
    write_bare_plate(const std::string &folder,
                     const Scene       &scene,
                     const RunResult   &result,
                     const Accelerance &run)
    {
      if (result.particles > 0 && scene.output.plots)
        write_bare_plate_accelerance(folder + "/bare_accelerance.csv",
                                     scene,
                                     result.facts.backend,
                                     run.frequency_Hz);
    }

    // The run's peaks at each sensor (peaks.csv): the first few by frequency, with their loss
    // factors where the record resolves them.
    void
    print_peaks(const Scene &scene, const SensorPeaks &peaks)
    {
      constexpr std::size_t shown = 4;
      for (std::size_t s = 0; s < peaks.size(); ++s)
        {
          if (peaks[s].empty())
            continue;
          std::cerr << "graindamp: peaks at " << scene.sensors[s].name << " (of " << peaks[s].size()
                    << " in the band; peaks.csv):";
          for (std::size_t k = 0; k < std::min(shown, peaks[s].size()); ++k)
            {
              const RunPeak &p = peaks[s][k];
              std::cerr << (k ? ";" : "") << " " << format_display(p.frequency_Hz) << " Hz "
                        << format_display(p.level_dB) << " dB, loss factor "
                        << (std::isnan(p.loss_factor) ? std::string("not resolved") :
                                                        format_display(p.loss_factor));
            }
          std::cerr << "\n";
        }
    }

    int
    run(const Options &o)
    {
      if (o.scene.empty())
        throw InputError("SCENE", "", "a scene file (.prm or .json) after 'run'");
      const Scene scene = Scene::load(o.scene, o.overrides);
      if (!o.resume.empty() && !o.output.empty())
        throw InputError("--output",
                         o.output,
                         "no --output with --resume: the run continues in the folder it was "
                         "stopped in, " +
                           o.resume);
      const std::string folder =
        !o.resume.empty() ?
          o.resume :
        !o.output.empty() ?
          o.output :
          (!scene.output.directory.empty() ? scene.output.directory : "results/" + scene.name);
      const ResumePoint resume_point =
        o.resume.empty() ? ResumePoint{} : checkpoint_to_resume(folder, scene);
      const std::string &resume = resume_point.file;
      CoupledSimulation  simulation(scene, resume_point.plate_backend);
      if (simulation.backend_choice())
        std::cerr << "graindamp: "
                  << backend_choice_text(*simulation.backend_choice(),
                                         simulation.plate().resolution());
      if (simulation.excitation_ignored())
        std::cerr << "graindamp: note: the excitation is " << simulation.excitation_status()
                  << "\n";
      create_output_folder(folder,
                           !o.resume.empty() ? "--resume" :
                           o.output.empty()  ? "Output/Directory" :
                                               "--output");
      print_warnings(simulation.warnings());
      if (!resume.empty())
        std::cerr << "graindamp: continuing from " << resume << "\n";
      // From here a stop signal is the run's to answer: it saves the state and stops.
      install_stop_signal_handlers();
      const RunResult result = simulation.simulate(RunFiles{
        folder + "/particles.csv", folder + "/timeseries.csv", folder, resume, folder + "/vtk"});
      if (result.status == "interrupted")
        {
          std::cerr << "graindamp: " << result.message
                    << "\ngraindamp: continue with: " << resume_command(o, folder) << "\n";
          return 128 + result.stop_signal;
        }
      print_warnings(result.warnings, simulation.warnings().size());
      std::filesystem::remove(folder + "/bare_accelerance.csv");
      const SensorPeaks peaks =
        write_results(folder, scene, result, simulation.plate(), [&](const Accelerance &run) {
          write_bare_plate(folder, scene, result, run);
        });
      // The run is complete: nothing is left to continue.
      checkpoint::remove_all(folder);
      if (result.status == "coupling unstable")
        {
          std::cerr << "graindamp: coupling unstable: " << result.message
                    << "\ngraindamp: the results are in " << folder << "\n";
          return exit_blow_up;
        }
      if (result.status != "ok")
        {
          std::cerr << "graindamp: numerical blow-up: " << result.message
                    << "\ngraindamp: the results up to then are in " << folder << "\n";
          return exit_blow_up;
        }
      print_peaks(scene, peaks);
      std::cerr << "graindamp: " << result.steps << " plate steps of "
                << result.time_step.plate_step_s << " s in " << result.wall_time_s << " s (after "
                << result.settle_steps << " settling steps); energy balance error "
                << result.energy.balance_error() << "; results in " << folder << "\n";
      return 0;
    }
  } // namespace

  void
  create_output_folder(const std::string &folder, const std::string &source)
  {
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    // Writable: a probe file, made and removed before anything runs.
    const auto probe = std::filesystem::path(folder) / ".graindamp-write-test";
    const bool writable =
      !error && std::filesystem::is_directory(folder) && std::ofstream(probe).good();
    std::filesystem::remove(probe, error);
    if (!writable)
      throw InputError(source, folder, "a folder that can be created and written");
  }

  namespace
  {
    // graindamp parameters: the documented template, printed or written to the output folder.
    int
    run_parameters_command(const Options &o)
    {
      // Held by value: a reference to *read_parameters(...) would outlive the pointer.
      const std::shared_ptr<const ParameterSet> parameters =
        Scene::read_parameters(o.scene, o.overrides);
      if (o.output.empty())
        {
          parameters->print_template(std::cout, o.json);
          return 0;
        }
      create_output_folder(o.output);
      const std::string file = o.output + (o.json ? "/parameters.json" : "/parameters.prm");
      std::ofstream     out(file);
      parameters->print_template(out, o.json);
      if (!out)
        throw InputError("--output", o.output, "a folder where " + file + " can be written");
      std::cerr << "graindamp: parameters written to " << file << "\n";
      return 0;
    }
  } // namespace

  int
  run_command_line(int argc, char **argv)
  {
    try
      {
        // Under mpirun only the commands of many runs share them out; any other would run
        // P times over into the same folder.
        const std::string command = argc > 1 ? argv[1] : "";
        if (rank_count() > 1 && command != "ensemble" && command != "sweep")
          throw InputError("mpirun -np",
                           std::to_string(rank_count()),
                           "1 for graindamp " + command +
                             ": only ensemble and sweep spread their runs over MPI ranks");
        // The suite parses its own options.
        if (command == "validate")
          return run_validate_command(std::vector<std::string>(argv + 2, argv + argc));
        const Options o = parse_options(argc, argv);
        threads::use(o.threads > 0 ? o.threads : threads::default_count());
        if (o.command == "run")
          return run(o);
        if (o.command == "check")
          return run_check_command({o.scene, o.output, o.overrides});
        if (o.command == "modes")
          return run_modes_command(
            {o.scene, o.output, o.backend, o.overrides, o.count, o.solver, o.sensors});
        if (o.command == "ensemble")
          return run_ensemble_command({o.scene,
                                       o.output,
                                       o.resume,
                                       o.overrides,
                                       o.members,
                                       o.peak_band,
                                       o.rms_window_s,
                                       o.bare_plate});
        if (o.command == "sweep")
          return run_sweep_command({o.scene,
                                    o.output,
                                    o.resume,
                                    o.over,
                                    o.overrides,
                                    o.members > 0 ? o.members : 1,
                                    o.peak_band,
                                    o.rms_window_s,
                                    o.bare_plate});
        if (o.command == "compare")
          return run_compare_command(
            {o.scene, o.second, o.output, o.sensor, o.curve, o.band, o.plots});
        if (o.command == "parameters")
          return run_parameters_command(o);
        if (o.command == "help" || o.command == "--help" || o.command == "-h")
          {
            std::cout << usage;
            return 0;
          }
        throw InputError("command",
                         o.command,
                         "run, check, modes, ensemble, sweep, compare, validate or parameters\n" +
                           std::string(usage));
      }
    // Every rank of an MPI run refuses alike (each plans the same runs): rank 0 says why.
    catch (const InputError &e)
      {
        if (this_rank() == 0)
          std::cerr << "graindamp: error: " << e.what() << "\n";
        return exit_input_error;
      }
    catch (const std::exception &e)
      {
        std::cerr << "graindamp: internal error: " << e.what() << "\n";
        return 1;
      }
  }
} // namespace graindamp
