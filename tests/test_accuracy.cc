// Simulation/Accuracy (src/plate/accuracy_models.h): the resolution each backend derives
// from a target error of the mode frequencies up to the band meets it, against an
// independent converged reference (the Rayleigh-Ritz solution of validation/ritz, 24
// Legendre polynomials per direction, its modes up to the band converged to 1e-7), on three
// plates unlike each other and unlike the one the models were fitted on:
//   - the paper's acrylic plate, 0.5 x 0.5 m x 10 mm on 500 N/m springs, band 1 kHz;
//   - a steel plate, 0.8 x 0.6 m x 3 mm on 2 kN/m springs, band 400 Hz (29 modes);
//   - an aluminium plate, 0.3 x 0.25 m x 4 mm on stiff 50 kN/m springs, band 3 kHz.
// For targets of 1 % and 0.2 %, `graindamp modes` with the target and nothing else set: the
// worst relative error of the modes up to the band must be within the target and not
// below it by more than the factor the models allow: fdtd 2 (its model is a tight fit:
// 4.07 to 4.12 over the fitted grids); fem 6 (the mesh gets 0.8 of the target, the step the
// rest; and degree 4, which the fewest dofs usually choose, converges faster than its
// order on coarse meshes: its constant is 0.094 at 4 cells, 0.235 at 8).
// An explicit grid spacing or mesh overrides the target.
#include "tests/cli_harness.h"
#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "validation/ritz/ritz_plate.h"

using graindamp::testing::read_csv_columns;
using graindamp::testing::read_text;
using graindamp::testing::run_graindamp;
using graindamp::testing::scratch_path;

namespace
{
  struct Plate
  {
    std::string                       name;
    graindamp::ritz::RectangularPlate ritz;
    double                            band_Hz;
    int                               ritz_terms = 24; // per direction; checked against 2 fewer

    // A scene of the bare plate that sets nothing else (the paper's scene file sets the
    // grid spacing, which would override the target).
    std::string
    scene_file() const
    {
      char s[1024];
      std::snprintf(s,
                    sizeof s,
                    "subsection Plate\n  set Length x = %g\n  set Length y = %g\n  set "
                    "Thickness = %g\n  set Young's modulus = %g\n  set Density = %g\n  set "
                    "Poisson's ratio = %g\n  set Corner spring stiffness = %g\nend\n"
                    "subsection Particles\n  set Count = 0\nend\nsubsection Container\n  set "
                    "Height = 0\nend\nsubsection Simulation\n  set Frequency band = %g\nend\n",
                    ritz.length_x_m,
                    ritz.length_y_m,
                    ritz.thickness_m,
                    ritz.youngs_modulus_Pa,
                    ritz.density_kg_m3,
                    ritz.poissons_ratio,
                    ritz.corner_stiffness_N_m,
                    band_Hz);
      const std::string path = scratch_path(name + ".prm");
      std::ofstream(path) << s;
      return path;
    }
  };

  const std::vector<Plate> plates = {{"acrylic", {0.5, 0.5, 0.01, 4.97e9, 1150, 0.388, 500}, 1000},
                                     {"steel", {0.8, 0.6, 0.003, 2.1e11, 7850, 0.3, 2000}, 400},
                                     {"aluminium",
                                      {0.3, 0.25, 0.004, 7e10, 2700, 0.33, 5e4},
                                      3000}};

  // The Ritz frequencies up to the band, checked converged against 22 polynomials.
  std::vector<double>
  reference(const Plate &p)
  {
    static std::map<std::string, std::vector<double>> done;
    if (done.count(p.name))
      return done[p.name];
    const auto fine = graindamp::ritz::solve_free_plate_on_corner_springs(p.ritz, p.ritz_terms);
    const auto coarse =
      graindamp::ritz::solve_free_plate_on_corner_springs(p.ritz, p.ritz_terms - 2);
    std::vector<double> f;
    for (std::size_t k = 0; fine.frequencies_Hz[k] <= p.band_Hz; ++k)
      {
        EXPECT_LT(std::abs(coarse.frequencies_Hz[k] / fine.frequencies_Hz[k] - 1), 1e-7)
          << p.name << " mode " << k + 1;
        f.push_back(fine.frequencies_Hz[k]);
      }
    return done[p.name] = f;
  }

