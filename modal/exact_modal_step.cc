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

  ExactModalStep::ExactModalStep(const double stiffness_1_s2,
                                 const double damping_1_s,
                                 const double time_step_s)
  {
    // In the balanced variables (q, v / W, p / W^2), W = max(omega, 1e-3 / dt), the
    // system's entries are omega dt and c dt: the exponential of dt S in (q, v, p) itself
    // mixes entries of size k dt and dt, and its scaling and squaring lost up to 8 digits
    // (1.5e-8 after 1e4 steps at omega dt = 0.3).
    const double    w  = std::max(std::sqrt(stiffness_1_s2), 1e-3 / time_step_s);
    const double    dt = time_step_s;
    Eigen::Matrix3d x;
    x << 0, w * dt, 0, -stiffness_1_s2 / w * dt, -damping_1_s * dt, w * dt, 0, 0, 0;
    const Eigen::Matrix3d e = exponential_minus_identity(x);
    qq_ = e(0, 0), qv_ = e(0, 1) / w, qp_ = e(0, 2) / (w * w);
    vq_ = w * e(1, 0), vv_ = e(1, 1), vp_ = e(1, 2) / w;

    // The integrals in the balanced variables y_b = D y, D = diag(1, 1/w, 1/w^2), over
    // sigma = t / dt in [0, 1]; back in (q, v, p): int q dt = dt (phi1 D y)_0 and
    // int v^2 dt = dt w^2 y^T D W_b D y.
    using Matrix6d              = Eigen::Matrix<double, 6, 6>;
    Matrix6d a                  = Matrix6d::Zero();
    a.topLeftCorner<3, 3>()     = x;
    a.topRightCorner<3, 3>()    = Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d phi1  = Matrix6d(a.exp()).topRightCorner<3, 3>();
    Matrix6d              b     = Matrix6d::Zero();
    b.topLeftCorner<3, 3>()     = -x.transpose();
    b(1, 4)                     = 1; // e2 e2^T, e2 the (balanced) velocity
    b.bottomRightCorner<3, 3>() = x;
    const Matrix6d        eb    = b.exp();
    const Eigen::Matrix3d gram =
      eb.bottomRightCorner<3, 3>().transpose() * eb.topRightCorner<3, 3>();
    const double d[3] = {1, 1 / w, 1 / (w * w)};
    for (int j = 0; j < 3; ++j)
      iq_[j] = dt * phi1(0, j) * d[j];
    auto entry = [&](const int i, const int j) {
      return dt * w * w * 0.5 * (gram(i, j) + gram(j, i)) * d[i] * d[j];
    };
    w_[0] = entry(0, 0), w_[1] = entry(1, 1), w_[2] = entry(2, 2);
    w_[3] = entry(0, 1), w_[4] = entry(0, 2), w_[5] = entry(1, 2);
  }
} // namespace graindamp
