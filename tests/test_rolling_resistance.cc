// Rolling and twisting resistance (Particles/Rolling, Particles/Twisting) against closed
// forms, and the energy of each step of their springs.
//
// (a) A sphere rolling without slip on the rigid floor at v0, w0 = v0/r, under a rolling
//     resistance at its limit mu_r F_n: the torque mu_r m g r and the friction at the
//     contact give m a = F, I a / r = -F r - mu_r m g r, so a = -(5/7) mu_r g, and it stops
//     after v0^2 / (2 (5/7) mu_r g).
// (b) A sphere spinning about the vertical at w0 on the floor, under a twisting resistance
//     at its limit 2/3 mu_tw a m g (a the Hertz contact radius at rest, sqrt(r delta)),
//     stops after I w0 / (2/3 mu_tw a m g).
// (c) Either part, driven through a scripted relative rotation that sticks, slides and
//     reverses: at every step the work on it is what its spring stores plus what it
//     dissipates, and the dissipation is never negative.
// (d) The parameters: both off by default; the plate's coefficient is the particles' unless
//     set.
#include "src/base/parameters.h"
#include "src/dem/contact/pair_properties.h"
#include "src/dem/contact/rolling_resistance.h"
#include "src/dem/contact/twisting_resistance.h"
#include "src/dem/particle_parameters.h"

#include "tests/dem_harness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

using namespace graindamp;
using graindamp::testing::DemHarness;

namespace
{
  const double g = 9.81;

  // The resting overlap of a sphere of the species on the floor: m g = 4/3 E* sqrt(R) delta^1.5.
  double
  resting_overlap_m(const ParticleParameters &species, const PlateDescription &plate)
  {
    const ContactPairProperties pair = boundary_pair_properties(
      species, BoundaryMaterial::isotropic(plate.youngs_modulus_Pa, plate.poissons_ratio));
    const double k_n = 4.0 / 3.0 * pair.effective_modulus_Pa * std::sqrt(pair.effective_radius_m);
    return std::pow(species.mass_kg() * g / k_n, 2.0 / 3.0);
  }

  // One sphere at rest on the floor of a harness, at its resting overlap.
  std::unique_ptr<DemHarness>
  resting_sphere(const ParticleParameters &species, const double dt_s)
  {
    const PlateDescription plate;
    const double z = 0.5 * plate.thickness_m + species.radius_m - resting_overlap_m(species, plate);
    return std::make_unique<DemHarness>(species, std::vector<Vec3>{{0.1, 0.25, z}}, dt_s);
  }
} // namespace

TEST(RollingResistance, ASphereRollingOnTheFloorStopsAfterTheClosedFormDistance)
{
  ParticleParameters species; // Table 1 lead, r = 4 mm
  const double       mu_r = 0.05, v0 = 0.1, r = species.radius_m;
  species.contact.coefficients<RollingResistance>().friction_boundary = mu_r;
  auto h = resting_sphere(species, 1e-6);
  ASSERT_TRUE(h->dem->boundary_law().resists_rotation());
  ASSERT_FALSE(h->dem->particle_law().resists_rotation()) << "only the plate's was set";
  h->p().vx[0] = v0, h->p().wy[0] = v0 / r;
  const double x0 = h->p().x[0];

  // Rolling: the deceleration half-way; then until well after the stop.
  const double stop_s = v0 / (5.0 / 7.0 * mu_r * g);
  while (h->t < 0.5 * stop_s)
    h->step();
  const double v_half = h->p().vx[0];
  while (h->t < 0.5 * stop_s + 0.01)
    h->step();
  const double deceleration = (v_half - h->p().vx[0]) / 0.01;
  while (h->t < 1.3 * stop_s)
    h->step();

  const double distance = h->p().x[0] - x0, expected = v0 * v0 / (2 * 5.0 / 7.0 * mu_r * g);
  EXPECT_NEAR(distance / expected, 1.0, 0.01);
  EXPECT_NEAR(deceleration / (5.0 / 7.0 * mu_r * g), 1.0, 0.01);
  EXPECT_LT(std::abs(h->p().vx[0]), 1e-4 * v0) << "at rest";
  std::printf("rolling stop: distance %.6g m against %.6g m (error %.2g); deceleration %.6g m/s^2 "
              "against 5/7 mu_r g = %.6g m/s^2\n",
              distance,
              expected,
              distance / expected - 1,
              deceleration,
              5.0 / 7.0 * mu_r * g);
}

