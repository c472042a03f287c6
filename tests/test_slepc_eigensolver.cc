// The SLEPc eigen-solver (modal/slepc_eigensolver.h) on the FDTD plate operator
// (fdtd/kirchhoff_grid_operator.h, lumped mass):
// - on a coarse grid, free and on soft corner springs, its 30 lowest eigenvalues agree with
//   a dense solve of the same pencil to 1e-9 in (lambda - lambda_dense) / (|lambda| + |sigma|);
// - on a free square plate the three zero modes come out (|lambda| tiny against the first
//   elastic one) and so do both members of the degenerate pair of elastic modes 4 and 5,
//   equal to 1e-8, as the independent block subspace iteration of fdtd/fdtd_modes.h finds;
// - the vectors are M-orthonormal to 1e-10; the residuals are below the tolerance on grids
//   coarse enough for rounding to allow it, and at their rounding floor on finer ones;
// - MUMPS, CHOLMOD and PETSc's own Cholesky give the same eigenvalues to 1e-9;
// - more pairs than the problem has, or a single iteration, return what converged, without
//   throwing; bad requests, failed factorisations and an indefinite K - sigma M throw (the
//   latter seen by MUMPS' count of negative pivots even when no eigenvalue found is below
//   sigma);
// - repeated calls give the same pairs and leave no PETSc object behind.
// DISABLED_TimingOnA200By200Grid reports the time split of 50 modes on 40 401 nodes for each
// inner solver (run with --gtest_also_run_disabled_tests).
#include "fdtd/fdtd_modes.h"
#include "fdtd/kirchhoff_grid_operator.h"
#include "modal/slepc_eigensolver.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <petsclog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using namespace graindamp;

namespace
{
  // The 0.5 m x 0.5 m x 10 mm acrylic plate of the paper, or another size of it.
  PlateDescription
  acrylic_plate(const double length_x, const double length_y, const double nu = 0.388)
  {
    PlateDescription p;
    p.length_x_m     = length_x;
    p.length_y_m     = length_y;
    p.poissons_ratio = nu;
    return p;
  }

  // sigma = -(0.3 omega_1)^2, with omega_1 the free square plate's first elastic mode
  // (Leissa: omega a^2 sqrt(rho h / D) = 13.468) for a = sqrt(Lx Ly): a tenth of the first
  // elastic eigenvalue, below zero.
  double
  shift_for(const PlateDescription &p)
  {
    const double area = p.length_x_m * p.length_y_m;
    const double omega1 =
      13.468 / area * std::sqrt(p.flexural_rigidity_N_m() / p.mass_per_area_kg_m2());
    return -std::pow(0.3 * omega1, 2);
  }

  SparseMatrixRows
  mass_matrix(const KirchhoffGridOperator &grid)
  {
    SparseMatrixRows M(grid.size(), grid.size());
    M.reserve(Eigen::VectorXi::Constant(grid.size(), 1));
    for (int p = 0; p < grid.size(); ++p)
      M.insert(p, p) = grid.mass()[p];
    M.makeCompressed();
    return M;
  }

  EigenPairs
  solve(const KirchhoffGridOperator &grid,
        const int                    count,
        const double                 sigma,
        const std::string           &inner_solver = "mumps")
  {
    EigenRequest request{count, sigma};
    request.inner_solver = inner_solver;
    return lowest_eigenpairs(grid.stiffness(), mass_matrix(grid), request);
  }

  // All eigenvalues of the pencil (K, M), ascending, by a dense solve.
  Eigen::VectorXd
  dense_eigenvalues(const KirchhoffGridOperator &grid)
  {
    const Eigen::MatrixXd K = Eigen::MatrixXd(grid.stiffness());
    const Eigen::MatrixXd M = Eigen::MatrixXd(mass_matrix(grid));
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(K, M, Eigen::EigenvaluesOnly);
    return dense.eigenvalues();
  }

