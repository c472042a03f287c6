// The `modal` backend: the plate reduced to its eigenmodes, each mode advanced exactly over
// the step, with a static correction for the modes it leaves out.
//
// The basis. The modes come from a source discretisation (`Source`: the `fem` or `fdtd`
// plate of the same scene, built from its own Backend subsection), by SLEPc, M-orthonormal,
// rigid and near-rigid ones included, loaded from the cache when the same plate was solved
// before (ModeRequest, obtain_modes). Kept: `Modes`, or every mode below `Cutoff factor` x
// Simulation/Frequency band. To them are added, M-orthogonalised and with K diagonalised on
// their span (truncation_augmentation):
//   - the rigid heave w = 1 (unless the modes span it), so that the loads' impulse and the
//     plate's momentum 1^T M w agree exactly;
//   - with `Static correction`, the residual static responses to unit loads on a grid over
//     the region the particles can reach and at the hammer: modal truncation augmentation.
//     A contact then feels the plate's full local compliance at the grid's points, however
//     few modes are kept. These vectors are stepped as modes are, at the same time level
//     (not lagged), so no k_Hertz G_res < 1 limit applies; their energy is part of the
//     modal energy (static_correction_energy_J reports it: 1/2 F^T G_res F when they respond
//     quasi-statically).
// Together: w = B q, B = [Phi Psi] (n x N), B^T M B = I, B^T K B = diag(omega^2).
//
// Equations. The paper's Eq. (1), C = mu M + xi K_b + c_d sum_corners e_c e_c^T, projected:
//     q_r'' + (mu + xi omega_r^2) q_r' + omega_r^2 q_r = b_r . f
//                                 - (c_d - xi k) sum_c B_r(x_c) B(x_c) . q'
// exactly (K_b = K - the springs; B^T K B is diagonal). Each basis vector is a damped
// oscillator stepped exactly under the step's load held constant (ExactModalStep); the
// corner dashpots' rank-4 term is implicit (ModalOscillators). The plate subcycles as `fem`
// does (TimeStepNeeds): a contact reads the surface extrapolated from t_n over the window.
//
// Shapes at the contacts. A point's 3N values (B, dB/dx, dB/dy at it) come from the
// source's located cell: sum over the cell's nodes of its shape functions times B's rows
// (ModalBasis::evaluate). They are cached per point, in an entry, and reused to first order
// while the point stays in the same cell near the entry's centre (ModalShapeCache, in
// modal/shape_cache.h, which also bounds the cache's memory); a contact's reading and load
// at each DEM step are then a few operations.
//
// Accounts. Kinetic 1/2 |v|^2 and strain 1/2 sum omega_r^2 q_r^2 (mass-normalised); the
// dissipation from the step's exact integrals, sum_r c_r int v_r^2 dt plus the dashpots'
// -f . Delta w; a load's work F B(x) . Delta q (exact: the load is constant over the step);
// the momentum m . v, m = B^T M 1, and the supports' impulse from int q_r dt.
#pragma once

#include "modal/modal_basis.h"
#include "modal/modal_options.h"
#include "modal/modal_oscillators.h"
#include "modal/shape_cache.h"

#include "src/plate/plate_model.h"

