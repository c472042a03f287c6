// The bare `fdtd` plate's update rate, for the benchmarks (bench_fdtd, bench_threads):
// grid-point updates per second over `steps` steps of a plate struck once at (0.25, 0.25)
// m and then left to ring, with no loads.
#pragma once

#include "fdtd/fdtd_plate.h"

#include <chrono>

namespace graindamp::bench
{
  inline double
  bare_fdtd_rate(const PlateDescription &plate,
                 const double            spacing_m,
                 const double            dt_s,
                 const long              steps)
  {
    FdtdPlate fdtd(plate, spacing_m);
    fdtd.initialize(dt_s, 0);
    fdtd.advance(fdtd.loads_at({{0.25, 0.25}}, {1.0}));
    const PlateLoads none;
    const auto       start = std::chrono::steady_clock::now();
    for (long n = 0; n < steps; ++n)
      fdtd.advance(none);
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return double(fdtd.grid().size()) * steps / seconds;
  }
} // namespace graindamp::bench
