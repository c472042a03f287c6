# Core: scene and parameters, DEM, plate interface and the rigid floor, coupling driver,
# excitation, sensors, spectra, output, command line.
add_library(graindamp_core OBJECT
  cli.cc
  container.cc
  contact_law.cc
  coupled_simulation.cc
  csv_table.cc
  dem.cc
  excitation.cc
  hertz_normal_force.cc
  json_writer.cc
  mindlin_tangential_force.cc
  neighbour_list.cc
  parameters.cc
  particle_arrangement.cc
  particle_parameters.cc
  plate_model.cc
  progress.cc
  restitution.cc
  results_writer.cc
  rigid_floor.cc
  scene.cc
  sensors.cc
  spectra.cc
  stopwatch.cc
  text.cc
  tsuji_damping.cc
  time_step.cc)
target_link_libraries(graindamp_core PUBLIC graindamp_flags graindamp_eigen FFTW3::fftw3)
graindamp_use_deal_ii(graindamp_core)
