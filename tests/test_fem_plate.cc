// The `fem` backend's discretisation and integrator against published values, the
// independent Rayleigh-Ritz reference (validation/ritz), and invariants:
//   Basis            the cell basis interpolates (L_a(t_b) = delta), sums to one, and its
//                    derivatives match finite differences;
//   Leissa, FV12     free square plate (nu = 0.3) and NAFEMS FV12 within 0.1 % at the
//                    automatic resolution of a band that holds the modes; every mode of
//                    FV12's plate below bands of 10 to 30 Hz within 0.1 % of Ritz;
//   Ritz             first 20 modes of two rectangular spring-supported plates within 0.05 %;
//   Convergence      observed order of the eigenvalues in h is 2 (p - 1) for p = 2, 3, 4;
//   Penalty          a factor that makes K indefinite is refused (exit status 2);
//   Invariants       the mode with nodes at the corners ignores the springs; x <-> y;
//                    SLEPc against a dense solve; undamped Newmark conserves energy;
//   ModeSet          saved and reloaded bit for bit, a stale or corrupt file refused;
//   ModesCommand     `graindamp modes` writes its files; a rigid backend is refused.
#include "fdtd/fdtd_plate.h"
#include "fem/fem_plate.h"
#include "fem/lagrange_cell_basis.h"
#include "modal/plate_modes.h"
#include "modal/truncation_augmentation.h"

#include "src/base/errors.h"
#include "src/coupling/coupled_simulation.h"
#include "src/coupling/scene.h"

#include "tests/cli_harness.h"
#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "validation/ritz/ritz_plate.h"

using namespace graindamp;

namespace
{
  // NAFEMS FV12's plate: free, square, steel, 10 m x 10 m x 0.05 m.
  PlateDescription
  fv12_plate()
  {
    PlateDescription p;
    p.length_x_m = p.length_y_m = 10;
    p.thickness_m               = 0.05;
    p.youngs_modulus_Pa         = 200e9;
    p.density_kg_m3             = 8000;
    p.poissons_ratio            = 0.3;
    return p;
  }

  PlateDescription
  square_plate(const double nu, const double springs = 0)
  {
    PlateDescription p;
    p.length_x_m = p.length_y_m = 1;
    p.thickness_m               = 0.01;
    p.poissons_ratio            = nu;
    p.corner_stiffness_N_m      = springs;
    return p;
  }

  // lambda = omega a^2 sqrt(rho h / D) of the modes (a = length in x).
  std::vector<double>
  frequency_parameters(const PlateDescription &p, const std::vector<double> &omega2)
  {
    std::vector<double> lambda;
    for (const double w2 : omega2)
      lambda.push_back(std::sqrt(std::max(0.0, w2)) * p.length_x_m * p.length_x_m *
                       std::sqrt(p.mass_per_area_kg_m2() / p.flexural_rigidity_N_m()));
    return lambda;
  }

  std::vector<double>
  fem_eigenvalues(const PlateDescription &p, const C0ipResolution &r, const int count)
  {
    const FemPlate plate(p, r);
    EigenPairs     solve;
    return compute_plate_modes(plate, p, count, "mumps", solve).eigenvalues_1_s2;
  }

  ritz::RectangularPlate
  as_ritz(const PlateDescription &p)
  {
    return {p.length_x_m,
            p.length_y_m,
            p.thickness_m,
            p.youngs_modulus_Pa,
            p.density_kg_m3,
            p.poissons_ratio,
            p.corner_stiffness_N_m};
  }
} // namespace

