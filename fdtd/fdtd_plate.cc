#include "fdtd/fdtd_plate.h"

#include "fdtd/fdtd_accuracy.h"
#include "fdtd/fdtd_grid_sizing.h"

#include "src/base/binary_io.h"
#include "src/base/errors.h"
#include "src/base/json_writer.h"
#include "src/base/text.h"
#include "src/base/threads.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace graindamp
{
  FdtdPlate::FdtdPlate(const ParameterSection &own,
                       const PlateDescription &plate,
                       const ModellingNeeds   &needs)
    : FdtdPlate(plate, feasible_spacing(own, plate, needs))
  {
    accuracy_target_ = own.was_set("Grid spacing") ? 0.0 : needs.accuracy;
    if (!own.was_set("Grid spacing") &&
        accuracy::fdtd_spacing_under_loads_m(plate, needs.load_reach_Hz) <
          fdtd_grid::spacing_without_loads(own, plate, needs))
      load_reach_Hz_ = needs.load_reach_Hz;
    if (accuracy_target_ > 0)
      predicted_error_ = accuracy::fdtd_error(plate,
                                              needs.frequency_band_Hz,
                                              std::max(grid_.spacing_x(), grid_.spacing_y()));
  }

  double
  FdtdPlate::feasible_spacing(const ParameterSection &own,
                              const PlateDescription &plate,
                              const ModellingNeeds   &needs)
  {
    return fdtd_grid::feasible_spacing(own, plate, needs);
  }

  FdtdPlate::FdtdPlate(const PlateDescription &plate, const double spacing)
    : PlateModel(traits())
    , plate_(plate)
    , grid_(plate,
            fdtd_grid::intervals(plate.length_x_m, spacing),
            fdtd_grid::intervals(plate.length_y_m, spacing))
    , scheme_(grid_)
    , reader_(plate_, grid_)
  {
    // The stable step of the header: k^2 lambda_b + 2 xi k lambda_b <= 4 (the springs,
    // stepped implicitly, do not enter it).
    lambda_bending_max_ = grid_.largest_eigenvalue(grid_.bending_stiffness());
    stable_step_        = stable_step_s(lambda_bending_max_, plate.stiffness_damping_s);
    force_.assign(scheme_.layout().padded_size, 0.0);
  }

  double
  FdtdPlate::stable_step_s(const double lambda, const double stiffness_damping_s)
  {
    return fdtd_grid::stable_step_s(lambda, stiffness_damping_s);
  }

  int
  FdtdPlate::grid_intervals(const double length_m, const double spacing_m)
  {
    return fdtd_grid::intervals(length_m, spacing_m);
  }

  void
  FdtdPlate::declare_parameters(const ParameterSection &own)
  {
    own.declare("Grid spacing",
                "0.005",
                ValueSpec::positive("m", 1),
                "Node spacing of the FDTD grid (adjusted to divide each side evenly; at least "
                "4 intervals per side).");
  }

  TimeStepNeeds
  FdtdPlate::time_step_needs(const double) const
  {
    TimeStepNeeds needs;
    needs.stable_s = stable_step_;
    // The xi term shrinks the step like h^4 on fine grids (h^2 without it).
    const double undamped   = 2 / std::sqrt(lambda_bending_max_);
    needs.undamped_stable_s = undamped;
    if (stable_step_ < 0.9 * undamped)
      needs.stable_reason = "stiffness damping (Plate/Stiffness damping = " +
                            format_display(plate_.stiffness_damping_s) + " s) shortens it from " +
                            format_display(undamped) + " s";
    return needs;
  }

  void
  FdtdPlate::enter_phase(const std::size_t phase)
  {
    set_settling_damping(plan().phases.at(phase).extra_mass_damping_1_s);
    reset_energy_accounts();
  }

  void
  FdtdPlate::start_at_rest(const RunPlan &plan)
  {
    const double dt         = plan.time_step_s;
    const double start_time = plan.phases.empty() ? 0.0 : plan.phases.front().start_time_s;
    if (!(dt > 0 && dt <= stable_step_))
      throw std::invalid_argument("FdtdPlate: time step " + format_number(dt) +
                                  " s is not in (0, " + format_number(stable_step_) + "]");
    dt_         = dt;
    start_time_ = start_time;
    steps_      = 0;
    scheme_.start_at_rest(plate_.stiffness_damping_s / dt);
    update_coefficients();
    reset_energy_accounts();
  }

  void
  FdtdPlate::set_settling_damping(const double mass_damping)
  {
    settling_damping_ = mass_damping;
    update_coefficients();
  }

  void
  FdtdPlate::update_coefficients()
  {
    // The dashpots' telescoped impulse so far, with the old c, before c changes.
    if (scheme_.has_coefficients())
      closed_drag_impulse_ -= scheme_.drag_half_sum() - drag_half_sum_at_start_;
    scheme_.set_coefficients(plate_, dt_, settling_damping_);
    drag_half_sum_at_start_ = scheme_.drag_half_sum();
  }

  void
  FdtdPlate::set_displacement(const std::vector<double> &now, const std::vector<double> &before)
  {
    scheme_.set_levels(now, before);
    reset_energy_accounts();
  }

  std::vector<double>
  FdtdPlate::displacement() const
  {
    const Eigen::VectorXd w = scheme_.unpadded(scheme_.current());
    return std::vector<double>(w.data(), w.data() + w.size());
  }

  // ------------------------------------------------------------------- stepping

  void
  FdtdPlate::advance(const PlateLoads &loads)
  {
    FdtdSurfaceReader::spread_loads(loads, force_, loaded_, load_shares_);
    const double loss = scheme_.update(force_.data(), loaded_);
    account_load_work(loads);
    loaded_.clear(), load_shares_.clear();
    scheme_.subtract_spring_impulse(plate_.corner_stiffness_N_m, dt_, spring_impulse_);
    dissipated_ += loss;
    scheme_.rotate();
    ++steps_;
  }

  void
  FdtdPlate::account_load_work(const PlateLoads &loads)
  {
    // Before the levels rotate: next() = w^{n+1}, previous() = w^{n-1}.
    // The shares spread_loads listed, load by load in its order.
    const LocatedPoints &where = loads.where();
    const double *const up = scheme_.next().data(), *const down = scheme_.previous().data();
    std::size_t m = 0;
    for (std::size_t k = 0; k < loads.size(); ++k)
      if (where.on_plate(k))
        {
          double work = 0;
          for (int c = 0; c < FdtdSurfaceReader::located_count(where.values(k)); ++c, ++m)
            {
              const int node = loaded_[m];
              work += load_shares_[m] * 0.5 * (up[node] - down[node]);
            }
          (loads.source(k) == LoadSource::hammer ? hammer_work_ : contact_work_) += work;
        }
  }

  void
  FdtdPlate::solve_static(const PlateLoads &loads)
  {
    if (!(plate_.corner_stiffness_N_m > 0))
      throw std::invalid_argument("FdtdPlate: a free plate (no corner springs) has no static "
                                  "equilibrium under loads");
    FdtdSurfaceReader::spread_loads(loads, force_, loaded_, load_shares_);
    Eigen::VectorXd f = scheme_.unpadded(force_);
    std::fill(force_.begin(), force_.end(), 0.0);
    loaded_.clear(), load_shares_.clear();
    const Eigen::SparseMatrix<double>                  K = grid_.stiffness();
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> cholesky(K);
    if (cholesky.info() != Eigen::Success)
      throw std::runtime_error("FdtdPlate: the factorisation of K failed");
    const Eigen::VectorXd     w = cholesky.solve(f);
    const std::vector<double> level(w.data(), w.data() + w.size());
    set_displacement(level, level);
  }

  // ------------------------------------------------------------------- reading

  void
  FdtdPlate::locate(const std::vector<SurfacePoint> &points, LocatedPoints &located) const
  {
    reader_.locate(points, located);
  }

  void
  FdtdPlate::surface(const LocatedPoints       &located,
                     const double               lead_s,
                     std::vector<SurfaceState> &states) const
  {
    reader_.surface(
      located, lead_s, states, scheme_.current(), scheme_.previous(), scheme_.spare(), dt_);
  }

  void
  FdtdPlate::response(const LocatedPoints &located, std::vector<ResponseSample> &samples) const
  {
    // After a step: previous() = w^n, current() = w^{n+1}, spare() = w^{n-1}.
    reader_.response(located, samples, scheme_.previous(), scheme_.current(), scheme_.spare(), dt_);
  }

  std::pair<double, double>
  FdtdPlate::surface_height_range(const SurfaceBox &box) const
  {
    return reader_.surface_height_range(box, scheme_.current());
  }

  void
  FdtdPlate::read_field(const LocatedPoints &located,
                        const double        *nodal,
                        std::vector<double> &value,
                        std::vector<double> &slope_x,
                        std::vector<double> &slope_y) const
  {
    reader_.read_field(located, nodal, value, slope_x, slope_y);
  }

  void
  FdtdPlate::point_weights(const LocatedPoints &located,
                           const std::size_t    k,
                           PointWeights        &weights) const
  {
    reader_.point_weights(located, k, weights);
  }

  SurfaceBox
  FdtdPlate::cell_around(const SurfacePoint &point) const
  {
    return reader_.cell_around(point);
  }

  double
  FdtdPlate::step_cost_s(const std::size_t nodes)
  {
    const bool parallel = nodes >= FdtdScheme::interior_parallel_nodes;
    return step_cost_per_node_s * static_cast<double>(nodes) *
           threads::time_factor(parallel ? parallel_share : 0.0);
  }

  // ------------------------------------------------------------------ energies

  PlateEnergies
  FdtdPlate::energies() const
  {
    // After a step, current_ = w^{n+1} and previous_ = w^n: the energy at t_{n+1/2}.
    const Eigen::VectorXd up   = scheme_.unpadded(scheme_.current()),
                          wn   = scheme_.unpadded(scheme_.previous());
    const double *__restrict m = grid_.mass().data();
    const double kinetic =
      0.5 *
      parallel::sum_blocks<double>(static_cast<std::size_t>(up.size()),
                                   energy_blocks,
                                   [&](std::size_t begin, std::size_t end) {
                                     double sum = 0;
                                     for (std::size_t n = begin; n < end; ++n)
                                       sum += m[n] * (up[n] - wn[n]) * (up[n] - wn[n]);
                                     return sum;
                                   }) /
      (dt_ * dt_);
    // The bending part 1/2 <K_b w^{n+1}, w^n>, the springs' 1/2 s ((w^{n+1} + w^n) / 2)^2.
    // K_b annihilates the rigid motions a + b x + c y (their second differences vanish), so
    // they are taken out of both levels first: under a heavy particle the plate's deflection
    // is mostly its bounce on the springs, and K_b's terms on it, some 1e13 N/m^3 times 2 mm
    // at every node, would cancel to round-off of the order of the energy a resting
    // sphere's creep moves; the sum is in long double.
    double potential = 0.5 * bending_product(without_rigid_motion(up), without_rigid_motion(wn));
    for (const int corner : grid_.corners())
      {
        const double mean = 0.5 * (up[corner] + wn[corner]);
        potential += 0.5 * plate_.corner_stiffness_N_m * mean * mean;
      }
    PlateEnergies e;
    e.kinetic_J = kinetic;
    e.strain_J  = potential;
    // The losses summed step by step; by the scheme's energy identity (see the header) they
    // equal the loads' work minus the change of H, to round-off, when the update is right.
    e.dissipated_J   = dissipated_;
    e.contact_work_J = contact_work_;
    e.hammer_work_J  = hammer_work_;
    return e;
  }

  Eigen::VectorXd
  FdtdPlate::without_rigid_motion(const Eigen::VectorXd &w) const
  {
    // The least-squares plane a + b x + c y through the nodal values, in coordinates
    // centred on the grid (the normal equations are then diagonal for a uniform grid).
    const int         nx = grid_.nodes_x(), ny = grid_.nodes_y();
    const std::size_t nodes = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
    const auto        x_of  = [&](const std::size_t n) { return n % nx - 0.5 * (nx - 1); };
    const auto        y_of  = [&](const std::size_t n) { return n / nx - 0.5 * (ny - 1); };
    using MomentSums        = parallel::Sums<5, long double>;
    const MomentSums sums   = parallel::sum_blocks<MomentSums>(
      nodes, energy_blocks, [&](std::size_t begin, std::size_t end) {
        MomentSums part;
        for (std::size_t n = begin; n < end; ++n)
          {
            const double      x = x_of(n), y = y_of(n);
            const long double v = w[static_cast<Eigen::Index>(n)];
            part.value[0] += v, part.value[1] += v * x, part.value[2] += v * y;
            part.value[3] += x * x, part.value[4] += y * y;
          }
        return part;
      });
    const double a = static_cast<double>(sums[0] / (nx * ny)),
                 b = static_cast<double>(sums[1] / sums[3]),
                 c = static_cast<double>(sums[2] / sums[4]);
    Eigen::VectorXd out(w.size());
    parallel::for_blocks(nodes, energy_blocks, [&](std::size_t begin, std::size_t end) {
      for (std::size_t n = begin; n < end; ++n)
        out[static_cast<Eigen::Index>(n)] =
          w[static_cast<Eigen::Index>(n)] - (a + b * x_of(n) + c * y_of(n));
    });
    return out;
  }

  double
  FdtdPlate::bending_product(const Eigen::VectorXd &u, const Eigen::VectorXd &v) const
  {
    // <u, K v> by K's columns in blocks, in long double.
    const auto &k   = grid_.bending_stiffness();
    using Matrix    = std::decay_t<decltype(k)>;
    const auto part = [&](const std::size_t begin, const std::size_t end) {
      long double sum = 0;
      for (std::size_t j = begin; j < end; ++j)
        for (typename Matrix::InnerIterator it(k, static_cast<Eigen::Index>(j)); it; ++it)
          sum += static_cast<long double>(u[it.row()]) * it.value() * v[it.col()];
      return sum;
    };
    return static_cast<double>(parallel::sum_blocks<long double>(
      static_cast<std::size_t>(k.outerSize()), energy_blocks, part));
  }

  PlateMomentum
  FdtdPlate::momentum() const
  {
    // sum m (w^{n+1} - w^n) / k after the last step.
    const Eigen::Map<const Eigen::VectorXd> m(grid_.mass().data(), grid_.size());
    PlateMomentum                           result;
    result.momentum_N_s =
      m.dot(scheme_.unpadded(scheme_.current()) - scheme_.unpadded(scheme_.previous())) / dt_;
    result.support_impulse_N_s =
      spring_impulse_ + closed_drag_impulse_ - (scheme_.drag_half_sum() - drag_half_sum_at_start_);
    return result;
  }

  void
  FdtdPlate::reset_energy_accounts()
  {
    contact_work_ = hammer_work_ = dissipated_ = 0;
    spring_impulse_ = closed_drag_impulse_ = 0;
    drag_half_sum_at_start_ = scheme_.has_coefficients() ? scheme_.drag_half_sum() : 0.0;
  }

  bool
  FdtdPlate::state_is_sane() const
  {
    const double bound = 10 * std::max(plate_.length_x_m, plate_.length_y_m);
    for (const double w : scheme_.current())
      if (!(std::abs(w) < bound))
        return false;
    return true;
  }

  void
  FdtdPlate::make_state_non_finite()
  {
    NodalArray &w = scheme_.current();
    std::fill(w.begin(), w.end(), std::numeric_limits<double>::quiet_NaN());
  }

  void
  FdtdPlate::save_state(std::ostream &out) const
  {
    binary::write_tag(out, "fdtd");
    binary::write<int>(out, grid_.size());
    for (const double v : {dt_,
                           start_time_,
                           settling_damping_,
                           contact_work_,
                           hammer_work_,
                           dissipated_,
                           spring_impulse_,
                           closed_drag_impulse_,
                           drag_half_sum_at_start_})
      binary::write(out, v);
    binary::write(out, steps_);
    scheme_.save(out);
  }

  void
  FdtdPlate::load_state(std::istream &in)
  {
    binary::expect_tag(in, "fdtd");
    if (binary::read<int>(in) != grid_.size())
      throw std::runtime_error("fdtd state file: another grid");
    const double dt = binary::read<double>(in);
    if (dt != dt_)
      throw std::runtime_error("fdtd state file: another time step");
    for (double *v : {&start_time_,
                      &settling_damping_,
                      &contact_work_,
                      &hammer_work_,
                      &dissipated_,
                      &spring_impulse_,
                      &closed_drag_impulse_,
                      &drag_half_sum_at_start_})
      *v = binary::read<double>(in);
    steps_ = binary::read<long>(in);
    scheme_.load(in);
    const double closed = closed_drag_impulse_, start = drag_half_sum_at_start_;
    update_coefficients();
    closed_drag_impulse_ = closed, drag_half_sum_at_start_ = start;
  }

  std::string
  FdtdPlate::resolution() const
  {
    std::string text = "grid " + std::to_string(grid_.nodes_x()) + " x " +
                       std::to_string(grid_.nodes_y()) + " nodes, spacing " +
                       format_display(grid_.spacing_x()) + " m";
    if (accuracy_target_ > 0)
      text += " (from Simulation/Accuracy = " + format_display(100 * accuracy_target_) +
              " %: the modes up to the band within " + format_display(100 * predicted_error_) +
              " %, predicted)";
    if (load_reach_Hz_ > 0)
      text += " (under the loads: at most " +
              format_display(accuracy::fdtd_spacing_under_loads_m(plate_, load_reach_Hz_)) +
              " m, a " + format_display(accuracy::fdtd_points_per_reach_wavelength) +
              "th of the bending wavelength at the loads' reach of " +
              format_display(load_reach_Hz_) + " Hz)";
    return text;
  }

  std::pair<std::vector<double>, std::vector<double>>
  FdtdPlate::picture_grid(const PlateDescription & /*plate*/) const
  {
    std::vector<double> x(grid_.nodes_x()), y(grid_.nodes_y());
    for (int i = 0; i < grid_.nodes_x(); ++i)
      x[i] = i * grid_.spacing_x();
    for (int j = 0; j < grid_.nodes_y(); ++j)
      y[j] = j * grid_.spacing_y();
    // The last nodes on the edges, not an ulp beyond the plate (where surface_at gives -inf).
    x.back() = plate_.length_x_m, y.back() = plate_.length_y_m;
    return {x, y};
  }

  void
  FdtdPlate::describe(JsonWriter &json) const
  {
    json.field("grid_nx", grid_.nodes_x());
    json.field("grid_ny", grid_.nodes_y());
    json.field("grid_spacing_m", grid_.spacing_x());
    json.field("grid_spacing_y_m", grid_.spacing_y());
    json.field("grid_points", grid_.size());
    json.field("stable_time_step_s", stable_step_);
    json.field("largest_bending_eigenvalue_1_s2", lambda_bending_max_);
    json.field("stable_step_rule",
               "k^2 lambda_b + 2 xi k lambda_b <= 4, lambda_b the largest eigenvalue of "
               "M^-1 K_b (the corner springs are stepped implicitly and do not limit it)");
    if (accuracy_target_ > 0)
      {
        json.key("resolution_from_accuracy").begin_object();
        json.field("target", accuracy_target_).field("predicted_mode_error", predicted_error_);
        json.field("set", "Backend/FDTD/Grid spacing");
        json.field("model",
                   "eps = 4.12 (h / lambda_b)^2, lambda_b the bending wavelength at "
                   "the band (src/plate/accuracy_models.h)");
        json.end_object();
      }
  }

  DiscreteOperators
  FdtdPlate::discrete_operators() const
  {
    DiscreteOperators o;
    o.stiffness         = grid_.stiffness();
    o.bending_stiffness = grid_.bending_stiffness();
    o.mass.resize(grid_.size(), grid_.size());
    std::vector<Eigen::Triplet<double>> diagonal;
    for (int k = 0; k < grid_.size(); ++k)
      diagonal.emplace_back(k, k, grid_.mass()[k]);
    o.mass.setFromTriplets(diagonal.begin(), diagonal.end());
    o.heave       = Eigen::VectorXd::Ones(grid_.size());
    o.description = "FDTD grid " + std::to_string(grid_.nodes_x()) + " x " +
                    std::to_string(grid_.nodes_y()) + " nodes";
    return o;
  }

} // namespace graindamp
