#include "src/coupling/run_test_hooks.h"

#include "src/plate/plate_registry.h"

#include <csignal>
#include <cstdlib>

namespace graindamp
{
  namespace
  {
    long
    environment_step(const char *name)
    {
      const char *value = std::getenv(name);
      return value ? std::atol(value) : -1;
    }
  } // namespace

  RunTestHooks
  RunTestHooks::from_environment()
  {
    RunTestHooks hooks;
    hooks.blow_up_step = environment_step("GRAINDAMP_TEST_BLOW_UP_AT_STEP");
    hooks.kill_step    = environment_step("GRAINDAMP_TEST_KILL_AT_STEP");
    hooks.term_step    = environment_step("GRAINDAMP_TEST_TERM_AT_STEP");
    hooks.int_step     = environment_step("GRAINDAMP_TEST_INT_AT_STEP");
    return hooks;
  }

  void
  RunTestHooks::before_checkpoint(const long step) const
  {
    if (step == term_step)
      std::raise(SIGTERM);
    if (step == int_step)
      std::raise(SIGINT);
  }

  void
  RunTestHooks::after_checkpoint(const long step) const
  {
    if (step == kill_step)
      std::raise(SIGKILL);
  }

  void
  RunTestHooks::after_run_step(const long n, PlateModel &plate) const
  {
    if (n == blow_up_step)
      tools_of(plate).make_state_non_finite(plate);
  }
} // namespace graindamp
