// Newmark's average-acceleration scheme (beta = 1/4, gamma = 1/2) for a linear
// second-order system M w'' + C w' + K w = f, with M, K symmetric (M and
// K + 2 C / dt + 4 M / dt^2 positive definite), Rayleigh damping plus a diagonal part,
// C = a M + b K + D (a plate's Eq. (1) losses and its point dashpots), and the load held
// constant over each step, f = f_{n+1/2} (the coupler's average of the window). With
// d = w_{n+1} - w_n, the trapezoidal rule
//     w_{n+1} = w_n + dt (v_n + v_{n+1}) / 2,
//     M (v_{n+1} - v_n) / dt + C (v_{n+1} + v_n) / 2 + K (w_{n+1} + w_n) / 2 = f
// gives, eliminating v_{n+1} = 2 d / dt - v_n,
//     A d = 2 f + z_n,   A = 4 M / dt^2 + 2 C / dt + K,   z_n = 4 M v_n / dt - 2 K w_n,
//     z_{n+1} = z_n + 4 f - 4 C d / dt - 4 K w_{n+1},   K w_{n+1} = K w_n + K d.
// A is factorised once by CHOLMOD's simplicial LL^T with its fill-reducing ordering (a 2-D
// plate's factors are too small for the supernodal one's BLAS-3 to pay), and a step is one
// back-substitution (validation/bench_fem.py times it). K d needs no product with K, since
// the solved equation reads
//     (4 / dt^2 + 2 a / dt) M d + (1 + 2 b / dt) K d + 2 D d / dt = 2 f + z_n:
// a step costs one solve and one product with M, whose pattern holds only each cell's own
// dofs (K's interior-penalty faces also couple neighbouring cells). The recovered K d
// carries the solve's residual, about eps (4 / dt^2) |M d|, round-off that does not cancel
// from step to step; K w and z are recomputed from the state every refresh_interval steps
// so that it does not accumulate: undamped, the energy drifts by about 10 eps per step.
//
// Energy. Multiplying the second equation by d = dt (v_{n+1} + v_n) / 2 gives, exactly,
//     E_{n+1} - E_n = f . d - d . C d / dt,   E = 1/2 v.M v + 1/2 w.K w:
// unconditionally stable, no numerical damping; a mode's period is lengthened by
// (omega dt)^2 / 12 (relative). The integrator knows nothing of what it steps (MFEM's way).
#pragma once

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>

#include <iosfwd>
#include <memory>
#include <utility>
#include <vector>

namespace graindamp
{
  // C = a M + b K + D, D diagonal (given at the dofs where it is not zero).
  struct RayleighDamping
  {
    double                              mass_coefficient_1_s    = 0;
    double                              stiffness_coefficient_s = 0;
    std::vector<std::pair<int, double>> diagonal_N_s_m;
  };

  class NewmarkAverageAcceleration
  {
  public:
    using SparseMatrix = Eigen::SparseMatrix<double>;

    // Forms and factorises A for the step dt; refused (std::runtime_error) if A is not
    // positive definite. The state is kept (z is recomputed for the new C and dt).
    void
    set_system(const SparseMatrix    &mass,
               const SparseMatrix    &stiffness,
               const RayleighDamping &damping,
               double                 time_step_s);
    // C as a matrix (for the supports' share of the damping force).
    SparseMatrix
    damping_matrix() const;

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

    static constexpr long refresh_interval = 256;

    const SparseMatrix *mass_ = nullptr, *stiffness_ = nullptr;
    RayleighDamping     damping_;
    double              dt_ = 0;
    std::unique_ptr<Eigen::CholmodSimplicialLLT<SparseMatrix, Eigen::Lower>> factor_;
    // M in compressed rows, for its product with d.
    Eigen::SparseMatrix<double, Eigen::RowMajor> mass_rows_;
    Eigen::VectorXd                              w_, v_, z_, kw_, d_, md_, kd_, rhs_;
    double step_dissipation_ = 0, factorisation_time_ = 0, factor_nonzeros_ = 0;
    long   steps_since_refresh_ = 0;
  };
} // namespace graindamp