  // max_k |a_k - b_k| / (|b_k| + |sigma|) over the first `count`.
  double
  largest_scaled_difference(const std::vector<double> &a,
                            const Eigen::VectorXd     &b,
                            const double               sigma,
                            const int                  count)
  {
    double largest = 0;
    for (int k = 0; k < count; ++k)
      largest = std::max(largest, std::abs(a[k] - b[k]) / (std::abs(b[k]) + std::abs(sigma)));
    return largest;
  }

  Eigen::VectorXd
  as_vector(const std::vector<double> &values)
  {
    return Eigen::Map<const Eigen::VectorXd>(values.data(), values.size());
  }

  void
  print_timing(const EigenPairs &pairs)
  {
    std::printf("  %s\n  %d of %d converged in %d restarts, %d solves; set-up %.3f s, "
                "factorisation %.3f s, iterations %.3f s, verification %.3f s\n",
                pairs.solver.c_str(),
                pairs.converged,
                pairs.requested,
                pairs.iterations,
                pairs.linear_solves,
                pairs.setup_s,
                pairs.factorisation_s,
                pairs.iteration_s,
                pairs.verification_s);
  }

  // Counts the PETSc objects created and destroyed while it exists, through PETSc's
  // object-logging hooks (the previous hooks, if any, still called).
  class PetscObjectCensus
  {
  public:
    PetscObjectCensus()
      : previous_create_(PetscLogPHC)
      , previous_destroy_(PetscLogPHD)
    {
      created_ = destroyed_ = 0;
      chained_create_       = previous_create_;
      chained_destroy_      = previous_destroy_;
      PetscLogPHC           = &PetscObjectCensus::on_create;
      PetscLogPHD           = &PetscObjectCensus::on_destroy;
    }
    ~PetscObjectCensus()
    {
      PetscLogPHC = previous_create_;
      PetscLogPHD = previous_destroy_;
    }
    long
    created() const
    {
      return created_;
    }
    long
    destroyed() const
    {
      return destroyed_;
    }

  private:
    static PetscErrorCode
    on_create(PetscObject object)
    {
      ++created_;
      return chained_create_ ? chained_create_(object) : 0;
    }
    static PetscErrorCode
    on_destroy(PetscObject object)
    {
      ++destroyed_;
      return chained_destroy_ ? chained_destroy_(object) : 0;
    }

    PetscErrorCode (*previous_create_)(PetscObject);
    PetscErrorCode (*previous_destroy_)(PetscObject);
    static inline long created_ = 0, destroyed_ = 0;
    static inline PetscErrorCode (*chained_create_)(PetscObject)  = nullptr;
    static inline PetscErrorCode (*chained_destroy_)(PetscObject) = nullptr;
  };
} // namespace

// 12 x 10 intervals of a 0.5 m x 0.4 m plate (143 nodes), free and on 500 N/m corner
// springs: the 30 lowest eigenvalues against the dense solve.
TEST(SlepcEigensolver, AgreesWithDenseSolveOnACoarseGrid)
{
  for (const double springs : {0.0, 500.0})
    {
      PlateDescription p     = acrylic_plate(0.5, 0.4);
      p.corner_stiffness_N_m = springs;
      const KirchhoffGridOperator grid(p, 12, 10);
      const double                sigma = shift_for(p);
      const EigenPairs            pairs = solve(grid, 30, sigma);
      const Eigen::VectorXd       dense = dense_eigenvalues(grid);
      ASSERT_EQ(pairs.converged, 30);
      const double difference = largest_scaled_difference(pairs.eigenvalues_1_s2, dense, sigma, 30);
      EXPECT_LT(difference, 1e-9);
      std::printf(
        "corner springs %g N/m, sigma %.4g: largest (lambda - dense)/(|lambda| + |sigma|) "
        "%.2e\n  lambda 1-4: %.6g %.6g %.6g %.6g (dense %.6g %.6g %.6g %.6g), lambda 30: "
        "%.8g (dense %.8g)\n",
        springs,
        sigma,
        difference,
        pairs.eigenvalues_1_s2[0],
        pairs.eigenvalues_1_s2[1],
        pairs.eigenvalues_1_s2[2],
        pairs.eigenvalues_1_s2[3],
        dense[0],
        dense[1],
        dense[2],
        dense[3],
        pairs.eigenvalues_1_s2[29],
        dense[29]);
      print_timing(pairs);
      std::ifstream status("/proc/self/status");
      for (std::string line; std::getline(status, line);)
        if (line.rfind("Threads:", 0) == 0)
          std::printf("  process %s\n", line.c_str());
    }
}

