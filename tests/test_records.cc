// The run's records (src/io/decimating_filter.h, src/io/spectra.h):
// - the decimating filter's design meets its specification, measured apart from the
//   design's own FFT (its response at random frequencies and densely past the edge), and
//   it keeps sample times: a passband sine comes out where it was, a stopband sine does
//   not come out;
// - its outputs run from before the first input to after the last, the rest values
//   outside;
// - stopped, saved, loaded into another filter and continued, it gives bit for bit what an
//   uninterrupted one gives, in the middle of the record and of its drain;
// - the chirp z-transform of a decimated record is its DTFT on the full-rate bins;
// - in one run, the accelerance of the decimated record agrees with the full-rate one
//   within 0.01 dB over the band (bare plate with and without an exponential window; with
//   the paper's particles in a slow test).
#include "src/coupling/coupled_simulation.h"
#include "src/coupling/scene.h"
#include "src/io/decimating_filter.h"
#include "src/io/spectra.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace graindamp;

namespace
{
  // The paper's fdtd plate step.
  constexpr double paper_step_s = 5.242446633809042e-07;

  // |H(f)| of the filter's taps (h_{-D..D}), f in Hz, summed directly.
  double
  response(const DecimatingFilter &filter, const double f_Hz)
  {
    const auto  &h   = filter.taps();
    const long   D   = static_cast<long>(h.size() / 2);
    const double dt  = filter.figures().specification.input_step_s;
    double       sum = h[D];
    for (long j = 1; j <= D; ++j)
      sum += 2 * h[D + j] * std::cos(2 * M_PI * f_Hz * j * dt);
    return std::abs(sum);
  }

  // Every output of the filter for the inputs x (one channel), drained: index and value.
  std::vector<std::pair<long, double>>
  filtered(DecimatingFilter &filter, const std::vector<double> &x)
  {
    std::vector<std::pair<long, double>> out;
    for (const double v : x)
      if (filter.push(&v))
        out.emplace_back(filter.output_index(), filter.output()[0]);
    while (filter.drain())
      out.emplace_back(filter.output_index(), filter.output()[0]);
    return out;
  }

  double
  decibel_difference(const std::complex<double> a, const std::complex<double> b)
  {
    return 20 * std::log10(std::abs(a) / std::abs(b));
  }
} // namespace

TEST(DecimatingFilter, DesignMeetsItsSpecification)
{
  for (const auto &spec : {DecimatingFilter::timeseries(19, paper_step_s),
                           DecimatingFilter::spectra(1000, paper_step_s)})
    {
      const DecimatingFilter filter(spec, 1);
      const auto            &f = filter.figures();
      EXPECT_GE(f.stopband_attenuation_dB, 140);
      EXPECT_LT(f.passband_ripple_dB, 1e-5);
      EXPECT_LE(spec.stopband_edge_Hz, 0.5 / (spec.stride * spec.input_step_s) * (1 + 1e-12));
      // Apart from the design's grid: the response at random frequencies.
      std::mt19937                           random(7);
      std::uniform_real_distribution<double> pass(0, spec.passband_edge_Hz);
      std::uniform_real_distribution<double> stop(spec.stopband_edge_Hz, 0.5 / spec.input_step_s);
      double                                 ripple = 0, leak = 0;
      for (int i = 0; i < 1000; ++i)
        {
          ripple = std::max(ripple, std::abs(response(filter, pass(random)) - 1));
          leak   = std::max(leak, response(filter, stop(random)));
        }
      // The first 20 lobes past the edge, where Kaiser's lobes are largest, 64 points each.
      const double lobe_Hz = 1 / (f.taps * spec.input_step_s);
      for (int i = 0; i <= 20 * 64; ++i)
        leak = std::max(leak, response(filter, spec.stopband_edge_Hz + i * lobe_Hz / 64));
      EXPECT_GE(-20 * std::log10(leak), 140 - 0.01);
      EXPECT_NEAR(-20 * std::log10(leak), f.stopband_attenuation_dB, 0.02);
      EXPECT_LT(20 * std::log10(1 + ripple), 1e-5);
      std::printf("stride %ld: %ld taps, delay %.3g s, pass %.6g Hz, stop %.6g Hz; measured: "
                  "ripple %.2e dB, attenuation %.2f dB (summed directly %.2f dB)\n",
                  spec.stride,
                  f.taps,
                  f.group_delay_s(),
                  spec.passband_edge_Hz,
                  spec.stopband_edge_Hz,
                  f.passband_ripple_dB,
                  f.stopband_attenuation_dB,
                  -20 * std::log10(leak));
    }
}

