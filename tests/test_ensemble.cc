// `graindamp ensemble`: members that differ only in Particles/Seed. With no jitter of the
// lattice the seed changes nothing, so every member's figures are the same to the bit
// (spread 0); with the default jitter they differ. Its folders and tables, and its
// refusals.
#include "tests/cli_harness.h"
#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <filesystem>
#include <string>

using graindamp::testing::run_graindamp;
using graindamp::testing::scratch_path;

namespace
{
  const std::string scene = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";
  const std::string small = " --set Backend/Type=modal --set Particles/Count=12 --set "
                            "\"Simulation/Settling time=0.05\" --set \"Simulation/End time=0.05\" "
                            "--set Output/Plots=false --set \"Output/Particle interval=0\"";

  boost::property_tree::ptree
  ensemble(const std::string &folder)
  {
    boost::property_tree::ptree json;
    boost::property_tree::read_json(folder + "/ensemble.json", json);
    return json;
  }
} // namespace

TEST(Ensemble, TheSeedAloneSetsTheMembersApart)
{
  const std::string same = scratch_path("same"), jittered = scratch_path("jittered");
  const auto        a = run_graindamp("ensemble " + scene + " --members 3" + small +
                                 " --set \"Particles/Lattice jitter=0\" --output " + same,
                               "XDG_CACHE_HOME=" + scratch_path("cache"));
  ASSERT_EQ(a.status, 0) << a.output;
  for (const char *member : {"/member-01", "/member-02", "/member-03"})
    EXPECT_TRUE(std::filesystem::exists(same + member + "/summary.json")) << member;
  EXPECT_TRUE(std::filesystem::exists(same + "/ensemble.csv"));
  const auto s = ensemble(same);
  EXPECT_EQ(s.get<int>("members"), 3);
  for (const char *f : {"peak_frequency_Hz",
                        "peak_level_dB",
                        "dissipated_particles_J",
                        "peak_acceleration_m_s2",
                        "rms_acceleration_m_s2",
                        "balance_error"})
    {
      EXPECT_EQ(s.get<double>(std::string("figures.") + f + ".standard_deviation"), 0) << f;
      EXPECT_GT(std::abs(s.get<double>(std::string("figures.") + f + ".mean")), 0) << f;
    }
  const auto b =
    run_graindamp("ensemble " + scene + " --members 2" + small + " --output " + jittered,
                  "XDG_CACHE_HOME=" + scratch_path("cache"));
  ASSERT_EQ(b.status, 0) << b.output;
  const auto j = ensemble(jittered);
  EXPECT_GT(j.get<double>("figures.dissipated_particles_J.standard_deviation"), 0);
  EXPECT_LE(j.get<double>("figures.dissipated_particles_J.min"),
            j.get<double>("figures.dissipated_particles_J.mean"));
}

TEST(Ensemble, RefusesNoMembersAndASeedOfItsOwn)
{
  const auto none = run_graindamp("ensemble " + scene + " --members 0");
  EXPECT_EQ(none.status, 2) << none.output;
  EXPECT_NE(none.output.find("--members"), std::string::npos) << none.output;
  const auto seed = run_graindamp("ensemble " + scene + " --members 2 --set Particles/Seed=4");
  EXPECT_EQ(seed.status, 2) << seed.output;
  EXPECT_NE(seed.output.find("Particles/Seed"), std::string::npos) << seed.output;
  const auto band = run_graindamp("ensemble " + scene + " --members 2 --peak-band 150:60");
  EXPECT_EQ(band.status, 2) << band.output;
}
