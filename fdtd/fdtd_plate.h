// The `fdtd` backend: the paper's finite-difference time-domain Kirchhoff plate, Eq. (1),
//     D del^4 w + xi D d/dt del^4 w + rho h mu dw/dt + rho h d^2w/dt^2 = q,
// with free edges and corners (or corner springs with dashpots), on a uniform grid.
//
// Time stepping (k = dt, w^n at t_n), explicit in the plate, implicit in the springs
// (FdtdScheme, fdtd/fdtd_scheme.h):
//     M (w^{n+1} - 2 w^n + w^{n-1}) / k^2 + C (w^{n+1} - w^{n-1}) / (2k)
//       + K_b w^n + xi K_b (w^n - w^{n-1}) / k + K_s (w^{n+1} + 2 w^n + w^{n-1}) / 4 = f^n,
// K_b (the bending stiffness) and K_s (the corner springs) and M from KirchhoffGridOperator,
// C = mu M + the corner dashpots. M, C and K_s are diagonal, so the update stays explicit:
// the springs and dashpots, averaged over three levels as in Newmark's average
// acceleration, make a 1 x 1 solve at each corner node. The loss xi acts on the bending
// stiffness alone, as in Eq. (1): the springs have their own dashpots. The scheme
// conserves, in the undamped case exactly, the discrete energy
//     H^{n+1/2} = 1/2 |(w^{n+1} - w^n)/k|_M^2 + 1/2 <K_b w^{n+1}, w^n>
//                 + 1/2 |(w^{n+1} + w^n)/2|_{K_s}^2,
// which is positive, and the scheme stable, iff M/k^2 - (K_b + 2 xi K_b / k)/4 is positive
// definite: the springs' term is positive at any step, so however stiff they are they do
// not limit it (explicit springs would: 1.7e-8 s at 1e12 N/m on the paper's plate). With
// lambda_b the largest eigenvalue of M^{-1} K_b the stable step is
//     k_max = sqrt(xi^2 + 4 / lambda_b) - xi.
// C, centred, only dissipates.
// Summing the scheme times (w^{n+1} - w^{n-1})/2 gives the identity
//     H^{n+1/2} - H^{n-1/2} = <f^n, (w^{n+1} - w^{n-1})/2> - k |dw/dt|_C^2
//                             - xi k <K_b (w^n - w^{n-1})/k, (w^{n+1} - w^{n-1})/(2k)>,
// exact to round-off. The plate's dissipation is summed from the two loss terms, node by
// node and step by step, so that the energy balance (loads' work = change of H + losses)
// checks the update itself. The loads' work is summed per source (contacts, hammer).
//
// Point loads are spread over the four surrounding nodes with bilinear weights (total
// force and moment kept); height, velocity, slope and acceleration at a point are read
// with the same weights (the slope is the gradient of that bilinear interpolant). A point
// is located once (its nodes, weights and slope weights: a LocatedPoints entry, see
// FdtdSurfaceReader, fdtd/fdtd_surface_reader.h) and reused for the surface, the loads and
// the response.
#pragma once

#include "fdtd/fdtd_nodal_layout.h"
#include "fdtd/fdtd_scheme.h"
#include "fdtd/fdtd_surface_reader.h"
#include "fdtd/kirchhoff_grid_operator.h"

#include "src/base/parallel_blocks.h"
#include "src/plate/discrete_plate.h"
#include "src/plate/plate_model.h"

#include <Eigen/Dense>

#include <cstddef>
#include <iosfwd>
#include <vector>

namespace graindamp
{
  class FdtdPlate : public PlateModel, public DiscretePlate
  {
  public:
    FdtdPlate(const ParameterSection &own, const PlateDescription &plate, const ModellingNeeds &);
    FdtdPlate(const FdtdPlate &) = delete; // the scheme and the reader refer to grid_
    // Directly from a grid resolution (tests, benchmarks).
    FdtdPlate(const PlateDescription &plate, double grid_spacing_m);
    static void
    declare_parameters(const ParameterSection &own);
    // Backend/FDTD/Grid spacing, refused (input error) if the grid would not fit in memory
    // (fdtd/fdtd_grid_sizing.h).
    static double
    feasible_spacing(const ParameterSection &own,
                     const PlateDescription &plate,
                     const ModellingNeeds   &needs = {});
    // The intervals along a side of `length_m` at `spacing_m` (at least 4).
    static int
    grid_intervals(double length_m, double spacing_m);
    // The stable step k^2 lambda + 2 xi k lambda <= 4 for the largest eigenvalue lambda of
    // M^-1 K_b (1/s^2) and the stiffness damping xi (s).
    static double
    stable_step_s(double lambda, double stiffness_damping_s);

