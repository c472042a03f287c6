// The Rayleigh-Ritz reference solver for a free rectangular plate on corner springs.
//
// The mathematics, in the order the code follows it.
//
// 1. Energies. For a Kirchhoff plate of rigidity D and mass per area rho h,
//
//      U = 1/2 int D [ w_xx^2 + w_yy^2 + 2 nu w_xx w_yy + 2 (1 - nu) w_xy^2 ] dA
//          + 1/2 k sum_corners w(x_c)^2,
//      T = 1/2 int rho h  w_t^2 dA,
//
//    which is D [(w_xx + w_yy)^2 - 2 (1 - nu)(w_xx w_yy - w_xy^2)] written out. Inserting
//    w = sum_n c_n phi_n turns U and T into 1/2 c^T K c and 1/2 c'^T M c', and the
//    stationary points of U - omega^2 T are the solutions of K c = omega^2 M c.
//
// 2. Basis. phi_(i,j)(x, y) = P_i(xi) P_j(eta) with xi = 2x/a - 1, eta = 2y/b - 1. By the
//    chain rule d/dx = (2/a) d/dxi, d/dy = (2/b) d/deta, and dA = (a b / 4) dxi deta.
//
// 3. Tensor products. Every term of the integrands is a product of a function of xi and
//    one of eta, so each 2D integral is a product of two 1D integrals over [-1, 1]:
//
//      G_ik = int P_i P_k,     T_ik = int P_i' P_k',
//      B_ik = int P_i'' P_k,   S_ik = int P_i'' P_k''.
//
//    (G is diagonal, 2/(2i+1), by the orthogonality of the Legendre polynomials: the mass
//    matrix is diagonal.) With (A (x) C)_(ij),(kl) = A_ik C_jl the Kronecker product,
//    alpha = 2/a and beta = 2/b,
//
//      K = D (a b / 4) [ alpha^4 S (x) G + beta^4 G (x) S
//                        + nu alpha^2 beta^2 (B (x) B^T + B^T (x) B)
//                        + 2 (1 - nu) alpha^2 beta^2 T (x) T ],
//      M = rho h (a b / 4) G (x) G.
//
// 4. Points. A spring k between the plate's point p and the ground adds 1/2 k w(p)^2 = 1/2
//    c^T (k v v^T) c with v_(i,j) = P_i(xi_p) P_j(eta_p): four such terms for the corners,
//    where P_i(+-1) = (+-1)^i. An oscillator adds a row and column z:
//    1/2 k_s (z - v^T c)^2 gives k_s v v^T to the plate block, -k_s v to the coupling and
//    k_s to the diagonal; its mass m goes to the diagonal of M. A rocking sphere adds rows
//    u, v, phi_x, phi_y (ritz_plate.h): the tangential spring's 2 x 2 blocks, the weight's
//    W g_x, W g_y between u, v and the plate (g_x, g_y the slopes of the basis at its
//    point) and W L (g_x g_x^T + g_y g_y^T) to the plate block.
//
// 5. Numerics. The 1D integrals are computed by Gauss-Legendre quadrature with N points,
//    exact up to degree 2N - 1 (the highest integrand, P_{N-1}^2, has degree 2N - 2). The
//    nodes are the eigenvalues of the Jacobi matrix of the Legendre recurrence
//    (Golub-Welsch), polished by Newton's method on P_N; the weights follow from
//    w_q = 2 / ((1 - x_q^2) P_N'(x_q)^2). P_n, P_n' and P_n'' are evaluated by the
//    three-term recurrence and its derivatives, stable on all of [-1, 1].
//
//    The Ritz spectrum reaches omega_max^2 ~ 5e8 omega_1^2 at N = 26 (1e7 at N = 16; P_N''
//    grows like N^4 at the ends), and a symmetric eigensolver's error on every eigenvalue is
//    about 1e-16 omega_max^2: 1e-7 relative on omega_1^2, and rigid-body modes 1e-4 of
//    omega_1 away from zero, if K c = omega^2 M c were solved as it stands. So the problem is
//    solved shifted and inverted,
//
//      M c = mu (K + sigma M) c,   mu = 1 / (omega^2 + sigma),
//
//    with sigma of the size of the lowest elastic eigenvalues (K + sigma M is positive
//    definite also for a free plate). Eigen's GeneralizedSelfAdjointEigenSolver factors
//    K + sigma M by Cholesky, whose errors are small relative to the diagonal of each row
//    and column (and so to the stiffness of the smooth low modes), and solves a symmetric
//    problem of norm 1/sigma: the low eigenvalues, the ones wanted, come out with errors of
//    about 1e-16 (omega^2 + sigma) instead, the exact zero rows of K (the rigid-body
//    polynomials 1, xi, eta) give omega^2 = 0 to 1e-16 sigma, and only the top of the
//    spectrum, the Ritz method's least accurate part anyway, loses digits.
#include "validation/ritz/ritz_plate.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <stdexcept>
#include <utility>

