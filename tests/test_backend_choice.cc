// Backend/Type = auto (src/coupling/backend_choice.h) and the forecasts behind it
// (src/plate/plate_forecast.h):
//   - on three scenes unlike each other (validation/bench_wall_prediction.py's: the paper's
//     scene at 0.5 %, a bare steel plate at 1.5 kHz and 0.03 % for 10 ms, an aluminium plate
//     with 100 lead shot at 8 kHz and 3 %) every backend is a candidate with a predicted
//     cost and error, the choice is the fastest predicted within the target: modal, fem and
//     fdtd (the benchmark measured each the fastest of the three on its scene; on the
//     aluminium plate, whose 50 us hammer reaches 20 kHz and so refines every candidate
//     under the loads, modal is now predicted close behind fdtd);
//   - a candidate the scene is refused on is listed with its reason;
//   - the forecasts scale as their discretisations do: fdtd's cost like eps^-2 in the
//     target (nodes 1/h^2, steps 1/h^2 at its stable step, h^2 ~ eps), fem's and fdtd's
//     predicted errors within the target;
//   - modal's cut-off follows the target (accuracy_models.h), an explicit one stays;
//   - `graindamp run` and `check` say what was chosen and why, summary.json gives every
//     candidate's prediction, and the run's plate is the one chosen.
#include "fdtd/fdtd_accuracy.h"
#include "fem/fem_accuracy.h"
#include "modal/modal_accuracy.h"
#include "modal/modal_plate.h"

#include "src/base/parameters.h"
#include "src/coupling/backend_choice.h"
#include "src/plate/accuracy_models.h"
#include "src/plate/plate_registry.h"

#include "tests/cli_harness.h"
#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

using namespace graindamp;
using graindamp::testing::read_text;
using graindamp::testing::run_graindamp;
using graindamp::testing::scratch_path;

namespace
{
  const std::string source = GRAINDAMP_SOURCE_DIR;

  Scene
  prediction_scene(const std::string &name, std::vector<std::string> overrides = {})
  {
    const std::string file = name == "paper" ?
                               source + "/validation/scenes/paper.prm" :
                               source + "/validation/scenes/prediction/" + name + ".prm";
    // Kirchhoff's plate, as the two prediction scenes pin it: these tests measure the
    // discretisations' trade (auto's choice of the model: ...TheReissnerMindlinPlate... below).
    if (name == "paper")
      overrides.insert(overrides.begin(),
                       {"Backend/Type=auto",
                        "Simulation/Accuracy=0.005",
                        "Backend/FEM/Theory=kirchhoff"});
    // No mode cache: a cached mode set makes modal's set-up free, and the choice with it
    // (the user's second run of a scene).
    overrides.insert(overrides.begin(), "Backend/Modal/Cache=none");
    return Scene::load(file, overrides);
  }

  // `key`: "fem", or "fem with Backend/FEM/Theory=mindlin".
  const BackendCandidate &
  candidate(const BackendChoice &choice, const std::string &key)
  {
    for (const auto &c : choice.candidates)
      if (candidate_key(c.backend, c.settings) == key)
        return c;
    throw std::runtime_error("no candidate " + key);
  }

  // A bare plate whose fdtd step is its stable step (no particles, no explicit spacing).
  Scene
  bare_steel(const double accuracy)
  {
    return prediction_scene("steel_impulse",
                            {"Simulation/Accuracy=" + std::to_string(accuracy),
                             "Simulation/Frequency band=400"});
  }
} // namespace

TEST(BackendChoice, TheFastestWithinTheTargetOnThreeScenes)
{
  const std::map<std::string, std::string> expected = {{"paper", "modal"},
                                                       {"steel_impulse", "fem"},
                                                       {"aluminium_shot", "fdtd"}};
  for (const auto &[name, chosen] : expected)
    {
      SCOPED_TRACE(name);
      const BackendChoice choice = choose_backend(prediction_scene(name));
      ASSERT_EQ(choice.candidates.size(), 3u);
      const BackendCandidate *fastest = nullptr;
      for (const auto &c : choice.candidates)
        {
          SCOPED_TRACE(c.backend);
          // The steel plate's fdtd grid at 0.03 % (337 000 nodes, 0.9 GB) is refused on a
          // machine with less than 1.8 GB: a refusal that says so is the forecast's answer.
          if (!c.refusal.empty() && c.refusal.find("on this machine") != std::string::npos)
            continue;
          EXPECT_TRUE(c.refusal.empty()) << c.refusal;
          EXPECT_GT(c.predicted_error, 0);
          EXPECT_LE(c.predicted_error, choice.target * (1 + 1e-9));
          EXPECT_TRUE(c.meets_target);
          EXPECT_GT(c.plate_steps, 0);
          EXPECT_GT(c.setup_s, 0);
          EXPECT_NEAR(c.wall_s, c.setup_s + c.plate_s + c.dem_s, 1e-12 * c.wall_s);
          if (!fastest || c.wall_s < fastest->wall_s)
            fastest = &c;
        }
      EXPECT_EQ(choice.chosen, fastest->backend);
      EXPECT_EQ(choice.chosen, chosen);
      EXPECT_NE(choice.reason.find("within the target"), std::string::npos) << choice.reason;
    }
}

