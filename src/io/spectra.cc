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

  namespace
  {
    // a b mod m, for 0 <= a, b < m, without overflow.
    long
    multiply_modulo(const long a, const long b, const long m)
    {
      __extension__ using wide = unsigned __int128;
      return static_cast<long>(static_cast<wide>(a) * static_cast<wide>(b) % static_cast<wide>(m));
    }

    long
    modulo(const long a, const long m)
    {
      const long r = a % m;
      return r < 0 ? r + m : r;
    }
  } // namespace

  std::vector<std::complex<double>>
  decimated_spectrum(const std::vector<double> &x,
                     const long                 first,
                     const long                 stride,
                     const long                 period,
                     const double               dt,
                     const double               window_decay_s,
                     const std::size_t          bins)
  {
    const long                        L = static_cast<long>(x.size()), K = static_cast<long>(bins);
    std::vector<std::complex<double>> spectrum(bins);
    if (L == 0 || K == 0)
      return spectrum;
    // e^{i pi a j^2}, a = stride / period: the phase pi (stride j^2 mod 2 period) / period.
    const long two_period = 2 * period;
    const long s          = modulo(stride, two_period);
    auto       chirp      = [&](const long j) {
      const long r = modulo(j, two_period);
      return std::polar(1.0,
                        M_PI * multiply_modulo(multiply_modulo(r, r, two_period), s, two_period) /
                          static_cast<double>(period));
    };
    long n = 1;
    while (n < L + K - 1)
      n *= 2;
    fftw_complex *a = fftw_alloc_complex(n), *b = fftw_alloc_complex(n);
    if (!a || !b)
      throw std::bad_alloc();
    fftw_plan forward_a = fftw_plan_dft_1d(static_cast<int>(n), a, a, FFTW_FORWARD, FFTW_ESTIMATE);
    fftw_plan forward_b = fftw_plan_dft_1d(static_cast<int>(n), b, b, FFTW_FORWARD, FFTW_ESTIMATE);
    fftw_plan backward  = fftw_plan_dft_1d(static_cast<int>(n), a, a, FFTW_BACKWARD, FFTW_ESTIMATE);
    const double dt_sample = stride * dt;
    for (long m = 0; m < n; ++m)
      {
        std::complex<double> v = 0;
        if (m < L)
          {
            const double t = static_cast<double>(first + m) * dt_sample;
            v              = x[m] * (window_decay_s > 0 ? std::exp(-t / window_decay_s) : 1.0) *
                std::conj(chirp(m));
          }
        a[m][0] = v.real(), a[m][1] = v.imag();
        b[m][0] = b[m][1] = 0;
      }
    // b_j = e^{i pi a j^2} for j = -(L - 1) .. K - 1, j < 0 at n + j (a circular convolution
    // of length n >= L + K - 1 is then the linear one for k < K).
    for (long j = 0; j < K; ++j)
      {
        const auto c = chirp(j);
        b[j][0] = c.real(), b[j][1] = c.imag();
      }
    for (long j = 1; j < L; ++j)
      {
        const auto c = chirp(j);
        b[n - j][0] = c.real(), b[n - j][1] = c.imag();
      }
    fftw_execute(forward_a);
    fftw_execute(forward_b);
    for (long m = 0; m < n; ++m)
      {
        const std::complex<double> p =
          std::complex<double>(a[m][0], a[m][1]) * std::complex<double>(b[m][0], b[m][1]);
        a[m][0] = p.real(), a[m][1] = p.imag();
      }
    fftw_execute(backward); // unnormalised: n times the convolution
    const long shift = modulo(first, two_period);
    for (long k = 0; k < K; ++k)
      {
        // e^{-2 pi i a k first}: the samples start at first, not at 0.
        const long r =
          multiply_modulo(multiply_modulo(2 * s % two_period, k % two_period, two_period),
                          shift,
                          two_period);
        const std::complex<double> start = std::polar(1.0, -M_PI * r / static_cast<double>(period));
        spectrum[k] = dt_sample / static_cast<double>(n) * start * std::conj(chirp(k)) *
                      std::complex<double>(a[k][0], a[k][1]);
      }
    fftw_destroy_plan(forward_a);
    fftw_destroy_plan(forward_b);
    fftw_destroy_plan(backward);
    fftw_free(a);
    fftw_free(b);
    return spectrum;
  }

  Accelerance
  compute_accelerance(const DecimatedRecord &record,
                      const double           window_decay_s,
                      const double           max_frequency)
  {
    Accelerance result;
    const long  n = record.full_rate_steps;
    if (n < 2 || record.force_N.empty())
      return result;
    // The full-rate record's bins (as compute_accelerance above), up to the decimated
    // record's Nyquist frequency.
    const double df   = 1.0 / (static_cast<double>(n) * record.plate_step_s);
    std::size_t  bins = static_cast<std::size_t>(n / (2 * record.stride) + 1);
    if (max_frequency > 0)
      bins = std::min(bins, static_cast<std::size_t>(max_frequency / df) + 1);
    for (std::size_t k = 0; k < bins; ++k)
      result.frequency_Hz.push_back(static_cast<double>(k) * df);
    auto spectrum = [&](const std::vector<double> &x) {
      return decimated_spectrum(
        x, record.first_sample, record.stride, n, record.plate_step_s, window_decay_s, bins);
    };
    result.force_spectrum_N_s = spectrum(record.force_N);
    for (const auto &a : record.acceleration_m_s2)
      {
        const auto                        s = spectrum(a);
        std::vector<std::complex<double>> h(bins);
        for (std::size_t k = 0; k < bins; ++k)
          h[k] = s[k] / result.force_spectrum_N_s[k];
        result.accelerance.push_back(std::move(h));
      }
    return result;
  }

  std::vector<double>
  low_passed(const std::vector<double> &x,
             const double               dt,
             const double               pass_Hz,
             const double               stop_Hz,
             const std::size_t          upsampling)
  {
    const std::size_t n = x.size(), m = n * std::max<std::size_t>(1, upsampling);
    if (n < 2)
      return x;
    double       *data     = fftw_alloc_real(n);
    double       *result   = fftw_alloc_real(m);
    fftw_complex *spectrum = fftw_alloc_complex(m / 2 + 1);
    if (!data || !result || !spectrum)
      throw std::bad_alloc();
    fftw_plan forward  = fftw_plan_dft_r2c_1d(static_cast<int>(n), data, spectrum, FFTW_ESTIMATE);
    fftw_plan backward = fftw_plan_dft_c2r_1d(static_cast<int>(m), spectrum, result, FFTW_ESTIMATE);
    std::copy(x.begin(), x.end(), data);
    fftw_execute(forward);
    const double df = 1.0 / (static_cast<double>(n) * dt);
    for (std::size_t k = 0; k < m / 2 + 1; ++k)
      {
        if (k > n / 2) // beyond the record's Nyquist frequency: nothing
          {
            spectrum[k][0] = spectrum[k][1] = 0;
            continue;
          }
        const double f = static_cast<double>(k) * df;
        double       w = f <= pass_Hz ? 1.0 :
                         f >= stop_Hz ? 0.0 :
                                        0.5 * (1 + std::cos(M_PI * (f - pass_Hz) / (stop_Hz - pass_Hz)));
        // The Nyquist bin of an even record stands for +-f: in the longer transform, half
        // at each.
        if (m > n && n % 2 == 0 && k == n / 2)
          w *= 0.5;
        spectrum[k][0] *= w, spectrum[k][1] *= w;
      }
    fftw_execute(backward); // unnormalised: n times the signal
    std::vector<double> y(result, result + m);
    for (double &v : y)
      v /= static_cast<double>(n);
    fftw_destroy_plan(forward);
    fftw_destroy_plan(backward);
    fftw_free(data);
    fftw_free(result);
    fftw_free(spectrum);
    return y;
  }

  double
  decibels(const std::complex<double> h)
  {
    return 20.0 * std::log10(std::abs(h));
  }
} // namespace graindamp
