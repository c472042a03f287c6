// The FDTD plate operator against the published frequencies of a completely free square
// plate (Leissa 1969, NASA SP-160, nu = 0.3; shared/REFERENCES.md), as
// lambda = omega a^2 sqrt(rho h / D):
//   13.468, 19.596, 24.270, 34.801 (x2), 61.093 (x2), 63.686.
// - at 5 mm on a 0.5 m plate the first 8 elastic modes are within 1 %;
// - on 10, 5 and 2.5 mm grids they converge at second order (the free-edge and
//   free-corner conditions are exact to the order of the scheme);
// - the mode with a node at every corner (19.596) keeps its frequency on stiff corner
//   springs;
// - a rectangular plate with unequal spacings gives the same eigenvalues turned by 90
//   degrees and converges at second order too;
// - the mass and stiffness damping (mu, xi) make each mode decay at the analytical rate
//   mu/2 + xi omega^2/2.
#include "fdtd/fdtd_modes.h"
#include "fdtd/fdtd_plate.h"
#include "fdtd/kirchhoff_grid_operator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace graindamp;

namespace
{
  const std::vector<double> leissa =
    {13.468, 19.596, 24.270, 34.801, 34.801, 61.093, 61.093, 63.686};

  PlateDescription
  free_plate(const double nu)
  {
    PlateDescription p; // 0.5 m x 0.5 m x 10 mm acrylic
    p.poissons_ratio = nu;
    return p;
  }

  // omega^2 -> lambda
  double
  dimensionless(const PlateDescription &p, const double eigenvalue)
  {
    return std::sqrt(std::max(eigenvalue, 0.0)) * p.length_x_m * p.length_x_m *
           std::sqrt(p.mass_per_area_kg_m2() / p.flexural_rigidity_N_m());
  }

  double
  shift_for(const PlateDescription &p)
  {
    // Well below the first elastic mode: (0.3 omega_1)^2.
    const double omega1 = 13.468 / (p.length_x_m * p.length_x_m) *
                          std::sqrt(p.flexural_rigidity_N_m() / p.mass_per_area_kg_m2());
    return std::pow(0.3 * omega1, 2);
  }

  // The `count` lowest lambda on an nx x ny grid (from 3 rigid-body modes on a free plate).
  std::vector<double>
  lambdas(const PlateDescription &p, const int nx, const int ny, const int count)
  {
    const KirchhoffGridOperator grid(p, nx, ny);
    const PlateModes            modes = lowest_modes(grid, count, shift_for(p));
    std::vector<double>         lambda;
    for (const double e : modes.eigenvalues_1_s2)
      lambda.push_back(dimensionless(p, e));
    return lambda;
  }

  // The three rigid-body modes, then the first 8 elastic ones.
  std::vector<double>
  free_plate_lambdas(const PlateDescription &p, const int intervals)
  {
    return lambdas(p, intervals, intervals, 11);
  }
} // namespace

TEST(FdtdModes, FreePlateMatchesLeissaAtFiveMillimetres)
{
  const PlateDescription    p      = free_plate(0.3);
  const std::vector<double> lambda = free_plate_lambdas(p, 100);
  for (int k = 0; k < 3; ++k)
    EXPECT_LT(lambda[k], 1e-3) << "rigid-body mode " << k;
  for (int k = 0; k < 8; ++k)
    {
      EXPECT_NEAR(lambda[3 + k] / leissa[k], 1.0, 0.01) << "elastic mode " << k + 1;
      std::printf("mode %d: lambda %.4f (Leissa %.3f, %+.3f %%)\n",
                  k + 1,
                  lambda[3 + k],
                  leissa[k],
                  100 * (lambda[3 + k] / leissa[k] - 1));
    }
  // Degenerate pairs come out as pairs.
  EXPECT_NEAR(lambda[6] / lambda[7], 1.0, 1e-9);
  EXPECT_NEAR(lambda[8] / lambda[9], 1.0, 1e-9);
}

TEST(FdtdModes, SecondOrderConvergenceOnThreeGrids)
{
  const PlateDescription    p      = free_plate(0.3);
  const std::vector<double> coarse = free_plate_lambdas(p, 50);  // 10 mm
  const std::vector<double> medium = free_plate_lambdas(p, 100); // 5 mm
  const std::vector<double> fine   = free_plate_lambdas(p, 200); // 2.5 mm
  for (int k = 3; k < 11; ++k)
    {
      const double order =
        std::log2(std::abs(coarse[k] - medium[k]) / std::abs(medium[k] - fine[k]));
      const double extrapolated = fine[k] + (fine[k] - medium[k]) / 3; // Richardson, order 2
      EXPECT_NEAR(order, 2.0, 0.15) << "elastic mode " << k - 2;
      EXPECT_NEAR(extrapolated / leissa[k - 3], 1.0, 2e-4) << "elastic mode " << k - 2;
      std::printf("mode %d: %.5f %.5f %.5f  order %.3f  extrapolated %.4f\n",
                  k - 2,
                  coarse[k],
                  medium[k],
                  fine[k],
                  order,
                  extrapolated);
    }
}

