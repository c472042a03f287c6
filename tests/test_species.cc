// Beds of several species and of sizes that vary (Particles/Species N, Particles/Size,
// Particles/Pair a-b), against closed forms and invariants:
//
// (a) The size distributions: uniform and lognormal samples have their distribution's
//     moments; a table gives its counts exactly (number or mass fractions); the seed
//     reproduces a bed and each species draws its own stream.
// (b) The pair of two species: E*, G*, R*, m* of unlike bodies; an unlike pair's Tsuji alpha
//     is the harmonic mean of the two species', its friction coefficient the geometric
//     mean, and a Pair a-b subsection replaces what it sets.
// (c) A head-on impact of a steel sphere of 1 mm on a lead sphere of 2 mm in free space: the
//     momentum is kept, the restitution is the pair's (Tsuji with the mixed alpha), and the
//     elastic contact lasts Hertz's t_c of the pair's R*, m*, E*.
// (d) Invariants of the per-contact path: a bed split into two species of one material, and
//     a bed of a one-radius table, move as the bed of one species (to round-off).
// (e) Arrangements: a polydisperse random packing holds every species' count without
//     overlap; a distribution that cannot fit the container is refused, naming it; a
//     particles.csv snapshot of a mixed bed is an arrangement (its species and radii).
#include "src/base/errors.h"
#include "src/base/parameters.h"
#include "src/dem/contact/mindlin_tangential_force.h"
#include "src/dem/contact/pair_properties.h"
#include "src/dem/contact/restitution.h"
#include "src/dem/contact/tsuji_damping.h"
#include "src/dem/particle_arrangement.h"
#include "src/dem/particle_parameters.h"
#include "src/io/record_rows.h"

#include "tests/dem_harness.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>

using namespace graindamp;
using graindamp::testing::DemHarness;

namespace
{
  // The Particles section of a scene with these settings (paths below Particles).
  ParticleParameters
  particles_with(const std::vector<std::pair<std::string, std::string>> &settings)
  {
    ParameterSet set;
    ParticleParameters::declare_parameters(set.section("Particles"));
    for (const auto &[path, value] : settings)
      set.set("Particles/" + path, value);
    return ParticleParameters::parse_parameters(set.section("Particles"));
  }

  // Steel as species 2 (1 mm) beside the default lead.
  const std::vector<std::pair<std::string, std::string>> steel = {
    {"Species 2/Count", "1"},
    {"Species 2/Radius", "0.001"},
    {"Species 2/Density", "7850"},
    {"Species 2/Young's modulus", "200e9"},
    {"Species 2/Shear modulus", "79e9"},
    {"Species 2/Poisson's ratio", "0.29"}};

  std::vector<std::pair<std::string, std::string>>
  plus(std::vector<std::pair<std::string, std::string>>        a,
       const std::vector<std::pair<std::string, std::string>> &b)
  {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  }

  double
  mean(const std::vector<double> &v)
  {
    return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  }

  // A box of the given size (m) at the plate's centre.
  ContainerGeometry
  box(const PlateDescription &plate, const double side_m, const double height_m)
  {
    ContainerGeometry c;
    c.present = true;
    c.x_min_m = 0.5 * (plate.length_x_m - side_m), c.x_max_m = c.x_min_m + side_m;
    c.y_min_m = 0.5 * (plate.length_y_m - side_m), c.y_max_m = c.y_min_m + side_m;
    c.height_m = height_m;
    return c;
  }

  double
  kinetic_energy_J(const ParticleArrays &p)
  {
    double e = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      e += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]) +
           0.5 * p.inertia[i] * (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
    return e;
  }
} // namespace

// ------------------------------------------------------------------------ (a) sizes

