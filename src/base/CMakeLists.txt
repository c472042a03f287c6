# base: what every part uses. Input errors and their exit status, text formatting, CSV
# tables (read and written) and JSON writing, the
# scene's parameter tree (its template printed by deal.II's ParameterHandler, in
# parameter_template.cc), the registry of named plugins, the progress line, the stop signals
# (SIGINT, SIGTERM), the step-phase stopwatch and the process's MPI session.
find_package(OpenMP REQUIRED COMPONENTS CXX)
# mpi_session.cc alone sets OpenMP's limits (the rest of the core uses -fopenmp-simd only).
set_source_files_properties(mpi_session.cc PROPERTIES COMPILE_OPTIONS "${OpenMP_CXX_FLAGS}")
target_link_libraries(graindamp_base PUBLIC ${OpenMP_CXX_LIBRARIES})
target_sources(graindamp_base PRIVATE
  csv_table.cc
  json_writer.cc
  mpi_session.cc
  parameter_template.cc
  parameters.cc
  progress.cc
  stop_signals.cc
  stopwatch.cc
  text.cc)