TEST(FemBasis, InterpolatesSumsToOneAndDifferentiates)
{
  for (const std::vector<double> &points :
       {std::vector<double>{0, 0.5, 1}, {0, 0.2763932, 0.7236068, 1}, {0, 0.17, 0.5, 0.83, 1}})
    {
      const LagrangeCellBasis basis(points);
      const int               n = basis.size(), q = static_cast<int>(points.size());
      std::vector<double>     v(n), dx(n), dy(n), vp(n), vm(n), unused(n);
      for (int b = 0; b < q; ++b)
        for (int a = 0; a < q; ++a)
          {
            basis.evaluate(points[a], points[b], v.data(), dx.data(), dy.data());
            for (int k = 0; k < n; ++k)
              EXPECT_NEAR(v[k], k == a + q * b ? 1.0 : 0.0, 1e-13);
          }
      const double xi = 0.37, eta = 0.61, h = 1e-6;
      basis.evaluate(xi, eta, v.data(), dx.data(), dy.data());
      basis.evaluate(xi + h, eta, vp.data(), unused.data(), unused.data());
      basis.evaluate(xi - h, eta, vm.data(), unused.data(), unused.data());
      double sum = 0, slope_sum = 0;
      for (int k = 0; k < n; ++k)
        {
          sum += v[k];
          slope_sum += dx[k] + dy[k];
          EXPECT_NEAR(dx[k], (vp[k] - vm[k]) / (2 * h), 1e-7);
        }
      EXPECT_NEAR(sum, 1.0, 1e-14);
      EXPECT_NEAR(slope_sum, 0.0, 1e-12);
    }
}

TEST(FemModes, FreeSquarePlateMatchesLeissa)
{
  // Leissa (1969), free square plate, nu = 0.3: the first 8 elastic lambda, at the automatic
  // resolution of a band 10 % above the 8th (lambda 63.686).
  const double leissa[]         = {13.468, 19.596, 24.270, 34.801, 34.801, 61.093, 61.093, 63.686};
  const PlateDescription p      = square_plate(0.3);
  const double           kappa  = std::sqrt(p.flexural_rigidity_N_m() / p.mass_per_area_kg_m2());
  const double           band   = 1.1 * 63.686 * kappa / (2 * M_PI);
  const C0ipResolution   r      = FemPlate::automatic_resolution(p, band, 3);
  const auto             lambda = frequency_parameters(p, fem_eigenvalues(p, r, 11));
  double                 worst  = 0;
  for (int k = 0; k < 8; ++k)
    worst = std::max(worst, std::abs(lambda[3 + k] / leissa[k] - 1));
  EXPECT_LT(worst, 1e-3);
  for (int k = 0; k < 3; ++k)
    EXPECT_LT(lambda[k], 1e-3 * leissa[0]) << "rigid mode " << k;
  std::printf("Leissa, %d x %d Q3 cells: lambda", r.cells_x, r.cells_y);
  for (int k = 0; k < 8; ++k)
    std::printf(" %.4f", lambda[3 + k]);
  std::printf("; largest error %.3f %%\n", 100 * worst);
}

TEST(FemModes, NafemsFv12)
{
  // NAFEMS FV12: free square steel plate 10 m x 10 m x 0.05 m, band 10 Hz.
  const double           target[] = {1.622, 2.360, 2.922, 4.190, 4.190, 7.356, 7.356, 7.668};
  const PlateDescription p        = fv12_plate();
  const C0ipResolution   r        = FemPlate::automatic_resolution(p, 10, 3);
  const auto             omega2   = fem_eigenvalues(p, r, 11);
  double                 worst    = 0;
  std::printf("FV12, %d x %d Q3 cells (Hz):", r.cells_x, r.cells_y);
  for (int k = 0; k < 8; ++k)
    {
      const double f = std::sqrt(omega2[3 + k]) / (2 * M_PI);
      worst          = std::max(worst, std::abs(f / target[k] - 1));
      std::printf(" %.4f", f);
    }
  std::printf("; largest error %.3f %%\n", 100 * worst);
  EXPECT_LT(worst, 1e-3);
}

