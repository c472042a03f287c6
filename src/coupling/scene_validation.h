// Every check of a scene that does not need its plate built: what `graindamp check` does
// before it builds the plate, and what the readers' fuzz tests call: cheap enough for them
// to call per input.
//
// It reads the scene as Scene::load does (each parameter against its declared range, the
// sections' cross-checks, the excitation's CSV record) and arranges its particles as a run
// does (create_particles: the lattice, random packing or CSV file, the particles' region and
// overlap, the contact law's parts and coefficients), then discards them. What a run refuses
// beyond this needs the plate: the backend's own checks (grid memory, mesh size, modes) and
// the time steps, made by CoupledSimulation's constructor.
#pragma once

#include "src/coupling/scene.h"

#include <string>
#include <vector>

namespace graindamp
{
  // The scene of `scene_file` with its "Section/Name=value" overrides, or an InputError
  // naming the parameter at fault.
  Scene
  validate_scene(const std::string &scene_file, const std::vector<std::string> &overrides = {});
} // namespace graindamp
