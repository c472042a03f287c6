// Stability of the FDTD plate at its computed step.
// - The step bound comes from the operator's own largest eigenvalue (springs included);
//   the Lanczos estimate matches a dense eigensolver.
// - Undamped, the discrete energy H = 1/2 |dw/dt|_M^2 + 1/2 <K w^{n+1}, w^n> is conserved
//   to round-off over 1e5 steps.
// - At 0.99 of the stable step (with springs, with and without the xi and mu losses) a
//   response with every mode in it stays bounded over 1e6 steps.
// - Damped and loaded, the losses summed from the loss terms close the energy identity.
// - A user step of 1.05 times the bound is refused by `graindamp run`.
// - Corner springs of 1e12 N/m, stepped implicitly, leave the step as it is without them,
//   and the plate started in its lowest mode keeps that mode's frequency and energy.
#include "fdtd/fdtd_modes.h"
#include "fdtd/fdtd_plate.h"

#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

using namespace graindamp;

namespace
{
  // Random nodal displacements: every mode of the grid is excited.
  void
  excite_all_modes(FdtdPlate &plate, const unsigned seed)
  {
    std::mt19937                           random(seed);
    std::uniform_real_distribution<double> u(-1e-6, 1e-6);
    std::vector<double>                    w(plate.grid().size());
    for (double &x : w)
      x = u(random);
    plate.set_displacement(w, w);
  }

  double
  largest_displacement(const FdtdPlate &plate)
  {
    double m = 0;
    for (const double w : plate.displacement())
      m = std::max(m, std::abs(w));
    return m;
  }

  PlateDescription
  plate_on_springs()
  {
    PlateDescription p; // Table 1 acrylic plate
    p.corner_stiffness_N_m = 5e6;
    return p;
  }
} // namespace

TEST(FdtdStability, LanczosMatchesDenseLargestEigenvalue)
{
  PlateDescription p = plate_on_springs();
  // Free corners, moderate springs, and springs so stiff that they set the bound.
  for (const double stiffness : {0.0, 5e6, 3e8})
    {
      p.corner_stiffness_N_m = stiffness;
      const KirchhoffGridOperator grid(p, 14, 12);
      Eigen::MatrixXd             S(grid.stiffness());
      for (int r = 0; r < grid.size(); ++r)
        for (int c = 0; c < grid.size(); ++c)
          S(r, c) /= std::sqrt(grid.mass()[r] * grid.mass()[c]);
      const double dense =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(S).eigenvalues().maxCoeff();
      // The estimate is the largest Ritz value plus its residual bound: never below the
      // largest eigenvalue (a step from it would be unstable), and above it by the bound
      // only: 1.2e-9 of it in the sanitizer build (-O2, no FMA), below 1e-9 in Release.
      const double ratio = grid.largest_eigenvalue() / dense;
      EXPECT_GE(ratio, 1 - 1e-12) << "springs " << stiffness;
      EXPECT_LE(ratio, 1 + 1e-8) << "springs " << stiffness;
    }
}

TEST(FdtdStability, UndampedEnergyConservedToRoundOff)
{
  const PlateDescription p = plate_on_springs();
  FdtdPlate              plate(p, 0.005);
  plate.initialize(0.99 * plate.stable_time_step(), 0);
  excite_all_modes(plate, 1);
  plate.advance(PlateLoads());
  const double e0    = plate.energies().stored_J();
  double       worst = 0;
  for (int n = 1; n < 100000; ++n)
    {
      plate.advance(PlateLoads());
      if (n % 100 == 0)
        worst = std::max(worst, std::abs(plate.energies().stored_J() - e0) / e0);
    }
  EXPECT_LT(worst, 1e-10);
  EXPECT_LT(std::abs(plate.energies().dissipated_J) / e0, 1e-10);
  std::printf("largest relative energy change over 1e5 steps: %.2e\n", worst);
}

