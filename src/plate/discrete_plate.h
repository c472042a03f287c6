// A capability of plate backends that discretise the plate with nodal unknowns (`fdtd`,
// `fem`): their matrices and a reader of nodal fields at points. `graindamp modes` and the
// modal backend build the plate's eigenmodes from them, on any such backend.
//
// A backend implements it beside PlateModel; a caller asks with
//   dynamic_cast<const DiscretePlate *>(&plate).
#pragma once

#include "src/plate/located_points.h"
#include "src/plate/plate_model.h"

#include <Eigen/Sparse>

#include <string>
#include <vector>

namespace graindamp
{
  struct DiscreteOperators
  {
    using Matrix = Eigen::SparseMatrix<double, Eigen::RowMajor>; // both triangles stored
    Matrix mass;                                                 // M (kg), consistent or lumped
    Matrix stiffness;         // K = K_b + the corner springs (N/m)
    Matrix bending_stiffness; // K_b
    // The unit vertical translation, w = 1 everywhere (the ones for a plate of w alone; 1 on
    // the w dofs and 0 on the rotations of a Reissner-Mindlin plate).
    Eigen::VectorXd heave;
    // Identifies the discretisation (backend, resolution, element), for a mode set's hash.
    std::string description;
  };

  // A located point's nodal weights: a nodal field u has the value sum_a value[a] u[node[a]]
  // there, and the slopes likewise; a unit point load there is the load vector with
  // value[a] at node[a]. (The fields are nodal: DiscreteOperators::heave is the unit field.)
  struct PointWeights
  {
    std::vector<int>    nodes;
    std::vector<double> value, slope_x, slope_y;
  };

  class DiscretePlate
  {
  public:
    virtual ~DiscretePlate() = default;
    // The weights of point k of `located` (located by this plate, on it).
    virtual void
    point_weights(const LocatedPoints &located, std::size_t k, PointWeights &weights) const = 0;
    // The cell whose shape functions read a point on the plate: inside it a nodal field is
    // smooth; across its faces its slopes may jump (a C0 element, a bilinear stencil).
    virtual SurfaceBox
    cell_around(const SurfacePoint &point) const = 0;
    virtual DiscreteOperators
    discrete_operators() const = 0;
    // The field with nodal values `nodal` at the points `located` (located by this plate):
    // its value and slopes there.
    virtual void
    read_field(const LocatedPoints &located,
               const double        *nodal,
               std::vector<double> &value,
               std::vector<double> &slope_x,
               std::vector<double> &slope_y) const = 0;
  };
} // namespace graindamp
