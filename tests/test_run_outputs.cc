// What `graindamp run` (and `graindamp parameters`) write, on the two backends:
// - fdtd, bare plate: the grid and the stable step at the top of summary.json, the
//   excitation applied, the columns of timeseries.csv and accelerance.csv as documented;
// - rigid floor with the default hammer: the excitation is not applied (the floor takes no
//   loads) and said so, no accelerance is written, and a run with no input at all still
//   has a meaningful energy balance (particles falling: measured against their kinetic
//   energy, not reported as 100 % error);
// - `graindamp parameters`, with and without a scene, and to a folder as JSON;
// - the accelerance a user computes from timeseries.csv with numpy is accelerance.csv's.
#include "src/base/text.h"

#include "tests/cli_harness.h"
#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

using graindamp::testing::read_text;
using graindamp::testing::run_graindamp;

namespace
{
  const std::filesystem::path folder = graindamp::testing::scratch_folder() / "run_outputs";

  // The number after "key": in a summary.json.
  double
  json_number(const std::string &json, const std::string &key)
  {
    std::smatch match;
    if (!std::regex_search(json, match, std::regex("\"" + key + "\": ([-+0-9.eE]+)")))
      return std::nan("");
    return std::stod(match[1]);
  }

  // A Python 3 with numpy: the one found at configure time with matplotlib (which needs
  // numpy), else /usr/bin/python3, else the first python3 on PATH; "" if none imports it.
  std::string
  python_with_numpy()
  {
    for (const std::string &python :
         {std::string(GRAINDAMP_PYTHON), std::string("/usr/bin/python3"), std::string("python3")})
      if (!python.empty() &&
          std::system(
            (graindamp::shell_quote(python) + " -c 'import numpy' >/dev/null 2>&1").c_str()) == 0)
        return python;
    return "";
  }

  std::string
  first_line(const std::string &path)
  {
    std::ifstream in(path);
    std::string   line;
    std::getline(in, line);
    return line;
  }
} // namespace

TEST(RunOutputs, FdtdBarePlate)
{
  const auto out = folder / "fdtd";
  std::filesystem::remove_all(out);
  const auto o =
    run_graindamp(std::string("run ") + GRAINDAMP_SOURCE_DIR + "/validation/scenes/paper.prm" +
                  " --set Particles/Count=0 --set \"Simulation/End time=0.002\"" +
                  " --set Output/Plots=false --output " + out.string());
  ASSERT_EQ(o.status, 0) << o.output;
  const std::string summary = read_text((out / "summary.json").string());
  EXPECT_EQ(json_number(summary, "grid_nx"), 101);
  EXPECT_EQ(json_number(summary, "grid_ny"), 101);
  EXPECT_DOUBLE_EQ(json_number(summary, "grid_spacing_m"), 0.005);
  EXPECT_NEAR(json_number(summary, "stable_time_step_s"), 5.825e-7, 1e-10);
  EXPECT_NE(summary.find("\"excitation\": \"applied\""), std::string::npos);
  EXPECT_LT(json_number(summary, "balance_error"), 1e-9);
  EXPECT_EQ(first_line((out / "timeseries.csv").string()),
            "time_s,force_N,center_w_m,center_v_m_s,center_a_m_s2");
  EXPECT_EQ(first_line((out / "accelerance.csv").string()),
            "frequency_Hz,center_mag_m_s2_N,center_dB,center_phase_rad,force_mag_N_s");
}

TEST(RunOutputs, RigidFloorTakesNoExcitation)
{
  const auto out   = folder / "rigid";
  const auto scene = folder / "rigid.prm";
  std::filesystem::create_directories(folder);
  std::filesystem::remove_all(out);
  // Particles falling onto the floor; the default half-sine hammer is left in the scene.
  std::ofstream(scene)
    << "subsection Backend\n  set Type = rigid\nend\n"
       "subsection Particles\n  set Count = 20\nend\n"
       "subsection Simulation\n  set End time = 0.002\n  set Settling time = 0.002\nend\n"
       "subsection Output\n  set Plots = false\nend\n";
  const auto o = run_graindamp("run " + scene.string() + " --output " + out.string());
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_NE(o.output.find("the excitation is ignored"), std::string::npos) << o.output;
  const std::string summary = read_text((out / "summary.json").string());
  EXPECT_NE(summary.find("\"excitation\": \"ignored: the rigid backend does not deform\""),
            std::string::npos);
  EXPECT_EQ(json_number(summary, "input_J"), 0);
  EXPECT_EQ(json_number(summary, "motion_amplitude_m"), 0);
  EXPECT_LT(json_number(summary, "balance_error"), 1e-3);
  EXPECT_FALSE(std::filesystem::exists(out / "accelerance.csv"));
  EXPECT_TRUE(std::filesystem::exists(out / "timeseries.csv"));
}

