// The padded nodal arrays of the `fdtd` backend: node (i, j) of the grid at
//     (j + 2) * stride + i + column_offset,
// with rows and columns of zeros (at least two on every side), so that the 13-point
// stencils at the edges read valid memory. The stride is a multiple of 8 doubles and column
// 2, where the interior kernel starts, at a multiple of 8: with the arrays on cache lines
// (CacheAlignedAllocator) every row of the interior begins on one.
#pragma once

#include "fdtd/kirchhoff_grid_operator.h"

#include <cstddef>
#include <new>
#include <vector>

namespace graindamp
{
  // Allocates on 64-byte (cache-line) boundaries, so that the grid rows of a nodal array
  // start on one and the vector loads and stores of the kernels split no lines.
  template <class T>
  struct CacheAlignedAllocator
  {
    using value_type = T;
    static constexpr std::align_val_t line{64};
    CacheAlignedAllocator() = default;
    template <class U>
    CacheAlignedAllocator(const CacheAlignedAllocator<U> &)
    {}
    T *
    allocate(const std::size_t n)
    {
      return static_cast<T *>(::operator new(n * sizeof(T), line));
    }
    void
    deallocate(T *p, std::size_t)
    {
      ::operator delete(p, line);
    }
    bool
    operator==(const CacheAlignedAllocator &) const
    {
      return true;
    }
    bool
    operator!=(const CacheAlignedAllocator &) const
    {
      return false;
    }
  };
  using NodalArray = std::vector<double, CacheAlignedAllocator<double>>;

  struct NodalLayout
  {
    static constexpr int column_offset = 6;
    explicit NodalLayout(const KirchhoffGridOperator &grid)
      : nodes_x(grid.nodes_x())
      , stride((grid.nodes_x() + column_offset + 2 + 7) / 8 * 8)
      , padded_size(stride * (grid.nodes_y() + 4))
    {}
    int nodes_x, stride, padded_size;

    // Padded index of node (i, j), and of the grid's node number.
    int
    at(const int i, const int j) const
    {
      return (j + 2) * stride + i + column_offset;
    }
    int
    at(const int node) const
    {
      return at(node % nodes_x, node / nodes_x);
    }
    // The grid's node number of a padded index.
    int
    node(const int padded) const
    {
      const int p = padded - column_offset - 2 * stride;
      return (p / stride) * nodes_x + p % stride;
    }
  };
} // namespace graindamp
