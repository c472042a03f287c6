// A single run's peaks and their loss factors (src/io/run_peaks.h):
// - on a single-degree-of-freedom accelerance A / F = -w^2 / (k - m w^2 + i eta k) the
//   half-power loss factor is eta (within 1 % at 20 bins across the band), also through an
//   exponential window that widened the peak; at 2 bins across it is not given, and the
//   note says what record would resolve it;
// - the bare paper plate on modal, 2 s recorded (its corner dashpots off): every resolved
//   peak's loss factor is its damping law's, (mu + xi w^2) / w, within 1 %; summary.json and
//   peaks.csv give the peaks, and the run's last lines the first of them.
#include "src/io/run_peaks.h"

#include "tests/cli_harness.h"
#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <fstream>
#include <sstream>
#include <string>

using namespace graindamp;

namespace
{
  // A / F of a mass on a spring with structural loss eta, on bins of bin_Hz.
  FrequencyResponse
  oscillator(const double f0_Hz, const double eta, const double bin_Hz)
  {
    FrequencyResponse c;
    const double      m = 1, k = m * std::pow(2 * M_PI * f0_Hz, 2);
    for (double f = 0; f <= 4 * f0_Hz; f += bin_Hz)
      {
        const double w = 2 * M_PI * f;
        c.frequency_Hz.push_back(f);
        c.accelerance.push_back(-w * w / std::complex<double>(k - m * w * w, eta * k));
      }
    return c;
  }
} // namespace

TEST(RunPeaks, TheHalfPowerLossFactorOfAnOscillator)
{
  const double f0 = 100, eta = 0.02;
  const auto   resolved = run_peaks(oscillator(f0, eta, 0.1), 20, 300, 0);
  ASSERT_EQ(resolved.size(), 1u);
  // The accelerance's peak lies at f0 sqrt(1 + eta^2).
  EXPECT_NEAR(resolved[0].frequency_Hz, f0 * std::sqrt(1 + eta * eta), 0.01);
  EXPECT_NEAR(resolved[0].loss_factor / eta, 1, 0.01);
  EXPECT_TRUE(resolved[0].note.empty());
  // An exponential window exp(-t / tau) added 1 / (pi f0 tau) to the peak's width.
  const double tau      = 0.5;
  const auto   windowed = run_peaks(oscillator(f0, eta + 1 / (M_PI * f0 * tau), 0.1), 20, 300, tau);
  ASSERT_EQ(windowed.size(), 1u);
  EXPECT_NEAR(windowed[0].loss_factor / eta, 1, 0.02);
  // Two bins across the half-power band: not resolved, and the note says what would be.
  const auto coarse = run_peaks(oscillator(f0, eta, 1.0), 20, 300, 0);
  ASSERT_EQ(coarse.size(), 1u);
  EXPECT_TRUE(std::isnan(coarse[0].loss_factor));
  EXPECT_NE(coarse[0].note.find("not resolved"), std::string::npos) << coarse[0].note;
  EXPECT_NE(coarse[0].note.find("s or longer resolves it"), std::string::npos) << coarse[0].note;
  std::printf("oscillator at %.0f Hz, eta %.3g: %.5g at 20 bins, %.5g through a window, '%s'\n",
              f0,
              eta,
              resolved[0].loss_factor,
              windowed[0].loss_factor,
              coarse[0].note.c_str());
}

TEST(RunPeaks, TheBarePlatesLossFactorsAreItsDampingLaw)
{
  const std::string folder = graindamp::testing::scratch_path("bare_plate_peaks");
  const auto        o      = graindamp::testing::run_graindamp(
    "run " + std::string(GRAINDAMP_SOURCE_DIR) +
    "/validation/scenes/paper.prm --set Backend/Type=modal --set Particles/Count=0 --set "
                "\"Simulation/End time=2\" --set \"Plate/Corner spring damping=0\" --set "
                "Output/Plots=false --output " +
    folder);
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_NE(o.output.find("graindamp: peaks at center"), std::string::npos) << o.output;
  const double  mu = 20, xi = 5e-7; // the paper's scene's Plate/Mass and Stiffness damping
  std::ifstream csv(folder + "/peaks.csv");
  std::string   line;
  std::getline(csv, line);
  int resolved = 0;
  while (std::getline(csv, line))
    {
      std::stringstream row(line);
      std::string       sensor, rank, frequency, level, loss;
      std::getline(row, sensor, ','), std::getline(row, rank, ','),
        std::getline(row, frequency, ','), std::getline(row, level, ','),
        std::getline(row, loss, ',');
      if (loss.empty())
        continue;
      const double w = 2 * M_PI * std::stod(frequency), expected = (mu + xi * w * w) / w;
      EXPECT_NEAR(std::stod(loss) / expected, 1, 0.01) << line;
      std::printf("peak %s Hz: loss factor %s, (mu + xi w^2) / w = %.5g\n",
                  frequency.c_str(),
                  loss.c_str(),
                  expected);
      ++resolved;
    }
  EXPECT_GE(resolved, 3);
  const std::string summary = graindamp::testing::read_text(folder + "/summary.json");
  EXPECT_NE(summary.find("\"peaks\": {"), std::string::npos);
  EXPECT_NE(summary.find("\"loss_factor\": "), std::string::npos);
}
