// The MPI, PETSc and SLEPc session of a graindamp process.
//
// main() and the test main hold one MpiSession for the whole process: it initialises MPI
// (and, through deal.II's MPI_InitFinalize, PETSc and SLEPc) with one thread per process,
// and finalises them at its end, after every PETSc object has been destroyed (PETSc objects
// are created on MPI_COMM_SELF and owned by objects that die before main() returns).
//
// A process started without mpirun is an MPI singleton. Open MPI then starts a helper
// daemon unless told not to, a daemon start per process (and every test is its own
// process); for a singleton the session asks Open MPI to stay isolated, unless the user's
// environment already says otherwise. OpenMP regions (CHOLMOD's) run on one thread unless
// OMP_NUM_THREADS asks for more.
#pragma once

#include <memory>
#include <string>

namespace dealii::Utilities::MPI
{
  class MPI_InitFinalize;
}

namespace graindamp
{
  class MpiSession
  {
  public:
    MpiSession(int &argc, char **&argv);
    ~MpiSession();
    MpiSession(const MpiSession &) = delete;
    MpiSession &
    operator=(const MpiSession &) = delete;

  private:
    std::unique_ptr<dealii::Utilities::MPI::MPI_InitFinalize> mpi_;
    std::string                                               session_folder_; // "" if none
  };
} // namespace graindamp
