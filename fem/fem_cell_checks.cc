#include "fem/fem_cell_checks.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace graindamp
{
  // The check of the penalty: K must be positive semi-definite (zero only on the rigid
  // motions of a free plate), so that K + sigma M with a small sigma > 0 has a Cholesky
  // factor; too small a penalty makes K indefinite, with large negative eigenvalues.
  // Coercivity is a property of the cells (their shape, p, c, nu), not of their number:
  // a mesh above `largest_checked_dofs` is checked on 8 x 8 cells of its own shape.
  bool
  stiffness_is_semi_definite(const PlateDiscretisation &discretisation)
  {
    const PlateDescription &p     = discretisation.plate();
    const double            sigma = 1e-6 * p.flexural_rigidity_N_m() / p.mass_per_area_kg_m2() /
                         std::pow(p.length_x_m * p.length_y_m, 2);
    const PlateDiscretisation::SparseMatrix shifted =
      discretisation.stiffness() + sigma * discretisation.mass();
    Eigen::CholmodSupernodalLLT<PlateDiscretisation::SparseMatrix, Eigen::Lower> check;
    check.cholmod().print = 0; // the refusal says it
    check.compute(shifted);
    return check.info() == Eigen::Success;
  }

  C0ipResolution
  reference_resolution(C0ipResolution r)
  {
    r.cells_x = r.cells_y = 8;
    return r;
  }

  PlateDescription
  reference_plate(PlateDescription p, const C0ipResolution &r)
  {
    const double hx = p.length_x_m / r.cells_x, hy = p.length_y_m / r.cells_y;
    p.length_x_m = 8 * hx;
    p.length_y_m = 8 * hy;
    return p;
  }

  // The smallest mass a point load sees over a short time, 1 / max_x phi(x)^T M^-1 phi(x)
  // (a load f at x accelerates the plate there by f phi^T M^-1 phi before the stiffness
  // acts). M^-1 decays fast away from a point, so it is found on `patch`, 8 x 8 cells of
  // the plate's own: the smallest over points of a corner, an edge and an interior cell
  // (the corner binds). A point load drives w alone, and M does not couple w to the
  // rotations (a Reissner-Mindlin plate's rho h^3 / 12 block is apart), so the inverse is
  // taken of M's w block: index[d] is dof d's place in it (the heave's dofs).
  double
  smallest_point_mass(const PlateDiscretisation &patch, const LagrangeCellBasis &basis)
  {
    std::vector<int> index(patch.n_dofs(), -1);
    int              w_dofs = 0;
    for (int d = 0; d < patch.n_dofs(); ++d)
      if (patch.heave()[d] != 0)
        index[d] = w_dofs++;
    Eigen::MatrixXd w_block = Eigen::MatrixXd::Zero(w_dofs, w_dofs);
    for (int k = 0; k < patch.mass().outerSize(); ++k)
      for (PlateDiscretisation::SparseMatrix::InnerIterator e(patch.mass(), k); e; ++e)
        if (index[e.row()] >= 0 && index[e.col()] >= 0)
          w_block(index[e.row()], index[e.col()]) = e.value();
    const Eigen::MatrixXd inverse = w_block.llt().solve(Eigen::MatrixXd::Identity(w_dofs, w_dofs));
    const int             n = patch.dofs_per_cell(), middle = patch.resolution().cells_x / 2;
    constexpr int         samples = 8;
    std::vector<double>   phi(3 * n);
    double                largest = 0;
    for (const auto &[i, j] : {std::pair{0, 0}, std::pair{middle, 0}, std::pair{middle, middle}})
      for (int a = 0; a <= samples; ++a)
        for (int b = 0; b <= samples; ++b)
          {
            basis.evaluate(double(a) / samples,
                           double(b) / samples,
                           phi.data(),
                           phi.data() + n,
                           phi.data() + 2 * n);
            const int *dof = patch.cell_dofs(i, j);
            double     q   = 0;
            for (int r = 0; r < n; ++r)
              for (int c = 0; c < n; ++c)
                q += phi[r] * inverse(index[dof[r]], index[dof[c]]) * phi[c];
            largest = std::max(largest, q);
          }
    return 1 / largest;
  }
} // namespace graindamp
