# coupling: the scene and its loader, the checks of a scene that need no plate
# (scene_validation), the excitation (hammer) and sensors, the time-step choice and the
# warnings about a run, the coupler (the one step sequence of DEM and plate, with
# subcycling) and the run driver that settles, runs and records.
target_sources(graindamp_core PRIVATE
  coupled_simulation.cc
  coupler.cc
  excitation.cc
  run_warnings.cc
  scene.cc
  scene_validation.cc
  sensors.cc
  time_step.cc)