#include <Eigen/Dense>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace graindamp
{
  class ModalPlate : public PlateModel
  {
  public:
    ModalPlate(const ParameterSection &own,
               const PlateDescription &plate,
               const ModellingNeeds   &needs);
    // From a source plate (a DiscretePlate) directly (tests, benchmarks).
    ModalPlate(std::unique_ptr<PlateModel> source,
               const PlateDescription     &plate,
               const ModellingNeeds       &needs,
               const ModalOptions         &options);
    static void
    declare_parameters(const ParameterSection &own)
    {
      declare_modal_parameters(own);
    }
    // The options of Backend/Modal, with what Simulation/Accuracy sets.
    static ModalOptions
    options_for(const ParameterSection &own,
                const PlateDescription &plate,
                const ModellingNeeds   &needs)
    {
      return modal_options_for(own, plate, needs);
    }
    // Refuses (InputError) the options of Backend/Modal that ask for more modes than
    // `modal` computes (refuse_more_modes_than_computable), before anything is built for
    // them: the check of the constructor's mode request, made from the parameters alone.
    static void
    refuse_a_band_beyond_the_mode_limit(const ParameterSection &own,
                                        const PlateDescription &plate,
                                        const ModellingNeeds   &needs);
    // The source plate the modes are computed from (a band with too many modes refused
    // before it is built).
    static std::unique_ptr<PlateModel>
    make_source(const ParameterSection &own,
                const PlateDescription &plate,
                const ModellingNeeds   &needs);
    // What the source is built for: the scene's needs, with the source's share of the target.
    static ModellingNeeds
    source_needs(const ParameterSection &own, const ModellingNeeds &needs);
    // The static correction's load points: the load points, and a grid over the particles'
    // region at `pitch_m`.
    static std::vector<SurfacePoint>
    static_correction_points(const ModellingNeeds &needs, const double pitch_m)
    {
      return ModalBasis::static_correction_points(needs, pitch_m);
    }
    // The model's error of the truncation at these options (accuracy_models.h).
    static double
    truncation_error(const ModalOptions &options)
    {
      return modal_truncation_error(options);
    }
    // What the plate needs of the step (time_step_needs), from the smallest point mass of
    // its basis at the contacts and its fastest lightly damped basis vector (rad/s; 0 =
    // none); and whether a vector at omega is lightly damped on this plate.
    static TimeStepNeeds
    step_needs(const ModalOptions &options,
               double              frequency_band_Hz,
               double              point_mass_kg,
               double              fastest_lightly_damped);
    static bool
    lightly_damped(const PlateDescription &plate, double omega);
    // The cache folder that `Cache = default` names: $XDG_CACHE_HOME/graindamp/modes, else
    // $HOME/.cache/graindamp/modes.
    static std::string
    default_cache_folder()
    {
      return default_modal_cache_folder();
    }

    std::string
    resolution() const override;
    static PlateTraits
    traits();
    // traits(), with the source's plate model.
    static PlateTraits
    traits_with_source(const PlateModel &source);
    TimeStepNeeds
    time_step_needs(double frequency_band_Hz) const override;
    // A cost per basis vector and step, and one per basis vector for each point read and
    // loaded: with cached rows fitted to the plate times validation/bench_modal.py prints,
    // with nodal fields to the plate and surface times of validation/scenes/large_bed.prm
    // (6668 points: the fields at the bed's nodes, the points' reads at their nodes).
    double
    step_cost_estimate_s(std::size_t surface_points) const
    {
      return step_cost_s(static_cast<double>(basis_size()),
                         static_cast<double>(surface_points),
                         cache_.nodal_fields());
    }
    static double
    step_cost_s(const double basis_vectors, const double surface_points, const bool nodal_fields)
    {
      return (24e-9 + (nodal_fields ? 0.2e-9 : 0.86e-9) * surface_points) * basis_vectors;
    }
    // The shape cache at its largest (see the header): 6 entries per point, at least
    // shape_pool_budget_B.
    double
    memory_estimate_B(std::size_t surface_points) const;
    void
    enter_phase(std::size_t phase) override;
    void
    locate(const std::vector<SurfacePoint> &points, LocatedPoints &located) const override;
    void
    surface(const LocatedPoints       &located,
            double                     lead_s,
            std::vector<SurfaceState> &states) const override;
    // Each patch covers the window: the entry's reach and cell (shape_tolerance_m).
    void
    surface_patches(const LocatedPoints       &located,
                    double                     lead_s,
                    std::vector<SurfacePatch> &patches) const override;
    bool
    patches_have_reach() const override
    {
      return true;
    }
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
    double
    unit_round_off() const
    {
      return cache_.unit_round_off();
    }
    void
    describe(JsonWriter &json) const override;

    // The basis: N vectors, the first kept_modes() of them eigenmodes.
    int
    basis_size() const
    {
      return basis_.size();
    }
    int
    kept_modes() const
    {
      return basis_.kept_modes();
    }
    const Eigen::VectorXd &
    omega2() const
    {
      return basis_.omega2();
    }
    const ObtainedModes &
    mode_source() const
    {
      return basis_.mode_source();
    }
    // Modal coordinates now (t_{n+1}) and the source plate (tests).
    const Eigen::VectorXd &
    modal_displacement() const
    {
      return oscillators_.displacement();
    }
    const PlateModel &
    source() const
    {
      return basis_.source();
    }
    // The strain energy in the static-correction vectors (J).
    double
    static_correction_energy_J() const;
    // The static correction's grid pitch asked for (m): a wavelength / Static points per
    // wavelength (the grid divides the region evenly at most this far apart).
    double
    static_pitch_m() const
    {
      return basis_.static_pitch_m();
    }
    // The static correction's load points (the hammer's first, then the region's grid).
    const std::vector<SurfacePoint> &
    static_points() const
    {
      return basis_.static_points();
    }
    // The reuse radius of a cached shape entry (m) and how many entries were evaluated.
    double
    shape_tolerance_m() const
    {
      return cache_.tolerance_m();
    }
    // The reuse radius of an entry made at `point` (ModalShapeCache::reuse_radius_m).
    double
    reuse_radius_m(const SurfacePoint &point) const
    {
      return cache_.reuse_radius_m(point);
    }
    long
    shape_evaluations() const
    {
      return basis_.evaluations();
    }
    // The shape cache: its entries (free ones too) and the bytes it holds.
    long
    shape_entry_pool() const
    {
      return cache_.pool();
    }
    double
    shape_cache_bytes() const
    {
      return cache_.bytes();
    }
    // B, dB/dx, dB/dy at a point, evaluated exactly (3N values; tests).
    std::vector<double>
    shapes_at(const SurfacePoint &point) const
    {
      return basis_.shapes_at(point);
    }

  protected:
    void
    start_at_rest(const RunPlan &plan) override;

  private:
    void
    reset_energy_accounts();
    void
    build_oscillators(double extra_mass_damping_1_s);
    // After a jump of the state (prepare, solve_static).
    void
    start_new_history();
    // Hands the window's start (q_n, v_n, q_{n-1}, v_{n-1}) to the shape cache, and bounds
    // the surface's height by it.
    void
    refresh_window_state();
    // The entries of the located points, into point_entries_, and the window's projections
    // of them (surface(), surface_patches()).
    void
    find_entries(const LocatedPoints &located) const;
    // The window's patch at located point k (found by find_entries); `top` the height of
    // the plate's top above its mid-surface.
    SurfacePatch
    patch_at(const LocatedPoints &located, std::size_t k, double top) const;
    // The window's value at located point k on the plate, as a quadratic in the lead (its
    // entry's, moved by the point's offset), and the entry's projection it came from: the
    // one reading of surface() and patch_at().
    const double *
    value_at_point(std::size_t k, double value[3]) const;

    PlateDescription plate_;
    ModalOptions     options_;
    double           band_Hz_ = 0;
    ModalBasis       basis_;
    ModalShapeCache  cache_;
    double           dt_ = 0;
    ModalOscillators oscillators_;
    // q_n, v_n and v_{n-1} of the step just taken (oscillators_ hold t_{n+1}).
    Eigen::VectorXd q_before_, v_before_, v_older_;
    Eigen::VectorXd contact_load_, hammer_load_, total_load_;
    double          contact_work_ = 0, hammer_work_ = 0, dissipated_ = 0, support_impulse_ = 0;
    double          height_bound_m_ = 0;  // |w| <= this at t_n (surface_height_range)
    mutable Eigen::VectorXd combination_; // response()'s and solve_static()'s
    // find_entries()'s: each located point's entry (-1 off the plate) and its offset from
    // the entry's centre (dx, dy), and the entries of the points on the plate.
    struct PointEntries
    {
      std::vector<int>    entry, on_plate;
      std::vector<double> offset;
    };
    mutable PointEntries point_entries_;
  };
} // namespace graindamp
