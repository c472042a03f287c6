# app: the command line (`graindamp run`, `check`, `modes`, `parameters`); main.cc is the
# executable's entry point, built by the top-level CMakeLists.txt.
target_sources(graindamp_app PRIVATE
  bare_plate_response.cc
  check_command.cc
  cli.cc
  compare_command.cc
  ensemble_command.cc
  ensemble_group.cc
  member_runs.cc
  results_writer.cc
  sweep_command.cc
  validate_command.cc
  modes_command.cc)
