// A vector resized to n with an eighth more room when it must grow. std::vector's own
// resize doubles the capacity, so that a large array that grows by a few entries (the
// contacts of the next step) would hold twice its size.
#pragma once

#include <cstddef>
#include <vector>

namespace graindamp
{
  // The room for n entries: an eighth more.
  constexpr std::size_t
  capacity_with_room(const std::size_t n)
  {
    return n + n / 8;
  }

  template <class T>
  void
  resize_with_room(std::vector<T> &v, const std::size_t n)
  {
    if (n > v.capacity())
      v.reserve(capacity_with_room(n));
    v.resize(n);
  }
} // namespace graindamp