// A free 0.5 m square plate (nu = 0.3) on 40 x 40 intervals: three zero modes, then the
// elastic modes 13.468, 19.596, 24.270, 34.801 (x2), ... (Leissa); the pair is exactly
// degenerate on a square grid, whose x <-> y symmetry maps one member onto the other.
TEST(SlepcEigensolver, FindsZeroModesAndBothMembersOfADegeneratePair)
{
  const PlateDescription      p = acrylic_plate(0.5, 0.5, 0.3);
  const KirchhoffGridOperator grid(p, 40, 40);
  const double                sigma  = shift_for(p);
  const EigenPairs            pairs  = solve(grid, 12, sigma);
  const PlateModes            blocks = lowest_modes(grid, 12, -sigma); // K + shift M
  ASSERT_EQ(pairs.converged, 12);
  const std::vector<double> &lambda = pairs.eigenvalues_1_s2;
  for (int k = 0; k < 3; ++k)
    EXPECT_LT(std::abs(lambda[k]), 1e-8 * lambda[3]) << "zero mode " << k;
  const double pair_split = std::abs(lambda[7] - lambda[6]) / lambda[6];
  EXPECT_LT(pair_split, 1e-8);
  // A genuine pair among distinct neighbours (modes 3 and 6 are not close to it).
  EXPECT_GT((lambda[6] - lambda[5]) / lambda[6], 0.1);
  EXPECT_GT((lambda[8] - lambda[7]) / lambda[7], 0.1);
  // The same eigenvalues as the block subspace iteration: nothing missed in between.
  const double difference =
    largest_scaled_difference(lambda, as_vector(blocks.eigenvalues_1_s2), sigma, 12);
  EXPECT_LT(difference, 1e-9);
  std::printf("zero modes: %.3g %.3g %.3g 1/s^2 (first elastic %.6g, ratio %.1e)\n"
              "elastic 4/5: %.12g %.12g, relative split %.1e; against block subspace "
              "iteration %.2e\n",
              lambda[0],
              lambda[1],
              lambda[2],
              lambda[3],
              std::max({std::abs(lambda[0]), std::abs(lambda[1]), std::abs(lambda[2])}) / lambda[3],
              lambda[6],
              lambda[7],
              pair_split,
              difference);
  print_timing(pairs);
}

