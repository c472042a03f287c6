#include "modal/exact_modal_step.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include <unsupported/Eigen/MatrixFunctions>

namespace graindamp
{
  namespace
  {
    // exp(X) - I, accurate to round-off relative to its own entries. For a small X (the
    // DEM's regime, omega dt << 1) exp(X) lies within eps of I and subtracting I would keep
    // only the digits of that rounding: there it is X phi1(X), phi1(X) = sum_j X^j / (j+1)!,
    // summed directly (for |X| <= 1/2, 25 terms leave less than 1e-30). Otherwise the
    // scaling-and-squaring Pade exponential, whose entries are then not close to I's.
    Eigen::Matrix3d
    exponential_minus_identity(const Eigen::Matrix3d &x)
    {
      if (x.cwiseAbs().colwise().sum().maxCoeff() > 0.5)
        return x.exp() - Eigen::Matrix3d::Identity();
      Eigen::Matrix3d term = Eigen::Matrix3d::Identity(), phi1 = Eigen::Matrix3d::Identity();
      for (int j = 1; j <= 25; ++j)
        {
          term = term * x / (j + 1.0);
          phi1 += term;
        }
      return x * phi1;
    }
  } // namespace

  namespace
  {
    // The balanced system over a step h: X = h S in (q, v / w, p / w^2), w = max(omega,
    // 1e-3 / h). Its entries are omega h and c h: the exponential of h S in (q, v, p) itself
    // mixes entries of size k h and h, and its scaling and squaring lost up to 8 digits
    // (1.5e-8 after 1e4 steps at omega h = 0.3).
    struct Balanced
    {
      Eigen::Matrix3d x;
      double          w;
    };

    Balanced
    balanced(const double k, const double c, const double h)
    {
      const double w = std::max(std::sqrt(k), 1e-3 / h);
      Balanced     b{Eigen::Matrix3d(), w};
      b.x << 0, w * h, 0, -k / w * h, -c * h, w * h, 0, 0, 0;
      return b;
    }

    // exp(X) - I in (q, v, p): the step's increments.
    Eigen::Matrix3d
    increments(const Balanced &b)
    {
      const Eigen::Matrix3d e    = exponential_minus_identity(b.x);
      const double          d[3] = {1, 1 / b.w, 1 / (b.w * b.w)};
      Eigen::Matrix3d       m;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          m(i, j) = e(i, j) * d[j] / d[i];
      return m;
    }
  } // namespace

  ExactModalStep::ExactModalStep(const double stiffness_1_s2,
                                 const double damping_1_s,
                                 const double time_step_s)
  {
    const double          k = stiffness_1_s2, c = damping_1_s, dt = time_step_s;
    const Eigen::Matrix3d e = increments(balanced(k, c, dt));
    dq_per_q_ = e(0, 0), dq_per_v_ = e(0, 1), dq_per_load_ = e(0, 2);
    dv_per_q_ = e(1, 0), dv_per_v_ = e(1, 1), dv_per_load_ = e(1, 2);

    // The integrals over a sub-step h = dt / 2^levels short enough that omega h and c h are
    // at most 1 (Van Loan's block exp(-X^T) grows as e^{c h}: at c dt ~ 1e3, a pseudo-mode
    // on stiff corner springs, it overflowed), then doubled: over [0, 2h]
    //     int q = iq(h) . y + iq(h) . A(h) y,   int v^2 = y^T (W(h) + A(h)^T W(h) A(h)) y,
    // A(h) the augmented map over h. In the balanced variables y_b = D y, D = diag(1, 1/w,
    // 1/w^2), over sigma = t / h in [0, 1]: int q = h (phi1 D y)_0, int v^2 = h w^2 y^T D W_b D y.
    int levels = 0;
    while (std::max(std::sqrt(std::max(k, 0.0)), std::abs(c)) * dt / std::ldexp(1.0, levels) > 1 &&
           levels < 60)
      ++levels;
    const double   h             = std::ldexp(dt, -levels);
    const Balanced b             = balanced(k, c, h);
    using Matrix6d               = Eigen::Matrix<double, 6, 6>;
    Matrix6d a                   = Matrix6d::Zero();
    a.topLeftCorner<3, 3>()      = b.x;
    a.topRightCorner<3, 3>()     = Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d phi1   = Matrix6d(a.exp()).topRightCorner<3, 3>();
    Matrix6d              vl     = Matrix6d::Zero();
    vl.topLeftCorner<3, 3>()     = -b.x.transpose();
    vl(1, 4)                     = 1; // e2 e2^T, e2 the (balanced) velocity
    vl.bottomRightCorner<3, 3>() = b.x;
    const Matrix6d        eb     = vl.exp();
    const Eigen::Matrix3d gram_b =
      eb.bottomRightCorner<3, 3>().transpose() * eb.topRightCorner<3, 3>();
    const double       d[3] = {1, 1 / b.w, 1 / (b.w * b.w)};
    Eigen::RowVector3d iq;
    Eigen::Matrix3d    gram;
    for (int i = 0; i < 3; ++i)
      {
        iq[i] = h * phi1(0, i) * d[i];
        for (int j = 0; j < 3; ++j)
          gram(i, j) = h * b.w * b.w * 0.5 * (gram_b(i, j) + gram_b(j, i)) * d[i] * d[j];
      }
    Eigen::Matrix3d map = Eigen::Matrix3d::Identity() + increments(b);
    for (int level = 0; level < levels; ++level)
      {
        iq   = iq + iq * map;
        gram = gram + map.transpose() * gram * map;
        map  = map * map;
      }
    for (int j = 0; j < 3; ++j)
      q_integral_[j] = iq[j];
    v2_integral_[0] = gram(0, 0), v2_integral_[1] = gram(1, 1), v2_integral_[2] = gram(2, 2);
    v2_integral_[3] = gram(0, 1), v2_integral_[4] = gram(0, 2), v2_integral_[5] = gram(1, 2);
  }
} // namespace graindamp
