// Fuzzing the readers of the files a user gives, in process and deterministic (fixed seeds):
// the scene reader (.prm and .json, from the paper's scene), and the CSV and UFF58 readers (a
// particles arrangement and an excitation record, read through the paper's scene; a measured
// accelerance as CSV and as UFF58), each through the function the program calls
// (validate_scene, read_frequency_responses). Each seed file is mutated (tests/fuzz/mutator.h)
// and written under a UTF-8 path, and every input must end within `time_bound_s`
//   - in an accepted scene or curves whose numbers are finite, or
//   - in an InputError that names its parameter or file and what is expected
// (tests/fuzz/acceptance.h); never in a crash, a hang (the watchdog aborts, naming the
// input), or another exception. Each test prints its counts. A failing input is kept in
// /tmp/graindamp-fuzz-failures/ to be read again.
//
// The libFuzzer targets in tests/fuzz/ run the same readers for longer.
#include "src/base/errors.h"
#include "src/base/text.h"
#include "src/coupling/scene.h"
#include "src/coupling/scene_validation.h"
#include "src/dem/particle_arrangement.h"
#include "src/io/frequency_response_file.h"

#include "tests/cli_harness.h"
#include "tests/fuzz/acceptance.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/fuzz/mutator.h"
#include "tests/fuzz/watchdog.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <streambuf>
#include <tuple>

using namespace graindamp;
using graindamp::testing::problem_with;

namespace
{
  // An input may take this long (they take about a millisecond; the slowest, a particles CSV
  // of a 1 MB line, 0.65 s on a quiet core, and above 1 s with four jobs on the two cores);
  // one that takes the watchdog's limit is a hang, and ends the test program. Both are
  // GRAINDAMP_TEST_TIME_FACTOR times longer in the sanitizer build.
  constexpr double time_bound_s   = 5 * GRAINDAMP_TEST_TIME_FACTOR;
  constexpr double hang_seconds   = 30 * GRAINDAMP_TEST_TIME_FACTOR;
  constexpr int    reported_limit = 10; // failures reported in full per test

  using Clock = std::chrono::steady_clock;

  const std::string paper = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";
  // The same scene in JSON.
  const std::string paper_json_file =
    std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.json";
  const std::filesystem::path failures_folder = "/tmp/graindamp-fuzz-failures";

  // A folder with a UTF-8 name: paths of every input pass through it. In memory (/dev/shm)
  // where there is one: rewriting a file on this machine's disk took 3 ms, the reading 1.
  const std::filesystem::path &
  folder()
  {
    static const graindamp::testing::FuzzFolder base;
    static const std::filesystem::path          f = [] {
      const auto path = base.path / "fuzz-\xC3\xA9t\xC3\xA9-\xE6\x97\xA5";
      std::filesystem::create_directories(path);
      return path;
    }();
    return f;
  }

  void
  write_file(const std::filesystem::path &path, const std::string &text)
  {
    std::ofstream(path, std::ios::binary) << text;
  }

  // stderr's notes (renamed parameters) are not wanted a thousand times over.
  class SilentStderr
  {
  public:
    SilentStderr()
      : old_(std::cerr.rdbuf(sink_.rdbuf()))
    {}
    ~SilentStderr()
    {
      std::cerr.rdbuf(old_);
    }

  private:
    std::ostringstream sink_;
    std::streambuf    *old_;
  };

  // A reader under test: its seed files, the names its inputs are written under (ASCII and
  // UTF-8, in turn), and how to read one: "" or what is wrong with what it accepted.
  struct Reader
  {
    std::string                                         name;
    std::vector<std::string>                            seeds;
    std::vector<std::string>                            file_names;
    std::function<std::string(const std::string &file)> read;
  };

  struct Tally
  {
    long   inputs = 0, accepted = 0, refused = 0, failed = 0;
    double seconds = 0, slowest_s = 0;
  };