// A 0.5 m x 0.4 m plate on 500 N/m springs, 40 modes on 20 x 16, 40 x 32 and 80 x 64
// intervals. The residual ||K x - lambda M x|| / ((|lambda| + |sigma|) ||M x||) cannot beat
// its rounding floor, which grows as h^-4: the tolerance is the bound where the floor is
// below it, the floor (estimated from eps |K| |x|) where it is above.
TEST(SlepcEigensolver, ReturnsMOrthonormalVectorsWithSmallResiduals)
{
  PlateDescription p     = acrylic_plate(0.5, 0.4);
  p.corner_stiffness_N_m = 500;
  for (const int intervals_x : {20, 40, 80})
    {
      const KirchhoffGridOperator grid(p, intervals_x, intervals_x * 4 / 5);
      const EigenRequest          request{40, shift_for(p)};
      const EigenPairs pairs = lowest_eigenpairs(grid.stiffness(), mass_matrix(grid), request);
      ASSERT_EQ(pairs.converged, 40);
      ASSERT_EQ(pairs.vectors.cols(), 40);
      ASSERT_EQ(pairs.vectors.rows(), grid.size());
      ASSERT_EQ(pairs.residuals.size(), 40u);
      ASSERT_EQ(pairs.residual_floors.size(), 40u);
      EXPECT_LT(pairs.orthonormality_error, 1e-10);
      int    below_tolerance = 0;
      double largest = 0, largest_floor = 0, largest_ratio_to_floor = 0;
      for (int k = 0; k < 40; ++k)
        {
          const double bound = std::max(request.tolerance, pairs.residual_floors[k]);
          EXPECT_LT(pairs.residuals[k], bound) << "pair " << k << " on " << intervals_x;
          below_tolerance += pairs.residuals[k] < request.tolerance;
          largest       = std::max(largest, pairs.residuals[k]);
          largest_floor = std::max(largest_floor, pairs.residual_floors[k]);
          largest_ratio_to_floor =
            std::max(largest_ratio_to_floor, pairs.residuals[k] / pairs.residual_floors[k]);
        }
      EXPECT_TRUE(std::is_sorted(pairs.eigenvalues_1_s2.begin(), pairs.eigenvalues_1_s2.end()));
      // The soft springs' three "rigid" modes lie far below the first elastic one.
      EXPECT_GT(pairs.eigenvalues_1_s2[0], 0);
      EXPECT_LT(pairs.eigenvalues_1_s2[2], 0.05 * pairs.eigenvalues_1_s2[3]);
      std::printf("%d x %d: max |X^T M X - I| %.2e; residuals: largest %.2e, %d of 40 below the "
                  "tolerance %.0e, largest floor %.2e, largest residual/floor %.2f\n",
                  grid.intervals_x(),
                  grid.intervals_y(),
                  pairs.orthonormality_error,
                  largest,
                  below_tolerance,
                  request.tolerance,
                  largest_floor,
                  largest_ratio_to_floor);
      if (intervals_x == 20)
        {
          EXPECT_EQ(below_tolerance, 40); // the floor is below the tolerance on this grid
        }
    }
}

// The three direct solvers of K - sigma M on the free square plate of 40 x 40 intervals.
TEST(SlepcEigensolver, InnerSolversGiveTheSameEigenvalues)
{
  const PlateDescription      p = acrylic_plate(0.5, 0.5, 0.3);
  const KirchhoffGridOperator grid(p, 40, 40);
  const double                sigma     = shift_for(p);
  const EigenPairs            reference = solve(grid, 20, sigma, "mumps");
  ASSERT_EQ(reference.converged, 20);
  std::printf("mumps:\n");
  print_timing(reference);
  for (const std::string inner : {"cholmod", "petsc"})
    {
      EigenPairs pairs;
      try
        {
          pairs = solve(grid, 20, sigma, inner);
        }
      catch (const std::runtime_error &error)
        {
          if (std::string(error.what()).find("Could not locate solver type") != std::string::npos)
            GTEST_SKIP() << "this PETSc has no " << inner << " Cholesky: " << error.what();
          throw;
        }
      ASSERT_EQ(pairs.converged, 20) << inner;
      const double difference = largest_scaled_difference(pairs.eigenvalues_1_s2,
                                                          as_vector(reference.eigenvalues_1_s2),
                                                          sigma,
                                                          20);
      EXPECT_LT(difference, 1e-9) << inner;
      EXPECT_LT(pairs.orthonormality_error, 1e-10) << inner;
      std::printf("%s: largest difference from mumps %.2e\n", inner.c_str(), difference);
      print_timing(pairs);
      std::ifstream status("/proc/self/status");
      for (std::string line; std::getline(status, line);)
        if (line.rfind("Threads:", 0) == 0)
          std::printf("  process %s\n", line.c_str());
    }
}

