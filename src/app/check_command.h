// `graindamp check SCENE [--set "Section/Name=value"]... [--output DIR]`:
// reads and validates a scene with every refusal `graindamp run` makes before it runs, and
// runs nothing (no results folder, no settling, no stepping): what to call before submitting
// a long job.
//
// The scene goes through validate_scene (src/coupling/scene_validation.h) and then through
// CoupledSimulation's constructor, as a run's does: the plate is built as the run would build
// it (fem assembles its matrices; modal computes its modes, or reads them from its cache and
// stores them there) and the time steps are chosen. The results folder is not made; it is
// refused, as run refuses it, if it could not be made and written.
#pragma once

#include <string>
#include <vector>

namespace graindamp
{
  struct CheckOptions
  {
    std::string              scene, output; // output "" = Output/Directory or results/<scene>
    std::vector<std::string> overrides;
  };

  // Prints a summary (backend, particles, time steps and what limited them, plate steps,
  // warnings) and returns 0; a refusal is an InputError, as in `run`.
  int
  run_check_command(const CheckOptions &options);
} // namespace graindamp
