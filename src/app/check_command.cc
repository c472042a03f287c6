#include "src/app/check_command.h"

#include "src/base/errors.h"
#include "src/base/text.h"
#include "src/base/threads.h"
#include "src/coupling/coupled_simulation.h"
#include "src/coupling/scene_validation.h"
#include "src/plate/accuracy_models.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace graindamp
{
  namespace
  {
    // The folder `graindamp run` writes, as it chooses it, and the parameter that named it.
    std::pair<std::string, std::string>
    results_folder(const Scene &scene, const std::string &output_option)
    {
      if (!output_option.empty())
        return {output_option, "--output"};
      if (!scene.output.directory.empty())
        return {scene.output.directory, "Output/Directory"};
      return {"results/" + scene.name, "Output/Directory"};
    }

    // What `run` refuses after making the folder, found without making it: the folder, or
    // its nearest existing ancestor in which the rest would be made, is a folder where a file
    // can be written (a probe file, made and removed at once, as run's own probe is; access()
    // would answer yes to root everywhere, even in /proc).
    void
    check_results_folder(const std::string &folder, const std::string &source)
    {
      std::error_code       error;
      std::filesystem::path existing = std::filesystem::absolute(folder, error).lexically_normal();
      while (!error && !std::filesystem::exists(existing, error) && existing.has_relative_path())
        existing = existing.parent_path();
      const auto probe = existing / ".graindamp-check-probe";
      const bool writable =
        !error && std::filesystem::is_directory(existing, error) && std::ofstream(probe).good();
      std::filesystem::remove(probe, error);
      if (!writable)
        throw InputError(source, folder, "a folder that can be created and written");
    }

    std::string
    count_text(const double count)
    {
      return count < 1e15 ? std::to_string(static_cast<long long>(count)) : format_display(count);
    }

    // The run's warnings (run_warnings.h), and a note on an excitation that is ignored.
    std::vector<std::string>
    warnings_of(const CoupledSimulation &simulation)
    {
      std::vector<std::string> warnings;
      if (simulation.excitation_ignored())
        warnings.push_back("the excitation is " + simulation.excitation_status());
      for (const RunWarning &w : simulation.warnings())
        warnings.push_back("(" + w.topic + ") " + w.message);
      return warnings;
    }

    // The plate's model, its error at the band against three-dimensional elasticity, and
    // whether that is above the target.
    std::string
    plate_model_text(const Scene &scene, const PlateModel &plate)
    {
      if (!plate.deforms())
        return "a rigid floor";
      const bool        thin  = plate.traits().thin_plate_model;
      const double      band  = scene.simulation.frequency_band_Hz;
      const double      error = accuracy::plate_model_error(scene.plate, band, thin);
      const std::string model =
        thin ? "Kirchhoff's thin plate, about " + format_estimate(100 * error) + " % too stiff" :
               "the Reissner-Mindlin plate (shear, rotary inertia and the free edges' boundary "
               "layer), within about " +
                 format_estimate(100 * error) + " %";
      std::string text =
        model + " at " + format_display(band) + " Hz against three-dimensional elasticity";
      if (scene.simulation.accuracy > 0 && error > scene.simulation.accuracy)
        text += ", above Simulation/Accuracy's " +
                format_estimate(100 * scene.simulation.accuracy) + " %" +
                (thin ? ": Backend/FEM/Theory = mindlin models it (on fem, and on modal from "
                        "fem; Backend/Type = auto chooses it where only it meets the target)" :
                        "");
      return text;
    }

    void
    print_summary(const std::string       &scene_file,
                  const Scene             &scene,
                  const CoupledSimulation &simulation,
                  const std::string       &folder)
    {
      const TimeStepChoice &step      = simulation.time_step();
      const long            particles = simulation.dem() ? simulation.dem()->particles().size() : 0;
      const double          settle =
        simulation.dem() ? plate_steps_for(scene.simulation.settling_time_s, step.plate_step_s) : 0;
      const double run = plate_steps_for(scene.simulation.end_time_s, step.plate_step_s);
      std::cout << "graindamp: " << scene_file << " is accepted (nothing was run)\n"
                << "  backend:     " << simulation.plate().name() << ": "
                << simulation.plate().resolution() << "\n"
                << "  particles:   " << particles
                << (particles > 0 ? " (" + scene.particles.arrangement + ")" : "") << "\n"
                << "  DEM step:    " << format_display(step.time_step_s) << " s, limited by "
                << step.limited_by << "\n"
                << "  plate step:  " << format_display(step.plate_step_s) << " s (" << step.substeps
                << " DEM step" << (step.substeps == 1 ? "" : "s") << "), limited by "
                << step.plate_limited_by << "\n"
                << "  plate steps: " << count_text(settle) << " settling + " << count_text(run)
                << " run\n"
                << "  estimate:    about "
                << format_display(std::round(simulation.estimate().wall_s)) << " s on "
                << count_text(threads::count())
                << (threads::count() == 1 ? " thread, " : " threads, ")
                << format_display(std::round(simulation.estimate().memory_B / 1e6)) << " MB\n"
                << "  results:     " << folder << "\n"
                << "  promise:     "
                << accuracy_promise_text(scene,
                                         simulation.backend_choice() &&
                                           simulation.backend_choice()->counts_model_error)
                << "\n"
                << "  model:       " << plate_model_text(scene, simulation.plate()) << "\n";
      if (simulation.backend_choice())
        std::cout << "  "
                  << backend_choice_text(*simulation.backend_choice(),
                                         simulation.plate().resolution());
      const std::vector<std::string> warnings = warnings_of(simulation);
      if (warnings.empty())
        std::cout << "  warnings:    none\n";
      for (const auto &w : warnings)
        std::cout << "  warning:     " << w << "\n";
    }
  } // namespace

  int
  run_check_command(const CheckOptions &o)
  {
    if (o.scene.empty())
      throw InputError("SCENE", "", "a scene file (.prm or .json) after 'check'");
    const Scene             scene = validate_scene(o.scene, o.overrides);
    const CoupledSimulation simulation(scene);
    const auto [folder, source] = results_folder(scene, o.output);
    check_results_folder(folder, source);
    print_summary(o.scene, scene, simulation, folder);
    return 0;
  }
} // namespace graindamp
