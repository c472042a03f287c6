// The `fem` backend: the Kirchhoff–Love plate of KirchhoffLoveC0ip (C0 interior penalty on
// FE_Q(p), free edges, corner springs), stepped by Newmark's average-acceleration scheme:
//     M w'' + C w' + K w = f,   C = mu M + xi K_b + c_d sum_corners e_c e_c^T
// (the paper's Eq. (1)), M the consistent mass, K = K_b + the corner springs, the settling
// phase's extra mass damping added to mu while it lasts. NewmarkAverageAcceleration is
// unconditionally stable and factorises once per run phase; a plate step is one
// back-substitution, at an integer multiple of the DEM's step (the coupler subcycles the
// DEM inside it). `Time step` = 0 picks the step at which the period error (omega dt)^2 / 12
// at the band's top is `automatic_period_error` (time_step_needs).
//
// Points: the values and gradients of a point's cell's (p + 1)^2 shape functions, stored
// once per point (LagrangeCellBasis), serve the surface, the loads (f_i += F phi_i(x)) and
// the sensors alike, so that a load's work and the surface it moves agree. The surface a
// contact sees at t_n + s, 0 <= s < dt, is extrapolated from the state at t_n (the DEM
// moves first, the plate then steps under its loads):
//     w^(s) = w_n + s v_n + s^2 a_n / 2,   a_n = (v_n - v_{n-1}) / dt,
// three nodal vectors per window. The work the particles see the plate do, against what it
// received, is the coupling defect; at the next window the surface jumps from w^(dt) to
// w_{n+1}. Both grow with the step, so a plate step with particles resolves the contacts
// (time_step.h). No term makes w^ continuous across windows: it would feed the trapezoidal
// rule's undamped (-1)^n Nyquist mode of the mesh's stiff modes, which point loads excite,
// into the particles' velocity.
// The response at t_n: w_n, v_n and the centred acceleration (v_{n+1} - v_{n-1}) / (2 dt).
// Energies: 1/2 v.M v and 1/2 w.K w at t_{n+1}; the dissipation d.C d / dt per step; a
// load's work F phi(x).d, exact for the scheme (the load is constant over the step).
#pragma once

#include "fem/lagrange_cell_basis.h"
#include "fem/newmark_integrator.h"
#include "fem/plate_discretisation.h"

#include "src/base/parallel_blocks.h"
#include "src/plate/discrete_plate.h"
#include "src/plate/plate_model.h"

#include <Eigen/Dense>

#include <cmath>
#include <memory>

namespace graindamp
{
  class FemPlate : public PlateModel, public DiscretePlate
  {
  public:
    FemPlate(const ParameterSection &own,
             const PlateDescription &plate,
             const ModellingNeeds   &needs);
    // Directly from a resolution and a plate step (0 = automatic) (tests, benchmarks).
    FemPlate(const PlateDescription &plate,
             const C0ipResolution   &resolution,
             double                  time_step_s = 0);
    static void
    declare_parameters(const ParameterSection &own);

    // The resolution that `Cell size` = 0 picks for a band: cells per bending wavelength.
    static C0ipResolution
    automatic_resolution(const PlateDescription &plate, double frequency_band_Hz, int degree);
    // The plate step that `Time step` = 0 picks for a band.
    static double
    automatic_time_step(double frequency_band_Hz);