TEST(FdtdModes, CornerNodeModeIgnoresCornerSprings)
{
  PlateDescription          p    = free_plate(0.3);
  const std::vector<double> free = free_plate_lambdas(p, 100);
  p.corner_stiffness_N_m         = 1e7; // far stiffer than the plate near a corner
  const KirchhoffGridOperator grid(p, 100, 100);
  const PlateModes            modes = lowest_modes(grid, 11, shift_for(p));
  // The free mode 19.596 (w = 0 at every corner) is still there, unchanged.
  double closest = 0;
  for (const double e : modes.eigenvalues_1_s2)
    if (std::abs(dimensionless(p, e) - free[4]) < std::abs(closest - free[4]))
      closest = dimensionless(p, e);
  EXPECT_NEAR(closest / free[4], 1.0, 1e-9);
  // The others moved: the springs do act.
  EXPECT_GT(std::abs(dimensionless(p, modes.eigenvalues_1_s2[0])), 1.0);
  std::printf("corner-node mode: free %.6f, on springs %.6f\n", free[4], closest);
}

// Rectangular plates, with unequal spacings along x and y: the operator of a plate and that
// of the same plate turned by 90 degrees have the same eigenvalues (the scheme treats x and y
// alike), and on three grids they converge at second order as on the square.
TEST(FdtdModes, RectangularPlateIsSymmetricAndConvergesAtSecondOrder)
{
  PlateDescription wide = free_plate(0.3), tall = free_plate(0.3);
  wide.length_x_m = tall.length_y_m = 0.5;
  wide.length_y_m = tall.length_x_m = 0.31;
  // hx = 5 mm, hy = 4.92 mm, and turned.
  const std::vector<double> a = lambdas(wide, 100, 63, 9), b = lambdas(tall, 63, 100, 9);
  for (int k = 3; k < 9; ++k)
    EXPECT_NEAR(b[k] * std::pow(0.5 / 0.31, 2) / a[k], 1.0, 1e-8) << "elastic mode " << k - 2;

  const std::vector<double> coarse = lambdas(wide, 50, 31, 9), medium = lambdas(wide, 100, 62, 9),
                            fine = lambdas(wide, 200, 124, 9);
  for (int k = 3; k < 9; ++k)
    {
      const double order =
        std::log2(std::abs(coarse[k] - medium[k]) / std::abs(medium[k] - fine[k]));
      EXPECT_NEAR(order, 2.0, 0.15) << "elastic mode " << k - 2;
      std::printf("0.5 x 0.31 m, mode %d: %.5f %.5f %.5f  order %.3f\n",
                  k - 2,
                  coarse[k],
                  medium[k],
                  fine[k],
                  order);
    }
}

// The two loss terms of Eq. (1) against their analytical decay rates. A free plate with
// proportional damping (mu M + xi K) keeps its modes apart; a mode of angular frequency
// omega decays as exp(-sigma t) with sigma = mu/2 + xi omega^2 / 2, so its energy as
// exp(-2 sigma t). Started in one mode shape, the plate's energy must decay at that rate.
TEST(FdtdModes, ModesDecayAtTheRatesOfMassAndStiffnessDamping)
{
  for (const auto &[mu, xi] : {std::pair{20.0, 0.0}, std::pair{0.0, 1e-5}})
    {
      PlateDescription p                    = free_plate(0.3);
      p.mass_damping_1_s                    = mu;
      p.stiffness_damping_s                 = xi;
      const int                   intervals = 50; // 10 mm
      const KirchhoffGridOperator grid(p, intervals, intervals);
      const PlateModes            modes = lowest_modes(grid, 11, shift_for(p));
      for (const int k : {3, 10}) // the first and the eighth elastic mode
        {
          const double omega = std::sqrt(modes.eigenvalues_1_s2[k]);
          const double sigma = mu / 2 + xi * omega * omega / 2;
          FdtdPlate    plate(p, 0.5 / intervals);
          const double dt = 0.9 * plate.stable_time_step();
          plate.initialize(dt, 0);
          std::vector<double> shape(modes.shapes.rows());
          for (int i = 0; i < modes.shapes.rows(); ++i)
            shape[i] = 1e-6 * modes.shapes(i, k) / modes.shapes.col(k).cwiseAbs().maxCoeff();
          plate.set_displacement(shape, shape);
          // ln H against t over about two decay times (at most 0.25 s), fitted by least squares.
          const long steps = std::lround(std::min(1.0 / sigma, 0.25) / dt);
          double     st = 0, sy = 0, stt = 0, sty = 0;
          long       samples = 0;
          for (long n = 0; n < steps; ++n)
            {
              plate.advance(PlateLoads());
              if (n % 64 == 0)
                {
                  const double t = (n + 0.5) * dt, y = std::log(plate.energies().stored_J());
                  st += t, sy += y, stt += t * t, sty += t * y, ++samples;
                }
            }
          const double slope = (samples * sty - st * sy) / (samples * stt - st * st);
          EXPECT_NEAR(-slope / (2 * sigma), 1.0, 0.01)
            << "mu " << mu << ", xi " << xi << ", mode " << k - 2;
          std::printf(
            "mu %g 1/s, xi %g s, mode %d (%.1f Hz): energy decay rate %.4f 1/s, 2 sigma %.4f 1/s\n",
            mu,
            xi,
            k - 2,
            omega / (2 * M_PI),
            -slope,
            2 * sigma);
        }
    }
}
