// Cheap timing of the phases of a step (plate, DEM, coupling, output). Reading
// steady_clock costs tens of nanoseconds in a virtual machine, dozens of times per step;
// on x86 the phases read the time-stamp counter instead (a few nanoseconds, at a constant
// rate on CPUs with an invariant TSC), converted to seconds by a rate measured once
// against steady_clock. Elsewhere it falls back to steady_clock.
#pragma once

#include <chrono>
#include <cstdint>

#if defined(__x86_64__) || defined(__i386__)
#  include <x86intrin.h>
#endif

namespace graindamp::stopwatch
{
  using Ticks = std::uint64_t;

  inline Ticks
  now()
  {
#if defined(__x86_64__) || defined(__i386__)
    return __rdtsc();
#else
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
#endif
  }

  // Seconds per tick, measured on first use (over about 20 ms).
  double
  seconds_per_tick();

  inline double
  seconds_since(const Ticks start)
  {
    return static_cast<double>(now() - start) * seconds_per_tick();
  }
} // namespace graindamp::stopwatch
