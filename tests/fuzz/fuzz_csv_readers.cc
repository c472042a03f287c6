// libFuzzer target of the CSV and UFF58 readers: a particles arrangement (read_csv_table and
// check_arrangement through arrange_particles), an excitation record (through
// Excitation::parse_parameters), a measured accelerance as CSV and as UFF58
// (frequency_response_file.cc), under AddressSanitizer and UndefinedBehaviorSanitizer. The
// first byte of an input chooses the reader (its value modulo 4, in that order); the rest is
// the file. Every input must end in an accepted result whose numbers are finite or in an
// InputError that names its parameter or file and what is expected (tests/fuzz/acceptance.h);
// anything else aborts, and libFuzzer keeps the input. It links only the readers' own
// sources (no deal.II, PETSc or MPI).
//
// Built only with -DGRAINDAMP_FUZZ=ON and a compiler with -fsanitize=fuzzer (clang), in a
// build folder of its own; tests/fuzz/CMakeLists.txt writes its seeds (a few rows of each
// format):
//
//   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DGRAINDAMP_FUZZ=ON
//   make -C build-fuzz -j2 fuzz_csv_readers
//   mkdir -p build-fuzz/corpus-csv
//   build-fuzz/tests/fuzz/fuzz_csv_readers -max_total_time=300 -timeout=10 \
//     build-fuzz/corpus-csv build-fuzz/tests/fuzz/seeds-csv
#include "src/coupling/excitation.h"
#include "src/dem/particle_arrangement.h"
#include "src/io/frequency_response_file.h"

#include "tests/fuzz/acceptance.h"
#include "tests/fuzz/fuzz_input.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace
{
  using namespace graindamp;

  void
  require(const std::string &problem)
  {
    if (problem.empty())
      return;
    std::fprintf(stderr, "fuzz_csv_readers: %s\n", problem.c_str());
    std::abort();
  }

  // The paper's plate and container (the defaults and a 0.1 m box of height 0.1 m).
  const PlateDescription  plate;
  const ContainerGeometry container{true, 0.2, 0.3, 0.2, 0.3, 0.1};

  std::string
  read_particles(const std::string &file)
  {
    ParticleParameters particles;
    particles.arrangement = file;
    particles.count       = 0;
    for (const Vec3 &p : arrange_particles(particles, plate, container, ""))
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        return "a particle position is not finite";
    return "";
  }

  std::string
  read_excitation(const std::string &file, const bool scaled)
  {
    ParameterSet parameters;
    Excitation::declare_parameters(parameters.section("Excitation"));
    parameters.set("Excitation/Shape", file);
    parameters.set("Excitation/Scale to peak force", scaled ? "true" : "false");
    return testing::problem_with_excitation(
      Excitation::parse_parameters(parameters.section("Excitation"), plate, ""));
  }

  std::string
  read(const unsigned      selector,
       const std::string  &prefix,
       const std::uint8_t *data,
       std::size_t         size)
  {
    switch (selector % 4)
      {
        case 0:
          return read_particles(testing::fuzz_input_file(prefix + "particles.csv", data, size));
        case 1:
          return read_excitation(testing::fuzz_input_file(prefix + "force.csv", data, size),
                                 selector & 4);
        case 2:
          return testing::problem_with(read_frequency_response_csv(
            testing::fuzz_input_file(prefix + "measured.csv", data, size), "OTHER"));
        default:
          return testing::problem_with(
            read_uff58(testing::fuzz_input_file(prefix + "measured.uff", data, size), "OTHER"));
      }
  }
} // namespace

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, const std::size_t size)
{
  if (size == 0)
    return 0;
  // Every other input under a UTF-8 file name.
  const std::string prefix = data[0] & 8 ? "\xC3\xA9t\xC3\xA9-" : "";
  try
    {
      require(read(data[0], prefix, data + 1, size - 1));
    }
  catch (const InputError &e)
    {
      require(testing::problem_with(e));
    }
  return 0;
}
