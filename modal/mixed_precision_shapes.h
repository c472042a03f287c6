// The modal plate's cached shape rows (B, dB/dx, dB/dy of its N basis vectors at a point,
// one set per cache entry) and the two products a coupled step makes of them: an entry's
// dot products with the window's state vectors (its surface) and the sum of the loaded
// entries' rows weighted by their force moments (the modal load).
//
// Precision. The lowest `double_rows` basis vectors (8 for Backend/Modal/Shape precision =
// mixed, all of them for double; the kept modes come first, in ascending frequency: rigid
// and near-rigid modes first) are held and summed in double, the others in float. Under a
// load the modal amplitudes scale as 1/omega_r^2, so the large amplitudes (a plate's heave
// on its springs, a free plate's drift) are all in the double part, and the float part
// carries the elastic modes and the static-correction vectors, whose amplitudes are small.
// Its rounding (2^-24 of each stored value, summed in float) then errs by about 1e-7 of the
// float part's own contribution: tests/test_mixed_precision_shapes.cc measures it, and
// tests/test_modal_plate.cc (ExactModalResponse) the response's error on the paper's plate.
// Both directions of the coupling read the same stored rows, so the work that the plate
// receives (load . Delta q) and the work that the DEM gives (F . surface velocity) stay
// equal to round-off. The reason for float: both products are bound by the vector units'
// multiply-adds (4 and 3 per basis vector and entry per window), and a float register
// holds twice the terms (validation/bench_modal.py times the modal plate's step).
//
// Layout: per entry, the double part's 3 rows of double_stride values (double_rows rounded
// up to 8), the float part's 3 rows of float_stride values (N - double_rows rounded up to
// 16), each padded with zeros, in two arrays; the window's four state vectors (q_n, v_n,
// q_{n-1}, v_{n-1}) likewise.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace graindamp
{
  namespace simd
  {
    // The vector extension of GCC (12 on) and clang alike: one 512-bit register (two 256-bit
    // halves without AVX-512).
    using Doubles = double __attribute__((vector_size(64)));
    using Floats  = float __attribute__((vector_size(64)));
    using Halves  = float __attribute__((vector_size(32)));

    inline Doubles
    load(const double *p)
    {
      Doubles x;
      __builtin_memcpy(&x, p, sizeof x);
      return x;
    }
    inline Floats
    load(const float *p)
    {
      Floats x;
      __builtin_memcpy(&x, p, sizeof x);
      return x;
    }
    // The sum of a float register's sixteen lanes as eight doubles (lane j + lane j + 8).
    inline Doubles
    widened_pairs(const Floats f)
    {
      const Halves low  = __builtin_shufflevector(f, f, 0, 1, 2, 3, 4, 5, 6, 7);
      const Halves high = __builtin_shufflevector(f, f, 8, 9, 10, 11, 12, 13, 14, 15);
      return __builtin_convertvector(low, Doubles) + __builtin_convertvector(high, Doubles);
    }
    // The sum of the eight lanes as a tree, ((0+1)+(2+3))+((4+5)+(6+7)), in registers:
    // three swaps and adds (adding lane by lane would go through memory).
    inline double
    total(Doubles s)
    {
      s += __builtin_shufflevector(s, s, 1, 0, 3, 2, 5, 4, 7, 6);
      s += __builtin_shufflevector(s, s, 2, 3, 0, 1, 6, 7, 4, 5);
      s += __builtin_shufflevector(s, s, 4, 5, 6, 7, 0, 1, 2, 3);
      return s[0];
    }
  } // namespace simd

  class MixedPrecisionShapes
  {
  public:
    static constexpr long double_lanes      = 8;            // doubles per register
    static constexpr long float_lanes       = 16;           // floats per register
    static constexpr long mixed_double_rows = double_lanes; // Shape precision = mixed

    // Rows of `basis_size` values, the first `double_rows` of them in double; no entries.
    void
    reset(long basis_size, long double_rows);
    // The relative rounding of the stored rows: 2^-24 with a float part, else 2^-53.
    double
    unit_round_off() const;
    // One more entry (its rows zero).
    void
    add_entry();
    // Room for this many entries without a reallocation.
    void
    reserve(long entries);
    // The bytes of one entry's rows, and those the rows hold (their capacity).
    long
    entry_bytes() const
    {
      return static_cast<long>(3 *
                               (double_stride_ * sizeof(double) + float_stride_ * sizeof(float)));
    }
    double
    bytes() const
    {
      return static_cast<double>(low_.capacity() * sizeof(double) +
                                 high_.capacity() * sizeof(float));
    }
    // Entry e's rows from B, dB/dx, dB/dy (each basis_size() values, `stride` apart).
    void
    store(int e, const double *rows, long stride);
    // B + dx dB/dx + dy dB/dy at entry e, in double (phi is resized to basis_size()).
    void
    combination(int e, double dx, double dy, Eigen::VectorXd &phi) const;

    // The window's state vector `slot` (0: q_n, 1: v_n, 2: q_{n-1}, 3: v_{n-1}).
    void
    set_state(int slot, const Eigen::VectorXd &x);

    // out[k] = row rows[k] of entry e (0: B, 1: dB/dx, 2: dB/dy) . state slots[k], for
    // k < Count, in one pass. Each product is summed in the same order whatever the others
    // are: the same to the bit alone or in company.
    template <int Count>
    void
    products(int                           e,
             const std::array<int, Count> &rows,
             const std::array<int, Count> &slots,
             double                       *out) const;

    // load = sum over the entries of m0 B + m1 dB/dx + m2 dB/dy, the moments m three per
    // entry (moments[3 k + i] for entries[k]).
    void
    gather(const std::vector<int>    &entries,
           const std::vector<double> &moments,
           Eigen::VectorXd           &load) const;

  private:
    const double *
    low_row(const int e, const int row) const
    {
      return low_.data() + (3 * e + row) * double_stride_;
    }
    const float *
    high_row(const int e, const int row) const
    {
      return high_.data() + (3 * e + row) * float_stride_;
    }

    long basis_size_ = 0, double_rows_ = 0, double_stride_ = 0, float_stride_ = 0, entries_ = 0;
    std::vector<double> low_;        // per entry 3 x double_stride_
    std::vector<float>  high_;       // per entry 3 x float_stride_
    std::vector<double> state_low_;  // 4 x double_stride_
    std::vector<float>  state_high_; // 4 x float_stride_
    // gather()'s: the entries' rows and moments, in each precision.
    mutable std::vector<const double *> gather_low_rows_;
    mutable std::vector<const float *>  gather_high_rows_;
    mutable std::vector<float>          gather_moments_;
  };

  template <int Count>
  inline void
  MixedPrecisionShapes::products(const int                     e,
                                 const std::array<int, Count> &rows,
                                 const std::array<int, Count> &slots,
                                 double                       *out) const
  {
    simd::Doubles low[Count]  = {};
    simd::Floats  high[Count] = {};
    for (long r = 0; r < double_stride_; r += double_lanes)
      for (int k = 0; k < Count; ++k)
        low[k] += simd::load(low_row(e, rows[k]) + r) *
                  simd::load(state_low_.data() + slots[k] * double_stride_ + r);
    for (long r = 0; r < float_stride_; r += float_lanes)
      for (int k = 0; k < Count; ++k)
        high[k] += simd::load(high_row(e, rows[k]) + r) *
                   simd::load(state_high_.data() + slots[k] * float_stride_ + r);
    for (int k = 0; k < Count; ++k)
      out[k] = simd::total(low[k] + simd::widened_pairs(high[k]));
  }
} // namespace graindamp