TEST(BackendChoice, ForecastsAgreeWithThePlatesBuilt)
{
  // What each forecast predicts of its plate against the plate the run builds: fdtd's grid
  // and stable step (its eigenvalue in closed form), fem's step needs (read off the plate
  // built), modal's mode count and basis (upper bounds: the computed count has Weyl's
  // margin, and the static vectors the modes span are dropped) and its point mass (four
  // times the source's corner one: light, so that the coupling's step is predicted short
  // rather than long; 0.28 and 0.22 of the basis's own on these scenes).
  for (const std::string name : {"paper", "aluminium_shot"})
    {
      SCOPED_TRACE(name);
      const Scene          scene    = prediction_scene(name);
      const ModellingNeeds needs    = scene.modelling_needs();
      const double         band     = needs.frequency_band_Hz;
      auto                 forecast = [&](const std::string &backend) {
        const auto &entry = PlateRegistry::instance().find(backend, "Backend/Type");
        return entry.forecast(scene.parameters->section("Backend").subsection(
                                entry.traits.subsection),
                              scene.plate,
                              needs);
      };
      const auto          fdtd = scene.make_plate("fdtd");
      const PlateForecast f    = forecast("fdtd");
      EXPECT_NEAR(f.step_needs.stable_s / fdtd->time_step_needs(band).stable_s, 1, 2e-3);
      EXPECT_EQ(f.resolution.substr(0, 20), fdtd->resolution().substr(0, 20));

      const auto          fem = scene.make_plate("fem");
      const PlateForecast e   = forecast("fem");
      EXPECT_EQ(e.step_needs.preferred_s, fem->time_step_needs(band).preferred_s);
      EXPECT_EQ(e.step_needs.point_mass_kg, fem->time_step_needs(band).point_mass_kg);
      EXPECT_EQ(e.step_base_s, tools_of(*fem).step_cost_estimate_s(*fem, 0));

      const auto          modal = scene.make_plate("modal");
      const PlateForecast m     = forecast("modal");
      const double        built = tools_of(*modal).step_cost_estimate_s(*modal, 0);
      EXPECT_GE(m.step_base_s, built);
      EXPECT_LT(m.step_base_s, 2.5 * built);
      const double mass = modal->time_step_needs(band).point_mass_kg;
      EXPECT_GT(m.step_needs.point_mass_kg, mass / 10);
      EXPECT_LE(m.step_needs.point_mass_kg, mass);
    }
}

TEST(BackendChoice, ARefusedCandidateIsListedWithItsReason)
{
  // A 2.5 x 2 m steel plate to 3 kHz at 1 %: about 3100 modes below modal's cut-off of
  // 1.92 x the band, more than the 2500 it computes.
  const BackendChoice     choice = choose_backend(prediction_scene("steel_impulse",
                                                               {"Plate/Length x=2.5",
                                                                    "Plate/Length y=2",
                                                                    "Simulation/Frequency band=3000",
                                                                    "Simulation/Accuracy=0.01"}));
  const BackendCandidate &modal  = candidate(choice, "modal");
  EXPECT_NE(modal.refusal.find("Simulation/Frequency band"), std::string::npos) << modal.refusal;
  EXPECT_NE(modal.refusal.find("modes"), std::string::npos) << modal.refusal;
  EXPECT_NE(choice.chosen, "modal");
  EXPECT_TRUE(candidate(choice, choice.chosen).refusal.empty());
}

TEST(BackendChoice, FdtdCostScalesAsItsGridAndStep)
{
  // eps ~ h^2; nodes ~ 1 / h^2; the stable step ~ h^2 (xi's share small at these grids):
  // the plate's cost ~ eps^-2, to within the grid's rounding to whole intervals.
  const BackendChoice coarse = choose_backend(bare_steel(0.004));
  const BackendChoice fine   = choose_backend(bare_steel(0.001));
  const double        ratio  = candidate(fine, "fdtd").plate_s / candidate(coarse, "fdtd").plate_s;
  EXPECT_NEAR(ratio, 16, 16 * 0.25);
  for (const auto *c : {&coarse, &fine})
    EXPECT_GT(candidate(*c, "fdtd").predicted_error, 0.5 * c->target);
}

