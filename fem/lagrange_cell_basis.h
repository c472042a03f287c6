// The tensor-product Lagrange basis of a FE_Q(p) cell, evaluated at a point of the
// reference square [0, 1]^2 without deal.II: the value and the gradient of each of its
// (p + 1)^2 shape functions, in lexicographic order (function a + (p + 1) b is
// L_a(xi) L_b(eta), L_a the 1D Lagrange polynomial of support point a).
//
// A contact reads and loads the plate at its point every DEM step. deal.II's
// FE_Q::shape_value() would do the same arithmetic through a virtual call per function;
// here it is (p + 1) 1D polynomials in each direction and (p + 1)^2 products, a few hundred
// flops for p = 3. tests/test_fem_plate.cc checks it against FE_Q's own shape functions.
#pragma once

#include <vector>

namespace graindamp
{
  class LagrangeCellBasis
  {
  public:
    // `support_points`: the 1D support points on [0, 1], ascending.
    explicit LagrangeCellBasis(const std::vector<double> &support_points);

    int
    size() const
    {
      return static_cast<int>(points_.size() * points_.size());
    }
    // value[k], d_xi[k], d_eta[k] for the k-th shape function at (xi, eta) in [0, 1]^2
    // (derivatives with respect to the reference coordinates).
    void
    evaluate(double xi, double eta, double *value, double *d_xi, double *d_eta) const;

  private:
    // The 1D polynomials and their derivatives at t.
    void
    evaluate_1d(double t, double *value, double *derivative) const;

    std::vector<double> points_;
    std::vector<double> denominators_; // 1 / prod_{m != a} (t_a - t_m)
  };
} // namespace graindamp
