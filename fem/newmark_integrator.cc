#include "fem/newmark_integrator.h"

#include "src/base/binary_io.h"

#include <chrono>
#include <stdexcept>

namespace graindamp
{
  namespace
  {
    void
    write_vector(std::ostream &out, const Eigen::VectorXd &v)
    {
      binary::write<Eigen::Index>(out, v.size());
      out.write(reinterpret_cast<const char *>(v.data()), v.size() * sizeof(double));
    }

    void
    read_vector(std::istream &in, Eigen::VectorXd &v)
    {
      const auto n = binary::read<Eigen::Index>(in);
      if (n != v.size())
        throw std::runtime_error("state file: a vector of " + std::to_string(n) + " values where " +
                                 std::to_string(v.size()) + " were expected");
      in.read(reinterpret_cast<char *>(v.data()), n * sizeof(double));
      if (!in)
        throw std::runtime_error("state file ends early");
    }
  } // namespace

  void
  NewmarkAverageAcceleration::set_system(const SparseMatrix &mass,
                                         const SparseMatrix &damping,
                                         const SparseMatrix &stiffness,
                                         const double        time_step_s)
  {
    const auto start             = std::chrono::steady_clock::now();
    mass_                        = &mass;
    damping_                     = &damping;
    stiffness_                   = &stiffness;
    dt_                          = time_step_s;
    const SparseMatrix effective = (4 / (dt_ * dt_)) * mass + (2 / dt_) * damping + stiffness;
    factor_ = std::make_unique<Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower>>();
    factor_->compute(effective);
    if (factor_->info() != Eigen::Success)
      throw std::runtime_error("Newmark: the effective matrix 4 M/dt^2 + 2 C/dt + K is not "
                               "positive definite");
    factor_nonzeros_ = factor_->cholmod().lnz;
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
  NewmarkAverageAcceleration::step(const Eigen::VectorXd &load)
  {
    rhs_              = 2 * load + z_;
    d_                = factor_->solve(rhs_);
    cd_.noalias()     = *damping_ * d_;
    kd_.noalias()     = *stiffness_ * d_;
    step_dissipation_ = d_.dot(cd_) / dt_;
    kw_ += kd_;
    z_ += 4 * load - (4 / dt_) * cd_ - 4 * kw_;
    // v_{n+1} = 2 d / dt - v_n, w_{n+1} = w_n + d.
    v_ = (2 / dt_) * d_ - v_;
    w_ += d_;
  }

  void
  NewmarkAverageAcceleration::save_state(std::ostream &out) const
  {
    binary::write_tag(out, "newmark");
    for (const Eigen::VectorXd *v : {&w_, &v_, &z_, &kw_, &d_})
      write_vector(out, *v);
    binary::write(out, step_dissipation_);
  }

  void
  NewmarkAverageAcceleration::load_state(std::istream &in)
  {
    binary::expect_tag(in, "newmark");
    for (Eigen::VectorXd *v : {&w_, &v_, &z_, &kw_, &d_})
      read_vector(in, *v);
    step_dissipation_ = binary::read<double>(in);
  }
} // namespace graindamp
