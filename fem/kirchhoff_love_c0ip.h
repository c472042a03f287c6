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

#include "fem/plate_discretisation.h"

#include <string>
#include <utility>
#include <vector>

namespace graindamp
{
  class KirchhoffLoveC0ip : public PlateDiscretisation
  {
  public:
    KirchhoffLoveC0ip(const PlateDescription &plate, const C0ipResolution &resolution);

    std::string
    description() const override; // "C0IP FE_Q(3), 12 x 12 cells, penalty factor 1"
    // Each cell subdivided `degree` times, so that the picture follows the polynomials.
    void
    output_results(
      const std::string                                                  &file,
      const std::vector<std::pair<std::string, const Eigen::VectorXd *>> &fields) const override;

  private:
    struct DealIiObjects; // the triangulation, the element, the dof handler, the pattern
    void
    setup_system(DealIiObjects &objects);
    void
    make_mesh(DealIiObjects &objects) const;
    void
    assemble_system(DealIiObjects &objects);
    void
    tabulate_cells(DealIiObjects &objects);
  };
} // namespace graindamp
