// Backend/Type = auto and the plate's model (src/coupling/backend_choice.h): with
// Simulation/Accuracy set, each candidate's error is its discretisation's plus its plate
// theory's model error against three-dimensional elasticity (accuracy_models.h); where no
// candidate on Kirchhoff's plate meets the target, fem's Theory = mindlin (and modal on it)
// is a candidate too, and the one chosen is the fastest that meets it:
//   - on the paper's plate at 0.5 % (Kirchhoff's model error about 3 % at 1 kHz) auto takes
//     a Reissner-Mindlin plate; pinned to kirchhoff, at the defaults (Simulation/Accuracy = 0)
//     or at a target Kirchhoff's plate meets (5 %), it keeps Kirchhoff's and tries nothing
//     else;
//   - an ensemble runs every member on the model chosen, and a run stopped and resumed
//     keeps it (the checkpoint names the candidate) to the same records.
#include "src/base/errors.h"
#include "src/coupling/backend_choice.h"
#include "src/plate/accuracy_models.h"

#include "tests/cli_harness.h"
#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace graindamp;
using graindamp::testing::read_text;
using graindamp::testing::run_graindamp;
using graindamp::testing::scratch_path;

namespace
{
  const std::string source   = GRAINDAMP_SOURCE_DIR;
  const std::string paper    = source + "/validation/scenes/paper.prm";
  const std::string mindlin  = "Backend/FEM/Theory=mindlin";
  const std::string as_chose = "Backend/Type = auto chose ";

  Scene
  paper_on_auto(std::vector<std::string> overrides)
  {
    overrides.insert(overrides.begin(), {"Backend/Type=auto", "Backend/Modal/Cache=none"});
    return Scene::load(paper, overrides);
  }

  std::string
  key_of(const BackendCandidate &c)
  {
    return candidate_key(c.backend, c.settings);
  }

  // A coupled scene small enough for a test whose Kirchhoff model error (about 6 % at
  // 500 Hz on 3 cm acrylic) is above its 5 % target and whose Reissner-Mindlin plate's
  // (0.17 %) is not.
  const std::string thick_small_scene =
    " --set Particles/Count=12 --set \"Simulation/Settling time=0.02\" --set \"Simulation/End "
    "time=0.03\" --set \"Simulation/Frequency band=500\" --set Plate/Thickness=0.03 --set "
    "Simulation/Accuracy=0.05 --set Backend/Type=auto --set Output/Plots=false --set "
    "\"Output/Particle interval=0\"";
} // namespace

TEST(AutoPlateModel, TakesTheReissnerMindlinPlateWhereOnlyItMeetsTheTarget)
{
  const Scene         scene  = paper_on_auto({"Simulation/Accuracy=0.005"});
  const BackendChoice choice = choose_backend(scene);
  const double        band   = scene.simulation.frequency_band_Hz;
  EXPECT_TRUE(choice.counts_model_error);
  std::vector<std::string> alternatives;
  const BackendCandidate  *fastest = nullptr;
  for (const auto &c : choice.candidates)
    {
      SCOPED_TRACE(key_of(c));
      ASSERT_TRUE(c.refusal.empty()) << c.refusal;
      if (c.settings.empty())
        {
          EXPECT_TRUE(c.thin_plate_model);
          EXPECT_DOUBLE_EQ(c.model_error, accuracy::kirchhoff_model_error(scene.plate, band));
          EXPECT_GT(c.model_error, 0.025); // about 3 %
          EXPECT_FALSE(c.meets_target);
          continue;
        }
      alternatives.push_back(key_of(c));
      EXPECT_EQ(c.settings, std::vector<std::string>{mindlin});
      EXPECT_FALSE(c.thin_plate_model);
      EXPECT_DOUBLE_EQ(c.model_error, accuracy::mindlin_model_error(scene.plate, band));
      EXPECT_LT(c.model_error, 0.002);
      if (c.meets_target && (!fastest || c.wall_s < fastest->wall_s))
        fastest = &c;
    }
  // fdtd's plate is Kirchhoff's whatever fem's theory: no alternative of its own.
  EXPECT_EQ(alternatives,
            (std::vector<std::string>{"fem with " + mindlin, "modal with " + mindlin}));
  ASSERT_NE(fastest, nullptr);
  EXPECT_EQ(candidate_key(choice.chosen, choice.chosen_settings), key_of(*fastest));
  EXPECT_NE(choice.reason.find("within the target"), std::string::npos) << choice.reason;
  const std::string text = backend_choice_text(choice);
  EXPECT_NE(text.find(as_chose + key_of(*fastest)), std::string::npos) << text;
  EXPECT_NE(accuracy_promise_text(scene, true)
              .find(
                "against three-dimensional elasticity (the plate theory's model error counted)"),
            std::string::npos);
  // The settings build the plate they name.
  EXPECT_FALSE(scene.make_plate("fem", choice.chosen_settings)->traits().thin_plate_model);
  EXPECT_TRUE(scene.make_plate("fem")->traits().thin_plate_model);
}

