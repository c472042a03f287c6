// Accelerance H(f) = A(f) / F(f) from the force and acceleration records.
//
// Both records start at t = 0 and are sampled every step dt. They are transformed with
// FFTW's real-to-complex transform (X(f_k) = dt sum_n x_n e^{-2 pi i k n / N}, f_k = k/(N dt));
// an optional exponential window exp(-t/tau), as in impact testing, multiplies both first.
#pragma once

#include <complex>
#include <vector>

namespace graindamp
{
  struct Accelerance
  {
    std::vector<double>                            frequency_Hz;
    std::vector<std::complex<double>>              force_spectrum_N_s;
    std::vector<std::vector<std::complex<double>>> accelerance; // per sensor, (m/s^2)/N
  };

  // The one-sided spectrum of x (length N) up to and including `max_frequency` (0 = Nyquist).
  std::vector<std::complex<double>>
  real_spectrum(const std::vector<double> &x, double dt, double window_decay_s, std::size_t bins);

  Accelerance
  compute_accelerance(const std::vector<double>              &force_N,
                      const std::vector<std::vector<double>> &acceleration_m_s2,
                      double                                  dt,
                      double                                  window_decay_s,
                      double                                  max_frequency_Hz);

  // x (sampled every dt) low-passed in the Fourier domain: components below pass_Hz kept,
  // above stop_Hz removed, a raised cosine between (so that a mode just below or above the
  // band counts about the same in every backend). For figures in time that a backend
  // resolves only up to its band.
  std::vector<double>
  low_passed(const std::vector<double> &x, double dt, double pass_Hz, double stop_Hz);

  // 20 log10 |H| re 1 (m/s^2)/N.
  double
  decibels(std::complex<double> h);
} // namespace graindamp
