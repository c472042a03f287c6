// The `modal` cache's nodal-field store (modal/nodal_field_shapes.h) against its rows store
// (modal/cached_row_shapes.h, in double): the same surface, slopes, loads and combinations at
// the same entries, to round-off, on a coarse fem source and its 20 lowest modes; the fields
// of a continued window are those of the window before, to the bit.
#include "modal/cached_row_shapes.h"
#include "modal/nodal_field_shapes.h"

#include "tests/coarse_modal_basis.h"

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <vector>

using namespace graindamp;

namespace
{
  struct Fixture : graindamp::testing::CoarseModalBasis
  {
    std::mt19937 random{7};

    Eigen::VectorXd
    state()
    {
      std::uniform_real_distribution<double> u(-1, 1);
      Eigen::VectorXd                        x(basis.size());
      for (Eigen::Index r = 0; r < x.size(); ++r)
        x[r] = u(random);
      return x;
    }
    // Points across a half of the plate (half 0: x below the middle, 1: above it), some
    // next to a cell's face (where the source blends its cells: more nodes than a cell's).
    PendingShapes
    entries(const int first, const int count, const int half = 0)
    {
      PendingShapes pending;
      const double  cell = plate.length_x_m / 4;
      for (int k = 0; k < count; ++k)
        {
          const double s = (k + 0.5) / count;
          const double x = half * 2 * cell + (k % 3 == 0 ? cell + 1e-6 * s : 2 * cell * s);
          basis.weights_at({x, plate.length_y_m * (0.9 - 0.8 * s)}, pending.push(first + k));
        }
      return pending;
    }
  };

  // |a[i] - b[i]| within 1e-13 of `scale` (a bound on the sum of the products' |terms|).
  void
  expect_close(const double *a, const double *b, const int count, const double scale)
  {
    for (int i = 0; i < count; ++i)
      EXPECT_NEAR(a[i], b[i], 1e-13 * scale) << "product " << i;
  }
} // namespace

TEST(NodalFieldShapes, ReadTheSurfaceAndTakeTheLoadsAsTheCombinedRowsDo)
{
  Fixture          f;
  CachedRowShapes  rows(f.basis, f.basis.size());
  NodalFieldShapes nodal(f.basis.nodal_rows());
  const int        count = 24;
  for (int e = 0; e < count; ++e)
    rows.add_entry(), nodal.add_entry();
  // Half the entries stored before the window's state, half after on nodes not yet used
  // (a node's first use).
  const PendingShapes early = f.entries(0, count / 2), late = f.entries(count / 2, count / 2, 1);
  rows.store(early), nodal.store(early);
  const Eigen::VectorXd q = f.state(), v = f.state(), qb = f.state(), vb = f.state();
  rows.set_window_state(q, v, qb, vb), nodal.set_window_state(q, v, qb, vb);
  rows.store(late), nodal.store(late);

  std::size_t widest = 0;
  for (const PendingShapes *p : {&early, &late})
    for (std::size_t k = 0; k < p->count; ++k)
      widest = std::max(widest, p->items[k].weights.nodes.size());
  EXPECT_GT(widest, 16u); // an entry in a blend band, beyond a record's own nodes

  const double scale = f.basis.nodal_rows().cwiseAbs().maxCoeff() * q.size() * 64;
  for (int e = 0; e < count; ++e)
    {
      double a[4], b[4];
      rows.window_products(e, a), nodal.window_products(e, b);
      expect_close(a, b, 4, scale);
      rows.before_products(e, a), nodal.before_products(e, b);
      expect_close(a, b, 3, scale);
      Eigen::VectorXd phi_rows, phi_nodal;
      rows.combination(e, 1e-4, -2e-4, phi_rows), nodal.combination(e, 1e-4, -2e-4, phi_nodal);
      EXPECT_LE((phi_rows - phi_nodal).cwiseAbs().maxCoeff(), 1e-13 * scale);
    }

  std::vector<int>    loaded;
  std::vector<double> moments;
  std::mt19937        random(3);
  for (int e = 0; e < count; e += 2)
    {
      loaded.push_back(e);
      for (int i = 0; i < 3; ++i)
        moments.push_back(std::uniform_real_distribution<double>(-1, 1)(random));
    }
  Eigen::VectorXd load_rows, load_nodal;
  rows.gather(loaded, moments, load_rows), nodal.gather(loaded, moments, load_nodal);
  ASSERT_EQ(load_nodal.size(), f.basis.size());
  EXPECT_LE((load_rows - load_nodal).cwiseAbs().maxCoeff(), 1e-13 * scale);
  EXPECT_GT(load_nodal.cwiseAbs().maxCoeff(), 1e-3);
  // A second gather starts from no loads.
  nodal.gather({}, {}, load_nodal);
  EXPECT_EQ(load_nodal.cwiseAbs().maxCoeff(), 0.0);
}

TEST(NodalFieldShapes, AContinuedWindowKeepsTheFieldsOfTheOneBefore)
{
  Fixture             f;
  NodalFieldShapes    continued(f.basis.nodal_rows()), fresh(f.basis.nodal_rows());
  const int           count   = 12;
  const PendingShapes pending = f.entries(0, count);
  for (int e = 0; e < count; ++e)
    continued.add_entry(), fresh.add_entry();
  continued.store(pending), fresh.store(pending);
  const Eigen::VectorXd q0 = f.state(), v0 = f.state(), q1 = f.state(), v1 = f.state(),
                        q2 = f.state(), v2 = f.state();
  continued.set_window_state(q1, v1, q0, v0);
  continued.set_window_state(q2, v2, q1, v1); // q_{n-1}, v_{n-1}: the window before's
  fresh.set_window_state(q2, v2, q1, v1);
  for (int e = 0; e < count; ++e)
    {
      double a[3], b[3], c[4], d[4];
      continued.before_products(e, a), fresh.before_products(e, b);
      continued.window_products(e, c), fresh.window_products(e, d);
      for (int i = 0; i < 3; ++i)
        EXPECT_EQ(a[i], b[i]);
      for (int i = 0; i < 4; ++i)
        EXPECT_EQ(c[i], d[i]);
    }
  // After a jump of the state the fields before are evaluated afresh.
  continued.set_window_state(q0, v0, q2, v0);
  fresh.set_window_state(q0, v0, q2, v0);
  for (int e = 0; e < count; ++e)
    {
      double a[3], b[3];
      continued.before_products(e, a), fresh.before_products(e, b);
      for (int i = 0; i < 3; ++i)
        EXPECT_EQ(a[i], b[i]);
    }
}
