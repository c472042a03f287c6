#include "fem/fem_plate.h"

#include "fem/fem_accuracy.h"
#include "fem/fem_cell_checks.h"
#include "fem/fem_mesh_choice.h"

#include "src/base/binary_io.h"
#include "src/base/errors.h"
#include "src/base/json_writer.h"
#include "src/base/parallel_blocks.h"
#include "src/base/text.h"
#include "src/plate/face_blend.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace graindamp
{
  namespace
  {
    // The automatic plate step: the step at which Newmark's period error, (omega dt)^2/12,
    // is 1e-4 at the band's top. The peaks would allow more; the accelerance's ringing tail
    // accumulates the phase error over its periods (validation/fem_time_step.py measures it).
    constexpr double automatic_period_error = 1e-4;

    PlateTraits
    traits_of_theory(const PlateTheory theory)
    {
      PlateTraits traits      = FemPlate::traits();
      traits.thin_plate_model = theory == PlateTheory::kirchhoff;
      return traits;
    }
  } // namespace

  void
  FemPlate::declare_parameters(const ParameterSection &own)
  {
    own.declare("Theory",
                "kirchhoff",
                ValueSpec::selection({"kirchhoff", "mindlin"}),
                "The plate theory. kirchhoff: the thin plate (w alone, C0 interior penalty). "
                "mindlin: the Reissner-Mindlin plate (w and two rotations, shear correction "
                "5/6, rotary inertia; MITC shear strain, free of shear locking), which "
                "resolves the free edges' boundary layer and the shear of a thick plate: "
                "the choice when the thickness is not small against the bending wavelength "
                "at the band (graindamp check gives Kirchhoff's model error). The particles "
                "see w and its gradient either way.");
    own.declare("Degree",
                "3",
                ValueSpec::integer(2, 4),
                "Polynomial degree p of the FE_Q(p) elements (2 to 4). The eigenvalues converge "
                "as h^(2(p-1)).");
    own.declare("Cell size",
                "0",
                ValueSpec::non_negative("m", 1),
                "Side of the square cells of the uniform mesh (adjusted to divide each side "
                "evenly; at least 4 cells per side). 0 = automatic: 5.1 cells per bending "
                "wavelength at Simulation/Frequency band for degree 3, which put every mode "
                "of the band within 0.1 % of the converged ones; 9 for degree 2 and 3.5 for "
                "4 (about 1.5 % and 0.013 %).");
    own.declare("Penalty factor",
                "1",
                ValueSpec::positive("", 1e6),
                "c in the interior penalty gamma = c p (p + 1) D / h_e on the jump of the "
                "normal slope across cell faces, as in deal.II's step-47. The stiffness turns "
                "indefinite below c = 0.25 to 0.4 (measured for p = 2 to 4; refused), so 1 "
                "leaves a margin of 2.5 or more; a larger c stiffens the plate slightly.");
    own.declare("Time step",
                "0",
                ValueSpec::non_negative("s", 1),
                "The plate's own step (rounded down to a multiple of the DEM step, which "
                "subcycles inside it). 0 = automatic: Newmark's period error (omega dt)^2/12 "
                "at Simulation/Frequency band is 0.01 %; with particles also at most t_c/20 "
                "(the contacts' resolution) and 1/omega of the contact's oscillation on the "
                "plate's smallest point mass (the coupling's stability).");
  }

  C0ipResolution
  FemPlate::automatic_resolution(const PlateDescription &plate,
                                 const double            frequency_band_Hz,
                                 const int               degree)
  {
    return automatic_fem_resolution(plate, frequency_band_Hz, degree);
  }

  double
  FemPlate::automatic_time_step(const double frequency_band_Hz)
  {
    return std::sqrt(12 * automatic_period_error) / (2 * M_PI * frequency_band_Hz);
  }

  FemPlate::FemPlate(const ParameterSection &own,
                     const PlateDescription &plate,
                     const ModellingNeeds   &needs)
    : FemPlate(plate, fem_resolution_for(own, plate, needs), own.get_double("Time step"))
  {
    if (own.get_double("Cell size") == 0 && needs.load_reach_Hz > 0)
      {
        load_reach_Hz_  = needs.load_reach_Hz;
        loads_on_nodes_ = fixed_loads_on_nodes(plate, needs, discretisation_->resolution());
      }
    // Simulation/Accuracy: what the mesh left of the target goes to Newmark's step, unless
    // a step was given.
    if (needs.accuracy > 0 && own.get_double("Cell size") == 0)
      {
        accuracy_target_ = needs.accuracy;
        mesh_error_      = accuracy::fem_error(plate,
                                          needs.frequency_band_Hz,
                                          discretisation_->resolution().degree,
                                          std::max(discretisation_->cell_size_x(),
                                                   discretisation_->cell_size_y()));
      }
    if (needs.accuracy > 0 && user_time_step_ == 0)
      accuracy_time_step_ = accuracy::newmark_step_s(needs.frequency_band_Hz,
                                                     (1 - accuracy::space_share) * needs.accuracy);
  }

  FemPlate::FemPlate(const PlateDescription &plate,
                     const C0ipResolution   &resolution,
                     const double            time_step_s)
    : PlateModel(traits_of_theory(resolution.theory))
    , plate_(plate)
    , discretisation_(make_plate_discretisation(plate, resolution))
    , basis_(discretisation_->support_points_1d())
    , user_time_step_(time_step_s)
  {
    load_.setZero(discretisation_->n_dofs());
    // 8 x 8 cells of the plate's own, for the checks that are properties of the cells. The
    // penalty's is C0IP's alone: Mindlin's energy is positive without one.
    const std::shared_ptr<const PlateDiscretisation> patch =
      make_plate_discretisation(reference_plate(plate, resolution),
                                reference_resolution(resolution));
    if (resolution.theory == PlateTheory::kirchhoff &&
        !stiffness_is_semi_definite(
          discretisation_->n_dofs() <= largest_checked_dofs ? *discretisation_ : *patch))
      throw InputError("Backend/FEM/Penalty factor",
                       format_display(resolution.penalty_factor),
                       "a larger factor: with this one the C0IP stiffness is indefinite");
    point_mass_kg_ = smallest_point_mass(*patch, basis_);
  }

  TimeStepNeeds
  FemPlate::time_step_needs(const double frequency_band_Hz) const
  {
    TimeStepNeeds needs;
    needs.subcycles            = true;
    needs.holds_load_over_step = true;
    needs.extrapolates_surface = true;
    needs.point_mass_kg        = point_mass_kg_;
    if (user_time_step_ > 0)
      {
        needs.preferred_s           = user_time_step_;
        needs.preferred_reason      = "Backend/FEM/Time step";
        needs.preferred_is_explicit = true;
      }
    else if (accuracy_time_step_ > 0)
      {
        needs.preferred_s      = accuracy_time_step_;
        needs.preferred_reason = "Simulation/Accuracy: Newmark period error (omega dt)^2/12 of "
                                 "0.2 of the target at the band";
      }
    else
      {
        needs.preferred_s      = automatic_time_step(frequency_band_Hz);
        needs.preferred_reason = "Newmark period error (omega dt)^2/12 of 0.01 % at the band";
      }
    return needs;
  }

  void
  FemPlate::start_at_rest(const RunPlan &plan)
  {
    if (!(plan.time_step_s > 0))
      throw std::invalid_argument("FemPlate: the time step must be positive");
    dt_                        = plan.time_step_s;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(discretisation_->n_dofs());
    build_damping(plan.phases.empty() ? 0.0 : plan.phases.front().extra_mass_damping_1_s);
    newmark_.set_system(discretisation_->mass(), discretisation_->stiffness(), damping_, dt_);
    set_state(zero, zero);
  }

  void
  FemPlate::enter_phase(const std::size_t phase)
  {
    build_damping(plan().phases.at(phase).extra_mass_damping_1_s);
    newmark_.set_system(discretisation_->mass(), discretisation_->stiffness(), damping_, dt_);
    reset_energy_accounts();
  }

  // C = (mu + extra) M + xi K_b + the corner dashpots, with K_b = K - the corner springs:
  // Rayleigh damping (mu + extra) M + xi K plus the diagonal c - xi k at the corners. And
  // C 1, K 1 for the supports' impulse, 1 the unit vertical translation (the heave).
  void
  FemPlate::build_damping(const double extra_mass_damping_1_s)
  {
    damping_ = {plate_.mass_damping_1_s + extra_mass_damping_1_s, plate_.stiffness_damping_s, {}};
    for (const int dof : discretisation_->corner_dofs())
      damping_.diagonal_N_s_m.emplace_back(dof,
                                           plate_.corner_damping_N_s_m -
                                             plate_.stiffness_damping_s *
                                               plate_.corner_stiffness_N_m);
    stiffness_of_unit_motion_ = discretisation_->stiffness() * discretisation_->heave();
    damping_of_unit_motion_ =
      damping_.mass_coefficient_1_s * discretisation_->mass_of_unit_motion() +
      damping_.stiffness_coefficient_s * stiffness_of_unit_motion_;
    for (const auto &[dof, value] : damping_.diagonal_N_s_m)
      damping_of_unit_motion_[dof] += value;
  }

  void
  FemPlate::set_state(const Eigen::VectorXd &displacement, const Eigen::VectorXd &velocity)
  {
    newmark_.set_state(displacement, velocity);
    w_before_ = displacement;
    v_before_ = v_older_ = velocity;
    extrapolate_surface();
    reset_energy_accounts();
  }

  // ------------------------------------------------------------------- points

  void
  FemPlate::locate(const std::vector<SurfacePoint> &points, LocatedPoints &located) const
  {
    const int n = discretisation_->dofs_per_cell(), nx = discretisation_->resolution().cells_x,
              ny    = discretisation_->resolution().cells_y;
    const double hx = discretisation_->cell_size_x(), hy = discretisation_->cell_size_y();
    const int    stride = located_entries();
    located.reset(stride, values_per_point());
    std::vector<double> value(n), dx(n), dy(n);
    for (const SurfacePoint &p : points)
      {
        const bool        inside = plate_.contains(p.x_m, p.y_m);
        const std::size_t k      = located.append(p, inside);
        if (!inside)
          continue;
        const double u = p.x_m / hx, v = p.y_m / hy;
        const int    i = std::min(nx - 1, static_cast<int>(u));
        const int    j = std::min(ny - 1, static_cast<int>(v));
        // The cells blended here (src/plate/face_blend.h): their weights and the weights'
        // derivatives, beta = bx by.
        int    *dof     = located.indices(k);
        double *weights = located.values(k);
        int     count   = 0;
        for (const CellShare &share : cell_blend(u - i, i, nx, v - j, j, ny))
          {
            const double beta = share.weight;
            if (beta == 0)
              continue;
            const double dbeta_dx = share.d_weight_dt / hx, dbeta_dy = share.d_weight_ds / hy;
            const int    ci = i + share.di, cj = j + share.dj;
            basis_.evaluate(u - ci, v - cj, value.data(), dx.data(), dy.data());
            const int *cell = discretisation_->cell_dofs(ci, cj);
            for (int a = 0; a < n; ++a, ++count)
              {
                dof[count]                  = cell[a];
                weights[count]              = beta * value[a];
                weights[stride + count]     = beta * dx[a] / hx + dbeta_dx * value[a];
                weights[2 * stride + count] = beta * dy[a] / hy + dbeta_dy * value[a];
              }
          }
        weights[3 * stride] = count;
      }
  }

  double
  FemPlate::value_at(const LocatedPoints &located,
                     const std::size_t    k,
                     const double        *u,
                     const int            part) const
  {
    const int     stride = located_entries();
    const int    *dof    = located.indices(k);
    const double *weight = located.values(k) + part * stride;
    const int     count  = located_count(located, k);
    double        sum    = 0;
    for (int a = 0; a < count; ++a)
      sum += weight[a] * u[dof[a]];
    return sum;
  }

  // The window's surface from the state now (t_n): w^(s) = P0 + s P1 + s^2 P2 with
  // P0 = w_n, P1 = v_n, P2 = a_n / 2.
  void
  FemPlate::extrapolate_surface()
  {
    const Eigen::VectorXd &w = newmark_.displacement(), &v = newmark_.velocity();
    window_surface_.resize(3 * w.size());
    for (Eigen::Index i = 0; i < w.size(); ++i)
      {
        window_surface_[3 * i]     = w[i];
        window_surface_[3 * i + 1] = v[i];
        window_surface_[3 * i + 2] = (0.5 / dt_) * (v[i] - v_before_[i]);
      }
  }

  void
  FemPlate::surface(const LocatedPoints       &located,
                    const double               s,
                    std::vector<SurfaceState> &states) const
  {
    states.resize(located.size());
    parallel::for_blocks(located.size(), point_blocks, [&](std::size_t begin, std::size_t end) {
      surface_of_points(located, s, begin, end, states);
    });
  }

  void
  FemPlate::surface_of_points(const LocatedPoints       &located,
                              const double               s,
                              const std::size_t          begin,
                              const std::size_t          end,
                              std::vector<SurfaceState> &states) const
  {
    const double top = 0.5 * plate_.thickness_m;
    for (std::size_t k = begin; k < end; ++k)
      {
        if (!located.on_plate(k))
          {
            states[k] = {-std::numeric_limits<double>::infinity(), 0, 0, 0};
            continue;
          }
        // field[part][j]: P_j's value (part 0), x- and y-derivative (1, 2) at the point.
        const int     stride      = located_entries();
        const int     count       = located_count(located, k);
        const int    *dof         = located.indices(k);
        const double *weight      = located.values(k);
        double        field[3][3] = {};
        for (int a = 0; a < count; ++a)
          {
            const double *p = window_surface_.data() + 3 * dof[a];
            for (int part = 0; part < 3; ++part)
              for (int j = 0; j < 3; ++j)
                field[part][j] += weight[part * stride + a] * p[j];
          }
        states[k] = window_surface_state(field[0], field[1], field[2], s, top);
      }
  }

  void
  FemPlate::response(const LocatedPoints &located, std::vector<ResponseSample> &samples) const
  {
    samples.resize(located.size());
    for (std::size_t k = 0; k < located.size(); ++k)
      {
        samples[k] = {0, 0, 0};
        if (!located.on_plate(k))
          continue;
        samples[k].displacement_m = value_at(located, k, w_before_);
        samples[k].velocity_m_s   = value_at(located, k, v_before_);
        samples[k].acceleration_m_s2 =
          (value_at(located, k, newmark_.velocity()) - value_at(located, k, v_older_)) / (2 * dt_);
      }
  }

  std::pair<double, double>
  FemPlate::surface_height_range(const SurfaceBox &box) const
  {
    // Bounds: the nodal values of the cells the box touches, widened by the largest
    // overshoot of a Lagrange interpolant between its nodes (its Lebesgue constant: below
    // 2 in 2D for p <= 4 on Gauss-Lobatto points) about their mean.
    constexpr double lebesgue_bound = 2;
    const double     inf            = std::numeric_limits<double>::infinity();
    if (box.x1_m < 0 || box.y1_m < 0 || box.x0_m > plate_.length_x_m ||
        box.y0_m > plate_.length_y_m)
      return {inf, -inf};
    const int nx    = discretisation_->resolution().cells_x,
              ny    = discretisation_->resolution().cells_y;
    const double hx = discretisation_->cell_size_x(), hy = discretisation_->cell_size_y();
    auto         cell = [](const double u, const int n) {
      return std::clamp(static_cast<int>(std::floor(u)), 0, n - 1);
    };
    const Eigen::VectorXd &w  = newmark_.displacement();
    double                 lo = inf, hi = -inf;
    for (int j = cell(box.y0_m / hy, ny); j <= cell(box.y1_m / hy, ny); ++j)
      for (int i = cell(box.x0_m / hx, nx); i <= cell(box.x1_m / hx, nx); ++i)
        {
          const int *dof = discretisation_->cell_dofs(i, j);
          double     a = inf, b = -inf;
          for (int k = 0; k < discretisation_->dofs_per_cell(); ++k)
            a = std::min(a, w[dof[k]]), b = std::max(b, w[dof[k]]);
          const double mid = 0.5 * (a + b), reach = lebesgue_bound * 0.5 * (b - a);
          lo = std::min(lo, mid - reach), hi = std::max(hi, mid + reach);
        }
    const double top = 0.5 * plate_.thickness_m;
    return {top + lo, top + hi};
  }

  // ------------------------------------------------------------------- stepping

  void
  FemPlate::add_loads(const PlateLoads &loads, Eigen::VectorXd &f) const
  {
    // Each load's share of its dofs in parallel, F phi_i(x) + M_x dphi_i/dx + M_y dphi_i/dy:
    // the load at its point and its first moments (a contact's offset from the point,
    // PlateLoads), through the slopes the surface shows there. The shares are then added in
    // the order of the loads (loads share dofs): the sums of one thread.
    const std::size_t    stride = static_cast<std::size_t>(located_entries());
    const LocatedPoints &where  = loads.where();
    load_shares_.resize(loads.size() * stride);
    parallel::for_blocks(loads.size(), point_blocks, [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k < end; ++k)
        if (where.on_plate(k))
          {
            const double *weight = where.values(k);
            const double  force = loads.force_N(k), mx = loads.moment_x_N_m(k),
                         my = loads.moment_y_N_m(k);
            for (int a = 0; a < located_count(where, k); ++a)
              load_shares_[k * stride + a] =
                force * weight[a] + mx * weight[stride + a] + my * weight[2 * stride + a];
          }
    });
    for (std::size_t k = 0; k < loads.size(); ++k)
      if (where.on_plate(k))
        for (int a = 0; a < located_count(where, k); ++a)
          f[where.indices(k)[a]] += load_shares_[k * stride + a];
  }

  void
  FemPlate::advance(const PlateLoads &loads)
  {
    add_loads(loads, load_);
    v_older_  = v_before_;
    v_before_ = newmark_.velocity();
    w_before_ = newmark_.displacement();
    newmark_.step(load_);
    account_step(loads);
    extrapolate_surface();
    const LocatedPoints &where = loads.where();
    for (std::size_t k = 0; k < loads.size(); ++k)
      if (where.on_plate(k))
        for (int a = 0; a < located_count(where, k); ++a)
          load_[where.indices(k)[a]] = 0;
  }

  // The loads' work F phi(x).d by source, the scheme's dissipation, and the supports'
  // impulse -(C 1).d - dt (K 1).(w_n + w_{n+1})/2 of the step (1^T of the scheme).
  void
  FemPlate::account_step(const PlateLoads &loads)
  {
    const Eigen::VectorXd &d     = newmark_.increment();
    const LocatedPoints   &where = loads.where();
    for (std::size_t k = 0; k < loads.size(); ++k)
      if (where.on_plate(k))
        {
          const double work = loads.force_N(k) * value_at(where, k, d) +
                              loads.moment_x_N_m(k) * value_at(where, k, d, 1) +
                              loads.moment_y_N_m(k) * value_at(where, k, d, 2);
          (loads.source(k) == LoadSource::hammer ? hammer_work_ : contact_work_) += work;
        }
    dissipated_ += newmark_.step_dissipation_J();
    support_impulse_ -=
      damping_of_unit_motion_.dot(d) +
      0.5 * dt_ * stiffness_of_unit_motion_.dot(w_before_ + newmark_.displacement());
  }

  void
  FemPlate::solve_static(const PlateLoads &loads)
  {
    if (!(plate_.corner_stiffness_N_m > 0))
      throw std::invalid_argument("FemPlate: a free plate (no corner springs) has no static "
                                  "equilibrium under loads");
    Eigen::VectorXd f = Eigen::VectorXd::Zero(discretisation_->n_dofs());
    add_loads(loads, f);
    Eigen::CholmodSupernodalLLT<PlateDiscretisation::SparseMatrix, Eigen::Lower> cholesky(
      discretisation_->stiffness());
    if (cholesky.info() != Eigen::Success)
      throw std::runtime_error("FemPlate: the factorisation of K failed");
    set_state(cholesky.solve(f), Eigen::VectorXd::Zero(discretisation_->n_dofs()));
  }

  // ------------------------------------------------------------------- accounts

  // x . A x summed in long double. Under a heavy static load the plate's deflection is
  // mostly its bounce on the springs, which K nearly annihilates: the terms K_ij w_j are
  // about 1e4 times their row sums on the paper's plate, and in double the strain energy
  // then carried a round-off of about 3e-12 J (eps sum |w_i| |K_ij| |w_j|), as large as the
  // energy a resting heavy sphere's creep moves (3e-11 J in 0.1 s). In long double 2e-15.
  double
  FemPlate::quadratic_form(const PlateDiscretisation::SparseMatrix &a, const Eigen::VectorXd &x)
  {
    long double sum = 0;
    for (Eigen::Index j = 0; j < a.outerSize(); ++j)
      {
        long double column = 0;
        for (PlateDiscretisation::SparseMatrix::InnerIterator it(a, j); it; ++it)
          column += static_cast<long double>(it.value()) * x[it.row()];
        sum += column * x[j];
      }
    return static_cast<double>(sum);
  }

  PlateEnergies
  FemPlate::energies() const
  {
    const Eigen::VectorXd &w = newmark_.displacement(), &v = newmark_.velocity();
    PlateEnergies          e;
    e.kinetic_J      = 0.5 * quadratic_form(discretisation_->mass(), v);
    e.strain_J       = 0.5 * quadratic_form(discretisation_->stiffness(), w);
    e.dissipated_J   = dissipated_;
    e.contact_work_J = contact_work_;
    e.hammer_work_J  = hammer_work_;
    return e;
  }

  PlateMomentum
  FemPlate::momentum() const
  {
    return {discretisation_->mass_of_unit_motion().dot(newmark_.velocity()), support_impulse_};
  }

  void
  FemPlate::reset_energy_accounts()
  {
    contact_work_ = hammer_work_ = dissipated_ = support_impulse_ = 0;
  }

  bool
  FemPlate::state_is_sane() const
  {
    const double           bound = 10 * std::max(plate_.length_x_m, plate_.length_y_m);
    const Eigen::VectorXd &w     = newmark_.displacement();
    for (Eigen::Index k = 0; k < w.size(); ++k)
      if (!(std::abs(w[k]) < bound))
        return false;
    return true;
  }

  void
  FemPlate::make_state_non_finite()
  {
    Eigen::VectorXd nan = Eigen::VectorXd::Constant(discretisation_->n_dofs(),
                                                    std::numeric_limits<double>::quiet_NaN());
    newmark_.set_state(nan, nan);
  }

  void
  FemPlate::save_state(std::ostream &out) const
  {
    binary::write_tag(out, "fem");
    binary::write<int>(out, discretisation_->n_dofs());
    binary::write(out, dt_);
    for (const double v : {contact_work_, hammer_work_, dissipated_, support_impulse_})
      binary::write(out, v);
    for (const Eigen::VectorXd *v : {&w_before_, &v_before_, &v_older_})
      binary::write_vector(out, *v);
    newmark_.save_state(out);
  }

  void
  FemPlate::load_state(std::istream &in)
  {
    binary::expect_tag(in, "fem");
    if (binary::read<int>(in) != discretisation_->n_dofs())
      throw std::runtime_error("fem state file: another discretisation");
    if (binary::read<double>(in) != dt_)
      throw std::runtime_error("fem state file: another time step");
    for (double *v : {&contact_work_, &hammer_work_, &dissipated_, &support_impulse_})
      *v = binary::read<double>(in);
    for (Eigen::VectorXd *v : {&w_before_, &v_before_, &v_older_})
      binary::read_vector(in, *v, discretisation_->n_dofs());
    newmark_.load_state(in);
    extrapolate_surface();
  }

  std::string
  FemPlate::resolution() const
  {
    std::string text =
      discretisation_->description() + ", " + std::to_string(discretisation_->n_dofs()) + " dofs";
    if (accuracy_target_ > 0)
      text += " (from Simulation/Accuracy = " + format_display(100 * accuracy_target_) +
              " %: the mesh's modes up to the band within " + format_display(100 * mesh_error_) +
              " %, predicted)";
    if (load_reach_Hz_ > 0)
      text +=
        " (under the loads: nodes " +
        format_display(std::max(discretisation_->cell_size_x(), discretisation_->cell_size_y()) /
                       discretisation_->resolution().degree) +
        " m apart, " + (loads_on_nodes_ ? "the hammer on a node" : "the hammer between nodes") +
        ", for the loads' reach of " + format_display(load_reach_Hz_) + " Hz)";
    return text;
  }

  std::string
  FemPlate::write_surface_picture(const std::string &stem, const PlateDescription & /*plate*/) const
  {
    discretisation_->output_results(stem + ".vtu",
                                    {{"w_m", &newmark_.displacement()},
                                     {"v_m_s", &newmark_.velocity()}});
    return ".vtu";
  }

  void
  FemPlate::describe(JsonWriter &json) const
  {
    const C0ipResolution &r = discretisation_->resolution();
    json.field("fem_discretisation", discretisation_->description());
    json.field("fem_degree", r.degree);
    json.field("fem_cells_x", r.cells_x);
    json.field("fem_cells_y", r.cells_y);
    json.field("fem_cell_size_m", discretisation_->cell_size_x());
    json.field("fem_dofs", discretisation_->n_dofs());
    json.field("fem_penalty_factor", r.penalty_factor);
    json.field("fem_plate_time_step_s", dt_);
    if (accuracy_target_ > 0)
      {
        json.key("resolution_from_accuracy").begin_object();
        json.field("target", accuracy_target_).field("predicted_mode_error", mesh_error_);
        json.field("set",
                   "Backend/FEM/Degree (unless given), Backend/FEM/Cell size" +
                     std::string(accuracy_time_step_ > 0 ? ", the plate step" : ""));
        json.field("model",
                   "eps = C_p (h_c / lambda_b)^(2 (p - 1)), C_2..4 = 1.18, 0.68, 0.235, "
                   "with 0.8 of the target; Newmark (omega dt)^2 / 12 at the band "
                   "with the rest (src/plate/accuracy_models.h)");
        json.end_object();
      }
    json.field("fem_integrator", "Newmark average acceleration (beta 1/4, gamma 1/2)");
    json.field("fem_factorisation", "CHOLMOD simplicial Cholesky of 4M/dt^2 + 2C/dt + K");
    json.field("fem_factorisation_time_s", newmark_.factorisation_time_s());
    json.field("fem_factor_nonzeros", newmark_.factor_nonzeros());
    json.field("fem_assembly_time_s", discretisation_->assembly_time_s());
    json.field("fem_smallest_point_mass_kg", point_mass_kg_);
  }

  DiscreteOperators
  FemPlate::discrete_operators() const
  {
    return {discretisation_->mass(),
            discretisation_->stiffness(),
            discretisation_->bending_stiffness(),
            discretisation_->heave(),
            discretisation_->description()};
  }

  void
  FemPlate::read_field(const LocatedPoints &located,
                       const double        *nodal,
                       std::vector<double> &value,
                       std::vector<double> &slope_x,
                       std::vector<double> &slope_y) const
  {
    value.assign(located.size(), 0.0);
    slope_x.assign(located.size(), 0.0);
    slope_y.assign(located.size(), 0.0);
    for (std::size_t k = 0; k < located.size(); ++k)
      if (located.on_plate(k))
        {
          value[k]   = value_at(located, k, nodal, 0);
          slope_x[k] = value_at(located, k, nodal, 1);
          slope_y[k] = value_at(located, k, nodal, 2);
        }
  }

  void
  FemPlate::point_weights(const LocatedPoints &located,
                          const std::size_t    k,
                          PointWeights        &weights) const
  {
    const int     stride = located_entries(), count = located_count(located, k);
    const double *w = located.values(k);
    weights.nodes.assign(located.indices(k), located.indices(k) + count);
    weights.value.assign(w, w + count);
    weights.slope_x.assign(w + stride, w + stride + count);
    weights.slope_y.assign(w + 2 * stride, w + 2 * stride + count);
  }

  SurfaceBox
  FemPlate::cell_around(const SurfacePoint &point) const
  {
    const int nx    = discretisation_->resolution().cells_x,
              ny    = discretisation_->resolution().cells_y;
    const double hx = discretisation_->cell_size_x(), hy = discretisation_->cell_size_y();
    const int    i = std::min(nx - 1, static_cast<int>(point.x_m / hx));
    const int    j = std::min(ny - 1, static_cast<int>(point.y_m / hy));
    return {i * hx, (i + 1) * hx, j * hy, (j + 1) * hy};
  }

} // namespace graindamp
