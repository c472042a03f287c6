// Restitution: the code derives Tsuji's alpha from a requested restitution e by
// integrating the dimensionless impact itself (src/restitution.h). A binary impact in
// the DEM must then reproduce e within 1 % at impact speeds from 0.1 to 5 m/s, for
// particle-particle and particle-plate contacts, at the automatic time step of a scene
// whose largest impact speed is 5 m/s.
#include "src/coupling/time_step.h"
#include "src/dem/contact/restitution.h"

#include "tests/dem_harness.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace graindamp;
using graindamp::testing::DemHarness;

namespace
{
  ParticleParameters
  lead_with_restitution(const double e)
  {
    ParticleParameters s; // Table 1 lead
    s.contact.coefficients<TsujiDamping>().restitution_pp =
      s.contact.coefficients<TsujiDamping>().restitution_boundary = e;
    s.contact.coefficients<MindlinTangentialForce>().friction     = 0;
    return s;
  }

  // Automatic step for the scene: the shortest contact time at 5 m/s over
  // steps_per_contact_time (src/time_step.h).
  double
  scene_step(const ParticleParameters &s, const PlateDescription &plate)
  {
    const BoundaryMaterial b =
      BoundaryMaterial::isotropic(plate.youngs_modulus_Pa, plate.poissons_ratio);
    return std::min(ContactLaw({}, particle_pair_properties(s)).contact_time(5.0),
                    ContactLaw({}, boundary_pair_properties(s, b)).contact_time(5.0)) /
           steps_per_contact_time;
  }

  double
  particle_particle_restitution(const double e, const double v)
  {
    const ParticleParameters s = lead_with_restitution(e);
    const double             r = s.radius_m, gap = 1e-6;
    DemHarness               h(s,
                 {{0.25 - r - gap, 0.25, 0.5}, {0.25 + r + gap, 0.25, 0.5}},
                 scene_step(s, PlateDescription()),
                 0.0);
    h.p().vx[0] = 0.5 * v, h.p().vx[1] = -0.5 * v;
    for (long n = 0; n < 1000000; ++n)
      {
        h.step();
        const bool apart = h.p().x[1] - h.p().x[0] > 2 * r;
        if (apart && h.p().vx[1] - h.p().vx[0] > 0)
          break;
      }
    return (h.p().vx[1] - h.p().vx[0]) / v;
  }

  double
  particle_plate_restitution(const double e, const double v)
  {
    const ParticleParameters s = lead_with_restitution(e);
    PlateDescription         plate;
    const double             top = 0.5 * plate.thickness_m, r = s.radius_m;
    DemHarness               h(s, {{0.25, 0.25, top + r + 1e-6}}, scene_step(s, plate), 0.0);
    h.p().vz[0] = -v;
    for (long n = 0; n < 1000000; ++n)
      {
        h.step();
        if (h.p().z[0] - top > r && h.p().vz[0] > 0)
          break;
      }
    return h.p().vz[0] / v;
  }
} // namespace

TEST(Restitution, InversionOfTheDimensionlessImpact)
{
  for (const double e : {0.1, 0.3577, 0.5, 0.9, 0.99})
    EXPECT_NEAR(hertz_tsuji_restitution(hertz_tsuji_alpha_for_restitution(e)), e, 1e-9);
  EXPECT_NEAR(hertz_tsuji_restitution(0), 1.0, 1e-12);
  // Monotone: more damping, less restitution.
  EXPECT_GT(hertz_tsuji_restitution(0.5), hertz_tsuji_restitution(0.6));
}

class RequestedRestitution : public ::testing::TestWithParam<double>
{};

TEST_P(RequestedRestitution, ReproducedByBinaryImpacts)
{
  const double e = GetParam();
  for (const double v : {0.1, 0.3, 1.0, 2.0, 5.0})
    {
      const double pp = particle_particle_restitution(e, v);
      const double pw = particle_plate_restitution(e, v);
      EXPECT_NEAR(pp / e, 1.0, 0.01) << "particle-particle at " << v << " m/s: e = " << pp;
      EXPECT_NEAR(pw / e, 1.0, 0.01) << "particle-plate at " << v << " m/s: e = " << pw;
      std::printf(
        "e = %.2f  v = %4.1f m/s:  particle-particle %.5f  particle-plate %.5f\n", e, v, pp, pw);
    }
}

INSTANTIATE_TEST_SUITE_P(Restitution, RequestedRestitution, ::testing::Values(0.1, 0.5, 0.9));
