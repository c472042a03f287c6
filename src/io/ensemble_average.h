// The accelerance of an ensemble of runs, as an experiment averages repeated hammer hits.
//
// Each member m gives the spectra of its force F_m(f) and of the acceleration A_m(f) at each
// sensor (src/io/spectra.h: the same window and bins in every member). The H1 estimator
//   H1(f) = sum_m conj(F_m) A_m / sum_m |F_m|^2
// is the least-squares accelerance of all members together: it weights each member by its
// force, so that a member's noise (here: the particles' nonlinear, arrangement-dependent
// response) averages out instead of a weak hit's ratio A/F dominating. The ordinary
// coherence
//   gamma^2(f) = |sum_m conj(F_m) A_m|^2 / (sum_m |F_m|^2 sum_m |A_m|^2)
// is 1 where every member has the same A/F (a linear system, whatever the forces) and falls
// below 1 where the members' responses differ. The spread between members is the
// percentiles of |A_m / F_m| in dB, bin by bin.
#pragma once

#include <complex>
#include <string>
#include <vector>

namespace graindamp
{
  // One member's spectra, on the bins of every member.
  struct MemberSpectra
  {
    std::vector<double>                            frequency_Hz;
    std::vector<std::complex<double>>              force_N_s;
    std::vector<std::vector<std::complex<double>>> acceleration_m_s; // per sensor
  };

  struct EnsembleAccelerance
  {
    std::vector<double>                            frequency_Hz;
    std::vector<double>                            force_rms_N_s; // sqrt(mean_m |F_m|^2)
    std::vector<std::vector<std::complex<double>>> h1;            // per sensor, (m/s^2)/N
    std::vector<std::vector<double>>               coherence;     // per sensor, in [0, 1]
    std::vector<double>                            percentiles;   // e.g. 10, 50, 90
    // per sensor, per percentile, per bin: 20 log10 |A_m / F_m| at that percentile
    std::vector<std::vector<std::vector<double>>> spread_dB;
  };

  // The p-th percentile (0..100) of the finite `values`, by linear interpolation between
  // order statistics: at rank (n - 1) p / 100, as numpy's default; NaN if none is finite.
  double
  percentile(std::vector<double> values, double p);

  // The H1 accelerance, coherence and spread of the members (at least one, on the same bins
  // and sensors; std::invalid_argument otherwise), summed in the members' order.
  EnsembleAccelerance
  average_members(const std::vector<const MemberSpectra *> &members,
                  const std::vector<double>                &percentiles = {10, 50, 90});

  // accelerance.csv of an ensemble: the columns of a run's (frequency_Hz, then per sensor
  // NAME_mag_m_s2_N, NAME_dB, NAME_phase_rad of H1), then per sensor NAME_coherence and
  // NAME_pPP_dB per percentile, and force_rms_N_s.
  void
  write_ensemble_accelerance(const std::string              &path,
                             const EnsembleAccelerance      &ensemble,
                             const std::vector<std::string> &sensor_names);
} // namespace graindamp
