// `graindamp ensemble` and `graindamp sweep`: members that differ only in Particles/Seed.
// With no jitter of the lattice the seed changes nothing, so every member's figures are the
// same to the bit (spread 0); with the default jitter they differ. The ensemble's H1
// accelerance against the force-weighted mean of its members' folders (conj(F) A = |F|^2 H,
// so H1 = sum |F|^2 H / sum |F|^2 from each member's accelerance.csv); a member refused for
// its seed is named and left out, a blow-up gives exit status 3; a stopped ensemble
// resumes to the same files, keeping the members done; a sweep of the force finds the bare
// plate linear. Its folders and tables, and its refusals.
#include "tests/cli_harness.h"
#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <algorithm>
#include <complex>
#include <filesystem>
#include <string>

using graindamp::testing::read_csv_columns;
using graindamp::testing::read_text;
using graindamp::testing::run_graindamp;
using graindamp::testing::scratch_path;

namespace
{
  const std::string scene = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";
  const std::string small = " --set Backend/Type=modal --set Particles/Count=12 --set "
                            "\"Simulation/Settling time=0.05\" --set \"Simulation/End time=0.05\" "
                            "--set Output/Plots=false --set \"Output/Particle interval=0\"";

  // A small coupled scene on fdtd: a member in about a second.
  const std::string &fdtd = graindamp::testing::small_coupled_fdtd;
  // Six particles placed at random in a 2 cm box: seeds 1 and 8 do not fit, 2 to 7 do.
  const std::string crowded = " --set Particles/Arrangement=random --set Particles/Count=6 "
                              "--set \"Container/Size x=0.02\" --set \"Container/Size y=0.02\" "
                              "--set Container/Height=0.02";

  boost::property_tree::ptree
  ensemble(const std::string &folder)
  {
    boost::property_tree::ptree json;
    boost::property_tree::read_json(folder + "/ensemble.json", json);
    return json;
  }

