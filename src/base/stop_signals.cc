#include "src/base/stop_signals.h"

#include <signal.h>

#include <csignal>

namespace graindamp
{
  namespace
  {
    volatile std::sig_atomic_t requested = 0;

    extern "C" void
    on_stop_signal(const int signal)
    {
      if (requested != 0)
        {
          // The second: the default action (the process ends by this signal).
          std::signal(signal, SIG_DFL);
          std::raise(signal);
          return;
        }
      requested = signal;
    }
  } // namespace

  void
  install_stop_signal_handlers()
  {
    struct sigaction action = {};
    action.sa_handler       = on_stop_signal;
    sigemptyset(&action.sa_mask);
    // Restarted system calls: a write interrupted by the signal completes.
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
  }

  int
  stop_signal()
  {
    return requested;
  }
} // namespace graindamp
