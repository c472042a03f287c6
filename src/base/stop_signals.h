// SIGINT (Ctrl-C) and SIGTERM ask a run to stop: the handler only sets a flag (all a
// signal handler may safely do), which the run's loop reads once per plate step; it then
// writes a checkpoint and returns, and the program exits with 128 + the signal's number
// (130 for SIGINT, 143 for SIGTERM), as a shell reports a process the signal ended.
// A second signal before the loop has stopped ends the process at once (the handler gives
// the signal back its default action and raises it again): a run stuck before its loop
// can still be stopped.
#pragma once

namespace graindamp
{
  // Installs the handler for SIGINT and SIGTERM (after MPI and PETSc, which install
  // handlers of their own).
  void
  install_stop_signal_handlers();
  // The signal that asked the run to stop, 0 if none.
  int
  stop_signal();
} // namespace graindamp
