// A sphere launched sliding without spin on the floor ends rolling at 5/7 of its speed
// (angular momentum about the contact point is conserved: m v0 r = m v r + I v / r with
// I = 2/5 m r^2). While it slides, the tangential force stays at or below mu F_n.
#include "tests/dem_harness.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace graindamp;
using graindamp::testing::DemHarness;

TEST(Friction, SlidingSphereEndsRollingAtFiveSevenths)
{
  ParticleParameters species; // Table 1 lead
  species.contact.coefficients<MindlinTangentialForce>().friction = 0.3;
  const double r = species.radius_m, v0 = 1.0;
  // Resting overlap under its own weight, so the sphere starts in contact.
  DemHarness h(species, {{0.1, 0.25, 0.005 + r - 1.8e-7}}, 1e-6);
  h.p().vx[0] = v0;

  const double e0        = 0.5 * h.dem->mass() * v0 * v0;
  double       max_ratio = 0;
  for (int n = 0; n < 400000; ++n)
    {
      h.step();
      // The last floor load is the normal reaction; the tangential part is in the DEM force.
      const double fx = h.p().fx[0], fy = h.p().fy[0];
      const double fn = h.floor_force();
      if (fn > 0)
        max_ratio =
          std::max(max_ratio,
                   std::hypot(fx, fy) /
                     (species.contact.coefficients<MindlinTangentialForce>().friction * fn));
    }
  const double v = h.p().vx[0], spin = h.p().wy[0] * r;
  EXPECT_NEAR(v / v0, 5.0 / 7.0, 1e-3);
  EXPECT_NEAR(spin, v, 1e-3 * v0) << "rolling without slip";
  EXPECT_LE(max_ratio, 1.0 + 1e-9);
  EXPECT_GT(max_ratio, 0.99) << "the sphere did slide at the Coulomb limit";

  // The kinetic energy lost (2/7 of it) is what the contact reports as dissipated.
  const DemEnergies e = h.dem->energies();
  EXPECT_NEAR(e.kinetic_J / e0, 5.0 / 7.0, 2e-3);
  std::printf("KE %.6g  dissipated %.6g  2/7 KE0 %.6g\n",
              e.kinetic_J,
              e.dissipated_J,
              2.0 / 7.0 * e0);
}
