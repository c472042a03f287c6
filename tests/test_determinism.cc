// The same scene gives bit-identical outputs on every run, on every backend: the paper's
// scene, shortened (20 ms of settling, 10 ms of run, a particle snapshot every 2 ms), run
// twice. timeseries.csv, accelerance.csv and particles.csv must be equal byte for byte,
// and so must the physical figures of summary.json (energy, steps, contacts: its wall
// times and memory are the machine's, not the run's). The runs of a backend are in
// separate processes, so that nothing carries over between them but the mode cache, and
// `modal`'s second run reads the modes its first wrote (as a user's second run would).
#include "src/plate/plate_registry.h"

#include "tests/cli_harness.h"
#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

using graindamp::testing::read_text;
using graindamp::testing::run_graindamp;

namespace
{
  std::string
  run_into(const std::string           &backend,
           const std::filesystem::path &folder,
           const std::string           &environment = "")
  {
    const auto outcome =
      run_graindamp("run " + std::string(GRAINDAMP_SOURCE_DIR) +
                      "/validation/scenes/paper.prm --output " + folder.string() +
                      " --set Backend/Type=" + backend + " --set 'Simulation/Settling time=0.02'" +
                      " --set 'Simulation/End time=0.01' --set 'Output/Particle interval=0.002'" +
                      " --set Output/Plots=false",
                    "XDG_CACHE_HOME=" + (folder.parent_path() / "cache").string() + " " +
                      environment);
    EXPECT_EQ(outcome.status, 0) << outcome.output;
    return outcome.output;
  }

  // The values of the summary's physical figures, in order.
  std::string
  physical_figures(const std::string &summary)
  {
    const std::regex figure("\"(steps|settle_steps|time_step_s|plate_time_step_s|\\w+_J|"
                            "balance_error|particles_lost|max_overlap_m|"
                            "particle_\\w+_(mean|max))\": ([^,\\n]+)");
    std::string      figures;
    for (auto m = std::sregex_iterator(summary.begin(), summary.end(), figure);
         m != std::sregex_iterator();
         ++m)
      figures += (*m)[1].str() + "=" + (*m)[3].str() + "\n";
    return figures;
  }
} // namespace

class Determinism : public ::testing::TestWithParam<std::string>
{};

TEST_P(Determinism, TheSameSceneGivesBitIdenticalOutputs)
{
  const std::string backend = GetParam();
  const auto        root    = graindamp::testing::scratch_folder() / ("determinism-" + backend);
  std::filesystem::remove_all(root);
  run_into(backend, root / "first");
  run_into(backend, root / "second");
  for (const char *file : {"timeseries.csv", "accelerance.csv", "particles.csv"})
    {
      const std::string a = read_text((root / "first" / file).string()),
                        b = read_text((root / "second" / file).string());
      if (!graindamp::PlateRegistry::instance().find(backend, "Backend/Type").traits.deforms &&
          std::string(file) == "accelerance.csv")
        continue; // a floor that does not deform writes none
      EXPECT_FALSE(a.empty()) << file;
      EXPECT_TRUE(a == b) << backend << ": " << file << " differs between two runs";
    }
  const std::string a = physical_figures(read_text((root / "first" / "summary.json").string()));
  const std::string b = physical_figures(read_text((root / "second" / "summary.json").string()));
  EXPECT_NE(a.find("balance_error="), std::string::npos) << a;
  EXPECT_EQ(a, b);
}

INSTANTIATE_TEST_SUITE_P(EveryBackend,
                         Determinism,
                         ::testing::ValuesIn(graindamp::registered_backends()),
                         [](const auto &test_info) { return test_info.param; });

TEST(ModeCache, TheFirstStoredEntryIsWhatEveryLaterRunReads)
{
  // A modal run solves the modes and stores them; a run that asks for more modes of the same
  // plate (a higher cut-off) solves a larger set; two more processes solve the same plate as
  // if the entry were not there yet (as processes that start together do) and store the same
  // key; then a run reads the cache. The entry is the first one's, byte for byte (the larger
  // set is stored beside it), and every run of the first's request, the two that solved
  // included, gives the first run's bits. (Rewritten by the larger set, the entry's leading
  // modes differed from the first solve's in the last bits, and so did the next run.)
  const auto root = graindamp::testing::scratch_folder() / "mode-cache-first-entry";
  std::filesystem::remove_all(root);
  run_into("modal", root / "first");
  std::vector<std::filesystem::path> entries;
  for (const auto &e : std::filesystem::recursive_directory_iterator(root / "cache"))
    if (e.path().extension() == ".modes")
      entries.push_back(e.path());
  ASSERT_EQ(entries.size(), 1u);
  const std::string stored = read_text(entries[0].string());
  const auto        wider  = run_graindamp(
    "run " + std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm --output " +
      (root / "wider").string() +
      " --set Backend/Type=modal --set 'Backend/Modal/Cutoff factor=6' --set 'Simulation/End "
              "time=0.001' --set 'Simulation/Settling time=0' --set Output/Plots=false",
    "XDG_CACHE_HOME=" + (root / "cache").string());
  ASSERT_EQ(wider.status, 0) << wider.output;
  const std::string solve = "GRAINDAMP_TEST_SOLVE_AS_IF_UNCACHED=1";
  run_into("modal", root / "solved-again-1", solve);
  run_into("modal", root / "solved-again-2", solve);
  run_into("modal", root / "after");
  EXPECT_TRUE(read_text(entries[0].string()) == stored) << "the cache entry was rewritten";
  const auto same = [&](const std::string &run) {
    for (const char *file : {"timeseries.csv", "accelerance.csv", "particles.csv"})
      EXPECT_TRUE(read_text((root / "first" / file).string()) ==
                  read_text((root / run / file).string()))
        << run << ": " << file << " differs from the first run's";
    EXPECT_EQ(physical_figures(read_text((root / "first" / "summary.json").string())),
              physical_figures(read_text((root / run / "summary.json").string())))
      << run;
  };
  for (const char *run : {"solved-again-1", "solved-again-2", "after"})
    same(run);
}
