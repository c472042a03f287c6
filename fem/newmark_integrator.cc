#include "fem/newmark_integrator.h"

#include "src/base/binary_io.h"

#include <chrono>
#include <stdexcept>

namespace graindamp
{
  void
  NewmarkAverageAcceleration::set_system(const SparseMatrix    &mass,
                                         const SparseMatrix    &stiffness,
                                         const RayleighDamping &damping,
                                         const double           time_step_s)
  {
    const auto start = std::chrono::steady_clock::now();
    mass_            = &mass;
    stiffness_       = &stiffness;
    damping_         = damping;
    dt_              = time_step_s;
    const SparseMatrix effective =
      (4 / (dt_ * dt_)) * mass + (2 / dt_) * damping_matrix() + stiffness;
    factor_ = std::make_unique<Eigen::CholmodSimplicialLLT<SparseMatrix, Eigen::Lower>>();
    factor_->compute(effective);
    if (factor_->info() != Eigen::Success)
      throw std::runtime_error("Newmark: the effective matrix 4 M/dt^2 + 2 C/dt + K is not "
                               "positive definite");
    factor_nonzeros_ = factor_->cholmod().lnz;
    // Without the entries that are structurally zero (a plate may store M on the pattern
    // of K).
    mass_rows_ = mass;
    mass_rows_.prune(0.0);
    factorisation_time_ =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const Eigen::Index n = mass.rows();
    if (w_.size() != n)
      set_state(Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
    else
      update_history();
  }

  NewmarkAverageAcceleration::SparseMatrix
  NewmarkAverageAcceleration::damping_matrix() const
  {
    SparseMatrix c =
      damping_.mass_coefficient_1_s * *mass_ + damping_.stiffness_coefficient_s * *stiffness_;
    for (const auto &[dof, value] : damping_.diagonal_N_s_m)
      c.coeffRef(dof, dof) += value;
    return c;
  }

  void
  NewmarkAverageAcceleration::set_state(const Eigen::VectorXd &displacement,
                                        const Eigen::VectorXd &velocity)
  {
    w_ = displacement;
    v_ = velocity;
    d_.setZero(w_.size());
    step_dissipation_ = 0;
    update_history();
  }

  void
  NewmarkAverageAcceleration::update_history()
  {
    kw_                  = *stiffness_ * w_;
    z_                   = (4 / dt_) * (*mass_ * v_) - 2 * kw_;
    steps_since_refresh_ = 0;
  }

  void
  NewmarkAverageAcceleration::step(const Eigen::VectorXd &load)
  {
    const double rate = 1 / dt_, a = damping_.mass_coefficient_1_s,
                 b = damping_.stiffness_coefficient_s;
    rhs_           = 2 * load + z_;
    d_             = factor_->solve(rhs_);
    md_.noalias()  = mass_rows_ * d_;
    // K d from the solved equation (see the header), then C d = a M d + b K d + D d.
    kd_ = (rhs_ - (4 * rate * rate + 2 * a * rate) * md_) / (1 + 2 * b * rate);
    double diagonal_dissipation = 0;
    for (const auto &[dof, value] : damping_.diagonal_N_s_m)
      {
        kd_[dof] -= 2 * rate * value * d_[dof] / (1 + 2 * b * rate);
        diagonal_dissipation += value * d_[dof] * d_[dof];
      }
    // One pass: the dissipation d.C d / dt, K w_{n+1} = K w_n + K d, the history z_{n+1},
    // v_{n+1} = 2 d / dt - v_n and w_{n+1} = w_n + d.
    double dissipation = diagonal_dissipation;
    for (Eigen::Index i = 0; i < d_.size(); ++i)
      {
        const double cd = a * md_[i] + b * kd_[i];
        dissipation += d_[i] * cd;
        kw_[i] += kd_[i];
        z_[i] += 4 * (load[i] - rate * cd - kw_[i]);
        v_[i] = 2 * rate * d_[i] - v_[i];
        w_[i] += d_[i];
      }
    for (const auto &[dof, value] : damping_.diagonal_N_s_m)
      z_[dof] -= 4 * rate * value * d_[dof];
    step_dissipation_ = dissipation * rate;
    if (++steps_since_refresh_ == refresh_interval)
      update_history();
  }

  void
  NewmarkAverageAcceleration::save_state(std::ostream &out) const
  {
    binary::write_tag(out, "newmark");
    for (const Eigen::VectorXd *v : {&w_, &v_, &z_, &kw_, &d_})
      binary::write_vector(out, *v);
    binary::write(out, step_dissipation_);
    binary::write(out, steps_since_refresh_);
  }

  void
  NewmarkAverageAcceleration::load_state(std::istream &in)
  {
    binary::expect_tag(in, "newmark");
    for (Eigen::VectorXd *v : {&w_, &v_, &z_, &kw_, &d_})
      binary::read_vector(in, *v, v->size());
    step_dissipation_    = binary::read<double>(in);
    steps_since_refresh_ = binary::read<long>(in);
  }
} // namespace graindamp
