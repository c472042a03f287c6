#include "src/base/mpi_session.h"

#include <deal.II/base/mpi.h>

#include <omp.h>

#include <cstdlib>

namespace graindamp
{
  namespace
  {
    // Open MPI's settings for a singleton (a process not started by mpirun), each only if
    // the environment does not set it already.
    void
    quiet_singleton()
    {
      if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK"))
        return; // started by mpirun: its settings hold
      setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
      setenv("OMPI_MCA_pml", "ob1", 0);
      setenv("OMPI_MCA_btl", "self,vader", 0);
    }
  } // namespace

  MpiSession::MpiSession(int &argc, char **&argv)
  {
    quiet_singleton();
    // One thread per process (deal.II's task scheduler included).
    mpi_ = std::make_unique<dealii::Utilities::MPI::MPI_InitFinalize>(argc, argv, 1);
    // Debian's CHOLMOD runs parts of its factorisation on a team of 4 OpenMP threads (a
    // num_threads clause compiled in, which OMP_NUM_THREADS does not limit); with no active
    // parallel level allowed, every OpenMP region runs on one thread. A user who sets
    // OMP_NUM_THREADS above 1 asks for threads and gets them.
    const char *threads = std::getenv("OMP_NUM_THREADS");
    if (!threads || std::atoi(threads) <= 1)
      omp_set_max_active_levels(0);
  }

  MpiSession::~MpiSession() = default;
} // namespace graindamp
