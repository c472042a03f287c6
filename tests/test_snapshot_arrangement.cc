// A particles.csv snapshot of one run is the arrangement of the next (Particles/Arrangement,
// Particles/Arrangement time): its particles at its last time, or at a time the user names,
// with their velocities and angular velocities; the energy balance starts from the bed as
// it stands, contacts and all. An arrangement file names its columns in any order; what it
// cannot be is refused, naming the parameter.
#include "tests/cli_harness.h"
#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace graindamp::testing;

namespace
{
  // The paper's scene on the rigid floor, small: 20 spheres settle for 0.05 s, 0.01 s run,
  // a snapshot every 0.005 s.
  const std::string small_rigid =
    " --set Backend/Type=rigid --set Particles/Count=20 --set 'Simulation/Settling time=0.05'"
    " --set 'Simulation/End time=0.01' --set 'Output/Particle interval=0.005'"
    " --set Output/Plots=false";

  std::string
  scene()
  {
    return std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";
  }

  // The rows of a particles.csv by time: each row's text after its time.
  std::map<double, std::vector<std::string>>
  snapshots(const std::string &path)
  {
    std::map<double, std::vector<std::string>> by_time;
    std::istringstream                         in(read_text(path));
    std::string                                line;
    std::getline(in, line); // header
    while (std::getline(in, line))
      {
        const std::size_t comma = line.find(',');
        by_time[std::atof(line.substr(0, comma).c_str())].push_back(line.substr(comma + 1));
      }
    return by_time;
  }

  std::string
  first_run()
  {
    const std::string folder = scratch_path("snapshot-first");
    const Outcome     first = run_graindamp("run " + scene() + small_rigid + " --output " + folder);
    EXPECT_EQ(first.status, 0) << first.output;
    return folder;
  }

  double
  balance_error(const std::string &folder)
  {
    const std::string summary = read_text(folder + "/summary.json");
    const std::size_t at      = summary.find("\"balance_error\": ");
    return at == std::string::npos ? 1.0 : std::atof(summary.c_str() + at + 17);
  }
} // namespace

TEST(SnapshotArrangement, ARunStartsWhereTheLastSnapshotOfAnotherLeftIt)
{
  const std::string first  = first_run();
  const auto        before = snapshots(first + "/particles.csv");
  ASSERT_GE(before.size(), 3u);

  const std::string next = scratch_path("snapshot-next");
  const Outcome     run  = run_graindamp(
    "run " + scene() + small_rigid + " --set 'Simulation/Settling time=0'" +
    " --set 'Particles/Arrangement=" + first + "/particles.csv'" + " --output " + next);
  ASSERT_EQ(run.status, 0) << run.output;
  const auto after = snapshots(next + "/particles.csv");
  ASSERT_TRUE(after.count(0.0));
  // Ids, positions, velocities and spins as the first run left them.
  EXPECT_EQ(after.at(0.0), before.rbegin()->second);
  EXPECT_LT(balance_error(next), 1e-3) << "the balance starts from the bed in contact";
  std::printf("started from the snapshot at t = %g s; energy balance error %.3g\n",
              before.rbegin()->first,
              balance_error(next));
}

TEST(SnapshotArrangement, ATimeTheUserNamesIsTheSnapshotTaken)
{
  const std::string first  = first_run();
  const auto        before = snapshots(first + "/particles.csv");
  ASSERT_GE(before.size(), 3u);
  const double       middle = std::next(before.begin())->first;
  std::ostringstream time;
  time.precision(17);
  time << middle;
  const std::string next = scratch_path("snapshot-named");
  const Outcome     run =
    run_graindamp("run " + scene() + small_rigid + " --set 'Simulation/Settling time=0'" +
                  " --set 'Particles/Arrangement=" + first + "/particles.csv'" +
                  " --set 'Particles/Arrangement time=" + time.str() + "' --output " + next);
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_EQ(snapshots(next + "/particles.csv").at(0.0), before.at(middle));
}

TEST(SnapshotArrangement, WhatASnapshotCannotBeIsRefused)
{
  const std::string first   = first_run();
  auto              refused = [&](const std::string &settings, const std::string &parameter) {
    const Outcome o = run_graindamp("run " + scene() + small_rigid + settings + " --output " +
                                    scratch_path("snapshot-refused"));
    EXPECT_EQ(o.status, 2) << settings << "\n" << o.output;
    EXPECT_NE(o.output.find(parameter), std::string::npos) << o.output;
  };
  const std::string from = " --set 'Particles/Arrangement=" + first + "/particles.csv'";
  refused(from + " --set 'Particles/Arrangement time=7'", "Particles/Arrangement time");
  refused(from + " --set 'Particles/Arrangement time=soon'", "Particles/Arrangement time");
  refused(from + " --set Particles/Radius=0.003", "Particles/Arrangement");

  const std::filesystem::path folder = scratch_path("snapshot-files");
  std::filesystem::create_directories(folder);
  // A column it does not know, a column twice.
  std::ofstream(folder / "colour.csv") << "x_m,y_m,z_m,colour\n0.25,0.25,0.02,1\n";
  refused(" --set Particles/Count=0 --set 'Particles/Arrangement=" +
            (folder / "colour.csv").string() + "'",
          "Particles/Arrangement");
  std::ofstream(folder / "twice.csv") << "x_m,y_m,z_m,x_m\n0.25,0.25,0.02,0.25\n";
  refused(" --set Particles/Count=0 --set 'Particles/Arrangement=" +
            (folder / "twice.csv").string() + "'",
          "Particles/Arrangement");
  // Overlapping by more than a settled bed's contacts (1 % of r): 2 % of r = 80 um.
  std::ofstream(folder / "deep.csv") << "x_m,y_m,z_m\n0.25,0.25,0.02\n0.25792,0.25,0.02\n";
  refused(" --set Particles/Count=0 --set 'Particles/Arrangement=" +
            (folder / "deep.csv").string() + "'",
          "Particles/Arrangement");
}

TEST(SnapshotArrangement, ColumnsInAnyOrderAndASettledOverlapAreRead)
{
  // 0.5 % of r = 20 um of overlap, as a settled bed's contacts; the columns shuffled, and a
  // velocity given only along z.
  const std::filesystem::path folder = scratch_path("snapshot-order");
  std::filesystem::create_directories(folder);
  // A velocity below the smallest normal double (the settling drag leaves such values in a
  // snapshot) reads as itself.
  std::ofstream(folder / "shuffled.csv")
    << "vz_m_s,z_m,y_m,x_m\n-0.1,0.02,0.25,0.25\n1e-315,0.02,0.25,0.25798\n";
  const std::string out = scratch_path("snapshot-order-run");
  const Outcome     o   = run_graindamp(
    "run " + scene() + small_rigid + " --set Particles/Count=0 --set 'Simulation/Settling time=0'" +
    " --set 'Particles/Arrangement=" + (folder / "shuffled.csv").string() + "' --output " + out);
  ASSERT_EQ(o.status, 0) << o.output;
  const auto after = snapshots(out + "/particles.csv");
  ASSERT_EQ(after.at(0.0).size(), 2u);
  EXPECT_EQ(after.at(0.0)[0], "0,0.25,0.25,0.02,0,0,-0.1,0,0,0,0.004,1");
  const std::string &slow = after.at(0.0)[1];
  EXPECT_EQ(slow.substr(0, 24), "1,0.25798,0.25,0.02,0,0,");
  EXPECT_NEAR(std::strtod(slow.c_str() + 24, nullptr) / 1e-315, 1.0, 1e-6) << slow;
}
