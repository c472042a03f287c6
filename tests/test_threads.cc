// Threads: the parallel loops (src/base/parallel_blocks.h) give the bits of one thread on
// any number, and so does a DEM bed large enough that every loop runs in parallel; a short
// loop stays on the calling thread; the run estimate counts the threads. The command line's runs on
// 1, 2 and 3 threads are compared by validation/bit_identity.py (tests/CMakeLists.txt, Threads.*).
#include "fdtd/fdtd_plate.h"

#include "src/base/parallel_blocks.h"
#include "src/base/parallel_shares.h"
#include "src/base/threads.h"
#include "src/coupling/run_warnings.h"
#include "src/coupling/scene.h"
#include "src/dem/contact/rolling_resistance.h"
#include "src/dem/contact/twisting_resistance.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <cstring>
#include <mutex>
#include <random>
#include <set>
#include <vector>

#include "dem_harness.h"

using namespace graindamp;
using graindamp::testing::DemHarness;

namespace
{
  // Restores one thread at the end of a test.
  struct ThreadCount
  {
    explicit ThreadCount(const int count)
    {
      threads::use(count);
    }
    ~ThreadCount()
    {
      threads::use(1);
    }
  };

  // Values of many magnitudes, whose sum depends on the order it is taken in.
  std::vector<double>
  values_of_many_magnitudes(const std::size_t n)
  {
    std::mt19937                           random(7);
    std::uniform_real_distribution<double> mantissa(-1, 1);
    std::uniform_int_distribution<int>     exponent(-30, 30);
    std::vector<double>                    v(n);
    for (double &x : v)
      x = std::ldexp(mantissa(random), exponent(random));
    return v;
  }

  double
  blocked_sum(const std::vector<double> &v, const parallel::Blocks blocks)
  {
    return parallel::sum_blocks<double>(v.size(), blocks, [&](std::size_t begin, std::size_t end) {
      double s = 0;
      for (std::size_t i = begin; i < end; ++i)
        s += v[i];
      return s;
    });
  }

  bool
  same_bits(const double a, const double b)
  {
    return std::memcmp(&a, &b, sizeof a) == 0;
  }
} // namespace

TEST(ParallelBlocks, ASumHasTheBitsOfOneThreadOnTwoAndThree)
{
  const std::vector<double> v = values_of_many_magnitudes(100000);
  const parallel::Blocks    blocks{64, 0};
  // One thread, block by block in order, as the header says.
  double expected = 0;
  for (std::size_t begin = 0; begin < v.size(); begin += blocks.size)
    {
      double s = 0;
      for (std::size_t i = begin; i < std::min(v.size(), begin + blocks.size); ++i)
        s += v[i];
      expected = begin == 0 ? s : expected + s;
    }
  double plain = 0;
  for (const double x : v)
    plain += x;
  ASSERT_FALSE(same_bits(plain, expected)) << "the values do not tell an order from another";
  for (const int count : {1, 2, 3})
    {
      const ThreadCount threads(count);
      EXPECT_TRUE(same_bits(blocked_sum(v, blocks), expected)) << count << " threads";
    }
}

TEST(ParallelBlocks, CollectKeepsTheOrderOfALoop)
{
  const ThreadCount threads(3);
  std::vector<int>  odd;
  parallel::collect_blocks(10000,
                           parallel::Blocks{37, 0},
                           odd,
                           [](std::size_t begin, std::size_t end, std::vector<int> &found) {
                             for (std::size_t i = begin; i < end; ++i)
                               if (i % 2 == 1)
                                 found.push_back(static_cast<int>(i));
                           });
  ASSERT_EQ(odd.size(), 5000u);
  for (std::size_t k = 0; k < odd.size(); ++k)
    ASSERT_EQ(odd[k], static_cast<int>(2 * k + 1));
}

TEST(ParallelBlocks, AShortLoopStaysOnTheCallingThreadAndALongOneUsesEvery)
{
  const ThreadCount threads(2);
  std::mutex        guard;
  std::set<int>     seen;
  bool              in_parallel = false;
  const auto        record      = [&](std::size_t, std::size_t, std::size_t) {
    const std::lock_guard<std::mutex> lock(guard);
    seen.insert(omp_get_thread_num());
    in_parallel = in_parallel || omp_in_parallel();
  };
  parallel::for_each_block(999, parallel::Blocks{10, 1000}, record);
  EXPECT_EQ(seen, std::set<int>{0});
  EXPECT_FALSE(in_parallel);
  parallel::for_each_block(1000, parallel::Blocks{10, 1000}, record);
  EXPECT_EQ(seen, (std::set<int>{0, 1}));
  EXPECT_TRUE(in_parallel);
}

TEST(ParallelBlocks, SharesByWorkRunEveryBlockOnceInEqualWorkNotEqualCount)
{
  // Item i costs n - i: the first blocks hold most of the work, as a settled bed's lower
  // rows hold most of the partners.
  const std::size_t        n = 10000;
  const parallel::Blocks   blocks{100, 0};
  const auto               work_before = [&](std::size_t i) { return i * n - i * (i - 1) / 2; };
  const ThreadCount        threads(2);
  std::vector<int>         runs(parallel::block_count(n, blocks), 0);
  std::vector<double>      work_of_thread(2, 0);
  std::vector<std::size_t> blocks_of_thread(2, 0);
  parallel::for_each_block_by_work(
    n, blocks, work_before, [&](std::size_t b, std::size_t begin, std::size_t end) {
      ++runs[b]; // each block on one thread: no race
      const int t = omp_get_thread_num();
#pragma omp critical
      {
        work_of_thread[t] += static_cast<double>(work_before(end) - work_before(begin));
        blocks_of_thread[t] += 1;
      }
    });
  EXPECT_EQ(std::count(runs.begin(), runs.end(), 1), static_cast<long>(runs.size()));
  // Equal work to within a block's (at most the first block's, 1 % of it all).
  const double total = static_cast<double>(work_before(n));
  EXPECT_NEAR(work_of_thread[0] / total, 0.5, 0.01);
  // Thread 0 takes the costly first blocks: fewer than half of them.
  EXPECT_LT(blocks_of_thread[0], runs.size() / 3);
}