TEST(FemModes, TheDefaultMeshHoldsEveryModeOfTheBandWithin0Point1Percent)
{
  // FV12's plate at bands that place the band's top at different fractions of a cell (the
  // count of cells along a side is rounded up, never down): every elastic mode below the
  // band at the automatic Q3 mesh against the Ritz reference (its 26 terms converged to
  // 1e-8 at these modes).
  const PlateDescription p         = fv12_plate();
  const ritz::RitzModes  reference = ritz::solve_free_plate_on_corner_springs(as_ritz(p), 26);
  for (const double band : {10.0, 15.0, 20.0, 25.0, 30.0})
    {
      int below = 0;
      while (reference.frequencies_Hz[below] < band)
        ++below;
      const C0ipResolution r      = FemPlate::automatic_resolution(p, band, 3);
      const auto           omega2 = fem_eigenvalues(p, r, below + 2);
      double               worst  = 0;
      for (int k = 3; k < below; ++k)
        worst =
          std::max(worst,
                   std::abs(std::sqrt(omega2[k]) / (2 * M_PI) / reference.frequencies_Hz[k] - 1));
      std::printf("FV12 at a %g Hz band: %d x %d Q3 cells, %d elastic modes, largest error "
                  "%.3f %%\n",
                  band,
                  r.cells_x,
                  r.cells_y,
                  below - 3,
                  100 * worst);
      EXPECT_LT(worst, 1e-3) << band << " Hz";
    }
}

TEST(FemModes, MatchesTheRitzReferenceOnSpringSupportedPlates)
{
  // Two rectangular plates on corner springs, the first 20 modes, at the automatic
  // resolution of a band twice the 20th mode's frequency (the automatic resolution of the
  // band itself aims at 0.1 %).
  PlateDescription paper; // 0.5 x 0.5 m acrylic, nu = 0.388
  paper.corner_stiffness_N_m  = 500;
  PlateDescription oblong     = paper;
  oblong.length_y_m           = 0.35;
  oblong.poissons_ratio       = 0.3;
  oblong.corner_stiffness_N_m = 2e4;
  for (const PlateDescription &p : {paper, oblong})
    {
      const ritz::RitzModes reference = ritz::solve_free_plate_on_corner_springs(as_ritz(p), 24);
      const double          band      = 2 * reference.frequencies_Hz[19];
      const C0ipResolution  r         = FemPlate::automatic_resolution(p, band, 3);
      const auto            omega2    = fem_eigenvalues(p, r, 20);
      double                worst     = 0;
      for (int k = 0; k < 20; ++k)
        worst =
          std::max(worst,
                   std::abs(std::sqrt(omega2[k]) / (2 * M_PI) / reference.frequencies_Hz[k] - 1));
      EXPECT_LT(worst, 5e-4);
      std::printf("%.2f x %.2f m, nu %.3f, springs %g N/m: %d x %d Q3 cells, 20 modes to "
                  "%.2f Hz, largest difference from Ritz %.4f %%\n",
                  p.length_x_m,
                  p.length_y_m,
                  p.poissons_ratio,
                  p.corner_stiffness_N_m,
                  r.cells_x,
                  r.cells_y,
                  reference.frequencies_Hz[19],
                  100 * worst);
    }
}

TEST(FemModes, ConvergesAtOrderTwoPMinusOne)
{
  // The eigenvalue error of C0IP on FE_Q(p) falls as h^(2(p-1)) (the energy norm error is
  // h^(p-1) for a smooth eigenfunction, and eigenvalue errors are its square). Measured on
  // the first elastic modes of the paper's plate against the Ritz reference.
  PlateDescription p;
  p.corner_stiffness_N_m          = 500;
  const ritz::RitzModes reference = ritz::solve_free_plate_on_corner_springs(as_ritz(p), 24);
  const int             coarse[]  = {0, 0, 8, 4, 3};
  for (int degree = 2; degree <= 4; ++degree)
    {
      double error[2];
      for (int level = 0; level < 2; ++level)
        {
          C0ipResolution r;
          r.degree  = degree;
          r.cells_x = r.cells_y = coarse[degree] << level;
          const auto omega2     = fem_eigenvalues(p, r, 8);
          error[level]          = 0;
          for (int k = 3; k < 8; ++k) // the elastic modes 4 to 8
            error[level] += omega2[k] / std::pow(2 * M_PI * reference.frequencies_Hz[k], 2) - 1;
        }
      const double order = std::log2(error[0] / error[1]);
      std::printf("Q%d: eigenvalue error %.3e at %d cells, %.3e at %d: order %.2f (theory %d)\n",
                  degree,
                  error[0],
                  coarse[degree],
                  error[1],
                  2 * coarse[degree],
                  order,
                  2 * (degree - 1));
      EXPECT_GT(error[1], 0) << "C0IP eigenvalues converge from above here";
      EXPECT_NEAR(order, 2 * (degree - 1), 0.6);
    }
}

