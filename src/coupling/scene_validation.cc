#include "src/coupling/scene_validation.h"

#include "src/coupling/coupled_simulation.h"

namespace graindamp
{
  Scene
  validate_scene(const std::string &scene_file, const std::vector<std::string> &overrides)
  {
    Scene scene = Scene::load(scene_file, overrides);
    // The particles are arranged here only for the arrangement's refusals; the run arranges
    // them again (the same seed gives the same sites).
    create_particles(scene);
    return scene;
  }
} // namespace graindamp