// Damped (mu, xi, corner dashpots) and loaded at interior, edge, near-corner and corner
// points: the losses, summed node by node from c and xi, equal the loads' work minus the
// change of the stored energy H, as the scheme's energy identity says, to round-off. A
// wrong loss term in any of the kernels, or in the correction at loaded nodes, breaks it.
TEST(FdtdStability, LossesCloseTheEnergyIdentity)
{
  PlateDescription p     = plate_on_springs();
  p.mass_damping_1_s     = 20;
  p.stiffness_damping_s  = 5e-7;
  p.corner_stiffness_N_m = 500;
  p.corner_damping_N_s_m = 50;
  for (const double xi : {0.0, 5e-7})
    {
      p.stiffness_damping_s = xi;
      FdtdPlate plate(p, 0.005);
      plate.initialize(0.9 * plate.stable_time_step(), 0);
      excite_all_modes(plate, 2);
      const double h0          = plate.energies().stored_J();
      const double points[][2] = {
        {0.2, 0.3}, {0.0, 0.25}, {0.25, 0.5}, {0.003, 0.002}, {0.5, 0.5}, {0.4987, 0.0}};
      for (int n = 0; n < 20000; ++n)
        {
          std::vector<SurfacePoint> where;
          std::vector<double>       forces;
          for (int k = 0; k < 6; ++k)
            {
              where.push_back({points[k][0], points[k][1]});
              forces.push_back(10 * std::sin(2e3 * (k + 1) * n * 5e-7));
            }
          plate.advance(plate.loads_at(where, forces));
        }
      const PlateEnergies e = plate.energies();
      const double        residual =
        plate.energies().contact_work_J - (e.stored_J() - h0) - e.dissipated_J;
      const double scale = std::max(std::abs(plate.energies().contact_work_J), e.dissipated_J);
      EXPECT_GT(e.dissipated_J, 0);
      EXPECT_LT(std::abs(residual) / scale, 1e-9) << "xi = " << xi;
      std::printf("xi %.1e: load work %.6e J, change of H %.6e J, losses %.6e J, residual %.2e\n",
                  xi,
                  plate.energies().contact_work_J,
                  e.stored_J() - h0,
                  e.dissipated_J,
                  residual / scale);
    }
}

TEST(FdtdStability, BoundedAtNinetyNinePercentOfTheStableStep)
{
  PlateDescription lossy     = plate_on_springs();
  lossy.stiffness_damping_s  = 2e-6; // here the xi term dominates the bound
  lossy.mass_damping_1_s     = 10;
  lossy.corner_damping_N_s_m = 5;
  for (const PlateDescription &p : {plate_on_springs(), lossy})
    {
      FdtdPlate plate(p, 0.01);
      plate.initialize(0.99 * plate.stable_time_step(), 0);
      excite_all_modes(plate, 2);
      const double start = largest_displacement(plate);
      plate.advance(PlateLoads());
      const double e0 = plate.energies().stored_J();
      for (int n = 1; n < 1000000; ++n)
        plate.advance(PlateLoads());
      EXPECT_TRUE(plate.state_is_sane());
      EXPECT_LT(largest_displacement(plate), 10 * start);
      EXPECT_LE(plate.energies().stored_J(), e0 * (1 + 1e-9)) << "energy never grows";
      std::printf("xi = %g s: stable step %.4g s, energy after 1e6 steps %.3g of the start\n",
                  p.stiffness_damping_s,
                  plate.stable_time_step(),
                  plate.energies().stored_J() / e0);
    }
}

TEST(FdtdStability, UserStepAboveTheBoundIsRefused)
{
  const auto folder = graindamp::testing::scratch_folder() / "fdtd_step";
  std::filesystem::create_directories(folder);
  FdtdPlate    plate(PlateDescription(), 0.005); // the scene's plate
  const double bound = plate.stable_time_step();
  {
    std::ofstream scene(folder / "scene.prm");
    scene << "subsection Particles\n  set Count = 0\nend\n"
             "subsection Simulation\n  set End time = 0.001\n  set Time step = "
          << 1.05 * bound << "\nend\nsubsection Output\n  set Plots = false\nend\n";
  }
  const std::string command = std::string(GRAINDAMP_EXECUTABLE) + " run " +
                              (folder / "scene.prm").string() + " --output " +
                              (folder / "out").string() + " 2>&1";
  FILE                 *pipe = popen(command.c_str(), "r");
  std::string           output;
  std::array<char, 512> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe))
    output += buffer.data();
  const int status = pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 2) << output;
  EXPECT_NE(output.find("Simulation/Time step"), std::string::npos) << output;
  char limit[32];
  std::snprintf(limit, sizeof(limit), "%.5g", bound);
  EXPECT_NE(output.find(std::string(limit).substr(0, 5)), std::string::npos)
    << "gives the bound " << limit << ": " << output;
}

