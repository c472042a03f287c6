#include "modal/modal_plate.h"

#include "modal/modal_accuracy.h"
#include "modal/truncation_augmentation.h"

#include "src/base/binary_io.h"
#include "src/base/errors.h"
#include "src/base/json_writer.h"
#include "src/base/parameters.h"
#include "src/base/stopwatch.h"
#include "src/base/text.h"
#include "src/plate/accuracy_models.h"
#include "src/plate/face_blend.h"
#include "src/plate/plate_registry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace graindamp
{
  namespace
  {
    // The automatic plate step: a load held over the step responds as the continuous load
    // delayed by dt/2, with the magnitude error (omega dt)^2 / 24 of the hold; 1e-4 at the
    // band's top (7.8 us at 1 kHz, 9e-4 dB). With particles the contacts' rules of
    // time_step.h shorten it.
    constexpr double automatic_hold_error = 1e-4;
    // A cached shape entry is reused within this fraction of 1 / k, k the bending
    // wavenumber of the highest kept mode, and inside its cell. The first-order error is
    // then within 1e-8 of the largest shape value (tests/test_modal_plate.cc measured
    // 6.9e-8 at 8e-5 on the paper's plate with 10 static points per wavelength, the static
    // vectors next to their own points the worst; the error goes as the radius squared;
    // 1.3e-8 at 3e-5 next to a cell face with the modes below 3 times the band).
    constexpr double shape_reuse_k_dx = 2.5e-5;
    // The coupling's oscillation on the basis's point mass is held to omega Dt <= 0.5, half
    // the `fem` plate's bound (time_step.h): measured on the paper's scene with a 2 mm plate
    // (50 ms after settling), `modal` at omega Dt = 0.99 (2 DEM steps per plate step) had a
    // coupling defect of -1.6 times the input, at 0.5 (1 DEM step) 2e-4. The paper's 10 mm
    // plate is bound by the contacts' resolution either way.
    constexpr double coupling_radians_per_step = 0.5;
    // More modes than this are refused (refuse_too_many_modes).
    constexpr double most_modes = 2500;
    // Below this damping ratio a basis vector counts as lightly damped (time_step_needs).
    constexpr double lightly_damped_ratio = 0.02;
    // Entries unused for this many plate steps are freed.
    constexpr long entry_lifetime_steps = 64;
    // A pool of shape entries this large makes room before it grows (make_room_in_pool()).
    constexpr double shape_pool_budget_B = 64.0 * (1 << 20);

    // On the box or its faces: a nodal field's slopes jump across a cell's faces (C0
    // elements, bilinear stencils), so a cached shape is reused only inside its own cell.
    bool
    in_cell(const SurfaceBox &cell, const SurfacePoint &p)
    {
      return p.x_m >= cell.x0_m && p.x_m <= cell.x1_m && p.y_m >= cell.y0_m && p.y_m <= cell.y1_m;
    }

    double
    wavenumber(const PlateDescription &p, const double omega)
    {
      return std::pow(omega * omega * p.mass_per_area_kg_m2() / p.flexural_rigidity_N_m(), 0.25);
    }

    // Weyl's law for a plate, N(omega) = A omega / (4 pi) sqrt(rho h / D), counts the modes
    // below the cut-off (77 for the paper's plate at 4 kHz, which has 95; 768 for a 1 mm plate,
    // which has 813 and took SLEPc 198 s). The eigen-solve's time grows about like N^2: above
    // most_modes it would take hours, and the user should hear so before it starts.
    void
    refuse_too_many_modes(const PlateDescription &plate,
                          const ModeRequest      &request,
                          const double            cutoff_factor)
    {
      const double area  = plate.length_x_m * plate.length_y_m;
      const double omega = 2 * M_PI * request.cutoff_Hz;
      const double estimate =
        request.count > 0 ?
          request.count :
          area * omega / (4 * M_PI) *
            std::sqrt(plate.mass_per_area_kg_m2() / plate.flexural_rigidity_N_m());
      if (estimate > most_modes)
        throw InputError(request.count > 0 ? "Backend/Modal/Modes" : "Simulation/Frequency band",
                         request.count > 0 ? std::to_string(request.count) :
                                             format_display(request.cutoff_Hz / cutoff_factor),
                         "a band whose modes `modal` can compute: this plate has about " +
                           format_display(std::round(estimate)) + " modes below " +
                           format_display(request.cutoff_Hz) +
                           " Hz (Backend/Modal/Cutoff factor x " + "the band), more than " +
                           format_display(most_modes) +
                           ", whose eigen-solve would take hours; lower the band, or use "
                           "Backend/Type = fem or fdtd");
    }


  } // namespace

  ModalOptions
  ModalPlate::options_for(const ParameterSection &own,
                          const PlateDescription &plate,
                          const ModellingNeeds   &needs)
  {
    ModalOptions o;
    o.modes                        = static_cast<int>(own.get_integer("Modes"));
    o.cutoff_factor                = own.get_double("Cutoff factor");
    o.static_correction            = own.get_bool("Static correction");
    o.double_shapes                = own.get("Shape precision") == "double";
    o.static_points_per_wavelength = own.get_double("Static points per wavelength");
    const std::string cache        = own.get("Cache");
    o.cache_folder = cache == "none" ? "" : cache == "default" ? default_cache_folder() : cache;
    o.time_step_s  = own.get_double("Time step");
    // Simulation/Accuracy: the source's mesh takes accuracy::space_share of the target
    // (built by the source's own backend from the same needs), the truncation the rest: the
    // cut-off factor from accuracy::modal_cutoff_factor, with the static correction on
    // (without it no cut-off meets a target below 1.8 %), unless the scene set them.
    if (needs.accuracy > 0 && o.modes == 0 && !own.was_set("Cutoff factor"))
      {
        o.accuracy_target = needs.accuracy;
        o.cutoff_factor =
          accuracy::modal_cutoff_factor((1 - accuracy::space_share) * needs.accuracy);
        if (!own.was_set("Static correction"))
          o.static_correction = true;
      }
    // Under the loads: a cut-off of at least modal_reach_cutoff of the loads' reach, unless
    // the scene set the cut-off or the mode count.
    const double reach_factor =
      accuracy::modal_reach_cutoff * needs.load_reach_Hz / needs.frequency_band_Hz;
    if (o.modes == 0 && !own.was_set("Cutoff factor") && reach_factor > o.cutoff_factor)
      {
        o.cutoff_factor = reach_factor;
        o.load_reach_Hz = needs.load_reach_Hz;
      }
    // And of the particles' contacts, where the plate has few enough modes below it.
    const double contact_cutoff_Hz = accuracy::modal_contact_cutoff * needs.contact_reach_Hz;
    if (o.modes == 0 && !own.was_set("Cutoff factor") &&
        contact_cutoff_Hz > o.cutoff_factor * needs.frequency_band_Hz)
      {
        if (modes_below(plate, contact_cutoff_Hz) <= accuracy::modal_most_modes_for_contacts)
          {
            o.cutoff_factor    = contact_cutoff_Hz / needs.frequency_band_Hz;
            o.contact_reach_Hz = needs.contact_reach_Hz;
            o.load_reach_Hz    = 0; // the contacts' reach sets the cut-off
          }
        else
          o.contact_reach_left_Hz = needs.contact_reach_Hz;
      }
    return o;
  }

  double
  ModalPlate::truncation_error(const ModalOptions &o)
  {
    return o.static_correction ? accuracy::modal_truncation_error(o.cutoff_factor) :
                                 accuracy::modal_uncorrected_error;
  }

  std::unique_ptr<PlateModel>
  ModalPlate::make_source(const ParameterSection &own,
                          const PlateDescription &plate,
                          const ModellingNeeds   &needs)
  {
    refuse_a_band_with_too_many_modes(own, plate, needs);
    const std::string name  = own.get("Source");
    const auto       &entry = PlateRegistry::instance().find(name, own.path("Source"));
    return entry.create(own.sibling(entry.traits.subsection), plate, source_needs(own, needs));
  }

  void
  ModalPlate::refuse_a_band_with_too_many_modes(const ParameterSection &own,
                                                const PlateDescription &plate,
                                                const ModellingNeeds   &needs)
  {
    const ModalOptions options = options_for(own, plate, needs);
    ModeRequest        request;
    request.count     = options.modes;
    request.cutoff_Hz = options.cutoff_factor * needs.frequency_band_Hz;
    refuse_too_many_modes(plate, request, options.cutoff_factor);
  }

  ModellingNeeds
  ModalPlate::source_needs(const ParameterSection &own, const ModellingNeeds &needs)
  {
    // The source's share of the target: fem gives its mesh space_share of what it gets
    // (the rest to its own step, which modal does not take); fdtd's grid takes all it gets,
    // so it gets that share.
    ModellingNeeds source = needs;
    if (own.get("Source") != "fem")
      source.accuracy *= accuracy::space_share;
    return source;
  }

  void
  ModalPlate::declare_parameters(const ParameterSection &own)
  {
    own.declare("Modes",
                "0",
                ValueSpec::integer(0, 100000),
                "Eigenmodes kept. 0 = automatic: every mode below Cutoff factor x "
                "Simulation/Frequency band.");
    own.declare("Cutoff factor",
                "4",
                ValueSpec::real(1, 100, ""),
                "With Modes = 0, the modes below this multiple of Simulation/Frequency band "
                "are kept (the rigid and near-rigid ones included); unset, with particles, "
                "at least 1.2 of the hammer's reach 1 / T and 1.25 of the contacts' 1 / t_c "
                "(modal/modal_accuracy.h, under the loads). The contacts excite the "
                "modes above the band, which the static correction holds without their "
                "inertia: on the paper's scene at 200 N the RMS acceleration of the first 50 ms "
                "was 12.9 m/s^2 at a cut-off of 3, 15.9 at 4, 15.6 at 5 and 14.8 at 6 (fdtd "
                "14.9 +- 0.7, fem 14.7), at 100 N the particles' dissipation 1.3 % high at 3; "
                "the bare plate was already within 0.07 dB of fem at 2. 4 costs 5 % more "
                "plate time than 3 (validation/bench_modal.py).");
    own.declare("Source",
                "fem",
                ValueSpec::selection({"fem", "fdtd"}),
                "The discretisation the modes are computed from, with its own Backend "
                "subsection (FEM or FDTD) and the scene's band.");
    own.declare("Static correction",
                "true",
                ValueSpec::boolean(),
                "Add the truncated modes' static compliance under the loads: residual static "
                "responses to unit loads on a grid over the region the particles reach and at "
                "the hammer (modal truncation augmentation), stepped with the modes.");
    own.declare("Static points per wavelength",
                "10",
                ValueSpec::real(0.5, 64, ""),
                "The static correction's load points: a grid over the region the particles "
                "reach, this many per bending wavelength at the highest kept mode. At the "
                "points the plate's compliance is the full discretisation's; between them "
                "at least 98 % of the part the modes leave out (93 % at 6, 66 % at 4; "
                "tests/test_modal_plate.cc).");
    own.declare("Shape precision",
                "mixed",
                ValueSpec::selection({"mixed", "double"}),
                "How the mode shapes at the contacts are held and summed: mixed = the 8 "
                "lowest basis vectors (rigid, near-rigid and first elastic modes, which carry "
                "the large amplitudes) in double, the rest in float, which errs by about 1e-7 "
                "of their part of the surface and the loads and takes 0.7 of the time "
                "(modal/mixed_precision_shapes.h); double = all in double, for checks at "
                "double round-off.");
    own.declare("Cache",
                "default",
                ValueSpec::text("a folder, 'default' or 'none'"),
                "Folder where computed mode sets are kept and looked up (one file per plate, "
                "springs and discretisation). default = $XDG_CACHE_HOME/graindamp/modes, else "
                "$HOME/.cache/graindamp/modes; none = compute every time.");
    own.declare("Time step",
                "0",
                ValueSpec::non_negative("s", 1),
                "The plate's step. 0 = automatic: without particles the step whose load hold "
                "errs by (omega dt)^2/24 = 1e-4 at the band; with them also the contacts' "
                "resolution and the coupling's stability (src/coupling/time_step.h).");
  }

  std::string
  ModalPlate::default_cache_folder()
  {
    if (const char *xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
      return std::string(xdg) + "/graindamp/modes";
    if (const char *home = std::getenv("HOME"); home && *home)
      return std::string(home) + "/.cache/graindamp/modes";
    return "";
  }

  ModalPlate::ModalPlate(const ParameterSection &own,
                         const PlateDescription &plate,
                         const ModellingNeeds   &needs)
    : ModalPlate(make_source(own, plate, needs), plate, needs, options_for(own, plate, needs))
  {}

  ModalPlate::ModalPlate(std::unique_ptr<PlateModel> source,
                         const PlateDescription     &plate,
                         const ModellingNeeds       &needs,
                         const ModalOptions         &options)
    : PlateModel(traits())
    , plate_(plate)
    , options_(options)
    , source_(std::move(source))
    , band_Hz_(needs.frequency_band_Hz)
  {
    discrete_ = dynamic_cast<const DiscretePlate *>(source_.get());
    if (!discrete_)
      throw InputError("Backend/Modal/Source",
                       source_->name(),
                       "a discretised plate (fem or fdtd)");
    build_basis(plate, needs);
  }

  // ------------------------------------------------------------------- the basis

  double
  ModalPlate::static_pitch_target() const
  {
    const double top = std::sqrt(std::max(0.0, omega2_.maxCoeff()));
    return 2 * M_PI / wavenumber(plate_, std::max(top, 1.0)) /
           options_.static_points_per_wavelength;
  }

  std::vector<SurfacePoint>
  ModalPlate::static_correction_points(const ModellingNeeds &needs, const double pitch_m)
  {
    std::vector<SurfacePoint> points = needs.load_points;
    if (!needs.has_particle_region)
      return points;
    const SurfaceBox &r  = needs.particle_region;
    const int         nx = 1 + static_cast<int>(std::ceil((r.x1_m - r.x0_m) / pitch_m));
    const int         ny = 1 + static_cast<int>(std::ceil((r.y1_m - r.y0_m) / pitch_m));
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        points.push_back({r.x0_m + (r.x1_m - r.x0_m) * i / std::max(1, nx - 1),
                          r.y0_m + (r.y1_m - r.y0_m) * j / std::max(1, ny - 1)});
    return points;
  }

  void
  ModalPlate::build_basis(const PlateDescription &plate, const ModellingNeeds &needs)
  {
    keep_modes(plate, needs);
    const std::vector<SurfacePoint> region = static_correction_points(needs, static_pitch_target());
    static_pitch_m_                        = static_pitch_target();
    add_augmentation(plate, options_.static_correction ? region : std::vector<SurfacePoint>());
    read_supports_and_point_mass(plate, region);
    // The reuse radius of a cached shape, from the highest kept mode (the test measures the
    // static vectors' error at it too).
    const double top_kept = std::sqrt(std::max(1.0, omega2_.head(kept_modes_).maxCoeff()));
    shape_tolerance_m_    = shape_reuse_k_dx / wavenumber(plate, top_kept);
    const long N          = basis_size();
    contact_load_.setZero(N), hammer_load_.setZero(N);
    shapes_.reset(N, options_.double_shapes ? N : MixedPrecisionShapes::mixed_double_rows);
    entries_.clear(), free_entries_.clear(), forwarded_.clear();
    shape_pool_limit_ = std::max(1024L,
                                 static_cast<long>(shape_pool_budget_B /
                                                   (shapes_.entry_bytes() + sizeof(ShapeEntry))));
    q_before_.setZero(N), v_before_.setZero(N), v_older_.setZero(N);
  }

  void
  ModalPlate::keep_modes(const PlateDescription &plate, const ModellingNeeds &needs)
  {
    ModeRequest request;
    request.count     = options_.modes;
    request.cutoff_Hz = options_.cutoff_factor * needs.frequency_band_Hz;
    refuse_too_many_modes(plate, request, options_.cutoff_factor);
    obtained_            = obtain_modes(*discrete_, plate, request, options_.cache_folder);
    const ModeSet &modes = obtained_.modes;
    kept_modes_          = modes.count();
    if (kept_modes_ == 0)
      throw InputError("Backend/Modal/Cutoff factor",
                       format_display(options_.cutoff_factor),
                       "a cut-off above the plate's lowest mode (no mode lies below it)");
    omega2_.resize(kept_modes_);
    for (int r = 0; r < kept_modes_; ++r)
      omega2_[r] = std::max(0.0, modes.eigenvalues_1_s2[r]);
  }

  // The heave and the static-correction vectors at `points` join the kept modes: B = [Phi Psi].
  void
  ModalPlate::add_augmentation(const PlateDescription          &plate,
                               const std::vector<SurfacePoint> &points)
  {
    const auto              start = stopwatch::now();
    const ModeSet          &modes = obtained_.modes;
    const DiscreteOperators o     = discrete_->discrete_operators();
    const long              n     = o.mass.rows();
    Eigen::MatrixXd         loads = Eigen::MatrixXd::Zero(n, static_cast<long>(points.size()));
    source_located_.reset(0, 0);
    source_->locate(points, source_located_);
    for (std::size_t j = 0; j < points.size(); ++j)
      if (source_located_.on_plate(j))
        {
          discrete_->point_weights(source_located_, j, weights_);
          for (std::size_t a = 0; a < weights_.nodes.size(); ++a)
            loads(weights_.nodes[a], static_cast<long>(j)) += weights_.value[a];
        }
    // On springs K is positive definite: the residual responses are then K^-1 b exactly
    // (the static compliance at the points is the full discretisation's); a free plate
    // needs the shift below zero, which leaves a relative error of sigma / omega_cut^2.
    const double              shift = plate.corner_stiffness_N_m > 0 ? 0.0 : mode_shift_1_s2(plate);
    const Eigen::VectorXd     ones  = Eigen::VectorXd::Ones(n);
    const AugmentationVectors aug =
      truncation_augmentation(o.mass, o.stiffness, modes.shapes, omega2_, loads, shift, ones);
    augmentation_s_     = stopwatch::seconds_since(start);
    static_points_list_ = points;
    // The heave is in the span unless the modes spanned it (then it was dropped).
    const Eigen::VectorXd heave_left =
      ones - modes.shapes * (modes.shapes.transpose() * (o.mass * ones));
    heave_added_ = std::sqrt(heave_left.dot(o.mass * heave_left) / ones.dot(o.mass * ones)) > 1e-8;
    const int extra = static_cast<int>(aug.shapes.cols());
    static_vectors_ = extra - (heave_added_ ? 1 : 0);

    const int N = kept_modes_ + extra;
    rows_.resize(n, N);
    rows_.leftCols(kept_modes_) = modes.shapes;
    if (extra > 0)
      rows_.rightCols(extra) = aug.shapes;
    Eigen::VectorXd all(N);
    all << omega2_, aug.omega2.cwiseMax(0.0);
    omega2_           = all;
    momentum_weights_ = rows_.transpose() * (o.mass * ones);
    // |w| <= sum_r |q_r| bound_r: the largest nodal value, twice (an interpolant between
    // nodes overshoots them by less than its Lebesgue constant, below 2 for p <= 4).
    amplitude_bound_ = 2 * rows_.cwiseAbs().colwise().maxCoeff().transpose();
  }

  // The corners' shapes (the dashpots' rank-4 term) and the smallest mass a point load sees
  // over a short time, 1 / max_x sum_r B_r(x)^2, over the corners and the load region (for
  // the coupling's step, time_step.h).
  void
  ModalPlate::read_supports_and_point_mass(const PlateDescription          &plate,
                                           const std::vector<SurfacePoint> &region)
  {
    const long                      N       = basis_size();
    const std::vector<SurfacePoint> corners = {{0, 0},
                                               {plate.length_x_m, 0},
                                               {0, plate.length_y_m},
                                               {plate.length_x_m, plate.length_y_m}};
    corner_shapes_.resize(4, N);
    double largest = 0;
    for (int c = 0; c < 4; ++c)
      {
        corner_shapes_.row(c) =
          Eigen::Map<const Eigen::RowVectorXd>(shapes_at(corners[c]).data(), N);
        largest = std::max(largest, corner_shapes_.row(c).squaredNorm());
      }
    for (const SurfacePoint &x : region)
      largest =
        std::max(largest, Eigen::Map<const Eigen::VectorXd>(shapes_at(x).data(), N).squaredNorm());
    point_mass_kg_ = 1 / largest;
    dashpot_N_s_m_ =
      plate.corner_damping_N_s_m - plate.stiffness_damping_s * plate.corner_stiffness_N_m;
  }

  std::vector<double>
  ModalPlate::shapes_at(const SurfacePoint &point) const
  {
    std::vector<double> out(3 * rows_.cols(), 0.0);
    evaluate(point, out.data(), rows_.cols());
    return out;
  }

  // B, dB/dx, dB/dy at a point: its nodes' rows of B, weighted by the source's shape
  // functions there.
  void
  ModalPlate::evaluate(const SurfacePoint &point, double *out, const long stride) const
  {
    const long N = rows_.cols();
    std::fill(out, out + 3 * stride, 0.0);
    // Located afresh (no hints from the last point): an entry's shapes depend on its centre
    // alone, so that load_state evaluates them again to the same bits.
    source_located_.reset(0, 0);
    source_->locate({point}, source_located_);
    ++shape_evaluations_;
    if (!source_located_.on_plate(0))
      return;
    discrete_->point_weights(source_located_, 0, weights_);
    Eigen::Map<Eigen::VectorXd> value(out, N), dx(out + stride, N), dy(out + 2 * stride, N);
    for (std::size_t a = 0; a < weights_.nodes.size(); ++a)
      {
        const auto row = rows_.row(weights_.nodes[a]).transpose();
        value += weights_.value[a] * row;
        dx += weights_.slope_x[a] * row;
        dy += weights_.slope_y[a] * row;
      }
  }

  // ------------------------------------------------------------------- the shape cache

  int
  ModalPlate::new_entry(const SurfacePoint &point) const
  {
    int e;
    if (free_entries_.empty() && static_cast<long>(entries_.size()) >= shape_pool_limit_)
      make_room_in_pool();
    if (!free_entries_.empty())
      {
        e = free_entries_.back();
        free_entries_.pop_back();
      }
    else
      {
        // Grown by doubling up to the limit, not past it (a vector's own growth would).
        const long pool = static_cast<long>(entries_.size());
        if (pool == static_cast<long>(entries_.capacity()))
          {
            const long room = std::min(std::max(64L, 2 * pool), shape_pool_limit_);
            entries_.reserve(room);
            shapes_.reserve(room);
          }
        e = static_cast<int>(entries_.size());
        entries_.emplace_back();
        shapes_.add_entry();
      }
    ShapeEntry &entry       = entries_[e];
    entry.x                 = point.x_m;
    entry.y                 = point.y_m;
    entry.cell              = discrete_->cell_around(point);
    entry.reach2_m2         = std::pow(reuse_radius_m(point), 2);
    entry.projection_window = entry.moment_window = -1;
    ++entry.generation;
    const long N = basis_size();
    evaluation_.resize(3 * N);
    evaluate(point, evaluation_.data(), N);
    shapes_.store(e, evaluation_.data(), N);
    return e;
  }

  double
  ModalPlate::reuse_radius_m(const SurfacePoint &point) const
  {
    // In a band (and within a radius of one) the blended surface bends over the band's
    // width, some 1 / face_blend_width times faster than in a cell, so an entry there
    // serves within a radius smaller by that factor (a particle at rest there reuses its
    // entry as round-off moves it; one that moves makes new ones). Every face counts (the
    // plate's edges too: no harm).
    const SurfaceBox cell = discrete_->cell_around(point);
    const double     wx = cell.x1_m - cell.x0_m, wy = cell.y1_m - cell.y0_m;
    const double     tx = (point.x_m - cell.x0_m) / wx, ty = (point.y_m - cell.y0_m) / wy;
    const double     mx = shape_tolerance_m_ / wx, my = shape_tolerance_m_ / wy;
    const bool       band = in_face_band(tx, 1, 3, mx) || in_face_band(ty, 1, 3, my);
    return band ? face_blend_width * shape_tolerance_m_ : shape_tolerance_m_;
  }

  void
  ModalPlate::evict_entries_unused_before(const long since) const
  {
    for (std::size_t e = 0; e < entries_.size(); ++e)
      if (entries_[e].last_used >= 0 && entries_[e].last_used < since)
        {
          entries_[e].last_used = -1; // free
          ++entries_[e].generation;
          free_entries_.push_back(static_cast<int>(e));
        }
  }

  void
  ModalPlate::make_room_in_pool() const
  {
    // The entries of this window and the last stay: a point located again in this window
    // may take its entry of the last one (locate()). A located point whose entry is freed
    // gets a new one when it is read (forwarded_entry()).
    evict_entries_unused_before(window_ - 1);
    const long pool = static_cast<long>(entries_.size());
    if (4 * static_cast<long>(free_entries_.size()) < pool)
      shape_pool_limit_ = 2 * pool; // new_entry() reserves up to it
  }

  double
  ModalPlate::shape_cache_bytes() const
  {
    return shapes_.bytes() + static_cast<double>(entries_.capacity() * sizeof(ShapeEntry));
  }

  double
  ModalPlate::memory_estimate_B(const std::size_t surface_points) const
  {
    const double entry = static_cast<double>(shapes_.entry_bytes() + sizeof(ShapeEntry));
    // The pool grows when more than 3/4 of it was used in two windows, at most 2 entries
    // per point, so to less than 2 x 8/3 entries per point.
    return std::max(shape_pool_budget_B, 6.0 * static_cast<double>(surface_points) * entry);
  }

  inline bool
  ModalPlate::reusable(const int e, const SurfacePoint &p) const
  {
    if (e < 0 || e >= static_cast<int>(entries_.size()))
      return false;
    const ShapeEntry &entry = entries_[e];
    const double      dx = p.x_m - entry.x, dy = p.y_m - entry.y;
    return entry.last_used >= 0 && dx * dx + dy * dy < entry.reach2_m2 && in_cell(entry.cell, p);
  }

  void
  ModalPlate::locate(const std::vector<SurfacePoint> &points, LocatedPoints &located) const
  {
    // The entries this set used last time, by position: a contact list keeps its order
    // from step to step, so point k usually finds its entry at k (or next to it).
    const long previous = located.indices_per_point() == 2 && located.values_per_point() == 2 ?
                            static_cast<long>(located.size()) :
                            0;
    previous_entries_.resize(previous);
    for (long k = 0; k < previous; ++k)
      previous_entries_[k] = located.on_plate(k) ? located.indices(k)[0] : -1;
    located.reset(2, 2);
    for (const SurfacePoint &p : points)
      {
        const bool inside = plate_.contains(p.x_m, p.y_m);
        const long k      = static_cast<long>(located.append(p, inside));
        if (!inside)
          continue;
        int e = k < previous ? previous_entries_[k] : -1;
        if (!reusable(e, p))
          {
            e = -1;
            for (const long at : {k + 1, k - 1, k + 2, k - 2})
              if (at >= 0 && at < previous && reusable(previous_entries_[at], p))
                {
                  e = previous_entries_[at];
                  break;
                }
            if (e < 0)
              e = new_entry(p);
          }
        ShapeEntry &entry     = entries_[e];
        entry.last_used       = window_;
        located.indices(k)[0] = e;
        located.indices(k)[1] = entry.generation;
        located.values(k)[0]  = p.x_m - entry.x;
        located.values(k)[1]  = p.y_m - entry.y;
      }
  }

  inline int
  ModalPlate::entry_of(const LocatedPoints &located,
                       const std::size_t    k,
                       double              &dx,
                       double              &dy) const
  {
    const int *index = located.indices(k);
    const int  e     = index[0];
    if (e < static_cast<int>(entries_.size()) && entries_[e].generation == index[1])
      {
        // As located (the offset is the entry's still).
        entries_[e].last_used = window_;
        dx = located.values(k)[0], dy = located.values(k)[1];
        return e;
      }
    return forwarded_entry(located, k, dx, dy);
  }

  int
  ModalPlate::forwarded_entry(const LocatedPoints &located,
                              const std::size_t    k,
                              double              &dx,
                              double              &dy) const
  {
    // Freed since it was located (a point located once and left unused for a while, as the
    // hammer's during settling): it gets a new entry, found again through `forwarded_`.
    const int      *index = located.indices(k);
    const long long stale = (static_cast<long long>(index[0]) << 32) | index[1];
    auto            it    = forwarded_.find(stale);
    if (it == forwarded_.end() || entries_[it->second.first].generation != it->second.second)
      {
        if (forwarded_.size() > 4096)
          forwarded_.clear();
        const int fresh = new_entry(located.point(k));
        it = forwarded_.insert_or_assign(stale, std::pair{fresh, entries_[fresh].generation}).first;
      }
    const int e           = it->second.first;
    entries_[e].last_used = window_;
    dx                    = located.point(k).x_m - entries_[e].x;
    dy                    = located.point(k).y_m - entries_[e].y;
    return e;
  }

  // The window's surface at an entry, as quadratics in the lead s (its SurfacePatch):
  //   value  B . q_n + s B . v_n + s^2 B . (v_n - v_{n-1}) / (2 Dt),
  //   slopes dB . q_n + s dB . (q_n - q_{n-1}) / Dt,
  // the value extrapolated as the `fem` plate extrapolates its nodes, the slopes (which only
  // tilt the contact's normal, by ~1e-4 here) to first order. Four products of length N per
  // entry and window: B . q_n, B . v_n, dB/dx . q_n, dB/dy . q_n; the window before's are
  // kept, and recomputed only for an entry that was not read then (or after a jump of the
  // state: prepare, solve_static; load_state restores the window's).
  inline const double *
  ModalPlate::entry_projection(const int e) const
  {
    const ShapeEntry &entry = entries_[e];
    return entry.projection_window == window_ ? entry.projection : project_entry(e);
  }

  const double *
  ModalPlate::project_entry(const int e) const
  {
    ShapeEntry &entry = entries_[e];
    double      before[3]; // B . v_{n-1}, dB/dx . q_{n-1}, dB/dy . q_{n-1}
    if (entry.projection_window == window_ - 1 && entry.projection_window >= continuous_since_)
      std::copy(entry.state_dots + 1, entry.state_dots + 4, before);
    else
      shapes_.products<3>(e, {0, 1, 2}, {3, 2, 2}, before);
    double *d = entry.state_dots; // B . q_n, B . v_n, dB/dx . q_n, dB/dy . q_n
    shapes_.products<4>(e, {0, 0, 1, 2}, {0, 1, 0, 0}, d);
    double *p = entry.projection;
    p[0] = d[0], p[1] = d[1], p[2] = (0.5 / dt_) * (d[1] - before[0]);
    p[3] = d[2], p[4] = (d[2] - before[1]) / dt_, p[5] = 0;
    p[6] = d[3], p[7] = (d[3] - before[2]) / dt_, p[8] = 0;
    entry.projection_window = window_;
    return p;
  }

  // ------------------------------------------------------------------- time stepping

  bool
  ModalPlate::lightly_damped(const PlateDescription &plate, const double omega)
  {
    const double zeta =
      (plate.mass_damping_1_s + plate.stiffness_damping_s * omega * omega) / (2 * omega);
    return omega > 0 && zeta < lightly_damped_ratio;
  }

  TimeStepNeeds
  ModalPlate::step_needs(const ModalOptions &options,
                         const double        frequency_band_Hz,
                         const double        point_mass_kg,
                         const double        fastest_lightly_damped)
  {
    TimeStepNeeds needs; // stable at any step
    needs.subcycles                 = true;
    needs.holds_load_over_step      = true;
    needs.extrapolates_surface      = true;
    needs.point_mass_kg             = point_mass_kg;
    needs.coupling_radians_per_step = coupling_radians_per_step;
    if (fastest_lightly_damped > 0)
      {
        needs.extrapolation_step_s = 1 / fastest_lightly_damped;
        needs.extrapolation_reason =
          "a basis vector at " + format_display(fastest_lightly_damped / (2 * M_PI)) +
          " Hz damped by less than " + format_display(lightly_damped_ratio) +
          " of critical, omega Dt <= 1";
      }
    if (options.time_step_s > 0)
      {
        needs.preferred_s           = options.time_step_s;
        needs.preferred_reason      = "Backend/Modal/Time step";
        needs.preferred_is_explicit = true;
      }
    else
      {
        needs.preferred_s = std::sqrt(24 * automatic_hold_error) / (2 * M_PI * frequency_band_Hz);
        needs.preferred_reason = "load hold error (omega dt)^2/24 of 1e-4 at the band";
      }
    return needs;
  }

  TimeStepNeeds
  ModalPlate::time_step_needs(const double frequency_band_Hz) const
  {
    // A contact reads the surface extrapolated over the plate step. A basis vector that
    // rings far faster than the step and is hardly damped makes that extrapolation pump
    // energy into the contacts (the paper's scene with xi = 0: 174 kHz static-correction
    // vectors at omega Dt = 3.5, a coupling defect as large as the input; 1.6e-5 of it at
    // omega Dt = 1.4): such vectors need omega Dt <= 1. Measured on that scene at
    // omega Dt = 3.5, the defect grows once their damping ratio falls below about 0.01
    // (xi = 1e-8: zeta 0.0055, defect 6e-3 of the input; 5e-8: 0.027, 1e-4); the paper's
    // xi gives them 0.077 and more.
    double fastest = 0;
    for (Eigen::Index j = 0; j < omega2_.size(); ++j)
      if (const double omega = std::sqrt(omega2_[j]); lightly_damped(plate_, omega))
        fastest = std::max(fastest, omega);
    return step_needs(options_, frequency_band_Hz, point_mass_kg_, fastest);
  }

  void
  ModalPlate::build_oscillators(const double extra_mass_damping_1_s)
  {
    const Eigen::VectorXd damping = (plate_.mass_damping_1_s + extra_mass_damping_1_s) +
                                    plate_.stiffness_damping_s * omega2_.array();
    Eigen::VectorXd q = oscillators_.displacement(), v = oscillators_.velocity();
    oscillators_ = ModalOscillators(omega2_, damping, corner_shapes_, dashpot_N_s_m_, dt_);
    oscillators_.set_momentum_weights(momentum_weights_);
    if (q.size() == omega2_.size())
      oscillators_.displacement() = q, oscillators_.velocity() = v;
  }

  void
  ModalPlate::start_at_rest(const RunPlan &plan)
  {
    if (!(plan.time_step_s > 0))
      throw std::invalid_argument("ModalPlate: the time step must be positive");
    dt_          = plan.time_step_s;
    oscillators_ = ModalOscillators();
    build_oscillators(plan.phases.empty() ? 0.0 : plan.phases.front().extra_mass_damping_1_s);
    q_before_.setZero(basis_size()), v_before_.setZero(basis_size()),
      v_older_.setZero(basis_size());
    start_new_history();
    reset_energy_accounts();
  }

  void
  ModalPlate::enter_phase(const std::size_t phase)
  {
    build_oscillators(plan().phases.at(phase).extra_mass_damping_1_s);
    reset_energy_accounts();
  }

  void
  ModalPlate::start_new_history()
  {
    // The entries' projections are of the state before: none is read again, nor used as
    // the window before's.
    ++window_;
    continuous_since_ = window_;
    refresh_window_state();
  }

  void
  ModalPlate::refresh_window_state()
  {
    height_bound_m_ = oscillators_.displacement().cwiseAbs().dot(amplitude_bound_);
    // q_n, v_n, q_{n-1}, v_{n-1}, as the entries' rows are held.
    shapes_.set_state(0, oscillators_.displacement());
    shapes_.set_state(1, oscillators_.velocity());
    shapes_.set_state(2, q_before_);
    shapes_.set_state(3, v_before_);
  }

  void
  ModalPlate::surface_patches(const LocatedPoints &located,
                              double /*lead_s: a patch covers the whole window*/,
                              std::vector<SurfacePatch> &patches) const
  {
    patches.resize(located.size());
    const double top = 0.5 * plate_.thickness_m;
    for (std::size_t k = 0; k < located.size(); ++k)
      {
        // The coefficients are in the lead from the window's start (lead_s = 0).
        SurfacePatch &patch = patches[k];
        patch               = SurfacePatch();
        patch.x_m           = located.point(k).x_m;
        patch.y_m           = located.point(k).y_m;
        if (!located.on_plate(k))
          {
            patch.height_m[0] = -std::numeric_limits<double>::infinity();
            continue;
          }
        double            dx, dy;
        const int         e     = entry_of(located, k, dx, dy);
        const ShapeEntry &entry = entries_[e];
        const double     *p     = entry_projection(e);
        // p[3 i + j]: value, x-slope, y-slope (i) as quadratics in the lead (j) at the
        // entry's centre; the value at the point is moved to first order by its offset.
        for (int j = 0; j < 3; ++j)
          {
            patch.height_m[j] = p[j] + dx * p[3 + j] + dy * p[6 + j];
            patch.slope_x[j]  = p[3 + j];
            patch.slope_y[j]  = p[6 + j];
          }
        patch.height_m[0] += top;
        patch.centre_x_m = entry.x, patch.centre_y_m = entry.y;
        patch.reach2_m2 = entry.reach2_m2;
        patch.cell      = entry.cell;
      }
  }

  void
  ModalPlate::surface(const LocatedPoints       &located,
                      const double               s,
                      std::vector<SurfaceState> &states) const
  {
    // As a patch reads it at its own point (surface_patches(); the contract suite holds
    // the two to round-off).
    states.resize(located.size());
    const double top = 0.5 * plate_.thickness_m;
    for (std::size_t k = 0; k < located.size(); ++k)
      {
        if (!located.on_plate(k))
          {
            states[k] = {-std::numeric_limits<double>::infinity(), 0, 0, 0};
            continue;
          }
        double        dx, dy;
        const double *p = entry_projection(entry_of(located, k, dx, dy));
        double        value[3];
        for (int j = 0; j < 3; ++j)
          value[j] = p[j] + dx * p[3 + j] + dy * p[6 + j];
        states[k] = window_surface_state(value, p + 3, p + 6, s, top);
      }
  }

  std::pair<double, double>
  ModalPlate::surface_height_range(const SurfaceBox &box) const
  {
    const double inf = std::numeric_limits<double>::infinity();
    if (box.x1_m < 0 || box.y1_m < 0 || box.x0_m > plate_.length_x_m ||
        box.y0_m > plate_.length_y_m)
      return {inf, -inf};
    const double top = 0.5 * plate_.thickness_m;
    return {top - height_bound_m_, top + height_bound_m_};
  }

  void
  ModalPlate::advance(const PlateLoads &loads)
  {
    // Each load adds its force moments (F, F dx, F dy) to its entry, by source; then each
    // loaded entry adds B F + dB/dx F dx + dB/dy F dy to the modal loads, once per window.
    loaded_entries_.clear(), hammer_entries_.clear();
    const LocatedPoints &where = loads.where();
    for (std::size_t k = 0; k < loads.size(); ++k)
      if (where.on_plate(k))
        {
          double    dx, dy;
          const int e = entry_of(where, k, dx, dy);
          double   *m = entries_[e].moments;
          if (entries_[e].moment_window != window_)
            {
              std::fill(m, m + 6, 0.0);
              entries_[e].moment_window = window_;
              loaded_entries_.push_back(e);
            }
          const double f      = loads.force_N(k);
          const bool   hammer = loads.source(k) == LoadSource::hammer;
          double      *own    = m + (hammer ? 3 : 0);
          if (hammer &&
              std::find(hammer_entries_.begin(), hammer_entries_.end(), e) == hammer_entries_.end())
            hammer_entries_.push_back(e);
          own[0] += f, own[1] += f * dx + loads.moment_x_N_m(k),
            own[2] += f * dy + loads.moment_y_N_m(k);
        }
    gather_load(loaded_entries_, 0, contact_load_);
    gather_load(hammer_entries_, 3, hammer_load_);
    v_older_    = v_before_;
    q_before_   = oscillators_.displacement();
    v_before_   = oscillators_.velocity();
    total_load_ = contact_load_ + hammer_load_;
    oscillators_.advance(total_load_);
    const Eigen::VectorXd &increment = oscillators_.increment();
    contact_work_ += contact_load_.dot(increment);
    hammer_work_ += hammer_load_.dot(increment);
    dissipated_ += oscillators_.modal_dissipation_J() + oscillators_.dashpot_dissipation_J();
    support_impulse_ += oscillators_.support_impulse_N_s();
    ++window_;
    if (window_ % entry_lifetime_steps == 0)
      evict_entries_unused_before(window_ - entry_lifetime_steps);
    refresh_window_state();
  }

  void
  ModalPlate::gather_load(const std::vector<int> &entries,
                          const int               first_moment,
                          Eigen::VectorXd        &load) const
  {
    // The sum over the entries of F B + F dx dB/dx + F dy dB/dy (their moments from
    // first_moment on: the contacts' or the hammer's) at the entry's centre: the loads at
    // their points to first order in their offsets.
    gather_moments_.resize(3 * entries.size());
    for (std::size_t k = 0; k < entries.size(); ++k)
      {
        const double *m = entries_[entries[k]].moments + first_moment;
        std::copy(m, m + 3, gather_moments_.data() + 3 * k);
      }
    shapes_.gather(entries, gather_moments_, load);
  }

  void
  ModalPlate::response(const LocatedPoints &located, std::vector<ResponseSample> &samples) const
  {
    samples.resize(located.size());
    for (std::size_t k = 0; k < located.size(); ++k)
      {
        samples[k] = {0, 0, 0};
        if (!located.on_plate(k))
          continue;
        double    dx, dy;
        const int e = entry_of(located, k, dx, dy);
        shapes_.combination(e, dx, dy, combination_);
        const Eigen::VectorXd &phi = combination_;
        samples[k]                 = {phi.dot(q_before_),
                                      phi.dot(v_before_),
                                      phi.dot(oscillators_.velocity() - v_older_) / (2 * dt_)};
      }
  }

  void
  ModalPlate::solve_static(const PlateLoads &loads)
  {
    if (!(plate_.corner_stiffness_N_m > 0))
      throw std::invalid_argument("ModalPlate: a free plate (no corner springs) has no static "
                                  "equilibrium under loads");
    const long      N = basis_size();
    Eigen::VectorXd p = Eigen::VectorXd::Zero(N);
    for (std::size_t k = 0; k < loads.size(); ++k)
      if (loads.where().on_plate(k))
        {
          double    dx, dy;
          const int e = entry_of(loads.where(), k, dx, dy);
          shapes_.combination(e, dx, dy, combination_);
          p += loads.force_N(k) * combination_;
        }
    // B^T K B is diagonal: q_r = p_r / omega_r^2.
    oscillators_.displacement() = p.cwiseQuotient(omega2_);
    oscillators_.velocity().setZero();
    q_before_ = oscillators_.displacement();
    v_before_.setZero(), v_older_.setZero();
    start_new_history();
    reset_energy_accounts();
  }

  // ------------------------------------------------------------------- accounts

  PlateEnergies
  ModalPlate::energies() const
  {
    const Eigen::VectorXd &q = oscillators_.displacement(), &v = oscillators_.velocity();
    PlateEnergies          e;
    e.kinetic_J      = 0.5 * v.squaredNorm();
    e.strain_J       = 0.5 * q.dot(omega2_.cwiseProduct(q));
    e.dissipated_J   = dissipated_;
    e.contact_work_J = contact_work_;
    e.hammer_work_J  = hammer_work_;
    return e;
  }

  double
  ModalPlate::static_correction_energy_J() const
  {
    // Every augmentation vector (the heave's remainder, 1e-3 of the heave on the paper's
    // springs, is mixed into them by the diagonalisation of K).
    const long             first = kept_modes_;
    const Eigen::VectorXd &q     = oscillators_.displacement();
    const long             count = basis_size() - first;
    return 0.5 * q.tail(count).dot(omega2_.tail(count).cwiseProduct(q.tail(count)));
  }

  PlateMomentum
  ModalPlate::momentum() const
  {
    return {momentum_weights_.dot(oscillators_.velocity()), support_impulse_};
  }

  void
  ModalPlate::reset_energy_accounts()
  {
    contact_work_ = hammer_work_ = dissipated_ = support_impulse_ = 0;
  }

  bool
  ModalPlate::state_is_sane() const
  {
    const double reach = oscillators_.displacement().cwiseAbs().dot(amplitude_bound_);
    return std::isfinite(oscillators_.velocity().sum()) &&
           reach < 10 * std::max(plate_.length_x_m, plate_.length_y_m);
  }

  void
  ModalPlate::make_state_non_finite()
  {
    oscillators_.displacement().setConstant(std::numeric_limits<double>::quiet_NaN());
    oscillators_.velocity().setConstant(std::numeric_limits<double>::quiet_NaN());
  }

  void
  ModalPlate::save_state(std::ostream &out) const
  {
    binary::write_tag(out, "modal");
    binary::write<int>(out, basis_size());
    binary::write(out, dt_);
    for (const double v : {contact_work_, hammer_work_, dissipated_, support_impulse_})
      binary::write(out, v);
    for (const Eigen::VectorXd *v : {&oscillators_.displacement(),
                                     &oscillators_.velocity(),
                                     &q_before_,
                                     &v_before_,
                                     &v_older_})
      binary::write_vector(out, *v);
    // The shape cache. A point's surface and load are its entry's shapes moved to first
    // order from the entry's centre (see the header), so they depend on where the entry was
    // made: a cache started afresh would read the surface under a particle at rest from an
    // entry at its present position instead of the one made when it landed, close but not
    // to the bit. The entries (centre, cell, generation, last use, the window's
    // projections and moments) and the bookkeeping are saved; the shapes are not (3N values
    // per entry): load_state evaluates them again at the entries' centres, as new_entry()
    // did, to the same bits.
    binary::write(out, window_);
    binary::write(out, continuous_since_);
    binary::write(out, shape_evaluations_);
    binary::write(out, shape_pool_limit_);
    binary::write_vector(out, entries_);
    binary::write_vector(out, free_entries_);
    std::vector<std::array<long long, 3>> forwarded;
    for (const auto &[stale, fresh] : forwarded_)
      forwarded.push_back({stale, fresh.first, fresh.second});
    // By key: the same bytes for the same map, whatever the hash table's order.
    std::sort(forwarded.begin(), forwarded.end());
    binary::write_vector(out, forwarded);
  }

  void
  ModalPlate::load_state(std::istream &in)
  {
    binary::expect_tag(in, "modal");
    if (binary::read<int>(in) != basis_size())
      throw std::runtime_error("modal state file: another basis");
    if (binary::read<double>(in) != dt_)
      throw std::runtime_error("modal state file: another time step");
    for (double *v : {&contact_work_, &hammer_work_, &dissipated_, &support_impulse_})
      *v = binary::read<double>(in);
    for (Eigen::VectorXd *v : {&oscillators_.displacement(),
                               &oscillators_.velocity(),
                               &q_before_,
                               &v_before_,
                               &v_older_})
      binary::read_vector(in, *v, basis_size());
    window_            = binary::read<long>(in);
    continuous_since_  = binary::read<long>(in);
    const long counted = binary::read<long>(in);
    shape_pool_limit_  = binary::read<long>(in);
    binary::read_vector(in, entries_);
    binary::read_vector(in, free_entries_);
    std::vector<std::array<long long, 3>> forwarded;
    binary::read_vector(in, forwarded);
    forwarded_.clear();
    for (const auto &[stale, entry, generation] : forwarded)
      forwarded_[stale] = {static_cast<int>(entry), static_cast<int>(generation)};
    const long N = basis_size();
    shapes_.reset(N, options_.double_shapes ? N : MixedPrecisionShapes::mixed_double_rows);
    evaluation_.resize(3 * N);
    for (std::size_t e = 0; e < entries_.size(); ++e)
      {
        shapes_.add_entry();
        evaluate({entries_[e].x, entries_[e].y}, evaluation_.data(), N);
        shapes_.store(static_cast<int>(e), evaluation_.data(), N);
      }
    shape_evaluations_ = counted;
    // The window goes on where it was: the entries' projections of it stay valid.
    refresh_window_state();
  }

  std::string
  ModalPlate::resolution() const
  {
    std::string text = std::to_string(kept_modes_) + " modes to " +
                       format_display(obtained_.modes.frequency_Hz(kept_modes_ - 1)) + " Hz, " +
                       std::to_string(basis_size()) + " basis vectors";
    if (options_.accuracy_target > 0)
      text += " (from Simulation/Accuracy = " + format_display(100 * options_.accuracy_target) +
              " %: cut-off " + format_display(options_.cutoff_factor) +
              " x the band, the truncation within " +
              format_display(100 * truncation_error(options_)) + " %, predicted)";
    if (options_.load_reach_Hz > 0)
      text += " (under the loads: cut-off " + format_display(options_.cutoff_factor) +
              " x the band, " + format_display(accuracy::modal_reach_cutoff) +
              " of the loads' reach of " + format_display(options_.load_reach_Hz) + " Hz)";
    if (options_.contact_reach_Hz > 0)
      text += " (under the loads: cut-off " + format_display(options_.cutoff_factor) +
              " x the band, " + format_display(accuracy::modal_contact_cutoff) +
              " of the contacts' reach 1 / t_c = " + format_display(options_.contact_reach_Hz) +
              " Hz)";
    if (options_.contact_reach_left_Hz > 0)
      text += " (the contacts' reach 1 / t_c = " + format_display(options_.contact_reach_left_Hz) +
              " Hz left above the cut-off: more than " +
              format_display(accuracy::modal_most_modes_for_contacts) + " modes below it)";
    return text + ", of " + source_->resolution();
  }

  void
  ModalPlate::describe(JsonWriter &json) const
  {
    const ModeSet &m = obtained_.modes;
    json.field("modal_source", source_->name());
    json.field("modal_discretisation", m.discretisation);
    json.field("modal_modes", kept_modes_);
    if (options_.modes == 0)
      json.field("modal_cutoff_Hz", options_.cutoff_factor * band_Hz_);
    json.field("modal_highest_kept_frequency_Hz", m.frequency_Hz(kept_modes_ - 1));
    json.field("modal_highest_basis_frequency_Hz", std::sqrt(omega2_.maxCoeff()) / (2 * M_PI));
    json.key("modal_kept_frequencies_Hz").begin_array();
    for (int r = 0; r < kept_modes_; ++r)
      json.value(m.frequency_Hz(r));
    json.end_array();
    json.field("modal_static_correction", options_.static_correction);
    if (options_.accuracy_target > 0)
      {
        json.key("modal_resolution_from_accuracy").begin_object();
        json.field("target", options_.accuracy_target);
        json.field("cutoff_factor", options_.cutoff_factor);
        json.field("predicted_truncation_error", truncation_error(options_));
        json.field("set",
                   "Backend/Modal/Cutoff factor, Backend/Modal/Static correction "
                   "(unless given); the source's mesh from the same target");
        json.field("model",
                   "eps_t = 0.0074 / c^2 with the static correction, with 0.2 of the target "
                   "(the source's mesh 0.8); c >= 1.5 (modal/modal_accuracy.h)");
        json.end_object();
      }
    json.field("modal_static_points", static_cast<long>(static_points_list_.size()));
    json.field("modal_shape_precision", std::string(options_.double_shapes ? "double" : "mixed"));
    json.field("modal_static_vectors", static_vectors_);
    json.field("modal_heave_vector", heave_added_);
    json.field("modal_basis_size", basis_size());
    json.field("modal_cache_file", obtained_.file);
    json.field("modal_cache_hit", obtained_.cache_hit);
    if (!obtained_.note.empty())
      json.field("modal_cache_note", obtained_.note);
    json.field("modal_mode_solve_s", obtained_.solve_s);
    if (!obtained_.solver.empty())
      json.field("modal_mode_solver", obtained_.solver);
    json.field("modal_augmentation_s", augmentation_s_);
    json.field("modal_plate_time_step_s", dt_);
    json.field("modal_integrator", "exact per mode under the step's load held constant");
    json.field("modal_shape_reuse_radius_m", shape_tolerance_m_);
    json.field("modal_shape_evaluations", shape_evaluations_);
    json.field("modal_shape_entries", static_cast<long>(entries_.size() - free_entries_.size()));
    json.field("modal_shape_entry_pool", static_cast<long>(entries_.size()));
    json.field("modal_shape_cache_bytes", shape_cache_bytes());
    json.field("modal_smallest_point_mass_kg", point_mass_kg_);
  }

} // namespace graindamp
