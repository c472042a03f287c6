// Comparing accelerances (src/io/spectral_metrics, src/io/frequency_response_file and
// `graindamp compare`): the figures against closed forms, the readers against curves
// written in each format, and the command's refusals of what it cannot read.
#include "src/base/errors.h"
#include "src/io/frequency_response_file.h"
#include "src/io/spectral_metrics.h"

#include "tests/cli_harness.h"
#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

using namespace graindamp;
using graindamp::testing::run_graindamp;
using graindamp::testing::scratch_path;

namespace
{
  using Complex = std::complex<double>;

  // The accelerance of a mass m on a spring of natural frequency f0 and damping ratio
  // zeta: H = -omega^2 / (m (omega0^2 - omega^2 + 2 i zeta omega0 omega)).
  Complex
  oscillator(const double f, const double f0, const double zeta = 0.01, const double m = 1)
  {
    const double w = 2 * M_PI * f, w0 = 2 * M_PI * f0;
    return -w * w / (m * Complex(w0 * w0 - w * w, 2 * zeta * w0 * w));
  }

  FrequencyResponse
  sampled(const std::function<Complex(double)> &h,
          const double                          df,
          const double                          top,
          const std::string                    &name = "center")
  {
    FrequencyResponse c;
    c.name = name;
    for (double f = 0; f <= top + 1e-9; f += df)
      c.frequency_Hz.push_back(f), c.accelerance.push_back(h(f));
    return c;
  }

  void
  write_text(const std::string &path, const std::string &text)
  {
    std::ofstream(path) << text;
  }

  // One dataset 58 in the layout of the universal file format (records 1 to 12, fixed
  // width): function type 4, evenly spaced, complex double (ordinate type 6), or unevenly
  // spaced (abscissa first, 13 wide).
  std::string
  uff58(const std::vector<double>  &f,
        const std::vector<Complex> &values,
        const int                   numerator_kind,
        const std::string          &numerator_units,
        const bool                  even          = true,
        const int                   function_type = 4)
  {
    char        line[200];
    std::string s = "    -1\n    58\nmeasured point 3\nNONE\n16-Dec-26 12:00:00\nNONE\nNONE\n";
    std::snprintf(line,
                  sizeof line,
                  "%5i%10i%5i%10i %10s%10i%4i %10s%10i%4i\n",
                  function_type,
                  1,
                  1,
                  0,
                  "NONE",
                  3,
                  3,
                  "NONE",
                  1,
                  3);
    s += line;
    std::snprintf(line,
                  sizeof line,
                  "%10i%10i%10i%13.5e%13.5e%13.5e\n",
                  6,
                  static_cast<int>(f.size()),
                  even ? 1 : 0,
                  even ? f[0] : 0.0,
                  even ? f[1] - f[0] : 0.0,
                  0.0);
    s += line;
    std::snprintf(line, sizeof line, "%10i%5i%5i%5i %-20s %-20s\n", 18, 0, 0, 0, "Frequency", "Hz");
    s += line;
    std::snprintf(line,
                  sizeof line,
                  "%10i%5i%5i%5i %-20s %-20s\n",
                  numerator_kind,
                  1,
                  0,
                  0,
                  "Response",
                  numerator_units.c_str());
    s += line;
    std::snprintf(line, sizeof line, "%10i%5i%5i%5i %-20s %-20s\n", 13, 0, 1, 0, "Force", "N");
    s += line;
    std::snprintf(line, sizeof line, "%10i%5i%5i%5i %-20s %-20s\n", 0, 0, 0, 0, "NONE", "NONE");
    s += line;
    for (std::size_t k = 0; k < f.size(); ++k)
      {
        if (even)
          std::snprintf(line,
                        sizeof line,
                        "%20.11e%20.11e%s",
                        values[k].real(),
                        values[k].imag(),
                        k % 2 == 1 || k + 1 == f.size() ? "\n" : "");
        else
          std::snprintf(
            line, sizeof line, "%13.5e%20.11e%20.11e\n", f[k], values[k].real(), values[k].imag());
        s += line;
      }
    return s + "    -1\n";
  }
} // namespace

