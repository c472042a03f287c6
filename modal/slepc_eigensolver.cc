// The SLEPc eigen-solver: see slepc_eigensolver.h for the method.
//
// The SLEPc and PETSc C API is used directly. Each PETSc object is held by an owner that
// destroys it when lowest_eigenpairs() returns or throws, and every PetscErrorCode is checked
// (PETSC_CALL below) and turned into a std::runtime_error that names the call and carries
// PETSc's own message.
#include "modal/slepc_eigensolver.h"

#include <Eigen/CholmodSupport>
#include <petscmat.h>
#include <slepceps.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <type_traits>

// A checked PETSc or SLEPc call, in a scope with a PetscErrorCapture named `errors`.
#define PETSC_CALL(call) errors.check((call), #call)

namespace graindamp
{
  namespace
  {
    static_assert(std::is_same_v<PetscScalar, double>, "graindamp needs PETSc with real scalars");

    // PETSc reports an error by calling the error handler on top of its stack at the place
    // it occurs (PETSC_ERROR_INITIAL) and once more in each function the code is returned
    // through. While a solve runs, this handler keeps the first message, for the exception,
    // instead of printing a traceback to stderr.
    class PetscErrorCapture
    {
    public:
      PetscErrorCapture()
      {
        PetscPushErrorHandler(&PetscErrorCapture::handler, this);
      }
      ~PetscErrorCapture()
      {
        PetscPopErrorHandler();
      }
      PetscErrorCapture(const PetscErrorCapture &) = delete;
      PetscErrorCapture &
      operator=(const PetscErrorCapture &) = delete;

      // Throws if `code` reports an error; `call` is the source text of the call.
      void
      check(const PetscErrorCode code, const char *call)
      {
        if (code == 0)
          {
            first_message_.clear(); // of an error PETSc recovered from, if any
            return;
          }
        const std::string text(call);
        std::string       message = "SLEPc eigen-solver: " + text.substr(0, text.find('(')) +
                              " failed (PETSc error " + std::to_string(code) + ")";
        if (!first_message_.empty())
          message += ": " + first_message_;
        first_message_.clear();
        throw std::runtime_error(message);
      }

    private:
      static PetscErrorCode
      handler(MPI_Comm,
              int,
              const char *function,
              const char *,
              const PetscErrorCode code,
              const PetscErrorType type,
              const char          *message,
              void                *context)
      {
        auto *self = static_cast<PetscErrorCapture *>(context);
        if (type == PETSC_ERROR_INITIAL)
          self->first_message_ =
            std::string(message ? message : "") + " (in " + (function ? function : "?") + ")";
        return code;
      }

      std::string first_message_;
    };

    // Owns one PETSc object and destroys it at the end of its scope (PETSc's XxxDestroy
    // takes the handle's address and sets it to null).
    template <typename Handle, PetscErrorCode (*destroy)(Handle *)>
    class Owned
    {
    public:
      Owned() = default;
      ~Owned()
      {
        if (handle_)
          destroy(&handle_);
      }
      Owned(const Owned &) = delete;
      Owned &
      operator=(const Owned &) = delete;

      Handle *
      address()
      {
        return &handle_;
      }
      operator Handle() const
      {
        return handle_;
      }

    private:
      Handle handle_ = nullptr;
    };

    using OwnedMat = Owned<Mat, MatDestroy>;
    using OwnedVec = Owned<Vec, VecDestroy>;
    using OwnedEps = Owned<EPS, EPSDestroy>;

    using Clock = std::chrono::steady_clock;

    double
    seconds_since(const Clock::time_point start)
    {
      return std::chrono::duration<double>(Clock::now() - start).count();
    }