TEST(DecimatingFilter, AFilterLongerThanItsMeasuringGridIsMeasuredOnIt)
{
  // A stride of 6e4 (a plate step far below the sample interval) designs 5e6 taps, more than
  // the 2^22 points of the grid its response is measured on: the taps fold onto the grid
  // (which samples the response exactly all the same) instead of writing past it; the
  // estimate of its memory, made before it is built, holds it.
  const auto             spec = DecimatingFilter::timeseries(60000, 1e-9);
  const DecimatingFilter filter(spec, 1);
  const auto            &f = filter.figures();
  EXPECT_GT(f.taps, 1L << 22);
  EXPECT_GE(f.stopband_attenuation_dB, 140);
  EXPECT_LT(f.passband_ripple_dB, 1e-4);
  const double bytes = DecimatingFilter::memory_bytes(spec, 1);
  EXPECT_GE(bytes, 3.0 * sizeof(double) * static_cast<double>(f.taps));
  EXPECT_LE(bytes, 3.5 * sizeof(double) * static_cast<double>(f.taps));
  std::printf("stride %ld: %ld taps, attenuation %.2f dB, ripple %.2e dB, memory %.0f MB\n",
              spec.stride,
              f.taps,
              f.stopband_attenuation_dB,
              f.passband_ripple_dB,
              bytes / 1e6);
}

TEST(DecimatingFilter, KeepsTheTimesOfThePassbandAndRemovesTheStopband)
{
  const auto       spec = DecimatingFilter::timeseries(19, paper_step_s);
  const double     dt = spec.input_step_s, rate = 1 / (spec.stride * dt);
  const long       n = 40000;
  DecimatingFilter a(spec, 2), b(spec, 2);
  const long       D = a.figures().delay;
  // A passband sine (0.35 of the output rate) and one above the output's Nyquist
  // frequency (0.62), which decimation without a filter would fold to 0.38.
  const double f_pass = 0.35 * rate, f_stop = 0.62 * rate;
  double       worst_pass = 0, worst_stop = 0;
  for (long k = 0; k < n; ++k)
    {
      const double x[2] = {std::sin(2 * M_PI * f_pass * k * dt + 0.3),
                           std::sin(2 * M_PI * f_stop * k * dt + 0.3)};
      if (a.push(x))
        {
          const long m = a.output_index(), centre = m * spec.stride;
          if (centre - D < 0 || centre + D >= n)
            continue; // the window reaches outside the record
          const double t = centre * dt;
          worst_pass =
            std::max(worst_pass, std::abs(a.output()[0] - std::sin(2 * M_PI * f_pass * t + 0.3)));
          worst_stop = std::max(worst_stop, std::abs(a.output()[1]));
        }
    }
  EXPECT_LT(worst_pass, 1e-6) << "the sample at m stride dt is the signal at that time";
  EXPECT_LT(worst_stop, 1e-7) << "140 dB";
  std::printf("passband sine: largest error %.2e; stopband sine: largest output %.2e\n",
              worst_pass,
              worst_stop);
}

TEST(DecimatingFilter, OutputsSpanTheFiltersWholeAnswerWithTheRestOutside)
{
  const auto       spec = DecimatingFilter::timeseries(7, 1e-6);
  DecimatingFilter filter(spec, 1);
  const long       D = filter.figures().delay, M = spec.stride, n = 1000;
  filter.set_rest_values({2.5});
  const auto out = filtered(filter, std::vector<double>(n, 2.5));
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.front().first, -(D / M));
  EXPECT_EQ(out.back().first, (n - 1 + D) / M);
  EXPECT_EQ(static_cast<long>(out.size()), (n - 1 + D) / M + D / M + 1);
  for (const auto &[m, y] : out)
    EXPECT_NEAR(y, 2.5, 1e-14) << "a record at rest stays at rest; m = " << m;
  // An impulse at input 0: the outputs are the taps at the strides, the largest at m = 0.
  DecimatingFilter    impulse(spec, 1);
  std::vector<double> x(n, 0.0);
  x[0]                = 1;
  const auto response = filtered(impulse, x);
  for (const auto &[m, y] : response)
    EXPECT_EQ(y, std::abs(m * M) <= D ? impulse.taps()[D - m * M] : 0.0) << m;
}

