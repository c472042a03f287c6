#include "modal/mixed_precision_shapes.h"

#include "src/base/parallel_blocks.h"

#include <algorithm>
#include <cmath>

namespace graindamp
{
  namespace
  {
    // Fewer rows (contact points) than this are summed on the calling thread: a pair of
    // register blocks then takes well under a microsecond, less than a second thread's start.
    constexpr long gather_parallel_from_rows = 64;

    long
    rounded_up(const long n, const long lanes)
    {
      return (n + lanes - 1) / lanes * lanes;
    }

    // out[j] = sum_k m[3k] rows[k][j] + m[3k+1] rows[k][stride + j] + m[3k+2] rows[k][2 stride
    // + j] for j < length, in registers of `Register`: two blocks of a register's width at a
    // time with a sum per block and row, six chains of multiply-adds in flight (with one
    // block and three, the sums waited on each other). Stored once per block. The pairs of
    // blocks are independent sums: in parallel where the rows are many (each pair as alone).
    template <typename Register, typename Value>
    void
    weighted_row_sums(const std::vector<const Value *> &rows,
                      const Value                      *m,
                      const long                        stride,
                      const long                        length,
                      double                           *out)
    {
      constexpr long lanes = sizeof(Register) / sizeof(Value);
      const long     count = static_cast<long>(rows.size());
      const auto     pairs = [&](const std::size_t first, const std::size_t last) {
        Value block[2 * lanes];
        for (long r = 2 * lanes * static_cast<long>(first);
             r < std::min(stride, 2 * lanes * static_cast<long>(last));
             r += 2 * lanes)
          {
            const bool two    = r + lanes < stride;
            Register   sum[6] = {};
            for (long k = 0; k < count; ++k)
              {
                const Value *b = rows[k] + r, *w = m + 3 * k;
                for (int i = 0; i < 3; ++i)
                  {
                    sum[i] += w[i] * simd::load(b + i * stride);
                    if (two)
                      sum[3 + i] += w[i] * simd::load(b + i * stride + lanes);
                  }
              }
            const Register a = sum[0] + sum[1] + sum[2], b = sum[3] + sum[4] + sum[5];
            __builtin_memcpy(block, &a, sizeof a);
            __builtin_memcpy(block + lanes, &b, sizeof b);
            for (long j = 0; j < 2 * lanes && r + j < length; ++j)
              out[r + j] = block[j];
          }
      };
      const std::size_t pair_count =
        static_cast<std::size_t>((stride + 2 * lanes - 1) / (2 * lanes));
      if (count < gather_parallel_from_rows)
        pairs(0, pair_count);
      else
        parallel::for_blocks(pair_count, parallel::Blocks{1, 4}, pairs);
    }
  } // namespace

  void
  MixedPrecisionShapes::reset(const long basis_size, const long double_rows)
  {
    basis_size_    = basis_size;
    double_rows_   = std::clamp(double_rows, 0L, basis_size);
    double_stride_ = rounded_up(double_rows_, double_lanes);
    float_stride_  = rounded_up(basis_size - double_rows_, float_lanes);
    entries_       = 0;
    low_.clear(), high_.clear();
    state_low_.assign(4 * double_stride_, 0.0);
    state_high_.assign(4 * float_stride_, 0.0f);
  }

  double
  MixedPrecisionShapes::unit_round_off() const
  {
    return std::ldexp(1.0, basis_size_ > double_rows_ ? -24 : -53);
  }

  void
  MixedPrecisionShapes::add_entry()
  {
    ++entries_;
    low_.resize(entries_ * 3 * double_stride_, 0.0);
    high_.resize(entries_ * 3 * float_stride_, 0.0f);
  }

  void
  MixedPrecisionShapes::reserve(const long entries)
  {
    low_.reserve(entries * 3 * double_stride_);
    high_.reserve(entries * 3 * float_stride_);
  }

  void
  MixedPrecisionShapes::store(const int e, const double *rows, const long stride)
  {
    for (int row = 0; row < 3; ++row)
      {
        const double *from = rows + row * stride;
        double       *low  = low_.data() + (3 * e + row) * double_stride_;
        float        *high = high_.data() + (3 * e + row) * float_stride_;
        std::copy(from, from + double_rows_, low);
        std::fill(low + double_rows_, low + double_stride_, 0.0);
        std::copy(from + double_rows_, from + basis_size_, high);
        std::fill(high + (basis_size_ - double_rows_), high + float_stride_, 0.0f);
      }
  }

  void
  MixedPrecisionShapes::combination(const int        e,
                                    const double     dx,
                                    const double     dy,
                                    Eigen::VectorXd &phi) const
  {
    phi.resize(basis_size_);
    for (long r = 0; r < basis_size_; ++r)
      {
        double value[3];
        for (int row = 0; row < 3; ++row)
          value[row] = r < double_rows_ ? low_row(e, row)[r] :
                                          static_cast<double>(high_row(e, row)[r - double_rows_]);
        phi[r] = value[0] + dx * value[1] + dy * value[2];
      }
  }

  void
  MixedPrecisionShapes::set_state(const int slot, const Eigen::VectorXd &x)
  {
    std::copy(x.data(), x.data() + double_rows_, state_low_.data() + slot * double_stride_);
    std::copy(x.data() + double_rows_,
              x.data() + basis_size_,
              state_high_.data() + slot * float_stride_);
  }

  void
  MixedPrecisionShapes::gather(const std::vector<int>    &entries,
                               const std::vector<double> &moments,
                               Eigen::VectorXd           &load) const
  {
    const std::size_t count = entries.size();
    load.resize(basis_size_);
    gather_low_rows_.resize(count), gather_high_rows_.resize(count);
    gather_moments_.resize(3 * count);
    for (std::size_t k = 0; k < count; ++k)
      {
        gather_low_rows_[k]  = low_row(entries[k], 0);
        gather_high_rows_[k] = high_row(entries[k], 0);
      }
    std::copy(moments.begin(), moments.begin() + 3 * count, gather_moments_.begin());
    weighted_row_sums<simd::Doubles>(
      gather_low_rows_, moments.data(), double_stride_, double_rows_, load.data());
    weighted_row_sums<simd::Floats>(gather_high_rows_,
                                    gather_moments_.data(),
                                    float_stride_,
                                    basis_size_ - double_rows_,
                                    load.data() + double_rows_);
  }
} // namespace graindamp
