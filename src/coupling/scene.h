// A scene: everything a run needs, parsed from the scene file and the command line.
//
// Sections: Plate, Particles, Container, Excitation, Sensors, Backend (Type and one
// subsection per backend), Simulation, Output. Each module declares and parses its own.
// Scene::load is the one way to read a scene: the CLI, the tests and the benchmarks use it.
#pragma once

#include "src/base/parameters.h"
#include "src/coupling/excitation.h"
#include "src/coupling/sensors.h"
#include "src/dem/container.h"
#include "src/dem/particle_parameters.h"
#include "src/plate/plate_model.h"

#include <memory>
#include <string>
#include <vector>

namespace graindamp
{
  struct SimulationParameters
  {
    double end_time_s = 0.5, settling_time_s = 0.3, time_step_s = 0, gravity_m_s2 = 9.81;
    double settling_damping_1_s = 20;
    // The highest frequency the scene must resolve: plate steps, resolutions and mode
    // counts are chosen for it.
    double frequency_band_Hz = 5000;
    // The target relative error of the mode frequencies up to the band; 0 = off.
    double accuracy = 0;

    static void
    declare_parameters(const ParameterSection &section);
    static SimulationParameters
    parse_parameters(const ParameterSection &section);
  };

  struct OutputParameters
  {
    std::string directory;                    // "" = results/<scene name>
    double      particle_interval_s   = 0;    // 0 = no particles.csv
    double      vtk_interval_s        = 0;    // 0 = no ParaView output
    double      sample_interval_s     = 1e-5; // timeseries.csv rows; 0 = every step
    double      maximum_frequency_Hz  = 0;    // crops accelerance.csv; 0 = the frequency band
    double      exponential_window_s  = 0;    // decay time; 0 = none
    bool        plots                 = true;
    double      checkpoint_interval_s = 0; // simulated time between checkpoints; 0 = none

    static void
    declare_parameters(const ParameterSection &section);
    static OutputParameters
    parse_parameters(const ParameterSection &section);
  };

  struct Scene
  {
    std::string          name;   // the scene file's stem
    std::string          folder; // where relative paths of the scene are looked up
    PlateDescription     plate;
    ParticleParameters   particles;
    ContainerGeometry    container;
    Excitation           excitation;
    std::vector<Sensor>  sensors;
    SimulationParameters simulation;
    OutputParameters     output;
    // Every parameter as read: the backends parse their own subsections from it, and
    // summary.json echoes it.
    std::shared_ptr<const ParameterSet> parameters;

    // Reads a scene file (.prm or .json) and the "Section/Name=value" overrides, declares,
    // checks and parses everything. Input errors name the parameter.
    static Scene
    load(const std::string &scene_file, const std::vector<std::string> &overrides = {});
    // The parameters of a scene file with its overrides, declared and checked, not parsed
    // ("" = the defaults).
    static std::shared_ptr<ParameterSet>
    read_parameters(const std::string &scene_file, const std::vector<std::string> &overrides);
    // The highest frequency of the outputs: Output/Maximum frequency, or the band if it is 0.
    double
    maximum_output_frequency_Hz() const
    {
      return output.maximum_frequency_Hz > 0 ? output.maximum_frequency_Hz :
                                               simulation.frequency_band_Hz;
    }

    // The scene's plate on its chosen backend (Backend/Type), discretised for its band;
    // Backend/Type = auto is refused here (CoupledSimulation and ensembles resolve it with
    // choose_backend, src/coupling/backend_choice.h).
    std::unique_ptr<PlateModel>
    make_plate() const;
    // The scene's plate on the backend `type` (a registered name), with the "Section/Name=value"
    // `settings` in place of the scene's (auto's choice of another plate model).
    std::unique_ptr<PlateModel>
    make_plate(const std::string &type, const std::vector<std::string> &settings = {}) const;
    // The scene's parameters, the ones it sets, with `settings` applied on top.
    std::shared_ptr<ParameterSet>
    parameters_with(const std::vector<std::string> &settings) const;
    // Backend/Type as given ("auto" included).
    std::string
    backend_type() const;
    // What the scene asks of its plate's discretisation: the band, the accuracy target
    // (Simulation/Accuracy; 0, the backends' defaults, under auto too, so that each of
    // auto's candidates is the plate the user gets choosing that backend by hand), the
    // particles' region and the load points.
    ModellingNeeds
    modelling_needs() const;

    // Declares every parameter of every section (backends included) in `parameters`.
    static void
    declare_parameters(ParameterSet &parameters);
    // Parses and cross-checks; `scene_file` gives the name and the folder ("" = none).
    static Scene
    parse(std::shared_ptr<const ParameterSet> parameters, const std::string &scene_file);
  };
} // namespace graindamp