TEST(SizeDistribution, UniformAndLognormalSamplesHaveTheirMoments)
{
  const ParticleParameters  p = particles_with({{"Size/Distribution", "uniform"},
                                                {"Size/Minimum radius", "0.0015"},
                                                {"Size/Maximum radius", "0.0025"}});
  const std::vector<double> r = p.size.sample(20000, 1, 0);
  EXPECT_GE(*std::min_element(r.begin(), r.end()), 0.0015);
  EXPECT_LE(*std::max_element(r.begin(), r.end()), 0.0025);
  // Mean 2 mm, standard error 0.29 mm / sqrt(20000) = 2e-6 m.
  EXPECT_NEAR(mean(r), 0.002, 1e-5);

  const ParticleParameters q = particles_with(
    {{"Size/Distribution", "lognormal"}, {"Size/Median radius", "0.002"}, {"Size/Spread", "0.2"}});
  std::vector<double> ln;
  for (const double x : q.size.sample(20000, 1, 0))
    ln.push_back(std::log(x));
  const double m   = mean(ln);
  double       var = 0;
  for (const double x : ln)
    var += (x - m) * (x - m);
  const double sd = std::sqrt(var / static_cast<double>(ln.size()));
  EXPECT_NEAR(std::exp(m), 0.002, 0.002 * 0.005);
  // The cut at +-3 sigma takes 0.27 % of the tails: sigma of the cut normal 0.9866 sigma.
  EXPECT_NEAR(sd / 0.2, 0.9866, 0.015);
}

TEST(SizeDistribution, ATableGivesItsCountsByNumberOrByMass)
{
  const ParticleParameters by_number =
    particles_with({{"Size/Distribution", "table"}, {"Size/Table", "0.001:0.25, 0.002:0.75"}});
  std::vector<double> r = by_number.size.sample(100, 3, 0);
  EXPECT_EQ(std::count(r.begin(), r.end(), 0.001), 25);
  EXPECT_EQ(std::count(r.begin(), r.end(), 0.002), 75);

  // Equal mass in each: 8 small spheres for every large one (of twice the radius).
  const ParticleParameters by_mass = particles_with({{"Size/Distribution", "table"},
                                                     {"Size/Table", "0.001:0.5, 0.002:0.5"},
                                                     {"Size/Fractions", "mass"}});
  r                                = by_mass.size.sample(90, 3, 0);
  EXPECT_EQ(std::count(r.begin(), r.end(), 0.001), 80);
  EXPECT_EQ(std::count(r.begin(), r.end(), 0.002), 10);
}

TEST(SizeDistribution, TheSeedReproducesABedAndEachSpeciesHasItsOwnStream)
{
  const ParticleParameters p = particles_with({{"Size/Distribution", "uniform"},
                                               {"Size/Minimum radius", "0.001"},
                                               {"Size/Maximum radius", "0.002"}});
  EXPECT_EQ(p.size.sample(50, 7, 0), p.size.sample(50, 7, 0));
  EXPECT_NE(p.size.sample(50, 7, 0), p.size.sample(50, 8, 0));
  EXPECT_NE(p.size.sample(50, 7, 0), p.size.sample(50, 7, 1));
}

TEST(SizeDistribution, ADistributionWithoutItsParametersIsRefusedNamingThem)
{
  auto refused = [](const std::vector<std::pair<std::string, std::string>> &settings) {
    try
      {
        particles_with(settings);
      }
    catch (const InputError &e)
      {
        return std::string(e.what());
      }
    return std::string();
  };
  EXPECT_NE(refused({{"Size/Distribution", "uniform"}}).find("Particles/Size/Minimum radius"),
            std::string::npos);
  EXPECT_NE(refused({{"Size/Distribution", "uniform"},
                     {"Size/Minimum radius", "0.002"},
                     {"Size/Maximum radius", "0.001"}})
              .find("Particles/Size/Maximum radius"),
            std::string::npos);
  EXPECT_NE(refused({{"Size/Distribution", "lognormal"}}).find("Particles/Size/Median radius"),
            std::string::npos);
  EXPECT_NE(
    refused({{"Size/Distribution", "table"}, {"Size/Table", "0.002"}}).find("Particles/Size/Table"),
    std::string::npos);
  EXPECT_NE(refused({{"Species 3/Count", "5"}}).find("Particles/Species 3/Count"),
            std::string::npos)
    << "species are numbered without gaps";
}

// ------------------------------------------------------------------------ (b) pairs