  // The largest relative difference between the ensemble's H1 at the first sensor and the
  // force-weighted mean of the given members' accelerances, over the bins with force.
  double
  h1_difference(const std::string &folder, const std::vector<std::string> &members)
  {
    auto       e = read_csv_columns(folder + "/accelerance.csv");
    const auto f = e["frequency_Hz"];
    EXPECT_FALSE(f.empty()) << folder;
    std::vector<std::complex<double>> sum(f.size());
    std::vector<double>               weight(f.size());
    for (const auto &m : members)
      {
        auto a = read_csv_columns(folder + "/" + m + "/accelerance.csv");
        EXPECT_EQ(a["frequency_Hz"], f) << m;
        for (std::size_t k = 0; k < f.size(); ++k)
          {
            const double w = a["force_mag_N_s"][k] * a["force_mag_N_s"][k];
            sum[k] += w * std::polar(a["center_mag_m_s2_N"][k], a["center_phase_rad"][k]);
            weight[k] += w;
          }
      }
    double worst = 0;
    for (std::size_t k = 0; k < f.size(); ++k)
      {
        const auto h1 = std::polar(e["center_mag_m_s2_N"][k], e["center_phase_rad"][k]);
        worst         = std::max(worst, std::abs(h1 - sum[k] / weight[k]) / std::abs(h1));
        EXPECT_LE(e["center_p10_dB"][k], e["center_p50_dB"][k]);
        EXPECT_LE(e["center_p50_dB"][k], e["center_p90_dB"][k]);
        EXPECT_GE(e["center_coherence"][k], 0);
        EXPECT_LE(e["center_coherence"][k], 1);
      }
    return worst;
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

TEST(Ensemble, TheH1AccelerancesIsTheForceWeightedMeanOfItsMembers)
{
  const std::string out = scratch_path("h1");
  const auto        o   = run_graindamp("ensemble " + scene + " --members 3" + fdtd +
                               " --set Output/Plots=true --output " + out);
  ASSERT_EQ(o.status, 0) << o.output;
  // 10 significant digits in the files: the H1 computed from them agrees to about 1e-9.
  EXPECT_LT(h1_difference(out, {"member-01", "member-02", "member-03"}), 1e-8);
  // The members differ (the lattice's jitter): the coherence is below 1 somewhere.
  auto e = read_csv_columns(out + "/accelerance.csv");
  EXPECT_LT(*std::min_element(e["center_coherence"].begin(), e["center_coherence"].end()), 0.999);
  EXPECT_TRUE(std::filesystem::exists(out + "/bare-plate/accelerance.csv"));
  EXPECT_TRUE(std::filesystem::exists(out + "/accelerance.png"));
  const auto s = ensemble(out);
  EXPECT_EQ(s.get<int>("members_averaged"), 3);
  EXPECT_GT(s.get<double>("bare_plate_mode_11.frequency_Hz"), 50);
  EXPECT_GT(s.get<double>("h1.mode_11.frequency_Hz"), 50);
  // compare reads an ensemble's accelerance.csv as any other.
  const auto c = run_graindamp("compare " + out + " " + out + "/bare-plate --no-plots");
  EXPECT_EQ(c.status, 0) << c.output;
}

TEST(Ensemble, AMemberRefusedForItsSeedIsNamedAndLeftOut)
{
  const std::string out = scratch_path("refused");
  const auto        o =
    run_graindamp("ensemble " + scene + " --members 3" + fdtd + crowded + " --output " + out);
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("left out of the average: member-01: refused: Particles/Count"),
            std::string::npos)
    << o.output;
  const auto s = ensemble(out);
  EXPECT_EQ(s.get<int>("members_averaged"), 2);
  EXPECT_EQ(s.get_child("failed").size(), 1u);
  EXPECT_LT(h1_difference(out, {"member-02", "member-03"}), 1e-8);
}

TEST(Ensemble, ABlowUpGivesExitStatus3AndNoAverage)
{
  const std::string out = scratch_path("blow-up");
  const auto o = run_graindamp("ensemble " + scene + " --members 2" + fdtd + " --output " + out,
                               "GRAINDAMP_TEST_BLOW_UP_AT_STEP=2000");
  EXPECT_EQ(o.status, 3) << o.output;
  const auto s = ensemble(out);
  EXPECT_EQ(s.get<int>("members_averaged"), 0);
  EXPECT_EQ(s.get_child("failed").size(), 3u); // the bare plate and both members
  EXPECT_FALSE(std::filesystem::exists(out + "/accelerance.csv"));
  // The partial results of a blown-up member are kept, as a run's.
  EXPECT_TRUE(std::filesystem::exists(out + "/member-01/summary.json"));
}

TEST(Ensemble, SlowAStoppedEnsembleResumesKeepingTheMembersDone)
{
  const std::string reference = scratch_path("resume-reference"), out = scratch_path("resume");
  const std::string args = "ensemble " + scene + " --members 2 --peak-band 60:150" + fdtd;
  ASSERT_EQ(run_graindamp(args + " --output " + reference).status, 0);
  // SIGTERM in the first run (the bare plate): it saves its checkpoint, the rest wait.
  const auto stopped =
    run_graindamp(args + " --output " + out, "GRAINDAMP_TEST_TERM_AT_STEP=30000");
  ASSERT_EQ(stopped.status, 143) << stopped.output;
  EXPECT_NE(stopped.output.find("continue with: graindamp ensemble"), std::string::npos);
  // The command to continue repeats the options of the figures.
  EXPECT_NE(stopped.output.find("'--peak-band' '60:150' --resume"), std::string::npos)
    << stopped.output;
  EXPECT_FALSE(std::filesystem::exists(out + "/member-01/member.bin"));
  const auto resumed = run_graindamp(args + " --resume " + out);
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("continuing from"), std::string::npos) << resumed.output;
  auto same_files = [&] {
    for (const char *file : {"/accelerance.csv",
                             "/bare-plate/timeseries.csv",
                             "/member-01/timeseries.csv",
                             "/member-02/accelerance.csv"})
      EXPECT_EQ(read_text(out + file), read_text(reference + file)) << file;
  };
  same_files();
  // A member whose run did not finish (no member.bin) runs again; the others are kept.
  const auto kept_time = std::filesystem::last_write_time(out + "/member-01/member.bin");
  std::filesystem::remove(out + "/member-02/member.bin");
  const auto again = run_graindamp(args + " --resume " + out);
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(std::filesystem::last_write_time(out + "/member-01/member.bin"), kept_time);
  EXPECT_NE(again.output.find("member-02 (rank 0): ok"), std::string::npos) << again.output;
  EXPECT_EQ(again.output.find("member-01 (rank 0)"), std::string::npos) << again.output;
  same_files();
  const auto summary = ensemble(out);
  for (const auto &[key, run] : summary.get_child("runs"))
    EXPECT_EQ(run.get<bool>("kept_from_earlier_run"), run.get<std::string>("folder") != "member-02")
      << run.get<std::string>("folder");
  // Resuming with other parameters is refused, naming the parameter.
  const auto other = run_graindamp(args + " --set \"Excitation/Peak force=50\" --resume " + out);
  EXPECT_EQ(other.status, 2) << other.output;
  EXPECT_NE(other.output.find("Excitation/Peak force = '50'"), std::string::npos) << other.output;
}

