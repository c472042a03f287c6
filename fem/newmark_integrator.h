// Newmark's average-acceleration scheme (beta = 1/4, gamma = 1/2) for a linear
// second-order system
//     M w'' + C w' + K w = f,
// with M, C, K symmetric (M and K + 2 C / dt + 4 M / dt^2 positive definite), and the load
// held constant over each step, f = f_{n+1/2} (the coupler's average of the window).
//
// The scheme. With d = w_{n+1} - w_n,
//     w_{n+1} = w_n + dt (v_n + v_{n+1}) / 2,
//     M (v_{n+1} - v_n) / dt + C (v_{n+1} + v_n) / 2 + K (w_{n+1} + w_n) / 2 = f,
// that is the trapezoidal rule; eliminating v_{n+1} = 2 d / dt - v_n,
//     A d = 2 f + z_n,   A = 4 M / dt^2 + 2 C / dt + K,   z_n = 4 M v_n / dt - 2 K w_n.
// A is symmetric positive definite: it is factorised once (sparse Cholesky, CHOLMOD's
// simplicial LL^T with its fill-reducing ordering: on these matrices its solves are 1.8
// times faster than the supernodal ones, 87 against 157 us at 1369 dofs and 1.2 against
// 2.1 ms at 7225, with Debian's reference BLAS), and a step is one back-substitution.
// The history vector follows from the scheme itself,
//     z_{n+1} = z_n + 4 f - 4 C d / dt - 4 K w_{n+1},   K w_{n+1} = K w_n + K d,
// so a step costs one solve and one pass over the common pattern of C and K that forms
// C d and K d together (the energy accounts need both anyway).
//
// Energy. Multiplying the second equation by d = dt (v_{n+1} + v_n) / 2 gives, exactly,
//     E_{n+1} - E_n = f . d - d . C d / dt,   E = 1/2 v.M v + 1/2 w.K w:
// unconditionally stable, no numerical damping, and the scheme's dissipation over the
// step is d . C d / dt, summed here from C d. Undamped, E is conserved to round-off.
// Accuracy: the period of a mode is lengthened by (omega dt)^2 / 12 (relative).
//
// The integrator knows nothing of what it steps (MFEM's way): the plate hands it M, C, K.
#pragma once

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>

#include <iosfwd>
#include <memory>
#include <vector>

namespace graindamp
{
  class NewmarkAverageAcceleration
  {
  public:
    using SparseMatrix = Eigen::SparseMatrix<double>;

    // Forms and factorises A for the step dt; refused (std::runtime_error) if A is not
    // positive definite. The state is kept (z is recomputed for the new C and dt).
    void
    set_system(const SparseMatrix &mass,
               const SparseMatrix &damping,
               const SparseMatrix &stiffness,
               double              time_step_s);

    // Puts the system at (w, v).
    void
    set_state(const Eigen::VectorXd &displacement, const Eigen::VectorXd &velocity);
    // One step under the load f (constant over the step).
    void
    step(const Eigen::VectorXd &load);

    const Eigen::VectorXd &
    displacement() const
    {
      return w_;
    }
    const Eigen::VectorXd &
    velocity() const
    {
      return v_;
    }
    // w_{n+1} - w_n of the last step.
    const Eigen::VectorXd &
    increment() const
    {
      return d_;
    }
    // d . C d / dt of the last step (J).
    double
    step_dissipation_J() const
    {
      return step_dissipation_;
    }
    // K w (kept with the state: the strain energy is w . K w / 2).
    const Eigen::VectorXd &
    stiffness_times_displacement() const
    {
      return kw_;
    }

    // Cost and size of the factorisation.
    double
    factorisation_time_s() const
    {
      return factorisation_time_;
    }
    double
    factor_nonzeros() const
    {
      return factor_nonzeros_;
    }

    // The state (w, v, z, K w and the last step's increment), bit for bit.
    void
    save_state(std::ostream &out) const;
    void
    load_state(std::istream &in);

  private:
    void
    update_history();

    const SparseMatrix *mass_ = nullptr, *stiffness_ = nullptr;
    double              dt_ = 0;
    std::unique_ptr<Eigen::CholmodSimplicialLLT<SparseMatrix, Eigen::Lower>> factor_;
    // C and K on their common pattern (compressed rows; both symmetric), for the fused
    // product.
    std::vector<int>    row_start_, column_;
    std::vector<double> damping_values_, stiffness_values_;
    void
                    multiply_damping_and_stiffness(const Eigen::VectorXd &x,
                                                   Eigen::VectorXd       &cx,
                                                   Eigen::VectorXd       &kx) const;
    Eigen::VectorXd w_, v_, z_, kw_, d_, cd_, kd_, rhs_;
    double          step_dissipation_ = 0, factorisation_time_ = 0, factor_nonzeros_ = 0;
  };
} // namespace graindamp
