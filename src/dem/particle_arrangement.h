// Initial particle positions: a lattice, a random packing, or a CSV file.
//
// Every arrangement is checked: the particles lie on the plate (inside the container if
// there is one, and at most 100 m above the plate if there is none) and do not overlap. A violation
// is an input error of the Particles parameter at fault.
#pragma once

#include "src/dem/container.h"
#include "src/dem/particle_arrays.h"
#include "src/dem/particle_parameters.h"
#include "src/plate/plate_model.h"

#include <string>
#include <vector>

namespace graindamp
{
  // `scene_folder` resolves a relative CSV path.
  std::vector<Vec3>
  arrange_particles(const ParticleParameters &particles,
                    const PlateDescription   &plate,
                    const ContainerGeometry  &container,
                    const std::string        &scene_folder);

  // Throws an input error of `parameter` (given as `value`) if two particles overlap or
  // one leaves the region; particle k is named with data row k + 1 of a CSV file.
  void
  check_arrangement(const std::vector<Vec3> &positions,
                    double                   radius,
                    const PlateDescription  &plate,
                    const ContainerGeometry &container,
                    const std::string       &parameter,
                    const std::string       &value);
} // namespace graindamp
