// What the `fem` backend needs of a plate theory's finite-element discretisation, on a
// uniform mesh of the rectangle with free edges and vertical springs at the corners: the
// matrices (consistent mass M, the elastic stiffness K_b, K = K_b + the springs), the
// transverse displacement's dofs cell by cell (the DEM reads and loads the plate through w
// alone), and the plate's unit vertical translation. Two theories fill it:
//   kirchhoff  KirchhoffLoveC0ip: w alone, C0 interior penalty (kirchhoff_love_c0ip.h);
//   mindlin    ReissnerMindlinMitc: w and two rotations, the shear strain reduced onto a
//              rotated Raviart-Thomas space (reissner_mindlin_mitc.h).
#pragma once

#include "src/plate/plate_description.h"

#include <Eigen/Sparse>

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace graindamp
{
  enum class PlateTheory
  {
    kirchhoff,
    mindlin
  };

  // "kirchhoff" or "mindlin".
  PlateTheory
  theory_from_name(const std::string &name);

  struct C0ipResolution
  {
    int         degree  = 3; // of FE_Q
    int         cells_x = 12, cells_y = 12;
    double      penalty_factor = 1; // c in gamma = c p (p + 1) (kirchhoff's C0IP only)
    PlateTheory theory         = PlateTheory::kirchhoff;
    // mindlin's shear strain of the rotations reduced as MITC reduces it; false puts theta
    // itself in the shear term, which locks (for the locking study only).
    bool mitc_shear = true;
  };

  class PlateDiscretisation
  {
  public:
    using SparseMatrix = Eigen::SparseMatrix<double>; // column-major, both triangles stored

    PlateDiscretisation(const PlateDescription &plate, const C0ipResolution &resolution)
      : plate_(plate)
      , resolution_(resolution)
    {}
    virtual ~PlateDiscretisation() = default;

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
    // The w dofs of a cell: (p + 1)^2.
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
    // Consistent mass (kg), the elastic stiffness K_b and K = K_b + springs (N/m).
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
    // The w dofs at the four corner vertices (the corner displacements).
    const std::array<int, 4> &
    corner_dofs() const
    {
      return corner_dofs_;
    }
    // The unit vertical translation: w = 1 everywhere, no rotation (1 on the w dofs).
    const Eigen::VectorXd &
    heave() const
    {
      return heave_;
    }
    // M times the heave: each dof's share of the plate's mass (its sum is the plate's
    // mass), so that the plate's vertical momentum is m1 . v.
    const Eigen::VectorXd &
    mass_of_unit_motion() const
    {
      return mass_of_unit_motion_;
    }
    // The w dofs of cell (i, j) (0 <= i < cells_x, 0 <= j < cells_y) in lexicographic order
    // of the tensor-product basis: dof a + (p + 1) b belongs to node (a, b) of the cell.
    const int *
    cell_dofs(const int i, const int j) const
    {
      return cell_dofs_.data() + (j * resolution_.cells_x + i) * dofs_per_cell();
    }
    // The 1D support points of w's basis on [0, 1], ascending (the same in x and y).
    const std::vector<double> &
    support_points_1d() const
    {
      return support_points_1d_;
    }
    // Assembly time (s).
    double
    assembly_time_s() const
    {
      return assembly_time_s_;
    }
    // "C0IP FE_Q(3), 12 x 12 cells, penalty factor 1" and the like.
    virtual std::string
    description() const = 0;
    // Fields of one value per dof (named, with their units) as a VTU file for ParaView, by
    // deal.II's DataOut on the mesh rebuilt as at construction (the same dofs).
    virtual void
    output_results(
      const std::string                                                  &file,
      const std::vector<std::pair<std::string, const Eigen::VectorXd *>> &fields) const = 0;

  protected:
    // K = K_b + k at the corner dofs, and M times the heave; after the rest is filled.
    void
    finish_with_springs();

    PlateDescription    plate_;
    C0ipResolution      resolution_;
    int                 n_dofs_ = 0;
    SparseMatrix        mass_, bending_, stiffness_;
    std::array<int, 4>  corner_dofs_{};
    Eigen::VectorXd     heave_, mass_of_unit_motion_;
    std::vector<int>    cell_dofs_;
    std::vector<double> support_points_1d_;
    double              assembly_time_s_ = 0;
  };

  // The discretisation of resolution.theory.
  std::shared_ptr<const PlateDiscretisation>
  make_plate_discretisation(const PlateDescription &plate, const C0ipResolution &resolution);
} // namespace graindamp
