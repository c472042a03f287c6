// Checkpoints and `graindamp run SCENE --resume DIR`, through the program itself, on the
// paper's scene shortened (validation/scenes/paper.prm, 0.01 s of settling, 0.005 s of run,
// a checkpoint every 1 ms, particle snapshots every 1 ms), on every backend:
//   KilledInTheRunResumesBitIdentical      killed hard (SIGKILL) in the run, after a
//                                          checkpoint, then resumed;
//   StoppedBySigtermInSettlingResumesBitIdentical  SIGTERM during settling: the checkpoint
//                                          of that very step, exit status 143, the command
//                                          to continue printed; then resumed;
// each against the uninterrupted run: timeseries.csv, accelerance.csv, particles.csv and
// summary.json's physical figures (steps, energy, contacts, records) byte for byte. And on
// the rigid floor (the quickest):
//   ACheckpointOfAnotherSceneOrBuildIsRefused   (the checkpoint of a SIGINT, exit status
//                                          130) another --set, a tampered build name, a
//                                          folder without a checkpoint: exit status 2,
//                                          the reason named;
//   AKillDuringACheckpointLeavesThePreviousOne  killed between the complete temporary file
//                                          and its rename: the previous checkpoint is
//                                          still there and continues the run bit for bit;
//   TheComparisonSeesADifference           the comparison itself fails on a run of a
//                                          slightly different scene.
#include "src/plate/plate_registry.h"

#include "tests/cli_harness.h"
#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

using graindamp::testing::Outcome;
using graindamp::testing::read_text;
using graindamp::testing::run_graindamp;
using graindamp::testing::scratch_path;

namespace
{
  const std::string paper = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";

  std::string
  arguments(const std::string &backend, const std::string &extra = "")
  {
    return "'" + paper + "' --set Backend/Type=" + backend +
           " --set 'Simulation/Settling time=0.01' --set 'Simulation/End time=0.005'"
           " --set 'Output/Checkpoint interval=0.001' --set 'Output/Particle interval=0.001'"
           " --set Output/Plots=false " +
           extra;
  }

  // modal's mode cache, and Open MPI's session files (a killed process leaves its own),
  // in this process's scratch folder.
  std::string
  environment(const std::string &extra = "")
  {
    return "XDG_CACHE_HOME=" + scratch_path("cache") +
           " OMPI_MCA_orte_tmpdir_base=" + scratch_path("mpi") + " " + extra;
  }

  Outcome
  run(const std::string &backend,
      const std::string &folder_option,
      const std::string &hooks = "",
      const std::string &extra = "")
  {
    std::filesystem::create_directories(scratch_path("mpi"));
    return run_graindamp("run " + arguments(backend, extra) + " " + folder_option,
                         environment(hooks));
  }

  // The text of `"key": value` in a summary.json, the value an object (to its matching
  // brace) or a scalar; "" if there is none.
  std::string
  json_value(const std::string &json, const std::string &key)
  {
    const std::string opening = "\"" + key + "\": ";
    const std::size_t at      = json.find(opening);
    if (at == std::string::npos)
      return "";
    const std::size_t start = at + opening.size();
    if (json[start] != '{')
      return json.substr(start, json.find_first_of(",\n", start) - start);
    int depth = 0;
    for (std::size_t k = start; k < json.size(); ++k)
      if (json[k] == '{')
        ++depth;
      else if (json[k] == '}' && --depth == 0)
        return json.substr(start, k + 1 - start);
    return "";
  }

  long
  json_long(const std::string &json, const std::string &key)
  {
    const std::string value = json_value(json, key);
    return value.empty() ? -1 : std::atol(value.c_str());
  }

  // What must be the same, byte for byte, in two results folders; the differences in words.
  std::vector<std::string>
  differences(const std::string &a, const std::string &b)
  {
    std::vector<std::string> found;
    for (const char *file : {"timeseries.csv", "accelerance.csv", "particles.csv"})
      {
        const bool in_a = std::filesystem::exists(a + "/" + file),
                   in_b = std::filesystem::exists(b + "/" + file);
        if (in_a != in_b || (in_a && read_text(a + "/" + file) != read_text(b + "/" + file)))
          found.push_back(file);
      }
    const std::string sa = read_text(a + "/summary.json"), sb = read_text(b + "/summary.json");
    for (const char *key :
         {"status", "steps", "settle_steps", "particles_lost", "energy", "contacts", "records"})
      if (json_value(sa, key).empty() || json_value(sa, key) != json_value(sb, key))
        found.push_back(std::string("summary.json ") + key);
    return found;
  }