namespace graindamp::ritz
{
  double
  RectangularPlate::flexural_rigidity_N_m() const
  {
    return youngs_modulus_Pa * std::pow(thickness_m, 3) /
           (12 * (1 - poissons_ratio * poissons_ratio));
  }



  double
  RectangularPlate::mass_per_area_kg_m2() const
  {
    return density_kg_m3 * thickness_m;
  }



  double
  RectangularPlate::mass_kg() const
  {
    return mass_per_area_kg_m2() * length_x_m * length_y_m;
  }



  namespace
  {
    // P_0 .. P_{count-1} and their first and second derivatives at xi, by
    //   (n+1) P_{n+1} = (2n+1) xi P_n - n P_{n-1},
    //   P'_{n+1}  = P'_{n-1}  + (2n+1) P_n,
    //   P''_{n+1} = P''_{n-1} + (2n+1) P'_n   (the derivative of the line above).
    struct LegendreValues
    {
      Eigen::VectorXd value;
      Eigen::VectorXd first_derivative;
      Eigen::VectorXd second_derivative;
    };



    LegendreValues
    legendre_values(const int count, const double xi)
    {
      LegendreValues p{Eigen::VectorXd::Zero(count),
                       Eigen::VectorXd::Zero(count),
                       Eigen::VectorXd::Zero(count)};
      p.value(0) = 1;
      if (count > 1)
        {
          p.value(1)            = xi;
          p.first_derivative(1) = 1;
        }
      for (int n = 1; n + 1 < count; ++n)
        {
          p.value(n + 1) = ((2 * n + 1) * xi * p.value(n) - n * p.value(n - 1)) / (n + 1);
          p.first_derivative(n + 1) = p.first_derivative(n - 1) + (2 * n + 1) * p.value(n);
          p.second_derivative(n + 1) =
            p.second_derivative(n - 1) + (2 * n + 1) * p.first_derivative(n);
        }
      return p;
    }



    struct QuadratureRule
    {
      Eigen::VectorXd points;
      Eigen::VectorXd weights;
    };



    // The n-point Gauss-Legendre rule on [-1, 1]. The recurrence
    //   xi P_k = k/(2k+1) P_{k-1} + (k+1)/(2k+1) P_{k+1}
    // in the orthonormal polynomials is a symmetric tridiagonal (Jacobi) matrix with zero
    // diagonal and off-diagonal k / sqrt(4k^2 - 1); its eigenvalues are the zeros of P_n.
    QuadratureRule
    gauss_legendre(const int n)
    {
      Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(n, n);
      for (int k = 1; k < n; ++k)
        jacobi(k, k - 1) = jacobi(k - 1, k) = k / std::sqrt(4.0 * k * k - 1);
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(jacobi, Eigen::EigenvaluesOnly);
      QuadratureRule rule{solver.eigenvalues(), Eigen::VectorXd(n)};
      for (int q = 0; q < n; ++q)
        {
          double &x = rule.points(q);
          for (int step = 0; step < 2; ++step) // Newton on P_n: the eigenvalues are close
            {
              const LegendreValues p = legendre_values(n + 1, x);
              x -= p.value(n) / p.first_derivative(n);
            }
          const double dp = legendre_values(n + 1, x).first_derivative(n);
          rule.weights(q) = 2 / ((1 - x * x) * dp * dp);
        }
      return rule;
    }



