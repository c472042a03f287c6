// graindamp: granular damping of plate bending vibration.
//
//   graindamp run SCENE [--set "Section/Name=value"]... [--output DIR]
//   graindamp parameters [--json] [--set ...]
//
// Exit status: 0 success, 2 input not accepted, 3 numerical blow-up or an unstable
// coupling (the results are written), 1 anything else.
#include "src/app/cli.h"
#include "src/base/mpi_session.h"

int
main(int argc, char **argv)
{
  const graindamp::MpiSession mpi(argc, argv);
  return graindamp::run_command_line(argc, argv);
}