  void
  report_failure(const Reader                &reader,
                 const long                   input,
                 const std::string           &description,
                 const std::string           &what,
                 const std::filesystem::path &path,
                 Tally                       &tally)
  {
    if (++tally.failed > reported_limit)
      return;
    std::error_code ignored;
    std::filesystem::create_directories(failures_folder, ignored);
    std::string name = reader.name + "-" + std::to_string(input);
    std::replace(name.begin(), name.end(), ' ', '-');
    const auto kept = failures_folder / (name + path.extension().string());
    std::filesystem::copy_file(path,
                               kept,
                               std::filesystem::copy_options::overwrite_existing,
                               ignored);
    ADD_FAILURE() << reader.name << " input " << input << " (" << description << "): " << what
                  << "\n  the input is kept in " << kept.string();
  }

  // One input: "" and whether it was accepted, or what went wrong.
  std::string
  outcome_of(const Reader &reader, const std::string &file, bool &accepted)
  {
    try
      {
        accepted = true;
        return reader.read(file);
      }
    catch (const InputError &e)
      {
        accepted = false;
        return problem_with(e);
      }
    catch (const std::exception &e)
      {
        return std::string("an exception other than InputError: ") + e.what();
      }
    catch (...)
      {
        return "an exception that is not a std::exception";
      }
  }

  Tally
  fuzz(const Reader &reader, const long inputs, const std::uint64_t seed)
  {
    graindamp::testing::Mutator  mutator(seed);
    graindamp::testing::Watchdog watchdog(hang_seconds, failures_folder);
    const SilentStderr           silent;
    Tally                        tally;
    for (long n = 0; n < inputs; ++n)
      {
        std::string       description;
        const std::string input =
          mutator.mutate(reader.seeds[n % reader.seeds.size()], description);
        const std::string &file = reader.file_names[n % reader.file_names.size()];
        const auto         path = folder() / std::filesystem::u8path(file);
        write_file(path, input);
        watchdog.start(reader.name + " input " + std::to_string(n) + " (" + description + ")",
                       path);
        const auto        start    = Clock::now();
        bool              accepted = false;
        const std::string problem  = outcome_of(reader, file, accepted);
        const double      seconds  = std::chrono::duration<double>(Clock::now() - start).count();
        watchdog.stop();
        ++tally.inputs;
        tally.seconds += seconds;
        tally.slowest_s = std::max(tally.slowest_s, seconds);
        (accepted ? tally.accepted : tally.refused) += problem.empty() ? 1 : 0;
        if (!problem.empty())
          report_failure(reader, n, description, problem, path, tally);
        else if (seconds > time_bound_s)
          report_failure(
            reader, n, description, "took " + format_display(seconds) + " s", path, tally);
      }
    std::printf("FuzzReaders: %s: %ld inputs, %ld accepted, %ld refused, %ld failed; %.2f s "
                "(%.3f ms an input, the slowest %.3f s)\n",
                reader.name.c_str(),
                tally.inputs,
                tally.accepted,
                tally.refused,
                tally.failed,
                tally.seconds,
                1e3 * tally.seconds / std::max(1L, tally.inputs),
                tally.slowest_s);
    return tally;
  }

  void
  expect_fuzzed(const Reader &reader, const long inputs, const std::uint64_t seed)
  {
    const Tally t = fuzz(reader, inputs, seed);
    EXPECT_EQ(t.inputs, inputs);
    EXPECT_EQ(t.failed, 0);
    // Both outcomes occur, or the mutations test one side only.
    EXPECT_GT(t.accepted, inputs / 50) << reader.name;
    EXPECT_GT(t.refused, inputs / 50) << reader.name;
  }

  // ----------------------------------------------------------------------------- seeds

  std::string
  paper_text()
  {
    return graindamp::testing::read_text(paper);
  }

  // The paper's scene as `graindamp parameters --json` prints it (leaves as {"value": ...}).
  std::string
  paper_template_json()
  {
    std::ostringstream out;
    Scene::read_parameters(paper, {})->print_template(out, true);
    return out.str();
  }

  // The paper's 80 particles as a CSV arrangement.
  std::string
  particles_csv()
  {
    const Scene scene = Scene::load(paper);
    std::string csv   = "x_m,y_m,z_m\n";
    for (const Vec3 &p : arrange_particles(scene.particles, scene.plate, scene.container, ""))
      csv += format_number(p.x) + "," + format_number(p.y) + "," + format_number(p.z) + "\n";
    return csv;
  }

