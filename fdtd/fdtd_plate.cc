#include "fdtd/fdtd_plate.h"

#include "fdtd/fdtd_accuracy.h"

#include "src/base/binary_io.h"
#include "src/base/errors.h"
#include "src/base/json_writer.h"
#include "src/base/text.h"
#include "src/plate/face_blend.h"

#include <Eigen/SparseCholesky>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace graindamp
{
  namespace
  {
    // Cells along a side (at least 4), counted in floating point so that an absurd spacing
    // can be judged before it becomes an int.
    double
    interval_count(const double length, const double spacing)
    {
      return std::max(4.0, std::round(length / spacing));
    }

    int
    intervals(const double length, const double spacing)
    {
      return static_cast<int>(interval_count(length, spacing));
    }

    // K w at one node, w pointing at it, with the 13 coefficients c in the order of
    // FdtdPlate's stencil offsets (di, dj) and the padded row stride s.
    inline double
    stencil13(const double *const __restrict c,
              const double *const __restrict w,
              const std::ptrdiff_t s)
    {
      return ((c[0] * w[0] + (c[1] * w[-1] + c[2] * w[1])) + (c[3] * w[-s] + c[4] * w[s])) +
             ((c[5] * w[-s - 1] + c[6] * w[-s + 1]) + (c[7] * w[s - 1] + c[8] * w[s + 1])) +
             ((c[9] * w[-2] + c[10] * w[2]) + (c[11] * w[-2 * s] + c[12] * w[2 * s]));
    }

    // The time update of one node (or a vector of nodes), dkw = K w^n - K w^{n-1}:
    //     w^{n+1} = a w^n + b w^{n-1} - g K u^n,   K u^n = K w^n + r dkw.
    template <bool with_xi, class V>
    inline V
    next_level(const V      kw,
               const V      dkw,
               const V      w,
               const V      wo,
               const V      a,
               const V      b,
               const V      g,
               const double r)
    {
      V ku = kw;
      if constexpr (with_xi)
        ku = kw + r * dkw;
      return a * w + b * wo - g * ku;
    }

    // What the step dissipates at a node, from the scheme's energy identity (see the header):
    //     c d^2 / (4k) + xi / (2k) (K w^n - K w^{n-1}) d,   d = w^{n+1} - w^{n-1},
    // with l = c / (4k) and x = xi / (2k). Computed from c and xi directly, not from the
    // update's coefficients, so the energy balance checks the update.
    template <bool with_xi, class V>
    inline V
    step_loss(const V d, const V dkw, const V l, const double x)
    {
      if constexpr (with_xi)
        return d * (l * d + x * dkw);
      else
        return l * d * d;
    }

    // The spacing before the loads' reach is counted: Simulation/Accuracy's (the model's),
    // unless the spacing was given, else Grid spacing.
    double
    spacing_without_loads(const ParameterSection &own,
                          const PlateDescription &plate,
                          const ModellingNeeds   &needs)
    {
      return needs.accuracy > 0 && !own.was_set("Grid spacing") ?
               accuracy::fdtd_spacing_m(plate, needs.frequency_band_Hz, needs.accuracy) :
               own.get_double("Grid spacing");
    }
  } // namespace

  FdtdPlate::FdtdPlate(const ParameterSection &own,
                       const PlateDescription &plate,
                       const ModellingNeeds   &needs)
    : FdtdPlate(plate, feasible_spacing(own, plate, needs))
  {
    accuracy_target_ = own.was_set("Grid spacing") ? 0.0 : needs.accuracy;
    if (!own.was_set("Grid spacing") &&
        accuracy::fdtd_spacing_under_loads_m(plate, needs.load_reach_Hz) <
          spacing_without_loads(own, plate, needs))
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
    // Simulation/Accuracy sets the spacing unless it was given: the model's, made to divide
    // each side evenly without growing (the error grows with it); under the loads, at most
    // the spacing the loads' reach asks.
    double       spacing = own.get_double("Grid spacing");
    const double h       = std::min(spacing_without_loads(own, plate, needs),
                              accuracy::fdtd_spacing_under_loads_m(plate, needs.load_reach_Hz));
    if (!own.was_set("Grid spacing") && (needs.accuracy > 0 || h < spacing))
      spacing = std::min(plate.length_x_m / std::ceil(plate.length_x_m / h),
                         plate.length_y_m / std::ceil(plate.length_y_m / h));
    // Set-up and stepping need about 2.6 kB per node (measured at 160 801 nodes: the
    // operator, its assembly and the nodal arrays); refuse a grid that would not fit in half
    // of this machine's memory.
    const double nodes = (interval_count(plate.length_x_m, spacing) + 1) *
                         (interval_count(plate.length_y_m, spacing) + 1);
    const double bytes_per_node = 2600;
    const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * sysconf(_SC_PAGE_SIZE);
    if (memory > 0 && nodes * bytes_per_node > 0.5 * memory)
      {
        const double smallest =
          std::sqrt(plate.length_x_m * plate.length_y_m * bytes_per_node / (0.5 * memory));
        throw InputError(own.path("Grid spacing"),
                         format_display(spacing),
                         "a spacing of at least " + format_display(smallest) +
                           " m on this machine: " + format_display(spacing) + " m gives " +
                           format_display(nodes) + " nodes, about " +
                           format_display(nodes * bytes_per_node / 1e9) +
                           " GB, more than half of its " + format_display(memory / 1e9) + " GB");
      }
    return spacing;
  }

  FdtdPlate::FdtdPlate(const PlateDescription &plate, const double spacing)
    : PlateModel(traits())
    , plate_(plate)
    , grid_(plate, intervals(plate.length_x_m, spacing), intervals(plate.length_y_m, spacing))
    , stride_((grid_.nodes_x() + column_offset + 2 + 7) / 8 * 8)
    , padded_size_(stride_ * (grid_.nodes_y() + 4))
    , inverse_spacing_x_(1 / grid_.spacing_x())
    , inverse_spacing_y_(1 / grid_.spacing_y())
  {
    // The interior loop assumes the standard stencil there.
    for (int j = 2; j <= grid_.intervals_y() - 2; ++j)
      for (int i = 2; i <= grid_.intervals_x() - 2; ++i)
        if (!grid_.is_standard_row(grid_.index(i, j)))
          throw std::logic_error("FdtdPlate: an interior row of K is not the standard stencil");
    build_edge_stencils();
    // The stable step of the header: k^2 lambda_b + 2 xi k lambda_b <= 4 (the springs,
    // stepped implicitly, do not enter it).
    lambda_bending_max_ = grid_.largest_eigenvalue(grid_.bending_stiffness());
    stable_step_        = stable_step_s(lambda_bending_max_, plate.stiffness_damping_s);

    for (auto *level : {&level_a_, &level_b_, &level_c_})
      level->assign(padded_size_, 0.0);
    previous_ = &level_a_, current_ = &level_b_, spare_ = &level_c_;
    kw_a_.assign(padded_size_, 0.0), kw_b_.assign(padded_size_, 0.0);
    kw_previous_ = &kw_a_, kw_current_ = &kw_b_;
    force_.assign(padded_size_, 0.0);
  }

  double
  FdtdPlate::stable_step_s(const double lambda, const double stiffness_damping_s)
  {
    const double xi_lambda = stiffness_damping_s * lambda;
    return (std::sqrt(xi_lambda * xi_lambda + 4 * lambda) - xi_lambda) / lambda;
  }

  int
  FdtdPlate::grid_intervals(const double length_m, const double spacing_m)
  {
    return intervals(length_m, spacing_m);
  }

  void
  FdtdPlate::build_edge_stencils()
  {
    // K_b: the corner springs enter the update through the nodes' coefficient a.
    const auto &K  = grid_.bending_stiffness();
    const int   nx = grid_.intervals_x(), ny = grid_.intervals_y(), width = grid_.nodes_x();
    // The coefficients of row (i, j) of K by offset; every entry must have one.
    auto row_of = [&](const int i, const int j, double *coefficients) {
      std::fill(coefficients, coefficients + terms, 0.0);
      for (KirchhoffGridOperator::SparseMatrix::InnerIterator it(K, grid_.index(i, j)); it; ++it)
        {
          const int ci = static_cast<int>(it.col()) % width,
                    cj = static_cast<int>(it.col()) / width;
          int k        = 0;
          while (k < terms && (ci - i != di[k] || cj - j != dj[k]))
            ++k;
          if (k == terms)
            throw std::logic_error("FdtdPlate: K couples nodes beyond the 13-point stencil");
          coefficients[k] = it.value();
        }
    };
    // The grid is uniform, so along an edge the rows of K repeat: one stencil serves a whole
    // column (rows 2 <= j <= Ny-2) or a whole edge row (columns 2 <= i <= Nx-2), checked on
    // every node it serves.
    auto uniform_row = [&](const std::vector<std::pair<int, int>> &nodes, double *stencil) {
      row_of(nodes.front().first, nodes.front().second, stencil);
      for (const auto &[i, j] : nodes)
        {
          double c[terms];
          row_of(i, j, c);
          for (int k = 0; k < terms; ++k)
            if (std::abs(stencil[k] - c[k]) > 1e-12 * std::abs(grid_.stencil().centre))
              throw std::logic_error("FdtdPlate: the rows of K along an edge are not uniform");
        }
    };
    // The edge columns come in adjacent pairs (0, 1) and (Nx-1, Nx), updated two at a time:
    // the stencils of a pair are stored interleaved, coefficient k of member m at 2 k + m.
    auto store_pair_stencil = [](const double *c, double *pair, const int m) {
      for (int k = 0; k < terms; ++k)
        pair[2 * k + m] = c[k];
    };
    edge_columns_ = {0, 1, nx - 1, nx};
    edge_rows_    = {0, 1, ny - 1, ny};
    column_stencils_.assign(edge_columns_.size() * terms, 0.0);
    row_stencils_.assign(edge_rows_.size() * terms, 0.0);
    corner_stencils_.assign(edge_rows_.size() * edge_columns_.size() * terms, 0.0);
    for (std::size_t e = 0; e < edge_columns_.size(); ++e)
      {
        std::vector<std::pair<int, int>> nodes;
        for (int j = 2; j <= ny - 2; ++j)
          nodes.emplace_back(edge_columns_[e], j);
        double c[terms];
        uniform_row(nodes, c);
        store_pair_stencil(c, &column_stencils_[(e / 2 * 2) * terms], e % 2);
      }
    for (std::size_t r = 0; r < edge_rows_.size(); ++r)
      {
        std::vector<std::pair<int, int>> nodes;
        for (int i = 2; i <= nx - 2; ++i)
          nodes.emplace_back(i, edge_rows_[r]);
        uniform_row(nodes, &row_stencils_[r * terms]);
        for (std::size_t e = 0; e < edge_columns_.size(); ++e)
          {
            double c[terms];
            row_of(edge_columns_[e], edge_rows_[r], c);
            store_pair_stencil(c, &corner_stencils_[(r * 4 + e / 2 * 2) * terms], e % 2);
          }
      }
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
    xi_ratio_   = plate_.stiffness_damping_s / dt;
    start_time_ = start_time;
    steps_      = 0;
    for (auto *level : {&level_a_, &level_b_, &level_c_, &kw_a_, &kw_b_})
      std::fill(level->begin(), level->end(), 0.0);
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
    // Per node: (m/k^2 + c/(2k)) w^{n+1} = 2m/k^2 w^n - (m/k^2 - c/(2k)) w^{n-1} + f - K_b u;
    // at a corner also the spring s (w^{n+1} + 2 w^n + w^{n-1}) / 4 (see the header).
    // The dashpots' telescoped impulse so far, with the old c, before c changes.
    if (!damping_.empty())
      closed_drag_impulse_ -= drag_half_sum() - drag_half_sum_at_start_;
    const double k = dt_, mu = plate_.mass_damping_1_s + settling_damping_;
    const auto  &m = grid_.mass();
    damping_.assign(padded_size_, 0.0), coefficient_now_.assign(padded_size_, 0.0),
      coefficient_before_.assign(padded_size_, 0.0);
    coefficient_force_.assign(padded_size_, 0.0);
    for (int node = 0; node < grid_.size(); ++node)
      damping_[at(node)] = mu * m[node];
    for (const int corner : grid_.corners())
      damping_[at(corner)] += plate_.corner_damping_N_s_m;
    std::vector<double> spring(grid_.size(), 0.0);
    for (const int corner : grid_.corners())
      spring[corner] = plate_.corner_stiffness_N_m;
    for (int node = 0; node < grid_.size(); ++node)
      {
        const int    p        = at(node);
        const double s        = spring[node];
        coefficient_force_[p] = 1 / (m[node] / (k * k) + damping_[p] / (2 * k) + s / 4);
        coefficient_now_[p]   = (2 * m[node] / (k * k) - s / 2) * coefficient_force_[p];
        coefficient_before_[p] =
          -(m[node] / (k * k) - damping_[p] / (2 * k) + s / 4) * coefficient_force_[p];
      }
    drag_half_sum_at_start_ = drag_half_sum();
    const int centre        = at(grid_.intervals_x() / 2, grid_.intervals_y() / 2);
    interior_now_ = coefficient_now_[centre], interior_before_ = coefficient_before_[centre],
    interior_force_ = coefficient_force_[centre];
    loss_rate_      = 1 / (4 * k);
    interior_loss_  = damping_[centre] * loss_rate_;
    xi_loss_        = plate_.stiffness_damping_s / (2 * k);
  }

  void
  FdtdPlate::set_displacement(const std::vector<double> &now, const std::vector<double> &before)
  {
    for (int node = 0; node < grid_.size(); ++node)
      {
        const int p     = at(node);
        (*current_)[p]  = now[node];
        (*previous_)[p] = before[node];
        // w^{n-2} by linear extrapolation, for the velocity estimate of the first step.
        (*spare_)[p] = 2 * before[node] - now[node];
      }
    compute_previous_kw();
    reset_energy_accounts();
  }

  std::vector<double>
  FdtdPlate::displacement() const
  {
    const Eigen::VectorXd w = unpadded(*current_);
    return std::vector<double>(w.data(), w.data() + w.size());
  }

  Eigen::VectorXd
  FdtdPlate::unpadded(const NodalArray &field) const
  {
    Eigen::VectorXd v(grid_.size());
    for (int node = 0; node < grid_.size(); ++node)
      v[node] = field[at(node)];
    return v;
  }

  // ------------------------------------------------------------------- stepping

  // K u^n = (1 + r) K w^n - r K w^{n-1} with r = xi/k: each kernel applies K to w^n, keeps
  // the result for the next step and takes K w^{n-1} from the last one, so the xi term
  // costs no extra pass over the grid. No kernel adds the loads: the update is linear in
  // f, and advance() adds g f at the few loaded nodes afterwards.
  template <bool with_xi>
  void
  FdtdPlate::update_interior(double *const __restrict next, double &loss)
  {
    // Rows in pairs (a single row at the end if their number is odd): the two rows share
    // four of the six rows their stencils read, so the pair loads each value once for both.
    // The edge-column nodes of the rows follow them while their neighbourhood is in the cache.
    const int last = grid_.intervals_y() - 2;
    for (int j = 2; j <= last;)
      {
        const int rows = j + 1 <= last ? 2 : 1;
        if (rows == 2)
          update_row_block<with_xi, 2>(j, next, loss);
        else
          update_row_block<with_xi, 1>(j, next, loss);
        for (const int end = j + rows; j < end; ++j)
          for (int e = 0; e < 4; e += 2)
            update_node_pair<with_xi>(at(edge_columns_[e], j),
                                      &column_stencils_[e * terms],
                                      next,
                                      loss);
      }
  }

  template <bool with_xi, int rows>
  void
  FdtdPlate::update_row_block(const int j, double *const __restrict next, double &loss)
  {
    const int    count = grid_.intervals_x() - 3, stride = stride_, first = at(2, j);
    const auto  &s = grid_.stencil();
    const double A = interior_now_, B = interior_before_, G = interior_force_, r = xi_ratio_;
    const double L = interior_loss_, X = xi_loss_;
    const double c0 = s.centre, cx1 = s.x1, cy1 = s.y1, cd = s.diagonal, cx2 = s.x2, cy2 = s.y2;
    // w on the rows j-2 .. j+rows+1, from column 2 on.
    const double *__restrict row[rows + 4];
    for (int q = 0; q < rows + 4; ++q)
      row[q] = current_->data() + first + (q - 2) * stride;
    const double *const __restrict wo = previous_->data() + first;
    const double *const __restrict kb = kw_previous_->data() + first;
    double *const __restrict kn       = kw_current_->data() + first;
    double *const __restrict out      = next + first;
    double dd = 0, dk = 0;
#pragma omp simd reduction(+ : dd, dk)
    for (int i = 0; i < count; ++i)
      for (int m = 0; m < rows; ++m)
        {
          const double *const __restrict n2 = row[m], *const __restrict n1 = row[m + 1],
                                         *const __restrict r0 = row[m + 2],
                                         *const __restrict s1 = row[m + 3],
                                         *const __restrict s2 = row[m + 4];
          const int p                                         = m * stride + i;
          // The standard biharmonic row, summed as a balanced tree (short dependency chains).
          const double kw =
            (c0 * r0[i] + cx1 * (r0[i - 1] + r0[i + 1])) +
            (cy1 * (n1[i] + s1[i]) + cd * ((n1[i - 1] + n1[i + 1]) + (s1[i - 1] + s1[i + 1]))) +
            (cx2 * (r0[i - 2] + r0[i + 2]) + cy2 * (n2[i] + s2[i]));
          const double dkw = with_xi ? kw - kb[p] : 0.0;
          const double wn  = next_level<with_xi>(kw, dkw, r0[i], wo[p], A, B, G, r);
          if constexpr (with_xi)
            kn[p] = kw;
          out[p]         = wn;
          const double d = wn - wo[p];
          dd += d * d;
          if constexpr (with_xi)
            dk += d * dkw;
        }
    loss += L * dd + X * dk;
  }

  template <bool with_xi>
  inline void
  FdtdPlate::update_node_pair(const int q,
                              const double *const __restrict c,
                              double *const __restrict next,
                              double &loss)
  {
    // Two adjacent nodes as one 2-wide vector (GCC/Clang vector extension; the compiler
    // does not vectorise a loop of two by itself): stencil13 on interleaved coefficients.
    typedef double Pair __attribute__((vector_size(16)));
    auto           load = [](const double *p) {
      Pair v;
      std::memcpy(&v, p, sizeof v);
      return v;
    };
    const double *const w = current_->data() + q;
    const int           s = stride_;
    const Pair kw = ((load(c) * load(w) + (load(c + 2) * load(w - 1) + load(c + 4) * load(w + 1))) +
                     (load(c + 6) * load(w - s) + load(c + 8) * load(w + s))) +
                    ((load(c + 10) * load(w - s - 1) + load(c + 12) * load(w - s + 1)) +
                     (load(c + 14) * load(w + s - 1) + load(c + 16) * load(w + s + 1))) +
                    ((load(c + 18) * load(w - 2) + load(c + 20) * load(w + 2)) +
                     (load(c + 22) * load(w - 2 * s) + load(c + 24) * load(w + 2 * s)));
    const Pair dkw = with_xi ? kw - load(kw_previous_->data() + q) : Pair{0, 0};
    const Pair wo  = load(previous_->data() + q);
    const Pair wn  = next_level<with_xi>(kw,
                                        dkw,
                                        load(w),
                                        wo,
                                        load(coefficient_now_.data() + q),
                                        load(coefficient_before_.data() + q),
                                        load(coefficient_force_.data() + q),
                                        xi_ratio_);
    if constexpr (with_xi)
      std::memcpy(kw_current_->data() + q, &kw, sizeof kw);
    std::memcpy(next + q, &wn, sizeof wn);
    const Pair pair_loss =
      step_loss<with_xi>(wn - wo, dkw, load(damping_.data() + q) * loss_rate_, xi_loss_);
    loss += pair_loss[0] + pair_loss[1];
  }

  template <bool with_xi>
  void
  FdtdPlate::update_edge_rows(double *const __restrict next, double &loss)
  {
    const int count = grid_.intervals_x() - 3, stride = stride_;
    const double *const __restrict w = current_->data(), *const __restrict wo = previous_->data();
    const double *const __restrict kw_before = kw_previous_->data();
    double *const __restrict kw_now          = kw_current_->data();
    const double r = xi_ratio_, X = xi_loss_;
    for (std::size_t row = 0; row < edge_rows_.size(); ++row)
      {
        // Columns 2 .. Nx-2: one stencil and one mass along the row, vectorised.
        const int    first = at(2, edge_rows_[row]);
        const double A = coefficient_now_[first], B = coefficient_before_[first],
                     G = coefficient_force_[first], L = damping_[first] * loss_rate_;
        double c[terms];
        std::copy_n(&row_stencils_[row * terms], terms, c);
        double dd = 0, dk = 0;
#pragma omp simd reduction(+ : dd, dk)
        for (int i = 0; i < count; ++i)
          {
            const int    p   = first + i;
            const double kw  = stencil13(c, w + p, stride);
            const double dkw = with_xi ? kw - kw_before[p] : 0.0;
            const double wn  = next_level<with_xi>(kw, dkw, w[p], wo[p], A, B, G, r);
            if constexpr (with_xi)
              kw_now[p] = kw;
            next[p]        = wn;
            const double d = wn - wo[p];
            dd += d * d;
            if constexpr (with_xi)
              dk += d * dkw;
          }
        loss += L * dd + X * dk;
        // The four nodes near the corners, each with its own row of K, in two pairs.
        for (int e = 0; e < 4; e += 2)
          update_node_pair<with_xi>(at(edge_columns_[e], edge_rows_[row]),
                                    &corner_stencils_[(row * 4 + e) * terms],
                                    next,
                                    loss);
      }
  }

  void
  FdtdPlate::compute_previous_kw()
  {
    // K_b w^{n-1} for the first step after the state was set.
    const Eigen::VectorXd kw = grid_.bending_stiffness() * unpadded(*previous_);
    std::fill(kw_previous_->begin(), kw_previous_->end(), 0.0);
    for (int node = 0; node < grid_.size(); ++node)
      (*kw_previous_)[at(node)] = kw[node];
  }

  double
  FdtdPlate::nodal_share(const PlateLoads &loads, const std::size_t k, const int c)
  {
    const double *v = loads.where().values(k);
    return loads.force_N(k) * v[c] + loads.moment_x_N_m(k) * v[located_entries + c] +
           loads.moment_y_N_m(k) * v[2 * located_entries + c];
  }

  void
  FdtdPlate::spread_loads(const PlateLoads &loads)
  {
    // Each load over its four nodes, with its bilinear weights; its moments (a load at a
    // small offset from its point) with the weights' x- and y-derivatives (blended across
    // grid lines, as the slopes the surface shows there).
    const LocatedPoints &where = loads.where();
    for (std::size_t k = 0; k < loads.size(); ++k)
      if (where.on_plate(k))
        for (int c = 0; c < located_count(where.values(k)); ++c)
          {
            const int node = where.indices(k)[c];
            force_[node] += nodal_share(loads, k, c);
            loaded_.push_back(node);
          }
  }

  void
  FdtdPlate::advance(const PlateLoads &loads)
  {
    spread_loads(loads);
    // The losses of the step (J), gathered by the kernels and the loaded nodes; local,
    // as the other sums below: a member would be stored and reloaded at every node.
    double loss = 0;
    if (xi_ratio_ > 0)
      {
        update_interior<true>(spare_->data(), loss);
        update_edge_rows<true>(spare_->data(), loss);
      }
    else
      {
        update_interior<false>(spare_->data(), loss);
        update_edge_rows<false>(spare_->data(), loss);
      }
    // The update is linear in f: the kernels leave the loads out and they are added here,
    // g f at each loaded node, with the change this makes to the node's loss (a node
    // listed twice is loaded once: its force is cleared when it is first met).
    double *const f = force_.data(), *const up = spare_->data();
    const double *const down = previous_->data(), *const kw_now = kw_current_->data(),
                        *const kw_before = kw_previous_->data();
    const double               rate = loss_rate_, x = xi_loss_;
    const bool                 with_xi = xi_ratio_ > 0;
    for (const int node : loaded_)
      if (f[node] != 0)
        {
          const double before = down[node], unloaded = up[node] - before;
          up[node] += coefficient_force_[node] * f[node];
          const double dkw = with_xi ? kw_now[node] - kw_before[node] : 0.0;
          const double L   = damping_[node] * rate;
          loss +=
            step_loss<true>(up[node] - before, dkw, L, x) - step_loss<true>(unloaded, dkw, L, x);
          f[node] = 0;
        }
    loaded_.clear();
    account_load_work(loads);
    // The springs' impulse over the step, s (w^{n+1} + 2 w^n + w^{n-1}) / 4 k.
    for (const int corner : grid_.corners())
      {
        const int p = at(corner);
        spring_impulse_ -= plate_.corner_stiffness_N_m *
                           ((*spare_)[p] + 2 * (*current_)[p] + (*previous_)[p]) / 4 * dt_;
      }
    if (xi_ratio_ > 0)
      std::swap(kw_previous_, kw_current_);
    dissipated_ += loss;

    NodalArray *oldest = previous_;
    previous_ = current_, current_ = spare_, spare_ = oldest;
    ++steps_;
  }

  void
  FdtdPlate::account_load_work(const PlateLoads &loads)
  {
    // Before the levels rotate: spare_ = w^{n+1}, previous_ = w^{n-1}.
    const LocatedPoints &where = loads.where();
    const double *const up = spare_->data(), *const down = previous_->data();
    for (std::size_t k = 0; k < loads.size(); ++k)
      if (where.on_plate(k))
        {
          double work = 0;
          for (int c = 0; c < located_count(where.values(k)); ++c)
            {
              const int node = where.indices(k)[c];
              work += nodal_share(loads, k, c) * 0.5 * (up[node] - down[node]);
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
    spread_loads(loads);
    Eigen::VectorXd f = unpadded(force_);
    std::fill(force_.begin(), force_.end(), 0.0);
    loaded_.clear();
    const Eigen::SparseMatrix<double>                  K = grid_.stiffness();
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> cholesky(K);
    if (cholesky.info() != Eigen::Success)
      throw std::runtime_error("FdtdPlate: the factorisation of K failed");
    const Eigen::VectorXd     w = cholesky.solve(f);
    const std::vector<double> level(w.data(), w.data() + w.size());
    set_displacement(level, level);
  }

  // ------------------------------------------------------------------- reading

  bool
  FdtdPlate::stencil_at(const double x, const double y, int *const node, double *const v) const
  {
    if (!plate_.contains(x, y))
      return false;
    const int     nx = grid_.intervals_x(), ny = grid_.intervals_y();
    const double  u = x * inverse_spacing_x_, w = y * inverse_spacing_y_;
    const int     i  = std::min(nx - 1, static_cast<int>(u));
    const int     j  = std::min(ny - 1, static_cast<int>(w));
    const double  rx = inverse_spacing_x_, ry = inverse_spacing_y_;
    double *const weight = v, *const dx = v + located_entries, *const dy = v + 2 * located_entries;
    int count = 0;
    for (const CellShare &share : cell_blend(u - i, i, nx, w - j, j, ny))
      {
        const double beta = share.weight;
        if (beta == 0)
          continue;
        // Cell (ci, cj)'s bilinear interpolant at (a, b), a little beyond [0, 1] for a
        // neighbour, weighted by beta (src/plate/face_blend.h).
        const double dbeta_dx = share.d_weight_dt * rx, dbeta_dy = share.d_weight_ds * ry;
        const int    ci = i + share.di, cj = j + share.dj;
        const double a = u - ci, b = w - cj;
        const int    corner[4]  = {at(ci, cj), at(ci + 1, cj), at(ci, cj + 1), at(ci + 1, cj + 1)};
        const double value[4]   = {(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b};
        const double slope_x[4] = {-(1 - b) * rx, (1 - b) * rx, -b * rx, b * rx};
        const double slope_y[4] = {-(1 - a) * ry, -a * ry, (1 - a) * ry, a * ry};
        for (int c = 0; c < 4; ++c, ++count)
          {
            node[count]   = corner[c];
            weight[count] = beta * value[c];
            dx[count]     = beta * slope_x[c] + dbeta_dx * value[c];
            dy[count]     = beta * slope_y[c] + dbeta_dy * value[c];
          }
      }
    v[3 * located_entries] = count;
    return true;
  }

  void
  FdtdPlate::locate(const std::vector<SurfacePoint> &points, LocatedPoints &located) const
  {
    located.reset(located_entries, located_values);
    int    nodes[located_entries];
    double values[located_values];
    for (const SurfacePoint &p : points)
      {
        const bool        inside = stencil_at(p.x_m, p.y_m, nodes, values);
        const std::size_t k      = located.append(p, inside);
        if (inside)
          {
            std::copy_n(nodes, located_entries, located.indices(k));
            std::copy_n(values, located_values, located.values(k));
          }
      }
  }

  void
  FdtdPlate::surface(const LocatedPoints       &located,
                     const double               lead_s,
                     std::vector<SurfaceState> &states) const
  {
    states.resize(located.size());
    const NodalArray &w = *current_, &wo = *previous_, &woo = *spare_;
    const double      top = 0.5 * plate_.thickness_m, half_rate = 0.5 / dt_;
    for (std::size_t q = 0; q < located.size(); ++q)
      {
        if (!located.on_plate(q))
          {
            states[q] = {-std::numeric_limits<double>::infinity(), 0, 0, 0};
            continue;
          }
        const int    *node   = located.indices(q);
        const double *weight = located.values(q), *dx = weight + located_entries,
                     *dy = weight + 2 * located_entries;
        double height = 0, velocity = 0, sx = 0, sy = 0, rx = 0, ry = 0;
        for (int c = 0; c < located_count(weight); ++c)
          {
            const int p = node[c];
            height += weight[c] * w[p];
            // Second-order estimate of the velocity at t_n from w^n, w^{n-1}, w^{n-2}.
            const double v = (3 * w[p] - 4 * wo[p] + woo[p]) * half_rate;
            velocity += weight[c] * v;
            sx += dx[c] * w[p], sy += dy[c] * w[p];
            rx += dx[c] * v, ry += dy[c] * v;
          }
        states[q] = {top + height + velocity * lead_s, velocity, sx, sy, rx, ry};
      }
  }

  void
  FdtdPlate::response(const LocatedPoints &located, std::vector<ResponseSample> &samples) const
  {
    // After a step: previous_ = w^n, current_ = w^{n+1}, spare_ = w^{n-1}.
    samples.resize(located.size());
    const NodalArray &wn = *previous_, &up = *current_, &down = *spare_;
    const double      half_rate = 0.5 / dt_, rate2 = 1 / (dt_ * dt_);
    for (std::size_t q = 0; q < located.size(); ++q)
      {
        samples[q] = {0, 0, 0};
        if (!located.on_plate(q))
          continue;
        const int    *node   = located.indices(q);
        const double *weight = located.values(q);
        for (int c = 0; c < located_count(weight); ++c)
          {
            const int p = node[c];
            samples[q].displacement_m += weight[c] * wn[p];
            samples[q].velocity_m_s += weight[c] * (up[p] - down[p]) * half_rate;
            samples[q].acceleration_m_s2 += weight[c] * (up[p] - 2 * wn[p] + down[p]) * rate2;
          }
      }
  }

  std::pair<double, double>
  FdtdPlate::surface_height_range(const SurfaceBox &box) const
  {
    // The bilinear surface over a cell lies between its four nodes: the range over the
    // nodes of the cells that the box touches.
    const double inf = std::numeric_limits<double>::infinity();
    const int    nx = grid_.intervals_x(), ny = grid_.intervals_y();
    auto         first_node = [](const double u, const int n) {
      return std::clamp(static_cast<int>(std::floor(u)), 0, n);
    };
    if (box.x1_m < 0 || box.y1_m < 0 || box.x0_m > plate_.length_x_m ||
        box.y0_m > plate_.length_y_m)
      return {inf, -inf};
    const int           i0 = first_node(box.x0_m * inverse_spacing_x_, nx);
    const int           i1 = std::min(nx, first_node(box.x1_m * inverse_spacing_x_, nx) + 1);
    const int           j0 = first_node(box.y0_m * inverse_spacing_y_, ny);
    const int           j1 = std::min(ny, first_node(box.y1_m * inverse_spacing_y_, ny) + 1);
    const double *const w  = current_->data();
    double              lo = inf, hi = -inf;
    for (int j = j0; j <= j1; ++j)
      {
        const int first = at(i0, j), count = i1 - i0 + 1;
#pragma omp simd reduction(min : lo) reduction(max : hi)
        for (int i = 0; i < count; ++i)
          lo = std::min(lo, w[first + i]), hi = std::max(hi, w[first + i]);
      }
    const double top = 0.5 * plate_.thickness_m;
    return {top + lo, top + hi};
  }

  // ------------------------------------------------------------------ energies

  PlateEnergies
  FdtdPlate::energies() const
  {
    // After a step, current_ = w^{n+1} and previous_ = w^n: the energy at t_{n+1/2}.
    const Eigen::VectorXd                   up = unpadded(*current_), wn = unpadded(*previous_);
    const Eigen::Map<const Eigen::VectorXd> m(grid_.mass().data(), grid_.size());
    const double kinetic = 0.5 * m.dot((up - wn).cwiseAbs2()) / (dt_ * dt_);
    // The bending part 1/2 <K_b w^{n+1}, w^n>, the springs' 1/2 s ((w^{n+1} + w^n) / 2)^2.
    // K_b annihilates the rigid motions a + b x + c y (their second differences vanish), so
    // they are taken out of both levels first: under a heavy particle the plate's deflection
    // is mostly its bounce on the springs, and K_b's terms on it, some 1e13 N/m^3 times 2 mm
    // at every node, would cancel to round-off of the order of the energy a resting
    // sphere's creep moves (1.9e-12 J of 2.1e-11 J in 2 s); the sum is in long double.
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
    const int   nx = grid_.nodes_x(), ny = grid_.nodes_y();
    long double s0 = 0, sx = 0, sy = 0, xx = 0, yy = 0;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        {
          const double      x = i - 0.5 * (nx - 1), y = j - 0.5 * (ny - 1);
          const long double v = w[j * nx + i];
          s0 += v, sx += v * x, sy += v * y, xx += x * x, yy += y * y;
        }
    const double a = static_cast<double>(s0 / (nx * ny)), b = static_cast<double>(sx / xx),
                 c = static_cast<double>(sy / yy);
    Eigen::VectorXd out(w.size());
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        out[j * nx + i] = w[j * nx + i] - (a + b * (i - 0.5 * (nx - 1)) + c * (j - 0.5 * (ny - 1)));
    return out;
  }

  double
  FdtdPlate::bending_product(const Eigen::VectorXd &u, const Eigen::VectorXd &v) const
  {
    const auto &k   = grid_.bending_stiffness();
    long double sum = 0;
    for (Eigen::Index j = 0; j < k.outerSize(); ++j)
      for (typename std::decay_t<decltype(k)>::InnerIterator it(k, j); it; ++it)
        sum += static_cast<long double>(u[it.row()]) * it.value() * v[it.col()];
    return static_cast<double>(sum);
  }

  double
  FdtdPlate::drag_half_sum() const
  {
    double sum = 0;
    for (int node = 0; node < grid_.size(); ++node)
      {
        const int p = at(node);
        sum += damping_[p] * 0.5 * ((*current_)[p] + (*previous_)[p]);
      }
    return sum;
  }

  PlateMomentum
  FdtdPlate::momentum() const
  {
    // sum m (w^{n+1} - w^n) / k after the last step.
    const Eigen::Map<const Eigen::VectorXd> m(grid_.mass().data(), grid_.size());
    PlateMomentum                           result;
    result.momentum_N_s = m.dot(unpadded(*current_) - unpadded(*previous_)) / dt_;
    result.support_impulse_N_s =
      spring_impulse_ + closed_drag_impulse_ - (drag_half_sum() - drag_half_sum_at_start_);
    return result;
  }

  void
  FdtdPlate::reset_energy_accounts()
  {
    contact_work_ = hammer_work_ = dissipated_ = 0;
    spring_impulse_ = closed_drag_impulse_ = 0;
    drag_half_sum_at_start_                = damping_.empty() ? 0.0 : drag_half_sum();
  }

  bool
  FdtdPlate::state_is_sane() const
  {
    const double bound = 10 * std::max(plate_.length_x_m, plate_.length_y_m);
    for (const double w : *current_)
      if (!(std::abs(w) < bound))
        return false;
    return true;
  }

  void
  FdtdPlate::make_state_non_finite()
  {
    std::fill(current_->begin(), current_->end(), std::numeric_limits<double>::quiet_NaN());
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
    // The levels and K_b products by their role, not by the buffer that holds them.
    for (const NodalArray *field : {previous_, current_, spare_, kw_previous_, kw_current_})
      binary::write_vector(out, *field);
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
    steps_    = binary::read<long>(in);
    previous_ = &level_a_, current_ = &level_b_, spare_ = &level_c_;
    kw_previous_ = &kw_a_, kw_current_ = &kw_b_;
    for (NodalArray *field : {previous_, current_, spare_, kw_previous_, kw_current_})
      binary::read_vector(in, *field);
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
    o.description = "FDTD grid " + std::to_string(grid_.nodes_x()) + " x " +
                    std::to_string(grid_.nodes_y()) + " nodes";
    return o;
  }

  // The located stencils hold padded node indices; nodal fields are unpadded.
  void
  FdtdPlate::read_field(const LocatedPoints &located,
                        const double        *nodal,
                        std::vector<double> &value,
                        std::vector<double> &slope_x,
                        std::vector<double> &slope_y) const
  {
    value.assign(located.size(), 0.0);
    slope_x.assign(located.size(), 0.0);
    slope_y.assign(located.size(), 0.0);
    PointWeights weights;
    for (std::size_t k = 0; k < located.size(); ++k)
      if (located.on_plate(k))
        {
          point_weights(located, k, weights);
          for (std::size_t c = 0; c < weights.nodes.size(); ++c)
            {
              const double u = nodal[weights.nodes[c]];
              value[k] += weights.value[c] * u;
              slope_x[k] += weights.slope_x[c] * u;
              slope_y[k] += weights.slope_y[c] * u;
            }
        }
  }

  void
  FdtdPlate::point_weights(const LocatedPoints &located,
                           const std::size_t    k,
                           PointWeights        &weights) const
  {
    const double *w     = located.values(k);
    const int     count = located_count(w);
    weights.nodes.resize(count);
    for (int c = 0; c < count; ++c)
      {
        const int p      = located.indices(k)[c] - column_offset - 2 * stride_;
        weights.nodes[c] = (p / stride_) * grid_.nodes_x() + p % stride_;
      }
    weights.value.assign(w, w + count);
    weights.slope_x.assign(w + located_entries, w + located_entries + count);
    weights.slope_y.assign(w + 2 * located_entries, w + 2 * located_entries + count);
  }

  SurfaceBox
  FdtdPlate::cell_around(const SurfacePoint &point) const
  {
    const int i =
      std::min(grid_.intervals_x() - 1, static_cast<int>(point.x_m * inverse_spacing_x_));
    const int j =
      std::min(grid_.intervals_y() - 1, static_cast<int>(point.y_m * inverse_spacing_y_));
    const double hx = 1 / inverse_spacing_x_, hy = 1 / inverse_spacing_y_;
    return {i * hx, (i + 1) * hx, j * hy, (j + 1) * hy};
  }

} // namespace graindamp
