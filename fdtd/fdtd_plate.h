// The `fdtd` backend: the paper's finite-difference time-domain Kirchhoff plate, Eq. (1),
//     D del^4 w + xi D d/dt del^4 w + rho h mu dw/dt + rho h d^2w/dt^2 = q,
// with free edges and corners (or corner springs with dashpots), on a uniform grid.
//
// Time stepping (k = dt, w^n at t_n), explicit, two-step:
//     M (w^{n+1} - 2 w^n + w^{n-1}) / k^2 + C (w^{n+1} - w^{n-1}) / (2k)
//       + K (w^n + xi (w^n - w^{n-1}) / k) = f^n,
// K and M from KirchhoffGridOperator, C = mu M + the corner dashpots (both diagonal, so
// the update stays explicit). The scheme conserves, in the undamped case exactly, the
// discrete energy
//     H^{n+1/2} = 1/2 |(w^{n+1} - w^n)/k|_M^2 + 1/2 <K w^{n+1}, w^n>,
// which is positive, and the scheme stable, iff  lambda_max (k^2 + 2 xi k) < 4 with
// lambda_max the largest eigenvalue of M^{-1} K (springs included); C, centred, only
// dissipates. So the stable step is k_max = sqrt(xi^2 + 4/lambda_max) - xi.
// Summing the scheme times (w^{n+1} - w^{n-1})/2 gives the identity
//     H^{n+1/2} - H^{n-1/2} = <f^n, (w^{n+1} - w^{n-1})/2> - k |dw/dt|_C^2
//                             - xi k <K (w^n - w^{n-1})/k, (w^{n+1} - w^{n-1})/(2k)>,
// exact to round-off. The plate's dissipation is summed from the two loss terms, node by
// node and step by step, so that the energy balance (loads' work = change of H + losses)
// checks the update itself.
//
// Point loads are spread over the four surrounding nodes with bilinear weights (total
// force and moment kept); height, velocity, slope and acceleration at a point are read
// with the same weights (the slope is the gradient of that bilinear interpolant).
#pragma once

#include "fdtd/kirchhoff_grid_operator.h"
#include "src/plate_model.h"

#include <Eigen/Dense>

#include <cstddef>
#include <limits>
#include <new>
#include <vector>

namespace graindamp
{
  // Allocates on 64-byte (cache-line) boundaries, so that the grid rows of a nodal array
  // start on one and the vector loads and stores of the kernels split no lines.
  template <class T>
  struct CacheAlignedAllocator
  {
    using value_type                      = T;
    static constexpr std::align_val_t line{64};
    CacheAlignedAllocator()               = default;
    template <class U>
    CacheAlignedAllocator(const CacheAlignedAllocator<U> &)
    {}
    T   *allocate(const std::size_t n) { return static_cast<T *>(::operator new(n * sizeof(T), line)); }
    void deallocate(T *p, std::size_t) { ::operator delete(p, line); }
    bool operator==(const CacheAlignedAllocator &) const { return true; }
    bool operator!=(const CacheAlignedAllocator &) const { return false; }
  };
  using NodalArray = std::vector<double, CacheAlignedAllocator<double>>;

  class FdtdPlate : public PlateModel
  {
  public:
    FdtdPlate(const ParameterSection &own, const PlateDescription &plate);
    // Directly from a grid resolution (tests, benchmarks).
    FdtdPlate(const PlateDescription &plate, double grid_spacing_m);
    static void declare_parameters(const ParameterSection &own);
    // Backend/FDTD/Grid spacing, refused (input error) if the grid would not fit in memory.
    static double feasible_spacing(const ParameterSection &own, const PlateDescription &plate);

    std::string name() const override { return "fdtd"; }
    double      stable_time_step() const override { return stable_step_; }
    void        initialize(double time_step_s, double start_time_s) override;
    double      time() const override { return start_time_ + steps_ * dt_; }
    void        surface(const std::vector<SurfacePoint> &points,
                        std::vector<SurfaceState>       &states) const override;
    void        advance(const std::vector<PointLoad> &loads) override;
    std::pair<double, double> surface_height_range(const SurfaceBox &box) const override;
    void        response(const std::vector<SurfacePoint> &points,
                         std::vector<ResponseSample>     &samples) const override;
    PlateEnergies energies() const override;
    void          reset_energy_accounts() override;
    void          set_settling_damping(double mass_damping_1_s) override;
    bool          state_is_sane() const override;
    void          describe(JsonWriter &json) const override;

    const KirchhoffGridOperator &grid() const { return grid_; }
    // Nodal displacements at the current level t_n (and the one before), for tests.
    std::vector<double> displacement() const;
    // Replaces the state (and restarts the energy accounts from it).
    void set_displacement(const std::vector<double> &now, const std::vector<double> &before);
    // The work of the loads since the energy accounts were last reset (J).
    double load_work() const { return load_work_; }
    // Total vertical momentum sum m (w^{n+1} - w^n) / k after the last step (kg m/s).
    double vertical_momentum() const;
    // The largest eigenvalue of M^{-1} K behind the stable step (1/s^2).
    double largest_eigenvalue() const { return lambda_max_; }

