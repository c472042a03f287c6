// The `fdtd` backend's time stepping on its own: the centred differences of Eq. (1) on the
// grid of KirchhoffGridOperator (k = dt, w^n at t_n),
//     M (w^{n+1} - 2 w^n + w^{n-1}) / k^2 + C (w^{n+1} - w^{n-1}) / (2k)
//       + K_b w^n + xi K_b (w^n - w^{n-1}) / k + K_s (w^{n+1} + 2 w^n + w^{n-1}) / 4 = f^n,
// M, C and K_s diagonal (fdtd/fdtd_plate.h derives its energy and its stable step). Per node
// it reads
//     w^{n+1} = a w^n + b w^{n-1} + g (f - K_b u),   K_b u = (1 + r) K_b w^n - r K_b w^{n-1},
//     g = 1 / (m/k^2 + c/(2k) + s/4),   a = (2m/k^2 - s/2) g,   b = -(m/k^2 - c/(2k) + s/4) g,
// r = xi / k, m the node's mass, c its dashpot (mu m, and the corner dashpots), s its spring.
//
// FdtdScheme holds the three padded levels (fdtd/fdtd_nodal_layout.h), K_b w^n and
// K_b w^{n-1}, the per-node a, b, g and c, and the rows of K_b at the edges; its kernels
// compute w^{n+1} with the losses of the step, and it sums what the accounts of the plate
// need (the dashpots' and the springs' impulses).
#pragma once

#include "fdtd/fdtd_nodal_layout.h"
#include "fdtd/kirchhoff_grid_operator.h"

#include "src/plate/plate_description.h"

#include <Eigen/Dense>

#include <iosfwd>
#include <vector>

namespace graindamp
{
  // The rows of K_b along the edges, one stencil of 13 coefficients each, in the order of
  // the offsets (di, dj): the rows along the edges x = const ([column][offset], the same on
  // every row 2 <= j <= Ny-2), along the edges y = const ([row][offset], the same on every
  // column 2 <= i <= Nx-2) and at the 16 nodes near the corners ([row][column][offset]). The
  // stencils of the column pairs (0, 1) and (Nx-1, Nx) are interleaved, coefficient k of the
  // pair's member m at 2 k + m.
  struct EdgeStencils
  {
    explicit EdgeStencils(const KirchhoffGridOperator &grid);
    static constexpr int terms     = 13;
    static constexpr int di[terms] = {0, -1, 1, 0, 0, -1, 1, -1, 1, -2, 2, 0, 0};
    static constexpr int dj[terms] = {0, 0, 0, -1, 1, -1, -1, 1, 1, 0, 0, -2, 2};
    std::vector<int>     rows;    // j of the four edge rows
    std::vector<int>     columns; // i of the four edge columns
    std::vector<double>  column_stencils, row_stencils, corner_stencils;
  };

  class FdtdScheme
  {
  public:
    // The interior's row pairs run in blocks of about interior_block_nodes nodes, in
    // parallel from interior_parallel_nodes on (below it a second thread does not pay).
    static constexpr std::size_t interior_block_nodes = 2048, interior_parallel_nodes = 16384;
    // The grid must outlive the scheme. Levels at zero, no coefficients yet.
    explicit FdtdScheme(const KirchhoffGridOperator &grid);
    FdtdScheme(const FdtdScheme &) = delete; // previous_, current_, ... point into itself

    const NodalLayout &
    layout() const
    {
      return layout_;
    }
    // All levels and K_b products at zero, r = xi / k.
    void
    start_at_rest(double xi_ratio);
    // a, b, g and c for the step k, the plate's dashpots and springs and the extra mass
    // damping (1/s) on top of the plate's.
    void
    set_coefficients(const PlateDescription &plate, double k, double extra_mass_damping_1_s);
    bool
    has_coefficients() const
    {
      return !damping_.empty();
    }
    // w^n and w^{n-1} (unpadded), with w^{n-2} by linear extrapolation and K_b w^{n-1}.
    void
    set_levels(const std::vector<double> &now, const std::vector<double> &before);

    // w^{n+1} into the spare level from w^n, w^{n-1} and the padded nodal loads `force` at
    // the nodes `loaded` (cleared in `force` as they are applied), and the losses of the
    // step (J),
    //     c d^2 / (4k) + xi / (2k) (K_b w^n - K_b w^{n-1}) d,   d = w^{n+1} - w^{n-1},
    // from the scheme's energy identity, computed from c and xi, not from a, b, g.
    double
    update(double *force, const std::vector<int> &loaded);
    // Once the step is accounted: w^{n+1} becomes w^n, and K_b w^n becomes K_b w^{n-1}.
    void
    rotate();

