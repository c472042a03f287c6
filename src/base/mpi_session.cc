#include "src/base/mpi_session.h"

#include <deal.II/base/mpi.h>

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
  }

  MpiSession::~MpiSession() = default;
} // namespace graindamp