    // The four 1D integrals over [-1, 1] of section 3 at the top of this file.
    struct LegendreIntegrals
    {
      Eigen::MatrixXd value_value;   // G_ik = int P_i P_k
      Eigen::MatrixXd slope_slope;   // T_ik = int P_i' P_k'
      Eigen::MatrixXd second_value;  // B_ik = int P_i'' P_k
      Eigen::MatrixXd second_second; // S_ik = int P_i'' P_k''
    };



    LegendreIntegrals
    legendre_integrals(const int count)
    {
      const QuadratureRule rule = gauss_legendre(count);
      const auto           zero = Eigen::MatrixXd::Zero(count, count);
      LegendreIntegrals    integrals{zero, zero, zero, zero};
      for (int q = 0; q < rule.points.size(); ++q)
        {
          const LegendreValues p = legendre_values(count, rule.points(q));
          const double         w = rule.weights(q);
          integrals.value_value += w * p.value * p.value.transpose();
          integrals.slope_slope += w * p.first_derivative * p.first_derivative.transpose();
          integrals.second_value += w * p.second_derivative * p.value.transpose();
          integrals.second_second += w * p.second_derivative * p.second_derivative.transpose();
        }
      return integrals;
    }



    // (A (x) C)_(i N + j),(k N + l) = A_ik C_jl: the index of the basis function P_i P_j
    // is i N + j, the polynomial in xi the slow one.
    Eigen::MatrixXd
    kronecker(const Eigen::MatrixXd &a, const Eigen::MatrixXd &c)
    {
      Eigen::MatrixXd product(a.rows() * c.rows(), a.cols() * c.cols());
      for (int i = 0; i < a.rows(); ++i)
        for (int k = 0; k < a.cols(); ++k)
          product.block(i * c.rows(), k * c.cols(), c.rows(), c.cols()) = a(i, k) * c;
      return product;
    }



    // v_(i,j) = P_i(xi) P_j(eta), the values of the basis functions at a point.
    Eigen::VectorXd
    basis_values(const RectangularPlate &plate, const int n, const double x, const double y)
    {
      const Eigen::VectorXd px = legendre_values(n, 2 * x / plate.length_x_m - 1).value;
      const Eigen::VectorXd py = legendre_values(n, 2 * y / plate.length_y_m - 1).value;
      return kronecker(px, py);
    }

    // Their x- and y-derivatives at the point (the chain-rule factors 2/a, 2/b).
    std::pair<Eigen::VectorXd, Eigen::VectorXd>
    basis_slopes(const RectangularPlate &plate, const int n, const double x, const double y)
    {
      const LegendreValues px = legendre_values(n, 2 * x / plate.length_x_m - 1);
      const LegendreValues py = legendre_values(n, 2 * y / plate.length_y_m - 1);
      return {2 / plate.length_x_m * kronecker(px.first_derivative, py.value),
              2 / plate.length_y_m * kronecker(px.value, py.first_derivative)};
    }



    struct PlateMatrices
    {
      Eigen::MatrixXd stiffness;
      Eigen::MatrixXd mass;
    };



