// The peaks of a run's accelerance at a sensor, with their loss factors: what the
// particles did to the plate's modes, read off a single run.
//
// The peaks are find_peaks' (spectral_metrics.h: 3 dB of prominence) in the band, by
// frequency: the first is the plate's lowest elastic mode there (on a plate on soft springs,
// the (1,1) mode).
// A peak's loss factor is from its half-power bandwidth, eta = (f_2 - f_1) / f_0, f_1 and
// f_2 where |H|^2 falls to half its peak's (3.01 dB below the parabola-refined level),
// interpolated linearly in dB between bins; an exponential window exp(-t / tau) on the
// record widens every peak by 1 / (pi f_0 tau), which is taken off. The record resolves
// it when the half-power band spans at least `resolved_half_power_bins` bins of the
// record's 1 / T; otherwise, or when a neighbouring peak rises before the level has fallen
// by 3 dB on a side, the loss factor is not given and `note` says why (and what record
// length would resolve it).
#pragma once

#include "src/io/spectral_metrics.h"

#include <string>
#include <vector>

namespace graindamp
{
  constexpr double resolved_half_power_bins = 4;

  struct RunPeak
  {
    double      frequency_Hz            = 0;
    double      level_dB                = 0;
    double      loss_factor             = 0; // NaN where not resolved (note says why)
    double      half_power_bandwidth_Hz = 0; // NaN where the level did not fall 3 dB
    std::string note;
  };

  std::vector<RunPeak>
  run_peaks(const FrequencyResponse &curve, double low_Hz, double high_Hz, double window_decay_s);
} // namespace graindamp
