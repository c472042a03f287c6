// The located points' and the loads' own bookkeeping: a copy of a located point moves the
// part of its data the backend filled, and two sets of loads exchanged keep their serials.
#include "src/plate/located_points.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

using namespace graindamp;

TEST(LocatedPoints, ACopyMovesTheFilledPartOnly)
{
  LocatedPoints source, target;
  source.reset(4, 6), target.reset(4, 6);
  const std::size_t k = source.append({0.1, 0.2}, true);
  for (int c = 0; c < 4; ++c)
    source.indices(k)[c] = 10 + c;
  for (int c = 0; c < 6; ++c)
    source.values(k)[c] = 1.5 + c;
  source.set_filled(k, 2, 3);
  const std::size_t j = target.append({0.3, 0.4}, false);
  std::fill_n(target.indices(j), 4, -1);
  std::fill_n(target.values(j), 6, -1.0);

  target.assign_copy(j, source, k);
  EXPECT_EQ(target.point(j).x_m, 0.1);
  EXPECT_TRUE(target.on_plate(j));
  for (int c = 0; c < 4; ++c)
    EXPECT_EQ(target.indices(j)[c], c < 2 ? 10 + c : -1) << c;
  for (int c = 0; c < 6; ++c)
    EXPECT_EQ(target.values(j)[c], c < 3 ? 1.5 + c : -1.0) << c;

  // The copy keeps the filled part: copied on, it moves the same part again.
  LocatedPoints again;
  again.reset(4, 6);
  const std::size_t m = again.append({0, 0}, false);
  std::fill_n(again.values(m), 6, 7.0);
  again.assign_copy(m, target, j);
  for (int c = 0; c < 6; ++c)
    EXPECT_EQ(again.values(m)[c], c < 3 ? 1.5 + c : 7.0) << c;

  // A point the backend did not mark moves whole.
  source.set_filled(k, 4, 6);
  target.assign_copy(j, source, k);
  for (int c = 0; c < 6; ++c)
    EXPECT_EQ(target.values(j)[c], 1.5 + c) << c;
}

TEST(PlateLoads, ExchangedSetsKeepTheirLoadsAndSerials)
{
  LocatedPoints at;
  at.reset(1, 1);
  const std::size_t k = at.append({0.1, 0.2}, true);
  at.indices(k)[0] = 3, at.values(k)[0] = 0.5;
  PlateLoads a, b;
  a.add(at, k, 2.0, LoadSource::contact, 0.25, -0.5);
  const std::uint64_t serial_a = a.serial(), serial_b = b.serial();
  ASSERT_NE(serial_a, serial_b);

  a.swap(b);
  EXPECT_EQ(a.size(), 0u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b.force_N(0), 2.0);
  EXPECT_EQ(b.moment_x_N_m(0), 0.25);
  EXPECT_EQ(b.moment_y_N_m(0), -0.5);
  EXPECT_EQ(b.where().values(0)[0], 0.5);
  EXPECT_EQ(b.where().indices(0)[0], 3);
  EXPECT_EQ(b.serial(), serial_a);
  EXPECT_EQ(a.serial(), serial_b);
}
