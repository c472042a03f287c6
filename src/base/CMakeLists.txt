# base: what every part uses. Input errors and their exit status, text formatting, the
# scene's parameter tree (deal.II's ParameterHandler underneath), the registry of named
# plugins, the progress line and the step-phase stopwatch.
target_sources(graindamp_core PRIVATE
  parameters.cc
  progress.cc
  stopwatch.cc
  text.cc)