TEST(SpeciesPairs, UnlikeBodiesHaveTheEffectiveConstantsOfBoth)
{
  const ParticleParameters    p    = particles_with(steel);
  const SpeciesParameters    &lead = p, &iron = p.more_species.at(0);
  const double                ra = 0.002, rb = 0.001;
  const ContactPairProperties pair = particle_pair_properties(lead, ra, iron, rb);
  const double                E    = 1 / ((1 - 0.44 * 0.44) / 17.2e9 + (1 - 0.29 * 0.29) / 200e9);
  const double                G    = 1 / ((2 - 0.44) / 5.6e9 + (2 - 0.29) / 79e9);
  const double                ma = lead.mass_kg(ra), mb = iron.mass_kg(rb);
  EXPECT_NEAR(pair.effective_modulus_Pa / E, 1, 1e-14);
  EXPECT_NEAR(pair.effective_shear_modulus_Pa / G, 1, 1e-14);
  EXPECT_NEAR(pair.effective_radius_m, ra * rb / (ra + rb), 1e-18);
  EXPECT_NEAR(pair.effective_mass_kg / (ma * mb / (ma + mb)), 1, 1e-14);
  // Two alike: the one-species form.
  const ContactPairProperties same = particle_pair_properties(lead, 0.004, lead, 0.004),
                              one  = particle_pair_properties(lead);
  EXPECT_NEAR(same.effective_modulus_Pa / one.effective_modulus_Pa, 1, 1e-15);
  EXPECT_NEAR(same.effective_radius_m / one.effective_radius_m, 1, 1e-15);
  EXPECT_NEAR(same.effective_mass_kg / one.effective_mass_kg, 1, 1e-15);
}

TEST(SpeciesPairs, AnUnlikePairMixesItsCoefficientsUnlessItsSubsectionSetsThem)
{
  const ParticleParameters p =
    particles_with(plus(steel,
                        {{"Tsuji/Damping coefficient", "0.4"},
                         {"Species 2/Tsuji/Damping coefficient", "0.1"},
                         {"Mindlin/Friction coefficient", "0.4"},
                         {"Species 2/Mindlin/Friction coefficient", "0.1"}}));
  const ContactModel &pair = p.pair_model(0, 1);
  EXPECT_DOUBLE_EQ(pair.coefficients<TsujiDamping>().damping_pp, 2 * 0.4 * 0.1 / 0.5);
  EXPECT_DOUBLE_EQ(pair.coefficients<MindlinTangentialForce>().friction, std::sqrt(0.4 * 0.1));
  EXPECT_EQ(&p.pair_model(1, 0), &pair);

  const ParticleParameters q =
    particles_with(plus(steel,
                        {{"Pair 1-2/Tsuji/Restitution", "0.6"},
                         {"Pair 1-2/Mindlin/Friction coefficient", "0.25"}}));
  EXPECT_DOUBLE_EQ(q.pair_model(0, 1).coefficients<TsujiDamping>().restitution_pp, 0.6);
  EXPECT_DOUBLE_EQ(q.pair_model(0, 1).coefficients<MindlinTangentialForce>().friction, 0.25);
  // The kinds of the bed: species a against b is kind 2 a + b, each with its pair's law.
  const ContactLaw law(particle_contact_kinds(q));
  ASSERT_EQ(law.kinds().size(), 4u);
  EXPECT_NEAR(law.restitution(1), 0.6, 1e-6);
  EXPECT_NEAR(law.restitution(2), 0.6, 1e-6);
  EXPECT_NEAR(law.damping_coefficient(0), q.contact.coefficients<TsujiDamping>().damping_pp, 1e-15);
  // The shortest contact of the bed is the law's.
  double shortest = INFINITY;
  for (std::size_t k = 0; k < 4; ++k)
    shortest =
      std::min(shortest, ContactLaw(law.kinds().models[k], law.kinds().pairs[k]).contact_time(1.0));
  EXPECT_DOUBLE_EQ(law.contact_time(1.0), shortest);
}

// ----------------------------------------------------------------- (c) an impact

