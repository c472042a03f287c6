// Parallel loops over items of unlike cost: the blocks of parallel_blocks.h, shared out
// among the threads by work instead of by count, to the same results.
#pragma once

#include "src/base/parallel_blocks.h"

#include <omp.h>

#include <algorithm>
#include <cstddef>

namespace graindamp::parallel
{
  // for_each_block() whose items cost unlike amounts: work_before(i) is the work of items
  // [0, i) (non-decreasing, any unit). The threads take contiguous shares of the blocks of
  // about equal work, not of equal count; each block still computes what it would alone,
  // so the results are those of for_each_block().
  template <class WorkBefore, class Body>
  void
  for_each_block_by_work(const std::size_t n,
                         const Blocks      blocks,
                         const WorkBefore &work_before,
                         const Body       &body)
  {
    if (on_calling_thread(n, blocks))
      {
        for_each_block(n, blocks, body);
        return;
      }
    const std::size_t count = block_count(n, blocks);
    const auto        work  = [&](const std::size_t b) {
      return static_cast<double>(work_before(std::min(n, b * blocks.size)));
    };
    const double total = work(count);
    // Share t of T starts at the first block with at least t / T of the work before it.
    const auto first = [&](const int t, const int team) {
      std::size_t low = 0, high = count;
      while (low < high)
        {
          const std::size_t mid = (low + high) / 2;
          if (work(mid) * team < total * t)
            low = mid + 1;
          else
            high = mid;
        }
      return t == team ? count : low;
    };
    const auto share = [&](const int t, const int team) {
      for (std::size_t b = first(t, team), last = first(t + 1, team); b < last; ++b)
        {
          const std::size_t begin = b * blocks.size;
          body(b, begin, std::min(n, begin + blocks.size));
        }
    };
    const ParallelScope parallel;
    // Each thread its share.
#pragma omp parallel num_threads(threads::count())
    {
      share(omp_get_thread_num(), omp_get_num_threads());
    }
  }
} // namespace graindamp::parallel
