// The sanitizers' options of the sanitizer build (-DGRAINDAMP_SANITIZE=ON), compiled into
// every executable of that build, so that a test, a spawned `graindamp` and a validation
// script's run all report the same way without ASAN_OPTIONS in the environment (options set
// there are read after these and win).
//
// - exitcode 99: a finding ends the process with a status no graindamp command gives (0, 2,
//   3, 130, 143), so a test of a command's exit status fails on it.
// - LeakSanitizer reads tests/sanitizers/lsan.supp: Open MPI's one-time allocations at
//   MPI_Init, named by library, nothing of graindamp's. Those allocations are made inside
//   Debian's libraries, built without frame pointers, where the fast unwinder stops one frame
//   above malloc (at an address it cannot name): fast_unwind_on_malloc=0 has every
//   allocation's stack taken by the DWARF unwinder, which reaches the library that made it.
// - UndefinedBehaviorSanitizer stops at the first finding (the build also has
//   -fno-sanitize-recover=undefined) and prints the stack.
//
// The runtime looks these functions up in the executable; they must not be instrumented
// themselves (they run before the runtime is ready).
#ifndef GRAINDAMP_SOURCE_DIR
#  error "GRAINDAMP_SOURCE_DIR names the source tree (set by graindamp_flags)"
#endif

#define GRAINDAMP_SANITIZER_OPTIONS_FUNCTION                                                    \
  extern "C"                                                                                    \
    __attribute__((visibility("default"), used, no_sanitize_address, no_sanitize("undefined"))) \
    const char *

GRAINDAMP_SANITIZER_OPTIONS_FUNCTION
__asan_default_options()
{
  return "exitcode=99:detect_leaks=1:check_initialization_order=1:strict_init_order=1:"
         "detect_stack_use_after_return=1:abort_on_error=0:fast_unwind_on_malloc=0";
}

GRAINDAMP_SANITIZER_OPTIONS_FUNCTION
__lsan_default_options()
{
  return "exitcode=99:suppressions=" GRAINDAMP_SOURCE_DIR "/tests/sanitizers/lsan.supp:"
         "print_suppressions=0";
}

GRAINDAMP_SANITIZER_OPTIONS_FUNCTION
__ubsan_default_options()
{
  return "exitcode=99:print_stacktrace=1:halt_on_error=1";
}
