# base: what every part uses. Input errors and their exit status, text formatting, the
# scene's parameter tree (deal.II's ParameterHandler underneath), the registry of named
# plugins, the progress line, the step-phase stopwatch and the process's MPI session.
target_sources(graindamp_core PRIVATE
  mpi_session.cc
  parameters.cc
  progress.cc
  stopwatch.cc
  text.cc)
