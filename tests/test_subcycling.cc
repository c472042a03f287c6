// The coupler's subcycling (src/coupling/coupler.h): the plate advances once per window of
// m DEM steps, reading its surface extrapolated from the window's start, its loads the
// contacts' impulse over the window by the trapezoidal rule on the DEM's levels. Tested on a
// plate made for the tests, a rigid piston on the corner springs stepped by the trapezoidal
// rule under the step's load (tests/piston_plate.cc: any step is stable, its energy and
// momentum accounts are identities of the scheme), and on the rigid floor:
// - the impulse the particles lose is what the plate gains, to round-off, whatever m;
// - the energy balance closes once the coupling defect (the work the particles saw minus
//   the work the plate received) is counted, and the defect vanishes as m -> 1 for an
//   exact plate;
// - the automatic ratio follows the plate's limit (the band here).
#include "src/base/binary_io.h"
#include "src/base/json_writer.h"
#include "src/coupling/coupled_simulation.h"
#include "src/coupling/coupler.h"
#include "src/coupling/scene.h"
#include "src/dem/contact/pair_properties.h"
#include "src/plate/plate_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace graindamp;

namespace
{
  const std::string paper = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";

  // Ten spheres dropped at 1 m/s on the piston without gravity; m DEM steps per piston step.
  struct Drop
  {
    double particle_gain_N_s, plate_gain_N_s, balance_error, defect_J, dissipated_J;
  };

  Drop
  drop(const int substeps)
  {
    const Scene       s = Scene::load(paper,
                                {"Backend/Type=piston",
                                       "Particles/Count=10",
                                       "Simulation/Gravity=0",
                                       "Plate/Corner spring stiffness=2e4",
                                       "Container/Height=0",
                                       "Particles/Tsuji/Damping coefficient=0.3"});
    std::vector<Vec3> positions;
    for (int k = 0; k < 10; ++k)
      positions.push_back({0.1 + 0.03 * k, 0.2 + 0.01 * k, 0.009 + 1e-4 * (k + 1)});
    DemModel dem(s.particles,
                 BoundaryMaterial::isotropic(s.plate.youngs_modulus_Pa, s.plate.poissons_ratio),
                 s.container,
                 0.0,
                 positions);
    for (auto &v : dem.particles().vz)
      v = -1.0;
    auto         plate = s.make_plate();
    const double dt    = choose_time_step(s, &dem, *plate).time_step_s;
    plate->prepare({substeps * dt, {{"run", 0.0, 0, 0.0}}});
    Coupler coupler(*plate, &dem, nullptr, dt, substeps);
    double  before = 0;
    for (const double v : dem.particles().vz)
      before += dem.mass() * v;
    const double stored_before =
      dem.energies().stored_J() + 0.5 * dem.mass() * 10; // moving at 1 m/s
    const long windows = static_cast<long>(0.003 / (substeps * dt));
    for (long n = 0; n < windows; ++n)
      coupler.advance(n * substeps * dt);
    double after = 0;
    for (const double v : dem.particles().vz)
      after += dem.mass() * v;
    const PlateMomentum m = plate->momentum();
    EnergyBalance       energy;
    energy.stored_start_J         = stored_before;
    energy.stored_end_J           = dem.energies().stored_J() + plate->energies().stored_J();
    energy.dissipated_particles_J = dem.energies().dissipated_J;
    energy.coupling_defect_J      = coupler.coupling_defect_J();
    energy.kinetic_start_J        = 0.5 * dem.mass() * 10;
    return {after - before,
            m.momentum_N_s - m.support_impulse_N_s,
            energy.balance_error(),
            energy.coupling_defect_J,
            energy.dissipated_particles_J};
  }
} // namespace

TEST(Subcycling, PistonKeepsTheImpulseAndClosesTheBalanceWithTheDefect)
{
  double defect_at_one = 0;
  for (const int m : {1, 4, 16, 64})
    {
      const Drop d = drop(m);
      EXPECT_GT(d.particle_gain_N_s, 0);
      EXPECT_NEAR(d.plate_gain_N_s / -d.particle_gain_N_s, 1.0, 1e-12) << "m = " << m;
      // The drop's own integration error is 7.6e-5 at m = 1 (measured); the window adds
      // little up to m = 16 and 1.5e-4 at m = 64, where the extrapolated surface is 64 DEM
      // steps old at the window's end.
      EXPECT_LT(d.balance_error, m <= 16 ? 1e-4 : 5e-4) << "m = " << m;
      if (m == 1)
        defect_at_one = std::abs(d.defect_J);
      else
        EXPECT_GT(std::abs(d.defect_J), defect_at_one) << "the defect grows with the window";
      std::printf("m = %2d: impulse particles %.12g, piston %.12g N s; dissipated %.4e J, coupling "
                  "defect %.3e J, balance error %.2e\n",
                  m,
                  d.particle_gain_N_s,
                  d.plate_gain_N_s,
                  d.dissipated_J,
                  d.defect_J,
                  d.balance_error);
    }
}

TEST(Subcycling, RigidFloorRatioFollowsTheBandAndTheBalanceCloses)
{
  // The shaken bed, 200 particles, the floor's step set by the band (10 steps a period).
  const std::string bed = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/shaken_bed.prm";
  for (const double band : {5000.0, 100000.0})
    {
      const Scene       s = Scene::load(bed,
                                  {"Particles/Count=200",
                                         "Simulation/Settling time=0.1",
                                         "Simulation/End time=0.02",
                                         "Simulation/Frequency band=" + std::to_string(band)});
      CoupledSimulation simulation(s);
      const int         expected =
        std::max(1, static_cast<int>(std::floor(1 / (10 * band) / 1e-6 * (1 + 1e-12))));
      EXPECT_EQ(simulation.time_step().substeps, expected);
      const RunResult r = simulation.simulate();
      ASSERT_EQ(r.status, "ok");
      EXPECT_GT(r.energy.supplied_J, 0);
      EXPECT_LT(r.energy.balance_error(), 1e-3) << "band " << band;
      std::printf("band %.0f Hz: %d DEM steps per floor step; supplied %.4e J, dissipated %.4e J, "
                  "coupling defect %.3e J, balance error %.2e\n",
                  band,
                  simulation.time_step().substeps,
                  r.energy.supplied_J,
                  r.energy.dissipated_J(),
                  r.energy.coupling_defect_J,
                  r.energy.balance_error());
    }
}

TEST(Subcycling, BarePlateOnAnUnconditionallyStablePlateGetsAFiniteStep)
{
  // No particles, a plate with no stability limit: the band sets the step, and says so.
  const Scene       s = Scene::load(paper,
                              {"Backend/Type=piston",
                                     "Particles/Count=0",
                                     "Plate/Corner spring stiffness=1e4",
                                     "Simulation/Frequency band=1000"});
  CoupledSimulation simulation(s);
  EXPECT_NEAR(simulation.time_step().plate_step_s, 1e-4, 1e-15);
  EXPECT_EQ(simulation.time_step().plate_limited_by, "band");
  const RunResult r = simulation.simulate();
  EXPECT_EQ(r.status, "ok");
}
