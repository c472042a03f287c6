#include "src/io/spectra.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace graindamp
{
  std::vector<std::complex<double>>
  real_spectrum(const std::vector<double> &x,
                const double               dt,
                const double               window_decay_s,
                const std::size_t          bins)
  {
    const std::size_t n   = x.size();
    double           *in  = fftw_alloc_real(n);
    fftw_complex     *out = fftw_alloc_complex(n / 2 + 1);
    if (!in || !out)
      throw std::bad_alloc();
    fftw_plan plan = fftw_plan_dft_r2c_1d(static_cast<int>(n), in, out, FFTW_ESTIMATE);
    for (std::size_t k = 0; k < n; ++k)
      in[k] =
        x[k] * (window_decay_s > 0 ? std::exp(-static_cast<double>(k) * dt / window_decay_s) : 1.0);
    fftw_execute(plan);
    std::vector<std::complex<double>> spectrum(std::min(bins, n / 2 + 1));
    for (std::size_t k = 0; k < spectrum.size(); ++k)
      spectrum[k] = dt * std::complex<double>(out[k][0], out[k][1]);
    fftw_destroy_plan(plan);
    fftw_free(in);
    fftw_free(out);
    return spectrum;
  }

  Accelerance
  compute_accelerance(const std::vector<double>              &force,
                      const std::vector<std::vector<double>> &acceleration,
                      const double                            dt,
                      const double                            window_decay_s,
                      const double                            max_frequency)
  {
    Accelerance       result;
    const std::size_t n = force.size();
    if (n < 2)
      return result;
    const double      df = 1.0 / (static_cast<double>(n) * dt);
    const std::size_t bins =
      max_frequency > 0 ? std::min(n / 2 + 1, static_cast<std::size_t>(max_frequency / df) + 1) :
                          n / 2 + 1;
    for (std::size_t k = 0; k < bins; ++k)
      result.frequency_Hz.push_back(static_cast<double>(k) * df);
    result.force_spectrum_N_s = real_spectrum(force, dt, window_decay_s, bins);
    for (const auto &a : acceleration)
      {
        const auto                        spectrum = real_spectrum(a, dt, window_decay_s, bins);
        std::vector<std::complex<double>> h(bins);
        for (std::size_t k = 0; k < bins; ++k)
          h[k] = spectrum[k] / result.force_spectrum_N_s[k];
        result.accelerance.push_back(std::move(h));
      }
    return result;
  }

  std::vector<double>
  low_passed(const std::vector<double> &x,
             const double               dt,
             const double               pass_Hz,
             const double               stop_Hz)
  {
    const std::size_t n = x.size();
    if (n < 2)
      return x;
    double       *data     = fftw_alloc_real(n);
    fftw_complex *spectrum = fftw_alloc_complex(n / 2 + 1);
    if (!data || !spectrum)
      throw std::bad_alloc();
    fftw_plan forward  = fftw_plan_dft_r2c_1d(static_cast<int>(n), data, spectrum, FFTW_ESTIMATE);
    fftw_plan backward = fftw_plan_dft_c2r_1d(static_cast<int>(n), spectrum, data, FFTW_ESTIMATE);
    std::copy(x.begin(), x.end(), data);
    fftw_execute(forward);
    const double df = 1.0 / (static_cast<double>(n) * dt);
    for (std::size_t k = 0; k < n / 2 + 1; ++k)
      {
        const double f = static_cast<double>(k) * df;
        const double w =
          f <= pass_Hz ? 1.0 :
          f >= stop_Hz ? 0.0 :
                         0.5 * (1 + std::cos(M_PI * (f - pass_Hz) / (stop_Hz - pass_Hz)));
        spectrum[k][0] *= w, spectrum[k][1] *= w;
      }
    fftw_execute(backward); // unnormalised: n times the signal
    std::vector<double> y(data, data + n);
    for (double &v : y)
      v /= static_cast<double>(n);
    fftw_destroy_plan(forward);
    fftw_destroy_plan(backward);
    fftw_free(data);
    fftw_free(spectrum);
    return y;
  }

  double
  decibels(const std::complex<double> h)
  {
    return 20.0 * std::log10(std::abs(h));
  }
} // namespace graindamp
