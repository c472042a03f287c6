#include "modal/modal_plate.h"

#include "modal/modal_accuracy.h"

#include "src/base/binary_io.h"
#include "src/base/errors.h"
#include "src/base/json_writer.h"
#include "src/base/parallel_blocks.h"
#include "src/base/parameters.h"
#include "src/base/text.h"
#include "src/plate/accuracy_models.h"
#include "src/plate/plate_registry.h"

#include <algorithm>
#include <cmath>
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
    // The coupling's oscillation on the basis's point mass is held to omega Dt <= 0.5, half
    // the `fem` plate's bound (time_step.h): on the paper's scene with a 2 mm plate a step
    // at omega Dt near 1 left a coupling defect larger than the input, at 0.5 a small one
    // (tests/test_modal_plate.cc runs that scene). The paper's 10 mm plate is bound by the
    // contacts' resolution either way.
    constexpr double coupling_radians_per_step = 0.5;
    // Below this damping ratio a basis vector counts as lightly damped (time_step_needs).
    constexpr double lightly_damped_ratio = 0.02;
    // The surface read at located points, each from its entry's projection (tens of
    // flops): in parallel from where a second thread pays.
    constexpr parallel::Blocks point_blocks{256, 2048};
  } // namespace

  std::unique_ptr<PlateModel>
  ModalPlate::make_source(const ParameterSection &own,
                          const PlateDescription &plate,
                          const ModellingNeeds   &needs)
  {
    refuse_a_band_beyond_the_mode_limit(own, plate, needs);
    const std::string name  = own.get("Source");
    const auto       &entry = PlateRegistry::instance().find(name, own.path("Source"));
    return entry.create(own.sibling(entry.traits.subsection), plate, source_needs(own, needs));
  }

  void
  ModalPlate::refuse_a_band_beyond_the_mode_limit(const ParameterSection &own,
                                                  const PlateDescription &plate,
                                                  const ModellingNeeds   &needs)
  {
    const ModalOptions options = options_for(own, plate, needs);
    ModeRequest        request;
    request.count     = options.modes;
    request.cutoff_Hz = options.cutoff_factor * needs.frequency_band_Hz;
    refuse_more_modes_than_computable(plate, request, options.cutoff_factor);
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

  ModalPlate::ModalPlate(const ParameterSection &own,
                         const PlateDescription &plate,
                         const ModellingNeeds   &needs)
    : ModalPlate(make_source(own, plate, needs), plate, needs, options_for(own, plate, needs))
  {}

  PlateTraits
  ModalPlate::traits_with_source(const PlateModel &source)
  {
    PlateTraits t      = traits();
    t.thin_plate_model = source.traits().thin_plate_model; // its modes are the source's
    return t;
  }

  ModalPlate::ModalPlate(std::unique_ptr<PlateModel> source,
                         const PlateDescription     &plate,
                         const ModellingNeeds       &needs,
                         const ModalOptions         &options)
    : PlateModel(traits_with_source(*source))
    , plate_(plate)
    , options_(options)
    , band_Hz_(needs.frequency_band_Hz)
    , basis_(std::move(source), plate, needs, options)
    , cache_(basis_,
             options.double_shapes,
             uses_nodal_fields(options, static_cast<long>(basis_.nodal_rows().rows())))
  {
    const long N = basis_size();
    contact_load_.setZero(N), hammer_load_.setZero(N);
    q_before_.setZero(N), v_before_.setZero(N), v_older_.setZero(N);
  }

  double
  ModalPlate::memory_estimate_B(const std::size_t surface_points) const
  {
    return cache_.memory_estimate_B(surface_points);
  }

  void
  ModalPlate::locate(const std::vector<SurfacePoint> &points, LocatedPoints &located) const
  {
    cache_.locate(points, located);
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
    // energy into the contacts (on the paper's scene with xi = 0 the static-correction
    // vectors, at omega Dt well above 1, gave a coupling defect as large as the input):
    // such vectors need omega Dt <= 1. Above a damping ratio of about 0.01 the defect
    // stays small; the paper's xi gives these vectors several times that.
    double fastest = 0;
    for (Eigen::Index j = 0; j < basis_.omega2().size(); ++j)
      if (const double omega = std::sqrt(basis_.omega2()[j]); lightly_damped(plate_, omega))
        fastest = std::max(fastest, omega);
    return step_needs(options_, frequency_band_Hz, basis_.point_mass_kg(), fastest);
  }

  void
  ModalPlate::build_oscillators(const double extra_mass_damping_1_s)
  {
    const Eigen::VectorXd damping = (plate_.mass_damping_1_s + extra_mass_damping_1_s) +
                                    plate_.stiffness_damping_s * basis_.omega2().array();
    Eigen::VectorXd q = oscillators_.displacement(), v = oscillators_.velocity();
    oscillators_ = ModalOscillators(
      basis_.omega2(), damping, basis_.corner_shapes(), basis_.dashpot_N_s_m(), dt_);
    oscillators_.set_momentum_weights(basis_.momentum_weights());
    if (q.size() == basis_.omega2().size())
      oscillators_.displacement() = q, oscillators_.velocity() = v;
  }

  void
  ModalPlate::start_at_rest(const RunPlan &plan)
  {
    if (!(plan.time_step_s > 0))
      throw std::invalid_argument("ModalPlate: the time step must be positive");
    dt_ = plan.time_step_s;
    cache_.set_time_step(dt_);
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
    cache_.start_new_history();
    refresh_window_state();
  }

  void
  ModalPlate::refresh_window_state()
  {
    height_bound_m_ = oscillators_.displacement().cwiseAbs().dot(basis_.amplitude_bound());
    cache_.set_window_state(oscillators_.displacement(),
                            oscillators_.velocity(),
                            q_before_,
                            v_before_);
  }

  void
  ModalPlate::surface_patches(const LocatedPoints &located,
                              double /*lead_s: a patch covers the whole window*/,
                              std::vector<SurfacePatch> &patches) const
  {
    patches.resize(located.size());
    const double top = 0.5 * plate_.thickness_m;
    find_entries(located);
    parallel::for_blocks(located.size(), point_blocks, [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k < end; ++k)
        patches[k] = patch_at(located, k, top);
    });
  }

  const double *
  ModalPlate::value_at_point(const std::size_t k, double value[3]) const
  {
    // p[3 i + j]: value, x-slope, y-slope (i) as quadratics in the lead (j) at the entry's
    // centre; the value at the point is moved to first order by its offset.
    const double *p  = cache_.projection(point_entries_.entry[k]);
    const double  dx = point_entries_.offset[2 * k], dy = point_entries_.offset[2 * k + 1];
    for (int j = 0; j < 3; ++j)
      value[j] = p[j] + dx * p[3 + j] + dy * p[6 + j];
    return p;
  }

  SurfacePatch
  ModalPlate::patch_at(const LocatedPoints &located, const std::size_t k, const double top) const
  {
    // The coefficients are in the lead from the window's start (lead_s = 0).
    SurfacePatch patch;
    patch.x_m = located.point(k).x_m;
    patch.y_m = located.point(k).y_m;
    if (!located.on_plate(k))
      {
        patch.height_m[0] = -std::numeric_limits<double>::infinity();
        return patch;
      }
    const ModalShapeCache::Entry &entry = cache_.entry(point_entries_.entry[k]);
    const double                 *p     = value_at_point(k, patch.height_m);
    for (int j = 0; j < 3; ++j)
      {
        patch.slope_x[j] = p[3 + j];
        patch.slope_y[j] = p[6 + j];
      }
    patch.height_m[0] += top;
    patch.centre_x_m = entry.x, patch.centre_y_m = entry.y;
    patch.reach2_m2 = entry.reach2_m2;
    patch.cell      = entry.cell;
    return patch;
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
    find_entries(located);
    parallel::for_blocks(located.size(), point_blocks, [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k < end; ++k)
        {
          if (!located.on_plate(k))
            {
              states[k] = {-std::numeric_limits<double>::infinity(), 0, 0, 0};
              continue;
            }
          double        value[3];
          const double *p = value_at_point(k, value);
          states[k]       = window_surface_state(value, p + 3, p + 6, s, top);
        }
    });
  }

  void
  ModalPlate::find_entries(const LocatedPoints &located) const
  {
    // Each point's entry and offset (the cache may make entries: one thread), then the
    // window's projections of them all at once (in parallel).
    PointEntries &points = point_entries_;
    points.entry.resize(located.size());
    points.offset.resize(2 * located.size());
    points.on_plate.clear();
    for (std::size_t k = 0; k < located.size(); ++k)
      {
        points.entry[k] = -1;
        if (!located.on_plate(k))
          continue;
        points.entry[k] =
          cache_.entry_of(located, k, points.offset[2 * k], points.offset[2 * k + 1]);
        points.on_plate.push_back(points.entry[k]);
      }
    cache_.project_window(points.on_plate);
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
    cache_.begin_loads();
    const LocatedPoints &where = loads.where();
    for (std::size_t k = 0; k < loads.size(); ++k)
      if (where.on_plate(k))
        cache_.add_load(where,
                        k,
                        loads.force_N(k),
                        loads.moment_x_N_m(k),
                        loads.moment_y_N_m(k),
                        loads.source(k) == LoadSource::hammer);
    cache_.gather_loads(contact_load_, hammer_load_);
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
    cache_.next_window();
    refresh_window_state();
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
        const int e = cache_.entry_of(located, k, dx, dy);
        cache_.combination(e, dx, dy, combination_);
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
          const int e = cache_.entry_of(loads.where(), k, dx, dy);
          cache_.combination(e, dx, dy, combination_);
          p += loads.force_N(k) * combination_;
        }
    // B^T K B is diagonal: q_r = p_r / omega_r^2.
    oscillators_.displacement() = p.cwiseQuotient(basis_.omega2());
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
    e.strain_J       = 0.5 * q.dot(basis_.omega2().cwiseProduct(q));
    e.dissipated_J   = dissipated_;
    e.contact_work_J = contact_work_;
    e.hammer_work_J  = hammer_work_;
    return e;
  }

  double
  ModalPlate::static_correction_energy_J() const
  {
    // Every augmentation vector (the heave's remainder, small on springs, is mixed into
    // them by the diagonalisation of K).
    const long             first = basis_.kept_modes();
    const Eigen::VectorXd &q     = oscillators_.displacement();
    const long             count = basis_size() - first;
    return 0.5 * q.tail(count).dot(basis_.omega2().tail(count).cwiseProduct(q.tail(count)));
  }

  PlateMomentum
  ModalPlate::momentum() const
  {
    return {basis_.momentum_weights().dot(oscillators_.velocity()), support_impulse_};
  }

  void
  ModalPlate::reset_energy_accounts()
  {
    contact_work_ = hammer_work_ = dissipated_ = support_impulse_ = 0;
  }

  bool
  ModalPlate::state_is_sane() const
  {
    const double reach = oscillators_.displacement().cwiseAbs().dot(basis_.amplitude_bound());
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
    // order from the entry's centre (shape_cache.h), so they depend on where the entry was
    // made: a cache started afresh would read the surface under a particle at rest from an
    // entry at its present position instead of the one made when it landed, close but not
    // to the bit. The cache saves its entries and bookkeeping, not their shapes.
    cache_.save(out, basis_.evaluations());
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
    basis_.restore_evaluations(cache_.load(in));
    // The window goes on where it was: the entries' projections of it stay valid.
    refresh_window_state();
  }

  std::string
  ModalPlate::resolution() const
  {
    std::string text =
      std::to_string(basis_.kept_modes()) + " modes to " +
      format_display(basis_.mode_source().modes.frequency_Hz(basis_.kept_modes() - 1)) + " Hz, " +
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
    if (cache_.nodal_fields())
      text += " (the contact points read through the basis's nodal fields: Shape evaluation)";
    return text + ", of " + basis_.source().resolution();
  }

  void
  ModalPlate::describe(JsonWriter &json) const
  {
    const ModeSet &m = basis_.mode_source().modes;
    json.field("modal_source", basis_.source().name());
    json.field("modal_discretisation", m.discretisation);
    json.field("modal_modes", basis_.kept_modes());
    if (options_.modes == 0)
      json.field("modal_cutoff_Hz", options_.cutoff_factor * band_Hz_);
    json.field("modal_highest_kept_frequency_Hz", m.frequency_Hz(basis_.kept_modes() - 1));
    json.field("modal_highest_basis_frequency_Hz",
               std::sqrt(basis_.omega2().maxCoeff()) / (2 * M_PI));
    json.key("modal_kept_frequencies_Hz").begin_array();
    for (int r = 0; r < basis_.kept_modes(); ++r)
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
    json.field("modal_static_points", static_cast<long>(basis_.static_points().size()));
    json.field("modal_shape_evaluation",
               std::string(cache_.nodal_fields() ? "nodal fields" : "cached rows"));
    json.field("modal_shape_precision",
               std::string(options_.double_shapes || cache_.nodal_fields() ? "double" : "mixed"));
    json.field("modal_static_vectors", basis_.static_vectors());
    json.field("modal_heave_vector", basis_.heave_added());
    json.field("modal_basis_size", basis_size());
    json.field("modal_cache_file", basis_.mode_source().file);
    json.field("modal_cache_hit", basis_.mode_source().cache_hit);
    if (!basis_.mode_source().note.empty())
      json.field("modal_cache_note", basis_.mode_source().note);
    json.field("modal_mode_solve_s", basis_.mode_source().solve_s);
    if (!basis_.mode_source().solver.empty())
      json.field("modal_mode_solver", basis_.mode_source().solver);
    json.field("modal_augmentation_s", basis_.augmentation_s());
    json.field("modal_plate_time_step_s", dt_);
    json.field("modal_integrator", "exact per mode under the step's load held constant");
    json.field("modal_shape_reuse_radius_m", cache_.tolerance_m());
    json.field("modal_shape_evaluations", basis_.evaluations());
    json.field("modal_shape_entries", cache_.live_entries());
    json.field("modal_shape_entry_pool", cache_.pool());
    json.field("modal_shape_cache_bytes", shape_cache_bytes());
    json.field("modal_smallest_point_mass_kg", basis_.point_mass_kg());
  }

} // namespace graindamp