// Springs of 1e12 N/m hold the corners still (the corner-supported plate). Stepped
// explicitly, a spring on the corner node's mass m_c would need k < 2 sqrt(m_c / s), 1.7e-8 s
// on this plate; stepped implicitly it does not enter the bound, which stays that of the
// free plate. Started in the lowest discrete mode of K v = lambda M v (shift-and-invert,
// an independent computation), the plate at 0.99 of that bound oscillates at
// sqrt(lambda_1) (the central difference's own shift, lambda k^2 / 24, is 2e-8 here), keeps
// its energy, and its corners stay still; lambda_1 a^2 sqrt(rho h / D) is the
// corner-supported plate's 7.11 within the grid's error.
TEST(FdtdStability, StiffCornerSpringsDoNotLimitTheStep)
{
  PlateDescription p     = plate_on_springs();
  p.poissons_ratio       = 0.3;
  p.corner_stiffness_N_m = 1e12;
  p.corner_damping_N_s_m = p.mass_damping_1_s = p.stiffness_damping_s = 0;
  PlateDescription free                                               = p;
  free.corner_stiffness_N_m                                           = 0;
  FdtdPlate plate(p, 0.005);
  EXPECT_EQ(plate.stable_time_step(), FdtdPlate(free, 0.005).stable_time_step());
  const double corner_mass   = plate.grid().mass()[plate.grid().corners()[0]];
  const double explicit_step = 2 * std::sqrt(corner_mass / p.corner_stiffness_N_m);
  EXPECT_GT(plate.stable_time_step(), 50 * explicit_step);

  const PlateModes      modes  = lowest_modes(plate.grid(), 1, 1.0);
  const double          lambda = modes.eigenvalues_1_s2[0];
  const Eigen::VectorXd shape  = modes.shapes.col(0);
  const double          D      = p.youngs_modulus_Pa * std::pow(p.thickness_m, 3) /
                   (12 * (1 - p.poissons_ratio * p.poissons_ratio));
  const double dimensionless =
    std::sqrt(lambda) * p.length_x_m * p.length_x_m * std::sqrt(p.mass_per_area_kg_m2() / D);
  EXPECT_NEAR(dimensionless / 7.11, 1.0, 5e-3);

  const double k = 0.99 * plate.stable_time_step();
  plate.initialize(k, 0);
  const std::vector<double> start(shape.data(), shape.data() + shape.size());
  plate.set_displacement(start, start);
  const Eigen::Map<const Eigen::VectorXd> m(plate.grid().mass().data(), plate.grid().size());
  auto                                    modal_coordinate = [&] {
    const std::vector<double> w = plate.displacement();
    return Eigen::Map<const Eigen::VectorXd>(w.data(), w.size()).dot(m.cwiseProduct(shape));
  };
  // Two periods; q^{n+1} + q^{n-1} = 2 cos(omega k) q^n, fitted by least squares.
  const long          steps = std::lround(2 * 2 * M_PI / std::sqrt(lambda) / k);
  std::vector<double> q{modal_coordinate()};
  double              corner = 0;
  plate.advance(PlateLoads());
  const double e0 = plate.energies().stored_J();
  for (long n = 1; n < steps; ++n)
    {
      q.push_back(modal_coordinate());
      for (const int c : plate.grid().corners())
        corner = std::max(corner, std::abs(plate.displacement()[c]));
      plate.advance(PlateLoads());
    }
  double cross = 0, square = 0;
  for (std::size_t n = 1; n + 1 < q.size(); ++n)
    cross += q[n] * (q[n + 1] + q[n - 1]), square += 2 * q[n] * q[n];
  const double omega = std::acos(cross / square) / k;
  EXPECT_NEAR(omega / std::sqrt(lambda), 1.0, 1e-6);
  EXPECT_NEAR(plate.energies().stored_J() / e0, 1.0, 1e-10);
  EXPECT_LT(corner, 1e-6 * shape.cwiseAbs().maxCoeff());
  std::printf("springs 1e12 N/m: step %.4g s (explicit springs: %.3g s); lambda_1 a^2 "
              "sqrt(rho h / D) = %.5f; omega / sqrt(lambda_1) - 1 = %.2e; corners %.1e of the "
              "largest\n",
              plate.stable_time_step(),
              explicit_step,
              dimensionless,
              omega / std::sqrt(lambda) - 1,
              corner / shape.cwiseAbs().maxCoeff());
}
