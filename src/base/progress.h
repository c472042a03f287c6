// A progress line on stderr (simulated time, steps per second, time left), shown only
// when stderr is a terminal.
#pragma once

#include <chrono>

namespace graindamp
{
  class Progress
  {
  public:
    // From step `first_step` (a run resumed from a checkpoint) to total_steps.
    explicit Progress(long total_steps, long first_step = 0);
    // Cheap enough to call every step: looks at the clock every few thousand steps.
    void
    update(long step, const char *phase, double simulated_time_s)
    {
      if (enabled_ && (step & 4095) == 0)
        print(step, phase, simulated_time_s);
    }
    void
    finish();

  private:
    void
    print(long step, const char *phase, double simulated_time_s);

    using Clock = std::chrono::steady_clock;
    bool              enabled_;
    long              total_;
    Clock::time_point start_, last_print_;
    long              last_step_ = 0;
    bool              printed_   = false;
  };
} // namespace graindamp