    // The levels: before rotate(), next() = w^{n+1}, current() = w^n, previous() = w^{n-1};
    // between steps, spare() = w^{n-1} of the step before.
    const NodalArray &
    next() const
    {
      return *spare_;
    }
    const NodalArray &
    spare() const
    {
      return *spare_;
    }
    const NodalArray &
    current() const
    {
      return *current_;
    }
    const NodalArray &
    previous() const
    {
      return *previous_;
    }
    NodalArray &
    current()
    {
      return *current_;
    }
    // A padded nodal array as the grid's unpadded vector.
    Eigen::VectorXd
    unpadded(const NodalArray &field) const;

    // sum c (w^n + w^{n-1}) / 2 over the nodes, between steps.
    double
    drag_half_sum() const;
    // Subtracts, corner by corner, the springs' impulse over the step before rotate(),
    // s (w^{n+1} + 2 w^n + w^{n-1}) / 4 k, from `impulse`.
    void
    subtract_spring_impulse(double stiffness_N_m, double k, double &impulse) const;

    // The levels and K_b products by their role, not by the buffer that holds them.
    void
    save(std::ostream &out) const;
    void
    load(std::istream &in);

  private:
    // The kernels: the rows 2 <= j <= Ny-2 (the standard stencil, vectorised, two rows at a
    // time, then the two nodes next to each edge x = const with their own stencil), and the
    // two rows along each edge y = const (one stencil per row, vectorised, and the nodes
    // near the corners with their own).
    // Each kernel adds the losses of its nodes over the step (J) to `loss`:
    //   sum c d^2 loss_rate_ + xi_loss_ sum (K w^n - K w^{n-1}) d,  d = w^{n+1} - w^{n-1};
    // the kernels with one c for all their nodes keep the two sums apart.
    template <bool with_xi>
    void
    update_interior(double *next, double &loss);
    // The rows j and j+1 (j alone if j = last) and their edge-column nodes: the losses of
    // the rows, then of each node pair, into losses[0 .. 1 + 2 rows).
    template <bool with_xi>
    void
    update_row_pair(int j, int last, double *next, double *losses);
    template <bool with_xi, int rows>
    void
    update_row_block(int j, double *next, double &loss);
    template <bool with_xi>
    void
    update_edge_rows(double *next, double &loss);
    // The nodes q and q+1 with their own rows of K (interleaved in c).
    template <bool with_xi>
    void
    update_node_pair(int q, const double *c, double *next, double &loss);
    // g f at each loaded node, with the change this makes to the node's loss.
    void
    apply_loads(double *force, const std::vector<int> &loaded, double &loss);
    void
    compute_previous_kw();
    int
    at(const int i, const int j) const
    {
      return layout_.at(i, j);
    }

    const KirchhoffGridOperator &grid_;
    const NodalLayout            layout_;
    const EdgeStencils           edges_;
    // Three time levels, rotated each step: previous_ = w^{n-1}, current_ = w^n, and
    // spare_ = w^{n-2} before a step (w^{n+1} after it).
    NodalArray  level_a_, level_b_, level_c_;
    NodalArray *previous_, *current_, *spare_;
    // K_b w^n of this step and K_b w^{n-1} of the last, for
    // K_b u = (1 + r) K_b w^n - r K_b w^{n-1}.
    NodalArray  kw_a_, kw_b_;
    NodalArray *kw_previous_, *kw_current_;
    double      xi_ratio_ = 0; // r = xi / k
    // Per node: a = coefficient_now_ (the corner springs are in it), b = coefficient_before_,
    // g = coefficient_force_; c = damping_, the node's dashpot (N s/m). The interior's a, b,
    // g are the same everywhere.
    NodalArray coefficient_now_, coefficient_before_, coefficient_force_, damping_;
    double     interior_now_ = 0, interior_before_ = 0, interior_force_ = 0;
    // The losses of a step: c d^2 loss_rate_ + xi_loss_ (K w^n - K w^{n-1}) d at each node.
    double loss_rate_ = 0, interior_loss_ = 0, xi_loss_ = 0;
    // Each interior row pair's losses, 1 + 2 rows terms of at most 5.
    static constexpr std::size_t pair_loss_terms = 5;
    std::vector<double>          pair_losses_;
  };
} // namespace graindamp