    static PlateTraits
    traits();
    // Explicit: its stable step sets the common step, no subcycling, no preferred step.
    TimeStepNeeds
    time_step_needs(double frequency_band_Hz) const override;
    // Per node and step on one thread: a bound on the time validation/bench_fdtd prints for
    // the paper's scene (10 201 nodes, 5 mm). A point reads 16 nodes: nothing beside the
    // grid's update.
    static constexpr double step_cost_per_node_s = 1.8e-9;
    // The share of the update that runs in parallel from FdtdScheme's threshold on: p =
    // 2 (1 - 1/S) from the speed-up S on two threads of the bare 401 x 401 grid
    // (validation/bench_threads).
    static constexpr double parallel_share = 0.8;
    // The time of a step of `nodes` nodes on the threads in use.
    static double
    step_cost_s(std::size_t nodes);
    double
    step_cost_estimate_s(std::size_t /*surface_points*/) const
    {
      return step_cost_s(static_cast<std::size_t>(grid_.size()));
    }
    void
    enter_phase(std::size_t phase) override;
    void
    locate(const std::vector<SurfacePoint> &points, LocatedPoints &located) const override;
    void
    surface(const LocatedPoints       &located,
            double                     lead_s,
            std::vector<SurfaceState> &states) const override;
    std::pair<double, double>
    surface_height_range(const SurfaceBox &box) const override;
    void
    advance(const PlateLoads &loads) override;
    void
    response(const LocatedPoints &located, std::vector<ResponseSample> &samples) const override;
    void
    solve_static(const PlateLoads &loads) override;
    PlateEnergies
    energies() const override;
    PlateMomentum
    momentum() const override;
    bool
    state_is_sane() const override;
    // Test hook (PlateTools::make_state_non_finite).
    void
    make_state_non_finite();
    void
    save_state(std::ostream &out) const override;
    void
    load_state(std::istream &in) override;
    void
    describe(JsonWriter &json) const override;
    std::string
    resolution() const override;
    // The picture's nodes are the grid's.
    std::pair<std::vector<double>, std::vector<double>>
    picture_grid(const PlateDescription &plate) const;
    // DiscretePlate: the matrices and nodal fields at points.
    DiscreteOperators
    discrete_operators() const override;
    void
    read_field(const LocatedPoints &located,
               const double        *nodal,
               std::vector<double> &value,
               std::vector<double> &slope_x,
               std::vector<double> &slope_y) const override;
    void
    point_weights(const LocatedPoints &located,
                  std::size_t          k,
                  PointWeights        &weights) const override;
    SurfaceBox
    cell_around(const SurfacePoint &point) const override;

    double
    stable_time_step() const
    {
      return stable_step_;
    }
    // Fixes the step and starts at rest at `start_time_s` (prepare() with one phase).
    void
    initialize(double time_step_s, double start_time_s)
    {
      prepare({time_step_s, {{"run", start_time_s, 0, 0.0}}});
    }
    const KirchhoffGridOperator &
    grid() const
    {
      return grid_;
    }
    // Nodal displacements at the current level t_n (and the one before), for tests.
    std::vector<double>
    displacement() const;
    // Replaces the state (and restarts the energy accounts from it).
    void
    set_displacement(const std::vector<double> &now, const std::vector<double> &before);
    // The largest eigenvalue of M^{-1} K_b behind the stable step (1/s^2).
    double
    largest_bending_eigenvalue() const
    {
      return lambda_bending_max_;
    }

  protected:
    void
    start_at_rest(const RunPlan &plan) override;

  private:
    void
    reset_energy_accounts();
    void
    set_settling_damping(double mass_damping_1_s);
    // The scheme's coefficients for the step and the damping, closing the dashpots'
    // telescoped impulse with the old ones first.
    void
    update_coefficients();
    // The work of the loads of the step just taken, per source, f (w^{n+1} - w^{n-1}) / 2.
    void
    account_load_work(const PlateLoads &loads);
    // w less its least-squares rigid motion a + b x + c y (unpadded nodal vectors).
    Eigen::VectorXd
    without_rigid_motion(const Eigen::VectorXd &w) const;
    // u . K_b v, summed in long double.
    double
    bending_product(const Eigen::VectorXd &u, const Eigen::VectorXd &v) const;
    // The energy's sums over the nodes (or K's columns) in blocks, summed in their order:
    // the same bits on any number of threads; blocks and threshold as the interior update's.
    static constexpr parallel::Blocks energy_blocks{FdtdScheme::interior_block_nodes,
                                                    FdtdScheme::interior_parallel_nodes};

    PlateDescription      plate_;
    KirchhoffGridOperator grid_;
    FdtdScheme            scheme_; // the levels and the update
    FdtdSurfaceReader     reader_; // the located points
    double                lambda_bending_max_, stable_step_;
    // Simulation/Accuracy when it set the spacing (0 otherwise), and the model's error of
    // the spacing taken.
    double accuracy_target_ = 0, predicted_error_ = 0;
    double load_reach_Hz_ = 0; // the loads' reach the grid resolves, if it set the spacing
    double dt_ = 0, start_time_ = 0;
    long   steps_            = 0;
    double settling_damping_ = 0;

    NodalArray          force_;       // padded nodal loads of this step
    std::vector<int>    loaded_;      // padded nodes with a load this step
    std::vector<double> load_shares_; // the share of a load at each of them

    // Energy accounts since the last reset: the work of the loads by source, the losses.
    double contact_work_ = 0, hammer_work_ = 0, dissipated_ = 0;
    // The support impulse: the springs' -k_s w^n dt summed step by step; the dashpots'
    // -c (w^{n+1} - w^{n-1})/2 telescopes to -c (w^N + w^{N-1} - w^0 - w^{-1})/2, kept as
    // the part closed so far and the half-sum at its start.
    double spring_impulse_ = 0, closed_drag_impulse_ = 0, drag_half_sum_at_start_ = 0;
  };
} // namespace graindamp