  private:
    // Bilinear interpolation: the four nodes around (x, y) (padded indices) and weights.
    struct Stencil4
    {
      int    node[4];
      double weight[4];
      double dx[4], dy[4]; // weights of the x- and y-derivative of the interpolant
    };
    bool stencil_at(double x, double y, Stencil4 &s) const;
    void build_edge_stencils();
    void update_coefficients();
    // The kernels: the rows 2 <= j <= Ny-2 (the standard stencil, vectorised, two rows at a
    // time, then the two nodes next to each edge x = const with their own stencil), and the
    // two rows along each edge y = const (one stencil per row, vectorised, and the nodes
    // near the corners with their own).
    // Each kernel adds the losses of its nodes over the step (J) to `loss`:
    //   sum c d^2 loss_rate_ + xi_loss_ sum (K w^n - K w^{n-1}) d,  d = w^{n+1} - w^{n-1};
    // the kernels with one c for all their nodes keep the two sums apart.
    template <bool with_xi>
    void update_interior(double *next, double &loss);
    template <bool with_xi, int rows>
    void update_row_block(int j, double *next, double &loss);
    template <bool with_xi>
    void update_edge_rows(double *next, double &loss);
    // The nodes q and q+1 with their own rows of K (interleaved in c).
    template <bool with_xi>
    void update_node_pair(int q, const double *c, double *next, double &loss);
    void compute_previous_kw();
    // Padded index of node (i, j), and of the grid's node number.
    int at(const int i, const int j) const { return (j + 2) * stride_ + i + column_offset; }
    int at(const int node) const { return at(node % grid_.nodes_x(), node / grid_.nodes_x()); }
    // A padded nodal array as the grid's unpadded vector.
    Eigen::VectorXd unpadded(const NodalArray &field) const;

    PlateDescription      plate_;
    KirchhoffGridOperator grid_;
    double                lambda_max_, stable_step_;
    double                dt_ = 0, start_time_ = 0;
    long                  steps_ = 0;
    double                settling_damping_ = 0;

    // Nodal arrays are padded with rows and columns of zeros (at least two on every side),
    // so that the 13-point stencils at the edges read valid memory: node (i, j) sits at
    // (j + 2) * stride_ + i + column_offset. The stride is a multiple of 8 doubles and
    // column 2, where the interior kernel starts, at a multiple of 8: every row of the
    // interior begins on a cache line.
    static constexpr int column_offset = 6;
    int    stride_, padded_size_;
    double inverse_spacing_x_, inverse_spacing_y_; // 1/m
    // Three time levels, rotated each step: previous_ = w^{n-1}, current_ = w^n, and
    // spare_ = w^{n-2} before a step (w^{n+1} after it).
    NodalArray  level_a_, level_b_, level_c_;
    NodalArray *previous_, *current_, *spare_;
    NodalArray  force_; // nodal loads of this step
    // K w^n of this step and K w^{n-1} of the last, for K u = (1 + r) K w^n - r K w^{n-1}.
    NodalArray  kw_a_, kw_b_;
    NodalArray *kw_previous_, *kw_current_;
    double               xi_ratio_ = 0; // r = xi / k
    std::vector<int>     loaded_;    // padded nodes with a load this step
    // Per node: w^{n+1} = a w^n + b w^{n-1} + g (f - K u); c is the damping.
    NodalArray a_, b_, g_, c_;
    double              interior_a_ = 0, interior_b_ = 0, interior_g_ = 0;
    // The losses of a step: c d^2 loss_rate_ + xi_loss_ (K w^n - K w^{n-1}) d at each node.
    double loss_rate_ = 0, interior_loss_ = 0, xi_loss_ = 0;
    // Edge stencils: the 13 offsets (di, dj) of a biharmonic row, in the order of their
    // coefficients; the rows of K along the edges x = const ([column][offset], the same on
    // every row 2 <= j <= Ny-2), along the edges y = const ([row][offset], the same on every
    // column 2 <= i <= Nx-2) and at the 16 nodes near the corners ([row][column][offset]); the stencils of the column pairs (0, 1) and (Nx-1, Nx)
    // are interleaved, coefficient k of the pair's member m at 2 k + m.
    static constexpr int terms         = 13;
    static constexpr int di[terms]     = {0, -1, 1, 0, 0, -1, 1, -1, 1, -2, 2, 0, 0};
    static constexpr int dj[terms]     = {0, 0, 0, -1, 1, -1, -1, 1, 1, 0, 0, -2, 2};
    std::vector<int>     edge_rows_;    // j of the four edge rows
    std::vector<int>     edge_columns_; // i of the four edge columns
    std::vector<double>  column_stencils_, row_stencils_, corner_stencils_;

    // Energy accounts since the last reset: the work of the loads, the losses, and H then.
    double load_work_ = 0, dissipated_ = 0, stored_at_reset_ = 0;
  };
} // namespace graindamp
