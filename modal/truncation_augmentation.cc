#include "modal/truncation_augmentation.h"

#include <Eigen/CholmodSupport>

#include <cmath>
#include <stdexcept>

namespace graindamp
{
  AugmentationVectors
  truncation_augmentation(const Eigen::SparseMatrix<double> &mass,
                          const Eigen::SparseMatrix<double> &stiffness,
                          const Eigen::MatrixXd             &modes,
                          const Eigen::VectorXd             &omega2,
                          const Eigen::MatrixXd             &loads,
                          const double                       shift_1_s2,
                          const Eigen::MatrixXd             &extra)
  {
    const Eigen::SparseMatrix<double> shifted = stiffness - shift_1_s2 * mass;
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> factor(shifted);
    if (factor.info() != Eigen::Success)
      throw std::runtime_error("truncation_augmentation: K - sigma M is not positive definite");
    // The residual static responses, outside the kept modes.
    const Eigen::VectorXd gap = (omega2.array() - shift_1_s2).inverse().matrix();
    Eigen::MatrixXd       u(loads.rows(), loads.cols() + extra.cols());
    if (loads.cols() > 0)
      u.leftCols(loads.cols()) = factor.solve(loads);
    u.rightCols(extra.cols())  = extra;
    const Eigen::VectorXd norm = (u.transpose() * (mass * u)).diagonal().cwiseSqrt();
    u.leftCols(loads.cols()) -= modes * (gap.asDiagonal() * (modes.transpose() * loads));
    // u is M-orthogonal to the modes only as far as they are exact eigenvectors, and it is
    // the small difference of two large parts: orthogonalise it explicitly, twice.
    for (int pass = 0; pass < 2; ++pass)
      u -= modes * (modes.transpose() * (mass * u));
    // Vectors the modes already span go; the others are scaled to unit M-norm.
    Eigen::MatrixXd outside(u.rows(), 0);
    int             spanned = 0;
    for (Eigen::Index j = 0; j < u.cols(); ++j)
      {
        const double left = std::sqrt(u.col(j).dot(mass * u.col(j)));
        if (!(left > 1e-8 * norm[j]))
          {
            ++spanned;
            continue;
          }
        outside.conservativeResize(Eigen::NoChange, outside.cols() + 1);
        outside.rightCols(1) = u.col(j) / left;
      }
    u = outside;
    if (u.cols() == 0)
      return {u, Eigen::VectorXd(), spanned};
    // M-orthonormal basis of their span, without the nearly dependent directions.
    const Eigen::MatrixXd                          gram = u.transpose() * (mass * u);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> g(gram);
    const double                                   floor = 1e-12 * g.eigenvalues().maxCoeff();
    int                                            first = 0;
    while (first < gram.rows() && g.eigenvalues()[first] <= floor)
      ++first;
    const int             kept = static_cast<int>(gram.rows()) - first;
    const Eigen::MatrixXd basis =
      u * g.eigenvectors().rightCols(kept) *
      g.eigenvalues().tail(kept).cwiseSqrt().cwiseInverse().asDiagonal();
    // K diagonalised on that span.
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> k(basis.transpose() * (stiffness * basis));
    return {basis * k.eigenvectors(), k.eigenvalues(), first + spanned};
  }
} // namespace graindamp
