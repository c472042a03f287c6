// Parallel loops whose results do not depend on the number of threads.
//
// A loop over n items is split into blocks of a size fixed by the loop (Blocks::size):
// block b holds items [b B, min(n, (b+1) B)), whatever the number of threads. The blocks
// run on threads::count() OpenMP threads in any order, but each computes what it would
// compute alone, and a sum over the items is the sum of the blocks' partial sums, added in
// the order of the blocks: the same bits on any number of threads. A loop of fewer than
// Blocks::parallel_from items (where a second thread costs more to start, a few
// microseconds, than it saves; validation/bench_threads measures both) runs its blocks on
// the calling thread, to the same bits.
#pragma once

#include "src/base/threads.h"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace graindamp::parallel
{
  // How a loop is split: blocks of `size` items, run in parallel from `parallel_from`
  // items on. Many blocks per thread keep the threads' shares even.
  struct Blocks
  {
    std::size_t size, parallel_from;
  };

  inline std::size_t
  block_count(const std::size_t n, const Blocks blocks)
  {
    return (n + blocks.size - 1) / blocks.size;
  }

  // Lets the OpenMP regions of its scope run in parallel. The process allows none
  // elsewhere, unless OMP_NUM_THREADS asks for them (mpi_session.h): a library's own OpenMP
  // regions (CHOLMOD's) stay on one thread.
  class ParallelScope
  {
  public:
    ParallelScope()
      : levels_before_(omp_get_max_active_levels())
    {
      omp_set_max_active_levels(std::max(1, levels_before_));
    }
    ~ParallelScope()
    {
      omp_set_max_active_levels(levels_before_);
    }
    ParallelScope(const ParallelScope &) = delete;
    ParallelScope &
    operator=(const ParallelScope &) = delete;

  private:
    int levels_before_;
  };

  // Whether a loop of n items runs its blocks on the calling thread.
  inline bool
  on_calling_thread(const std::size_t n, const Blocks blocks)
  {
    return block_count(n, blocks) <= 1 ||
           n < std::min(blocks.parallel_from, threads::test_parallel_from()) ||
           threads::count() == 1;
  }

  // body(b, begin, end) for every block b of [0, n).
  template <class Body>
  void
  for_each_block(const std::size_t n, const Blocks blocks, const Body &body)
  {
    const long count = static_cast<long>(block_count(n, blocks));
    auto       run   = [&](const long b) {
      const std::size_t begin = static_cast<std::size_t>(b) * blocks.size;
      body(static_cast<std::size_t>(b), begin, std::min(n, begin + blocks.size));
    };
    if (on_calling_thread(n, blocks))
      {
        for (long b = 0; b < count; ++b)
          run(b);
        return;
      }
    // Static: each thread takes a contiguous share of the blocks, the same share of the
    // particles in every loop of a step, whose data then stay in its caches.
    const ParallelScope parallel;
#pragma omp parallel for schedule(static) num_threads(threads::count())
    for (long b = 0; b < count; ++b)
      run(b);
  }

  // body(begin, end) for every block of [0, n).
  template <class Body>
  void
  for_blocks(const std::size_t n, const Blocks blocks, const Body &body)
  {
    for_each_block(n, blocks, [&](std::size_t, std::size_t begin, std::size_t end) {
      body(begin, end);
    });
  }

  // Several sums taken in one pass.
  template <std::size_t N, class Value = double>
  struct Sums
  {
    std::array<Value, N> value{};
    Sums &
    operator+=(const Sums &other)
    {
      for (std::size_t k = 0; k < N; ++k)
        value[k] += other.value[k];
      return *this;
    }
    Value
    operator[](const std::size_t k) const
    {
      return value[k];
    }
  };

  // A largest value, "summed" by taking the larger (exact in any order).
  struct Max
  {
    double value = 0;
    Max &
    operator+=(const Max &other)
    {
      value = std::max(value, other.value);
      return *this;
    }
  };

  // The sum of partial(begin, end) over the blocks of [0, n), in block order; a
  // value-initialised Sum for n = 0. Sum: double, Sums<N>, Max, or any type with +=.
  template <class Sum, class Partial>
  Sum
  sum_blocks(const std::size_t n, const Blocks blocks, const Partial &partial)
  {
    // The first part is taken as it is (0 + x would turn a sum of -0 into +0).
    Sum  total{};
    auto add = [&total](const std::size_t b, const Sum &part) {
      if (b == 0)
        total = part;
      else
        total += part;
    };
    if (on_calling_thread(n, blocks))
      {
        // Each block added as it is done, without a store of the parts.
        for_each_block(n, blocks, [&](std::size_t b, std::size_t begin, std::size_t end) {
          add(b, partial(begin, end));
        });
        return total;
      }
    std::vector<Sum> parts(block_count(n, blocks));
    for_each_block(n, blocks, [&](std::size_t b, std::size_t begin, std::size_t end) {
      parts[b] = partial(begin, end);
    });
    for (std::size_t b = 0; b < parts.size(); ++b)
      add(b, parts[b]);
    return total;
  }

  // What collect(begin, end, items) appends for each block of [0, n), in block order: the
  // items a loop over [0, n) would push in turn.
  template <class Item, class Collect>
  void
  collect_blocks(const std::size_t  n,
                 const Blocks       blocks,
                 std::vector<Item> &items,
                 const Collect     &collect)
  {
    // On the calling thread every block appends to `items` in turn (no store of the parts).
    items.clear();
    if (on_calling_thread(n, blocks))
      {
        for_each_block(n, blocks, [&](std::size_t, std::size_t begin, std::size_t end) {
          collect(begin, end, items);
        });
        return;
      }
    std::vector<std::vector<Item>> parts(block_count(n, blocks));
    for_each_block(n, blocks, [&](std::size_t b, std::size_t begin, std::size_t end) {
      collect(begin, end, parts[b]);
    });
    for (const std::vector<Item> &part : parts)
      items.insert(items.end(), part.begin(), part.end());
  }
} // namespace graindamp::parallel
