// Initial particles: their species and radii, and their positions on a lattice, in a
// random packing, or from a CSV file (with the velocities, radii and species, if it gives
// them: a particles.csv snapshot of an earlier run).
//
// The radii of each species are drawn from its size distribution (size_distribution.h);
// on a lattice or in a random packing the species and sizes are mixed (their order
// shuffled with Particles/Seed), the lattice's pitch that of the largest particle.
//
// Every arrangement is checked: the particles lie on the plate (inside the container if
// there is one, and at most 100 m above the plate if there is none) and do not overlap. A violation
// is an input error of the Particles parameter at fault; so is a size distribution whose
// particles cannot fit the container.
#pragma once

#include "src/dem/container.h"
#include "src/dem/particle_arrays.h"
#include "src/dem/particle_parameters.h"
#include "src/plate/plate_model.h"

#include <string>
#include <vector>

namespace graindamp
{
  // The particles' initial state: positions, each particle's radius and species (0-based),
  // and the velocities and angular velocities of each (empty: at rest).
  struct ParticleStart
  {
    std::vector<Vec3>   positions;
    std::vector<double> radii;
    std::vector<int>    species;
    std::vector<Vec3>   velocities, spins;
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
  check_arrangement(const std::vector<Vec3>   &positions,
                    const std::vector<double> &radii,
                    const PlateDescription    &plate,
                    const ContainerGeometry   &container,
                    const std::string         &parameter,
                    const std::string         &value,
                    double                     allowed_overlap_m = 0);
} // namespace graindamp
