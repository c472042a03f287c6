// What both plate theories' discretisations do with deal.II alike: the uniform mesh of the
// rectangle, its corner dofs and the 1D support points of w's basis, nodal fields written for
// ParaView, and a sparse matrix handed on as an Eigen one (the time integrator, the eigen-solver
// and the point evaluations need nothing else of deal.II).
#pragma once

#include "src/plate/plate_description.h"

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe.h>
#include <deal.II/fe/fe_tools.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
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

  // The first dof of each corner vertex of the plate (0, 0), (L_x, 0), (0, L_y), (L_x, L_y):
  // the displacement there, w's for an element whose first component is w.
  inline std::array<int, 4>
  corner_vertex_dofs(const dealii::DoFHandler<2> &dofs, const PlateDescription &plate)
  {
    const double           tolerance  = 1e-9 * std::max(plate.length_x_m, plate.length_y_m);
    const dealii::Point<2> corners[4] = {dealii::Point<2>(0, 0),
                                         dealii::Point<2>(plate.length_x_m, 0),
                                         dealii::Point<2>(0, plate.length_y_m),
                                         dealii::Point<2>(plate.length_x_m, plate.length_y_m)};
    std::array<int, 4>     found{};
    for (const auto &cell : dofs.active_cell_iterators())
      for (const unsigned int v : cell->vertex_indices())
        for (int c = 0; c < 4; ++c)
          if (cell->vertex(v).distance(corners[c]) < tolerance)
            found[c] = static_cast<int>(cell->vertex_dof_index(v, 0));
    return found;
  }

  // The 1D support points on [0, 1], ascending, of an FE_Q(degree) element `fe_q`.
  inline std::vector<double>
  lagrange_support_points_1d(const dealii::FiniteElement<2> &fe_q, const int degree)
  {
    const std::vector<unsigned int> hierarchic =
      dealii::FETools::lexicographic_to_hierarchic_numbering<2>(degree);
    std::vector<double> points;
    for (int a = 0; a <= degree; ++a)
      points.push_back(fe_q.get_unit_support_points()[hierarchic[a]][0]);
    return points;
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
