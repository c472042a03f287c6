#include "src/coupling/scene.h"

#include "src/base/errors.h"
#include "src/coupling/run_warnings.h"
#include "src/coupling/time_step.h"
#include "src/plate/accuracy_models.h"
#include "src/plate/plate_registry.h"

#include <algorithm>
#include <filesystem>

namespace graindamp
{
  void
  SimulationParameters::declare_parameters(const ParameterSection &s)
  {
    s.declare("End time",
              "0.5",
              ValueSpec::positive("s", 1e4),
              "Simulated time after the excitation starts at t = 0.");
    s.declare("Settling time",
              "0.3",
              ValueSpec::non_negative("s", 1e4),
              "Time the particles settle under gravity before t = 0.");
    s.declare("Time step",
              "0",
              ValueSpec::non_negative("s", 1),
              "Step of the DEM (and of an explicit plate); 0 = automatic: 1/100 of the Hertz "
              "contact time at the largest impact speed, at most 0.9 of an explicit plate's "
              "stable step. A plate that subcycles takes the largest multiple of it within its "
              "own limits (stability, accuracy, the frequency band).");
    s.declare("Frequency band",
              "5000",
              ValueSpec::positive("Hz", 1e9),
              "The highest frequency the scene must resolve: the plate step resolves it with at "
              "least 10 steps a period, and resolutions and mode counts are chosen for it.");
    s.declare("Accuracy",
              "0",
              ValueSpec::real(0, 0.2, ""),
              "The target relative error of the plate's mode frequencies up to the frequency "
              "band, as a fraction (0.005 = 0.5 %); each backend derives its resolution from "
              "it (fdtd: the grid spacing; fem: the degree, the cells and the plate step; "
              "modal: its source's mesh), by models fitted to the trade graindamp validate "
              "measures. Parameters given explicitly keep their values. 0 = off: each "
              "backend's own defaults (Backend/Type = auto then chooses among them, the "
              "fastest within 0.5 %).");
    s.declare("Gravity",
              "9.81",
              ValueSpec::non_negative("m/s^2", 1000),
              "Gravitational acceleration, acting along -z on the particles.");
    s.declare("Settling damping",
              "20",
              ValueSpec::non_negative("1/s", 1e6),
              "Extra viscous damping during settling only: drag on the particles' velocity "
              "and spin, and mass-proportional damping of the plate.");
  }

  SimulationParameters
  SimulationParameters::parse_parameters(const ParameterSection &s)
  {
    SimulationParameters p;
    p.end_time_s           = s.get_double("End time");
    p.settling_time_s      = s.get_double("Settling time");
    p.time_step_s          = s.get_double("Time step");
    p.gravity_m_s2         = s.get_double("Gravity");
    p.settling_damping_1_s = s.get_double("Settling damping");
    p.frequency_band_Hz    = s.get_double("Frequency band");
    p.accuracy             = s.get_double("Accuracy");
    return p;
  }

  void
  OutputParameters::declare_parameters(const ParameterSection &s)
  {
    s.declare("Directory",
              "",
              ValueSpec::text("a folder path, or empty"),
              "Results folder; empty = results/<scene file name>; --output overrides it.");
    s.declare("Particle interval",
              "0",
              ValueSpec::non_negative("s", 1e4),
              "Time between particle snapshots in particles.csv; 0 = no particle output.");
    s.declare("VTK interval",
              "0",
              ValueSpec::non_negative("s", 1e4),
              "Time between frames of the ParaView output in <results>/vtk/ (plate.pvd: the "
              "plate's w_m and v_m_s on the backend's grid or mesh; particles.pvd: the "
              "particles with radius_m, velocity_m_s, angular_velocity_rad_s; container.pvd: "
              "its outline), from t = 0, a whole number of plate steps (the nearest); 0 = none.");
    s.declare("Sample interval",
              "1e-5",
              ValueSpec::non_negative("s", 1e4),
              "Time between rows of timeseries.csv (a whole number of plate steps, the "
              "nearest); 0 = every step. Every column is low-passed before it is sampled "
              "(a linear-phase FIR filter, passband to the row rate over 2.56, 140 dB from "
              "half the row rate); the spectra have a record of their own.");
    s.declare("Maximum frequency",
              "0",
              ValueSpec::non_negative("Hz", 1e9),
              "Highest frequency written to accelerance.csv (it only crops the output, up to "
              "the Nyquist frequency of the records); 0 = Simulation/Frequency band.");
    s.declare("Exponential window",
              "0",
              ValueSpec::non_negative("s", 1e4),
              "Decay time tau of the window exp(-t/tau) applied to force and response before "
              "the transform, as in impact testing; 0 = no window.");
    s.declare("Plots",
              "true",
              ValueSpec::boolean(),
              "Draw accelerance.png and acceleration.png (needs Python with matplotlib).");
    s.declare("Checkpoint interval",
              "0",
              ValueSpec::non_negative("s", 1e4),
              "Simulated time between checkpoints (settling included): the whole state of "
              "the run in the results folder as checkpoint-<step>.bin, the latest kept, "
              "from which `graindamp run SCENE --resume DIR` continues bit for bit; 0 = "
              "none (SIGINT and SIGTERM still write one before the run stops).");
  }