// Asking for more pairs than a 4 x 4 grid (25 nodes) has, and allowing a single restart for
// 20 pairs on 40 x 40: what converged comes back, no exception.
TEST(SlepcEigensolver, ReturnsWhatConvergedWhenFewerPairsThanRequested)
{
  {
    const PlateDescription      p = acrylic_plate(0.5, 0.5);
    const KirchhoffGridOperator grid(p, 4, 4);
    const double                sigma = shift_for(p);
    EigenPairs                  pairs;
    ASSERT_NO_THROW(pairs = solve(grid, 40, sigma));
    EXPECT_EQ(pairs.requested, 40);
    EXPECT_LE(pairs.converged, grid.size());
    EXPECT_EQ(static_cast<int>(pairs.eigenvalues_1_s2.size()), pairs.converged);
    EXPECT_EQ(pairs.vectors.cols(), pairs.converged);
    // Those returned are the lowest of the problem.
    const double difference = largest_scaled_difference(pairs.eigenvalues_1_s2,
                                                        dense_eigenvalues(grid),
                                                        sigma,
                                                        pairs.converged);
    EXPECT_LT(difference, 1e-9);
    std::printf("40 asked of a 25-node problem: %d converged, largest difference from dense %.2e\n",
                pairs.converged,
                difference);
  }
  {
    const PlateDescription      p = acrylic_plate(0.5, 0.5);
    const KirchhoffGridOperator grid(p, 40, 40);
    EigenRequest                request{20, shift_for(p)};
    request.maximum_iterations = 1;
    EigenPairs pairs;
    ASSERT_NO_THROW(pairs = lowest_eigenpairs(grid.stiffness(), mass_matrix(grid), request));
    EXPECT_EQ(pairs.requested, 20);
    EXPECT_LT(pairs.converged, 20);
    EXPECT_EQ(pairs.iterations, 1);
    EXPECT_EQ(static_cast<int>(pairs.residuals.size()), pairs.converged);
    // Those that did converge are the lowest, as a full solve finds them.
    const EigenPairs full = solve(grid, 20, request.target_1_s2);
    ASSERT_EQ(full.converged, 20);
    const double difference = largest_scaled_difference(pairs.eigenvalues_1_s2,
                                                        as_vector(full.eigenvalues_1_s2),
                                                        request.target_1_s2,
                                                        pairs.converged);
    EXPECT_LT(difference, 1e-9);
    std::printf("20 asked with one restart allowed: %d converged (as a full solve to %.1e)\n",
                pairs.converged,
                difference);
  }
}

// Requests that cannot be honoured, and a factorisation that fails, throw.
TEST(SlepcEigensolver, RefusesBadRequestsAndReportsFailedFactorisations)
{
  const PlateDescription      p = acrylic_plate(0.5, 0.5);
  const KirchhoffGridOperator grid(p, 8, 8);
  const SparseMatrixRows      M = mass_matrix(grid);
  EXPECT_THROW(lowest_eigenpairs(grid.stiffness(), M, {5, 0.0}), std::invalid_argument);
  EXPECT_THROW(lowest_eigenpairs(grid.stiffness(), M, {0, -1.0}), std::invalid_argument);
  EigenRequest unknown{5, -1.0};
  unknown.inner_solver = "umfpack";
  EXPECT_THROW(lowest_eigenpairs(grid.stiffness(), M, unknown), std::invalid_argument);
  SparseMatrixRows upper = grid.stiffness().triangularView<Eigen::Upper>();
  EXPECT_THROW(lowest_eigenpairs(upper, M, {5, -1.0}), std::invalid_argument);

  // -K - sigma M is indefinite: CHOLMOD's supernodal Cholesky stops at the first negative
  // pivot, with a message; MUMPS (positive-definite mode) and PETSc's Cholesky complete,
  // and the eigenvalues they give below sigma give it away.
  const KirchhoffGridOperator finer(p, 30, 30);
  const SparseMatrixRows      negated = -finer.stiffness();
  for (const std::string inner : {"cholmod", "mumps", "petsc"})
    {
      EigenRequest request{5, shift_for(p)};
      request.inner_solver = inner;
      try
        {
          lowest_eigenpairs(negated, mass_matrix(finer), request);
          ADD_FAILURE() << inner << ": no exception for an indefinite K - sigma M";
        }
      catch (const std::runtime_error &error)
        {
          std::printf("indefinite K - sigma M, %s: %s\n", inner.c_str(), error.what());
          EXPECT_NE(std::string(error.what()).find("positive definite"), std::string::npos);
        }
    }
  // One eigenvalue far below sigma (a corner node's stiffness made strongly negative), the
  // others where they were: the pairs nearest sigma all lie above it, and only the inertia
  // of MUMPS' factorisation (its count of negative pivots) shows that sigma is not below the
  // spectrum.
  SparseMatrixRows one_negative = finer.stiffness();
  one_negative.coeffRef(0, 0) =
    -one_negative.coeff(0, 0) - 1e3 * std::abs(shift_for(p)) * finer.mass()[0];
  try
    {
      lowest_eigenpairs(one_negative, mass_matrix(finer), {5, shift_for(p)});
      ADD_FAILURE() << "mumps: no exception for one eigenvalue below sigma";
    }
  catch (const std::runtime_error &error)
    {
      std::printf("one eigenvalue far below sigma, mumps: %s\n", error.what());
      EXPECT_NE(std::string(error.what()).find("1 eigenvalues lie below sigma"), std::string::npos);
    }
}