  std::string
  the_only_checkpoint(const std::string &folder)
  {
    std::string found;
    for (const auto &entry : std::filesystem::directory_iterator(folder))
      {
        const std::string name = entry.path().filename().string();
        if (std::regex_match(name, std::regex("checkpoint-[0-9]{10}\\.bin")))
          {
            EXPECT_TRUE(found.empty()) << "more than one checkpoint kept in " << folder;
            found = entry.path().string();
          }
      }
    return found;
  }

  long
  step_of(const std::string &checkpoint)
  {
    const std::string name = std::filesystem::path(checkpoint).filename().string();
    return std::atol(name.substr(11, 10).c_str());
  }

  // The uninterrupted run of a backend, once per process; its steps.
  struct Uninterrupted
  {
    std::string folder;
    long        settle_steps = 0, steps = 0;
  };

  Uninterrupted
  uninterrupted(const std::string &backend)
  {
    Uninterrupted u{scratch_path(backend + "-uninterrupted")};
    const Outcome outcome = run(backend, "--output " + u.folder);
    EXPECT_EQ(outcome.status, 0) << outcome.output;
    const std::string summary = read_text(u.folder + "/summary.json");
    u.settle_steps            = json_long(summary, "settle_steps");
    u.steps                   = json_long(summary, "steps");
    EXPECT_GT(u.settle_steps, 10);
    EXPECT_GT(u.steps, 10);
    EXPECT_GT(json_long(json_value(summary, "checkpoints"), "written"), 4);
    EXPECT_EQ(the_only_checkpoint(u.folder), "") << "a complete run removes its checkpoint";
    std::printf("%s: checkpoint of %s bytes, %s written in %s s\n",
                backend.c_str(),
                json_value(json_value(summary, "checkpoints"), "last_bytes").c_str(),
                json_value(json_value(summary, "checkpoints"), "written").c_str(),
                json_value(json_value(summary, "checkpoints"), "write_time_s").c_str());
    return u;
  }

  void
  expect_resumed_identical(const std::string   &backend,
                           const Uninterrupted &u,
                           const std::string   &folder,
                           const long           checkpoint_step)
  {
    const Outcome resumed = run(backend, "--resume " + folder);
    ASSERT_EQ(resumed.status, 0) << resumed.output;
    EXPECT_EQ(json_long(json_value(read_text(folder + "/summary.json"), "checkpoints"),
                        "resumed_from_step"),
              checkpoint_step);
    EXPECT_EQ(differences(u.folder, folder), std::vector<std::string>())
      << "resumed at step " << checkpoint_step;
  }
} // namespace

class Restart : public ::testing::TestWithParam<std::string>
{};

TEST_P(Restart, KilledInTheRunResumesBitIdentical)
{
  const std::string   backend = GetParam();
  const Uninterrupted u       = uninterrupted(backend);
  // Half way through the run, off the checkpoints' steps.
  const long        kill   = u.settle_steps + u.steps / 2 + 3;
  const std::string folder = scratch_path(backend + "-killed");
  const Outcome     killed =
    run(backend, "--output " + folder, "GRAINDAMP_TEST_KILL_AT_STEP=" + std::to_string(kill));
  // The shell that runs the program reports it killed by SIGKILL as 128 + 9.
  ASSERT_EQ(killed.status, 137) << "not killed by the hook:\n" << killed.output;
  const std::string checkpoint = the_only_checkpoint(folder);
  ASSERT_NE(checkpoint, "");
  EXPECT_GT(step_of(checkpoint), u.settle_steps) << "a checkpoint of the run phase";
  EXPECT_LT(step_of(checkpoint), kill);
  EXPECT_FALSE(std::filesystem::exists(folder + "/summary.json"));
  expect_resumed_identical(backend, u, folder, step_of(checkpoint));
}

