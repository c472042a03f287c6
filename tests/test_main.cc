// The main of every test program: GoogleTest inside the process's MPI session (MPI, PETSc
// and SLEPc initialised once, finalised after the last test).
#include "src/base/mpi_session.h"

#include <gtest/gtest.h>

int
main(int argc, char **argv)
{
  const graindamp::MpiSession mpi(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
