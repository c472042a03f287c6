// Whether a threaded sparse Cholesky would speed up the `fem` plate's step.
//
// A step of the fem plate is one solve with the factor of A = 4 M / dt^2 + 2 C / dt + K
// (fem/newmark_integrator.h): a forward and a backward sweep over L, each reading every
// entry of L once. This times that solve with CHOLMOD's simplicial factor (graindamp's) and
// with its supernodal one (whose dense blocks go to BLAS, where a threaded BLAS would share
// them out), on the paper's plate at the default mesh and finer ones, and prints the bytes of
// L a solve reads and the rate it reads them at. A sweep runs the columns in order, each
// waiting on the ones before; a second core can only take a share of the dense blocks of the
// supernodal sweep, or of columns that do not depend on each other.
//
//   build/validation/bench_fem_solve [--rounds 9] [--solves 200]
//
// Medians over the rounds of each round's mean solve time.
#include "fem/kirchhoff_love_c0ip.h"

#include "src/plate/plate_model.h"

#include <Eigen/CholmodSupport>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace graindamp;

namespace
{
  using SparseMatrix = PlateDiscretisation::SparseMatrix;

  struct Options
  {
    int rounds = 9, solves = 200;
  };

  // A CHOLMOD factorisation with its factor in sight (Eigen keeps it protected).
  template <class Base>
  struct WithFactor : Base
  {
    explicit WithFactor(const SparseMatrix &A)
      : Base(A)
    {}
    cholmod_factor *
    factor() const
    {
      return this->m_cholmodFactor;
    }
  };

  // The median over `rounds` of the mean time of `solves` solves of A x = b, in seconds.
  template <class Factor>
  double
  solve_time_s(const Factor &factor, const Eigen::VectorXd &b, const Options &options)
  {
    std::vector<double> means;
    Eigen::VectorXd     x(b.size());
    for (int r = 0; r < options.rounds; ++r)
      {
        const auto start = std::chrono::steady_clock::now();
        for (int k = 0; k < options.solves; ++k)
          x = factor.solve(b);
        const std::chrono::duration<double> taken = std::chrono::steady_clock::now() - start;
        means.push_back(taken.count() / options.solves);
      }
    std::nth_element(means.begin(), means.begin() + means.size() / 2, means.end());
    return means[means.size() / 2];
  }

  // The values of L a solve reads (twice: forward and back), and their bytes with the row
  // indices (simplicial) or the supernodes' dense columns (supernodal).
  double
  factor_values(cholmod_factor *L)
  {
    return L->is_super ? static_cast<double>(L->xsize) :
                         static_cast<double>(static_cast<const int *>(L->p)[L->n]);
  }

  void
  measure(const int cells, const double dt_s, const Options &options)
  {
    PlateDescription plate;
    C0ipResolution   resolution;
    resolution.cells_x = resolution.cells_y = cells;
    const KirchhoffLoveC0ip discretisation(plate, resolution);
    const SparseMatrix     &M = discretisation.mass(), &K = discretisation.stiffness();
    const SparseMatrix      A = SparseMatrix((4 / (dt_s * dt_s)) * M + K);
    Eigen::VectorXd         b = Eigen::VectorXd::Random(A.rows());

    const WithFactor<Eigen::CholmodSimplicialLLT<SparseMatrix, Eigen::Lower>> simplicial(A);
    const WithFactor<Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower>> supernodal(A);
    const double simplicial_s      = solve_time_s(simplicial, b, options);
    const double supernodal_s      = solve_time_s(supernodal, b, options);
    const double simplicial_values = factor_values(simplicial.factor());
    const double supernodal_values = factor_values(supernodal.factor());
    // Two sweeps; a simplicial entry is a value and its row index, a supernodal one a value.
    const double simplicial_B = 2 * simplicial_values * (sizeof(double) + sizeof(int));
    const double supernodal_B = 2 * supernodal_values * sizeof(double);
    std::printf("%5d x %-3d %7ld dofs  simplicial %8.1f us (L %6.2f MB read at %5.1f GB/s)  "
                "supernodal %8.1f us (L %6.2f MB at %5.1f GB/s)  supernodal/simplicial %.2f\n",
                cells,
                cells,
                static_cast<long>(A.rows()),
                1e6 * simplicial_s,
                simplicial_B / 1e6,
                simplicial_B / simplicial_s / 1e9,
                1e6 * supernodal_s,
                supernodal_B / 1e6,
                supernodal_B / supernodal_s / 1e9,
                supernodal_s / simplicial_s);
  }
} // namespace

int
main(int argc, char **argv)
{
  Options options;
  for (int i = 1; i + 1 < argc; i += 2)
    {
      if (std::strcmp(argv[i], "--rounds") == 0)
        options.rounds = std::max(1, std::atoi(argv[i + 1]));
      else if (std::strcmp(argv[i], "--solves") == 0)
        options.solves = std::max(1, std::atoi(argv[i + 1]));
      else
        {
          std::fprintf(stderr, "usage: bench_fem_solve [--rounds N] [--solves N]\n");
          return 2;
        }
    }
  std::printf("fem plate step's solve, FE_Q(3) C0IP on the paper's plate, dt = 1e-5 s; medians "
              "of %d rounds of %d solves\n",
              options.rounds,
              options.solves);
  for (const int cells : {12, 24, 48})
    measure(cells, 1e-5, options);
  return 0;
}
