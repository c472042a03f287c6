// The Kirchhoff plate on a uniform grid, as the gradient of a discrete energy.
//
// Nodes (i, j), 0 <= i <= Nx, 0 <= j <= Ny, at x = i hx, y = j hy. The discrete strain
// energy is a quadrature of the continuum one,
//     V = D/2 int [ w_xx^2 + w_yy^2 + 2 nu w_xx w_yy + 2 (1 - nu) w_xy^2 ] dA,
// with centred differences:
//   - w_xx at nodes with 0 < i < Nx, w_yy at nodes with 0 < j < Ny, weight hx hy at
//     interior nodes (trapezoidal rule) and hx hy / 2 on the edges;
//   - on an edge y = const only w_xx is defined; the free-edge condition
//     M_yy = D (w_yy + nu w_xx) = 0 fixes w_yy = -nu w_xx there, so the edge density is
//     (1 - nu^2) w_xx^2 (and likewise (1 - nu^2) w_yy^2 on x = const); the corners,
//     where both bending moments vanish, carry none;
//   - w_xy at cell centres from the four corners of the cell, weight hx hy (midpoint rule);
// plus k_s w^2 / 2 for each corner spring. The stiffness K = d^2 V / dw^2 is symmetric by
// construction, and the free-edge and free-corner conditions are its natural conditions:
// nothing is imposed, nothing is lost. Away from the edges (2 <= i <= Nx-2, 2 <= j <= Ny-2)
// each row of K is D hx hy times the standard 13-point biharmonic stencil.
//
// The mass is lumped: M = rho h hx hy, halved on edges and quartered at corners.
#pragma once

#include "src/plate/plate_description.h"

#include <Eigen/Sparse>

#include <vector>

namespace graindamp
{
  class KirchhoffGridOperator
  {
  public:
    using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

    KirchhoffGridOperator(const PlateDescription &plate, int intervals_x, int intervals_y);

    int
    intervals_x() const
    {
      return nx_;
    }
    int
    intervals_y() const
    {
      return ny_;
    }
    int
    nodes_x() const
    {
      return nx_ + 1;
    }
    int
    nodes_y() const
    {
      return ny_ + 1;
    }
    int
    size() const
    {
      return (nx_ + 1) * (ny_ + 1);
    }
    double
    spacing_x() const
    {
      return hx_;
    }
    double
    spacing_y() const
    {
      return hy_;
    }
    int
    index(const int i, const int j) const
    {
      return j * (nx_ + 1) + i;
    }

    // K (N/m per node displacement), including the corner springs.
    const SparseMatrix &
    stiffness() const
    {
      return stiffness_;
    }
    // K_b, the bending stiffness alone (K without the corner springs).
    const SparseMatrix &
    bending_stiffness() const
    {
      return bending_;
    }
    // Diagonal of the lumped mass (kg).
    const std::vector<double> &
    mass() const
    {
      return mass_;
    }
    // Nodes carrying a corner spring.
    std::vector<int>
    corners() const;

    // True for rows that equal the standard interior stencil (checked entry by entry).
    bool
    is_standard_row(int row) const
    {
      return standard_[row];
    }
    // Coefficients of the standard stencil of K: centre, +-x, +-y, diagonals, +-2x, +-2y.
    struct Stencil
    {
      double centre, x1, y1, diagonal, x2, y2;
    };
    const Stencil &
    stencil() const
    {
      return stencil_;
    }

    // Largest eigenvalue of M^{-1} K (1/s^2), by Lanczos on M^{-1/2} K M^{-1/2}, plus its
    // residual bound (an upper estimate); of M^{-1} K_b with bending_stiffness().
    double
    largest_eigenvalue() const
    {
      return largest_eigenvalue(stiffness_);
    }
    double
    largest_eigenvalue(const SparseMatrix &stiffness) const;

  private:
    void
    assemble(const PlateDescription &plate);
    void
    mark_standard_rows();

    int                 nx_, ny_;
    double              hx_, hy_;
    SparseMatrix        stiffness_, bending_;
    std::vector<double> mass_;
    std::vector<bool>   standard_;
    Stencil             stencil_;
  };
} // namespace graindamp