TEST(TwistingResistance, ASphereSpinningOnTheFloorStopsAtTheClosedFormTime)
{
  ParticleParameters species;
  const double       mu_tw = 0.1, w0 = 1.0;
  species.contact.coefficients<TwistingResistance>().friction_boundary = mu_tw;
  const PlateDescription plate;
  const double           a = std::sqrt(species.radius_m * resting_overlap_m(species, plate));
  const double           stop_s =
    species.moment_of_inertia_kg_m2() * w0 / (2.0 / 3.0 * mu_tw * a * species.mass_kg() * g);
  auto h       = resting_sphere(species, 1e-6);
  h->p().wz[0] = w0;

  // The time the spin first crosses zero, interpolated within the step.
  double crossed_s = -1, previous = w0;
  while (h->t < 1.5 * stop_s && crossed_s < 0)
    {
      h->step();
      const double w = h->p().wz[0];
      if (w <= 0)
        crossed_s = h->t - h->dt * w / (w - previous);
      previous = w;
    }
  ASSERT_GT(crossed_s, 0) << "the sphere did not stop spinning";
  EXPECT_NEAR(crossed_s / stop_s, 1.0, 0.01);
  // Held by the twisting spring: over the next 0.05 s it rings about where it stopped, no
  // farther than the spring's stretch at the limit swings it back, 2 M_limit / k_tw (it
  // turned w0 t / 2 = 0.18 rad spinning down).
  double turned_rad = 0, farthest_rad = 0;
  while (h->t < crossed_s + 0.05)
    {
      h->step();
      turned_rad += h->p().wz[0] * h->dt;
      farthest_rad = std::max(farthest_rad, std::abs(turned_rad));
    }
  const double delta = resting_overlap_m(species, plate);
  const double k_tw =
    TwistingResistance(h->dem->boundary_law().kinds()).angular_stiffness(delta, 0);
  const double swing_rad = 2 * (2.0 / 3.0 * mu_tw * a * species.mass_kg() * g) / k_tw;
  EXPECT_LT(farthest_rad, 1.05 * swing_rad);
  std::printf("twisting stop: %.6g s against %.6g s (error %.2g); then at most %.3g rad from "
              "where it stopped (the spring's swing %.3g rad)\n",
              crossed_s,
              stop_s,
              crossed_s / stop_s - 1,
              farthest_rad,
              swing_rad);
}

// ------------------------------------------------------------------ (c) energy

namespace
{
  struct TorqueCase
  {
    bool            rolling;
    ContactPairType type;
  };

  std::string
  torque_case_name(const ::testing::TestParamInfo<TorqueCase> &info)
  {
    return std::string(info.param.rolling ? "Rolling" : "Twisting") +
           (info.param.type == ContactPairType::particle_particle ? "ParticleParticle" :
                                                                    "ParticleBoundary");
  }

  std::unique_ptr<ContactTorque>
  make_part(const TorqueCase &c, const ContactPairProperties &pair)
  {
    ResistanceCoefficients k;
    k.friction_pp = k.friction_boundary = 0.05;
    ContactModel model;
    model.coefficients<RollingResistance>()  = {k};
    model.coefficients<TwistingResistance>() = {k};
    const ContactKinds kinds                 = ContactKinds::one(model, pair);
    if (c.rolling)
      return std::make_unique<RollingResistance>(kinds);
    return std::make_unique<TwistingResistance>(kinds);
  }
} // namespace

class TorqueEnergy : public ::testing::TestWithParam<TorqueCase>
{};