TEST_P(Restart, StoppedBySigtermInSettlingResumesBitIdentical)
{
  const std::string   backend = GetParam();
  const Uninterrupted u       = uninterrupted(backend);
  // At the end of settling, when the particles have landed: at 9/10 of it they have not
  // yet, and modal's shape cache holds only the sensor's and the hammer's entries, as a
  // fresh one does (a modal that lost its cache on loading passed there, and fails here).
  const long        term   = u.settle_steps - 2;
  const std::string folder = scratch_path(backend + "-terminated");
  const Outcome     stopped =
    run(backend, "--output " + folder, "GRAINDAMP_TEST_TERM_AT_STEP=" + std::to_string(term));
  ASSERT_EQ(stopped.status, 143) << stopped.output;
  EXPECT_NE(stopped.output.find("stopped by SIGTERM"), std::string::npos) << stopped.output;
  EXPECT_NE(stopped.output.find("--resume '" + folder + "'"), std::string::npos) << stopped.output;
  const std::string checkpoint = the_only_checkpoint(folder);
  ASSERT_NE(checkpoint, "");
  EXPECT_EQ(step_of(checkpoint), term) << "the checkpoint of the step the signal came at";
  expect_resumed_identical(backend, u, folder, term);
}

INSTANTIATE_TEST_SUITE_P(EveryBackend,
                         Restart,
                         ::testing::ValuesIn(graindamp::registered_backends()));

TEST(RestartRefusal, ACheckpointOfAnotherSceneOrBuildIsRefused)
{
  // Stopped by SIGINT (Ctrl-C) this time: 128 + 2.
  const std::string folder  = scratch_path("refused");
  const Outcome     stopped = run("rigid", "--output " + folder, "GRAINDAMP_TEST_INT_AT_STEP=120");
  ASSERT_EQ(stopped.status, 130) << stopped.output;
  EXPECT_NE(stopped.output.find("stopped by SIGINT at plate step 120"), std::string::npos)
    << stopped.output;
  const std::string checkpoint = the_only_checkpoint(folder);
  ASSERT_NE(checkpoint, "");

  const Outcome other_scene =
    run("rigid", "--resume " + folder, "", "--set 'Excitation/Peak force=50'");
  EXPECT_EQ(other_scene.status, 2) << other_scene.output;
  EXPECT_NE(other_scene.output.find("--resume = '" + checkpoint + "'"), std::string::npos)
    << other_scene.output;
  // The refusal names the parameter that differs, with both values.
  EXPECT_NE(other_scene.output.find("other scene parameters: Excitation/Peak force = '50' "
                                    "(the checkpoint's: '"),
            std::string::npos)
    << other_scene.output;
  // and that parameter alone.
  EXPECT_EQ(other_scene.output.find("; ", other_scene.output.find("parameters: ")),
            std::string::npos)
    << other_scene.output;

  // The build's name, one letter changed: "graindamp 0.1 ..." -> "grainDamp 0.1 ...".
  std::string bytes = read_text(checkpoint);
  const auto  at    = bytes.find("graindamp ", 20);
  ASSERT_NE(at, std::string::npos);
  bytes[at + 5] = 'D';
  std::ofstream(checkpoint, std::ios::binary) << bytes;
  const Outcome other_build = run("rigid", "--resume " + folder);
  EXPECT_EQ(other_build.status, 2) << other_build.output;
  EXPECT_NE(other_build.output.find("written by 'grainDamp"), std::string::npos)
    << other_build.output;

  std::filesystem::remove(checkpoint);
  const Outcome none = run("rigid", "--resume " + folder);
  EXPECT_EQ(none.status, 2) << none.output;
  EXPECT_NE(none.output.find("--resume = '" + folder + "'"), std::string::npos) << none.output;
  EXPECT_NE(none.output.find("there is none in " + folder), std::string::npos) << none.output;
}

TEST(RestartRefusal, AKillDuringACheckpointLeavesThePreviousOne)
{
  const Uninterrupted u      = uninterrupted("rigid");
  const std::string   folder = scratch_path("torn");
  // The checkpoints come every 10 steps here (1 ms of 0.1 ms steps): killed while writing
  // the one of step 60, after those of 10 to 50.
  const Outcome killed =
    run("rigid", "--output " + folder, "GRAINDAMP_TEST_KILL_IN_CHECKPOINT_AT_STEP=60");
  ASSERT_EQ(killed.status, 137) << killed.output;
  EXPECT_TRUE(std::filesystem::exists(folder + "/checkpoint-0000000060.bin.tmp"))
    << "the temporary file, complete but not renamed";
  const std::string checkpoint = the_only_checkpoint(folder);
  ASSERT_EQ(std::filesystem::path(checkpoint).filename(), "checkpoint-0000000050.bin");
  expect_resumed_identical("rigid", u, folder, 50);
  EXPECT_FALSE(std::filesystem::exists(folder + "/checkpoint-0000000060.bin.tmp"))
    << "a complete run removes the leftovers too";
}