    // A MATSEQAIJ copy of an Eigen row-major matrix: each row preallocated with its exact
    // number of entries and set in one MatSetValues call. Marked symmetric (checked by the
    // caller), which lets PETSc's factorisations treat it as such.
    void
    copy_to_petsc(const SparseMatrixRows &A, Mat *petsc_matrix, PetscErrorCapture &errors)
    {
      const PetscInt        n = A.rows();
      std::vector<PetscInt> entries_per_row(n);
      for (PetscInt row = 0; row < n; ++row)
        {
          PetscInt count = 0;
          for (SparseMatrixRows::InnerIterator entry(A, row); entry; ++entry)
            ++count;
          entries_per_row[row] = count;
        }
      PETSC_CALL(MatCreateSeqAIJ(PETSC_COMM_SELF, n, n, 0, entries_per_row.data(), petsc_matrix));
      std::vector<PetscInt>    columns;
      std::vector<PetscScalar> values;
      for (PetscInt row = 0; row < n; ++row)
        {
          columns.clear();
          values.clear();
          for (SparseMatrixRows::InnerIterator entry(A, row); entry; ++entry)
            {
              columns.push_back(static_cast<PetscInt>(entry.col()));
              values.push_back(entry.value());
            }
          PETSC_CALL(MatSetValues(*petsc_matrix,
                                  1,
                                  &row,
                                  static_cast<PetscInt>(columns.size()),
                                  columns.data(),
                                  values.data(),
                                  INSERT_VALUES));
        }
      PETSC_CALL(MatAssemblyBegin(*petsc_matrix, MAT_FINAL_ASSEMBLY));
      PETSC_CALL(MatAssemblyEnd(*petsc_matrix, MAT_FINAL_ASSEMBLY));
      PETSC_CALL(MatSetOption(*petsc_matrix, MAT_SYMMETRIC, PETSC_TRUE));
      PETSC_CALL(MatSetOption(*petsc_matrix, MAT_SYMMETRY_ETERNAL, PETSC_TRUE));
    }

    double
    largest_magnitude(const SparseMatrixRows &A)
    {
      double largest = 0;
      for (Eigen::Index row = 0; row < A.outerSize(); ++row)
        for (SparseMatrixRows::InnerIterator entry(A, row); entry; ++entry)
          largest = std::max(largest, std::abs(entry.value()));
      return largest;
    }

    // An upper bound on cond(M) = mu_max / mu_min from Gershgorin's discs, or 1 where the
    // discs reach down to zero.
    double
    condition_bound(const SparseMatrixRows &M)
    {
      double upper = 0, lower = std::numeric_limits<double>::infinity();
      for (Eigen::Index row = 0; row < M.outerSize(); ++row)
        {
          double diagonal = 0, off_diagonal = 0;
          for (SparseMatrixRows::InnerIterator entry(M, row); entry; ++entry)
            if (entry.col() == row)
              diagonal = entry.value();
            else
              off_diagonal += std::abs(entry.value());
          upper = std::max(upper, diagonal + off_diagonal);
          lower = std::min(lower, diagonal - off_diagonal);
        }
      return lower > 0 ? upper / lower : 1.0;
    }

    void
    check_request(const SparseMatrixRows &K, const SparseMatrixRows &M, const EigenRequest &request)
    {
      if (K.rows() != K.cols() || M.rows() != M.cols() || K.rows() != M.rows() || K.rows() == 0)
        throw std::invalid_argument("lowest_eigenpairs: K and M must be square, non-empty and "
                                    "of one size");
      for (const auto *matrix : {&K, &M})
        {
          // Both triangles must be stored: the factorisations read one, the residuals both.
          const SparseMatrixRows transposed = matrix->transpose();
          if (largest_magnitude(*matrix - transposed) > 1e-13 * largest_magnitude(*matrix))
            throw std::invalid_argument(std::string("lowest_eigenpairs: ") +
                                        (matrix == &K ? "K" : "M") +
                                        " is not symmetric (both triangles must be stored)");
        }
      if (request.count < 1)
        throw std::invalid_argument("lowest_eigenpairs: count must be at least 1");
      if (!(request.target_1_s2 < 0))
        throw std::invalid_argument("lowest_eigenpairs: the shift sigma must be negative, so "
                                    "that K - sigma M is positive definite");
      if (!(request.tolerance > 0) || request.maximum_iterations < 1)
        throw std::invalid_argument("lowest_eigenpairs: tolerance must be positive and "
                                    "maximum_iterations at least 1");
      if (request.inner_solver != "mumps" && request.inner_solver != "cholmod" &&
          request.inner_solver != "petsc")
        throw std::invalid_argument("lowest_eigenpairs: inner solver '" + request.inner_solver +
                                    "' is not one of mumps, cholmod, petsc");
    }