TEST(BackendChoice, ModalCutoffFollowsTheTarget)
{
  auto options = [](const double accuracy, std::vector<std::string> overrides) {
    const auto     parameters = Scene::read_parameters("", overrides);
    ModellingNeeds needs;
    needs.frequency_band_Hz = 1000;
    needs.accuracy          = accuracy;
    return ModalPlate::options_for(parameters->section("Backend").subsection("Modal"),
                                   PlateDescription{},
                                   needs);
  };
  // The truncation takes 0.2 of the target: c = sqrt(0.0074 / (0.2 eps)).
  const ModalOptions half_percent = options(0.005, {});
  EXPECT_NEAR(half_percent.cutoff_factor, std::sqrt(0.0074 / 0.001), 1e-12);
  EXPECT_TRUE(half_percent.static_correction);
  EXPECT_NEAR(ModalPlate::truncation_error(half_percent), 0.2 * 0.005, 1e-15);
  EXPECT_NEAR(options(0.0002, {}).cutoff_factor, std::sqrt(0.0074 / 0.00004), 1e-12);
  // Loose targets keep the fewest cut-off, 1.5.
  EXPECT_EQ(options(0.05, {}).cutoff_factor, accuracy::modal_fewest_cutoff);
  // Without a target, or with an explicit cut-off, the parameter's value.
  EXPECT_EQ(options(0, {}).cutoff_factor, 4);
  EXPECT_EQ(options(0.005, {"Backend/Modal/Cutoff factor=6"}).cutoff_factor, 6);
  // An explicit "no static correction" stays, and the predicted error says what it costs.
  const ModalOptions uncorrected = options(0.005, {"Backend/Modal/Static correction=false"});
  EXPECT_FALSE(uncorrected.static_correction);
  EXPECT_EQ(ModalPlate::truncation_error(uncorrected), accuracy::modal_uncorrected_error);
}

TEST(BackendChoice, TheRunSaysWhatItChoseAndWhy)
{
  const auto folder = scratch_path("backend_choice_run");
  const auto result = run_graindamp(
    "run " + source + "/validation/scenes/prediction/steel_impulse.prm --output " + folder +
    " --set \"Simulation/End time=0.002\" --set "
    "\"Backend/Modal/Cache=none\"");
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("Backend/Type = auto chose fem"), std::string::npos)
    << result.output;
  for (const std::string backend : {"fdtd:", "fem:", "modal:"})
    EXPECT_NE(result.output.find("  " + backend), std::string::npos) << result.output;
  const std::string summary = read_text(folder + "/summary.json");
  // The run's own backend (summary.json's first "backend" field, before the choice's
  // candidates) and its facts are fem's.
  const auto first = summary.find("\"backend\": ");
  ASSERT_NE(first, std::string::npos);
  EXPECT_EQ(summary.substr(first, 16), "\"backend\": \"fem\"") << summary.substr(first, 40);
  EXPECT_LT(first, summary.find("\"backend_choice\""));
  EXPECT_NE(summary.find("\"fem_dofs\""), std::string::npos);
  EXPECT_NE(summary.find("\"backend_choice\""), std::string::npos);
  EXPECT_NE(summary.find("\"chosen\": \"fem\""), std::string::npos);
  EXPECT_NE(summary.find("\"predicted_wall_time_s\""), std::string::npos);
  EXPECT_NE(summary.find("\"predicted_mode_error\""), std::string::npos);
  EXPECT_NE(summary.find("\"setup_wall_time_s\""), std::string::npos);

  // Without Simulation/Accuracy auto aims at 0.5 %, and says so.
  const auto check = run_graindamp("check " + source +
                                   "/validation/scenes/prediction/steel_impulse.prm --set "
                                   "\"Simulation/Accuracy=0\" --set \"Backend/Modal/Cache=none\"");
  ASSERT_EQ(check.status, 0) << check.output;
  EXPECT_NE(check.output.find("Backend/Type = auto chose"), std::string::npos) << check.output;
  EXPECT_NE(check.output.find("auto's 0.5 %"), std::string::npos) << check.output;
  // One screen, one set of figures: the chosen candidate's line gives the plate as built,
  // as the backend line does (its forecast counted modal's static vectors before the build
  // dropped those that add nothing: 135 against 93 basis vectors on the paper's scene).
  const auto backend_line = check.output.find("  backend:     ");
  ASSERT_NE(backend_line, std::string::npos) << check.output;
  const std::size_t name_end = check.output.find(": ", backend_line + 15);
  const std::string chosen   = check.output.substr(backend_line + 15, name_end - backend_line - 15);
  const std::string built =
    check.output.substr(name_end + 2, check.output.find('\n', name_end) - name_end - 2);
  EXPECT_NE(check.output.find("(not counted); " + built + " (as built)"), std::string::npos)
    << chosen << " as built: " << built << "\n"
    << check.output;
}