TEST(FemModes, TooSmallAPenaltyIsRefused)
{
  C0ipResolution r;
  r.cells_x = r.cells_y = 8;
  r.penalty_factor      = 0.1;
  EXPECT_THROW(FemPlate(square_plate(0.3), r), InputError);
  r.penalty_factor = 1;
  EXPECT_NO_THROW(FemPlate(square_plate(0.3), r));
  // A mesh above 20 000 dofs is checked on 8 x 8 cells of its own shape (coercivity is a
  // property of the cells): 56 x 48 cells, 24 505 dofs.
  r.cells_x = 56, r.cells_y = 48, r.penalty_factor = 0.1;
  EXPECT_THROW(FemPlate(square_plate(0.3), r), InputError);
  const auto outcome = graindamp::testing::run_graindamp(
    "modes " + std::string(GRAINDAMP_SOURCE_DIR) +
    "/validation/scenes/paper.prm --backend fem --set \"Backend/FEM/Penalty factor=0.1\" "
    "--output " +
    graindamp::testing::scratch_path("penalty"));
  EXPECT_EQ(outcome.status, 2) << outcome.output;
  EXPECT_NE(outcome.output.find("Penalty factor"), std::string::npos) << outcome.output;
}

TEST(FemModes, CornerNodalModeIgnoresTheSpringsAndXYSwapChangesNothing)
{
  // The free square plate's mode with nodes at the four corners (lambda = 19.596).
  C0ipResolution r;
  r.cells_x = r.cells_y = 10;
  const auto free =
    frequency_parameters(square_plate(0.3), fem_eigenvalues(square_plate(0.3), r, 6));
  const auto sprung =
    frequency_parameters(square_plate(0.3, 1e6), fem_eigenvalues(square_plate(0.3, 1e6), r, 12));
  double closest = 1e9;
  for (const double l : sprung)
    closest = std::min(closest, std::abs(l / free[4] - 1));
  EXPECT_LT(closest, 1e-9) << "free lambda " << free[4];

  PlateDescription a = square_plate(0.388, 300), b = a;
  a.length_y_m = b.length_x_m = 0.7;
  C0ipResolution ra, rb;
  ra.cells_x = rb.cells_y = 8;
  ra.cells_y = rb.cells_x = 11;
  const auto ea = fem_eigenvalues(a, ra, 15), eb = fem_eigenvalues(b, rb, 15);
  // The swap is exact; what differs is rounding, and the eigen-solve's residual bound of
  // 1e-10 of (|lambda| + |sigma|), loose on the springs' lowest mode (lambda well below
  // |sigma|): 1.09e-9 there in the sanitizer build (-O2, no FMA), below 1e-9 in Release.
  for (int k = 0; k < 15; ++k)
    EXPECT_NEAR(ea[k] / eb[k], 1.0, 1e-8) << "mode " << k;
  std::printf("corner-nodal mode: free %.9f, on 1e6 N/m springs off by %.1e; x<->y agree\n",
              free[4],
              closest);
}

