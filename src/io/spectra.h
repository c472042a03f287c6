// Accelerance H(f) = A(f) / F(f) from the force and acceleration records.
//
// Full-rate records start at t = 0 and are sampled every step dt. They are transformed with
// FFTW's real-to-complex transform (X(f_k) = dt sum_n x_n e^{-2 pi i k n / N}, f_k = k/(N dt));
// an optional exponential window exp(-t/tau), as in impact testing, multiplies both first.
//
// A run keeps its records decimated (DecimatedRecord, src/io/decimating_filter.h): low-passed,
// every stride-th step, from before t = 0 to after the end (the filter's whole response).
// Their spectra are taken at the full-rate record's bins k/(N dt) by the DTFT
//   X(f_k) = dt' sum_m x_m w(t_m) e^{-2 pi i f_k t_m},   t_m = (first + m) dt',  dt' = stride dt,
// which is H(f_k) X_full(f_k) up to the aliases of the filter's stopband: the accelerance of
// the full-rate record, the filter's passband response cancelling in A/F. The bins are not
// those of an FFT of the decimated record (N need not be a multiple of the stride), so the
// sum is evaluated by Bluestein's chirp z-transform: with k m = (k^2 + m^2 - (k - m)^2) / 2
// and a = stride / N,
//   sum_m x_m e^{-2 pi i a k m} = e^{-i pi a k^2} sum_m (x_m e^{-i pi a m^2}) e^{i pi a (k - m)^2},
// a convolution, done by FFTs of a length of at least (samples + bins - 1); the phases
// pi a j^2 are reduced modulo 2 pi in integers (stride j^2 mod 2N), exactly.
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

  // Records decimated from ones of one sample per plate step: sample m at time
  // (first_sample + m) dt_s(), and at rest (0) outside. Their spectra are taken on the bins of
  // the full-rate record of full_rate_steps steps, f_k = k / (full_rate_steps plate_step_s).
  struct DecimatedRecord
  {
    double                           plate_step_s    = 0;
    long                             stride          = 1;
    long                             full_rate_steps = 0;
    long                             first_sample    = 0; // <= 0: the filter's answer before t = 0
    std::vector<double>              force_N;
    std::vector<std::vector<double>> acceleration_m_s2; // per sensor
    double
    dt_s() const
    {
      return stride * plate_step_s;
    }
    double
    time_s(const std::size_t m) const
    {
      return (first_sample + static_cast<long>(m)) * dt_s();
    }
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

  // The DTFT of x (sample m at time (first + m) stride dt, windowed by exp(-t/tau) if
  // tau > 0) at f_k = k / (period dt), k < bins (the header's chirp z-transform).
  std::vector<std::complex<double>>
  decimated_spectrum(const std::vector<double> &x,
                     long                       first,
                     long                       stride,
                     long                       period,
                     double                     dt,
                     double                     window_decay_s,
                     std::size_t                bins);

  // The accelerance of a decimated record on the full-rate record's bins, up to
  // max_frequency_Hz and the decimated record's Nyquist frequency.
  Accelerance
  compute_accelerance(const DecimatedRecord &record,
                      double                 window_decay_s,
                      double                 max_frequency_Hz);

  // x (sampled every dt) low-passed in the Fourier domain: components below pass_Hz kept,
  // above stop_Hz removed, a raised cosine between (so that a mode just below or above the
  // band counts about the same in every backend). For figures in time that a backend
  // resolves only up to its band. With upsampling U > 1 the result is the band-limited
  // signal every dt / U (n U values): its largest value is then found to within
  // 1 - cos(pi f dt / U) of a component's amplitude at f.
  std::vector<double>
  low_passed(const std::vector<double> &x,
             double                     dt,
             double                     pass_Hz,
             double                     stop_Hz,
             std::size_t                upsampling = 1);

  // 20 log10 |H| re 1 (m/s^2)/N.
  double
  decibels(std::complex<double> h);
} // namespace graindamp
