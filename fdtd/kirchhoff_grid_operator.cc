#include "fdtd/kirchhoff_grid_operator.h"

#include <Eigen/Dense>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace graindamp
{
  namespace
  {
    // A linear functional of the nodal values: sum of coefficient * w[node].
    struct Functional
    {
      int    node[4];
      double coefficient[4];
      int    size;
    };

    // Adds weight * (a b^T + b a^T) / 2 ... as weight * a_i b_j for all i, j (the caller
    // passes both orders for mixed terms, so the result is symmetric).
    void
    add_product(std::vector<Eigen::Triplet<double>> &triplets,
                const Functional                    &a,
                const Functional                    &b,
                const double                         weight)
    {
      for (int r = 0; r < a.size; ++r)
        for (int c = 0; c < b.size; ++c)
          triplets.emplace_back(a.node[r], b.node[c], weight * a.coefficient[r] * b.coefficient[c]);
    }
  } // namespace

  KirchhoffGridOperator::KirchhoffGridOperator(const PlateDescription &plate,
                                               const int               intervals_x,
                                               const int               intervals_y)
    : nx_(intervals_x)
    , ny_(intervals_y)
    , hx_(plate.length_x_m / intervals_x)
    , hy_(plate.length_y_m / intervals_y)
  {
    assemble(plate);
    mark_standard_rows();
  }

  std::vector<int>
  KirchhoffGridOperator::corners() const
  {
    return {index(0, 0), index(nx_, 0), index(0, ny_), index(nx_, ny_)};
  }

  void
  KirchhoffGridOperator::assemble(const PlateDescription &plate)
  {
    const double D = plate.flexural_rigidity_N_m(), nu = plate.poissons_ratio;
    const double area = hx_ * hy_;
    auto         d_xx = [&](const int i, const int j) {
      return Functional{{index(i - 1, j), index(i, j), index(i + 1, j)},
                        {1 / (hx_ * hx_), -2 / (hx_ * hx_), 1 / (hx_ * hx_)},
                        3};
    };
    auto d_yy = [&](const int i, const int j) {
      return Functional{{index(i, j - 1), index(i, j), index(i, j + 1)},
                        {1 / (hy_ * hy_), -2 / (hy_ * hy_), 1 / (hy_ * hy_)},
                        3};
    };
    // w_xy at the centre of the cell with lower-left node (i, j).
    auto d_xy = [&](const int i, const int j) {
      const double c = 1 / area;
      return Functional{{index(i, j), index(i + 1, j), index(i, j + 1), index(i + 1, j + 1)},
                        {c, -c, -c, c},
                        4};
    };

    std::vector<Eigen::Triplet<double>> t;
    t.reserve(static_cast<std::size_t>(size()) * 60);
    for (int j = 0; j <= ny_; ++j)
      for (int i = 0; i <= nx_; ++i)
        {
          const bool inner_x = i > 0 && i<nx_, inner_y = j> 0 && j < ny_;
          if (inner_x && inner_y)
            {
              // D/2 W (X^2 + Y^2 + 2 nu X Y)
              const Functional X = d_xx(i, j), Y = d_yy(i, j);
              add_product(t, X, X, D * area);
              add_product(t, Y, Y, D * area);
              add_product(t, X, Y, D * area * nu);
              add_product(t, Y, X, D * area * nu);
            }
          else if (inner_x) // on y = 0 or y = Ly: (1 - nu^2) w_xx^2, half weight
            add_product(t, d_xx(i, j), d_xx(i, j), D * 0.5 * area * (1 - nu * nu));
          else if (inner_y) // on x = 0 or x = Lx
            add_product(t, d_yy(i, j), d_yy(i, j), D * 0.5 * area * (1 - nu * nu));
        }
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) // D/2 W 2 (1 - nu) Z^2
        add_product(t, d_xy(i, j), d_xy(i, j), D * area * 2 * (1 - nu));
    bending_.resize(size(), size());
    bending_.setFromTriplets(t.begin(), t.end());
    bending_.makeCompressed();
    for (const int c : corners())
      t.emplace_back(c, c, plate.corner_stiffness_N_m);
    stiffness_.resize(size(), size());
    stiffness_.setFromTriplets(t.begin(), t.end());
    stiffness_.makeCompressed();

    mass_.assign(size(), 0);
    for (int j = 0; j <= ny_; ++j)
      for (int i = 0; i <= nx_; ++i)
        mass_[index(i, j)] = plate.mass_per_area_kg_m2() * area * (i == 0 || i == nx_ ? 0.5 : 1) *
                             (j == 0 || j == ny_ ? 0.5 : 1);

    // D hx hy (d_xxxx + d_yyyy + 2 d_xxyy)
    const double a = 1 / std::pow(hx_, 4), b = 1 / std::pow(hy_, 4),
                 c = 1 / (hx_ * hx_ * hy_ * hy_);
    stencil_       = {D * area * (6 * a + 6 * b + 8 * c),
                      D * area * (-4 * a - 4 * c),
                      D * area * (-4 * b - 4 * c),
                      D * area * 2 * c,
                      D * area * a,
                      D * area * b};
  }

  void
  KirchhoffGridOperator::mark_standard_rows()
  {
    standard_.assign(size(), false);
    const Stencil &s = stencil_;
    for (int j = 2; j <= ny_ - 2; ++j)
      for (int i = 2; i <= nx_ - 2; ++i)
        {
          const int row = index(i, j);
          // The expected row, then compare with what was assembled.
          const std::pair<int, double> expected[13] = {{index(i, j), s.centre},
                                                       {index(i - 1, j), s.x1},
                                                       {index(i + 1, j), s.x1},
                                                       {index(i, j - 1), s.y1},
                                                       {index(i, j + 1), s.y1},
                                                       {index(i - 1, j - 1), s.diagonal},
                                                       {index(i + 1, j - 1), s.diagonal},
                                                       {index(i - 1, j + 1), s.diagonal},
                                                       {index(i + 1, j + 1), s.diagonal},
                                                       {index(i - 2, j), s.x2},
                                                       {index(i + 2, j), s.x2},
                                                       {index(i, j - 2), s.y2},
                                                       {index(i, j + 2), s.y2}};
          double                       matched = 0, total = 0;
          int                          entries = 0;
          for (SparseMatrix::InnerIterator it(stiffness_, row); it; ++it)
            {
              total += std::abs(it.value());
              ++entries;
              for (const auto &[col, value] : expected)
                if (it.col() == col && std::abs(it.value() - value) <= 1e-10 * std::abs(s.centre))
                  matched += std::abs(it.value());
            }
          standard_[row] = entries == 13 && std::abs(matched - total) <= 1e-12 * total;
        }
  }

  double
  KirchhoffGridOperator::largest_eigenvalue(const SparseMatrix &stiffness) const
  {
    // Lanczos on S = M^{-1/2} K M^{-1/2} (symmetric) by the three-term recurrence, until the
    // largest Ritz value has settled to 1e-12 (checked every 10 steps). Only two Lanczos
    // vectors are kept (memory and time linear in the grid size); without
    // reorthogonalisation converged Ritz values repeat as "ghosts", but the largest Ritz
    // value still converges to lambda_max from below. Returned: that value plus its
    // residual bound |beta_m s_m|, so that the estimate does not fall short.
    const int       n         = size();
    const int       max_steps = std::min(n, 2000);
    Eigen::VectorXd inv_sqrt_m(n);
    for (int k = 0; k < n; ++k)
      inv_sqrt_m[k] = 1 / std::sqrt(mass_[k]);
    auto apply = [&](const Eigen::VectorXd &v) -> Eigen::VectorXd {
      return inv_sqrt_m.cwiseProduct(stiffness * inv_sqrt_m.cwiseProduct(v));
    };
    using Tridiagonal = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>;
    auto tridiagonal  = [](const std::vector<double> &alpha,
                          const std::vector<double> &beta,
                          const int                  m,
                          const int                  options) {
      Eigen::VectorXd diagonal = Eigen::Map<const Eigen::VectorXd>(alpha.data(), m);
      Eigen::VectorXd off      = Eigen::Map<const Eigen::VectorXd>(beta.data(), std::max(m - 1, 0));
      Tridiagonal     eigen;
      eigen.computeFromTridiagonal(diagonal, off, options);
      return eigen;
    };

    std::mt19937                     random(12345);
    std::normal_distribution<double> normal;
    Eigen::VectorXd                  q(n), q_before = Eigen::VectorXd::Zero(n);
    for (int k = 0; k < n; ++k)
      q[k] = normal(random);
    q.normalize();
    std::vector<double> alpha, beta;
    double              last = 0;
    int                 m    = 0;
    for (; m < max_steps; ++m)
      {
        Eigen::VectorXd v = apply(q);
        alpha.push_back(q.dot(v));
        v -= alpha[m] * q + (m > 0 ? beta[m - 1] : 0.0) * q_before;
        beta.push_back(v.norm());
        // Eigen's tridiagonal QR does not end on inf or NaN: a stiffness or mass beyond the
        // range of double (the plate's parameters bound it, Scene::load) must stop here.
        if (!std::isfinite(alpha[m]) || !std::isfinite(beta[m]))
          throw std::overflow_error("fdtd: the plate's stiffness over its mass overflows a "
                                    "double (Plate/Young's modulus, Thickness or Density)");
        const bool ended = beta[m] <= 1e-14 * std::abs(alpha[m]) || m + 1 == max_steps;
        if ((m + 1) % 10 == 0 || ended)
          {
            const double top =
              tridiagonal(alpha, beta, m + 1, Eigen::EigenvaluesOnly).eigenvalues()[m];
            if (ended || std::abs(top - last) <= 1e-12 * top)
              break;
            last = top;
          }
        q_before = q;
        q        = v / beta[m];
      }
    const int         steps = m + 1;
    const Tridiagonal eigen = tridiagonal(alpha, beta, steps, Eigen::ComputeEigenvectors);
    return eigen.eigenvalues()[steps - 1] +
           std::abs(beta[steps - 1] * eigen.eigenvectors()(steps - 1, steps - 1));
  }
} // namespace graindamp