TEST(DecimatingFilter, SavedLoadedAndContinuedIsBitIdentical)
{
  const auto                       spec = DecimatingFilter::spectra(1000, paper_step_s);
  std::mt19937                     random(3);
  std::normal_distribution<double> noise;
  const long                       n = 30000;
  std::vector<double>              x(2 * n);
  for (double &v : x)
    v = noise(random);
  auto all_outputs = [&](DecimatingFilter &f, long from, long until, auto &out) {
    for (long k = from; k < until; ++k)
      if (f.push(&x[2 * k]))
        out.push_back(f.output());
  };
  DecimatingFilter                 whole(spec, 2);
  std::vector<std::vector<double>> reference;
  whole.set_rest_values({0.25, -1});
  all_outputs(whole, 0, n, reference);
  while (whole.drain())
    reference.push_back(whole.output());
  // Stopped after `stop` inputs (mid-stride, in the pre-roll, at the end), or in the drain
  // after `drained` outputs.
  for (const long stop : {0L, 1L, 1237L, 2917L, 15001L, n})
    for (const int drained : {0, 3})
      {
        if (drained > 0 && stop != n)
          continue;
        DecimatingFilter                 first(spec, 2);
        std::vector<std::vector<double>> out;
        first.set_rest_values({0.25, -1});
        all_outputs(first, 0, stop, out);
        for (int d = 0; d < drained && first.drain(); ++d)
          out.push_back(first.output());
        std::stringstream state;
        first.save_state(state);
        DecimatingFilter second(spec, 2); // rest values from the state
        second.load_state(state);
        all_outputs(second, stop, n, out);
        while (second.drain())
          out.push_back(second.output());
        ASSERT_EQ(out.size(), reference.size()) << "stopped at " << stop;
        for (std::size_t k = 0; k < out.size(); ++k)
          for (int c = 0; c < 2; ++c)
            ASSERT_EQ(out[k][c], reference[k][c]) << "stopped at " << stop << ", output " << k;
      }
  // Another design's state is refused.
  std::stringstream state;
  whole.save_state(state);
  DecimatingFilter other(DecimatingFilter::spectra(900, paper_step_s), 2);
  EXPECT_THROW(other.load_state(state), std::runtime_error);
}

TEST(DecimatedSpectrum, IsTheRecordsDtftOnTheFullRateBins)
{
  std::mt19937                     random(11);
  std::normal_distribution<double> noise;
  const long                       L = 300, first = -7, stride = 13, period = 3901;
  const double                     dt = 1e-4, tau = 0.05;
  std::vector<double>              x(L);
  for (double &v : x)
    v = noise(random);
  const std::size_t bins = 150;
  for (const double window : {0.0, tau})
    {
      const auto X     = decimated_spectrum(x, first, stride, period, dt, window, bins);
      double     worst = 0, scale = 0;
      for (std::size_t k = 0; k < bins; ++k)
        {
          std::complex<long double> sum = 0;
          for (long m = 0; m < L; ++m)
            {
              const long double t = (first + m) * stride * static_cast<long double>(dt);
              const long double w = window > 0 ? std::exp(-t / window) : 1.0L;
              sum +=
                x[m] * w *
                std::exp(
                  std::complex<long double>(0, -2 * M_PIl * k * (first + m) * stride / period));
            }
          const std::complex<double> direct(static_cast<double>(sum.real() * stride * dt),
                                            static_cast<double>(sum.imag() * stride * dt));
          worst = std::max(worst, std::abs(X[k] - direct));
          scale = std::max(scale, std::abs(direct));
        }
      EXPECT_LT(worst / scale, 1e-12) << "window " << window;
    }
  // Stride 1 from t = 0 on the record's own bins: the FFT's spectrum.
  const auto fft   = real_spectrum(x, dt, 0, L / 2 + 1);
  const auto chirp = decimated_spectrum(x, 0, 1, L, dt, 0, L / 2 + 1);
  for (long k = 0; k <= L / 2; ++k)
    EXPECT_LT(std::abs(fft[k] - chirp[k]), 1e-12 * std::abs(fft[0]) + 1e-13) << k;
}