TEST(Sweep, TheBarePlateIsLinearInTheForce)
{
  const std::string out = scratch_path("sweep");
  const auto o = run_graindamp("sweep " + scene + " --over \"Excitation/Peak force=50,200\"" +
                               fdtd + " --set Output/Plots=true --output " + out);
  ASSERT_EQ(o.status, 0) << o.output;
  auto t = read_csv_columns(out + "/sweep.csv");
  ASSERT_EQ(t["value"], (std::vector<double>{50, 200}));
  // The bare plate's accelerance does not depend on the force (the paper's Fig. 5).
  EXPECT_NEAR(t["bare_mode_11_frequency_Hz"][0], t["bare_mode_11_frequency_Hz"][1], 1e-9);
  EXPECT_NEAR(t["bare_mode_11_level_dB"][0], t["bare_mode_11_level_dB"][1], 1e-6);
  for (const char *value : {"/peak-force-50", "/peak-force-200"})
    {
      EXPECT_TRUE(std::filesystem::exists(out + value + "/member-01/summary.json")) << value;
      EXPECT_TRUE(std::filesystem::exists(out + value + "/accelerance.csv")) << value;
    }
  EXPECT_TRUE(std::filesystem::exists(out + "/sweep.png"));
  EXPECT_TRUE(std::filesystem::exists(out + "/peak-force-50/accelerance.png"));
  EXPECT_NE(read_text(out + "/sweep.json").find("\"parameter\": \"Excitation/Peak force\""),
            std::string::npos);
  // The parameter's unit, for the plot's legend and axis ("Peak force = 50 N").
  EXPECT_NE(read_text(out + "/sweep.json").find("\"unit\": \"N\""), std::string::npos);
}

TEST(Sweep, RefusesAnOverItCannotRead)
{
  for (const char *over : {"\"Excitation/Peak force\"",
                           "\"=1,2\"",
                           "\"Excitation/Peak force=\"",
                           "\"Particles/Seed=1,2\""})
    {
      const auto o = run_graindamp("sweep " + scene + " --over " + over);
      EXPECT_EQ(o.status, 2) << over << o.output;
      EXPECT_NE(o.output.find("--over"), std::string::npos) << over << o.output;
    }
  const auto value = run_graindamp("sweep " + scene + " --over \"Excitation/Peak force=20,x\"");
  EXPECT_EQ(value.status, 2) << value.output;
  EXPECT_NE(value.output.find("Excitation/Peak force"), std::string::npos) << value.output;
}
