// The `modal` plate's shape cache on its own (modal/shape_cache.h): an entry serves the
// points within its reuse radius of its centre and no others, entries unused for
// entry_lifetime_steps windows are freed and their slots reused, a point whose entry was
// freed reads a fresh one at its own position, and the pool stays within its memory
// estimate.
#include "modal/shape_cache.h"

#include "tests/coarse_modal_basis.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

using namespace graindamp;

namespace
{
  // The coarse basis and its cache, at rest.
  struct Fixture : graindamp::testing::CoarseModalBasis
  {
    ModalShapeCache cache;
    Eigen::VectorXd zero;

    Fixture()
      : cache(basis, false)
      , zero(Eigen::VectorXd::Zero(basis.size()))
    {
      cache.set_time_step(1e-5);
      cache.set_window_state(zero, zero, zero, zero);
    }
  };
} // namespace

TEST(ModalShapeCache, ReusesAnEntryWithinItsRadiusOnly)
{
  Fixture            f;
  const SurfacePoint at{0.19, 0.31}; // inside a cell, away from its faces
  const double       radius = f.cache.reuse_radius_m(at);
  ASSERT_GT(radius, 0);
  EXPECT_EQ(radius, f.cache.tolerance_m());
  LocatedPoints located;
  f.cache.locate({at}, located);
  const long evaluations = f.basis.evaluations();
  EXPECT_EQ(f.cache.pool(), 1);
  f.cache.locate({{at.x_m + 0.5 * radius, at.y_m}}, located);
  EXPECT_EQ(f.basis.evaluations(), evaluations);
  EXPECT_EQ(located.indices(0)[0], 0);
  EXPECT_NEAR(located.values(0)[0], 0.5 * radius, 1e-15); // (x + r / 2) - x, rounded
  f.cache.locate({{at.x_m + 2 * radius, at.y_m}}, located);
  EXPECT_EQ(f.basis.evaluations(), evaluations + 1);
  EXPECT_EQ(f.cache.pool(), 2);
  EXPECT_EQ(located.values(0)[0], 0.0);
}

TEST(ModalShapeCache, FreesUnusedEntriesAndForwardsTheirPoints)
{
  Fixture            f;
  const SurfacePoint at{0.19, 0.31};
  LocatedPoints      located;
  f.cache.locate({at}, located);
  EXPECT_EQ(f.cache.live_entries(), 1);
  for (long n = 0; n < ModalShapeCache::entry_lifetime_steps; ++n)
    f.cache.next_window();
  EXPECT_EQ(f.cache.live_entries(), 1); // unused for fewer windows than its lifetime
  for (long n = 0; n < ModalShapeCache::entry_lifetime_steps; ++n)
    f.cache.next_window();
  EXPECT_EQ(f.cache.live_entries(), 0);
  EXPECT_EQ(f.cache.pool(), 1);
  // Read as located before: a new entry at the point, in the freed slot.
  double    dx = 1, dy = 1;
  const int e = f.cache.entry_of(located, 0, dx, dy);
  EXPECT_EQ(e, 0);
  EXPECT_EQ(dx, 0.0);
  EXPECT_EQ(dy, 0.0);
  EXPECT_EQ(f.cache.entry(e).x, at.x_m);
  EXPECT_EQ(f.cache.live_entries(), 1);
  EXPECT_EQ(f.cache.pool(), 1);
  // And found again through the forwarding, without another evaluation.
  const long evaluations = f.basis.evaluations();
  EXPECT_EQ(f.cache.entry_of(located, 0, dx, dy), e);
  EXPECT_EQ(f.basis.evaluations(), evaluations);
}

TEST(ModalShapeCache, PoolOfMovingPointsStaysWithinItsEstimate)
{
  Fixture                   f;
  const int                 count = 500;
  const double              step  = 3 * f.cache.tolerance_m();
  std::vector<SurfacePoint> points(count);
  LocatedPoints             located;
  for (long n = 0; n < 3 * ModalShapeCache::entry_lifetime_steps; ++n)
    {
      for (int k = 0; k < count; ++k)
        points[k] = {0.15 + 0.2 * (k % 25) / 25 + n * step, 0.15 + 0.2 * (k / 25) / 20};
      f.cache.locate(points, located);
      f.cache.next_window();
    }
  EXPECT_GE(f.basis.evaluations(), 3 * ModalShapeCache::entry_lifetime_steps * count);
  // Freed after their lifetime: at most two lifetimes' worth of entries are held.
  EXPECT_LE(f.cache.pool(), 2 * ModalShapeCache::entry_lifetime_steps * count);
  EXPECT_LE(f.cache.bytes(), f.cache.memory_estimate_B(count));
}