    // MUMPS' INFOG(7), the ordering it used.
    std::string
    mumps_ordering_name(const PetscInt code)
    {
      switch (code)
        {
          case 0:
            return "AMD";
          case 1:
            return "given";
          case 2:
            return "AMF";
          case 3:
            return "SCOTCH";
          case 4:
            return "PORD";
          case 5:
            return "METIS";
          case 6:
            return "QAMD";
          default:
            return "ordering " + std::to_string(code);
        }
    }
  } // namespace



  namespace
  {
    // (K - sigma M)^{-1} by CHOLMOD's supernodal Cholesky with METIS nested dissection,
    // applied to SLEPc's vectors as a shell preconditioner of the shift-and-invert KSP
    // (KSPPREONLY: the application is the solve). PETSc's own interface to CHOLMOD orders
    // with AMD, whose fill grows faster than nested dissection's on a plate's grid graph
    // (validation/bench_modes.py times the direct solvers).
    class ShellCholesky
    {
    public:
      void
      factorise(const SparseMatrixRows &K, const SparseMatrixRows &M, const double sigma)
      {
        const Eigen::SparseMatrix<double> shifted = K - sigma * M;
        cholmod_common                   &common  = factor_.cholmod();
        common.nmethods                           = 1;
        common.method[0].ordering                 = CHOLMOD_METIS;
        common.postorder                          = 1;
        common.print                              = 0;
        factor_.compute(shifted);
        if (factor_.info() != Eigen::Success)
          throw std::runtime_error("SLEPc eigen-solver: CHOLMOD found K - sigma M not positive "
                                   "definite (is K positive semi-definite?)");
        nonzeros_ = common.lnz;
        in_.resize(K.rows());
      }
      double
      factor_nonzeros() const
      {
        return nonzeros_;
      }
      static PetscErrorCode
      apply(PC pc, Vec x, Vec y)
      {
        ShellCholesky *self;
        PetscCall(PCShellGetContext(pc, &self));
        const PetscScalar *from;
        PetscScalar       *to;
        PetscCall(VecGetArrayRead(x, &from));
        self->in_ = Eigen::Map<const Eigen::VectorXd>(from, self->in_.size());
        PetscCall(VecRestoreArrayRead(x, &from));
        PetscCall(VecGetArray(y, &to));
        Eigen::Map<Eigen::VectorXd>(to, self->in_.size()) = self->factor_.solve(self->in_);
        PetscCall(VecRestoreArray(y, &to));
        return 0;
      }

    private:
      Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> factor_;
      Eigen::VectorXd                                                        in_;
      double                                                                 nonzeros_ = 0;
    };
  } // namespace

