// The modal plate's shape store (modal/mixed_precision_shapes.h) against sums in long
// double, on rows whose first 8 basis vectors carry amplitudes 1e6 times the others' (a
// plate's heave or drift beside its elastic modes):
//   Products    an entry's dot products with the window's state err by at most 8 units of
//               2^-24 of the float part's sum of |terms| plus 8 units of 2^-53 of the
//               double part's: the large amplitudes keep double precision;
//   Gather      the modal load from 77 entries' rows and moments, likewise per row;
//   AllDouble   with every row in double, both err by at most 8 units of 2^-53;
//   Layout      basis sizes around the registers' widths (1, 7, 8, 9, 24, 25, 156) read the
//               rows and the combination B + dx dB/dx + dy dB/dy back in order.
#include "modal/mixed_precision_shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace graindamp;

namespace
{
  struct Fixture
  {
    long                             n;
    std::vector<std::vector<double>> rows;  // per entry 3 n values: B, dB/dx, dB/dy
    std::vector<Eigen::VectorXd>     state; // q_n, v_n, q_{n-1}, v_{n-1}
    MixedPrecisionShapes             shapes;

    Fixture(const long basis_size, const int entries, const long double_rows)
      : n(basis_size)
    {
      std::mt19937                           random(7);
      std::uniform_real_distribution<double> u(-1, 1);
      shapes.reset(n, double_rows);
      for (int e = 0; e < entries; ++e)
        {
          rows.emplace_back(3 * n);
          for (double &b : rows.back())
            b = u(random);
          shapes.add_entry();
          shapes.store(e, rows.back().data(), n);
        }
      for (int slot = 0; slot < 4; ++slot)
        {
          Eigen::VectorXd x(n);
          for (long r = 0; r < n; ++r)
            x[r] = (r < MixedPrecisionShapes::mixed_double_rows ? 1e6 : 1.0) * u(random);
          shapes.set_state(slot, x);
          state.push_back(x);
        }
    }
  };

  // The error bound of a sum of terms, split at `split`: 8 units of 2^-24 of the float
  // part's |terms|, 8 units of 2^-53 of the double part's.
  struct Bound
  {
    long double value = 0, low = 0, high = 0;
    void
    add(const long r, const long split, const long double term)
    {
      value += term;
      (r < split ? low : high) += std::abs(term);
    }
    double
    tolerance() const
    {
      return static_cast<double>(8 * (0x1p-53 * low + 0x1p-24 * high));
    }
  };
} // namespace

TEST(MixedPrecisionShapes, ProductsKeepTheLargeAmplitudesInDouble)
{
  for (const long double_rows : {MixedPrecisionShapes::mixed_double_rows, 156L})
    {
      Fixture f(156, 5, double_rows);
      for (int e = 0; e < 5; ++e)
        {
          double out[4];
          f.shapes.products<4>(e, {0, 0, 1, 2}, {0, 1, 2, 3}, out);
          const int row[4] = {0, 0, 1, 2}, slot[4] = {0, 1, 2, 3};
          for (int k = 0; k < 4; ++k)
            {
              Bound b;
              for (long r = 0; r < f.n; ++r)
                b.add(r,
                      double_rows,
                      (long double)f.rows[e][row[k] * f.n + r] * f.state[slot[k]][r]);
              EXPECT_NEAR(out[k], static_cast<double>(b.value), b.tolerance())
                << "entry " << e << " product " << k << " with " << double_rows
                << " rows in double";
              // Against the large amplitudes the error is then ~1e-11, where all in float
              // it would be 8 units of 2^-24 (5e-7) of them.
              EXPECT_LT(b.tolerance(), 1e-10 * static_cast<double>(b.low));
            }
        }
      EXPECT_EQ(f.shapes.unit_round_off(), double_rows < 156 ? 0x1p-24 : 0x1p-53);
    }
}

TEST(MixedPrecisionShapes, GatherSumsTheEntriesRowsWeightedByTheirMoments)
{
  for (const long double_rows : {MixedPrecisionShapes::mixed_double_rows, 156L})
    {
      Fixture                                f(156, 77, double_rows);
      std::vector<int>                       entries;
      std::vector<double>                    moments;
      std::mt19937                           random(3);
      std::uniform_real_distribution<double> u(-1, 1);
      for (int e = 76; e >= 0; e -= 2) // not in storage order
        {
          entries.push_back(e);
          moments.insert(moments.end(), {10 * u(random), 1e-5 * u(random), 1e-5 * u(random)});
        }
      Eigen::VectorXd load;
      f.shapes.gather(entries, moments, load);
      ASSERT_EQ(load.size(), f.n);
      for (long r = 0; r < f.n; ++r)
        {
          Bound b; // every term of row r is in the same part
          for (std::size_t k = 0; k < entries.size(); ++k)
            for (int i = 0; i < 3; ++i)
              b.add(r,
                    double_rows,
                    (long double)moments[3 * k + i] * f.rows[entries[k]][i * f.n + r]);
          EXPECT_NEAR(load[r], static_cast<double>(b.value), b.tolerance()) << "row " << r;
        }
    }
}

TEST(MixedPrecisionShapes, LayoutReadsTheRowsBackAtEveryBasisSize)
{
  for (const long n : {1L, 7L, 8L, 9L, 24L, 25L, 156L})
    {
      Fixture         f(n, 3, MixedPrecisionShapes::mixed_double_rows);
      Eigen::VectorXd phi;
      for (int e = 0; e < 3; ++e)
        {
          f.shapes.combination(e, 0.5, -0.25, phi);
          ASSERT_EQ(phi.size(), n);
          for (long r = 0; r < n; ++r)
            {
              const double expected =
                f.rows[e][r] + 0.5 * f.rows[e][n + r] - 0.25 * f.rows[e][2 * n + r];
              EXPECT_NEAR(phi[r], expected, 4 * 0x1p-24) << "n " << n << " row " << r;
            }
          // One row against one unit state vector reads that row's value back.
          for (long r = 0; r < n; ++r)
            {
              Eigen::VectorXd unit = Eigen::VectorXd::Zero(n);
              unit[r]              = 1;
              f.shapes.set_state(0, unit);
              double out[1];
              f.shapes.products<1>(e, {1}, {0}, out);
              EXPECT_NEAR(out[0], f.rows[e][n + r], 0x1p-24) << "n " << n << " row " << r;
            }
        }
    }
}
