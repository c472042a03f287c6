# coupling: the scene and its loader, the checks of a scene that need no plate
# (scene_validation), the excitation (hammer) and sensors, the time-step choice and the
# warnings about a run, the coupler (the one step sequence of DEM and plate, with
# subcycling), the run driver that settles and runs, with its parts (refusals, records,
# snapshots, checkpoints, test hooks)
# (checkpoint.cc names the build that writes one: generated/build_version.h).
target_sources(graindamp_coupling PRIVATE
  backend_choice.cc
  checkpoint.cc
  coupled_simulation.cc
  coupler.cc
  coupling_check.cc
  excitation.cc
  run_checkpoints.cc
  run_recorder.cc
  run_refusals.cc
  run_snapshots.cc
  run_test_hooks.cc
  run_warnings.cc
  scene.cc
  scene_validation.cc
  sensors.cc
  time_step.cc)
add_dependencies(graindamp_coupling graindamp_build_version)
target_include_directories(graindamp_coupling PRIVATE ${CMAKE_BINARY_DIR})
