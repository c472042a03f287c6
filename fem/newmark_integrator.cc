#include "fem/newmark_integrator.h"

#include "src/base/binary_io.h"

#include <chrono>
#include <stdexcept>

namespace graindamp
{
  void
  NewmarkAverageAcceleration::set_system(const SparseMatrix &mass,
                                         const SparseMatrix &damping,
                                         const SparseMatrix &stiffness,
                                         const double        time_step_s)
  {
    const auto start             = std::chrono::steady_clock::now();
    mass_                        = &mass;
    stiffness_                   = &stiffness;
    dt_                          = time_step_s;
    const SparseMatrix effective = (4 / (dt_ * dt_)) * mass + (2 / dt_) * damping + stiffness;
    factor_ = std::make_unique<Eigen::CholmodSimplicialLLT<SparseMatrix, Eigen::Lower>>();
    factor_->compute(effective);
    if (factor_->info() != Eigen::Success)
      throw std::runtime_error("Newmark: the effective matrix 4 M/dt^2 + 2 C/dt + K is not "
                               "positive definite");
    factor_nonzeros_ = factor_->cholmod().lnz;
    // The common pattern: sums of sparse matrices keep the union of their patterns, in
    // the same order.
    const Eigen::SparseMatrix<double, Eigen::RowMajor> c = damping + 0.0 * stiffness,
                                                       k = 0.0 * damping + stiffness;
    row_start_.assign(c.outerIndexPtr(), c.outerIndexPtr() + c.rows() + 1);
    column_.assign(c.innerIndexPtr(), c.innerIndexPtr() + c.nonZeros());
    damping_values_.assign(c.valuePtr(), c.valuePtr() + c.nonZeros());
    stiffness_values_.assign(k.valuePtr(), k.valuePtr() + k.nonZeros());
    factorisation_time_ =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const Eigen::Index n = mass.rows();
    if (w_.size() != n)
      set_state(Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
    else
      update_history();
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
    kw_ = *stiffness_ * w_;
    z_  = (4 / dt_) * (*mass_ * v_) - 2 * kw_;
  }

  void
  NewmarkAverageAcceleration::multiply_damping_and_stiffness(const Eigen::VectorXd &x,
                                                             Eigen::VectorXd       &cx,
                                                             Eigen::VectorXd       &kx) const
  {
    const Eigen::Index n = x.size();
    cx.resize(n), kx.resize(n);
    for (Eigen::Index i = 0; i < n; ++i)
      {
        double c = 0, k = 0;
        for (int e = row_start_[i]; e < row_start_[i + 1]; ++e)
          {
            const double xj = x[column_[e]];
            c += damping_values_[e] * xj;
            k += stiffness_values_[e] * xj;
          }
        cx[i] = c, kx[i] = k;
      }
  }

  void
  NewmarkAverageAcceleration::step(const Eigen::VectorXd &load)
  {
    rhs_ = 2 * load + z_;
    d_   = factor_->solve(rhs_);
    multiply_damping_and_stiffness(d_, cd_, kd_);
    // One pass: the dissipation d.C d / dt, K w_{n+1} = K w_n + K d, the history z_{n+1},
    // v_{n+1} = 2 d / dt - v_n and w_{n+1} = w_n + d.
    const double rate        = 1 / dt_;
    double       dissipation = 0;
    for (Eigen::Index i = 0; i < d_.size(); ++i)
      {
        dissipation += d_[i] * cd_[i];
        kw_[i] += kd_[i];
        z_[i] += 4 * (load[i] - rate * cd_[i] - kw_[i]);
        v_[i] = 2 * rate * d_[i] - v_[i];
        w_[i] += d_[i];
      }
    step_dissipation_ = dissipation * rate;
  }

  void
  NewmarkAverageAcceleration::save_state(std::ostream &out) const
  {
    binary::write_tag(out, "newmark");
    for (const Eigen::VectorXd *v : {&w_, &v_, &z_, &kw_, &d_})
      binary::write_vector(out, *v);
    binary::write(out, step_dissipation_);
  }

  void
  NewmarkAverageAcceleration::load_state(std::istream &in)
  {
    binary::expect_tag(in, "newmark");
    for (Eigen::VectorXd *v : {&w_, &v_, &z_, &kw_, &d_})
      binary::read_vector(in, *v, v->size());
    step_dissipation_ = binary::read<double>(in);
  }
} // namespace graindamp