  OutputParameters
  OutputParameters::parse_parameters(const ParameterSection &s)
  {
    OutputParameters p;
    p.directory             = s.get("Directory");
    p.particle_interval_s   = s.get_double("Particle interval");
    p.sample_interval_s     = s.get_double("Sample interval");
    p.vtk_interval_s        = s.get_double("VTK interval");
    p.maximum_frequency_Hz  = s.get_double("Maximum frequency");
    p.exponential_window_s  = s.get_double("Exponential window");
    p.plots                 = s.get_bool("Plots");
    p.checkpoint_interval_s = s.get_double("Checkpoint interval");
    return p;
  }

  std::string
  Scene::backend_type() const
  {
    return parameters->section("Backend").get("Type");
  }

  ModellingNeeds
  Scene::modelling_needs() const
  {
    ModellingNeeds needs;
    needs.frequency_band_Hz   = simulation.frequency_band_Hz;
    needs.accuracy            = simulation.accuracy;
    needs.has_particle_region = particles.total_count() > 0;
    needs.particle_region =
      container.present ?
        SurfaceBox{container.x_min_m, container.x_max_m, container.y_min_m, container.y_max_m} :
        SurfaceBox{0, plate.length_x_m, 0, plate.length_y_m};
    if (excitation.active())
      needs.load_points.push_back(excitation.position());
    // With particles, the hammer's reach (a recorded force's is taken as the band's), at
    // most accuracy::largest_reach_over_band times the band.
    if (particles.total_count() > 0 && excitation.reach_Hz() > 0)
      needs.load_reach_Hz = std::clamp(excitation.reach_Hz(),
                                       needs.frequency_band_Hz,
                                       accuracy::largest_reach_over_band * needs.frequency_band_Hz);
    if (particles.total_count() > 0)
      {
        needs.contact_reach_Hz = 1 / plate_contact_time_s(*this);
        needs.predicted_contact_points =
          predicted_points_on_plate(*this, static_cast<double>(particles.total_count()));
      }
    return needs;
  }

  std::unique_ptr<PlateModel>
  Scene::make_plate(const std::string &type, const std::vector<std::string> &settings) const
  {
    if (settings.empty())
      return create_plate_of_type(type, parameters->section("Backend"), plate, modelling_needs());
    const auto with = parameters_with(settings);
    return create_plate_of_type(type, with->section("Backend"), plate, modelling_needs());
  }

  std::shared_ptr<ParameterSet>
  Scene::parameters_with(const std::vector<std::string> &settings) const
  {
    auto with = std::make_shared<ParameterSet>();
    declare_parameters(*with);
    for (const auto &[path, value] : parameters->values())
      if (parameters->was_set(path))
        with->set(path, value);
    for (const std::string &setting : settings)
      with->apply_override(setting);
    return with;
  }

  std::unique_ptr<PlateModel>
  Scene::make_plate() const
  {
    const std::string type = backend_type();
    if (type == "auto")
      throw InputError("Backend/Type",
                       type,
                       "a named backend here (auto chooses for graindamp run, check, ensemble "
                       "and sweep): " +
                         PlateRegistry::instance().name_list());
    return make_plate(type);
  }

  void
  Scene::declare_parameters(ParameterSet &parameters)
  {
    PlateDescription::declare_parameters(parameters.section("Plate"));
    ParticleParameters::declare_parameters(parameters.section("Particles"));
    ContainerGeometry::declare_parameters(parameters.section("Container"));
    Excitation::declare_parameters(parameters.section("Excitation"));
    declare_sensor_parameters(parameters.section("Sensors"));
    declare_backend_parameters(parameters.section("Backend"));
    SimulationParameters::declare_parameters(parameters.section("Simulation"));
    OutputParameters::declare_parameters(parameters.section("Output"));
  }

  std::shared_ptr<ParameterSet>
  Scene::read_parameters(const std::string &scene_file, const std::vector<std::string> &overrides)
  {
    auto parameters = std::make_shared<ParameterSet>();
    declare_parameters(*parameters);
    if (!scene_file.empty())
      parameters->read_file(scene_file);
    for (const auto &assignment : overrides)
      parameters->apply_override(assignment);
    return parameters;
  }

  Scene
  Scene::load(const std::string &scene_file, const std::vector<std::string> &overrides)
  {
    return parse(read_parameters(scene_file, overrides), scene_file);
  }

  Scene
  Scene::parse(std::shared_ptr<const ParameterSet> parameter_set, const std::string &scene_file)
  {
    const ParameterSet &parameters = *parameter_set;
    Scene               scene;
    scene.parameters = parameter_set;
    if (!scene_file.empty())
      {
        const std::filesystem::path path(scene_file);
        scene.name   = path.stem().string();
        scene.folder = path.parent_path().string();
      }
    else
      scene.name = "scene";
    scene.plate     = PlateDescription::parse_parameters(parameters.section("Plate"));
    scene.particles = ParticleParameters::parse_parameters(parameters.section("Particles"));
    scene.container =
      ContainerGeometry::parse_parameters(parameters.section("Container"), scene.plate);
    scene.excitation =
      Excitation::parse_parameters(parameters.section("Excitation"), scene.plate, scene.folder);
    scene.sensors    = parse_sensor_parameters(parameters.section("Sensors"), scene.plate);
    scene.simulation = SimulationParameters::parse_parameters(parameters.section("Simulation"));
    scene.output     = OutputParameters::parse_parameters(parameters.section("Output"));
    return scene;
  }
} // namespace graindamp
