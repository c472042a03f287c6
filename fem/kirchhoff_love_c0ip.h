// The Kirchhoff–Love plate discretised by the C0 interior penalty method (C0IP) on a
// uniform mesh of the rectangle, with free edges and vertical springs at the corners.
//
// The plate's bending energy with Poisson's ratio nu, for the transverse displacement w,
//     a(w, v) = int_Omega M(w) : grad^2 v,    M(w) = D [(1 - nu) grad^2 w + nu (Laplace w) I],
// D = E h^3 / (12 (1 - nu^2)). (The nu-free form D int Laplace w Laplace v gives the same
// interior equation D Laplace^2 w = q but other natural edge conditions: on a free plate at
// nu = 0.3 it would put the first mode at lambda = 15.8 instead of Leissa's 13.47.)
//
// Continuous Lagrange elements FE_Q(p), p >= 2, are in H^1 but not in H^2: the normal slope
// jumps across cell faces. C0IP (Engel et al., CMAME 191 (2002) 3669; Brenner & Sung,
// J. Sci. Comput. 22 (2005) 83) sums the energy cell by cell and adds, on each interior face
// e, the terms that integrating by parts cell by cell leaves behind, symmetrised, and a
// penalty on the jump of the normal slope:
//     a_h(w, v) = sum_K int_K M(w) : grad^2 v
//               - sum_e int_e ( {M_nn(w)} [d_n v] + {M_nn(v)} [d_n w] )
//               + sum_e (gamma / h_e) D int_e [d_n w] [d_n v]
//               + k sum_corners w(x_c) v(x_c),
// with M_nn(w) = n . M(w) n the normal bending moment, {.} the average and [.] the jump
// across e. The first face term makes the form consistent (the exact solution satisfies
// it), the second keeps it symmetric, the third makes it coercive when gamma is large
// enough: gamma = c p (p + 1) with h_e the larger extent of the two cells normal to e, as
// in deal.II's step-47 (whose Delta^2 form only treats clamped and simply supported edges).
// On a free edge the plate carries no bending moment, no Kirchhoff shear force and, at a
// free corner, no twisting-moment jump: all three are natural conditions of the energy, so
// free edges carry no boundary term at all. The corner springs act at the corner vertices,
// whose nodal values are the displacements there.
//
// The kinetic energy gives the consistent mass matrix M_ij = rho h int phi_i phi_j.
// K_b is the bending part of the stiffness (the form without the springs), on which the
// paper's stiffness-proportional loss xi acts; K = K_b + the corner springs.
//
// The class assembles these with deal.II's own tools (MeshWorker::mesh_loop over cells and
// interior faces, FEInterfaceValues, a flux sparsity pattern) and hands them on as Eigen
// matrices: the time integrator, the eigen-solver and the point evaluations need nothing
// else of deal.II. A point's cell is found by index arithmetic on the uniform mesh.
#pragma once

#include "src/plate/plate_description.h"

#include <Eigen/Sparse>

#include <array>
#include <string>
#include <vector>

namespace graindamp
{
  struct C0ipResolution
  {
    int    degree  = 3; // of FE_Q
    int    cells_x = 12, cells_y = 12;
    double penalty_factor = 1; // c in gamma = c p (p + 1)
  };

  class KirchhoffLoveC0ip
  {
  public:
    using SparseMatrix = Eigen::SparseMatrix<double>; // column-major, both triangles stored

    KirchhoffLoveC0ip(const PlateDescription &plate, const C0ipResolution &resolution);

    const C0ipResolution &
    resolution() const
    {
      return resolution_;
    }
    const PlateDescription &
    plate() const
    {
      return plate_;
    }
    int
    n_dofs() const
    {
      return n_dofs_;
    }
    int
    dofs_per_cell() const
    {
      return (resolution_.degree + 1) * (resolution_.degree + 1);
    }
    double
    cell_size_x() const
    {
      return plate_.length_x_m / resolution_.cells_x;
    }
    double
    cell_size_y() const
    {
      return plate_.length_y_m / resolution_.cells_y;
    }

    // Consistent mass (kg), the bending stiffness K_b and K = K_b + springs (N/m).
    const SparseMatrix &
    mass() const
    {
      return mass_;
    }
    const SparseMatrix &
    bending_stiffness() const
    {
      return bending_;
    }
    const SparseMatrix &
    stiffness() const
    {
      return stiffness_;
    }
    // The dofs at the four corner vertices (the corner displacements).
    const std::array<int, 4> &
    corner_dofs() const
    {
      return corner_dofs_;
    }
    // M 1: each dof's share of the plate's mass (its sum is the plate's mass), so that the
    // plate's momentum is m1 . v.
    const Eigen::VectorXd &
    mass_of_unit_motion() const
    {
      return mass_of_unit_motion_;
    }

    // The dofs of cell (i, j) (0 <= i < cells_x, 0 <= j < cells_y) in lexicographic order
    // of the tensor-product basis: dof a + (p + 1) b belongs to node (a, b) of the cell.
    const int *
    cell_dofs(const int i, const int j) const
    {
      return cell_dofs_.data() + (j * resolution_.cells_x + i) * dofs_per_cell();
    }
    // The 1D support points of the basis on [0, 1], ascending (the same in x and y).
    const std::vector<double> &
    support_points_1d() const
    {
      return support_points_1d_;
    }
    // The coordinates (m) of every dof's support point.
    const std::vector<std::array<double, 2>> &
    dof_positions() const
    {
      return dof_positions_;
    }
    // Assembly time (s).
    double
    assembly_time_s() const
    {
      return assembly_time_s_;
    }
    std::string
    description() const; // "C0IP FE_Q(3), 12 x 12 cells, penalty 1"

    // Fields of one value per dof (named, with their units) as a VTU file for ParaView, by
    // deal.II's DataOut on the mesh rebuilt as at construction (the same dofs), each cell
    // subdivided `degree` times so that the picture follows the polynomials.
    void
    output_results(
      const std::string                                                  &file,
      const std::vector<std::pair<std::string, const Eigen::VectorXd *>> &fields) const;

  private:
    struct DealIiObjects; // the triangulation, the element, the dof handler, the pattern
    void
    setup_system(DealIiObjects &objects);
    void
    make_mesh(DealIiObjects &objects) const;
    void
    assemble_system(DealIiObjects &objects);
    void
    add_corner_springs(DealIiObjects &objects);
    void
    tabulate_cells(DealIiObjects &objects);

    PlateDescription                   plate_;
    C0ipResolution                     resolution_;
    int                                n_dofs_ = 0;
    SparseMatrix                       mass_, bending_, stiffness_;
    std::array<int, 4>                 corner_dofs_{};
    Eigen::VectorXd                    mass_of_unit_motion_;
    std::vector<int>                   cell_dofs_;
    std::vector<double>                support_points_1d_;
    std::vector<std::array<double, 2>> dof_positions_;
    double                             assembly_time_s_ = 0;
  };
} // namespace graindamp
