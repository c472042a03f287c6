// Cheap timing of the phases of a step (plate, DEM, coupling, output), read dozens of
// times per step. steady_clock may be a system call (in a virtual machine, say); the
// time-stamp counter is one instruction (at a constant rate on CPUs with an invariant
// TSC). On x86 the phases read the TSC, converted to seconds by a rate measured once
// against steady_clock; elsewhere they read steady_clock.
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