  // A Hann pulse of 100 N over 0.2 ms in 21 rows.
  std::string
  excitation_csv()
  {
    std::string csv = "time_s,force_N\n";
    for (int k = 0; k <= 20; ++k)
      csv += format_number(1e-5 * k) + "," +
             format_number(100 * std::pow(std::sin(M_PI * k / 20), 2)) + "\n";
    return csv;
  }

  // An oscillator's accelerance at 40 frequencies as graindamp writes it, and as a
  // measurement in dB and in g with degrees.
  std::vector<std::string>
  accelerance_csvs()
  {
    std::string ours = "frequency_Hz,center_mag_m_s2_N,center_dB,center_phase_rad,force_mag_N_s\n";
    std::string theirs = "frequency_Hz,a_dB,b_mag_g_N,b_phase_deg\n";
    for (int k = 1; k <= 40; ++k)
      {
        const double f = 25.0 * k, r = f / 300;
        const double mag   = r * r / std::hypot(1 - r * r, 0.1 * r),
                     phase = std::atan2(0.1 * r, r * r - 1);
        ours += format_number(f) + "," + format_number(mag) + "," +
                format_number(20 * std::log10(mag)) + "," + format_number(phase) + ",0.02\n";
        theirs += format_number(f) + "," + format_number(20 * std::log10(mag)) + "," +
                  format_number(mag / 9.80665) + "," + format_number(phase * 180 / M_PI) + "\n";
      }
    return {ours, theirs};
  }

  // Datasets 58 (records 1 to 12): an accelerance, complex double on even frequencies, and a
  // mobility, real single on uneven ones, after a dataset 58 of another function type.
  std::string
  uff58(const bool even, const int function_type, const int kind, const char *units)
  {
    char        line[200];
    std::string s = "    -1\n    58\nmeasured point\nNONE\n16-Dec-26 12:00:00\nNONE\nNONE\n";
    std::snprintf(line,
                  sizeof line,
                  "%5i%10i%5i%10i %10s%10i%4i %10s%10i%4i\n",
                  function_type,
                  1,
                  1,
                  0,
                  "NONE",
                  3,
                  3,
                  "NONE",
                  1,
                  3);
    s += line;
    std::snprintf(line,
                  sizeof line,
                  "%10i%10i%10i%13.5e%13.5e%13.5e\n",
                  even ? 6 : 2,
                  12,
                  even ? 1 : 0,
                  even ? 20.0 : 0.0,
                  even ? 20.0 : 0.0,
                  0.0);
    s += line;
    for (const auto &[k, label, u] : {std::tuple{18, "Frequency", "Hz"},
                                      std::tuple{kind, "Response", units},
                                      std::tuple{13, "Force", "N"},
                                      std::tuple{0, "NONE", "NONE"}})
      {
        std::snprintf(line, sizeof line, "%10i%5i%5i%5i %-20s %-20s\n", k, 0, 0, 0, label, u);
        s += line;
      }
    for (int p = 0; p < 12; ++p)
      {
        const double f = 20.0 * (p + 1), value = 1.0 / (1 + p);
        if (even)
          std::snprintf(line, sizeof line, "%20.11e%20.11e\n", value, -0.5 * value);
        else
          std::snprintf(line, sizeof line, "%13.5e%13.5e\n", f, value);
        s += line;
      }
    return s + "    -1\n";
  }

  // ---------------------------------------------------------------------------- readers

  const std::vector<std::string> scene_names = {"scene.prm", "sc\xC3\xA8ne-\xE6\x97\xA5.prm"};

  std::string
  read_scene(const std::string &file, const std::vector<std::string> &overrides = {})
  {
    return problem_with(
      validate_scene((folder() / std::filesystem::u8path(file)).string(), overrides));
  }

