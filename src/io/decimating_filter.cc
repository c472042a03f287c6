#include "src/io/decimating_filter.h"

#include "src/base/binary_io.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace graindamp
{
  namespace
  {
    constexpr double design_attenuation_dB = 140;

    // Kaiser's shape parameter for a stopband attenuation of A dB.
    double
    kaiser_beta(const double A)
    {
      if (A > 50)
        return 0.1102 * (A - 8.7);
      if (A >= 21)
        return 0.5842 * std::pow(A - 21, 0.4) + 0.07886 * (A - 21);
      return 0;
    }

    // The taps h_{-D..D} of the Kaiser-windowed sinc with cutoff f_c (cycles per input),
    // scaled to a sum of 1.
    std::vector<double>
    kaiser_lowpass(const long D, const double cutoff, const double beta)
    {
      std::vector<double> h(2 * D + 1);
      const double        window_norm = std::cyl_bessel_i(0.0, beta);
      double              sum         = 0;
      for (long j = -D; j <= D; ++j)
        {
          const double x    = 2 * cutoff * j;
          const double sinc = j == 0 ? 1.0 : std::sin(M_PI * x) / (M_PI * x);
          const double r    = D > 0 ? static_cast<double>(j) / D : 0.0;
          const double window =
            std::cyl_bessel_i(0.0, beta * std::sqrt(std::max(0.0, 1 - r * r))) / window_norm;
          h[j + D] = 2 * cutoff * sinc * window;
          sum += h[j + D];
        }
      for (double &v : h)
        v /= sum;
      return h;
    }

    // |H(f)| of symmetric taps on a grid of at least 64 points per 1/(2D + 1) of the input
    // rate (a lobe's peak is then missed by at most 1 - cos(pi / 64), 0.01 dB), of at most
    // 2^22 points (64 MB while it is measured: filters of more than 65536 taps, strides of
    // 700 or more, are measured more coarsely, 0.05 dB at 2^17 taps): the ripple over
    // [0, pass] and the largest value over [stop, 1/2] (f in cycles per input).
    void
    measure(const std::vector<double> &h,
            const double               pass,
            const double               stop,
            double                    &ripple,
            double                    &stopband_peak)
    {
      const long D = static_cast<long>(h.size() / 2);
      long       n = 1;
      while (n < 64 * static_cast<long>(h.size()) && n < (1L << 22))
        n *= 2;
      double       *in  = fftw_alloc_real(n);
      fftw_complex *out = fftw_alloc_complex(n / 2 + 1);
      if (!in || !out)
        throw std::bad_alloc();
      fftw_plan plan = fftw_plan_dft_r2c_1d(static_cast<int>(n), in, out, FFTW_ESTIMATE);
      std::fill(in, in + n, 0.0);
      // h_j added at index j mod n: the transform is then the real H(f) itself at k / n (a
      // filter longer than the grid folds onto it, which samples H exactly all the same).
      for (long j = -D; j <= D; ++j)
        in[((j % n) + n) % n] += h[j + D];
      fftw_execute(plan);
      ripple = 0, stopband_peak = 0;
      for (long k = 0; k <= n / 2; ++k)
        {
          const double f         = static_cast<double>(k) / n;
          const double magnitude = std::hypot(out[k][0], out[k][1]);
          if (f <= pass)
            ripple = std::max(ripple, std::abs(magnitude - 1));
          if (f >= stop)
            stopband_peak = std::max(stopband_peak, magnitude);
        }
      fftw_destroy_plan(plan);
      fftw_free(in);
      fftw_free(out);
    }
  } // namespace

  DecimatingFilter::Specification
  DecimatingFilter::timeseries(const long stride, const double input_step_s)
  {
    Specification s;
    s.stride               = std::max(1L, stride);
    s.input_step_s         = input_step_s;
    const double output_Hz = 1 / (s.stride * input_step_s);
    s.passband_edge_Hz     = output_Hz / 2.56;
    s.stopband_edge_Hz     = output_Hz / 2;
    s.attenuation_dB       = design_attenuation_dB;
    return s;
  }

  DecimatingFilter::Specification
  DecimatingFilter::spectra(const double top_Hz, const double input_step_s)
  {
    Specification s;
    s.stride       = std::max(1L, static_cast<long>(std::floor(1 / (8 * top_Hz * input_step_s))));
    s.input_step_s = input_step_s;
    s.passband_edge_Hz = top_Hz;
    s.stopband_edge_Hz = 1 / (2 * s.stride * input_step_s);
    s.attenuation_dB   = design_attenuation_dB;
    return s;
  }

  namespace
  {
    // Kaiser's estimate of the half-length D for the attenuation over the transition band.
    long
    half_length(const DecimatingFilter::Specification &s)
    {
      const double pass = s.passband_edge_Hz * s.input_step_s;
      const double stop = s.stopband_edge_Hz * s.input_step_s;
      return static_cast<long>(
        std::ceil((s.attenuation_dB - 7.95) / (2.285 * 2 * M_PI * (stop - pass)) / 2));
    }
  } // namespace

  double
  DecimatingFilter::memory_bytes(const Specification &s, const std::size_t channels)
  {
    if (s.stride <= 1)
      return 0;
    // The design may lengthen D by a few per cent until it meets the attenuation.
    const double taps = 2.0 * 1.1 * static_cast<double>(half_length(s)) + 1;
    return sizeof(double) * taps * (2.0 * static_cast<double>(channels) + 1);
  }

  DecimatingFilter::DecimatingFilter(const Specification &specification, const std::size_t channels)
    : channels_(channels)
  {
    figures_.specification = specification;
    const Specification &s = specification;
    if (s.stride < 1)
      throw std::invalid_argument("DecimatingFilter: a stride of at least 1");
    if (s.stride == 1)
      taps_ = {1.0}; // no decimation, no filter
    else
      {
        const double pass = s.passband_edge_Hz * s.input_step_s; // cycles per input
        const double stop = s.stopband_edge_Hz * s.input_step_s;
        if (!(s.input_step_s > 0) || !(0 < pass && pass < stop && stop <= 0.5))
          throw std::invalid_argument(
            "DecimatingFilter: 0 < passband edge < stopband edge <= half the input rate");
        const double beta   = kaiser_beta(s.attenuation_dB);
        long         D      = half_length(s);
        double       ripple = 0, peak = 1;
        for (int attempt = 0;; ++attempt)
          {
            taps_ = kaiser_lowpass(D, 0.5 * (pass + stop), beta);
            measure(taps_, pass, stop, ripple, peak);
            if (-20 * std::log10(peak) >= s.attenuation_dB || attempt == 40)
              break;
            D = static_cast<long>(std::ceil(1.02 * D)) + 1;
          }
        figures_.passband_ripple_dB      = 20 * std::log10(1 + ripple);
        figures_.stopband_attenuation_dB = -20 * std::log10(peak);
      }
    figures_.taps  = static_cast<long>(taps_.size());
    figures_.delay = figures_.taps / 2;
    length_        = figures_.taps;
    history_.assign(channels_ * 2 * length_, 0.0);
    rest_.assign(channels_, 0.0);
    output_.assign(channels_, 0.0);
    output_index_ = first_output_index() - 1;
  }

  void
  DecimatingFilter::set_rest_values(const std::vector<double> &rest)
  {
    if (inputs_ > 0)
      throw std::logic_error("DecimatingFilter: the rest values are set before the first input");
    if (rest.size() != channels_)
      throw std::invalid_argument("DecimatingFilter: one rest value per channel");
    rest_ = rest;
    for (std::size_t c = 0; c < channels_; ++c)
      std::fill_n(history_.begin() + c * 2 * length_, 2 * length_, rest_[c]);
  }

  void
  DecimatingFilter::store(const double *input)
  {
    for (std::size_t c = 0; c < channels_; ++c)
      {
        double *ring              = history_.data() + c * 2 * length_;
        ring[position_]           = input[c];
        ring[position_ + length_] = input[c];
      }
    position_ = position_ + 1 == length_ ? 0 : position_ + 1;
    ++inputs_;
  }

  void
  DecimatingFilter::compute_output()
  {
    // The last length_ inputs, oldest first, are ring[position_ .. position_ + length_ - 1];
    // the taps are symmetric, so their order does not matter.
    const double *h = taps_.data();
    for (std::size_t c = 0; c < channels_; ++c)
      {
        const double *x   = history_.data() + c * 2 * length_ + position_;
        double        sum = 0;
#pragma omp simd reduction(+ : sum)
        for (long i = 0; i < length_; ++i)
          sum += h[i] * x[i];
        output_[c] = sum;
      }
  }

  bool
  DecimatingFilter::push(const double *input)
  {
    if (drained_ > 0)
      throw std::logic_error("DecimatingFilter: no input after drain()");
    store(input);
    // The output centred on input `centre` is complete with input centre + D.
    const long centre = inputs_ - 1 - figures_.delay;
    const long stride = figures_.specification.stride;
    if (centre < 0 ? (-centre) % stride != 0 : centre % stride != 0)
      return false;
    compute_output();
    output_index_ = centre / stride;
    return true;
  }

  bool
  DecimatingFilter::drain()
  {
    const long stride = figures_.specification.stride, D = figures_.delay;
    const long record = inputs_ - drained_; // inputs of the record itself
    const long centre = (output_index_ + 1) * stride;
    // The next output's window [centre - D, centre + D] must still reach the record.
    if (record == 0 || centre - D > record - 1)
      return false;
    while (inputs_ - 1 < centre + D)
      {
        store(rest_.data());
        ++drained_;
      }
    compute_output();
    output_index_ = centre / stride;
    return true;
  }

  void
  DecimatingFilter::save_state(std::ostream &out) const
  {
    binary::write_tag(out, "DecimatingFilter");
    const Specification &s = figures_.specification;
    binary::write(out, s.stride);
    binary::write(out, s.input_step_s);
    binary::write(out, s.passband_edge_Hz);
    binary::write(out, s.stopband_edge_Hz);
    binary::write(out, s.attenuation_dB);
    binary::write(out, channels_);
    binary::write(out, length_);
    binary::write_vector(out, history_);
    binary::write(out, position_);
    binary::write(out, inputs_);
    binary::write(out, drained_);
    binary::write_vector(out, rest_);
    binary::write(out, output_index_);
    binary::write_vector(out, output_);
  }

  void
  DecimatingFilter::load_state(std::istream &in)
  {
    binary::expect_tag(in, "DecimatingFilter");
    const Specification &s = figures_.specification;
    // The same design, to the bit: another one's history would be read into these taps.
    const bool same =
      binary::read<long>(in) == s.stride && binary::read<double>(in) == s.input_step_s &&
      binary::read<double>(in) == s.passband_edge_Hz &&
      binary::read<double>(in) == s.stopband_edge_Hz &&
      binary::read<double>(in) == s.attenuation_dB && binary::read<std::size_t>(in) == channels_ &&
      binary::read<long>(in) == length_;
    if (!same)
      throw std::runtime_error("state file: a DecimatingFilter of another design");
    binary::read_vector(in, history_, static_cast<long>(channels_ * 2 * length_));
    position_ = binary::read<long>(in);
    inputs_   = binary::read<long>(in);
    drained_  = binary::read<long>(in);
    binary::read_vector(in, rest_, static_cast<long>(channels_));
    output_index_ = binary::read<long>(in);
    binary::read_vector(in, output_, static_cast<long>(channels_));
  }
} // namespace graindamp
