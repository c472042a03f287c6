// The warnings of a run's outcome (src/coupling/run_warnings.h), on runs that earn them and
// runs that do not.
//   - A bed that sinks during the run: its stored energy (the particles' gravity, the
//     plate's and the contacts' strain, the kinetic energies) falls, and the particles'
//     dissipation counts the fall. Particles released at t = 0 (no settling) fall onto the
//     plate during the run: warned, the figure the fall over the hammer's input as the
//     energy balance in summary.json gives it. The paper's bed, settled for 0.3 s, is not.
#include "tests/cli_harness.h"
#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <optional>
#include <string>

namespace
{
  const std::string paper_scene =
    std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";

  struct Outcome
  {
    double                input_J = 0, stored_change_J = 0;
    std::optional<double> bed_settling_figure; // the warning's figure, if warned
  };

  Outcome
  run_paper_scene(const std::string &label, const std::string &settling_s, const std::string &end_s)
  {
    const std::string folder = graindamp::testing::scratch_path("warnings_" + label);
    const auto        o      = graindamp::testing::run_graindamp(
      "run " + paper_scene + " --set \"Simulation/Settling time=" + settling_s +
      "\" --set \"Simulation/End time=" + end_s +
      "\" --set \"Backend/FDTD/Grid spacing=0.01\" --set Output/Plots=false "
                  "--set \"Output/Particle interval=0\" --output " +
      folder);
    EXPECT_EQ(o.status, 0) << o.output;
    boost::property_tree::ptree json;
    boost::property_tree::read_json(folder + "/summary.json", json);
    Outcome outcome;
    outcome.input_J         = json.get<double>("energy.input_J");
    outcome.stored_change_J = json.get<double>("energy.stored_J");
    for (const auto &[key, warning] : json.get_child("warnings"))
      if (warning.get<std::string>("topic") == "bed settling")
        outcome.bed_settling_figure = warning.get<double>("figure");
    return outcome;
  }
} // namespace

TEST(RunWarnings, ABedThatSinksDuringTheRunIsWarnedAndASettledOneIsNot)
{
  const Outcome falling = run_paper_scene("falling", "0", "0.15");
  ASSERT_TRUE(falling.bed_settling_figure.has_value());
  EXPECT_NEAR(*falling.bed_settling_figure, -falling.stored_change_J / falling.input_J, 1e-6);
  EXPECT_GT(*falling.bed_settling_figure, 0.1);

  const Outcome settled = run_paper_scene("settled", "0.3", "0.05");
  EXPECT_FALSE(settled.bed_settling_figure.has_value())
    << "fall / input = " << -settled.stored_change_J / settled.input_J;
  EXPECT_LT(-settled.stored_change_J, 0.1 * settled.input_J);
}
