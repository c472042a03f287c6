# base: what every part uses. Input errors and their exit status, text formatting, CSV
# tables (read and written) and JSON writing, the
# scene's parameter tree (its template printed by deal.II's ParameterHandler, in
# parameter_template.cc), the registry of named plugins, the progress line, the stop signals
# (SIGINT, SIGTERM), the step-phase stopwatch, the process's MPI session, and its threads
# with the parallel loops whose bits do not depend on their number.
# OpenMP runs the blocks of graindamp's parallel loops (parallel_blocks.h, threads.h).
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(graindamp_base PUBLIC OpenMP::OpenMP_CXX)
target_sources(graindamp_base PRIVATE
  csv_table.cc
  json_writer.cc
  mpi_session.cc
  parameter_template.cc
  parameters.cc
  progress.cc
  stop_signals.cc
  stopwatch.cc
  text.cc
  threads.cc)
