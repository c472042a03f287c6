#include "fdtd/fdtd_modes.h"

#include <Eigen/SparseCholesky>

#include <random>
#include <stdexcept>

namespace graindamp
{
  PlateModes
  lowest_modes(const KirchhoffGridOperator &grid,
               const int                    count,
               const double                 shift,
               const double                 tolerance)
  {
    using ColumnMatrix      = Eigen::SparseMatrix<double>;
    const int       n       = grid.size();
    const int       block   = std::min(n, count + std::max(8, count / 2));
    ColumnMatrix    K       = grid.stiffness();
    Eigen::VectorXd m       = Eigen::Map<const Eigen::VectorXd>(grid.mass().data(), n);
    ColumnMatrix    shifted = K;
    for (int p = 0; p < n; ++p)
      shifted.coeffRef(p, p) += shift * m[p];
    Eigen::SimplicialLDLT<ColumnMatrix> factor(shifted);
    if (factor.info() != Eigen::Success)
      throw std::runtime_error("lowest_modes: K + shift M could not be factorised");

    std::mt19937                     random(2024);
    std::normal_distribution<double> normal;
    Eigen::MatrixXd                  X(n, block);
    for (int c = 0; c < block; ++c)
      for (int p = 0; p < n; ++p)
        X(p, c) = normal(random);

    PlateModes      result;
    Eigen::VectorXd previous = Eigen::VectorXd::Constant(count, -1);
    for (int iteration = 1; iteration <= 2000; ++iteration)
      {
        const Eigen::MatrixXd Y  = factor.solve(m.asDiagonal() * X);
        const Eigen::MatrixXd Kr = Y.transpose() * (K * Y);
        const Eigen::MatrixXd Mr = Y.transpose() * (m.asDiagonal() * Y);
        Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ritz(Kr, Mr);
        X                           = Y * ritz.eigenvectors();
        const Eigen::VectorXd theta = ritz.eigenvalues().head(count);
        // Converged when the wanted Ritz values stop moving (relative to the spread).
        const double scale = std::max(std::abs(theta[count - 1]), 1e-300);
        if ((theta - previous).cwiseAbs().maxCoeff() <= tolerance * scale)
          {
            result.iterations = iteration;
            break;
          }
        previous = theta;
        if (iteration == 2000)
          throw std::runtime_error("lowest_modes: no convergence");
      }
    const Eigen::MatrixXd Kr = X.transpose() * (K * X);
    const Eigen::MatrixXd Mr = X.transpose() * (m.asDiagonal() * X);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ritz(Kr, Mr);
    for (int c = 0; c < count; ++c)
      result.eigenvalues_1_s2.push_back(ritz.eigenvalues()[c]);
    result.shapes = X * ritz.eigenvectors().leftCols(count);
    return result;
  }
} // namespace graindamp