TEST(RestartRefusal, TheComparisonSeesADifference)
{
  // The same scene with its settling damping changed by 1e-9 relative: every byte compared
  // above must be able to tell.
  const Uninterrupted u      = uninterrupted("rigid");
  const std::string   folder = scratch_path("perturbed");
  ASSERT_EQ(
    run("rigid", "--output " + folder, "", "--set 'Simulation/Settling damping=20.00000002'")
      .status,
    0);
  const std::vector<std::string> found = differences(u.folder, folder);
  EXPECT_NE(std::find(found.begin(), found.end(), "particles.csv"), found.end());
  EXPECT_NE(std::find(found.begin(), found.end(), "summary.json energy"), found.end());
}

// The thread count is not part of the state: a checkpoint written on two threads, every
// loop in parallel (GRAINDAMP_TEST_PARALLEL_FROM=0), resumes on one to the bits of an
// uninterrupted run on one.
TEST(RestartThreads, SlowACheckpointWrittenOnTwoThreadsResumesOnOneToTheSameBits)
{
  const std::string bed =
    " --set Particles/Count=2000 --set 'Container/Size x=0.2'"
    " --set 'Container/Size y=0.2' --set 'Particles/Lattice spacing=0.008'"
    " --set 'Backend/FDTD/Grid spacing=0.0035'"
    " --set 'Simulation/Settling time=0.004' --set 'Simulation/End time=0.003'";
  const std::string one   = scratch_path("bed-one-thread");
  const Outcome     whole = run("fdtd", "--output " + one, "", bed + " --threads 1");
  ASSERT_EQ(whole.status, 0) << whole.output;
  const std::string summary = read_text(one + "/summary.json");
  EXPECT_EQ(json_long(summary, "threads"), 1);
  const long        kill = json_long(summary, "settle_steps") + json_long(summary, "steps") / 2 + 3;
  const std::string folder = scratch_path("bed-two-threads");
  const Outcome     killed =
    run("fdtd",
        "--output " + folder,
        "GRAINDAMP_TEST_PARALLEL_FROM=0 GRAINDAMP_TEST_KILL_AT_STEP=" + std::to_string(kill),
        bed + " --threads 2");
  ASSERT_EQ(killed.status, 137) << killed.output;
  const Outcome resumed = run("fdtd", "--resume " + folder, "", bed + " --threads 1");
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_EQ(differences(one, folder), std::vector<std::string>());
}

// The rolling and twisting springs' history is part of the state: a run with both
// resistances, killed half way, resumes to the bits of the run that was not.
TEST(RestartRolling, KilledWithRollingAndTwistingResistanceResumesBitIdentical)
{
  const std::string resist       = " --set 'Particles/Rolling/Friction coefficient=0.05'"
                                   " --set 'Particles/Twisting/Friction coefficient=0.1'";
  const std::string whole_folder = scratch_path("rolling-whole");
  const Outcome     whole        = run("fdtd", "--output " + whole_folder, "", resist);
  ASSERT_EQ(whole.status, 0) << whole.output;
  const std::string summary = read_text(whole_folder + "/summary.json");
  const long        kill = json_long(summary, "settle_steps") + json_long(summary, "steps") / 2 + 3;
  const std::string folder = scratch_path("rolling-killed");
  const Outcome     killed = run("fdtd",
                             "--output " + folder,
                             "GRAINDAMP_TEST_KILL_AT_STEP=" + std::to_string(kill),
                             resist);
  ASSERT_EQ(killed.status, 137) << killed.output;
  const Outcome resumed = run("fdtd", "--resume " + folder, "", resist);
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_EQ(differences(whole_folder, folder), std::vector<std::string>());
  // And the resistance acted: the run without it differs.
  const std::string free_folder = scratch_path("rolling-free");
  ASSERT_EQ(run("fdtd", "--output " + free_folder).status, 0);
  EXPECT_NE(differences(whole_folder, free_folder), std::vector<std::string>());
}
