// The figures by which two accelerances are compared, in one place: `graindamp compare`,
// `graindamp validate` and the backends' tests all read them from here.
//
//   - dB RMS: sqrt(mean over bins of (20 log10 |H_other / H_ref|)^2), over the reference's
//     bins in [low, high] where the force spectrum is strong, |F| > 0.1 max |F| (max over
//     those bins; a curve without a force spectrum, a measurement, counts every bin). The
//     other curve is read at the reference's frequencies, linearly in log f and in dB.
//   - Peaks: local maxima of |H| that stand at least `prominence_dB` above the lower of the
//     minima on either side within the band, refined by a parabola through the three bins'
//     dB values (a peak's frequency to 5 % of a bin and its level to 0.05 dB when
//     the half-power band spans 4 bins or more).
//   - Peak pairs: each reference peak with the other's nearest peak within `match_ratio`
//     (the other's peaks need a sixth of the prominence: 0.5 dB).
#pragma once

#include <complex>
#include <string>
#include <vector>

namespace graindamp
{
  // One accelerance H(f) (m/s^2)/N on increasing frequencies. The phase may be unknown
  // (a magnitude-only file): then has_phase is false. force_N_s is |F(f)|, or empty.
  struct FrequencyResponse
  {
    std::string                       name;
    std::vector<double>               frequency_Hz;
    std::vector<std::complex<double>> accelerance;
    std::vector<double>               force_N_s;
    bool                              has_phase = true;
  };

  struct SpectralPeak
  {
    double frequency_Hz;
    double level_dB; // 20 log10 |H| re 1 (m/s^2)/N
  };

  struct PeakPair
  {
    SpectralPeak reference;
    SpectralPeak other;           // frequency NaN: none within match_ratio
    double       frequency_error; // other / reference - 1
    double       level_difference_dB;
  };

  struct CurveComparison
  {
    double                db_rms = 0;
    int                   bins   = 0;
    double                low_Hz = 0, high_Hz = 0;
    std::vector<PeakPair> peaks;
    double                worst_frequency_error     = 0; // |.|, over the paired peaks
    double                worst_level_difference_dB = 0; // |.|
    int                   unmatched_peaks           = 0;
  };

  struct ComparisonSettings
  {
    double low_Hz        = 20;
    double high_Hz       = 1000;
    double force_floor   = 0.1; // of max |F| in the band
    double prominence_dB = 3;
    double match_ratio   = 0.05;
  };

  // |H| in dB at frequency f, interpolated linearly in log f (NaN outside the curve).
  double
  level_dB_at(const FrequencyResponse &curve, double frequency_Hz);

  std::vector<SpectralPeak>
  find_peaks(const FrequencyResponse &curve, double low_Hz, double high_Hz, double prominence_dB);

  // The strongest peak in [low, high] (NaN frequency if the curve has none there).
  SpectralPeak
  strongest_peak(const FrequencyResponse &curve, double low_Hz, double high_Hz);

  CurveComparison
  compare_curves(const FrequencyResponse  &reference,
                 const FrequencyResponse  &other,
                 const ComparisonSettings &settings);
} // namespace graindamp