TEST(FemModes, SlepcAgreesWithADenseSolve)
{
  PlateDescription p = square_plate(0.388, 500);
  p.length_y_m       = 0.8;
  C0ipResolution r;
  r.cells_x = 5, r.cells_y = 4;
  const FemPlate          plate(p, r);
  const DiscreteOperators o = plate.discrete_operators();
  EigenPairs              solve;
  const ModeSet           modes = compute_plate_modes(plate, p, 30, "mumps", solve);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(Eigen::MatrixXd(o.stiffness),
                                                                  Eigen::MatrixXd(o.mass));
  const double                                              sigma = std::abs(mode_shift_1_s2(p));
  double                                                    worst = 0;
  for (int k = 0; k < 30; ++k)
    worst = std::max(worst,
                     std::abs(modes.eigenvalues_1_s2[k] - dense.eigenvalues()[k]) /
                       (std::abs(dense.eigenvalues()[k]) + sigma));
  EXPECT_LT(worst, 1e-9);
  std::printf("SLEPc against a dense solve, %d dofs, 30 modes: largest difference %.1e\n",
              static_cast<int>(o.mass.rows()),
              worst);
}

TEST(FemNewmark, UndampedEnergyIsConservedToRoundOff)
{
  PlateDescription p = square_plate(0.388, 1e4);
  C0ipResolution   r;
  r.cells_x = r.cells_y = 6;
  FemPlate plate(p, r);
  double   dt = 2e-5;
  plate.prepare({dt, {{"run", 0.0, 20000, 0.0}}});
  plate.enter_phase(0);
  const PlateLoads pulse = plate.loads_at({{0.31, 0.42}, {0.8, 0.1}}, {5.0, -2.0});
  for (int n = 0; n < 10; ++n)
    plate.advance(pulse);
  const double input = plate.energies().contact_work_J;
  const double start = plate.energies().stored_J();
  double       drift = 0;
  for (int n = 0; n < 20000; ++n)
    {
      plate.advance(PlateLoads());
      drift = std::max(drift, std::abs(plate.energies().stored_J() - start));
    }
  EXPECT_NEAR(start / input, 1.0, 1e-12) << "the loads' work is what is stored";
  // Round-off only: the integrator recovers K d from its solve, whose residual no longer
  // cancels between steps (newmark_integrator.h): about 10 eps per step, 1.6e-10 here.
  EXPECT_LT(drift / start, 1e-9);
  std::printf("undamped Newmark: energy %.9e J after the pulse (work %.9e J), largest drift "
              "over 2e4 steps %.1e relative\n",
              start,
              input,
              drift / start);
}

TEST(FemCoupling, PointMassScalesWithTheCellAndBindsTheStepOfALightPlate)
{
  // The smallest point mass, 1 / max phi^T M^-1 phi, scales as rho h times the cell's area.
  PlateDescription p = square_plate(0.3, 500);
  C0ipResolution   r;
  r.cells_x = r.cells_y = 10;
  const double thin     = FemPlate(p, r).time_step_needs(1000).point_mass_kg;
  r.cells_x = r.cells_y = 20;
  const double fine     = FemPlate(p, r).time_step_needs(1000).point_mass_kg;
  p.thickness_m *= 2;
  r.cells_x = r.cells_y = 10;
  const double thick    = FemPlate(p, r).time_step_needs(1000).point_mass_kg;
  EXPECT_NEAR(thick / thin, 2, 1e-9);
  EXPECT_NEAR(thin / fine, 4, 1e-9);
  EXPECT_LT(thin, p.mass_per_area_kg_m2() / 4 * std::pow(p.length_x_m / 10, 2))
    << "below a quarter of a cell's mass (the corner's share)";

  // The paper's scene: on its 10 mm plate the plate step spans several DEM steps (the
  // coupling's step, 2.9 us on the 14 x 14 mesh the hammer's reach asks, is near the
  // contacts' resolution, 3.2 us); on a 2 mm plate (m_p / m_pt near 1000) the coupling's
  // stability sets it far below, and the DEM step is the plate's.
  const std::string scene = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";
  for (const char *thickness : {"0.01", "0.002"})
    {
      const Scene s =
        Scene::load(scene, {"Backend/Type=fem", std::string("Plate/Thickness=") + thickness});
      CoupledSimulation    simulation(s);
      const TimeStepChoice c = simulation.time_step();
      EXPECT_LE(c.plate_step_s, c.coupling_step_s * (1 + 1e-12));
      if (std::string(thickness) == "0.01")
        EXPECT_GT(c.substeps, 1);
      else
        EXPECT_EQ(c.substeps, 1);
      std::printf("%s m plate: coupling step %.3g s, contact resolution %.3g s, DEM step %.3g s, "
                  "%d DEM steps per plate step\n",
                  thickness,
                  c.coupling_step_s,
                  c.contact_step_s,
                  c.time_step_s,
                  c.substeps);
    }
}