TEST(SpectralMetrics, ScaledCurveDiffersByItsDecibelsAndPeaksFallWhereTheyAre)
{
  // Two oscillators at 101.3 and 347.9 Hz on a 2 Hz grid, each half-power band 4 bins
  // wide (2 zeta f = 8 Hz): the parabola in dB finds each within 5 % of a bin and its
  // level within 0.05 dB; twice the curve is 6.0206 dB above at every bin.
  auto h = [](double f) { return oscillator(f, 101.3, 0.04) + 0.5 * oscillator(f, 347.9, 0.0115); };
  const FrequencyResponse a = sampled(h, 2, 1000);
  FrequencyResponse       b = a;
  for (auto &v : b.accelerance)
    v *= 2;
  const CurveComparison c = compare_curves(a, b, {});
  EXPECT_NEAR(c.db_rms, 20 * std::log10(2.0), 1e-9);
  EXPECT_EQ(c.bins, 491); // 20, 22, ..., 1000
  ASSERT_EQ(c.peaks.size(), 2u);
  const auto fine = sampled(h, 0.001, 400);
  for (const PeakPair &p : c.peaks)
    {
      const SpectralPeak exact =
        strongest_peak(fine, p.reference.frequency_Hz - 3, p.reference.frequency_Hz + 3);
      EXPECT_NEAR(p.reference.frequency_Hz, exact.frequency_Hz, 0.1);
      EXPECT_NEAR(p.reference.level_dB, exact.level_dB, 0.05);
      EXPECT_NEAR(p.level_difference_dB, 20 * std::log10(2.0), 1e-9);
      EXPECT_NEAR(p.frequency_error, 0, 1e-12);
    }
}

TEST(SpectralMetrics, ShiftedResonanceIsFoundAndAWeakForceExcludesItsBins)
{
  // A resonance moved by 1 % is paired with the reference's at +1 % (within 1e-4); the
  // bins where |F| < 0.1 max |F| are not counted.
  const FrequencyResponse a = sampled([](double f) { return oscillator(f, 200); }, 1, 1000);
  FrequencyResponse       b = sampled([](double f) { return oscillator(f, 202); }, 1, 1000);
  const CurveComparison   c = compare_curves(a, b, {});
  ASSERT_EQ(c.peaks.size(), 1u);
  EXPECT_NEAR(c.peaks[0].frequency_error, 0.01, 1e-4);
  EXPECT_EQ(c.unmatched_peaks, 0);
  FrequencyResponse weak = a;
  for (const double f : a.frequency_Hz)
    weak.force_N_s.push_back(f < 500 ? 1.0 : 0.05);
  EXPECT_EQ(compare_curves(weak, b, {}).bins, 480); // 20 to 499 Hz
  // No peak of the other within 5 %: unmatched.
  const FrequencyResponse far = sampled([](double f) { return oscillator(f, 240); }, 1, 1000);
  EXPECT_EQ(compare_curves(a, far, {}).unmatched_peaks, 1);
}

TEST(SpectralMetrics, OtherGridIsReadLinearlyInLogFrequency)
{
  // |H| = f^2 is a straight line in dB over log f: read at other frequencies from a
  // log-spaced grid it is exact, so the dB RMS is round-off.
  const FrequencyResponse a = sampled([](double f) { return Complex(f * f, 0); }, 1, 1000);
  FrequencyResponse       b;
  b.name = "log";
  for (double f = 10; f < 1100; f *= 1.05)
    b.frequency_Hz.push_back(f), b.accelerance.push_back(Complex(0, f * f));
  const CurveComparison c = compare_curves(a, b, {});
  EXPECT_EQ(c.bins, 981);
  EXPECT_LT(c.db_rms, 1e-9);
}

TEST(FrequencyResponseFiles, CsvInDecibelsOrMagnitudeAndPhaseInEitherUnit)
{
  const std::string db = scratch_path("db.csv"), mag = scratch_path("mag.csv");
  write_text(db, "frequency_Hz,plate_dB\n10,0\n20,20\n30,-20\n");
  write_text(
    mag,
    "frequency_Hz,a_mag_g_N,a_phase_deg,force_mag_N_s\n10,1,90,0.5\n20,2,180,0.5\n30,3,0,0.5\n");
  const auto d = read_frequency_response_csv(db, "OTHER");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].name, "plate");
  EXPECT_FALSE(d[0].has_phase);
  EXPECT_NEAR(std::abs(d[0].accelerance[1]), 10, 1e-12);
  EXPECT_NEAR(std::abs(d[0].accelerance[2]), 0.1, 1e-12);
  const auto m = read_frequency_response_csv(mag, "OTHER");
  ASSERT_EQ(m.size(), 1u);
  EXPECT_TRUE(m[0].has_phase);
  EXPECT_NEAR(m[0].accelerance[0].imag(), 9.80665, 1e-12); // 1 g/N at 90 degrees
  EXPECT_NEAR(m[0].accelerance[1].real(), -2 * 9.80665, 1e-12);
  ASSERT_EQ(m[0].force_N_s.size(), 3u);
}