  // The worst relative error of the backend's modes up to the band.
  double
  worst_error(const Plate &p, const std::string &backend, const std::string &more)
  {
    const std::vector<double> f   = reference(p);
    const std::string         out = scratch_path(p.name + "-" + backend);
    const auto o = run_graindamp("modes " + p.scene_file() + " --backend " + backend + " --count " +
                                 std::to_string(f.size()) + more + " --output " + out);
    EXPECT_EQ(o.status, 0) << o.output;
    auto modes = read_csv_columns(out + "/modes.csv")["frequency_Hz"];
    EXPECT_EQ(modes.size(), f.size()) << o.output;
    double worst = 0;
    for (std::size_t k = 0; k < std::min(modes.size(), f.size()); ++k)
      worst = std::max(worst, std::abs(modes[k] / f[k] - 1));
    return worst;
  }

  // The worst mode of `backend` at `target` is within the target and not below it by more
  // than `factor`.
  void
  expect_meets_target(const Plate       &p,
                      const std::string &backend,
                      const double       target,
                      const double       factor)
  {
    const double worst =
      worst_error(p, backend, " --set Simulation/Accuracy=" + std::to_string(target));
    std::printf("%-14s %s target %.3f %%: worst mode %.4f %% (%.2f of the target)\n",
                p.name.c_str(),
                backend.c_str(),
                100 * target,
                100 * worst,
                worst / target);
    EXPECT_LE(worst, target) << p.name << " " << backend;
    EXPECT_GE(worst, target / factor) << p.name << " " << backend;
  }
} // namespace

TEST(Accuracy, TheChosenResolutionMeetsTheTargetOnThreePlates)
{
  for (const Plate &p : plates)
    for (const double target : {0.01, 0.002})
      for (const auto &[backend, factor] : {std::pair{"fdtd", 2.0}, std::pair{"fem", 6.0}})
        expect_meets_target(p, backend, target, factor);
}

TEST(Accuracy, TheAutoChoicesMeetTheTargetOnThreeScenes)
{
  // The three scenes of Backend/Type = auto's test (tests/test_backend_choice.cc,
  // validation/scenes/prediction) at their targets, on the backend each chooses, measured
  // as above: the paper's plate at 0.5 % on modal, whose modes are those of its fem source
  // (built for the same target, the mesh with 0.8 of it; the truncation's 0.2 acts on the
  // coupled response, not on these modes); the steel plate to 1.5 kHz at 0.03 % on fem; the
  // aluminium plate to 8 kHz at 3 % on fdtd. Within the target and the same factors (the
  // Ritz references with 36 and 30 polynomials, converged to 1e-7 against 2 fewer).
  const std::vector<std::tuple<Plate, double, std::string, double>> scenes = {
    {plates[0], 0.005, "fem", 6.0},
    {{"steel-1.5kHz", plates[1].ritz, 1500, 36}, 0.0003, "fem", 6.0},
    {{"aluminium-8kHz", plates[2].ritz, 8000, 30}, 0.03, "fdtd", 2.0}};
  for (const auto &[p, target, backend, factor] : scenes)
    expect_meets_target(p, backend, target, factor);
}

TEST(Accuracy, AnExplicitResolutionOverridesTheTarget)
{
  const Plate      &p         = plates[0];
  const std::string short_run = " --set \"Simulation/End time=0.0002\" --set \"Simulation/"
                                "Settling time=0\" --set Output/Plots=false";
  const auto        out       = scratch_path("override");
  const auto        o         = run_graindamp("run " + p.scene_file() + short_run +
                               " --set Simulation/Accuracy=0.001 --set \"Backend/FDTD/Grid "
                                              "spacing=0.01\" --output " +
                               out);
  ASSERT_EQ(o.status, 0) << o.output;
  // The given spacing, 51 nodes a side, where the target asks for 3.14 mm (160).
  const std::string given = read_text(out + "/summary.json");
  EXPECT_NE(given.find("\"grid_nx\": 51,"), std::string::npos);
  EXPECT_EQ(given.find("resolution_from_accuracy"), std::string::npos);
  const auto a = run_graindamp("run " + p.scene_file() + short_run +
                               " --set Simulation/Accuracy=0.001 --output " + out + "-target");
  ASSERT_EQ(a.status, 0) << a.output;
  const std::string derived = read_text(out + "-target/summary.json");
  EXPECT_NE(derived.find("\"grid_nx\": 160,"), std::string::npos);
  EXPECT_NE(derived.find("resolution_from_accuracy"), std::string::npos);
}