namespace
{
  // The largest |dB| and phase differences, over (0, band], between the accelerance of the
  // decimated record and that of the full-rate one (timeseries rows at every step: no
  // filter), from one run.
  void
  expect_decimated_spectra_agree(const std::vector<std::string> &overrides)
  {
    std::vector<std::string> o = {"Output/Sample interval=0", "Output/Plots=false"};
    o.insert(o.end(), overrides.begin(), overrides.end());
    const Scene s =
      Scene::load(std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm", o);
    CoupledSimulation simulation(s);
    const RunResult   r = simulation.simulate();
    ASSERT_EQ(r.status, "ok");
    const RunRecord &record = r.record;
    ASSERT_EQ(record.stride, 1);
    ASSERT_EQ(static_cast<long>(record.sample_force_N.size()), record.steps);
    ASSERT_GT(record.spectra.stride, 100) << "the spectra's record is decimated";
    std::vector<std::vector<double>> acceleration(record.samples.size());
    for (std::size_t k = 0; k < record.samples.size(); ++k)
      for (const auto &sample : record.samples[k])
        acceleration[k].push_back(sample.acceleration_m_s2);
    const double      band   = s.simulation.frequency_band_Hz;
    const double      window = s.output.exponential_window_s;
    const Accelerance full =
      compute_accelerance(record.sample_force_N, acceleration, record.plate_step_s, window, band);
    const Accelerance decimated = compute_accelerance(record.spectra, window, band);
    ASSERT_EQ(full.frequency_Hz.size(), decimated.frequency_Hz.size());
    ASSERT_GT(full.frequency_Hz.size(), 40u);
    double worst_dB = 0, worst_phase = 0, at_Hz = 0;
    for (std::size_t k = 1; k < full.frequency_Hz.size(); ++k)
      {
        ASSERT_EQ(full.frequency_Hz[k], decimated.frequency_Hz[k]);
        for (std::size_t c = 0; c < full.accelerance.size(); ++c)
          {
            const double d =
              std::abs(decibel_difference(decimated.accelerance[c][k], full.accelerance[c][k]));
            if (d > worst_dB)
              worst_dB = d, at_Hz = full.frequency_Hz[k];
            worst_phase =
              std::max(worst_phase,
                       std::abs(std::arg(decimated.accelerance[c][k] / full.accelerance[c][k])));
          }
      }
    EXPECT_LT(worst_dB, 0.01);
    EXPECT_LT(worst_phase, 1e-3);
    std::printf("%ld plate steps -> %zu samples (stride %ld, %ld taps): largest difference over "
                "(0, %g Hz] %.2e dB (at %.1f Hz), %.2e rad\n",
                record.steps,
                record.spectra.force_N.size(),
                record.spectra.stride,
                record.spectra_filter.taps,
                band,
                worst_dB,
                at_Hz,
                worst_phase);
  }
} // namespace

TEST(RunRecords, DecimatedSpectraAgreeWithTheFullRateOnes)
{
  expect_decimated_spectra_agree({"Particles/Count=0", "Simulation/End time=0.05"});
  expect_decimated_spectra_agree(
    {"Particles/Count=0", "Simulation/End time=0.05", "Output/Exponential window=0.01"});
}

// The particles' impacts: the plate's acceleration at its broadest.
TEST(RunRecords, SlowDecimatedSpectraAgreeWithTheFullRateOnesWithParticles)
{
  expect_decimated_spectra_agree({"Simulation/End time=0.2"});
}

// Only what the scene needs: without an excitation (a peak force of 0, or a rigid floor,
// which ignores one) no spectra's record is kept or filtered, and the timeseries is the
// same; with one it is.
TEST(RunRecords, NoSpectraWithoutAnExcitation)
{
  const std::string scene = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";
  for (const std::vector<std::string> &o : {std::vector<std::string>{"Excitation/Peak force=0"},
                                            std::vector<std::string>{"Backend/Type=rigid"}})
    {
      std::vector<std::string> overrides = {"Particles/Count=0", "Simulation/End time=0.01"};
      overrides.insert(overrides.end(), o.begin(), o.end());
      CoupledSimulation simulation(Scene::load(scene, overrides));
      const RunResult   r = simulation.simulate();
      ASSERT_EQ(r.status, "ok") << o[0];
      EXPECT_FALSE(r.record.spectra_kept) << o[0];
      EXPECT_TRUE(r.record.spectra.force_N.empty()) << o[0];
      EXPECT_GE(r.record.rows, 100) << o[0]; // 10 ms every 1e-5 s
    }
  CoupledSimulation excited(Scene::load(scene, {"Particles/Count=0", "Simulation/End time=0.01"}));
  const RunResult   r = excited.simulate();
  EXPECT_TRUE(r.record.spectra_kept);
  EXPECT_GT(r.record.spectra.force_N.size(), 100u);
}
