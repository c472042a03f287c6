#include "src/base/threads.h"

#include <mpi.h>
#include <sched.h>

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <thread>

namespace graindamp::threads
{
  namespace
  {
    int         threads_in_use   = 1;
    std::size_t parallel_from_at = std::numeric_limits<std::size_t>::max();

    // The ranks of this process's node (1 without mpirun, or before MPI is initialised).
    int
    ranks_on_this_node()
    {
      int initialised = 0, finalised = 0;
      MPI_Initialized(&initialised);
      MPI_Finalized(&finalised);
      if (!initialised || finalised)
        return 1;
      MPI_Comm node;
      MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
      int size = 1;
      MPI_Comm_size(node, &size);
      MPI_Comm_free(&node);
      return size;
    }
  } // namespace

  int
  usable_cores()
  {
    cpu_set_t mask;
    CPU_ZERO(&mask);
    if (sched_getaffinity(0, sizeof(mask), &mask) != 0)
      return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return std::max(1, CPU_COUNT(&mask));
  }

  int
  default_count()
  {
    const int node_cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return std::max(1, std::min(usable_cores(), node_cores / ranks_on_this_node()));
  }

  double
  time_factor(const double parallel_share)
  {
    const int threads = std::min(count(), usable_cores());
    return (1 - parallel_share) + parallel_share / threads;
  }

  void
  use(const int count)
  {
    threads_in_use = std::max(1, count);
    if (const char *from = std::getenv("GRAINDAMP_TEST_PARALLEL_FROM"))
      parallel_from_at = std::strtoul(from, nullptr, 10);
  }

  int
  count()
  {
    return threads_in_use;
  }

  std::size_t
  test_parallel_from()
  {
    return parallel_from_at;
  }
} // namespace graindamp::threads
