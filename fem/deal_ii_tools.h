// What both plate theories' discretisations do with deal.II alike: the uniform mesh of the
// rectangle, nodal fields written for ParaView, and a sparse matrix handed on as an Eigen
// one (the time integrator, the eigen-solver and the point evaluations need nothing else of
// deal.II).
#pragma once

#include "src/plate/plate_description.h"

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>

#include <Eigen/Sparse>

#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace graindamp
{
  // Both triangles, compressed.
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

  // The plate's rectangle in cells_x x cells_y equal cells.
  inline void
  make_plate_mesh(dealii::Triangulation<2> &triangulation,
                  const PlateDescription   &plate,
                  const int                 cells_x,
                  const int                 cells_y)
  {
    dealii::GridGenerator::subdivided_hyper_rectangle(
      triangulation,
      {static_cast<unsigned int>(cells_x), static_cast<unsigned int>(cells_y)},
      dealii::Point<2>(0, 0),
      dealii::Point<2>(plate.length_x_m, plate.length_y_m));
  }

  // Nodal fields on `dofs` as a VTU file, each cell subdivided `degree` times so that the
  // picture follows the polynomials; names(field name) gives its components' names.
  template <class ComponentNames>
  void
  write_nodal_fields(const dealii::DoFHandler<2>                                        &dofs,
                     const std::vector<std::pair<std::string, const Eigen::VectorXd *>> &fields,
                     const ComponentNames                                               &names,
                     const int                                                           degree,
                     const std::string                                                  &file)
  {
    dealii::DataOut<2> data_out;
    data_out.attach_dof_handler(dofs);
    std::vector<dealii::Vector<double>> values;
    values.reserve(fields.size());
    for (const auto &[name, field] : fields)
      {
        values.emplace_back(field->data(), field->data() + field->size());
        data_out.add_data_vector(values.back(), names(name));
      }
    data_out.build_patches(degree);
    std::ofstream out(file);
    data_out.write_vtu(out);
    if (!out)
      throw std::runtime_error("cannot write " + file);
  }
} // namespace graindamp
