// What a semi-implicit stiffness damping would cost and gain on the `fdtd` plate.
//
// The explicit scheme (fdtd/fdtd_plate.h) takes xi K_b (w^n - w^{n-1}) / k, which bounds
// its step by k^2 lambda_b + 2 xi k lambda_b <= 4: with xi sqrt(lambda_b) >> 1 (fine grids,
// thick plates) the step falls like 1 / (xi lambda_b), like h^4, where the undamped bound
// 2 / sqrt(lambda_b) falls like h^2. Centring the term, xi K_b (w^{n+1} - w^{n-1}) / (2k),
// makes it purely dissipative and the bound the undamped one, at the price of a solve per
// step with
//     A = M / k^2 + C / (2k) + xi K_b / (2k)   (+ the springs' K_s / 4),
// SPD and constant: a sparse Cholesky factor once, or conjugate gradients (Jacobi
// preconditioner, warm start 2 w^n - w^{n-1}, to 1e-12 relative: the energy balance checks
// the update to about that). For each case it prints the two bounds, the explicit step's
// time, the semi-implicit step's (the same stencil work plus the solve) and the cost of a
// simulated second both ways: the gain is their ratio. Medians of --repeat runs, one core.
//
//   build/validation/bench_fdtd_xi [--repeat 3]
#include "fdtd/fdtd_plate.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace graindamp;

namespace
{
  using Clock        = std::chrono::steady_clock;
  using SparseMatrix = Eigen::SparseMatrix<double>;

  double
  seconds(const Clock::time_point start)
  {
    return std::chrono::duration<double>(Clock::now() - start).count();
  }

  double
  median(std::vector<double> v)
  {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  }

  struct Case
  {
    std::string label;
    double      thickness_m, spacing_m;
  };

  Eigen::VectorXd
  random_state(const int n, const unsigned seed)
  {
    std::mt19937                           random(seed);
    std::uniform_real_distribution<double> u(-1e-6, 1e-6);
    Eigen::VectorXd                        w(n);
    for (int i = 0; i < n; ++i)
      w[i] = u(random);
    return w;
  }

  // Seconds per explicit step of the production kernels, at 0.9 of their bound.
  double
  explicit_step_s(FdtdPlate &plate, const long steps)
  {
    plate.initialize(0.9 * plate.stable_time_step(), 0);
    const Eigen::VectorXd     w = random_state(plate.grid().size(), 1);
    const std::vector<double> level(w.data(), w.data() + w.size());
    plate.set_displacement(level, level);
    const auto start = Clock::now();
    for (long n = 0; n < steps; ++n)
      plate.advance(PlateLoads());
    return seconds(start) / steps;
  }

  struct SemiImplicit
  {
    double factor_s = 0, cholesky_solve_s = 0, cg_solve_s = 0, cg_iterations = 0;
    long   factor_nonzeros = 0;
  };

  // The semi-implicit step's solve at k = 0.9 of the undamped bound, after `settle` steps
  // that let the random start's highest modes decay as they would in a run.
  SemiImplicit
  semi_implicit_solve(const KirchhoffGridOperator &grid,
                      const PlateDescription      &p,
                      const double                 k,
                      const long                   steps)
  {
    const int       n = grid.size();
    SparseMatrix    Kb(grid.bending_stiffness());
    Eigen::VectorXd m = Eigen::Map<const Eigen::VectorXd>(grid.mass().data(), n);
    Eigen::VectorXd c = p.mass_damping_1_s * m;
    SparseMatrix    A = (p.stiffness_damping_s / (2 * k)) * Kb;
    for (int i = 0; i < n; ++i)
      A.coeffRef(i, i) += m[i] / (k * k) + c[i] / (2 * k);
    SemiImplicit                       r;
    auto                               start = Clock::now();
    Eigen::SimplicialLLT<SparseMatrix> cholesky(A);
    r.factor_s        = seconds(start);
    r.factor_nonzeros = static_cast<long>(cholesky.matrixL().nestedExpression().nonZeros());
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper> cg(A);
    cg.setTolerance(1e-12);
    // w^{n+1} from A w^{n+1} = 2M/k^2 w^n - K_b w^n - (M/k^2 - C/(2k) - xi K_b/(2k)) w^{n-1}.
    Eigen::VectorXd w = random_state(n, 2), wo = w, next(n);
    double          cholesky_s = 0, cg_s = 0, iterations = 0;
    for (long step = 0; step < steps; ++step)
      {
        const Eigen::VectorXd rhs = (2 * m / (k * k)).cwiseProduct(w) - Kb * w -
                                    (m / (k * k) - c / (2 * k)).cwiseProduct(wo) +
                                    (p.stiffness_damping_s / (2 * k)) * (Kb * wo);
        start = Clock::now();
        next  = cholesky.solve(rhs);
        cholesky_s += seconds(start);
        start                       = Clock::now();
        const Eigen::VectorXd guess = 2 * w - wo;
        const Eigen::VectorXd x     = cg.solveWithGuess(rhs, guess);
        cg_s += seconds(start);
        iterations += cg.iterations();
        wo = w, w = next;
      }
    r.cholesky_solve_s = cholesky_s / steps;
    r.cg_solve_s       = cg_s / steps;
    r.cg_iterations    = iterations / steps;
    return r;
  }
} // namespace