    static PlateTraits
    traits();
    TimeStepNeeds
    time_step_needs(double frequency_band_Hz) const override;
    // t = a n (n / n0)^0.5 + b (p + 1)^2 P for n dofs and P points: the back-substitution
    // goes over the factor, whose size is taken to grow like n^1.5, and each point read and
    // loaded costs its cell's (p + 1)^2 dofs. a and b are fitted at the paper's plate's n0
    // dofs, bare and with particles (validation/bench_fem.py times both).
    double
    step_cost_estimate_s(std::size_t surface_points) const
    {
      const double n = discretisation_->n_dofs();
      return 127e-9 * n * std::sqrt(n / 1369) +
             42e-9 * discretisation_->dofs_per_cell() * static_cast<double>(surface_points);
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
    // w and v on the mesh, by deal.II's DataOut (.vtu).
    std::string
    write_surface_picture(const std::string &stem, const PlateDescription &plate) const;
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

    const PlateDiscretisation &
    discretisation() const
    {
      return *discretisation_;
    }
    const NewmarkAverageAcceleration &
    integrator() const
    {
      return newmark_;
    }
    // Replaces the state by (w, v) at rest history (tests).
    void
    set_state(const Eigen::VectorXd &displacement, const Eigen::VectorXd &velocity);

  protected:
    void
    start_at_rest(const RunPlan &plan) override;

  private:
    void
    reset_energy_accounts();
    static double
    quadratic_form(const PlateDiscretisation::SparseMatrix &a, const Eigen::VectorXd &x);
    // A located point's entries: up to four cells' dofs (the surface is blended across cell
    // faces, src/plate/face_blend.h), each with its weights in the value, the x- and the
    // y-slope; then their count.
    int
    located_entries() const
    {
      return 4 * discretisation_->dofs_per_cell();
    }
    int
    values_per_point() const
    {
      return 3 * located_entries() + 1;
    }
    int
    located_count(const LocatedPoints &located, const std::size_t k) const
    {
      return static_cast<int>(located.values(k)[3 * located_entries()]);
    }

    void
    build_damping(double extra_mass_damping_1_s);
    void
    account_step(const PlateLoads &loads);
    // f_i += F phi_i(x) for every load on the plate.
    void
    add_loads(const PlateLoads &loads, Eigen::VectorXd &f) const;
    // surface() of the points [begin, end).
    void
    surface_of_points(const LocatedPoints       &located,
                      double                     s,
                      std::size_t                begin,
                      std::size_t                end,
                      std::vector<SurfaceState> &states) const;
    // The points read and loaded in blocks, in parallel from where a second thread pays
    // (each point costs a few hundred flops).
    static constexpr parallel::Blocks point_blocks{128, 512};
    // sum_i phi_i(x) u_i at located point k of the nodal field u (part 0), or its x- or
    // y-derivative (part 1, 2).
    double
    value_at(const LocatedPoints &located, std::size_t k, const double *u, int part = 0) const;
    double
    value_at(const LocatedPoints   &located,
             std::size_t            k,
             const Eigen::VectorXd &u,
             int                    part = 0) const
    {
      return value_at(located, k, u.data(), part);
    }

    PlateDescription                           plate_;
    std::shared_ptr<const PlateDiscretisation> discretisation_;
    LagrangeCellBasis                          basis_;
    double                                     point_mass_kg_  = 0;
    double                                     user_time_step_ = 0;
    // Simulation/Accuracy when it set the mesh (0 otherwise), the model's error of that
    // mesh, and the step it asks for (0 if none).
    double                     accuracy_target_ = 0, mesh_error_ = 0, accuracy_time_step_ = 0;
    double                     load_reach_Hz_  = 0; // the loads' reach the mesh resolves
    bool                       loads_on_nodes_ = false;
    double                     dt_             = 0;
    RayleighDamping            damping_;
    NewmarkAverageAcceleration newmark_;
    // The state before the last step (w_n, v_n) and the velocity before that (v_{n-1});
    // the integrator holds w_{n+1}, v_{n+1}.
    Eigen::VectorXd w_before_, v_before_, v_older_;
    // The surface of the window, w^(s) = P0 + s P1 + s^2 P2 (see the header), interleaved
    // by dof (P0, P1, P2 of dof i at 3 i), so that a contact reads its cell's dofs once.
    // Derived from the state: not saved, recomputed on loading.
    std::vector<double> window_surface_;
    void
                    extrapolate_surface();
    Eigen::VectorXd load_; // nodal loads of the step
    // Each load's share of its dofs (add_loads's scratch: loads x located_entries()).
    mutable std::vector<double> load_shares_;
    Eigen::VectorXd             damping_of_unit_motion_; // C 1, K 1: the supports' share
    Eigen::VectorXd             stiffness_of_unit_motion_;
    double contact_work_ = 0, hammer_work_ = 0, dissipated_ = 0, support_impulse_ = 0;
  };
} // namespace graindamp