TEST(ModalAugmentation, GivesTruncatedModesTheFullStaticComplianceAtTheLoadPoints)
{
  // The paper's plate on 6 x 6 Q3 cells (361 dofs) on stiff corner springs (2e4 N/m), its
  // 12 lowest modes by a dense solve, and four load points: the residual point compliance
  // b^T K^-1 b - sum_r (phi_r^T b)^2 / omega_r^2, which the modes leave out, against what
  // the augmentation vectors give.
  PlateDescription p;
  p.corner_stiffness_N_m = 2e4;
  C0ipResolution r;
  r.cells_x = r.cells_y = 6;
  const FemPlate                                            plate(p, r);
  const DiscreteOperators                                   o = plate.discrete_operators();
  const Eigen::SparseMatrix<double>                         m = o.mass, k = o.stiffness;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense{Eigen::MatrixXd(k),
                                                                  Eigen::MatrixXd(m)};
  const int                                                 kept = 12;
  const Eigen::MatrixXd modes  = dense.eigenvectors().leftCols(kept);
  const Eigen::VectorXd omega2 = dense.eigenvalues().head(kept);
  LocatedPoints         where;
  plate.locate({{0.25, 0.25}, {0.27, 0.21}, {0.05, 0.4}, {0.49, 0.01}}, where);
  Eigen::MatrixXd loads = Eigen::MatrixXd::Zero(m.rows(), where.size());
  for (std::size_t j = 0; j < where.size(); ++j)
    for (int a = 0; a < where.values_per_point() / 3; ++a)
      loads(where.indices(j)[a], j) += where.values(j)[a];
  const AugmentationVectors aug = truncation_augmentation(m, k, modes, omega2, loads, 0.0);
  ASSERT_EQ(aug.shapes.cols(), 4);

  Eigen::MatrixXd basis(m.rows(), kept + 4);
  basis << modes, aug.shapes;
  const Eigen::MatrixXd mass_gram  = basis.transpose() * (m * basis);
  const Eigen::MatrixXd stiff_gram = basis.transpose() * (k * basis);
  EXPECT_LT((mass_gram - Eigen::MatrixXd::Identity(kept + 4, kept + 4)).cwiseAbs().maxCoeff(),
            1e-10);
  Eigen::MatrixXd off = stiff_gram;
  off.diagonal().setZero();
  EXPECT_LT(off.cwiseAbs().maxCoeff() / stiff_gram.diagonal().maxCoeff(), 1e-10);

  const Eigen::MatrixXd full = loads.transpose() * Eigen::MatrixXd(k).llt().solve(loads);
  for (int j = 0; j < 4; ++j)
    {
      const Eigen::VectorXd participation = basis.transpose() * loads.col(j);
      double                truncated = 0, augmented = 0;
      for (int b = 0; b < kept + 4; ++b)
        {
          const double w2 = b < kept ? omega2[b] : aug.omega2[b - kept];
          (b < kept ? truncated : augmented) += participation[b] * participation[b] / w2;
        }
      const double residual = full(j, j) - truncated;
      EXPECT_NEAR(augmented / residual, 1, 1e-6) << "point " << j;
      EXPECT_GT(residual / full(j, j), 0.005) << "the modes alone miss a part, point " << j;
      std::printf("point %d: compliance %.6e m/N, the 12 modes leave out %.2f %% of it; the 4 "
                  "vectors give that part to %.1e\n",
                  j,
                  full(j, j),
                  100 * residual / full(j, j),
                  std::abs(augmented / residual - 1));
    }
}

