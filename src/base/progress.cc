#include "src/base/progress.h"

#include <unistd.h>

#include <cstdio>

namespace graindamp
{
  Progress::Progress(const long total_steps, const long first_step)
    : enabled_(isatty(fileno(stderr)) != 0)
    , total_(total_steps)
    , start_(Clock::now())
    , last_print_(start_)
    , last_step_(first_step)
  {}

  void
  Progress::print(const long step, const char *phase, const double t)
  {
    const auto   now     = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - last_print_).count();
    if (elapsed < 0.5)
      return;
    const double rate = (step - last_step_) / elapsed;
    const double left = rate > 0 ? (total_ - step) / rate : 0;
    std::fprintf(
      stderr, "\rgraindamp: %-8s t = %+.4f s  %.3g steps/s  %.0f s left   ", phase, t, rate, left);
    std::fflush(stderr);
    last_print_ = now;
    last_step_  = step;
    printed_    = true;
  }

  void
  Progress::finish()
  {
    if (printed_)
      std::fprintf(stderr, "\n");
  }
} // namespace graindamp