// Twice the same request, then another solver, counting PETSc objects throughout; and a
// failing call, whose objects must go too.
TEST(SlepcEigensolver, RepeatedCallsGiveTheSamePairsAndLeaveNoPetscObjects)
{
  const PlateDescription      p = acrylic_plate(0.5, 0.4);
  const KirchhoffGridOperator grid(p, 30, 24);
  const double                sigma = shift_for(p);
  const PetscObjectCensus     census;
  const EigenPairs            first  = solve(grid, 15, sigma);
  const EigenPairs            second = solve(grid, 15, sigma);
  const EigenPairs            other  = solve(grid, 15, sigma, "petsc");
  EigenRequest                failing{5, sigma};
  failing.inner_solver = "cholmod"; // fails in the factorisation, half-way through
  EXPECT_THROW(lowest_eigenpairs(-grid.stiffness(), mass_matrix(grid), failing),
               std::runtime_error);
  ASSERT_EQ(first.converged, 15);
  ASSERT_EQ(second.converged, 15);
  EXPECT_EQ(first.eigenvalues_1_s2, second.eigenvalues_1_s2); // the same start vector
  EXPECT_EQ((first.vectors - second.vectors).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LT(
    largest_scaled_difference(other.eigenvalues_1_s2, as_vector(first.eigenvalues_1_s2), sigma, 15),
    1e-9);
  EXPECT_GT(census.created(), 0);
  EXPECT_EQ(census.created(), census.destroyed());
  std::printf("four calls: %ld PETSc objects created, %ld destroyed\n",
              census.created(),
              census.destroyed());
}

// 50 modes of the FDTD operator of the paper's plate on 200 x 200 intervals (40 401 nodes),
// for each inner solver: the time split, and the threads the process has afterwards (an
// OpenMP team started by a solver stays). Run with --gtest_also_run_disabled_tests.
TEST(SlepcEigensolver, DISABLED_TimingOnA200By200Grid)
{
  const PlateDescription      p = acrylic_plate(0.5, 0.5);
  const KirchhoffGridOperator grid(p, 200, 200);
  for (const std::string inner : {"mumps", "cholmod", "petsc"})
    {
      const EigenPairs pairs = solve(grid, 50, shift_for(p), inner);
      std::printf("%s: lambda_50 %.10g, max residual %.1e (max floor %.1e), orthonormality "
                  "%.1e\n",
                  inner.c_str(),
                  pairs.eigenvalues_1_s2.back(),
                  *std::max_element(pairs.residuals.begin(), pairs.residuals.end()),
                  *std::max_element(pairs.residual_floors.begin(), pairs.residual_floors.end()),
                  pairs.orthonormality_error);
      print_timing(pairs);
      std::ifstream status("/proc/self/status");
      for (std::string line; std::getline(status, line);)
        if (line.rfind("Threads:", 0) == 0)
          std::printf("  process %s\n", line.c_str());
    }
}