  namespace
  {
    // The pencil (K, M), Krylov-Schur, the pairs closest to the target sigma, their count
    // and the convergence test.
    void
    configure_solver(EPS                     eps,
                     Mat                     stiffness,
                     Mat                     mass,
                     const SparseMatrixRows &M,
                     const EigenRequest     &request,
                     PetscErrorCapture      &errors)
    {
      const double sigma = request.target_1_s2;
      PETSC_CALL(EPSSetOperators(eps, stiffness, mass));
      PETSC_CALL(EPSSetProblemType(eps, EPS_GHEP));
      PETSC_CALL(EPSSetType(eps, EPSKRYLOVSCHUR));
      // "Closest to the target": with sigma below the whole spectrum, lambda - sigma > 0 for
      // every eigenvalue, so the pairs closest to sigma are the lowest ones, in ascending order.
      // EPS_TARGET_MAGNITUDE (|lambda - sigma|) and EPS_TARGET_REAL (|Re(lambda - sigma)|) order
      // a real spectrum alike; the magnitude is the criterion of SLEPc's shift-and-invert
      // examples, and it is the size of the transformed eigenvalues theta = 1/(lambda - sigma),
      // which is what Krylov-Schur converges on first.
      PETSC_CALL(EPSSetWhichEigenpairs(eps, EPS_TARGET_MAGNITUDE));
      PETSC_CALL(EPSSetTarget(eps, sigma));
      PETSC_CALL(EPSSetDimensions(eps, request.count, PETSC_DEFAULT, PETSC_DEFAULT));
      // The convergence test. With T = (K - sigma M)^{-1} M, Krylov-Schur estimates, for a Ritz
      // pair (theta, y) with ||y||_M = 1, the norm of w = T y - theta y, and the relative test
      // (EPS_CONV_REL) asks ||w||_M <= tol theta: measured on the transformed problem, where
      // the wanted theta are the largest, so sound for zero modes too (theta = -1/sigma).
      // Purification (SLEPc's default for EPS_GHEP, stated as it matters) returns x ~ T y, for
      // which, as (K - sigma M) T y = M y and lambda = sigma + 1/theta,
      //     K x - lambda M x ~ -(1/theta) M w,  so  residual = ||M w|| / ||M T y||
      //                                                     <= sqrt(cond M) ||w||_M / theta
      // (to first order, with ||M T y|| ~ theta ||M y||): K, and the high modes it amplifies,
      // drop out. Hence SLEPc's tolerance is the requested one over sqrt(cond M), bounded by
      // Gershgorin's discs (exact for a diagonal M; where they cannot bound cond M the factor
      // is left at 1 and a residual may exceed the tolerance by up to sqrt(cond M)).
      const double slepc_tolerance = request.tolerance / std::sqrt(condition_bound(M));
      PETSC_CALL(EPSSetTolerances(eps, slepc_tolerance, request.maximum_iterations));
      PETSC_CALL(EPSSetConvergenceTest(eps, EPS_CONV_REL));
      PETSC_CALL(EPSSetPurify(eps, PETSC_TRUE));
    }

    struct InnerSolver
    {
      ST  st;
      KSP ksp;
      PC  pc;
    };

