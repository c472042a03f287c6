#include "fem/lagrange_cell_basis.h"

namespace graindamp
{
  LagrangeCellBasis::LagrangeCellBasis(const std::vector<double> &support_points)
    : points_(support_points)
  {
    for (std::size_t a = 0; a < points_.size(); ++a)
      {
        double product = 1;
        for (std::size_t m = 0; m < points_.size(); ++m)
          if (m != a)
            product *= points_[a] - points_[m];
        denominators_.push_back(1 / product);
      }
  }

  // L_a(t) = prod_{m != a} (t - t_m) / (t_a - t_m); its derivative by the product rule,
  // sum_{l != a} prod_{m != a, l} (t - t_m), times the same denominator.
  void
  LagrangeCellBasis::evaluate_1d(const double t, double *value, double *derivative) const
  {
    const int n = static_cast<int>(points_.size());
    for (int a = 0; a < n; ++a)
      {
        double product = 1, sum = 0;
        for (int m = 0; m < n; ++m)
          if (m != a)
            {
              // Before multiplying by (t - t_m): the derivative of the partial product.
              sum     = sum * (t - points_[m]) + product;
              product = product * (t - points_[m]);
            }
        value[a]      = product * denominators_[a];
        derivative[a] = sum * denominators_[a];
      }
  }

  void
  LagrangeCellBasis::evaluate(const double xi,
                              const double eta,
                              double      *value,
                              double      *d_xi,
                              double      *d_eta) const
  {
    constexpr int largest = 8; // degree <= 7
    double        vx[largest], dx[largest], vy[largest], dy[largest];
    evaluate_1d(xi, vx, dx);
    evaluate_1d(eta, vy, dy);
    const int n = static_cast<int>(points_.size());
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a)
        {
          const int k = a + n * b;
          value[k]    = vx[a] * vy[b];
          d_xi[k]     = dx[a] * vy[b];
          d_eta[k]    = vx[a] * dy[b];
        }
  }
} // namespace graindamp
