#include "src/base/mpi_session.h"

#include <deal.II/base/mpi.h>

#include <omp.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace graindamp
{
  namespace
  {
    // Open MPI's settings for a singleton (a process not started by mpirun), each only if
    // the environment does not set it already.
    // Open MPI keeps a singleton's session files under /tmp/ompi.<host>.<uid>/, shared by
    // every process of the user: singletons started at the same moment (ctest -j, the
    // tests' discovery during a parallel build) race there, one removing the folder the
    // other is creating, and Open MPI then stops with "A call to mkdir was unable to
    // create ...". Each singleton gets a folder of its own, removed when the session ends.
    std::string
    quiet_singleton()
    {
      if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK"))
        return ""; // started by mpirun: its settings hold
      setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
      setenv("OMPI_MCA_pml", "ob1", 0);
      setenv("OMPI_MCA_btl", "self,vader", 0);
      if (std::getenv("OMPI_MCA_orte_tmpdir_base"))
        return "";
      const std::filesystem::path folder =
        std::filesystem::temp_directory_path() / ("graindamp-mpi-" + std::to_string(getpid()));
      std::error_code error;
      std::filesystem::create_directories(folder, error);
      if (error)
        return "";
      setenv("OMPI_MCA_orte_tmpdir_base", folder.c_str(), 1);
      return folder.string();
    }
  } // namespace

  MpiSession::MpiSession(int &argc, char **&argv)
  {
    session_folder_ = quiet_singleton();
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

  MpiSession::~MpiSession()
  {
    mpi_.reset(); // MPI_Finalize, then the session folder can go
    if (!session_folder_.empty())
      {
        std::error_code error;
        std::filesystem::remove_all(session_folder_, error);
      }
  }
} // namespace graindamp
