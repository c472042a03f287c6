// Energy: undamped, frictionless spheres bouncing in a closed box (walls, lid and floor)
// under gravity conserve kinetic + potential + contact energy to 1e-4 over 1 s; with
// friction and damping, what the contacts report as dissipated closes the balance.
#include "tests/dem_harness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace graindamp;
using graindamp::testing::DemHarness;

namespace
{
  ContainerGeometry
  box(const PlateDescription &plate, const double size, const double height)
  {
    ContainerGeometry c;
    c.present = true;
    c.x_min_m = 0.5 * (plate.length_x_m - size), c.x_max_m = 0.5 * (plate.length_x_m + size);
    c.y_min_m = 0.5 * (plate.length_y_m - size), c.y_max_m = 0.5 * (plate.length_y_m + size);
    c.height_m = height;
    return c;
  }

  // 64 spheres on a jittered 4 x 4 x 4 lattice with random velocities of ~1 m/s.
  std::unique_ptr<DemHarness>
  bouncing_box(const ParticleParameters &species, const double dt)
  {
    PlateDescription                       plate;
    const double                           size = 0.06;
    std::vector<Vec3>                      positions;
    std::mt19937                           random(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < 64; ++k)
      positions.push_back({0.25 - 0.0225 + 0.015 * (k % 4) + 0.001 * u(random),
                           0.25 - 0.0225 + 0.015 * ((k / 4) % 4) + 0.001 * u(random),
                           0.005 + 0.008 + 0.015 * (k / 16)});
    auto h = std::make_unique<DemHarness>(species, positions, dt, 9.81, box(plate, size, 0.07));
    for (std::size_t i = 0; i < h->p().size(); ++i)
      h->p().vx[i] = u(random), h->p().vy[i] = u(random), h->p().vz[i] = u(random);
    return h;
  }

  double
  total(const DemEnergies &e)
  {
    return e.stored_J() + e.dissipated_J;
  }
} // namespace

TEST(Energy, UndampedFrictionlessBoxConservesEnergy)
{
  ParticleParameters species;
  species.contact.coefficients<TsujiDamping>().damping_pp =
    species.contact.coefficients<TsujiDamping>().damping_boundary = 0;
  species.contact.coefficients<MindlinTangentialForce>().friction = 0;
  auto        holder                                              = bouncing_box(species, 1e-6);
  DemHarness &h                                                   = *holder;
  h.step();
  const double e0       = h.dem->energies().stored_J();
  double       worst    = 0;
  long         contacts = 0;
  for (int n = 1; n < 1000000; ++n)
    {
      h.step();
      if (n % 1000 == 0)
        worst = std::max(worst, std::abs(h.dem->energies().stored_J() - e0) / e0);
    }
  contacts =
    static_cast<long>(h.dem->statistics().particle_particle + h.dem->statistics().particle_wall);
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(contacts, 10000) << "the spheres collided with each other and the walls";
  std::printf("largest relative energy drift over 1 s: %.3g\n", worst);
}

TEST(Energy, DissipationClosesTheBalanceWithFrictionAndDamping)
{
  ParticleParameters species; // Table 1: alpha 0.912 / 0.799, mu 0.3
  auto               holder = bouncing_box(species, 1e-6);
  DemHarness        &h      = *holder;
  h.step();
  const double e0 = total(h.dem->energies());
  for (int n = 1; n < 300000; ++n)
    h.step();
  const DemEnergies e    = h.dem->energies();
  const double      lost = e0 - e.stored_J();
  EXPECT_GT(lost, 0.5 * e0) << "most of the energy was dissipated";
  EXPECT_NEAR(e.dissipated_J / lost, 1.0, 1e-3);
  std::printf("stored lost %.6g J, dissipated %.6g J\n", lost, e.dissipated_J);
}

TEST(Energy, AParticleThatFallsOffThePlateTakesItsEnergyAway)
{
  // Particle 0 starts at rest beside the plate and falls; particle 1 rests on the floor with
  // its contact's history. When particle 0 has fallen below z = -1 m it leaves the scene
  // with its energy, m g z0, to within what the leapfrog's half-step velocity v^{n-1/2}
  // makes of it there: m g v dt; particle 1 keeps its contact.
  ParticleParameters species;
  PlateDescription   plate;
  const double       top = 0.5 * plate.thickness_m, r = species.radius_m, g = 9.81, dt = 1e-5;
  const double       z0 = top + 0.01;
  DemHarness         h(species, {{-0.05, 0.25, z0}, {0.25, 0.25, top + r - 1e-6}}, dt, g);
  h.step();
  const double stored0   = h.dem->energies().stored_J();
  const double m         = species.mass_kg();
  const double half_step = m * g * std::sqrt(2 * g * (z0 + 1)) * dt;
  for (int n = 1; n < 60000 && h.dem->lost_particles() == 0; ++n)
    h.step();
  ASSERT_EQ(h.dem->lost_particles(), 1);
  ASSERT_EQ(h.p().size(), 1u);
  EXPECT_EQ(h.p().id[0], 1) << "the particle on the floor stayed";
  for (int n = 0; n < 1000; ++n)
    h.step();
  const DemEnergies e = h.dem->energies();
  EXPECT_NEAR(e.lost_J, m * g * z0, half_step);
  EXPECT_NEAR(h.p().z[0], top + r, 1e-5) << "it rests on the floor";
  EXPECT_GT(h.dem->statistics().particle_plate, 0);
  EXPECT_NEAR(e.stored_J() + e.dissipated_J + e.lost_J, stored0, half_step);
}