    // K and M of section 3, without the corner springs.
    PlateMatrices
    bending_matrices(const RectangularPlate &plate, const int n)
    {
      const LegendreIntegrals l     = legendre_integrals(n);
      const double            alpha = 2 / plate.length_x_m;
      const double            beta  = 2 / plate.length_y_m;
      const double            nu    = plate.poissons_ratio;
      const double            area  = plate.length_x_m * plate.length_y_m / 4;
      const Eigen::MatrixXd   bt    = l.second_value.transpose();

      const Eigen::MatrixXd curvatures =
        std::pow(alpha, 4) * kronecker(l.second_second, l.value_value) +
        std::pow(beta, 4) * kronecker(l.value_value, l.second_second) +
        nu * alpha * alpha * beta * beta *
          (kronecker(l.second_value, bt) + kronecker(bt, l.second_value)) +
        2 * (1 - nu) * alpha * alpha * beta * beta * kronecker(l.slope_slope, l.slope_slope);
      return {plate.flexural_rigidity_N_m() * area * curvatures,
              plate.mass_per_area_kg_m2() * area * kronecker(l.value_value, l.value_value)};
    }



    // The shift sigma of section 5: the scale of the plate's lowest elastic eigenvalues,
    // D / (rho h) (2 pi)^2 / (a b)^2 (the free square plate's first is 0.46 of it).
    double
    reference_eigenvalue_1_s2(const RectangularPlate &plate)
    {
      const double area = plate.length_x_m * plate.length_y_m;
      return plate.flexural_rigidity_N_m() / plate.mass_per_area_kg_m2() *
             std::pow(2 * M_PI / area, 2);
    }



    void
    check_input(const RectangularPlate                &plate,
                const int                              n,
                const std::vector<AttachedOscillator> &oscillators)
    {
      if (n < 2)
        throw std::invalid_argument("ritz: at least 2 terms per direction");
      if (!(plate.length_x_m > 0 && plate.length_y_m > 0 && plate.thickness_m > 0 &&
            plate.youngs_modulus_Pa > 0 && plate.density_kg_m3 > 0))
        throw std::invalid_argument("ritz: plate dimensions, E and rho must be positive");
      if (!(plate.poissons_ratio > -1 && plate.poissons_ratio < 0.5))
        throw std::invalid_argument("ritz: Poisson's ratio must be in (-1, 0.5)");
      if (!(plate.corner_stiffness_N_m >= 0))
        throw std::invalid_argument("ritz: corner stiffness must be >= 0");
      for (const AttachedOscillator &o : oscillators)
        {
          if (!(o.mass_kg > 0 && o.stiffness_N_m >= 0))
            throw std::invalid_argument("ritz: an oscillator needs m > 0 and k_s >= 0");
          if (o.rocks() && !(o.rotary_inertia_kg_m2 > 0 && o.weight_N >= 0 && o.lever_m >= 0))
            throw std::invalid_argument("ritz: a rocking sphere needs I > 0, W >= 0, L >= 0");
        }
    }



    // Section 4: the corner springs into the plate block, then the oscillators' rows and
    // columns (their parts also in `attachment`).
    struct AssembledSystem
    {
      PlateMatrices    system, attachment;
      std::vector<int> oscillator_rows;
    };

    // A vertical oscillator at plate row vector v and its row z: 1/2 k_s (z - v.c)^2,
    // 1/2 m z'^2.
    void
    add_vertical_oscillator(PlateMatrices            &a,
                            const int                 plate_dofs,
                            const int                 z,
                            const Eigen::VectorXd    &v,
                            const AttachedOscillator &osc)
    {
      a.stiffness.topLeftCorner(plate_dofs, plate_dofs) += osc.stiffness_N_m * v * v.transpose();
      a.stiffness.col(z).head(plate_dofs) = -osc.stiffness_N_m * v;
      a.stiffness.row(z).head(plate_dofs) = -osc.stiffness_N_m * v.transpose();
      a.stiffness(z, z)                   = osc.stiffness_N_m;
      a.mass(z, z)                        = osc.mass_kg;
    }

