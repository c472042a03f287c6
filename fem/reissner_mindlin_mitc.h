// The Reissner–Mindlin plate on a uniform mesh of the rectangle, free edges and vertical
// springs at the corners, discretised by FE_Q(p)^3 with the shear strain of the MITC family.
//
// Unknowns: the transverse displacement w and the rotations theta = (theta_x, theta_y) of
// the normal (theta = grad w in the thin limit). With the curvatures
//     k_xx = d theta_x/dx, k_yy = d theta_y/dy, k_xy = d theta_x/dy + d theta_y/dx
// and the transverse shear strain gamma = grad w - theta, the strain and kinetic energies
//     U = 1/2 int D [k_xx^2 + k_yy^2 + 2 nu k_xx k_yy + (1 - nu)/2 k_xy^2]
//       + 1/2 int kappa G h |gamma|^2 + 1/2 k sum_corners w(x_c)^2,
//     T = 1/2 int rho h (dw/dt)^2 + 1/2 int rho h^3/12 |d theta/dt|^2,
// D = E h^3 / (12 (1 - nu^2)), G = E / (2 (1 + nu)), kappa = 5/6 (the shear correction
// factor) and rotary inertia rho h^3 / 12. A free edge carries no natural condition beyond
// the energy's: the moments and the shear force vanish there in the weak sense, and the
// plate resolves the edge's boundary layer (of width ~h), which Kirchhoff's plate folds into
// its effective shear force.
//
// Locking. As h/L -> 0 the shear term, of order (L/h)^2 against the bending, forces
// grad w = theta; with w, theta_x and theta_y in the same FE_Q(p) that constraint leaves
// too few functions, and the plate stiffens (shear locking). MITC elements (Bathe &
// Dvorkin's MITC4 for p = 1; Brezzi, Fortin & Stenberg, M3AS 1 (1991) 125; Stenberg & Suri,
// Numer. Math. 76 (1997) 441) put Pi theta in place of theta in the shear term, Pi the
// interpolation onto the rotated Raviart–Thomas space RT_[p-1]. On an axis-parallel
// rectangle and for theta in Q_p, Pi acts on each component alone:
//     (Pi theta)_x = P_x theta_x,  (Pi theta)_y = P_y theta_y,
// P_x the L2 projection, on each line of the cell along x, onto polynomials of degree p - 1
// in x (the RT edge moments; in y the data are already of degree p, which RT_[p-1] keeps),
// which is the interpolation at the p Gauss points in x: a polynomial of degree p differs
// from its projection by a multiple of the Legendre polynomial of degree p, which vanishes
// there. d w/dx is of degree p - 1 in x already, so Pi grad w = grad w: the discrete
// constraint grad w = Pi theta is met by every w of the mesh with theta its gradient, and
// the thin limit converges to the Kirchhoff plate instead of locking
// (tests/test_reissner_mindlin.cc shows both at h/L = 0.02 and 0.002).
//
// The DEM sees the plate through w alone: its surface is the mid-surface's w, its slope
// grad w (not theta), and a contact's load is a transverse point force on w's dofs. The
// matrices are assembled with deal.II (FESystem, FEValues at the cell's Gauss points and at
// the tying points, MeshWorker::mesh_loop) and handed on as Eigen matrices.
#pragma once

#include "fem/plate_discretisation.h"

#include <string>
#include <utility>
#include <vector>

namespace graindamp
{
  class ReissnerMindlinMitc : public PlateDiscretisation
  {
  public:
    // The shear correction factor kappa.
    static constexpr double shear_correction = 5.0 / 6.0;

    ReissnerMindlinMitc(const PlateDescription &plate, const C0ipResolution &resolution);

    std::string
    description() const override; // "Reissner-Mindlin MITC FE_Q(3)^3, 12 x 12 cells"
    // Each field as w and the two rotations, each cell subdivided `degree` times.
    void
    output_results(
      const std::string                                                  &file,
      const std::vector<std::pair<std::string, const Eigen::VectorXd *>> &fields) const override;

  private:
    struct DealIiObjects; // the triangulation, the element, the dof handler, the pattern
    void
    make_mesh(DealIiObjects &objects) const;
    void
    assemble_system(DealIiObjects &objects);
    void
    tabulate_cells(DealIiObjects &objects);
  };
} // namespace graindamp
