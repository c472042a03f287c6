// Coupling of the DEM and the FDTD plate (the paper's section 2.3).
// - Without particles the plate is linear: the accelerance at 10 N and at 100 N agree to
//   1e-6 (relative).
// - A particle at rest on the plate: the plate's deflection equals its static response
//   K w = f to the particle's weight, f spread with the bilinear weights.
// - A drop: the vertical impulse the particle loses is the one the plate gains.
// - The coupled paper scene closes its energy balance within 1 %.
#include "fdtd/fdtd_plate.h"
#include "src/coupled_simulation.h"
#include "src/dem.h"
#include "src/parameters.h"
#include "src/scene.h"
#include "src/spectra.h"

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

using namespace graindamp;

namespace
{
  // A scene from the paper's file with overrides.
  struct SceneFixture
  {
    ParameterSet parameters;
    Scene        scene;
    explicit SceneFixture(const std::vector<std::string> &overrides)
    {
      Scene::declare_parameters(parameters);
      const std::string file = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";
      parameters.read_file(file);
      for (const auto &o : overrides)
        parameters.apply_override(o);
      scene = Scene::parse(parameters, file);
    }
  };

  Accelerance accelerance_at(const double force)
  {
    SceneFixture f({"Particles/Count=0", "Simulation/End time=0.05",
                    "Excitation/Peak force=" + std::to_string(force)});
    CoupledSimulation simulation(f.scene, f.parameters);
    const RunResult   r = simulation.simulate();
    EXPECT_EQ(r.status, "ok");
    return compute_accelerance(r.record.force_N, r.record.acceleration_m_s2, r.record.dt_s, 0, 5000);
  }
} // namespace

TEST(FdtdCoupling, BarePlateIsLinearInTheForce)
{
  const Accelerance low = accelerance_at(10), high = accelerance_at(100);
  ASSERT_EQ(low.frequency_Hz.size(), high.frequency_Hz.size());
  ASSERT_GT(low.frequency_Hz.size(), 100u);
  double worst = 0;
  for (std::size_t k = 1; k < low.frequency_Hz.size(); ++k)
    {
      const auto h10 = low.accelerance[0][k], h100 = high.accelerance[0][k];
      worst = std::max(worst, std::abs(h10 - h100) / std::abs(h100));
    }
  EXPECT_LT(worst, 1e-6);
  std::printf("largest relative difference of the accelerance, 10 N vs 100 N: %.2e\n", worst);
}

TEST(FdtdCoupling, ParticleAtRestDeflectsThePlateByItsWeight)
{
  // One lead sphere at the centre of a plate on stiff corner springs, settled with strong
  // damping; then its plate's deflection against the static solution.
  SceneFixture f({"Particles/Count=1", "Plate/Corner spring stiffness=1e5", "Backend/FDTD/Grid spacing=0.01",
                  "Excitation/Shape=none", "Simulation/Settling time=0.4",
                  "Simulation/Settling damping=200", "Simulation/End time=0.001"});
  CoupledSimulation simulation(f.scene, f.parameters);
  const RunResult   r = simulation.simulate();
  ASSERT_EQ(r.status, "ok");
  const auto &plate = dynamic_cast<const FdtdPlate &>(simulation.plate());
  const auto &grid  = plate.grid();
  const auto &p     = simulation.dem()->particles();

  // K w = f with the weight m g spread bilinearly at the particle's (x, y).
  Eigen::VectorXd force = Eigen::VectorXd::Zero(grid.size());
  const double    x = p.x[0] / grid.spacing_x(), y = p.y[0] / grid.spacing_y();
  const int       i = static_cast<int>(x), j = static_cast<int>(y);
  const double    a = x - i, b = y - j, weight = -simulation.dem()->mass() * 9.81;
  force[grid.index(i, j)] += weight * (1 - a) * (1 - b);
  force[grid.index(i + 1, j)] += weight * a * (1 - b);
  force[grid.index(i, j + 1)] += weight * (1 - a) * b;
  force[grid.index(i + 1, j + 1)] += weight * a * b;
  Eigen::SparseMatrix<double>                        K = grid.stiffness();
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(K);
  const Eigen::VectorXd static_w = solver.solve(force);

  const std::vector<double>               now = plate.displacement();
  const Eigen::Map<const Eigen::VectorXd> w(now.data(), grid.size());
  const double error = (w - static_w).norm() / static_w.norm();
  EXPECT_LT(error, 1e-3);
  std::printf("static deflection under the particle: %.6g m (plate) vs %.6g m (K w = m g), "
              "field error %.2e\n", w[grid.index(i, j)], static_w[grid.index(i, j)], error);
}

TEST(FdtdCoupling, DropImpulseLostByTheParticleIsGainedByThePlate)
{
  // No gravity, no plate loss, free corners: only the contact exchanges momentum.
  SceneFixture f({"Particles/Count=1", "Plate/Corner spring stiffness=0", "Plate/Corner spring damping=0",
                  "Plate/Mass damping=0", "Excitation/Shape=none", "Simulation/Gravity=0",
                  "Simulation/Settling time=0", "Simulation/End time=0.002"});
  CoupledSimulation simulation(f.scene, f.parameters);
  DemModel         &dem = *simulation.dem();
  dem.particles().z[0] = 0.005 + 0.004 + 1e-5; // just above the top surface
  dem.particles().vz[0] = -1.0;
  const double    before = dem.mass() * dem.particles().vz[0];
  const RunResult r      = simulation.simulate();
  ASSERT_EQ(r.status, "ok");
  ASSERT_GT(r.contacts.particle_plate, 0) << "the particle hit the plate";
  const double particle_gain = dem.mass() * dem.particles().vz[0] - before;
  const double plate_gain = dynamic_cast<const FdtdPlate &>(simulation.plate()).vertical_momentum();
  EXPECT_GT(particle_gain, 0.5 * dem.mass());
  EXPECT_NEAR(plate_gain / -particle_gain, 1.0, 1e-10);
  std::printf("impulse: particle %.9g N s, plate %.9g N s\n", particle_gain, plate_gain);
}

TEST(FdtdCoupling, PaperSceneClosesItsEnergyBalance)
{
  SceneFixture      f({"Output/Particle interval=0"});
  CoupledSimulation simulation(f.scene, f.parameters);
  const RunResult   r = simulation.simulate();
  ASSERT_EQ(r.status, "ok");
  EXPECT_EQ(r.particles, 80);
  EXPECT_GT(r.contacts.particle_plate, 0);
  EXPECT_GT(r.energy.excitation_work_J, 0);
  EXPECT_LT(r.energy.balance_error(), 0.01);
  std::printf("paper scene: input %.6g J, stored change %.6g J, dissipated %.6g J (plate %.6g, "
              "particles %.6g), balance error %.2e\n", r.energy.input_J(), r.energy.stored_change_J(),
              r.energy.dissipated_J(), r.energy.dissipated_plate_J, r.energy.dissipated_particles_J,
              r.energy.balance_error());
}
