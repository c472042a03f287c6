// Initial particle positions: a lattice, a random packing, or a CSV file (with the
// velocities, if it gives them: a particles.csv snapshot of an earlier run).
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
  // The particles' initial state: positions, and the velocities and angular velocities of
  // each (empty: at rest).
  struct ParticleStart
  {
    std::vector<Vec3> positions, velocities, spins;
  };

  // A CSV arrangement may overlap by up to this fraction of the radius, as the contacts of
  // a settled bed do (a particles.csv snapshot of one).
  constexpr double settled_overlap_fraction = 0.01;

  // `scene_folder` resolves a relative CSV path.
  ParticleStart
  start_particles(const ParticleParameters &particles,
                  const PlateDescription   &plate,
                  const ContainerGeometry  &container,
                  const std::string        &scene_folder);
  // The positions alone.
  std::vector<Vec3>
  arrange_particles(const ParticleParameters &particles,
                    const PlateDescription   &plate,
                    const ContainerGeometry  &container,
                    const std::string        &scene_folder);

  // Throws an input error of `parameter` (given as `value`) if two particles overlap by
  // more than `allowed_overlap_m`, or one leaves the region by more; particle k is named with
  // data row k + 1 of a CSV file.
  void
  check_arrangement(const std::vector<Vec3> &positions,
                    double                   radius,
                    const PlateDescription  &plate,
                    const ContainerGeometry &container,
                    const std::string       &parameter,
                    const std::string       &value,
                    double                   allowed_overlap_m = 0);
} // namespace graindamp
