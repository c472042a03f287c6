// The exact one-step map of a damped modal oscillator
//     q'' + c q' + k q = p,      c = 2 zeta omega = mu + xi omega^2,  k = omega^2,
// (unit modal mass) under a load p held constant over the step dt:
//     [q; v]_{n+1} = A [q; v]_n + b p.
// A and b are the blocks of exp(dt S) for the augmented system y = (q, v, p),
//     S = [0 1 0; -k -c 1; 0 0 0],
// computed once per mode by scaling and squaring with a Pade approximant (Eigen's
// MatrixFunctions). The textbook closed forms (Nigam & Jennings 1969; Chopra, Table
// 5.2.1) lose digits when omega dt is small, the DEM's regime (a relative error near
// 2.5e-5 at omega dt = 1e-4, shared/REFERENCES.md); the exponential does not, covers
// omega = 0 (a rigid mode: free flight) and any damping, and is stable at any step.
//
// The increments are kept rather than the map itself, q_{n+1} = q + (A11 - 1) q + ...,
// with A - I computed as such (exact_modal_step.cc): at small omega dt, A11 - 1 ~ -k dt^2/2
// would otherwise be rounded next to 1 in every step, the same way, and drift.
//
// Two integrals over the step, for the plate's accounts, from block exponentials (Van
// Loan 1978, "Computing integrals involving the matrix exponential") over a sub-step short
// enough for them (omega h, c h <= 1), doubled up to the step:
//     int q dt   = q_integral . (q, v, p)             the support's impulse (k int q dt),
//     int v^2 dt = (q, v, p) W (q, v, p)^T            the damping's dissipation (c int v^2),
// with int_0^1 exp(sigma X) d sigma the upper right block of exp([X I; 0 0]) and
// W_b = int_0^1 exp(sigma X^T) e2 e2^T exp(sigma X) d sigma = F^T G from
// exp([-X^T e2 e2^T; 0 X]) = [. G; 0 F]. They make the energy identity
//     Delta(v^2 + k q^2) / 2 = p Delta q - c int v^2 dt
// a check of the step rather than a definition of the dissipation.
#pragma once

namespace graindamp
{
  class ExactModalStep
  {
  public:
    ExactModalStep() = default;
    ExactModalStep(double stiffness_1_s2, double damping_1_s, double time_step_s);

    // One step of (q, v) under the load p (per unit modal mass, m/s^2 for a mass-normalised
    // mode).
    void
    advance(double &q, double &v, const double p) const
    {
      const double dq = dq_per_q_ * q + dq_per_v_ * v + dq_per_load_ * p;
      const double dv = dv_per_q_ * q + dv_per_v_ * v + dv_per_load_ * p;
      q += dq;
      v += dv;
    }

    // The displacement a unit load gives over one step from rest (b's first entry).
    double
    displacement_per_load() const
    {
      return dq_per_load_;
    }

    // int q dt over the step from (q, v) under p (m s).
    double
    displacement_integral(const double q, const double v, const double p) const
    {
      return q_integral_[0] * q + q_integral_[1] * v + q_integral_[2] * p;
    }
    // int v^2 dt over the step from (q, v) under p (m^2 / s).
    double
    velocity_square_integral(const double q, const double v, const double p) const
    {
      return v2_integral_[0] * q * q + v2_integral_[1] * v * v + v2_integral_[2] * p * p +
             2 * (v2_integral_[3] * q * v + v2_integral_[4] * q * p + v2_integral_[5] * v * p);
    }

    // The coefficients in the order qq, qv, qp, vq, vv, vp (A - I and b, by rows), int q dt
    // by (q, v, p), W's qq, vv, pp, qv, qp, vp: for a caller that steps many modes at once,
    // by kind of coefficient (ModalOscillators).
    static constexpr int coefficient_count = 15;
    void
    coefficients(double out[coefficient_count]) const
    {
      const double all[coefficient_count] = {dq_per_q_,
                                             dq_per_v_,
                                             dq_per_load_,
                                             dv_per_q_,
                                             dv_per_v_,
                                             dv_per_load_,
                                             q_integral_[0],
                                             q_integral_[1],
                                             q_integral_[2],
                                             v2_integral_[0],
                                             v2_integral_[1],
                                             v2_integral_[2],
                                             v2_integral_[3],
                                             v2_integral_[4],
                                             v2_integral_[5]};
      for (int j = 0; j < coefficient_count; ++j)
        out[j] = all[j];
    }

  private:
    // The step's increments, A - I and b by rows:
    //     Delta q = (A11 - 1) q + A12 v + b1 p,   Delta v = A21 q + (A22 - 1) v + b2 p.
    double dq_per_q_ = 0, dq_per_v_ = 0, dq_per_load_ = 0;
    double dv_per_q_ = 0, dv_per_v_ = 0, dv_per_load_ = 0;
    // int q dt over the step = q_integral_ . (q, v, p).
    double q_integral_[3] = {};
    // int v^2 dt over the step = y^T W y, y = (q, v, p), W symmetric: its entries W_qq,
    // W_vv, W_pp, W_qv, W_qp, W_vp.
    double v2_integral_[6] = {};
  };
} // namespace graindamp
