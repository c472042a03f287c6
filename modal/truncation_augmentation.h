// Modal truncation augmentation: extra basis vectors that give a truncated modal basis the
// static compliance of the modes it leaves out, at chosen load points.
//
// With the kept modes Phi (M-orthonormal, K Phi = M Phi Lambda) and a shift sigma < min
// Lambda (so that K - sigma M is positive definite on a free plate), the static response
// of the shifted plate to a load vector b is (K - sigma M)^-1 b; its part outside the kept
// modes,
//     u = (K - sigma M)^-1 b - Phi (Lambda - sigma I)^-1 Phi^T b,
// is the residual flexibility's (shared/REFERENCES.md). It is M- and K-orthogonal to the
// kept modes by construction (Phi^T M (K - sigma M)^-1 = (Lambda - sigma)^-1 Phi^T). The u
// of all load points are M-orthonormalised (nearly dependent ones dropped) and K is
// diagonalised on their span: the result is a few extra pseudo-modes with frequencies,
// M- and K-orthogonal to each other and to the kept modes, that a modal integrator steps
// as it steps a mode. With them, a load at one of the points deflects the plate there as
// the full discretisation does, however few modes are kept.
//
// `extra` shapes join the span as they are (projected off the kept modes the same way): the
// rigid heave w = 1, so that the plate's vertical momentum 1^T M w and the loads' impulse
// stay consistent (a spring-supported plate's lowest modes are only nearly rigid). Each
// vector is scaled to unit M-norm before the orthonormalisation, and one whose part outside
// the modes is below 1e-8 of its norm is already in their span: it is dropped.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>

namespace graindamp
{
  struct AugmentationVectors
  {
    Eigen::MatrixXd shapes;      // n x a, M-orthonormal
    Eigen::VectorXd omega2;      // their omega^2 = psi^T K psi (1/s^2)
    int             dropped = 0; // vectors that the modes or the others already span
  };

  // mass, stiffness: the discretisation's M and K; modes, omega2: the kept modes;
  // loads: n x J, the load vectors of the J points; shift: sigma (1/s^2); extra: n x E.
  AugmentationVectors
  truncation_augmentation(const Eigen::SparseMatrix<double> &mass,
                          const Eigen::SparseMatrix<double> &stiffness,
                          const Eigen::MatrixXd             &modes,
                          const Eigen::VectorXd             &omega2,
                          const Eigen::MatrixXd             &loads,
                          double                             shift_1_s2,
                          const Eigen::MatrixXd             &extra = Eigen::MatrixXd());
} // namespace graindamp
