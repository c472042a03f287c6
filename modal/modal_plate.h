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
// (48 N multiply-adds for a Q3 cell). They are cached per point, in an entry, and reused
// while the point stays in the same cell within `shape_tolerance_m` of the entry's centre
// x0, to first order: B(x) ~ B(x0) + grad B(x0) . (x - x0) (across a cell face the slopes
// of C0 elements jump: an entry is never carried over one). A particle at rest on the plate
// reuses its entry for the whole run; one that rolls makes a new entry every few
// micrometres. The tolerance keeps the first-order error, |x - x0|^2 |grad grad B| / 2,
// below 1e-8 of the largest shape value (measured in tests/test_modal_plate.cc). Per window
// an entry costs 4 dot products of length N (its surface, project_entry()) and, loaded,
// 3N multiply-adds (its load, gather_load()); a contact's reading and load at each DEM
// step are then a few operations. The entries' values are held with the 8 lowest basis
// vectors in double and the rest in float (`Shape precision`, MixedPrecisionShapes).
// An entry unused for 64 windows is freed for reuse. A point that moves makes a new entry
// every window, so a pool of moving points would grow to 64 windows' worth of them (10 000
// settling particles on 1052 vectors: 385 000 entries of 12.8 kB, 11 GB resident): at
// about 64 MB (shape_pool_budget_B) a full pool first frees what the last two windows did
// not use, and grows only when that frees less than a quarter of it (then to twice its
// size). Its largest size is then about 64 MB or 6 entries per point read, whichever is
// more (memory_estimate_B).
//
// Accounts. Kinetic 1/2 |v|^2 and strain 1/2 sum omega_r^2 q_r^2 (mass-normalised); the
// dissipation from the step's exact integrals, sum_r c_r int v_r^2 dt plus the dashpots'
// -f . Delta w; a load's work F B(x) . Delta q (exact: the load is constant over the step);
// the momentum m . v, m = B^T M 1, and the supports' impulse from int q_r dt.
#pragma once

#include "modal/mixed_precision_shapes.h"
#include "modal/modal_oscillators.h"
#include "modal/mode_cache.h"

#include "src/plate/discrete_plate.h"
#include "src/plate/plate_model.h"

#include <Eigen/Dense>