TEST(BackendChoice, AResumedRunKeepsItsCheckpointsBackend)
{
  // The choice a resumed run makes is the checkpoint's, whatever the forecasts now say (a
  // mode cache filled since would make modal's set-up free).
  const BackendChoice kept = choose_backend(prediction_scene("steel_impulse"), "fdtd");
  EXPECT_EQ(kept.chosen, "fdtd");
  EXPECT_NE(kept.reason.find("kept from the checkpoint"), std::string::npos) << kept.reason;
  EXPECT_NE(kept.reason.find("now fem would be chosen"), std::string::npos) << kept.reason;

  // Stopped by SIGTERM and resumed: the same backend, and the same records as a run that
  // was not stopped.
  const std::string scene   = source + "/validation/scenes/prediction/steel_impulse.prm";
  const std::string options = " --set \"Simulation/End time=0.002\" --set "
                              "\"Backend/Modal/Cache=none\"";
  const auto        whole   = scratch_path("backend_choice_whole");
  const auto        part    = scratch_path("backend_choice_stopped");
  ASSERT_EQ(run_graindamp("run " + scene + " --output " + whole + options).status, 0);
  const auto stopped = run_graindamp("run " + scene + " --output " + part + options,
                                     "GRAINDAMP_TEST_TERM_AT_STEP=300");
  ASSERT_EQ(stopped.status, 143) << stopped.output;
  const auto resumed = run_graindamp("run " + scene + " --resume " + part + options);
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("Backend/Type = auto chose fem"), std::string::npos)
    << resumed.output;
  EXPECT_EQ(read_text(part + "/timeseries.csv"), read_text(whole + "/timeseries.csv"));
}

TEST(BackendChoice, AnEnsembleChoosesOnceForAllItsRuns)
{
  // The paper's scene, small (12 particles, 0.02 + 0.05 s, 500 Hz): auto chooses once, the
  // members and the bare plate all run on that backend, and ensemble.json gives the choice.
  const auto folder = scratch_path("backend_choice_ensemble");
  const auto o = run_graindamp("ensemble " + source + "/validation/scenes/paper.prm --members 2" +
                               graindamp::testing::small_coupled_fdtd +
                               " --set Backend/Type=auto --set \"Backend/Modal/Cache=none\" "
                               "--output " +
                               folder);
  ASSERT_EQ(o.status, 0) << o.output;
  const std::string ensemble = read_text(folder + "/ensemble.json");
  const auto        at       = ensemble.find("\"chosen\": \"");
  ASSERT_NE(at, std::string::npos) << ensemble;
  const std::string chosen = ensemble.substr(at + 11, ensemble.find('"', at + 11) - at - 11);
  EXPECT_NE(ensemble.find("\"Backend/Type=" + chosen + "\""), std::string::npos) << ensemble;
  for (const std::string run : {"bare-plate", "member-01", "member-02"})
    {
      const std::string summary = read_text(folder + "/" + run + "/summary.json");
      EXPECT_NE(summary.find("\"backend\": \"" + chosen + "\""), std::string::npos) << run;
      EXPECT_EQ(summary.find("\"backend_choice\""), std::string::npos) << run;
    }
}

TEST(BackendChoice, EachCandidateIsThePlateThatBackendChosenByHandGives)
{
  // At the defaults (Simulation/Accuracy = 0) and at 1 %: auto's fdtd and fem candidates
  // are the plates Backend/Type = fdtd and fem build, and modal's candidate is built on the
  // source that Backend/Type = modal builds.
  for (const std::string accuracy : {"0", "0.01"})
    {
      SCOPED_TRACE(accuracy);
      const std::vector<std::string> sets    = {"Simulation/Accuracy=" + accuracy,
                                                "Backend/Modal/Cache=none"};
      std::vector<std::string>       as_auto = sets;
      as_auto.push_back("Backend/Type=auto");
      const BackendChoice choice =
        choose_backend(Scene::load(source + "/validation/scenes/paper.prm", as_auto));
      for (const std::string backend : {"fdtd", "fem"})
        {
          std::vector<std::string> by_hand = sets;
          by_hand.push_back("Backend/Type=" + backend);
          EXPECT_EQ(candidate(choice, backend).resolution,
                    Scene::load(source + "/validation/scenes/paper.prm", by_hand)
                      .make_plate()
                      ->resolution())
            << backend;
        }
      std::vector<std::string> by_hand = sets;
      by_hand.push_back("Backend/Type=fem");
      const std::string source_resolution =
        Scene::load(source + "/validation/scenes/paper.prm", by_hand).make_plate()->resolution();
      const std::string &modal = candidate(choice, "modal").resolution;
      ASSERT_GE(modal.size(), source_resolution.size());
      EXPECT_EQ(modal.substr(modal.size() - source_resolution.size()), source_resolution);
    }
}
