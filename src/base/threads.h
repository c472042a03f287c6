// How many threads one scene runs on: chosen once per process (the command line's
// --threads, or the default), before anything runs, and never part of a result: every
// parallel loop of graindamp splits its work into blocks fixed by the loop's size alone
// (parallel_blocks.h), so that the bits do not depend on the count.
//
// The default is the cores the process may run on (its affinity mask); under mpirun, the
// node's cores divided by the ranks on it, so that ranks x threads never oversubscribe.
// The threads are OpenMP's. deal.II stays on one thread (MpiSession): its vector
// reductions split a vector by the number of threads, so their bits would depend on it.
#pragma once

#include <cstddef>

namespace graindamp::threads
{
  // The cores this process may run on (its affinity mask).
  int
  usable_cores();
  // The default count for this process (at least 1).
  int
  default_count();
  // Use `count` threads from now on (1 to the cores of the machine times 4).
  void
  use(int count);
  // The count in use: 1 until use() is called.
  int
  count();
  // The wall time on count() threads (at most the cores the process may run on) of work
  // whose share `parallel_share` runs in parallel, against one thread's: Amdahl's
  // (1 - p) + p / T.
  double
  time_factor(double parallel_share);
  // The tests' way to run every parallel loop in parallel, however short: the environment's
  // GRAINDAMP_TEST_PARALLEL_FROM (items), read by use(); the largest size_t without it.
  std::size_t
  test_parallel_from();
} // namespace graindamp::threads