TEST(AutoPlateModel, KeepsKirchhoffsPlateWherePinnedWithoutATargetOrWhereItMeetsIt)
{
  const std::vector<std::vector<std::string>> scenes = {{"Simulation/Accuracy=0.005",
                                                         "Backend/FEM/Theory=kirchhoff"},
                                                        {"Simulation/Accuracy=0"},
                                                        {"Simulation/Accuracy=0.05"}};
  for (const auto &overrides : scenes)
    {
      SCOPED_TRACE(overrides.front());
      const BackendChoice choice = choose_backend(paper_on_auto(overrides));
      EXPECT_EQ(choice.counts_model_error, overrides.front() == "Simulation/Accuracy=0.05");
      EXPECT_EQ(choice.candidates.size(), 3u);
      EXPECT_TRUE(choice.chosen_settings.empty());
      for (const auto &c : choice.candidates)
        EXPECT_TRUE(c.thin_plate_model) << key_of(c);
    }
}

TEST(AutoPlateModel, AResumedRunKeepsTheCandidateItsCheckpointNames)
{
  const Scene         scene = paper_on_auto({"Simulation/Accuracy=0.05"});
  const BackendChoice kept  = choose_backend(scene, "fem with " + mindlin);
  EXPECT_EQ(kept.chosen, "fem");
  EXPECT_EQ(kept.chosen_settings, std::vector<std::string>{mindlin});
  EXPECT_NE(kept.reason.find("kept from the checkpoint"), std::string::npos) << kept.reason;
  try
    {
      choose_backend(scene, "fdtd with Backend/FEM/Theory=sandwich");
      ADD_FAILURE() << "a candidate auto does not have was kept";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("--resume"), std::string::npos) << e.what();
    }
}

TEST(AutoPlateModel, SlowAnEnsembleAndAResumedRunStayOnTheModelChosen)
{
  // One mode cache for all the runs: the first fills it (auto's choice is the same with it,
  // only cheaper), and the resumed run keeps its checkpoint's candidate anyway.
  const auto scene =
    thick_small_scene + " --set \"Backend/Modal/Cache=" + scratch_path("auto_model_cache") + "\"";
  const auto folder = scratch_path("auto_model_ensemble");
  const auto o =
    run_graindamp("ensemble " + paper + " --members 2" + scene + " --output " + folder);
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_NE(read_text(folder + "/ensemble.json").find("\"" + mindlin + "\""), std::string::npos);
  for (const std::string run : {"bare-plate", "member-01", "member-02"})
    EXPECT_NE(read_text(folder + "/" + run + "/summary.json").find("Reissner-Mindlin"),
              std::string::npos)
      << run;

  const auto whole   = scratch_path("auto_model_whole");
  const auto part    = scratch_path("auto_model_stopped");
  const auto options = scene + " --set Particles/Seed=1";
  const auto first   = run_graindamp("run " + paper + " --output " + whole + options);
  ASSERT_EQ(first.status, 0) << first.output;
  EXPECT_NE(first.output.find(as_chose), std::string::npos) << first.output;
  EXPECT_NE(first.output.find(" with " + mindlin + ", "), std::string::npos) << first.output;
  const auto stopped = run_graindamp("run " + paper + " --output " + part + options,
                                     "GRAINDAMP_TEST_TERM_AT_STEP=3000");
  ASSERT_EQ(stopped.status, 143) << stopped.output;
  const auto resumed = run_graindamp("run " + paper + " --resume " + part + options);
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find(" with " + mindlin + ", "), std::string::npos) << resumed.output;
  EXPECT_EQ(read_text(part + "/timeseries.csv"), read_text(whole + "/timeseries.csv"));
}
