#include "src/contact_law.h"

#include <algorithm>

namespace graindamp
{
  void ContactBatch::resize(const std::size_t n)
  {
    if (n > nx.size())
      {
        const std::size_t capacity = std::max<std::size_t>({64, n, 2 * nx.size()});
        for (auto *array : {&nx, &ny, &nz, &overlap, &vx, &vy, &vz, &hx, &hy, &hz, &he, &he_before,
                            &fx, &fy, &fz, &f_elastic})
          array->resize(capacity);
      }
    size = n;
  }

  std::size_t ContactBatch::push()
  {
    resize(size + 1);
    return size - 1;
  }
} // namespace graindamp