TEST(SpeciesImpact, SteelOnLeadKeepsMomentumWithThePairsRestitutionAndContactTime)
{
  for (const bool damped : {false, true})
    {
      const ParticleParameters p =
        particles_with(plus(steel,
                            {{"Count", "1"},
                             {"Radius", "0.002"},
                             {"Tsuji/Damping coefficient", damped ? "0.5" : "0"},
                             {"Species 2/Tsuji/Damping coefficient", damped ? "0.2" : "0"},
                             {"Mindlin/Friction coefficient", "0"},
                             {"Species 2/Mindlin/Friction coefficient", "0"}}));
      // Lead at rest, steel closing at 1 m/s along -x, in free space (no gravity, high
      // above the floor).
      const double ra = 0.002, rb = 0.001, v = 1.0, dt = 2e-9;
      DemHarness   h(p,
                   {{0.1, 0.25, 0.05}, {0.1 + ra + rb + 1e-6, 0.25, 0.05}},
                   dt,
                   0.0,
                   {},
                   nullptr,
                   {ra, rb},
                   {0, 1});
      h.p().vx[1]            = -v;
      const double momentum0 = h.p().mass[0] * h.p().vx[0] + h.p().mass[1] * h.p().vx[1];
      long         touching  = 0;
      while (h.t < 1e-4)
        {
          h.step();
          touching += h.dem->statistics().particle_particle > 0 ? 1 : 0;
          h.dem->reset_statistics();
        }
      const double momentum = h.p().mass[0] * h.p().vx[0] + h.p().mass[1] * h.p().vx[1];
      EXPECT_NEAR(momentum / (h.p().mass[1] * v), momentum0 / (h.p().mass[1] * v), 1e-12);
      const double e          = (h.p().vx[1] - h.p().vx[0]) / v;
      const double alpha      = 2 * 0.5 * 0.2 / 0.7;
      const double expected_e = damped ? hertz_tsuji_restitution(alpha) : 1.0;
      EXPECT_NEAR(e / expected_e, 1.0, 2e-3) << "damped " << damped;
      if (!damped)
        {
          const ContactPairProperties pair = particle_pair_properties(p, ra, p.more_species[0], rb);
          const double                m = pair.effective_mass_kg, R = pair.effective_radius_m,
                       E   = pair.effective_modulus_Pa;
          const double t_c = 2.868 * std::pow(m * m / (R * E * E * v), 0.2);
          EXPECT_NEAR(touching * dt / t_c, 1.0, 0.01);
          std::printf("steel on lead: e = %.6f, contact %.6g s against Hertz's %.6g s (%.2g)\n",
                      e,
                      touching * dt,
                      t_c,
                      touching * dt / t_c - 1);
        }
      else
        std::printf("steel on lead, damped: e = %.6f against %.6f\n", e, expected_e);
    }
}

// ----------------------------------------------------------- (d) invariants

namespace
{
  // A random bed of `settings` falling for `steps` steps: its particles.
  ParticleArrays
  falling_bed(const std::vector<std::pair<std::string, std::string>> &settings, const long steps)
  {
    const ParticleParameters p = particles_with(
      plus({{"Count", "150"}, {"Radius", "0.002"}, {"Arrangement", "random"}, {"Seed", "4"}},
           settings));
    const PlateDescription  plate;
    const ContainerGeometry container = box(plate, 0.03, 0.03);
    const ParticleStart     start     = start_particles(p, plate, container, ".");
    DemHarness h(p, start.positions, 2e-7, 9.81, container, nullptr, start.radii, start.species);
    for (long n = 0; n < steps; ++n)
      h.step();
    return h.p();
  }
} // namespace

TEST(SpeciesInvariants, ABedSplitIntoTwoSpeciesOfOneMaterialMovesAsTheBedOfOne)
{
  const ParticleArrays one = falling_bed({}, 3000);
  // The same lead as species 2; its Count taken from species 1's, the order shuffled.
  const ParticleArrays two =
    falling_bed({{"Count", "75"}, {"Species 2/Count", "75"}, {"Species 2/Radius", "0.002"}}, 3000);
  ASSERT_EQ(one.size(), two.size());
  EXPECT_NE(std::count(two.species.begin(), two.species.end(), 1), 0);
  EXPECT_NEAR(kinetic_energy_J(two) / kinetic_energy_J(one), 1.0, 1e-9);
  double worst = 0;
  for (std::size_t i = 0; i < one.size(); ++i)
    worst = std::max(worst, std::abs(one.z[i] - two.z[i]));
  EXPECT_LT(worst, 1e-12) << "positions (m)";
}

TEST(SpeciesInvariants, ABedOfAOneRadiusTableMovesAsTheBedOfOneSize)
{
  const ParticleArrays one = falling_bed({}, 3000);
  const ParticleArrays table =
    falling_bed({{"Size/Distribution", "table"}, {"Size/Table", "0.002:1"}}, 3000);
  EXPECT_NEAR(kinetic_energy_J(table) / kinetic_energy_J(one), 1.0, 1e-9);
}

