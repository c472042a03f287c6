#include "modal/modal_accuracy.h"

#include <algorithm>
#include <cmath>

namespace graindamp::accuracy
{
  double
  modal_truncation_error(const double cutoff_factor)
  {
    return modal_constant / (cutoff_factor * cutoff_factor);
  }

  double
  modal_cutoff_factor(const double error)
  {
    return std::max(modal_fewest_cutoff, std::sqrt(modal_constant / error));
  }
} // namespace graindamp::accuracy
