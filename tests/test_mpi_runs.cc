// `mpirun -np 2 graindamp ensemble|sweep`: the runs spread over two ranks, rank 0 gathers and
// writes, and the files are those of one process: the same bytes (but the wall times).
// Registered with PROCESSORS 2 (tests/CMakeLists.txt). Open MPI refuses to start as root
// unless asked twice: the test asks (CI runs as root).
#include "tests/cli_harness.h"
#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

using graindamp::testing::read_text;
using graindamp::testing::run_graindamp;
using graindamp::testing::scratch_path;

namespace
{
  const std::string  scene = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";
  const std::string &small = graindamp::testing::small_coupled_fdtd;

  // This test is itself an MPI process (a singleton): Open MPI's variables in its
  // environment would make the mpirun it starts take itself for a part of this job, and
  // stop without a word. mpirun starts from an environment without them.
  void
  forget_this_mpi_job()
  {
    std::vector<std::string> names;
    for (char **v = environ; *v; ++v)
      {
        const std::string entry(*v), name = entry.substr(0, entry.find('='));
        for (const char *prefix : {"OMPI_", "PMIX_", "OPAL_", "ORTE_"})
          if (name.rfind(prefix, 0) == 0)
            names.push_back(name);
      }
    for (const auto &name : names)
      unsetenv(name.c_str());
  }

  graindamp::testing::Outcome
  on_two_ranks(const std::string &arguments)
  {
    forget_this_mpi_job();
    // A time-out: a rank left waiting in a collective call fails the test instead of
    // hanging it.
    const std::string command = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
                                "timeout 300 " +
                                std::string(GRAINDAMP_MPIEXEC) + " --oversubscribe -np 2 " +
                                GRAINDAMP_EXECUTABLE + " " + arguments + " 2>&1";
    auto outcome   = graindamp::testing::run_command(command);
    outcome.output = "$ " + command + "\n" + outcome.output;
    return outcome;
  }

  // The text without its wall times: ensemble.json's figure and ensemble.csv's last column.
  std::string
  without_wall_times(const std::string &text)
  {
    const std::regex figure("\"wall_time_s\": \\{[^}]*\\}"), column(",[^,\n]*\n");
    return std::regex_replace(std::regex_replace(text, figure, ""), column, "\n");
  }
} // namespace

TEST(MpiRuns, SlowTwoRanksWriteWhatOneProcessWrites)
{
  const std::string one = scratch_path("one"), two = scratch_path("two");
  const std::string args = "ensemble " + scene + " --members 3" + small;
  const auto        a    = run_graindamp(args + " --output " + one);
  ASSERT_EQ(a.status, 0) << a.output;
  const auto b = on_two_ranks(args + " --output " + two);
  ASSERT_EQ(b.status, 0) << b.output;
  // Both ranks ran members.
  EXPECT_NE(b.output.find("(rank 1): ok"), std::string::npos) << b.output;
  EXPECT_NE(b.output.find("(rank 0): ok"), std::string::npos) << b.output;
  for (const char *file : {"/accelerance.csv",
                           "/member-01/timeseries.csv",
                           "/member-02/accelerance.csv",
                           "/member-03/accelerance.csv",
                           "/bare-plate/accelerance.csv"})
    EXPECT_EQ(read_text(two + file), read_text(one + file)) << file;
  for (const char *file : {"/ensemble.json", "/ensemble.csv"})
    EXPECT_EQ(without_wall_times(read_text(two + file)), without_wall_times(read_text(one + file)))
      << file;
}

TEST(MpiRuns, SlowASweepOnTwoRanksWritesWhatOneProcessWrites)
{
  const std::string one = scratch_path("sweep-one"), two = scratch_path("sweep-two");
  const std::string args =
    "sweep " + scene + " --over \"Excitation/Peak force=50,200\" --members 2" + small;
  const auto a = run_graindamp(args + " --output " + one);
  ASSERT_EQ(a.status, 0) << a.output;
  const auto b = on_two_ranks(args + " --output " + two);
  ASSERT_EQ(b.status, 0) << b.output;
  EXPECT_EQ(read_text(two + "/sweep.csv"), read_text(one + "/sweep.csv"));
  EXPECT_EQ(read_text(two + "/sweep.json"), read_text(one + "/sweep.json"));
  EXPECT_EQ(read_text(two + "/peak-force-200/accelerance.csv"),
            read_text(one + "/peak-force-200/accelerance.csv"));
}

TEST(MpiRuns, ACommandOfOneRunRefusesMoreRanksOnce)
{
  const auto o = on_two_ranks("run " + scene + " --output " + scratch_path("run-on-two"));
  EXPECT_EQ(o.status, 2) << o.output;
  const std::string refusal = "mpirun -np = '2' is not accepted";
  const auto        first   = o.output.find(refusal);
  ASSERT_NE(first, std::string::npos) << o.output;
  // Said by rank 0 alone.
  EXPECT_EQ(o.output.find(refusal, first + 1), std::string::npos) << o.output;
  EXPECT_FALSE(std::filesystem::exists(scratch_path("run-on-two")));
}

// Rank 0 makes the output folder for all: when it cannot, every rank refuses (exit 2, said
// once) instead of the others waiting for it for ever.
TEST(MpiRuns, AnOutputFolderThatCannotBeMadeStopsEveryRank)
{
  const std::string file = scratch_path("a-file");
  std::ofstream(file) << "not a folder\n";
  const auto o =
    on_two_ranks("ensemble " + scene + " --members 2" + small + " --output " + file + "/ensemble");
  EXPECT_EQ(o.status, 2) << o.output;
  const auto first = o.output.find("--output");
  ASSERT_NE(first, std::string::npos) << o.output;
}
