#include "src/io/spectral_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graindamp
{
  namespace
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();

    double
    level(const FrequencyResponse &c, const std::size_t k)
    {
      return 20 * std::log10(std::abs(c.accelerance[k]));
    }

    // Linear interpolation of y(f) in log f between the bins around f; NaN outside.
    template <class Value>
    double
    interpolate_log_f(const std::vector<double> &f, const double at, Value value)
    {
      if (f.empty() || !(at >= f.front() && at <= f.back()) || at <= 0)
        return nan;
      const auto        upper = std::lower_bound(f.begin(), f.end(), at);
      const std::size_t k     = static_cast<std::size_t>(upper - f.begin());
      if (f[k] == at || k == 0)
        return value(k);
      if (f[k - 1] <= 0)
        return value(k);
      const double s = std::log(at / f[k - 1]) / std::log(f[k] / f[k - 1]);
      return (1 - s) * value(k - 1) + s * value(k);
    }

    // The vertex of the parabola through the bins k-1, k, k+1 (unevenly spaced allowed).
    SpectralPeak
    refine(const FrequencyResponse &c, const std::size_t k)
    {
      const double h1 = c.frequency_Hz[k] - c.frequency_Hz[k - 1];
      const double h2 = c.frequency_Hz[k + 1] - c.frequency_Hz[k];
      const double l0 = level(c, k - 1), l1 = level(c, k), l2 = level(c, k + 1);
      const double d1 = (l1 - l0) / h1, d2 = (l2 - l1) / h2, a = (d2 - d1) / (h1 + h2);
      if (!(a < 0))
        return {c.frequency_Hz[k], l1};
      // p(x) = l0 + d1 (x + h1) + a (x + h1) x, with x = f - f_k.
      const double x = std::clamp(-(d1 / a + h1) / 2, -h1, h2);
      return {c.frequency_Hz[k] + x, l0 + d1 * (x + h1) + a * (x + h1) * x};
    }

    // Which of the reference's bins the dB RMS counts: in the band, and where every known
    // force spectrum is above its floor.
    std::vector<std::size_t>
    counted_bins(const FrequencyResponse  &ref,
                 const FrequencyResponse  &other,
                 const ComparisonSettings &s)
    {
      auto in_band  = [&](const double f) { return f >= s.low_Hz && f <= s.high_Hz && f > 0; };
      auto floor_of = [&](const FrequencyResponse &c) {
        double largest = 0;
        for (std::size_t k = 0; k < c.force_N_s.size(); ++k)
          if (in_band(c.frequency_Hz[k]))
            largest = std::max(largest, c.force_N_s[k]);
        return s.force_floor * largest;
      };
      const double             ref_floor = floor_of(ref), other_floor = floor_of(other);
      std::vector<std::size_t> bins;
      for (std::size_t k = 0; k < ref.frequency_Hz.size(); ++k)
        {
          const double f = ref.frequency_Hz[k];
          if (!in_band(f) || std::isnan(level_dB_at(other, f)))
            continue;
          if (!ref.force_N_s.empty() && !(ref.force_N_s[k] > ref_floor))
            continue;
          if (!other.force_N_s.empty() &&
              !(interpolate_log_f(other.frequency_Hz, f, [&](std::size_t j) {
                  return other.force_N_s[j];
                }) > other_floor))
            continue;
          bins.push_back(k);
        }
      return bins;
    }
  } // namespace

  double
  level_dB_at(const FrequencyResponse &curve, const double frequency_Hz)
  {
    return interpolate_log_f(curve.frequency_Hz, frequency_Hz, [&](std::size_t k) {
      return level(curve, k);
    });
  }

  std::vector<SpectralPeak>
  find_peaks(const FrequencyResponse &c,
             const double             low_Hz,
             const double             high_Hz,
             const double             prominence_dB)
  {
    // The band's bins [first, last]; a peak needs a neighbour on each side.
    std::size_t first = 0, last = c.frequency_Hz.size();
    while (first < last && c.frequency_Hz[first] < low_Hz)
      ++first;
    while (last > first && c.frequency_Hz[last - 1] > high_Hz)
      --last;
    std::vector<SpectralPeak> peaks;
    if (last < first + 3)
      return peaks;
    std::vector<double> l(c.frequency_Hz.size());
    for (std::size_t k = first; k < last; ++k)
      l[k] = level(c, k);
    for (std::size_t k = first + 1; k + 1 < last; ++k)
      {
        if (!(l[k] > l[k - 1] && l[k] >= l[k + 1]))
          continue;
        // Prominence: the lowest level on the way to higher ground (or the band's edge) on
        // each side; the peak rises above the higher of the two.
        double left = l[k], right = l[k];
        for (std::size_t j = k; j-- > first && l[j] <= l[k];)
          left = std::min(left, l[j]);
        for (std::size_t j = k + 1; j < last && l[j] <= l[k]; ++j)
          right = std::min(right, l[j]);
        if (l[k] - std::max(left, right) >= prominence_dB)
          peaks.push_back(refine(c, k));
      }
    return peaks;
  }

  SpectralPeak
  strongest_peak(const FrequencyResponse &c, const double low_Hz, const double high_Hz)
  {
    SpectralPeak best{nan, -std::numeric_limits<double>::infinity()};
    for (std::size_t k = 1; k + 1 < c.frequency_Hz.size(); ++k)
      {
        const double f = c.frequency_Hz[k];
        if (f < low_Hz || f > high_Hz)
          continue;
        if (level(c, k) > level(c, k - 1) && level(c, k) >= level(c, k + 1))
          {
            const SpectralPeak p = refine(c, k);
            if (p.level_dB > best.level_dB)
              best = p;
          }
      }
    return best;
  }

  CurveComparison
  compare_curves(const FrequencyResponse  &ref,
                 const FrequencyResponse  &other,
                 const ComparisonSettings &s)
  {
    CurveComparison result;
    result.low_Hz  = s.low_Hz;
    result.high_Hz = s.high_Hz;
    double sum     = 0;
    for (const std::size_t k : counted_bins(ref, other, s))
      {
        const double d = level_dB_at(other, ref.frequency_Hz[k]) - level(ref, k);
        sum += d * d;
        ++result.bins;
      }
    result.db_rms = result.bins > 0 ? std::sqrt(sum / result.bins) : nan;
    // The other's candidates need only a sixth of the prominence: a peak that a
    // neighbour's shoulder half hides (784 Hz beside 816 Hz with a sphere on the plate)
    // must still be found where it is, not replaced by the neighbour.
    const auto theirs = find_peaks(other,
                                   s.low_Hz / (1 + s.match_ratio),
                                   s.high_Hz * (1 + s.match_ratio),
                                   s.prominence_dB / 6);
    for (const SpectralPeak &p : find_peaks(ref, s.low_Hz, s.high_Hz, s.prominence_dB))
      {
        PeakPair pair{p, {nan, nan}, nan, nan};
        for (const SpectralPeak &q : theirs)
          if (std::abs(q.frequency_Hz / p.frequency_Hz - 1) <= s.match_ratio &&
              (std::isnan(pair.other.frequency_Hz) ||
               std::abs(q.frequency_Hz - p.frequency_Hz) <
                 std::abs(pair.other.frequency_Hz - p.frequency_Hz)))
            pair.other = q;
        if (std::isnan(pair.other.frequency_Hz))
          ++result.unmatched_peaks;
        else
          {
            pair.frequency_error     = pair.other.frequency_Hz / p.frequency_Hz - 1;
            pair.level_difference_dB = pair.other.level_dB - p.level_dB;
            result.worst_frequency_error =
              std::max(result.worst_frequency_error, std::abs(pair.frequency_error));
            result.worst_level_difference_dB =
              std::max(result.worst_level_difference_dB, std::abs(pair.level_difference_dB));
          }
        result.peaks.push_back(pair);
      }
    return result;
  }
} // namespace graindamp
