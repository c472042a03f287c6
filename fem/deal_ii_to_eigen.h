// A deal.II sparse matrix as an Eigen one (both triangles, compressed): the time
// integrator, the eigen-solver and the point evaluations need nothing else of deal.II.
#pragma once

#include <deal.II/lac/sparse_matrix.h>

#include <Eigen/Sparse>

#include <vector>

namespace graindamp
{
  inline Eigen::SparseMatrix<double>
  to_eigen(const dealii::SparseMatrix<double> &m)
  {
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(m.n_nonzero_elements());
    for (unsigned int row = 0; row < m.m(); ++row)
      for (auto it = m.begin(row); it != m.end(row); ++it)
        entries.emplace_back(row, it->column(), it->value());
    Eigen::SparseMatrix<double> result(m.m(), m.n());
    result.setFromTriplets(entries.begin(), entries.end());
    result.makeCompressed();
    return result;
  }
} // namespace graindamp
