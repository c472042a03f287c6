// A scene: everything a run needs, parsed from the scene file and the command line.
//
// Sections: Plate, Particles, Container, Excitation, Sensors, Backend (Type and one
// subsection per backend), Simulation, Output. Each module declares and parses its own.
#pragma once

#include "src/container.h"
#include "src/excitation.h"
#include "src/parameters.h"
#include "src/particle_parameters.h"
#include "src/plate_model.h"
#include "src/sensors.h"

#include <string>
#include <vector>

namespace graindamp
{
  struct SimulationParameters
  {
    double end_time_s = 0.5, settling_time_s = 0.3, time_step_s = 0, gravity_m_s2 = 9.81;
    double settling_damping_1_s = 20;

    static void                 declare_parameters(const ParameterSection &section);
    static SimulationParameters parse_parameters(const ParameterSection &section);
  };

  struct OutputParameters
  {
    std::string directory;              // "" = results/<scene name>
    double      particle_interval_s = 0; // 0 = no particles.csv
    double      sample_interval_s = 1e-5; // timeseries.csv rows; 0 = every step
    double      maximum_frequency_Hz = 5000;
    double      exponential_window_s = 0; // decay time; 0 = none
    bool        plots = true;

    static void             declare_parameters(const ParameterSection &section);
    static OutputParameters parse_parameters(const ParameterSection &section);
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

    // Declares every parameter of every section (backends included) in `parameters`.
    static void  declare_parameters(ParameterSet &parameters);
    // Parses and cross-checks; `scene_file` gives the name and the folder ("" = none).
    static Scene parse(const ParameterSet &parameters, const std::string &scene_file);
  };
} // namespace graindamp