  // A CSV file that the paper's scene names (relative to its folder) through `parameter`.
  std::string
  read_through_scene(const std::string       &parameter,
                     const std::string       &file,
                     std::vector<std::string> overrides)
  {
    static const std::string scene = [] {
      write_file(folder() / std::filesystem::u8path(scene_names[1]), paper_text());
      return scene_names[1];
    }();
    overrides.push_back(parameter + "=" + file);
    return read_scene(scene, overrides);
  }

  std::string
  read_curves(const std::string &file)
  {
    return problem_with(
      read_frequency_responses((folder() / std::filesystem::u8path(file)).string(), "OTHER"));
  }
} // namespace

TEST(FuzzReaders, ScenePrm)
{
  expect_fuzzed(
    {"scene .prm", {paper_text()}, scene_names, [](const std::string &f) { return read_scene(f); }},
    3000,
    1);
}

TEST(FuzzReaders, SceneJson)
{
  expect_fuzzed({"scene .json",
                 {graindamp::testing::read_text(paper_json_file), paper_template_json()},
                 {"scene.json", "sc\xC3\xA8ne-\xE6\x97\xA5.json"},
                 [](const std::string &f) { return read_scene(f); }},
                2500,
                2);
}

TEST(FuzzReaders, ParticlesCsv)
{
  expect_fuzzed({"particles CSV",
                 {particles_csv()},
                 {"particles.csv", "particules-\xC3\xA9t\xC3\xA9.csv"},
                 [](const std::string &f) {
                   return read_through_scene("Particles/Arrangement", f, {"Particles/Count=0"});
                 }},
                1500,
                3);
}

TEST(FuzzReaders, ExcitationCsv)
{
  long n = 0;
  expect_fuzzed({"excitation CSV",
                 {excitation_csv()},
                 {"force.csv", "kraft-\xC3\xBC.csv"},
                 [&n](const std::string &f) {
                   // Every other record scaled to the peak force.
                   const std::string scaled = ++n % 2 ? "true" : "false";
                   return read_through_scene("Excitation/Shape",
                                             f,
                                             {"Excitation/Scale to peak force=" + scaled});
                 }},
                1500,
                4);
}

TEST(FuzzReaders, AccelerancesCsv)
{
  expect_fuzzed({"accelerance CSV",
                 accelerance_csvs(),
                 {"measured.csv", "mesur\xC3\xA9-\xE6\x97\xA5.csv"},
                 read_curves},
                1500,
                5);
}

TEST(FuzzReaders, Uff58)
{
  expect_fuzzed({"UFF58",
                 {uff58(true, 4, 12, "m/s^2"),
                  uff58(false, 1, 12, "g") + uff58(false, 4, 11, "m/s")},
                 {"measured.uff", "mesur\xC3\xA9-\xE6\x97\xA5.unv"},
                 read_curves},
                1500,
                6);
}

TEST(FuzzReaders, TheSeedsAreAccepted)
{
  // Unmutated, every seed reads: the mutations start from valid files.
  EXPECT_EQ(problem_with(Scene::load(paper)), "");
  const auto full = folder() / "seed-template.json";
  write_file(full, paper_template_json());
  const auto from_prm = Scene::read_parameters(paper, {})->values();
  EXPECT_EQ(Scene::read_parameters(paper_json_file, {})->values(), from_prm)
    << "validation/scenes/paper.json is the paper's scene";
  EXPECT_EQ(Scene::read_parameters(full.string(), {})->values(), from_prm);
  write_file(folder() / "seed-particles.csv", particles_csv());
  EXPECT_EQ(
    read_through_scene("Particles/Arrangement", "seed-particles.csv", {"Particles/Count=0"}), "");
  write_file(folder() / "seed-force.csv", excitation_csv());
  EXPECT_EQ(read_through_scene("Excitation/Shape", "seed-force.csv", {}), "");
  for (const std::string &csv : accelerance_csvs())
    {
      write_file(folder() / "seed.csv", csv);
      EXPECT_EQ(read_curves("seed.csv"), "");
    }
  write_file(folder() / "seed.uff", uff58(true, 4, 12, "m/s^2") + uff58(false, 4, 11, "m/s"));
  EXPECT_EQ(read_curves("seed.uff"), "");
}