    // The sphere's rocking (AttachedOscillator): its rows u, v, phi_x, phi_y after z, the
    // plate's slope vectors gx, gy at its point.
    void
    add_rocking(PlateMatrices            &a,
                const int                 plate_dofs,
                const int                 z,
                const Eigen::VectorXd    &gx,
                const Eigen::VectorXd    &gy,
                const AttachedOscillator &osc)
    {
      const int    u = z + 1, v = z + 2, phi_x = z + 3, phi_y = z + 4;
      const double kt = osc.tangential_stiffness_N_m, lever = osc.lever_m, w = osc.weight_N;
      // 1/2 k_t (u - L phi_y)^2 + 1/2 k_t (v + L phi_x)^2
      a.stiffness(u, u) += kt, a.stiffness(phi_y, phi_y) += kt * lever * lever;
      a.stiffness(u, phi_y) -= kt * lever, a.stiffness(phi_y, u) -= kt * lever;
      a.stiffness(v, v) += kt, a.stiffness(phi_x, phi_x) += kt * lever * lever;
      a.stiffness(v, phi_x) += kt * lever, a.stiffness(phi_x, v) += kt * lever;
      // W (u w_x + v w_y) + 1/2 W L (w_x^2 + w_y^2)
      a.stiffness.col(u).head(plate_dofs) += w * gx, a.stiffness.row(u).head(plate_dofs) += w * gx;
      a.stiffness.col(v).head(plate_dofs) += w * gy, a.stiffness.row(v).head(plate_dofs) += w * gy;
      a.stiffness.topLeftCorner(plate_dofs, plate_dofs) +=
        w * lever * (gx * gx.transpose() + gy * gy.transpose());
      a.mass(u, u) = a.mass(v, v) = osc.mass_kg;
      a.mass(phi_x, phi_x) = a.mass(phi_y, phi_y) = osc.rotary_inertia_kg_m2;
    }

    AssembledSystem
    assembled_matrices(const RectangularPlate                &plate,
                       const int                              n,
                       const std::vector<AttachedOscillator> &oscillators)
    {
      const PlateMatrices bending    = bending_matrices(plate, n);
      const int           plate_dofs = n * n;
      int                 dofs       = plate_dofs;
      AssembledSystem     out;
      for (const AttachedOscillator &o : oscillators)
        out.oscillator_rows.push_back(dofs), dofs += o.dofs();
      auto zero      = [dofs] { return Eigen::MatrixXd::Zero(dofs, dofs); };
      out.system     = {zero(), zero()};
      out.attachment = {zero(), zero()};
      out.system.stiffness.topLeftCorner(plate_dofs, plate_dofs) = bending.stiffness;
      out.system.mass.topLeftCorner(plate_dofs, plate_dofs)      = bending.mass;

      for (const double x : {0.0, plate.length_x_m})
        for (const double y : {0.0, plate.length_y_m})
          {
            const Eigen::VectorXd v = basis_values(plate, n, x, y);
            out.system.stiffness.topLeftCorner(plate_dofs, plate_dofs) +=
              plate.corner_stiffness_N_m * v * v.transpose();
          }

      for (std::size_t o = 0; o < oscillators.size(); ++o)
        {
          const AttachedOscillator &osc = oscillators[o];
          const int                 z   = out.oscillator_rows[o];
          const Eigen::VectorXd     v   = basis_values(plate, n, osc.x_m, osc.y_m);
          add_vertical_oscillator(out.attachment, plate_dofs, z, v, osc);
          if (osc.rocks())
            {
              const auto [gx, gy] = basis_slopes(plate, n, osc.x_m, osc.y_m);
              add_rocking(out.attachment, plate_dofs, z, gx, gy, osc);
            }
        }
      out.system.stiffness += out.attachment.stiffness;
      out.system.mass += out.attachment.mass;
      return out;
    }
  } // namespace



