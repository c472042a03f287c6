// The checks of a fem mesh that are properties of its cells (their shape, p, the penalty, nu),
// made on the mesh itself or, above largest_checked_dofs, on 8 x 8 cells of its own shape.
#pragma once

#include "fem/lagrange_cell_basis.h"
#include "fem/plate_discretisation.h"

#include "src/plate/plate_description.h"

namespace graindamp
{
  constexpr int largest_checked_dofs = 20000;
  // K is positive semi-definite (zero only on the rigid motions of a free plate): too small
  // a penalty makes it indefinite.
  bool
  stiffness_is_semi_definite(const PlateDiscretisation &discretisation);
  // 8 x 8 cells of the resolution's own size, and the plate they cover.
  C0ipResolution
  reference_resolution(C0ipResolution r);
  PlateDescription
  reference_plate(PlateDescription p, const C0ipResolution &r);
  // The smallest mass a point load sees over a short time, on `patch`.
  double
  smallest_point_mass(const PlateDiscretisation &patch, const LagrangeCellBasis &basis);
} // namespace graindamp
