#include "fdtd/fdtd_scheme.h"

#include "src/base/binary_io.h"
#include "src/base/parallel_blocks.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace graindamp
{
  namespace
  {
    // K w at one node, w pointing at it, with the 13 coefficients c in the order of
    // EdgeStencils' offsets (di, dj) and the padded row stride s.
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

    // What the step dissipates at a node, from the scheme's energy identity:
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

    // The coefficients of row (i, j) of K by offset; every entry must have one.
    void
    row_of(const KirchhoffGridOperator &grid, const int i, const int j, double *coefficients)
    {
      constexpr int terms = EdgeStencils::terms;
      const auto   &K     = grid.bending_stiffness();
      const int     width = grid.nodes_x();
      std::fill(coefficients, coefficients + terms, 0.0);
      for (KirchhoffGridOperator::SparseMatrix::InnerIterator it(K, grid.index(i, j)); it; ++it)
        {
          const int ci = static_cast<int>(it.col()) % width,
                    cj = static_cast<int>(it.col()) / width;
          int k        = 0;
          while (k < terms && (ci - i != EdgeStencils::di[k] || cj - j != EdgeStencils::dj[k]))
            ++k;
          if (k == terms)
            throw std::logic_error("FdtdScheme: K couples nodes beyond the 13-point stencil");
          coefficients[k] = it.value();
        }
    }

    // The grid is uniform, so along an edge the rows of K repeat: one stencil serves a whole
    // column (rows 2 <= j <= Ny-2) or a whole edge row (columns 2 <= i <= Nx-2), checked on
    // every node it serves.
    void
    uniform_row(const KirchhoffGridOperator            &grid,
                const std::vector<std::pair<int, int>> &nodes,
                double                                 *stencil)
    {
      row_of(grid, nodes.front().first, nodes.front().second, stencil);
      for (const auto &[i, j] : nodes)
        {
          double c[EdgeStencils::terms];
          row_of(grid, i, j, c);
          for (int k = 0; k < EdgeStencils::terms; ++k)
            if (std::abs(stencil[k] - c[k]) > 1e-12 * std::abs(grid.stencil().centre))
              throw std::logic_error("FdtdScheme: the rows of K along an edge are not uniform");
        }
    }

    // The edge columns come in adjacent pairs (0, 1) and (Nx-1, Nx), updated two at a time:
    // the stencils of a pair are stored interleaved, coefficient k of member m at 2 k + m.
    void
    store_pair_stencil(const double *c, double *pair, const int m)
    {
      for (int k = 0; k < EdgeStencils::terms; ++k)
        pair[2 * k + m] = c[k];
    }
  } // namespace

  EdgeStencils::EdgeStencils(const KirchhoffGridOperator &grid)
  {
    // K_b: the corner springs enter the update through the nodes' coefficient a.
    const int nx = grid.intervals_x(), ny = grid.intervals_y();
    columns = {0, 1, nx - 1, nx};
    rows    = {0, 1, ny - 1, ny};
    column_stencils.assign(columns.size() * terms, 0.0);
    row_stencils.assign(rows.size() * terms, 0.0);
    corner_stencils.assign(rows.size() * columns.size() * terms, 0.0);
    for (std::size_t e = 0; e < columns.size(); ++e)
      {
        std::vector<std::pair<int, int>> nodes;
        for (int j = 2; j <= ny - 2; ++j)
          nodes.emplace_back(columns[e], j);
        double c[terms];
        uniform_row(grid, nodes, c);
        store_pair_stencil(c, &column_stencils[(e / 2 * 2) * terms], e % 2);
      }
    for (std::size_t r = 0; r < rows.size(); ++r)
      {
        std::vector<std::pair<int, int>> nodes;
        for (int i = 2; i <= nx - 2; ++i)
          nodes.emplace_back(i, rows[r]);
        uniform_row(grid, nodes, &row_stencils[r * terms]);
        for (std::size_t e = 0; e < columns.size(); ++e)
          {
            double c[terms];
            row_of(grid, columns[e], rows[r], c);
            store_pair_stencil(c, &corner_stencils[(r * 4 + e / 2 * 2) * terms], e % 2);
          }
      }
  }

  namespace
  {
    // The interior kernel assumes the standard stencil there.
    const KirchhoffGridOperator &
    checked_interior(const KirchhoffGridOperator &grid)
    {
      for (int j = 2; j <= grid.intervals_y() - 2; ++j)
        for (int i = 2; i <= grid.intervals_x() - 2; ++i)
          if (!grid.is_standard_row(grid.index(i, j)))
            throw std::logic_error("FdtdScheme: an interior row of K is not the standard stencil");
      return grid;
    }
  } // namespace

  FdtdScheme::FdtdScheme(const KirchhoffGridOperator &grid)
    : grid_(checked_interior(grid))
    , layout_(grid)
    , edges_(grid)
  {
    for (auto *level : {&level_a_, &level_b_, &level_c_})
      level->assign(layout_.padded_size, 0.0);
    previous_ = &level_a_, current_ = &level_b_, spare_ = &level_c_;
    kw_a_.assign(layout_.padded_size, 0.0), kw_b_.assign(layout_.padded_size, 0.0);
    kw_previous_ = &kw_a_, kw_current_ = &kw_b_;
  }

  void
  FdtdScheme::start_at_rest(const double xi_ratio)
  {
    xi_ratio_ = xi_ratio;
    for (auto *level : {&level_a_, &level_b_, &level_c_, &kw_a_, &kw_b_})
      std::fill(level->begin(), level->end(), 0.0);
  }

  void
  FdtdScheme::set_coefficients(const PlateDescription &plate,
                               const double            k,
                               const double            extra_mass_damping)
  {
    // Per node: (m/k^2 + c/(2k)) w^{n+1} = 2m/k^2 w^n - (m/k^2 - c/(2k)) w^{n-1} + f - K_b u;
    // at a corner also the spring s (w^{n+1} + 2 w^n + w^{n-1}) / 4.
    const double mu          = plate.mass_damping_1_s + extra_mass_damping;
    const auto  &m           = grid_.mass();
    const int    padded_size = layout_.padded_size;
    damping_.assign(padded_size, 0.0), coefficient_now_.assign(padded_size, 0.0),
      coefficient_before_.assign(padded_size, 0.0);
    coefficient_force_.assign(padded_size, 0.0);
    for (int node = 0; node < grid_.size(); ++node)
      damping_[layout_.at(node)] = mu * m[node];
    for (const int corner : grid_.corners())
      damping_[layout_.at(corner)] += plate.corner_damping_N_s_m;
    std::vector<double> spring(grid_.size(), 0.0);
    for (const int corner : grid_.corners())
      spring[corner] = plate.corner_stiffness_N_m;
    for (int node = 0; node < grid_.size(); ++node)
      {
        const int    p        = layout_.at(node);
        const double s        = spring[node];
        coefficient_force_[p] = 1 / (m[node] / (k * k) + damping_[p] / (2 * k) + s / 4);
        coefficient_now_[p]   = (2 * m[node] / (k * k) - s / 2) * coefficient_force_[p];
        coefficient_before_[p] =
          -(m[node] / (k * k) - damping_[p] / (2 * k) + s / 4) * coefficient_force_[p];
      }
    const int centre = at(grid_.intervals_x() / 2, grid_.intervals_y() / 2);
    interior_now_ = coefficient_now_[centre], interior_before_ = coefficient_before_[centre],
    interior_force_ = coefficient_force_[centre];
    loss_rate_      = 1 / (4 * k);
    interior_loss_  = damping_[centre] * loss_rate_;
    xi_loss_        = plate.stiffness_damping_s / (2 * k);
  }

  void
  FdtdScheme::set_levels(const std::vector<double> &now, const std::vector<double> &before)
  {
    for (int node = 0; node < grid_.size(); ++node)
      {
        const int p     = layout_.at(node);
        (*current_)[p]  = now[node];
        (*previous_)[p] = before[node];
        // w^{n-2} by linear extrapolation, for the velocity estimate of the first step.
        (*spare_)[p] = 2 * before[node] - now[node];
      }
    compute_previous_kw();
  }

  Eigen::VectorXd
  FdtdScheme::unpadded(const NodalArray &field) const
  {
    Eigen::VectorXd v(grid_.size());
    for (int node = 0; node < grid_.size(); ++node)
      v[node] = field[layout_.at(node)];
    return v;
  }

  void
  FdtdScheme::compute_previous_kw()
  {
    // K_b w^{n-1} for the first step after the state was set.
    const Eigen::VectorXd kw = grid_.bending_stiffness() * unpadded(*previous_);
    std::fill(kw_previous_->begin(), kw_previous_->end(), 0.0);
    for (int node = 0; node < grid_.size(); ++node)
      (*kw_previous_)[layout_.at(node)] = kw[node];
  }

  // ------------------------------------------------------------------- stepping

  double
  FdtdScheme::update(double *const force, const std::vector<int> &loaded)
  {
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
    apply_loads(force, loaded, loss);
    return loss;
  }

  void
  FdtdScheme::rotate()
  {
    if (xi_ratio_ > 0)
      std::swap(kw_previous_, kw_current_);
    NodalArray *oldest = previous_;
    previous_ = current_, current_ = spare_, spare_ = oldest;
  }

  // K u^n = (1 + r) K w^n - r K w^{n-1} with r = xi/k: each kernel applies K to w^n, keeps
  // the result for the next step and takes K w^{n-1} from the last one, so the xi term
  // costs no extra pass over the grid. No kernel adds the loads: the update is linear in
  // f, and apply_loads() adds g f at the few loaded nodes afterwards.
  template <bool with_xi>
  void
  FdtdScheme::update_interior(double *const __restrict next, double &loss)
  {
    // Rows in pairs (a single row at the end if their number is odd): the two rows share
    // four of the six rows their stencils read, so the pair loads each value once for both.
    // The edge-column nodes of the rows follow them while their neighbourhood is in the cache.
    // The pairs run in blocks of about interior_block_nodes nodes, in parallel from about
    // interior_parallel_nodes nodes on; each pair
    // keeps its losses apart, and they are added in the order of the rows afterwards: the
    // sum of one thread, for any number of threads.
    const int         first = 2, last = grid_.intervals_y() - 2;
    const std::size_t pairs = last >= first ? static_cast<std::size_t>((last - first) / 2 + 1) : 0;
    const std::size_t nodes_per_pair = 2 * static_cast<std::size_t>(grid_.intervals_x() + 1);
    pair_losses_.resize(pairs * pair_loss_terms);
    const std::size_t per_block = std::max<std::size_t>(1, interior_block_nodes / nodes_per_pair);
    parallel::for_blocks(pairs,
                         {per_block, per_block * (interior_parallel_nodes / interior_block_nodes)},
                         [&](const std::size_t begin, const std::size_t end) {
                           for (std::size_t g = begin; g < end; ++g)
                             update_row_pair<with_xi>(first + 2 * static_cast<int>(g),
                                                      last,
                                                      next,
                                                      &pair_losses_[g * pair_loss_terms]);
                         });
    for (std::size_t g = 0; g < pairs; ++g)
      {
        const int rows = first + 2 * static_cast<int>(g) + 1 <= last ? 2 : 1;
        for (int t = 0; t < 1 + 2 * rows; ++t)
          loss += pair_losses_[g * pair_loss_terms + t];
      }
  }

  template <bool with_xi>
  void
  FdtdScheme::update_row_pair(int j, const int last, double *const __restrict next, double *losses)
  {
    const int rows = j + 1 <= last ? 2 : 1;
    *losses        = 0;
    if (rows == 2)
      update_row_block<with_xi, 2>(j, next, *losses);
    else
      update_row_block<with_xi, 1>(j, next, *losses);
    for (const int end = j + rows; j < end; ++j)
      for (int e = 0; e < 4; e += 2)
        {
          *++losses = 0;
          update_node_pair<with_xi>(at(edges_.columns[e], j),
                                    &edges_.column_stencils[e * EdgeStencils::terms],
                                    next,
                                    *losses);
        }
  }

  template <bool with_xi, int rows>
  void
  FdtdScheme::update_row_block(const int j, double *const __restrict next, double &loss)
  {
    const int    count = grid_.intervals_x() - 3, stride = layout_.stride, first = at(2, j);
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
  FdtdScheme::update_node_pair(const int q,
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
    const int           s = layout_.stride;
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
  FdtdScheme::update_edge_rows(double *const __restrict next, double &loss)
  {
    constexpr int terms = EdgeStencils::terms;
    const int     count = grid_.intervals_x() - 3, stride = layout_.stride;
    const double *const __restrict w = current_->data(), *const __restrict wo = previous_->data();
    const double *const __restrict kw_before = kw_previous_->data();
    double *const __restrict kw_now          = kw_current_->data();
    const double r = xi_ratio_, X = xi_loss_;
    for (std::size_t row = 0; row < edges_.rows.size(); ++row)
      {
        // Columns 2 .. Nx-2: one stencil and one mass along the row, vectorised.
        const int    first = at(2, edges_.rows[row]);
        const double A = coefficient_now_[first], B = coefficient_before_[first],
                     G = coefficient_force_[first], L = damping_[first] * loss_rate_;
        double c[terms];
        std::copy_n(&edges_.row_stencils[row * terms], terms, c);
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
          update_node_pair<with_xi>(at(edges_.columns[e], edges_.rows[row]),
                                    &edges_.corner_stencils[(row * 4 + e) * terms],
                                    next,
                                    loss);
      }
  }

  void
  FdtdScheme::apply_loads(double *const f, const std::vector<int> &loaded, double &loss)
  {
    // The update is linear in f: the kernels leave the loads out and they are added here,
    // g f at each loaded node, with the change this makes to the node's loss (a node
    // listed twice is loaded once: its force is cleared when it is first met).
    double *const       up   = spare_->data();
    const double *const down = previous_->data(), *const kw_now = kw_current_->data(),
                        *const kw_before = kw_previous_->data();
    const double               rate = loss_rate_, x = xi_loss_;
    const bool                 with_xi = xi_ratio_ > 0;
    for (const int node : loaded)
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
  }

  // ------------------------------------------------------------------- accounts

  double
  FdtdScheme::drag_half_sum() const
  {
    double sum = 0;
    for (int node = 0; node < grid_.size(); ++node)
      {
        const int p = layout_.at(node);
        sum += damping_[p] * 0.5 * ((*current_)[p] + (*previous_)[p]);
      }
    return sum;
  }

  void
  FdtdScheme::subtract_spring_impulse(const double stiffness, const double k, double &impulse) const
  {
    for (const int corner : grid_.corners())
      {
        const int p = layout_.at(corner);
        impulse -= stiffness * ((*spare_)[p] + 2 * (*current_)[p] + (*previous_)[p]) / 4 * k;
      }
  }

  void
  FdtdScheme::save(std::ostream &out) const
  {
    for (const NodalArray *field : {previous_, current_, spare_, kw_previous_, kw_current_})
      binary::write_vector(out, *field);
  }

  void
  FdtdScheme::load(std::istream &in)
  {
    previous_ = &level_a_, current_ = &level_b_, spare_ = &level_c_;
    kw_previous_ = &kw_a_, kw_current_ = &kw_b_;
    for (NodalArray *field : {previous_, current_, spare_, kw_previous_, kw_current_})
      binary::read_vector(in, *field);
  }
} // namespace graindamp