TEST(FemModeSet, RoundTripsAndRefusesStaleOrCorruptFiles)
{
  const PlateDescription p = square_plate(0.3, 100);
  C0ipResolution         r;
  r.cells_x = r.cells_y = 4;
  const FemPlate    plate(p, r);
  EigenPairs        solve;
  const ModeSet     modes = compute_plate_modes(plate, p, 8, "mumps", solve);
  const std::string file  = graindamp::testing::scratch_path("modes.bin");
  save_mode_set(modes, file);
  const ModeSet back = load_mode_set(file, modes.key);
  EXPECT_EQ(back.eigenvalues_1_s2, modes.eigenvalues_1_s2);
  EXPECT_EQ(back.kinds, modes.kinds);
  EXPECT_TRUE(back.shapes == modes.shapes);
  EXPECT_EQ(back.discretisation, modes.discretisation);

  PlateDescription other = p;
  other.corner_stiffness_N_m *= 2;
  EXPECT_NE(mode_set_key(other, modes.discretisation), modes.key);
  EXPECT_THROW(load_mode_set(file, mode_set_key(other, modes.discretisation)), std::runtime_error);
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    f.put('x');
  }
  EXPECT_THROW(load_mode_set(file, modes.key), std::runtime_error);
}

TEST(FemModesCommand, WritesItsFilesAndRefusesARigidBackendOrAnUnwritableFolder)
{
  const std::string folder = graindamp::testing::scratch_path("modes_command");
  std::filesystem::remove_all(folder);
  const std::string scene = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";
  const auto        ok    = graindamp::testing::run_graindamp(
    "modes " + scene + " --backend fem --count 14 --sensors --set Output/Plots=false --output " +
    folder);
  EXPECT_EQ(ok.status, 0) << ok.output;
  for (const char *name : {"modes.csv",
                           "mode_shapes.csv",
                           "modes.vtu",
                           "modes_at_sensors.csv",
                           "summary.json",
                           "modes.bin"})
    EXPECT_TRUE(std::filesystem::exists(folder + "/" + name)) << name;
  const std::string csv = graindamp::testing::read_text(folder + "/modes.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 15);
  EXPECT_NE(csv.find(",rigid,"), std::string::npos);
  const auto refused = graindamp::testing::run_graindamp("modes " + scene + " --backend rigid");
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.output.find("--backend"), std::string::npos) << refused.output;
  const auto unwritable =
    graindamp::testing::run_graindamp("modes " + scene + " --backend fem --output /proc/graindamp");
  EXPECT_EQ(unwritable.status, 2) << unwritable.output;
  EXPECT_NE(unwritable.output.find("--output"), std::string::npos) << unwritable.output;
}

