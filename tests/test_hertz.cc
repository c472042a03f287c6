// Hertz contact against the analytical impact of Johnson's Contact Mechanics, the
// Chung & Ooi (2011) benchmark tests 1 and 2 (values in shared/REFERENCES.md):
//   test 1: two glass spheres, R = 10 mm, E = 48 GPa, nu = 0.20, rho = 2800 kg/m^3,
//           each at 10 m/s:  t_c = 40.3 us, F_max = 10.7 kN, delta_max = 274 um;
//   test 2: an aluminium sphere, R = 0.1 m, E = 70 GPa, nu = 0.30, rho = 2699 kg/m^3,
//           on a rigid flat at 0.2 m/s:  t_c = 0.732 ms, F_max = 11.4 kN, delta_max = 49.7 um.
// Elastic (no damping), frictionless, no gravity; a coarse step, t_c / 50. The
// contact time is taken between the interpolated zero crossings of the overlap.
#include "tests/dem_harness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace graindamp;
using graindamp::testing::DemHarness;

namespace
{
  struct Impact
  {
    double contact_time_s = 0, peak_force_N = 0, peak_overlap_m = 0;
  };

  // Records one impact: `overlap` and `force` read the harness after each step.
  template <typename Overlap, typename Force>
  Impact
  record_impact(DemHarness &h, Overlap overlap, Force force, const long max_steps)
  {
    Impact result;
    double previous = overlap(), start = NAN;
    for (long n = 1; n <= max_steps; ++n)
      {
        h.step();
        const double now = overlap();
        // Overlap at the step's position level n (before the step's drift it was `previous`).
        if (previous <= 0 && now > 0)
          start = (n - 1 + previous / (previous - now)) * h.dt;
        if (now > 0)
          {
            result.peak_overlap_m = std::max(result.peak_overlap_m, now);
            result.peak_force_N   = std::max(result.peak_force_N, force());
          }
        if (previous > 0 && now <= 0)
          {
            result.contact_time_s = (n - 1 + previous / (previous - now)) * h.dt - start;
            return result;
          }
        previous = now;
      }
    ADD_FAILURE() << "the impact did not end";
    return result;
  }

  ParticleParameters
  elastic_species(const double radius, const double E, const double nu, const double density)
  {
    ParticleParameters s;
    s.radius_m = radius, s.youngs_modulus_Pa = E, s.poissons_ratio = nu, s.density_kg_m3 = density;
    s.shear_modulus_Pa = E / (2 * (1 + nu));
    s.contact.coefficients<TsujiDamping>().damping_pp =
      s.contact.coefficients<TsujiDamping>().damping_boundary = 0;
    s.contact.coefficients<MindlinTangentialForce>().friction = 0;
    return s;
  }
} // namespace

TEST(Hertz, ChungOoiTest1TwoGlassSpheres)
{
  const ParticleParameters glass = elastic_species(0.010, 48e9, 0.20, 2800);
  const double             v = 10, gap = 1e-5;
  // Coarser than the automatic step: 1/50 of the contact time at the impact speed 2 v.
  const double dt = ContactLaw({}, particle_pair_properties(glass)).contact_time(2 * v) / 50;
  DemHarness h(glass, {{0.25 - 0.010 - gap, 0.25, 0.5}, {0.25 + 0.010 + gap, 0.25, 0.5}}, dt, 0.0);
  h.p().vx[0] = v, h.p().vx[1] = -v;

  const Impact impact = record_impact(
    h,
    [&] { return 0.020 - std::abs(h.p().x[1] - h.p().x[0]); },
    [&] { return std::abs(h.p().fx[0]); },
    100000);
  EXPECT_NEAR(impact.contact_time_s / 40.3e-6, 1.0, 0.01);
  EXPECT_NEAR(impact.peak_force_N / 10.7e3, 1.0, 0.01);
  EXPECT_NEAR(impact.peak_overlap_m / 274e-6, 1.0, 0.01);
  // Elastic: the spheres leave at their impact speed, to the leapfrog's O((dt/t_c)^2).
  EXPECT_NEAR(h.p().vx[0], -v, 1e-3 * v);
  std::printf("t_c %.4g us  F_max %.4g kN  delta_max %.4g um\n",
              1e6 * impact.contact_time_s,
              1e-3 * impact.peak_force_N,
              1e6 * impact.peak_overlap_m);
}

TEST(Hertz, ChungOoiTest2AluminiumSphereOnRigidFlat)
{
  const ParticleParameters aluminium = elastic_species(0.1, 70e9, 0.30, 2699);
  const BoundaryMaterial   rigid{std::numeric_limits<double>::infinity(),
                               0.3,
                               std::numeric_limits<double>::infinity()};
  const double             v = 0.2, gap = 1e-6;
  const double dt = ContactLaw({}, boundary_pair_properties(aluminium, rigid)).contact_time(v) / 50;
  PlateDescription plate;
  const double     top = 0.5 * plate.thickness_m;
  DemHarness h(aluminium, {{0.25, 0.25, top + 0.1 + gap}}, dt, 0.0, ContainerGeometry(), &rigid);
  h.p().vz[0] = -v;

  const Impact impact = record_impact(
    h, [&] { return 0.1 - (h.p().z[0] - top); }, [&] { return h.floor_force(); }, 100000);
  EXPECT_NEAR(impact.contact_time_s / 0.732e-3, 1.0, 0.01);
  EXPECT_NEAR(impact.peak_force_N / 11.4e3, 1.0, 0.01);
  EXPECT_NEAR(impact.peak_overlap_m / 49.7e-6, 1.0, 0.01);
  EXPECT_NEAR(h.p().vz[0], v, 1e-3 * v);
  std::printf("t_c %.4g ms  F_max %.4g kN  delta_max %.4g um\n",
              1e3 * impact.contact_time_s,
              1e-3 * impact.peak_force_N,
              1e6 * impact.peak_overlap_m);
}
