// The bare plate's accelerance from its own modes (src/app/bare_plate_response.h), which a
// run with particles draws beside its own, against a run of the bare plate on the same
// backend (the paper's plate, its corner dashpots on, 1 s recorded): the peaks within
// 0.05 % and 0.3 dB, the curve within 1 dB RMS over the band (0.63 dB, the antiresonances'
// depths; 2.7 dB without the residual modes' static compliance), on fem and fdtd.
#include "src/app/bare_plate_response.h"
#include "src/coupling/coupled_simulation.h"
#include "src/io/spectra.h"
#include "src/io/spectral_metrics.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

using namespace graindamp;

class BarePlateResponseOf : public ::testing::TestWithParam<std::string>
{};

TEST_P(BarePlateResponseOf, SlowAgreesWithARunOfTheBarePlate)
{
  const Scene s = Scene::load(std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm",
                              {"Backend/Type=" + GetParam(),
                               "Particles/Count=0",
                               "Simulation/End time=1",
                               "Output/Plots=false"});
  CoupledSimulation simulation(s);
  const RunResult   r = simulation.simulate();
  ASSERT_EQ(r.status, "ok");
  const Accelerance run  = compute_accelerance(r.record.spectra, 0, 1000);
  const auto        bare = bare_plate_response(s, GetParam(), run.frequency_Hz);
  ASSERT_GT(bare.modes, 20);
  FrequencyResponse measured, superposed;
  measured.frequency_Hz = superposed.frequency_Hz = run.frequency_Hz;
  measured.accelerance                            = run.accelerance[0];
  superposed.accelerance                          = bare.accelerance[0];
  for (const auto &f : run.force_spectrum_N_s)
    measured.force_N_s.push_back(std::abs(f));
  ComparisonSettings settings;
  settings.low_Hz = 20, settings.high_Hz = 1000;
  const CurveComparison c = compare_curves(measured, superposed, settings);
  EXPECT_EQ(c.unmatched_peaks, 0);
  EXPECT_LT(c.worst_frequency_error, 5e-4);
  EXPECT_LT(c.worst_level_difference_dB, 0.3);
  EXPECT_LT(c.db_rms, 1.0);
  std::printf("%s: %d modes superposed against the bare run: %.2f dB RMS, peaks within %.2e "
              "and %.2f dB\n",
              GetParam().c_str(),
              bare.modes,
              c.db_rms,
              c.worst_frequency_error,
              c.worst_level_difference_dB);
}

INSTANTIATE_TEST_SUITE_P(Backends,
                         BarePlateResponseOf,
                         ::testing::Values("fem", "fdtd"),
                         [](const auto &test_info) { return test_info.param; });
