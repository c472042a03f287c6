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
    coefficients_.resize(modes, ExactModalStep::coefficient_count);
    for (Eigen::Index r = 0; r < modes; ++r)
      {
        double c[ExactModalStep::coefficient_count];
        ExactModalStep(omega2[r], damping[r], dt_).coefficients(c);
        for (int j = 0; j < ExactModalStep::coefficient_count; ++j)
          coefficients_(r, j) = c[j];
      }
    displacement_coefficient_ = coefficients_.col(qp);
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
    // plate step. Each line below runs over all modes, a kind of coefficient at a time (the
    // columns of coefficients_), in vector registers.
    q_start_ = q_, v_start_ = v_, load_ = modal_load;
    const auto c = [this](const int kind) { return coefficients_.col(kind).array(); };
    q_.array() += c(qq) * q_start_.array() + c(qv) * v_start_.array() + c(qp) * load_.array();
    v_.array() += c(vq) * q_start_.array() + c(vv) * v_start_.array() + c(vp) * load_.array();
    const bool dashpots  = shapes_.rows() > 0 && dashpot_ != 0;
    dashpot_dissipation_ = 0;
    if (dashpots)
      {
        // The dashpots' forces from the step taken without them, then their linear response
        // (the step's response to a load from (q, v) = 0).
        increment_              = q_ - q_start_;
        force_                  = dashpot_system_.solve(-(dashpot_ / dt_) * (shapes_ * increment_));
        dashpot_load_.noalias() = shapes_.transpose() * force_;
        q_.array() += c(qp) * dashpot_load_.array();
        v_.array() += c(vp) * dashpot_load_.array();
        load_ += dashpot_load_;
      }
    increment_ = q_ - q_start_;
    if (dashpots)
      dashpot_dissipation_ = -force_.dot(shapes_ * increment_);
    // c_r int v_r^2 dt and int q_r dt from the step's start and load.
    const auto q = q_start_.array(), v = v_start_.array(), p = load_.array();
    modal_dissipation_ =
      (damping_.array() * (c(w_qq) * q * q + c(w_vv) * v * v + c(w_pp) * p * p +
                           2 * (c(w_qv) * q * v + c(w_qp) * q * p + c(w_vp) * v * p)))
        .sum();
    support_impulse_ = 0;
    if (momentum_weights_.size() > 0)
      support_impulse_ =
        force_.sum() * dt_ -
        (momentum_weights_.array() * (damping_.array() * increment_.array() +
                                      omega2_.array() * (c(iq_q) * q + c(iq_v) * v + c(iq_p) * p)))
          .sum();
  }

  double
  ModalOscillators::energy_J() const
  {
    return 0.5 * v_.squaredNorm() + 0.5 * q_.dot(omega2_.cwiseProduct(q_));
  }
} // namespace graindamp