// 50 undamped, frictionless spheres falling in a closed box on the rigid floor: whatever
// the settling time, the balance is right from the first step (with no settling the
// stored energy at the start was once read before any force had been evaluated, as 0).
TEST(RunOutputs, EnergyBalanceIsRightWithoutSettling)
{
  std::vector<double> errors;
  for (const std::string settling : {"0", "1e-6"})
    {
      const std::string out = (folder / ("no_settling_" + settling)).string();
      const auto        run = run_graindamp(
        "run " + std::string(GRAINDAMP_SOURCE_DIR) +
        "/validation/scenes/shaken_bed.prm"
               " --set Particles/Count=50 --set \"Backend/Rigid/Motion amplitude=0\""
               " --set \"Particles/Tsuji/Damping coefficient=0\" --set \"Particles/Tsuji/Plate damping coefficient=0\""
               " --set \"Particles/Mindlin/Friction coefficient=0\" --set \"Simulation/Settling time=" +
        settling +
        "\""
               " --set \"Simulation/End time=0.1\" --output " +
        out);
      ASSERT_EQ(run.status, 0) << run.output;
      const std::string summary = read_text(out + "/summary.json");
      EXPECT_GT(json_number(summary, "stored_at_start_J"), 0) << "gravity's energy of the start";
      EXPECT_LT(json_number(summary, "dissipated_J"), 1e-15);
      // The leapfrog's own error over these 0.1 s of bouncing: 4.0e-6 (measured).
      EXPECT_LT(json_number(summary, "balance_error"), 1e-5) << "settling time " << settling;
      errors.push_back(json_number(summary, "balance_error"));
      std::printf("settling %s s: stored at start %.6g J, at end %.6g J, balance error %.2e\n",
                  settling.c_str(),
                  json_number(summary, "stored_at_start_J"),
                  json_number(summary, "stored_at_end_J"),
                  json_number(summary, "balance_error"));
    }
  EXPECT_NEAR(errors[0] / errors[1], 1.0, 0.1) << "the same with and without a settling step";
}

TEST(RunOutputs, ParametersCommandPrintsTheTemplateWithAndWithoutAScene)
{
  // The template holds every backend's subsection; with a scene, the scene's values.
  const auto defaults = run_graindamp("parameters");
  EXPECT_EQ(defaults.status, 0) << defaults.output;
  EXPECT_NE(defaults.output.find("subsection FEM"), std::string::npos);
  EXPECT_NE(defaults.output.find("Penalty factor"), std::string::npos);
  const auto scene = run_graindamp(std::string("parameters ") + GRAINDAMP_SOURCE_DIR +
                                   "/validation/scenes/paper.prm --set \"Backend/Type=fem\"");
  EXPECT_EQ(scene.status, 0) << scene.output;
  EXPECT_NE(scene.output.find("set Type"), std::string::npos);
  EXPECT_NE(scene.output.find("= fem"), std::string::npos) << scene.output.substr(0, 2000);
  const std::string folder = graindamp::testing::scratch_path("parameters_json");
  std::filesystem::remove_all(folder);
  const auto json = run_graindamp("parameters --json --output " + folder);
  EXPECT_EQ(json.status, 0) << json.output;
  EXPECT_TRUE(std::filesystem::exists(folder + "/parameters.json"));
}

// What a user does with a results folder: the accelerance from timeseries.csv with numpy
// (tests/accelerance_from_timeseries.py: rfft of force and acceleration, the spectra's
// exponential window) is accelerance.csv's within 0.1 dB over the band, with and without a
// window. The rows are low-passed before they are sampled, and the filter's answer before
// t = 0 and after the end is kept; before, they were every 20th plate step unfiltered, and
// the plate's acceleration above the rows' Nyquist frequency folded into the band: on
// this scene +12.4 dB at 20 Hz without the window, -7.85 dB with it. The plate step is set to 0.5
// us so that the record is a whole number of rows (of 20 steps) and numpy's bins are
// accelerance.csv's.
TEST(RunOutputs, AcceleranceFromTimeseriesIsThatOfAccelerancecsv)
{
  const std::string python = python_with_numpy();
  if (python.empty())
    GTEST_SKIP() << "no Python 3 with numpy";
  for (const std::string window : {"0", "0.01"})
    {
      const auto out = folder / ("from_timeseries_" + window);
      std::filesystem::remove_all(out);
      const auto o = run_graindamp(
        std::string("run ") + GRAINDAMP_SOURCE_DIR + "/validation/scenes/paper.prm" +
        " --set Particles/Count=0 --set \"Simulation/End time=0.05\"" +
        " --set \"Simulation/Time step=5e-7\" --set \"Output/Exponential window=" + window +
        "\" --set Output/Plots=false --output " + out.string());
      ASSERT_EQ(o.status, 0) << o.output;
      EXPECT_NEAR(json_number(read_text((out / "summary.json").string()), "plate_time_step_s"),
                  5e-7,
                  1e-18);
      const std::string command = graindamp::shell_quote(python) + " " +
                                  graindamp::shell_quote(std::string(GRAINDAMP_SOURCE_DIR) +
                                                         "/tests/accelerance_from_timeseries.py") +
                                  " " + graindamp::shell_quote(out.string()) + " 0.1 2>&1";
      FILE                 *pipe = popen(command.c_str(), "r");
      std::string           printed;
      std::array<char, 512> buffer;
      while (pipe && fgets(buffer.data(), buffer.size(), pipe))
        printed += buffer.data();
      const int status = pipe ? pclose(pipe) : -1;
      EXPECT_EQ(status, 0) << printed;
      std::printf("%s", printed.c_str());
    }
}
