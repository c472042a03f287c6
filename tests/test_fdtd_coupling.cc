// Coupling of the DEM and the FDTD plate (the paper's section 2.3), beyond the contract
// every backend passes (tests/test_plate_contract.cc: linearity, reciprocity, static
// deflection, impulse, energy):
// - A particle at rest on the plate: the plate's deflection equals the static response
//   K w = f to the particle's weight, f spread with the bilinear weights, solved here
//   apart from the backend.
// - A CSV excitation acts as given (or scaled to Peak force on request).
// - The coupled paper scene closes its energy balance within 1 %.
#include "fdtd/fdtd_plate.h"

#include "src/base/parameters.h"
#include "src/coupling/coupled_simulation.h"
#include "src/coupling/scene.h"
#include "src/dem/dem.h"
#include "src/io/spectra.h"

#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace graindamp;

namespace
{
  // A scene from the paper's file with overrides.
  Scene
  paper_scene(const std::vector<std::string> &overrides)
  {
    return Scene::load(std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm",
                       overrides);
  }
} // namespace

// A CSV excitation: the half-sine written as a record (sampled at 1 us, in N) drives the
// bare plate as the built-in half-sine does, used as it is; scaled to twice its peak it
// gives twice the response (the plate is linear). Compared: the force applied at every
// step, and the centre's displacement (timeseries rows at every step: no filter).
TEST(FdtdCoupling, CsvExcitationIsUsedAsGivenOrScaled)
{
  const std::string csv = graindamp::testing::scratch_path("hammer.csv");
  {
    std::ofstream out(csv);
    out.precision(17);
    out << "time_s,force_N\n";
    for (int k = 0; k <= 200; ++k)
      out << k * 1e-6 << "," << 40 * std::sin(M_PI * k / 200.0) << "\n";
  }
  struct Records
  {
    std::vector<double> force, displacement;
  };
  auto run = [](const std::vector<std::string> &overrides) {
    std::vector<std::string> all = {"Particles/Count=0",
                                    "Simulation/End time=0.004",
                                    "Simulation/Time step=5e-7",
                                    "Output/Sample interval=0"};
    all.insert(all.end(), overrides.begin(), overrides.end());
    CoupledSimulation simulation(paper_scene(all));
    const RunResult   r = simulation.simulate();
    EXPECT_EQ(r.status, "ok");
    Records records{r.record.sample_force_N, {}};
    for (const auto &sample : r.record.samples[0])
      records.displacement.push_back(sample.displacement_m);
    return records;
  };
  const Records built_in = run({"Excitation/Peak force=40"});
  const Records as_given = run({"Excitation/Shape=" + csv, "Excitation/Peak force=1"});
  const Records doubled  = run(
    {"Excitation/Shape=" + csv, "Excitation/Peak force=80", "Excitation/Scale to peak force=true"});
  ASSERT_EQ(built_in.force.size(), as_given.force.size());
  ASSERT_EQ(built_in.displacement.size(), as_given.displacement.size());
  // Relative to the peak of a, the largest |a - factor b|.
  auto difference =
    [](const std::vector<double> &a, const std::vector<double> &b, const double factor) {
      double peak = 0, worst = 0;
      for (std::size_t n = 0; n < a.size(); ++n)
        peak  = std::max(peak, std::abs(factor * b[n])),
        worst = std::max(worst, std::abs(a[n] - factor * b[n]));
      return worst / peak;
    };
  // Linear interpolation of 200 samples per pulse: 3e-5 of the peak force.
  const double force_given   = difference(as_given.force, built_in.force, 1);
  const double force_doubled = difference(doubled.force, built_in.force, 2);
  const double w_given       = difference(as_given.displacement, built_in.displacement, 1);
  const double w_doubled     = difference(doubled.displacement, built_in.displacement, 2);
  EXPECT_LT(force_given, 1e-4);
  EXPECT_LT(force_doubled, 1e-4);
  EXPECT_LT(w_given, 1e-4);
  EXPECT_LT(w_doubled, 1e-4);
  std::printf("CSV half-sine against the built-in one, of the peak: force %.1e, displacement %.1e; "
              "scaled x2: %.1e, %.1e\n",
              force_given,
              w_given,
              force_doubled,
              w_doubled);
}

TEST(FdtdCoupling, ParticleAtRestDeflectsThePlateByItsWeight)
{
  // One lead sphere at the centre of a plate on stiff corner springs, settled with strong
  // damping; then its plate's deflection against the static solution.
  CoupledSimulation simulation(paper_scene({"Particles/Count=1",
                                            "Plate/Corner spring stiffness=1e5",
                                            "Backend/FDTD/Grid spacing=0.01",
                                            "Excitation/Shape=none",
                                            "Simulation/Settling time=0.4",
                                            "Simulation/Settling damping=200",
                                            "Simulation/End time=0.001"}));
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
  Eigen::SparseMatrix<double>                              K = grid.stiffness();
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(K);
  const Eigen::VectorXd                                    static_w = solver.solve(force);

  const std::vector<double>               now = plate.displacement();
  const Eigen::Map<const Eigen::VectorXd> w(now.data(), grid.size());
  const double                            error = (w - static_w).norm() / static_w.norm();
  EXPECT_LT(error, 1e-3);
  std::printf("static deflection under the particle: %.6g m (plate) vs %.6g m (K w = m g), "
              "field error %.2e\n",
              w[grid.index(i, j)],
              static_w[grid.index(i, j)],
              error);
}

TEST(FdtdCoupling, SlowPaperSceneClosesItsEnergyBalance)
{
  CoupledSimulation simulation(paper_scene({"Output/Particle interval=0"}));
  const RunResult   r = simulation.simulate();
  ASSERT_EQ(r.status, "ok");
  EXPECT_EQ(r.particles, 80);
  EXPECT_GT(r.contacts.particle_plate, 0);
  EXPECT_GT(r.energy.excitation_work_J, 0);
  EXPECT_LT(r.energy.balance_error(), 0.01);
  std::printf("paper scene: input %.6g J, stored change %.6g J, dissipated %.6g J (plate %.6g, "
              "particles %.6g), coupling defect %.3g J, balance error %.2e\n",
              r.energy.input_J(),
              r.energy.stored_change_J(),
              r.energy.dissipated_J(),
              r.energy.dissipated_plate_J,
              r.energy.dissipated_particles_J,
              r.energy.coupling_defect_J,
              r.energy.balance_error());
}