TEST(FrequencyResponseFiles, Uff58MobilityAndReceptanceBecomeAccelerance)
{
  // A mobility (velocity over force) on an even grid and a receptance on an uneven one,
  // in double precision: read back as i omega Y and -omega^2 R, to the file's 12 digits.
  std::vector<double>  f;
  std::vector<Complex> y;
  for (int k = 0; k < 50; ++k)
    f.push_back(10.0 + 5 * k),
      y.push_back(oscillator(f.back(), 120) / Complex(0, 2 * M_PI * f.back()));
  const std::string    file = scratch_path("measured.uff");
  std::vector<Complex> r;
  for (std::size_t k = 0; k < f.size(); ++k)
    r.push_back(y[k] / Complex(0, 2 * M_PI * f[k]));
  write_text(file, uff58(f, y, 11, "m/s") + uff58(f, r, 8, "m", false));
  const auto curves = read_frequency_responses(file, "OTHER");
  ASSERT_EQ(curves.size(), 2u);
  EXPECT_EQ(curves[0].name, "measured point 3");
  for (const auto &c : curves)
    for (std::size_t k = 0; k < f.size(); ++k)
      {
        EXPECT_NEAR(c.frequency_Hz[k], f[k], 1e-9 * f[k]);
        const Complex exact = oscillator(f[k], 120);
        EXPECT_LT(std::abs(c.accelerance[k] - exact), 1e-9 * std::abs(exact)) << k;
      }
  // A time record only (function type 1): nothing to compare.
  write_text(file, uff58(f, y, 12, "m/s^2", true, 1));
  EXPECT_THROW(read_frequency_responses(file, "OTHER"), InputError);
}

TEST(CompareCommand, ComparesAFolderWithAMeasurementAndRefusesWhatItCannotRead)
{
  // A "results folder" holding only an accelerance, and a measurement of the same curve
  // 1 dB higher on the same bins, as UFF58: 1.000 dB RMS, exit status 0, its files
  // written.
  const std::string folder = scratch_path("run");
  std::filesystem::create_directories(folder);
  {
    std::ofstream out(folder + "/accelerance.csv");
    out.precision(12);
    out << "frequency_Hz,center_mag_m_s2_N,center_dB,center_phase_rad,force_mag_N_s\n";
    for (int k = 0; k <= 600; ++k)
      {
        const Complex h = oscillator(2.0 * k, 150);
        out << 2.0 * k << ',' << std::abs(h) << ',' << 20 * std::log10(std::abs(h)) << ','
            << std::arg(h) << ",1\n";
      }
  }
  std::vector<double>  f;
  std::vector<Complex> a;
  for (int k = 1; k < 500; ++k)
    f.push_back(2.0 * k), a.push_back(std::pow(10.0, 0.05) * oscillator(2.0 * k, 150));
  const std::string measured = scratch_path("measured.unv");
  write_text(measured, uff58(f, a, 12, "m/s^2"));
  const auto ok = run_graindamp("compare " + folder + " " + measured + " --band 1000 --no-plots");
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_NE(ok.output.find("1.000 dB RMS"), std::string::npos) << ok.output;
  EXPECT_TRUE(std::filesystem::exists(folder + "/comparison/comparison.json"));
  EXPECT_TRUE(std::filesystem::exists(folder + "/comparison/comparison.csv"));

  // Each refusal: exit status 2 and a message that says what is wrong.
  const std::string bad     = scratch_path("bad.csv");
  auto              refused = [&](const std::string &text,
                     const std::string &expected,
                     const std::string &file_name,
                     const std::string &options = "") {
    const std::string path = scratch_path(file_name);
    write_text(path, text);
    const auto r = run_graindamp("compare " + folder + " " + path + " --no-plots" + options);
    EXPECT_EQ(r.status, 2) << text << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
  };
  refused("f,center_dB\n1,2\n2,3\n3,4\n", "frequency_Hz column", "bad.csv");
  refused("frequency_Hz,center_mag_mm_s2_N\n1,2\n2,3\n3,4\n",
          "column 'center_mag_mm_s2_N'",
          "bad.csv");
  refused("frequency_Hz,center_dB\n1,2\n2,x\n3,4\n", "line 3, column 2", "bad.csv");
  refused("frequency_Hz,center_dB\n1,2\n3,3\n2,4\n", "increase", "bad.csv");
  refused(uff58(f, a, 12, "in/s^2"), "UFF58 ordinate units", "bad.uff");
  refused(uff58(f, a, 12, "m/s^2", true, 1), "function type 4", "bad.uff");
  refused(uff58(f, a, 12, "m/s^2").substr(0, 300), "cut short", "bad.uff");
  refused(uff58(f, a, 12, "m/s^2").substr(0, 2000), "499 data points", "bad.uff");
  refused("frequency_Hz,center_dB\n1,2\n2,3\n3,4\n", "--band", "fine.csv", " --band 30:20");
  refused("frequency_Hz,other_dB,more_dB\n1,2,1\n2,3,1\n3,4,1\n",
          "one of the curves other, more",
          "two.csv");
  const auto missing = run_graindamp("compare " + folder + " " + scratch_path("none.csv"));
  EXPECT_EQ(missing.status, 2) << missing.output;
}
