// How the DEM's parallel loops are split (src/base/parallel_blocks.h): blocks of a fixed
// size, whatever the number of threads, and a loop shorter than parallel_from on the
// calling thread. parallel_from is about where a second thread saves more than its start
// (a few microseconds) by the per-item cost of its loop: validation/bench_threads measures
// both sides.
#pragma once

#include "src/base/parallel_blocks.h"

namespace graindamp::dem_blocks
{
  // Per-particle updates (the leapfrog, the body forces, the velocity estimates, the
  // kinetic and potential energy sums): a few loads and stores per particle.
  constexpr parallel::Blocks particles{1024, 8192};
  // Per-contact work (the contact law, the kinematics, the dissipation): tens to hundreds
  // of flops per contact.
  constexpr parallel::Blocks contacts{256, 4096};
  // Rows of the neighbour list (a particle and its listed partners): the touching test and
  // the force gathering.
  constexpr parallel::Blocks rows{256, 4096};
} // namespace graindamp::dem_blocks
