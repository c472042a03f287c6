#include "modal/modal_oscillators.h"

namespace graindamp
{
  ModalOscillators::ModalOscillators(const Eigen::VectorXd &omega2,
                                     const Eigen::VectorXd &damping,
                                     const Eigen::MatrixXd &dashpot_shapes,
                                     const double           dashpot_N_s_m,
                                     const double           time_step_s)
    : omega2_(omega2)
    , damping_(damping)
    , shapes_(dashpot_shapes)
    , dashpot_(dashpot_N_s_m)
    , dt_(time_step_s)
  {
    const Eigen::Index modes = omega2.size();
    displacement_coefficient_.resize(modes);
    for (Eigen::Index r = 0; r < modes; ++r)
      {
        step_.emplace_back(omega2[r], damping[r], dt_);
        displacement_coefficient_[r] = step_.back().displacement_per_load();
      }
    q_.setZero(modes), v_.setZero(modes), increment_.setZero(modes);
    force_.setZero(shapes_.rows());
    const Eigen::MatrixXd h =
      shapes_ * displacement_coefficient_.asDiagonal() * shapes_.transpose();
    dashpot_system_.compute(Eigen::MatrixXd::Identity(h.rows(), h.cols()) + (dashpot_ / dt_) * h);
  }

  void
  ModalOscillators::advance(const Eigen::VectorXd &modal_load)
  {
    // The step's start and the total load are kept in members: no N-sized allocation in a
    // plate step.
    q_start_ = q_, v_start_ = v_, load_ = modal_load;
    for (Eigen::Index r = 0; r < q_.size(); ++r)
      step_[r].advance(q_[r], v_[r], modal_load[r]);
    const bool dashpots  = shapes_.rows() > 0 && dashpot_ != 0;
    dashpot_dissipation_ = 0;
    if (dashpots)
      {
        // The dashpots' forces from the step taken without them, then their linear response.
        increment_              = q_ - q_start_;
        force_                  = dashpot_system_.solve(-(dashpot_ / dt_) * (shapes_ * increment_));
        dashpot_load_.noalias() = shapes_.transpose() * force_;
        for (Eigen::Index r = 0; r < q_.size(); ++r)
          {
            // The step is linear in the load: add the response to p_r from (q, v) = 0.
            double dq = 0, dv = 0;
            step_[r].advance(dq, dv, dashpot_load_[r]);
            q_[r] += dq, v_[r] += dv;
          }
        load_ += dashpot_load_;
      }
    increment_ = q_ - q_start_;
    if (dashpots)
      dashpot_dissipation_ = -force_.dot(shapes_ * increment_);
    modal_dissipation_ = 0;
    support_impulse_   = momentum_weights_.size() > 0 ? force_.sum() * dt_ : 0;
    for (Eigen::Index r = 0; r < q_.size(); ++r)
      {
        const double q = q_start_[r], v = v_start_[r], p = load_[r];
        modal_dissipation_ += damping_[r] * step_[r].velocity_square_integral(q, v, p);
        if (momentum_weights_.size() > 0)
          support_impulse_ -=
            momentum_weights_[r] *
            (damping_[r] * increment_[r] + omega2_[r] * step_[r].displacement_integral(q, v, p));
      }
  }

  double
  ModalOscillators::energy_J() const
  {
    return 0.5 * v_.squaredNorm() + 0.5 * q_.dot(omega2_.cwiseProduct(q_));
  }
} // namespace graindamp