TEST(FemModes, AgreesWithFdtdExtrapolatedFromThreeGrids)
{
  // The paper's plate on its springs (nu = 0.388, 500 N/m), first 20 modes: `fdtd` on
  // grids of 10, 5 and 2.5 mm, extrapolated (Richardson, with the order observed on the
  // three grids), against `fem` converged (Q4, 16 x 16 cells); and `fdtd` at 5 mm against
  // `fem` at its defaults for a 1 kHz band.
  PlateDescription p;
  p.corner_stiffness_N_m = 500;
  auto fdtd              = [&](const double spacing) {
    const FdtdPlate plate(p, spacing);
    EigenPairs      solve;
    return compute_plate_modes(plate, p, 20, "mumps", solve).eigenvalues_1_s2;
  };
  const auto     coarse = fdtd(0.01), middle = fdtd(0.005), fine = fdtd(0.0025);
  C0ipResolution converged;
  converged.degree  = 4;
  converged.cells_x = converged.cells_y = 16;
  const auto fem                        = fem_eigenvalues(p, converged, 20);
  const auto defaults = fem_eigenvalues(p, FemPlate::automatic_resolution(p, 1000, 3), 20);
  double     worst = 0, worst_5mm = 0, lowest_order = 1e9, highest_order = 0;
  std::printf("mode  fdtd 10/5/2.5 mm (Hz)           order  Richardson  fem (Q4 16x16)  diff\n");
  for (int k = 3; k < 20; ++k) // the elastic modes (the rigid ones are at 4 and 7 Hz)
    {
      auto         hz = [](const double l) { return std::sqrt(l) / (2 * M_PI); };
      const double order =
        std::log2((hz(coarse[k]) - hz(middle[k])) / (hz(middle[k]) - hz(fine[k])));
      const double extrapolated =
        hz(fine[k]) + (hz(fine[k]) - hz(middle[k])) / (std::pow(2.0, order) - 1);
      const double difference = extrapolated / hz(fem[k]) - 1;
      worst                   = std::max(worst, std::abs(difference));
      worst_5mm               = std::max(worst_5mm, std::abs(hz(middle[k]) / hz(defaults[k]) - 1));
      lowest_order            = std::min(lowest_order, order);
      highest_order           = std::max(highest_order, order);
      std::printf("%3d  %9.4f %9.4f %9.4f  %5.2f  %10.4f  %10.4f  %+.4f %%\n",
                  k + 1,
                  hz(coarse[k]),
                  hz(middle[k]),
                  hz(fine[k]),
                  order,
                  extrapolated,
                  hz(fem[k]),
                  100 * difference);
    }
  std::printf("Richardson-extrapolated fdtd against converged fem: largest difference %.4f %% "
              "(observed orders %.2f to %.2f); fdtd at 5 mm against fem at its 1 kHz defaults: "
              "%.3f %%\n",
              100 * worst,
              lowest_order,
              highest_order,
              100 * worst_5mm);
  EXPECT_LT(worst, 2e-4);
  EXPECT_GT(lowest_order, 1.5);
  EXPECT_LT(highest_order, 2.5);
}

namespace
{
  // modes.csv's modal masses by mode (from the fourth column).
  std::vector<double>
  modal_masses(const std::string &modes_csv)
  {
    std::ifstream       in(modes_csv);
    std::string         line;
    std::vector<double> masses;
    std::getline(in, line);
    while (std::getline(in, line))
      {
        std::stringstream row(line);
        std::string       cell;
        for (int k = 0; k < 4; ++k)
          std::getline(row, cell, ',');
        masses.push_back(std::stod(cell));
      }
    return masses;
  }
} // namespace

TEST(FemModesCommand, APairOfOneFrequencyIsSymmetricAndAntisymmetricOnEveryBackend)
{
  // The paper's square plate: its pairs of one frequency (the rockings, (1,2)/(2,1), ...)
  // come out of the solver as any rotation of the pair. modes.csv turns each to the shapes
  // symmetric and antisymmetric about the diagonal, so that fem and fdtd (5 mm) give the
  // same modal masses, within their discretisations' difference (1 %: 0.48 % at 423 Hz;
  // the pair at 138 Hz had 0.314 and 0.244 kg before).
  std::vector<std::vector<double>> masses;
  for (const std::string backend : {"fem", "fdtd"})
    {
      const std::string folder = graindamp::testing::scratch_path("pairs_" + backend);
      const auto        o      = graindamp::testing::run_graindamp(
        "modes " + std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm --backend " +
        backend + " --count 15 --set Output/Plots=false --output " + folder);
      ASSERT_EQ(o.status, 0) << o.output;
      masses.push_back(modal_masses(folder + "/modes.csv"));
    }
  ASSERT_EQ(masses[0].size(), 15u);
  ASSERT_EQ(masses[1].size(), 15u);
  double worst = 0;
  for (std::size_t m = 0; m < 15; ++m)
    worst = std::max(worst, std::abs(masses[1][m] / masses[0][m] - 1));
  EXPECT_LT(worst, 1e-2);
  // Each member of the pair at 138 Hz (modes 7 and 8) is the other's mirror image.
  EXPECT_NEAR(masses[0][6], masses[0][7], 1e-6 * masses[0][6]);
  std::printf("modal masses, fem against fdtd, modes 1-15: worst %.2e; pair 7-8: %.6g, %.6g kg\n",
              worst,
              masses[0][6],
              masses[0][7]);
}
