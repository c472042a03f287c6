// A streaming anti-alias filter and decimator: a linear-phase FIR low-pass applied alike to
// several channels as their samples arrive, of which every stride-th output is kept, as
// the digital decimation filter of a measurement system does. The run's records pass
// through two (timeseries() and spectra() below), so that neither keeps every plate step.
// A component above the stopband edge is attenuated by the stopband attenuation A before
// it folds below the output's Nyquist frequency; a passband response common to two
// channels cancels in their ratio (the accelerance A/F), so that what remains of the filter
// there is its aliases.
//
// Design, by Kaiser's window method (Oppenheim & Schafer, Discrete-Time Signal Processing,
// 7.5.3), for the input rate f_in = 1/dt, the passband edge f_p, the stopband edge f_s and
// the stopband attenuation A (dB):
//   h_j = (2 f_c / f_in) sinc(2 f_c j / f_in) I0(β √(1 − (j/D)²)) / I0(β),   j = −D..D,
//   f_c = (f_p + f_s) / 2,   β = 0.1102 (A − 8.7) for A > 50 dB (Kaiser's other branches
//   below),   2D ≥ (A − 7.95) / (2.285 Δω),   Δω = 2π (f_s − f_p) / f_in,
// scaled so that Σ h_j = 1: a constant passes unchanged, to round-off. The taps are
// symmetric, so every frequency is delayed by the same D inputs; the delay is compensated
// by centring output m on input m·stride: it belongs to the time m·stride·dt.
// The design is then measured: |H(f)| = |Σ h_j e^{-2πi f j dt}| by an FFT of the zero-padded
// taps, its largest deviation from 1 in [0, f_p] (the passband ripple) and its largest
// value in [f_s, f_in/2] (the attenuation); where Kaiser's length estimate falls short of
// A, the filter is lengthened until it does not. A run reports each filter's taps, delay,
// ripple and attenuation (figures(), under "records" in summary.json); tests/test_records.cc
// compares the accelerance of the decimated records with the full-rate one.
#pragma once

#include <cstddef>
#include <istream>
#include <ostream>
#include <vector>

namespace graindamp
{
  // Streaming: the last 2D + 1 inputs are kept, in a ring twice as long so that the window
  // is always contiguous; output m is computed when input m·stride + D arrives (2D + 1
  // multiply-adds per channel, once every stride inputs). Outside the record each channel is
  // taken at its rest value: before the first input, and after the last, as drain() pushes
  // it. The outputs run from m = −⌊D/stride⌋ to ⌊(N − 1 + D)/stride⌋ for N inputs, every
  // output that is not the rest value (a linear-phase filter answers before the onset it
  // smooths), so that their DTFT is H(f) times that of the record, up to the stopband's
  // aliases. The state is plain data, saved and loaded bit for bit, so that a restarted run
  // continues as an uninterrupted one.
  class DecimatingFilter
  {
  public:
    // What the filter must do. stride 1: no filter, the outputs are the inputs.
    struct Specification
    {
      long   stride           = 1;
      double input_step_s     = 0;
      double passband_edge_Hz = 0, stopband_edge_Hz = 0;
      double attenuation_dB = 0; // at and above the stopband edge
    };
    // The design's figures, as measured on its taps.
    struct Figures
    {
      Specification specification;
      long          taps                    = 1;
      long          delay                   = 0; // D, in inputs
      double        passband_ripple_dB      = 0; // 20 log10 (1 + max |H − 1| over [0, f_p])
      double        stopband_attenuation_dB = 0; // −20 log10 max |H| over [f_s, f_in/2]
      double
      group_delay_s() const
      {
        return delay * specification.input_step_s;
      }
    };

    // For timeseries.csv, one row every `stride` inputs: passband to the output rate over
    // 2.56 (the alias-free band of an FFT analyser), stopband from the output's Nyquist
    // frequency, 140 dB.
    static Specification
    timeseries(long stride, double input_step_s);
    // For the spectra up to top_Hz: the largest stride whose output rate is at least
    // 8 top_Hz (so that the transition band, from top_Hz to the output's Nyquist frequency,
    // spans 3 top_Hz: a third of the taps of 4 top_Hz, and two thirds of the
    // multiplications per input), passband to top_Hz, 140 dB.
    static Specification
    spectra(double top_Hz, double input_step_s);

    DecimatingFilter(const Specification &specification, std::size_t channels);

    // The bytes a filter of this specification holds for `channels` channels (its history,
    // two copies of its taps per channel, and the taps), before it is built.
    static double
    memory_bytes(const Specification &specification, std::size_t channels);

    // Each channel's value outside the record; only before the first input.
    void
    set_rest_values(const std::vector<double> &rest);
    // One input sample, a value per channel; true when it completes an output, then in
    // output() and numbered output_index(). Not after drain().
    bool
    push(const double *input);
    // After the last input: true while an output whose window reaches the record remains,
    // then computed (the inputs past the end at rest) and in output().
    bool
    drain();

    const std::vector<double> &
    output() const
    {
      return output_;
    }
    // m of output(): centred on input m·stride.
    long
    output_index() const
    {
      return output_index_;
    }
    // m of the first output: −⌊D/stride⌋.
    long
    first_output_index() const
    {
      return -(figures_.delay / figures_.specification.stride);
    }
    std::size_t
    channels() const
    {
      return channels_;
    }
    const Figures &
    figures() const
    {
      return figures_;
    }
    const std::vector<double> &
    taps() const
    {
      return taps_;
    }

    // The state, bit for bit; load_state refuses the state of another design or channel
    // count.
    void
    save_state(std::ostream &out) const;
    void
    load_state(std::istream &in);

  private:
    void
    store(const double *input);
    void
    compute_output();

    Figures             figures_;
    std::size_t         channels_;
    std::vector<double> taps_;
    long                length_; // 2D + 1

    // The state.
    std::vector<double> history_;      // per channel 2 length_ values: input i at i and i + length_
    long                position_ = 0; // where the next input goes, in [0, length_)
    long                inputs_   = 0; // pushed so far, the rest values of drain() among them
    long                drained_  = 0; // rest values pushed by drain()
    std::vector<double> rest_;
    long                output_index_;
    std::vector<double> output_;
  };
} // namespace graindamp