// ---------------------------------------------------------- (e) arrangements

TEST(SpeciesArrangement, APolydisperseRandomBedHoldsEverySpeciesWithoutOverlap)
{
  const ParticleParameters p = particles_with(plus(steel,
                                                   {{"Count", "200"},
                                                    {"Arrangement", "random"},
                                                    {"Size/Distribution", "uniform"},
                                                    {"Size/Minimum radius", "0.0015"},
                                                    {"Size/Maximum radius", "0.0025"},
                                                    {"Species 2/Count", "100"}}));
  const PlateDescription   plate;
  const ContainerGeometry  container = box(plate, 0.05, 0.1);
  const ParticleStart      start     = start_particles(p, plate, container, ".");
  ASSERT_EQ(start.positions.size(), 300u);
  EXPECT_EQ(std::count(start.species.begin(), start.species.end(), 1), 100);
  for (std::size_t k = 0; k < start.radii.size(); ++k)
    if (start.species[k] == 0)
      EXPECT_TRUE(start.radii[k] >= 0.0015 && start.radii[k] <= 0.0025);
    else
      EXPECT_EQ(start.radii[k], 0.001);
  // No overlap (start_particles checks; again here with each pair's own radii).
  for (std::size_t a = 0; a < start.positions.size(); ++a)
    for (std::size_t b = a + 1; b < start.positions.size(); ++b)
      {
        const Vec3  &u = start.positions[a], &w = start.positions[b];
        const double d = std::sqrt((u.x - w.x) * (u.x - w.x) + (u.y - w.y) * (u.y - w.y) +
                                   (u.z - w.z) * (u.z - w.z));
        ASSERT_GE(d, start.radii[a] + start.radii[b] - 1e-12);
      }
}

TEST(SpeciesArrangement, ADistributionThatCannotFitTheContainerIsRefusedNamingIt)
{
  const ParticleParameters p = particles_with({{"Count", "10"},
                                               {"Size/Distribution", "uniform"},
                                               {"Size/Minimum radius", "0.01"},
                                               {"Size/Maximum radius", "0.03"}});
  const PlateDescription   plate;
  const ContainerGeometry  container = box(plate, 0.05, 0.1);
  try
    {
      start_particles(p, plate, container, ".");
      FAIL() << "accepted";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("Particles/Size/Distribution"), std::string::npos)
        << e.what();
    }
}

TEST(SpeciesArrangement, ASnapshotOfAMixedBedIsAnArrangementWithItsSpeciesAndRadii)
{
  const auto               settings = plus(steel,
                             {{"Count", "40"},
                                            {"Arrangement", "random"},
                                            {"Size/Distribution", "uniform"},
                                            {"Size/Minimum radius", "0.0015"},
                                            {"Size/Maximum radius", "0.0025"},
                                            {"Species 2/Count", "20"}});
  const ParticleParameters p        = particles_with(settings);
  const PlateDescription   plate;
  const ContainerGeometry  container = box(plate, 0.05, 0.1);
  const ParticleStart      start     = start_particles(p, plate, container, ".");
  DemHarness h(p, start.positions, 1e-7, 9.81, container, nullptr, start.radii, start.species);
  const std::string file =
    (std::filesystem::temp_directory_path() / "graindamp_species_snapshot.csv").string();
  {
    std::ofstream out(file);
    out << particle_rows_header;
    write_particle_rows(out, 0.0, h.p());
  }
  const ParticleParameters again = particles_with(plus(settings, {{"Arrangement", file}}));
  const ParticleStart      read  = start_particles(again, plate, container, ".");
  EXPECT_EQ(read.species, start.species);
  ASSERT_EQ(read.radii.size(), start.radii.size());
  for (std::size_t k = 0; k < read.radii.size(); ++k)
    EXPECT_NEAR(read.radii[k] / start.radii[k], 1.0, 1e-9); // particles.csv: 10 digits

  // Without the species column, a scene of two species refuses the file.
  {
    std::ofstream out(file);
    out << "x_m,y_m,z_m,radius_m\n0.25,0.25,0.01,0.002\n";
  }
  EXPECT_THROW(start_particles(again, plate, container, "."), InputError);
  std::filesystem::remove(file);
}
