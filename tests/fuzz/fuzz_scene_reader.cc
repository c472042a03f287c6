// libFuzzer target of the scene reader: validate_scene (the .prm and .json reader with
// every declared parameter, the sections' cross-checks, the particles' arrangement and
// contact law), under AddressSanitizer and UndefinedBehaviorSanitizer. The first byte of an
// input chooses the format (even: .prm, odd: .json); the rest is the scene file. Every
// input must end in an accepted scene whose numbers are finite or in an InputError that
// names its parameter and what is expected (tests/fuzz/acceptance.h); anything else aborts,
// and libFuzzer keeps the input. It links the core without its command line and the fdtd,
// fem, modal and rigid backends.
//
// Built only with -DGRAINDAMP_FUZZ=ON and a compiler with -fsanitize=fuzzer (clang), in a
// build folder of its own; its seeds are the paper's scene (tests/fuzz/CMakeLists.txt):
//
//   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DGRAINDAMP_FUZZ=ON
//   make -C build-fuzz -j2 fuzz_scene_reader
//   mkdir -p build-fuzz/corpus-scene
//   build-fuzz/tests/fuzz/fuzz_scene_reader -max_total_time=300 -timeout=10 \
//     -rss_limit_mb=4096 build-fuzz/corpus-scene build-fuzz/tests/fuzz/seeds-scene
#include "src/coupling/scene_validation.h"

#include "tests/fuzz/acceptance.h"
#include "tests/fuzz/fuzz_input.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace
{
  // Fails the run (libFuzzer keeps the input) with what is wrong.
  void
  require(const std::string &problem)
  {
    if (problem.empty())
      return;
    std::fprintf(stderr, "fuzz_scene_reader: %s\n", problem.c_str());
    std::abort();
  }
} // namespace

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, const std::size_t size)
{
  using namespace graindamp;
  if (size == 0)
    return 0;
  // Notes on renamed parameters are not wanted at every execution.
  static std::ostringstream silent;
  std::cerr.rdbuf(silent.rdbuf());
  silent.str("");
  const std::string file =
    testing::fuzz_input_file(data[0] % 2 ? "scene.json" : "scene.prm", data + 1, size - 1);
  try
    {
      require(testing::problem_with(validate_scene(file)));
    }
  catch (const InputError &e)
    {
      require(testing::problem_with(e));
    }
  return 0;
}