    // Shift-and-invert at sigma, and the factorisation of K - sigma M that applies it:
    // PETSc's Cholesky, MUMPS' or CHOLMOD's through `shell`.
    InnerSolver
    configure_inner_solver(EPS                 eps,
                           const EigenRequest &request,
                           ShellCholesky      &shell,
                           PetscErrorCapture  &errors)
    {
      const double sigma = request.target_1_s2;
      InnerSolver  solver;
      ST          &st  = solver.st;
      KSP         &ksp = solver.ksp;
      PC          &pc  = solver.pc;
      PETSC_CALL(EPSGetST(eps, &st));
      PETSC_CALL(STSetType(st, STSINVERT));
      PETSC_CALL(STSetShift(st, sigma));
      // EPSSetUp() would switch the transformation on and thereby rebuild K - sigma M;
      // switched on now, the matrix built below is the one that gets factorised.
      PETSC_CALL(STSetTransform(st, PETSC_TRUE));
      PETSC_CALL(STGetKSP(st, &ksp));
      PETSC_CALL(KSPSetType(ksp, KSPPREONLY)); // one application of the factorisation: exact
      PETSC_CALL(KSPGetPC(ksp, &pc));
      const std::string &inner = request.inner_solver;
      // K - sigma M is symmetric positive definite: a Cholesky factor, PETSc's (MUMPS or its
      // own) or CHOLMOD's with METIS ordering applied through a shell (built below, timed as
      // the factorisation).
      PETSC_CALL(PCSetType(pc, inner == "cholmod" ? PCSHELL : PCCHOLESKY));
      if (inner == "cholmod")
        {
          PETSC_CALL(PCShellSetContext(pc, &shell));
          PETSC_CALL(PCShellSetApply(pc, &ShellCholesky::apply));
        }
      if (inner == "mumps")
        PETSC_CALL(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
      else if (inner == "cholmod")
        ; // graindamp's own factor, applied as a shell preconditioner (below)
      else
        {
          PETSC_CALL(PCFactorSetMatSolverType(pc, MATSOLVERPETSC));
          PETSC_CALL(PCFactorSetMatOrderingType(pc, MATORDERINGND));
        }
      // The factor object is created from the matrix it will factorise, and reads that
      // matrix's properties then: so build K - sigma M now (STGetOperator hands it to the
      // KSP, as in SLEPc's example ex43), declare it positive definite, and only then create
      // the factor. MUMPS then uses its positive-definite mode (SYM = 1, no pivoting) instead
      // of the general symmetric one.
      PETSC_CALL(STGetOperator(st, nullptr));
      Mat shifted;
      PETSC_CALL(KSPGetOperators(ksp, nullptr, &shifted));
      PETSC_CALL(MatSetOption(shifted, MAT_SPD, PETSC_TRUE));
      if (inner != "cholmod")
        PETSC_CALL(PCFactorSetUpMatSolverType(pc));
      if (inner == "mumps")
        {
          Mat factor;
          PETSC_CALL(PCFactorGetMatrix(pc, &factor));
          // METIS nested dissection, which suits the grid graphs of plates. Two caveats, so the
          // ordering actually used is read back below (INFOG(7)) and named in `solver`:
          // PETSc before 3.21 overwrites an ICNTL(7) set before the analysis with its default
          // 7 (MUMPS' automatic choice) on one process, and a MUMPS built without METIS (as
          // Debian's 5.5 is) falls back to that choice anyway.
          PETSC_CALL(MatMumpsSetIcntl(factor, 7, 5));
        }
      return solver;
    }

    void
    check_inertia(PC pc, const std::string &inner, PetscErrorCapture &errors)
    {
      if (inner == "mumps")
        {
          // Sylvester's law of inertia: the pencil has as many eigenvalues below sigma as the
          // LDL^T factorisation of K - sigma M has negative pivots (MUMPS counts them in
          // INFOG(12), in its positive-definite mode too). None, or sigma is not below the
          // spectrum and the pairs nearest sigma would not be the lowest.
          Mat      factor;
          PetscInt negative_pivots;
          PETSC_CALL(PCFactorGetMatrix(pc, &factor));
          PETSC_CALL(MatMumpsGetInfog(factor, 12, &negative_pivots));
          if (negative_pivots > 0)
            throw std::runtime_error("SLEPc eigen-solver: K - sigma M is not positive definite: " +
                                     std::to_string(negative_pivots) +
                                     " eigenvalues lie below sigma (is K positive semi-definite?)");
        }
    }

    // The first `kept` converged pairs as SLEPc orders them.
    void
    read_pairs(EPS                  eps,
               Mat                  stiffness,
               const int            kept,
               const Eigen::Index   n,
               std::vector<double> &eigenvalues,
               Eigen::MatrixXd     &vectors,
               PetscErrorCapture   &errors)
    {
      {
        OwnedVec vector;
        PETSC_CALL(MatCreateVecs(stiffness, vector.address(), nullptr));
        for (int k = 0; k < kept; ++k)
          {
            PetscScalar eigenvalue;
            PETSC_CALL(EPSGetEigenpair(eps, k, &eigenvalue, nullptr, vector, nullptr));
            const PetscScalar *entries;
            PETSC_CALL(VecGetArrayRead(vector, &entries));
            vectors.col(k) = Eigen::Map<const Eigen::VectorXd>(entries, n);
            PETSC_CALL(VecRestoreArrayRead(vector, &entries));
            eigenvalues[k] = eigenvalue;
          }
      }
    }

    void
    sort_and_normalise(const std::vector<double> &eigenvalues,
                       const Eigen::MatrixXd     &vectors,
                       const SparseMatrixRows    &M,
                       const int                  kept,
                       const Eigen::Index         n,
                       EigenPairs                &result)
    {
      // Ascending (SLEPc's order already, as lambda - sigma > 0; made explicit).
      std::vector<int> order(kept);
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](const int a, const int b) {
        return eigenvalues[a] < eigenvalues[b];
      });
      result.vectors.resize(n, kept);
      for (int k = 0; k < kept; ++k)
        {
          result.eigenvalues_1_s2.push_back(eigenvalues[order[k]]);
          // Unit M-norm, and a reproducible sign: the largest entry positive.
          Eigen::VectorXd x = vectors.col(order[k]);
          x /= std::sqrt(x.dot(M * x));
          Eigen::Index largest;
          x.cwiseAbs().maxCoeff(&largest);
          if (x[largest] < 0)
            x = -x;
          result.vectors.col(k) = x;
        }
      result.converged = kept;
    }

