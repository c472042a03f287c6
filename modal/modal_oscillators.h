// The kept modes of a plate, q_r'' + c_r q_r' + omega_r^2 q_r = p_r (mass-normalised,
// c_r = mu + xi omega_r^2), each advanced exactly over the step under its modal load held
// constant (ExactModalStep), plus point dashpots, which do not diagonalise: their modal
// matrix c sum_j phi(x_j) phi(x_j)^T is full, of rank the number of dashpots.
//
// The dashpots are implicit. Over a step each exerts the constant force
//     f_j = -c (w_j^{n+1} - w_j^n) / dt,
// its velocity averaged over the step, with w_j = sum_r phi_r(x_j) q_r. The exact step is
// linear in the load, Delta q_r = Delta q_r^free + b_r (p_r + sum_j phi_r(x_j) f_j), with
// b_r its displacement coefficient, so f solves the small symmetric system
//     (I + (c / dt) H) f = -(c / dt) Delta w^free,   H_jk = sum_r phi_r(x_j) b_r phi_r(x_k)
// (4 x 4 for the corners; H is formed and factorised once). Why this form: a constant
// force does the work f . Delta w over the step exactly, so the dashpots take
// c |Delta w|^2 / dt >= 0 out of the modes in every step, at any c and any dt: unconditionally
// stable. An explicit dashpot (the force from the velocity at t_n) is stable only while
// c dt sum_r phi_r(x_j)^2 stays below about 1, which 1e4 N s/m already reaches. (A
// coefficient c < 0 is accepted: the `fem` plate's C = mu M + xi K + (c_d - xi k) at the
// corners, projected, gives c = c_d - xi k, which the modes' own xi omega^2 outweighs.)
//
// The accounts of a step, each from the step's exact integrals (ExactModalStep): the
// modes' dissipation sum_r c_r int v_r^2 dt plus the dashpots' -f . Delta w, and the
// impulse of the forces that are not loads, -sum_r m_r (c_r Delta q_r + omega_r^2 int q_r dt)
// + sum_j f_j dt, with m_r = 1^T M phi_r (the plate's momentum is m . v).
#pragma once

#include "modal/exact_modal_step.h"

#include <Eigen/Dense>

#include <vector>

namespace graindamp
{
  class ModalOscillators
  {
  public:
    ModalOscillators() = default;
    // omega2[r] = omega_r^2, damping[r] = c_r; dashpot_shapes(j, r) = phi_r(x_j).
    ModalOscillators(const Eigen::VectorXd &omega2,
                     const Eigen::VectorXd &damping,
                     const Eigen::MatrixXd &dashpot_shapes,
                     double                 dashpot_N_s_m,
                     double                 time_step_s);

    // The momentum of mode r per unit modal velocity, 1^T M phi_r (kg), for the supports'
    // impulse (zero if never set).
    void
    set_momentum_weights(const Eigen::VectorXd &weights)
    {
      momentum_weights_ = weights;
    }

    // One step under the modal loads p (N per unit modal mass).
    void
    advance(const Eigen::VectorXd &modal_load);

    Eigen::VectorXd &
    displacement()
    {
      return q_;
    }
    Eigen::VectorXd &
    velocity()
    {
      return v_;
    }
    const Eigen::VectorXd &
    displacement() const
    {
      return q_;
    }
    const Eigen::VectorXd &
    velocity() const
    {
      return v_;
    }
    // 1/2 |v|^2 + 1/2 sum omega_r^2 q_r^2 (J, for mass-normalised modes).
    double
    energy_J() const;
    // The dashpots' forces over the last step and the energy they took, c |Delta w|^2 / dt.
    const Eigen::VectorXd &
    dashpot_forces_N() const
    {
      return force_;
    }
    double
    dashpot_dissipation_J() const
    {
      return dashpot_dissipation_;
    }
    // The last step's dissipation by the modes' damping, sum_r c_r int v_r^2 dt (J).
    double
    modal_dissipation_J() const
    {
      return modal_dissipation_;
    }
    // The last step's impulse of the supports and the damping on the plate (N s).
    double
    support_impulse_N_s() const
    {
      return support_impulse_;
    }
    // The last step's increment of q.
    const Eigen::VectorXd &
    increment() const
    {
      return increment_;
    }

  private:
    // Each mode's ExactModalStep coefficients, a row per mode, a column per kind.
    enum Coefficient
    {
      qq,
      qv,
      qp,
      vq,
      vv,
      vp,
      iq_q,
      iq_v,
      iq_p,
      w_qq,
      w_vv,
      w_pp,
      w_qv,
      w_qp,
      w_vp
    };
    Eigen::Matrix<double, Eigen::Dynamic, ExactModalStep::coefficient_count> coefficients_;
    Eigen::VectorXd              omega2_, damping_, displacement_coefficient_, q_, v_, force_;
    Eigen::VectorXd              momentum_weights_, increment_;
    Eigen::VectorXd              q_start_, v_start_, load_, dashpot_load_; // step buffers
    Eigen::MatrixXd              shapes_;
    Eigen::LDLT<Eigen::MatrixXd> dashpot_system_;
    double                       dashpot_ = 0, dt_ = 0, dashpot_dissipation_ = 0;
    double                       modal_dissipation_ = 0, support_impulse_ = 0;
  };
} // namespace graindamp