int
main(int argc, char **argv)
{
  int repeat = 3;
  for (int a = 1; a < argc; ++a)
    if (!std::strcmp(argv[a], "--repeat") && a + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++a]));
  const std::vector<Case> cases = {{"paper, 5 mm grid", 0.01, 0.005},
                                   {"paper, 2.5 mm grid", 0.01, 0.0025},
                                   {"paper, 1.25 mm grid", 0.01, 0.00125},
                                   {"h = 50 mm, 5 mm grid", 0.05, 0.005},
                                   {"h = 200 mm, 5 mm grid", 0.2, 0.005}};
  std::printf("%-22s %10s %10s %8s %11s %11s %9s %11s %9s %8s %8s\n",
              "case",
              "k_xi s",
              "k_0 s",
              "k0/kxi",
              "expl. s",
              "chol. s",
              "L nnz",
              "CG s",
              "CG its",
              "gain ch",
              "gain CG");
  for (const Case &c : cases)
    {
      PlateDescription p; // Table 1, with the paper's losses (validation/scenes/paper.prm)
      p.thickness_m         = c.thickness_m;
      p.mass_damping_1_s    = 20;
      p.stiffness_damping_s = 5e-7;
      p.poissons_ratio      = 0.388;
      FdtdPlate           plate(p, c.spacing_m);
      const double        k_xi  = plate.stable_time_step();
      const double        k_0   = 2 / std::sqrt(plate.largest_bending_eigenvalue());
      const long          steps = std::max(20L, 2000000L / plate.grid().size());
      std::vector<double> explicit_s, cholesky_s, cg_s;
      SemiImplicit        semi;
      for (int r = 0; r < repeat; ++r)
        {
          explicit_s.push_back(explicit_step_s(plate, steps));
          semi = semi_implicit_solve(plate.grid(), p, 0.9 * k_0, std::max(5L, steps / 20));
          cholesky_s.push_back(semi.cholesky_solve_s);
          cg_s.push_back(semi.cg_solve_s);
        }
      // The cost of a simulated second: explicit at 0.9 k_xi; semi-implicit at 0.9 k_0,
      // the stencil work of an explicit step plus the solve.
      const double e = median(explicit_s), per_second_explicit = e / (0.9 * k_xi);
      const double chol = (e + median(cholesky_s)) / (0.9 * k_0);
      const double cg   = (e + median(cg_s)) / (0.9 * k_0);
      std::printf("%-22s %10.3g %10.3g %8.3g %11.3g %11.3g %9ld %11.3g %9.1f %8.3g %8.3g\n",
                  c.label.c_str(),
                  k_xi,
                  k_0,
                  k_0 / k_xi,
                  e,
                  median(cholesky_s),
                  semi.factor_nonzeros,
                  median(cg_s),
                  semi.cg_iterations,
                  per_second_explicit / chol,
                  per_second_explicit / cg);
      std::fflush(stdout);
    }
  std::printf("gain > 1: the semi-implicit step simulates a second faster than the explicit one\n");
  return 0;
}
