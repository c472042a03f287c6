#include "src/base/stopwatch.h"

namespace graindamp::stopwatch
{
  double
  seconds_per_tick()
  {
    static const double rate = [] {
      using Clock         = std::chrono::steady_clock;
      const auto  start   = Clock::now();
      const Ticks first   = now();
      double      elapsed = 0;
      while (elapsed < 0.02)
        elapsed = std::chrono::duration<double>(Clock::now() - start).count();
      const Ticks last = now();
      return last > first ? elapsed / static_cast<double>(last - first) : 1e-9;
    }();
    return rate;
  }
} // namespace graindamp::stopwatch
