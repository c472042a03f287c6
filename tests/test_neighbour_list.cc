// Neighbour search: the linked-cell Verlet list holds exactly the pairs an all-pairs
// search finds, on random packings of several densities and shapes (and with a particle
// far away, which stretches the cell grid); while no particle has moved more than half
// the skin it still holds every touching pair; a rebuild carries the history over.
#include "src/dem/neighbour_list.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

using namespace graindamp;

namespace
{
  ParticleArrays
  random_packing(const int      n,
                 const double   lx,
                 const double   ly,
                 const double   lz,
                 const unsigned seed)
  {
    ParticleArrays p;
    p.resize(n);
    std::mt19937                           random(seed);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < n; ++i)
      p.x[i] = lx * u(random), p.y[i] = ly * u(random), p.z[i] = lz * u(random);
    return p;
  }

  std::set<std::pair<int, int>>
  listed_pairs(const NeighbourList &list)
  {
    std::set<std::pair<int, int>> pairs;
    for (std::size_t i = 0; i + 1 < list.start.size(); ++i)
      for (int s = list.start[i]; s < list.start[i + 1]; ++s)
        pairs.insert({static_cast<int>(i), list.partner[s]});
    return pairs;
  }

  std::set<std::pair<int, int>>
  brute_force(const ParticleArrays &p, const double cutoff)
  {
    std::set<std::pair<int, int>> pairs;
    for (const auto &pair : all_pairs_within(p, cutoff))
      pairs.insert({pair[0], pair[1]});
    return pairs;
  }
} // namespace

TEST(NeighbourList, SamePairsAsAllPairsSearch)
{
  const double r = 0.004, skin = 0.0008, cutoff = 2 * r + skin;
  struct Case
  {
    int    n;
    double lx, ly, lz;
  };
  // Dense and dilute boxes, a flat layer, a long column.
  for (const Case c : {Case{500, 0.06, 0.06, 0.06},
                       Case{2000, 0.1, 0.1, 0.05},
                       Case{300, 0.3, 0.3, 0.001},
                       Case{400, 0.01, 0.01, 0.5}})
    for (unsigned seed = 1; seed <= 3; ++seed)
      {
        ParticleArrays p = random_packing(c.n, c.lx, c.ly, c.lz, seed);
        NeighbourList  list;
        list.build(p, cutoff, skin);
        const auto expected = brute_force(p, cutoff);
        EXPECT_EQ(listed_pairs(list), expected) << c.n << " particles, seed " << seed;
        EXPECT_GT(expected.size(), 0u);
      }
}

TEST(NeighbourList, FarAwayParticleDoesNotBreakTheCells)
{
  const double   r = 0.004, skin = 0.0008, cutoff = 2 * r + skin;
  ParticleArrays p = random_packing(1000, 0.1, 0.1, 0.1, 9);
  p.x[17] = 100, p.z[17] = -50; // fell off the scene
  NeighbourList list;
  list.build(p, cutoff, skin);
  EXPECT_EQ(listed_pairs(list), brute_force(p, cutoff));
}

TEST(NeighbourList, ValidUntilHalfTheSkinIsUsedUp)
{
  const double   r = 0.004, skin = 0.0008, cutoff = 2 * r + skin;
  ParticleArrays p = random_packing(1500, 0.08, 0.08, 0.08, 4);
  NeighbourList  list;
  list.build(p, cutoff, skin);
  const ParticleArrays at_build = p;
  // Every particle moves by less than skin/2 in a random direction.
  std::mt19937                           random(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t i = 0; i < p.size(); ++i)
    {
      double       d[3] = {u(random), u(random), u(random)};
      const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      const double step = 0.49 * skin * std::abs(u(random)) / norm;
      p.x[i] += step * d[0], p.y[i] += step * d[1], p.z[i] += step * d[2];
    }
  ASSERT_FALSE(list.needs_rebuild(p));
  const auto listed = listed_pairs(list);
  for (const auto &pair : brute_force(p, 2 * r))
    EXPECT_TRUE(listed.count(pair))
      << "touching pair " << pair.first << "," << pair.second << " missing";
  p.x[3] = at_build.x[3] + 0.51 * skin, p.y[3] = at_build.y[3], p.z[3] = at_build.z[3];
  EXPECT_TRUE(list.needs_rebuild(p));
}

TEST(NeighbourList, RebuildCarriesHistoryOfPersistingPairs)
{
  const double   r = 0.004, skin = 0.0008, cutoff = 2 * r + skin;
  ParticleArrays p = random_packing(800, 0.07, 0.07, 0.07, 6);
  NeighbourList  list;
  list.build(p, cutoff, skin);
  // Mark every pair with its indices.
  for (std::size_t i = 0; i + 1 < list.start.size(); ++i)
    for (int s = list.start[i]; s < list.start[i + 1]; ++s)
      list.history[s] = {double(i), double(list.partner[s]), 1, 2}, list.touching[s] = 1;
  for (std::size_t i = 0; i < p.size(); ++i)
    p.x[i] += 0.3 * skin * std::sin(double(i));
  list.build(p, cutoff, skin);
  long carried = 0;
  for (std::size_t i = 0; i + 1 < list.start.size(); ++i)
    for (int s = list.start[i]; s < list.start[i + 1]; ++s)
      if (list.history[s][2] == 1)
        {
          EXPECT_EQ(list.history[s][0], double(i));
          EXPECT_EQ(list.history[s][1], double(list.partner[s]));
          ++carried;
        }
  EXPECT_GT(carried, 100);
}
