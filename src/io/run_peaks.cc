#include "src/io/run_peaks.h"

#include "src/base/text.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graindamp
{
  namespace
  {
    constexpr double nan        = std::numeric_limits<double>::quiet_NaN();
    constexpr double half_power = 10 * 0.30102999566398120; // 3.01 dB

    double
    level_at(const FrequencyResponse &c, const std::size_t k)
    {
      return 20 * std::log10(std::abs(c.accelerance[k]));
    }

    // The frequency on one side of the peak (step -1 or +1 from its bin) where the level
    // falls to `edge` dB, linearly in dB between the bins about it; NaN if a bin rises
    // above the last one before it falls that far (a neighbouring peak) or the curve ends.
    double
    half_power_edge(const FrequencyResponse &c,
                    const std::size_t        peak,
                    const int                step,
                    const double             edge)
    {
      double      previous = level_at(c, peak);
      std::size_t k        = peak;
      while (true)
        {
          if ((step < 0 && k == 0) || (step > 0 && k + 1 >= c.frequency_Hz.size()))
            return nan;
          const std::size_t next  = k + step;
          const double      level = level_at(c, next);
          if (level > previous + 1e-9 && k != peak)
            return nan;
          if (level <= edge)
            {
              const double s = (previous - edge) / (previous - level);
              return c.frequency_Hz[k] + s * (c.frequency_Hz[next] - c.frequency_Hz[k]);
            }
          previous = level, k = next;
        }
    }

    std::size_t
    nearest_bin(const FrequencyResponse &c, const double f)
    {
      const auto  it = std::lower_bound(c.frequency_Hz.begin(), c.frequency_Hz.end(), f);
      std::size_t k  = static_cast<std::size_t>(it - c.frequency_Hz.begin());
      if (k > 0 &&
          (k == c.frequency_Hz.size() || f - c.frequency_Hz[k - 1] < c.frequency_Hz[k] - f))
        --k;
      return k;
    }
  } // namespace

  std::vector<RunPeak>
  run_peaks(const FrequencyResponse &c,
            const double             low_Hz,
            const double             high_Hz,
            const double             window_decay_s)
  {
    std::vector<RunPeak> peaks;
    if (c.frequency_Hz.size() < 3)
      return peaks;
    const double bin_Hz = c.frequency_Hz[1] - c.frequency_Hz[0];
    for (const SpectralPeak &p : find_peaks(c, low_Hz, high_Hz, 3))
      {
        RunPeak r;
        r.frequency_Hz         = p.frequency_Hz;
        r.level_dB             = p.level_dB;
        const std::size_t k    = nearest_bin(c, p.frequency_Hz);
        const double      edge = p.level_dB - half_power;
        const double f1 = half_power_edge(c, k, -1, edge), f2 = half_power_edge(c, k, +1, edge);
        r.half_power_bandwidth_Hz = f2 - f1;
        const double window = window_decay_s > 0 ? 1 / (M_PI * p.frequency_Hz * window_decay_s) : 0;
        r.loss_factor       = r.half_power_bandwidth_Hz / p.frequency_Hz - window;
        const double bins   = r.half_power_bandwidth_Hz / bin_Hz;
        if (std::isnan(r.half_power_bandwidth_Hz))
          r.note = "not resolved: a neighbouring peak rises, or the curve ends, before the "
                   "level falls 3 dB on a side";
        else if (bins < resolved_half_power_bins)
          r.note =
            "not resolved: its half-power band spans " + format_display(bins) + " bins of " +
            format_display(bin_Hz) + " Hz; a record of " +
            format_display(resolved_half_power_bins / r.half_power_bandwidth_Hz * (1 + 1e-9)) +
            " s or longer resolves it";
        if (!r.note.empty())
          r.loss_factor = nan;
        peaks.push_back(r);
      }
    return peaks;
  }
} // namespace graindamp