namespace
{
  // A bed in which every loop of the DEM runs in parallel: 24 x 24 columns of 16 lead
  // spheres (above every threshold of dem_blocks.h), each resting on the one below with a small
  // overlap, jittered sideways so that neighbouring columns touch, falling onto the floor and into
  // each other.
  std::vector<double>
  bed_after_steps(const int                 threads_used,
                  const int                 steps,
                  DemEnergies              &energies,
                  const ParticleParameters &species = ParticleParameters()) // Table 1 lead
  {
    const ThreadCount                      threads(threads_used);
    std::mt19937                           random(3);
    std::uniform_real_distribution<double> jitter(-0.2e-3, 0.2e-3);
    std::vector<Vec3>                      positions;
    const double                           r = species.radius_m, pitch = 2 * r - 0.1e-3;
    for (int layer = 0; layer < 16; ++layer)
      for (int row = 0; row < 24; ++row)
        for (int column = 0; column < 24; ++column)
          positions.push_back({0.1 + column * pitch + jitter(random),
                               0.1 + row * pitch + jitter(random),
                               r + layer * (2 * r - 1e-6)});
    DemHarness bed(species, positions, 1e-6);
    for (int n = 0; n < steps; ++n)
      bed.step();
    energies = bed.dem->energies();
    std::vector<double> state;
    for (const std::vector<double> *a : bed.p().all_doubles())
      state.insert(state.end(), a->begin(), a->end());
    return state;
  }
} // namespace

namespace
{
  void
  expect_the_bits_of_one_thread(const ParticleParameters &species)
  {
    DemEnergies               one_energies, energies;
    const std::vector<double> one = bed_after_steps(1, 400, one_energies, species);
    ASSERT_EQ(one.size(), 18u * 24 * 24 * 16);
    for (const int count : {2, 3})
      {
        const std::vector<double> state = bed_after_steps(count, 400, energies, species);
        ASSERT_EQ(state.size(), one.size());
        EXPECT_EQ(std::memcmp(state.data(), one.data(), one.size() * sizeof(double)), 0)
          << count << " threads";
        EXPECT_TRUE(same_bits(energies.kinetic_J, one_energies.kinetic_J)) << count << " threads";
        EXPECT_TRUE(same_bits(energies.dissipated_J, one_energies.dissipated_J))
          << count << " threads";
        EXPECT_TRUE(same_bits(energies.contact_J, one_energies.contact_J)) << count << " threads";
      }
  }
} // namespace

TEST(DemThreads, ABedWhereEveryLoopRunsInParallelHasTheBitsOfOneThread)
{
  expect_the_bits_of_one_thread(ParticleParameters());
}

// Rolling and twisting resistance: torques opposite on the two spheres of a pair, gathered in
// parallel as in the loop on one thread.
TEST(DemThreads, WithRollingAndTwistingResistanceTheBedHasTheBitsOfOneThread)
{
  ParticleParameters species;
  species.contact.coefficients<RollingResistance>().friction_pp        = 0.05;
  species.contact.coefficients<RollingResistance>().friction_boundary  = 0.05;
  species.contact.coefficients<TwistingResistance>().friction_pp       = 0.1;
  species.contact.coefficients<TwistingResistance>().friction_boundary = 0.1;
  expect_the_bits_of_one_thread(species);
}


namespace
{
  // The estimate's cost of a step on two threads over one, for dem_step_cost_s and fdtd.
  template <class Cost>
  double
  two_over_one(const Cost &cost)
  {
    double one = 0, two = 0;
    {
      ThreadCount single(1);
      one = cost();
    }
    {
      ThreadCount pair(2);
      two = cost();
    }
    return two / one;
  }
} // namespace

// The run estimate and the backend choice count the threads where a part runs on them, by
// Amdahl's law with the parallel share measured by bench_threads, and not below the
// thresholds where a part stays on one thread: the paper's 80 spheres and its 101 x 101 grid.
TEST(ThreadEstimate, TheDemAndFdtdStepCostsCountTheThreadsAboveTheirThresholds)
{
  const std::string scenes  = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/";
  const Scene       paper   = Scene::load(scenes + "paper.prm");
  const double expected_two = threads::usable_cores() >= 2 ? 1 - 0.5 * dem_parallel_share : 1.0;
  EXPECT_DOUBLE_EQ(two_over_one([&] { return dem_step_cost_s(paper, 80); }), 1.0);
  EXPECT_NEAR(two_over_one([&] { return dem_step_cost_s(paper, 10000); }), expected_two, 1e-12);
  const double fdtd_two = threads::usable_cores() >= 2 ? 1 - 0.5 * FdtdPlate::parallel_share : 1.0;
  EXPECT_DOUBLE_EQ(two_over_one([] { return FdtdPlate::step_cost_s(101 * 101); }), 1.0);
  EXPECT_NEAR(two_over_one([] { return FdtdPlate::step_cost_s(401 * 401); }), fdtd_two, 1e-12);
}
