// The lowest eigenpairs of a plate discretisation, K x = lambda M x, by SLEPc.
//
// K (stiffness) and M (mass) are real, symmetric, sparse, M positive definite and K positive
// semi-definite: a free plate has three rigid-body modes (lambda = 0), a plate on soft corner
// springs three low "rigid" ones. lambda = omega^2 (1/s^2). The solver is generic over the
// discretisation: anything that gives K and M as sparse matrices will do.
//
// The method. SLEPc's Krylov-Schur on the generalised Hermitian problem (EPS_GHEP: the Krylov
// basis is M-orthonormal), applied to the shift-and-invert operator
//     (K - sigma M)^{-1} M,   with eigenvalues   theta = 1 / (lambda - sigma).
// With sigma below zero, K - sigma M is positive definite even where K is singular, so it
// has a Cholesky factorisation, computed once (the "factorisation" time); each Krylov step
// is then a pair of triangular solves. Every lambda lies above sigma, so the lowest lambda are
// the largest theta, well separated from the bulk of the spectrum (which maps to theta ~ 0):
// they converge in a few restarts, zero modes included. Degenerate pairs (a square plate has
// them) need a restarted Krylov method that keeps more vectors than wanted (SLEPc keeps
// max(2 count, count + 15)): a single Krylov sequence contains one direction of each
// eigenspace in exact arithmetic, and the second member of a pair enters through rounding
// and restarts. The tests check both are found.
//
// PETSc and SLEPc must already be initialised (graindamp::MpiSession does it in main and in
// the test main); every PETSc object is created on PETSC_COMM_SELF and destroyed before
// lowest_eigenpairs() returns, and no PETSc option is read or set.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <string>
#include <vector>

namespace graindamp
{
  // Row-major sparse matrix with the full symmetric pattern (both triangles stored), as
  // KirchhoffGridOperator::stiffness() is.
  using SparseMatrixRows = Eigen::SparseMatrix<double, Eigen::RowMajor>;

  struct EigenRequest
  {
    // The number of lowest eigenpairs wanted.
    int count;
    // The shift sigma (1/s^2). Must be negative: K - sigma M is then positive definite. Not
    // 0: K is singular for a free plate, and a factorisation of a singular matrix is at best
    // inaccurate (it can lose one member of a degenerate pair). Take sigma a fraction of the
    // first elastic eigenvalue, negated.
    double target_1_s2;
    // Bound on the relative residual of each pair (see EigenPairs::residuals), unless rounding
    // alone exceeds it. SLEPc's own test, on the transformed problem, is tightened to imply
    // it (by sqrt(cond M), which is 2 for a lumped mass quartered at the corners).
    double tolerance = 1e-10;
    // Krylov-Schur restarts allowed.
    int maximum_iterations = 1000;
    // The direct solver of K - sigma M (a Cholesky factorisation in each case):
    //   "mumps"   MUMPS, symmetric positive definite; METIS ordering asked for (ICNTL(7) = 5),
    //             the ordering MUMPS actually used (INFOG(7)) named in EigenPairs::solver:
    //             with Debian 12's PETSc 3.18 and MUMPS 5.5 (built without METIS) it is
    //             MUMPS' automatic choice, AMF or PORD (see the .cc);
    //   "cholmod" CHOLMOD (SuiteSparse), supernodal, its own ordering. Not one thread per
    //             process: Debian's CHOLMOD runs loops of its supernodal factorisation on a
    //             team of 4 OpenMP threads (a compiled-in num_threads clause, which
    //             OMP_NUM_THREADS does not limit), unless OMP_THREAD_LIMIT=1 is set;
    //   "petsc"   PETSc's own Cholesky, nested-dissection ordering.
    std::string inner_solver = "mumps";
  };

  struct EigenPairs
  {
    std::vector<double> eigenvalues_1_s2; // ascending, lambda = omega^2
    Eigen::MatrixXd     vectors;          // one column per eigenvalue, M-orthonormal
    // ||K x - lambda M x|| / ((|lambda| + |sigma|) ||M x||), per pair (2-norms; the usual
    // division by |lambda| alone is meaningless for zero modes), and the part of it rounding
    // alone accounts for, eps || |K| |x| || / ((|lambda| + |sigma|) ||M x||): a floor that no
    // tolerance gets below, and that grows on fine grids (|K| |x| ~ lambda_max M |x|, and
    // lambda_max grows as h^-4), most for the lowest modes.
    std::vector<double> residuals, residual_floors;
    // max |X^T M X - I| over the returned vectors X.
    double orthonormality_error = 0;
    // Pairs requested and returned (fewer returned is a result, not an error); Krylov-Schur
    // restarts; solves with K - sigma M (one per application of the operator, purification
    // included).
    int requested = 0, converged = 0, iterations = 0, linear_solves = 0;
    // Wall time (s): building the PETSc matrices and configuring the solver; the
    // factorisation of K - sigma M (SLEPc's set-up); the Krylov-Schur iterations with the
    // extraction of the pairs; the residuals and orthonormality above.
    double setup_s = 0, factorisation_s = 0, iteration_s = 0, verification_s = 0;
    // What was run, for summary.json, e.g. "SLEPc 3.18.2 Krylov-Schur (generalised
    // Hermitian), shift-and-invert at sigma = -11074 1/s^2, MUMPS Cholesky (positive definite,
    // PORD ordering)".
    std::string solver;
  };

  // The `request.count` lowest eigenpairs of K x = lambda M x. Throws std::invalid_argument
  // for a request that cannot be honoured (sizes differ, K or M not symmetric, sigma >= 0,
  // an unknown inner solver) and std::runtime_error when PETSc or SLEPc fail (naming the call
  // and giving PETSc's message) or when K - sigma M turns out not to be positive definite:
  // MUMPS counts negative pivots (checked), CHOLMOD's supernodal factorisation stops at one,
  // and PETSc's completes, which shows only if eigenvalues below sigma come out (checked for
  // all three). Returns fewer pairs than requested, with `converged` set, when the
  // iterations run out or the problem has fewer eigenpairs than requested.
  EigenPairs
  lowest_eigenpairs(const SparseMatrixRows &K,
                    const SparseMatrixRows &M,
                    const EigenRequest     &request);
} // namespace graindamp