#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace graindamp
{
  struct ModalOptions
  {
    int         modes                        = 0; // 0 = every mode below cutoff_factor x band
    double      cutoff_factor                = 4;
    bool        static_correction            = true;
    bool        double_shapes                = false; // Shape precision = double
    double      static_points_per_wavelength = 10;
    std::string cache_folder;    // "" = no cache
    double      time_step_s = 0; // 0 = automatic
    // Simulation/Accuracy when it set the cut-off (0 otherwise).
    double accuracy_target = 0;
    // The loads' reach that raised the cut-off (0 = it did not).
    double load_reach_Hz = 0;
    // The contacts' reach that raised the cut-off (above the loads'), and one it left above
    // it (a plate with more than accuracy::modal_most_modes_for_contacts modes below
    // modal_contact_cutoff times it); 0 = none.
    double contact_reach_Hz = 0, contact_reach_left_Hz = 0;
  };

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
    declare_parameters(const ParameterSection &own);
    // The options of Backend/Modal, with what Simulation/Accuracy sets.
    static ModalOptions
    options_for(const ParameterSection &own,
                const PlateDescription &plate,
                const ModellingNeeds   &needs);
    // Refuses (InputError) a band with more modes below the cut-off than `modal` computes,
    // before anything is built for it.
    static void
    refuse_a_band_with_too_many_modes(const ParameterSection &own,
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
    static_correction_points(const ModellingNeeds &needs, double pitch_m);
    // The model's error of the truncation at these options (modal/modal_accuracy.h).
    static double
    truncation_error(const ModalOptions &options);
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
    default_cache_folder();

    std::string
    resolution() const override;
    static PlateTraits
    traits();
    TimeStepNeeds
    time_step_needs(double frequency_band_Hz) const override;
    // 24 ns per basis vector and step (the paper's scene, 177 vectors), and 0.86 ns per basis
    // vector for each point read and loaded (a 1 mm plate's 1490 vectors under 80 particles:
    // 102 us of the coupling's per step; without it the estimate was 5.6 times short).
    double
    step_cost_estimate_s(std::size_t surface_points) const
    {
      return step_cost_s(static_cast<double>(basis_size()), static_cast<double>(surface_points));
    }
    static double
    step_cost_s(const double basis_vectors, const double surface_points)
    {
      return (24e-9 + 0.86e-9 * surface_points) * basis_vectors;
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
      return shapes_.unit_round_off();
    }
    void
    describe(JsonWriter &json) const override;

    // The basis: N vectors, the first kept_modes() of them eigenmodes.
    int
    basis_size() const
    {
      return static_cast<int>(omega2_.size());
    }
    int
    kept_modes() const
    {
      return kept_modes_;
    }
    const Eigen::VectorXd &
    omega2() const
    {
      return omega2_;
    }
    const ObtainedModes &
    mode_source() const
    {
      return obtained_;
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
      return *source_;
    }
    // The strain energy in the static-correction vectors (J).
    double
    static_correction_energy_J() const;
    // The static correction's grid pitch asked for (m): a wavelength / Static points per
    // wavelength (the grid divides the region evenly at most this far apart).
    double
    static_pitch_m() const
    {
      return static_pitch_m_;
    }
    // The static correction's load points (the hammer's first, then the region's grid).
    const std::vector<SurfacePoint> &
    static_points() const
    {
      return static_points_list_;
    }
    // The reuse radius of a cached shape entry (m) and how many entries were evaluated.
    double
    shape_tolerance_m() const
    {
      return shape_tolerance_m_;
    }
    // The reuse radius of an entry made at `point`: shape_tolerance_m, face_blend_width times
    // that in the bands along the source's cell faces where its surface is blended
    // (src/plate/face_blend.h).
    double
    reuse_radius_m(const SurfacePoint &point) const;
    long
    shape_evaluations() const
    {
      return shape_evaluations_;
    }
    // The shape cache: its entries (free ones too) and the bytes it holds.
    long
    shape_entry_pool() const
    {
      return static_cast<long>(entries_.size());
    }
    double
    shape_cache_bytes() const;
    // B, dB/dx, dB/dy at a point, evaluated exactly (3N values; tests).
    std::vector<double>
    shapes_at(const SurfacePoint &point) const;

  protected:
    void
    start_at_rest(const RunPlan &plan) override;

  private:
    void
    reset_energy_accounts();
    void
    build_basis(const PlateDescription &plate, const ModellingNeeds &needs);
    void
    keep_modes(const PlateDescription &plate, const ModellingNeeds &needs);
    void
    add_augmentation(const PlateDescription &plate, const std::vector<SurfacePoint> &points);
    void
    read_supports_and_point_mass(const PlateDescription          &plate,
                                 const std::vector<SurfacePoint> &region);
    double
    static_pitch_target() const;
    void
    build_oscillators(double extra_mass_damping_1_s);
    // True if entry e may serve point p (alive, near its centre, in its cell).
    bool
    reusable(int e, const SurfacePoint &p) const;
    // The entry of located point k and the point's offset from the entry's centre.
    int
    entry_of(const LocatedPoints &located, std::size_t k, double &dx, double &dy) const;
    // The same for a point whose entry was freed since it was located.
    int
    forwarded_entry(const LocatedPoints &located, std::size_t k, double &dx, double &dy) const;
    // Its window's surface: the coefficients of value, x- and y-slope, as quadratics in the
    // lead (computed once per window, by project_entry()).
    const double *
    entry_projection(int e) const;
    const double *
    project_entry(int e) const;
    // `load` from these entries' window moments (F, F dx, F dy) from first_moment on (0: the
    // contacts', 3: the hammer's).
    void
    gather_load(const std::vector<int> &entries, int first_moment, Eigen::VectorXd &load) const;
    // After a jump of the state (prepare, solve_static).
    void
    start_new_history();
    // Copies the window's start (q_n, v_n, q_{n-1}, v_{n-1}) into window_state_.
    void
    refresh_window_state();
    int
    new_entry(const SurfacePoint &point) const;
    void
    evaluate(const SurfacePoint &point, double *out, long stride) const;
    // Frees the entries unused since window `since` (exclusive).
    void
    evict_entries_unused_before(long since) const;
    // A full pool: frees what the last two windows did not use, or lets the pool grow.
    void
    make_room_in_pool() const;

    PlateDescription            plate_;
    ModalOptions                options_;
    std::unique_ptr<PlateModel> source_;
    const DiscretePlate        *discrete_ = nullptr;
    double                      band_Hz_  = 0;
    ObtainedModes               obtained_;
    int                         kept_modes_ = 0, static_vectors_ = 0;
    bool                        heave_added_ = false;
    std::vector<SurfacePoint>   static_points_list_;
    double                      static_pitch_m_ = 0;
    double                      point_mass_kg_  = 0;
    double                      augmentation_s_ = 0;
    Eigen::VectorXd             omega2_, momentum_weights_, amplitude_bound_;
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows_; // B, by node
    Eigen::MatrixXd                                                        corner_shapes_; // 4 x N
    double                                                                 dashpot_N_s_m_ = 0;
    double                                                                 dt_            = 0;
    ModalOscillators                                                       oscillators_;
    Eigen::VectorXd q_before_, v_before_, v_older_;
    Eigen::VectorXd contact_load_, hammer_load_, total_load_;
    double          contact_work_ = 0, hammer_work_ = 0, dissipated_ = 0, support_impulse_ = 0;

    // The shape cache (mutable: locate() and the readers are const).
    double shape_tolerance_m_ = 0;
    // An entry: where its shapes were evaluated, in which cell, and its per-window data,
    // together (a contact's reading touches one or two cache lines of it).
    struct ShapeEntry
    {
      double     x = 0, y = 0;
      SurfaceBox cell{0, 0, 0, 0};
      double     reach2_m2         = 0; // the square of its reuse radius (reuse_radius_m)
      int        generation        = 0;
      long       last_used         = 0; // the plate step it was last used in; -1 = free
      long       projection_window = -1, moment_window = -1;
      double     projection[9] = {}; // the window's surface (see project_entry())
      double     state_dots[4] = {}; // B . q, B . v, dB/dx . q, dB/dy . q of that window
      double     moments[6]    = {}; // the window's F, F dx, F dy: contacts, then hammer
    };
    mutable std::vector<ShapeEntry> entries_;
    mutable MixedPrecisionShapes    shapes_;      // per entry B, dB/dx, dB/dy; the window's state
    mutable std::vector<double>     evaluation_;  // new_entry()'s
    mutable Eigen::VectorXd         combination_; // response()'s and solve_static()'s
    double                   height_bound_m_ = 0; // |w| <= this at t_n (surface_height_range)
    mutable std::vector<int> free_entries_;
    // The pool's size at which new_entry() makes room first (make_room_in_pool()).
    mutable long                shape_pool_limit_ = 0;
    std::vector<int>            loaded_entries_, hammer_entries_; // of the current window
    mutable std::vector<double> gather_moments_;
    mutable std::vector<int>    previous_entries_;
    // (freed entry, its generation) -> (the entry that replaced it, its generation)
    mutable std::unordered_map<long long, std::pair<int, int>> forwarded_;
    mutable LocatedPoints                                      source_located_;
    mutable PointWeights                                       weights_;
    mutable long                                               shape_evaluations_ = 0;
    long                                                       window_            = 0;
    long continuous_since_ = 0; // the first window whose predecessor's state is q_before_
  };
} // namespace graindamp