    void
    refuse_a_pair_below_the_shift(const EigenPairs &result, const int kept, const double sigma)
    {
      // With K - sigma M positive definite every eigenvalue lies above sigma (theta > 0). One
      // below it means the factorisation was of an indefinite matrix, which PETSc's Cholesky
      // completes without a word (MUMPS' was checked above, CHOLMOD's supernodal one stops):
      // the pairs found are then the ones nearest sigma, not the lowest.
      if (kept > 0 && result.eigenvalues_1_s2.front() <= sigma)
        {
          std::ostringstream message;
          message << "SLEPc eigen-solver: eigenvalue " << result.eigenvalues_1_s2.front()
                  << " 1/s^2 lies below the shift " << sigma
                  << ": K - sigma M is not positive definite (is K positive semi-definite?)";
          throw std::runtime_error(message.str());
        }
    }

    void
    measure_residuals(const SparseMatrixRows &K,
                      const SparseMatrixRows &M,
                      const int               kept,
                      const double            sigma,
                      EigenPairs             &result)
    {
      // The residuals, their rounding floors and the M-orthonormality, from K and M themselves.
      const Eigen::MatrixXd  MX         = M * result.vectors;
      const SparseMatrixRows absolute_K = K.cwiseAbs();
      for (int k = 0; k < kept; ++k)
        {
          const double          lambda   = result.eigenvalues_1_s2[k];
          const double          scale    = (std::abs(lambda) + std::abs(sigma)) * MX.col(k).norm();
          const Eigen::VectorXd residual = K * result.vectors.col(k) - lambda * MX.col(k);
          result.residuals.push_back(residual.norm() / scale);
          result.residual_floors.push_back(std::numeric_limits<double>::epsilon() *
                                           (absolute_K * result.vectors.col(k).cwiseAbs()).norm() /
                                           scale);
        }
      if (kept > 0)
        result.orthonormality_error =
          (result.vectors.transpose() * MX - Eigen::MatrixXd::Identity(kept, kept))
            .cwiseAbs()
            .maxCoeff();
    }