TEST_P(TorqueEnergy, WorkIsStoredOrDissipatedAtEveryStep)
{
  const TorqueCase           &c = GetParam();
  const ParticleParameters    species;
  const PlateDescription      plate;
  const ContactPairProperties pair =
    c.type == ContactPairType::particle_particle ?
      particle_pair_properties(species) :
      boundary_pair_properties(species,
                               BoundaryMaterial::isotropic(plate.youngs_modulus_Pa,
                                                           plate.poissons_ratio));
  const auto part = make_part(c, pair);

  // A contact of ~1 um overlap that breathes, whose normal turns, under a relative spin
  // about all three axes large enough to slide; the normal force and dashpot as a Hertz-
  // Tsuji contact would give them.
  ContactBatch b;
  b.resists_rotation = true;
  b.resize(1);
  b.rotation.roll_x[0] = b.rotation.roll_y[0] = b.rotation.roll_z[0] = b.rotation.roll_energy[0] =
    0;
  b.rotation.twist_rad[0] = b.rotation.twist_energy[0] = 0;
  const double T = 0.01, dt = 1e-7, delta0 = 1e-6;
  const double k_n  = 4.0 / 3.0 * pair.effective_modulus_Pa * std::sqrt(pair.effective_radius_m);
  double       work = 0, stored = 0, dissipated = 0, worst = 0, throughput = 0;
  long         sliding = 0, steps = std::lround(T / dt);
  for (long n = 1; n < steps; ++n)
    {
      const double t = n * dt, window = std::pow(std::sin(M_PI * t / T), 2);
      const double turn  = 0.3 * window * std::sin(2 * M_PI * 400 * t);
      const double delta = delta0 * (1 + 0.5 * window * std::sin(2 * M_PI * 1300 * t));
      b.nx[0] = 0, b.ny[0] = std::sin(turn), b.nz[0] = std::cos(turn), b.overlap[0] = delta;
      b.root_overlap[0]    = std::sqrt(delta);
      b.f_normal[0]        = k_n * delta * std::sqrt(delta);
      b.damping[0]         = 0.9 * std::sqrt(pair.effective_mass_kg * k_n) * std::pow(delta, 0.25);
      const double spin    = 30 * window;
      b.rotation.spin_x[0] = spin * std::sin(2 * M_PI * 700 * t);
      b.rotation.spin_y[0] = 0.5 * spin * std::sin(2 * M_PI * 1100 * t + 1);
      b.rotation.spin_z[0] = spin * std::sin(2 * M_PI * 900 * t + 2);
      const double before  = b.rotation.roll_energy[0] + b.rotation.twist_energy[0];
      b.rotation.torque_x[0] = b.rotation.torque_y[0] = b.rotation.torque_z[0] = 0;
      const double now       = part->compute(b, {0, 1}, dt);
      const double step_work = -(b.rotation.torque_x[0] * b.rotation.spin_x[0] +
                                 b.rotation.torque_y[0] * b.rotation.spin_y[0] +
                                 b.rotation.torque_z[0] * b.rotation.spin_z[0]) *
                               dt;
      const double step_dissipation = step_work - (now - before);
      worst = std::min(worst, step_dissipation / (std::abs(step_work) + now + before + 1e-300));
      work += step_work, throughput += std::abs(step_work), dissipated += step_dissipation;
      stored = now;
      // At the Coulomb limit (rolling: mu F_n R*; twisting: 2/3 mu a F_n).
      const double torque = std::sqrt(b.rotation.torque_x[0] * b.rotation.torque_x[0] +
                                      b.rotation.torque_y[0] * b.rotation.torque_y[0] +
                                      b.rotation.torque_z[0] * b.rotation.torque_z[0]);
      const double limit =
        c.rolling ? 0.05 * b.f_normal[0] * pair.effective_radius_m :
                    2.0 / 3.0 * 0.05 * std::sqrt(pair.effective_radius_m * delta) * b.f_normal[0];
      sliding += torque > limit * (1 - 1e-9);
    }
  EXPECT_LT(std::abs(work - stored - dissipated) / throughput, 1e-12);
  EXPECT_GE(worst, -1e-12) << "a step of negative dissipation";
  EXPECT_GT(dissipated, 0);
  EXPECT_GT(sliding, steps / 100) << "the history slid";
  EXPECT_LT(sliding, steps) << "and stuck";
  std::printf("%s: work %.6g J, dissipated %.6g J, stored at the end %.3g J; most negative step "
              "%.2g of its energy scale; %ld of %ld steps at the limit\n",
              torque_case_name({c, 0}).c_str(),
              work,
              dissipated,
              stored,
              worst,
              sliding,
              steps);
}

INSTANTIATE_TEST_SUITE_P(Parts,
                         TorqueEnergy,
                         ::testing::Values(TorqueCase{true, ContactPairType::particle_particle},
                                           TorqueCase{true, ContactPairType::particle_boundary},
                                           TorqueCase{false, ContactPairType::particle_particle},
                                           TorqueCase{false, ContactPairType::particle_boundary}),
                         torque_case_name);

// -------------------------------------------------------------- (d) parameters

TEST(RollingParameters, OffByDefaultAndThePlateTakesTheParticlesCoefficientUnlessSet)
{
  {
    ParameterSet ps;
    ParticleParameters::declare_parameters(ps.section("Particles"));
    const ParticleParameters p = ParticleParameters::parse_parameters(ps.section("Particles"));
    EXPECT_FALSE(ContactLaw(p.contact, particle_pair_properties(p)).resists_rotation());
  }
  ParameterSet ps;
  ParticleParameters::declare_parameters(ps.section("Particles"));
  ps.apply_override("Particles/Rolling/Friction coefficient=0.02");
  ps.apply_override("Particles/Twisting/Friction coefficient=0.1");
  ps.apply_override("Particles/Twisting/Plate friction coefficient=0.3");
  const ParticleParameters p        = ParticleParameters::parse_parameters(ps.section("Particles"));
  const auto              &rolling  = p.contact.coefficients<RollingResistance>();
  const auto              &twisting = p.contact.coefficients<TwistingResistance>();
  EXPECT_EQ(rolling.friction_pp, 0.02);
  EXPECT_EQ(rolling.friction_boundary, 0.02);
  EXPECT_EQ(twisting.friction_pp, 0.1);
  EXPECT_EQ(twisting.friction_boundary, 0.3);
  EXPECT_TRUE(ContactLaw(p.contact, particle_pair_properties(p)).resists_rotation());
}
