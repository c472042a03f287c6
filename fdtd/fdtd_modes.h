// The lowest eigenpairs of the FDTD plate operator: K v = lambda M v.
//
// Shift-and-invert subspace iteration: a block of vectors X is repeatedly replaced by
// (K + sigma M)^{-1} M X and Rayleigh-Ritz projected (K + sigma M is positive definite for
// sigma > 0 even on a free plate, whose K is singular). A block, unlike single-vector
// Krylov iterations, finds both members of a degenerate pair, which a square plate has.
// Used by the tests and the validation to compare the operator with published
// frequencies; omega = sqrt(lambda), f = omega / (2 pi).
#pragma once

#include "fdtd/kirchhoff_grid_operator.h"

#include <Eigen/Dense>

#include <vector>

namespace graindamp
{
  struct PlateModes
  {
    std::vector<double> eigenvalues_1_s2; // ascending
    Eigen::MatrixXd     shapes;           // M-orthonormal columns
    int                 iterations = 0;
  };

  // The `count` lowest eigenpairs; `shift` (1/s^2) should lie below the first one sought
  // and be positive.
  PlateModes
  lowest_modes(const KirchhoffGridOperator &grid,
               int                          count,
               double                       shift,
               double                       tolerance = 1e-11);
} // namespace graindamp