    std::string
    solver_description(PC                   pc,
                       const std::string   &inner,
                       const ShellCholesky &shell,
                       const double         sigma,
                       PetscErrorCapture   &errors)
    {
      // What ran, for the record.
      std::ostringstream solver;
      solver.precision(6);
      solver << "SLEPc " << SLEPC_VERSION_MAJOR << '.' << SLEPC_VERSION_MINOR << '.'
             << SLEPC_VERSION_SUBMINOR << " Krylov-Schur (generalised Hermitian), shift-and-invert"
             << " at sigma = " << sigma << " 1/s^2, ";
      if (inner == "mumps")
        {
          Mat      factor;
          PetscInt ordering;
          PETSC_CALL(PCFactorGetMatrix(pc, &factor));
          PETSC_CALL(MatMumpsGetInfog(factor, 7, &ordering));
          solver << "MUMPS Cholesky (positive definite, " << mumps_ordering_name(ordering)
                 << " ordering)";
        }
      else if (inner == "cholmod")
        solver << "CHOLMOD supernodal Cholesky (METIS ordering), " << shell.factor_nonzeros()
               << " nonzeros in the factor";
      else
        solver << "PETSc Cholesky (nested-dissection ordering)";
      return solver.str();
    }
  } // namespace

  EigenPairs
  lowest_eigenpairs(const SparseMatrixRows &K,
                    const SparseMatrixRows &M,
                    const EigenRequest     &request)
  {
    check_request(K, M, request);
    const double sigma = request.target_1_s2;

    EigenPairs result;
    result.requested = request.count;

    // Declared first, so that it is still in place while the owners below destroy their
    // objects, and is popped last.
    PetscErrorCapture errors;
    OwnedMat          stiffness, mass;
    OwnedEps          eps;

    // ---- Set-up: the matrices and the solver's configuration.
    auto start = Clock::now();
    copy_to_petsc(K, stiffness.address(), errors);
    copy_to_petsc(M, mass.address(), errors);
    PETSC_CALL(EPSCreate(PETSC_COMM_SELF, eps.address()));
    configure_solver(eps, stiffness, mass, M, request, errors);
    ShellCholesky      shell;
    const InnerSolver  solver = configure_inner_solver(eps, request, shell, errors);
    const std::string &inner  = request.inner_solver;
    result.setup_s            = seconds_since(start);

    // ---- Factorisation: EPSSetUp sets up the ST, whose KSP factorises K - sigma M.
    start = Clock::now();
    if (inner == "cholmod")
      shell.factorise(K, M, sigma);
    PETSC_CALL(EPSSetUp(eps));
    result.factorisation_s = seconds_since(start);
    check_inertia(solver.pc, inner, errors);

    // ---- Krylov-Schur iterations, and the converged pairs (SLEPc may converge more than
    // asked for: the lowest count are kept). The vectors are formed, and purified, when
    // first asked for, so their extraction counts as iteration time.
    start = Clock::now();
    PETSC_CALL(EPSSolve(eps));
    PetscInt converged, iterations;
    PETSC_CALL(EPSGetConverged(eps, &converged));
    PETSC_CALL(EPSGetIterationNumber(eps, &iterations));
    result.iterations        = static_cast<int>(iterations);
    const int           kept = std::min<int>(static_cast<int>(converged), request.count);
    const Eigen::Index  n    = K.rows();
    std::vector<double> eigenvalues(kept);
    Eigen::MatrixXd     vectors(n, kept);
    read_pairs(eps, stiffness, kept, n, eigenvalues, vectors, errors);
    PetscInt solves;
    PETSC_CALL(KSPGetTotalIterations(solver.ksp, &solves)); // one per application, preonly
    result.linear_solves = static_cast<int>(solves);
    result.iteration_s   = seconds_since(start);

    // ---- Sorted, normalised and checked.
    start = Clock::now();
    sort_and_normalise(eigenvalues, vectors, M, kept, n, result);
    refuse_a_pair_below_the_shift(result, kept, sigma);
    measure_residuals(K, M, kept, sigma, result);
    result.solver         = solver_description(solver.pc, inner, shell, sigma, errors);
    result.verification_s = seconds_since(start);
    return result;
  }
} // namespace graindamp

#undef PETSC_CALL