  RitzModes
  solve_free_plate_on_corner_springs(const RectangularPlate                &plate,
                                     const int                              terms_per_direction,
                                     const std::vector<AttachedOscillator> &oscillators)
  {
    check_input(plate, terms_per_direction, oscillators);
    const AssembledSystem assembled = assembled_matrices(plate, terms_per_direction, oscillators);
    const PlateMatrices  &system    = assembled.system;

    // Section 5: M c = mu (K + sigma M) c with mu = 1 / (omega^2 + sigma), mu descending.
    const double shift_1_s2 = reference_eigenvalue_1_s2(plate);
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(
      system.mass, system.stiffness + shift_1_s2 * system.mass);
    if (solver.info() != Eigen::Success)
      throw std::runtime_error("ritz: the generalised eigensolver failed");

    RitzModes modes;
    modes.attachment_stiffness = assembled.attachment.stiffness;
    modes.attachment_mass      = assembled.attachment.mass;
    modes.oscillator_rows      = assembled.oscillator_rows;
    modes.terms_per_direction  = terms_per_direction;
    modes.length_x_m           = plate.length_x_m;
    modes.length_y_m           = plate.length_y_m;
    const int dofs             = static_cast<int>(solver.eigenvalues().size());
    modes.coefficients.resize(dofs, dofs);
    for (int k = 0; k < dofs; ++k)
      {
        const int    column = dofs - 1 - k; // the largest mu is the lowest omega^2
        const double mu     = solver.eigenvalues()(column);
        const double omega2 = 1 / mu - shift_1_s2;
        // Eigen normalises to c^T (K + sigma M) c = 1, so c^T M c = mu.
        modes.coefficients.col(k) = solver.eigenvectors().col(column) / std::sqrt(mu);
        modes.eigenvalues_1_s2.push_back(omega2);
        modes.frequencies_Hz.push_back(std::sqrt(std::max(0.0, omega2)) / (2 * M_PI));
      }
    return modes;
  }



  int
  RitzModes::mode_count() const
  {
    return static_cast<int>(eigenvalues_1_s2.size());
  }



  // w = sum c_ij P_i(xi) P_j(eta) = p_x^T C p_y with C_ij = c_(i N + j), and the slopes
  // with P' in place of P and the chain-rule factors 2/a, 2/b.
  PointValue
  RitzModes::evaluate(const int mode, const double x_m, const double y_m) const
  {
    const int             n  = terms_per_direction;
    const LegendreValues  px = legendre_values(n, 2 * x_m / length_x_m - 1);
    const LegendreValues  py = legendre_values(n, 2 * y_m / length_y_m - 1);
    const Eigen::VectorXd c  = coefficients.col(mode).head(n * n);
    // Row-major reading of c: C(i, j) = c(i N + j).
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>
      grid(c.data(), n, n);
    return {px.value.dot(grid * py.value),
            2 / length_x_m * px.first_derivative.dot(grid * py.value),
            2 / length_y_m * px.value.dot(grid * py.first_derivative)};
  }



  double
  RitzModes::oscillator_displacement(const int mode, const int oscillator) const
  {
    return coefficients(oscillator_rows.at(oscillator), mode);
  }



  double
  RitzModes::quadratic_form(const Eigen::MatrixXd &a, const int mode) const
  {
    const Eigen::VectorXd c = coefficients.col(mode);
    return c.dot(a * c);
  }



  double
  frequency_parameter(const RectangularPlate &plate, const double eigenvalue_1_s2)
  {
    const double omega = std::copysign(std::sqrt(std::abs(eigenvalue_1_s2)), eigenvalue_1_s2);
    return omega * plate.length_x_m * plate.length_x_m *
           std::sqrt(plate.mass_per_area_kg_m2() / plate.flexural_rigidity_N_m());
  }

  bool
  set_plate_option(RectangularPlate &p, const std::string &option, const double value)
  {
    double *const target = option == "--lx"  ? &p.length_x_m :
                           option == "--ly"  ? &p.length_y_m :
                           option == "--h"   ? &p.thickness_m :
                           option == "--E"   ? &p.youngs_modulus_Pa :
                           option == "--rho" ? &p.density_kg_m3 :
                           option == "--nu"  ? &p.poissons_ratio :
                           option == "--k"   ? &p.corner_stiffness_N_m :
                                               nullptr;
    if (target)
      *target = value;
    return target != nullptr;
  }
} // namespace graindamp::ritz
