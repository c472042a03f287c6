// A settled pack stays where it settled.
//
// The bed of validation/scenes/shaken_bed.prm -- 1000 lead spheres (Table 1, r = 4 mm) on
// a 10 x 10 x 10 lattice at 10 mm in a 100 x 100 x 100 mm box on the rigid floor -- settles
// under gravity with the scenes' default settling damping (20 1/s): at least 0.5 s, then
// until its kinetic energy is below 1e-21 J (a single sphere at 0.8 nm/s) at two checks
// 0.05 s apart. Then it is left alone for 1 s: no settling damping, the floor at rest,
// only the contact laws acting. No particle may move more than 1e-9 m over that second.
//
// What this guards: a tangential spring whose stored energy changes with the normal
// overlap without work (the Mindlin stiffness 8 G* sqrt(R* delta) applied to an unchanged
// displacement) is not passive; the small vibrations of a pack then pump energy into it and
// the pack never comes to rest (mindlin_tangential_force.h). A slow test: about 45 s.
#include "src/base/parameters.h"
#include "src/coupling/coupler.h"
#include "src/dem/contact/rolling_resistance.h"
#include "src/dem/container.h"
#include "src/dem/dem.h"
#include "src/dem/particle_arrangement.h"
#include "src/plate/rigid_floor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace graindamp;

namespace
{
  // The bed of shaken_bed.prm on its 0.5 x 0.5 m plate.
  struct Bed
  {
    ParticleParameters species;
    PlateDescription   plate;
    ContainerGeometry  box;

    Bed()
    {
      species.count             = 1000;
      species.arrangement       = "lattice";
      species.lattice_spacing_m = 0.01;
      species.lattice_jitter    = 0.5;
      const double half = 0.05, cx = 0.5 * plate.length_x_m, cy = 0.5 * plate.length_y_m;
      box.present = true;
      box.x_min_m = cx - half, box.x_max_m = cx + half;
      box.y_min_m = cy - half, box.y_max_m = cy + half;
      box.height_m = 0.1;
    }
  };

  // Steps the DEM on the floor from time t for a duration (s), as the program does.
  void
  run(Coupler &coupler, double &t, const double duration_s)
  {
    const long steps = std::lround(duration_s / coupler.dem_step_s());
    for (long n = 0; n < steps; ++n, t += coupler.dem_step_s())
      coupler.advance(t);
  }

  double
  largest_displacement(const ParticleArrays &p, const std::vector<Vec3> &before)
  {
    double largest = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      largest =
        std::max(largest,
                 std::sqrt(std::pow(p.x[i] - before[i].x, 2) + std::pow(p.y[i] - before[i].y, 2) +
                           std::pow(p.z[i] - before[i].z, 2)));
    return largest;
  }

  std::vector<Vec3>
  positions(const ParticleArrays &p)
  {
    std::vector<Vec3> x(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
      x[i] = {p.x[i], p.y[i], p.z[i]};
    return x;
  }
} // namespace

namespace
{
  struct QuietSecond
  {
    double      settle_s, settled_kinetic_J, half_way_m, drift_m, kinetic_end_J;
    std::size_t particles;
  };

  // Settles the bed with the drag until its kinetic energy stays below `settled_J` (1e-21 J:
  // a sphere alone at 0.8 nm/s; a rattler, held by nothing but the floor, rolls on freely
  // when the drag stops), then leaves it alone for a second; the largest displacement over
  // that second.
  QuietSecond
  settle_and_leave_alone(const Bed &bed, const double dt, const double settled_J = 1e-21)
  {
    ParameterSet parameters;
    RigidFloor::declare_parameters(parameters.section("Rigid")); // immovable by default
    RigidFloor floor(parameters.section("Rigid"), bed.plate, ModellingNeeds());
    DemModel   dem(bed.species,
                 BoundaryMaterial::isotropic(bed.plate.youngs_modulus_Pa, bed.plate.poissons_ratio),
                 bed.box,
                 9.81,
                 arrange_particles(bed.species, bed.plate, bed.box, ""));
    EXPECT_LT(dt,
              std::min(dem.particle_law().stable_time_step(0.5),
                       dem.boundary_law().stable_time_step(0.5)));
    floor.prepare({dt, {{"run", 0.0, 0, 0.0}}});
    Coupler coupler(floor, &dem, nullptr, dt, 1);

    QuietSecond q{};
    double      t = 0;
    dem.set_settling_damping(20);
    run(coupler, t, 0.5);
    for (int quiet_checks = 0; quiet_checks < 2 && t < 4.0;)
      {
        run(coupler, t, 0.05);
        quiet_checks = dem.energies().kinetic_J < settled_J ? quiet_checks + 1 : 0;
      }
    q.settled_kinetic_J = dem.energies().kinetic_J, q.settle_s = t;
    EXPECT_LT(q.settled_kinetic_J, settled_J) << "the bed did not come to rest in 4 s";
    dem.set_settling_damping(0);

    const std::vector<Vec3> before = positions(dem.particles());
    run(coupler, t, 0.5);
    q.half_way_m = largest_displacement(dem.particles(), before);
    run(coupler, t, 0.5);
    q.drift_m       = largest_displacement(dem.particles(), before);
    q.kinetic_end_J = dem.energies().kinetic_J;
    q.particles     = dem.particles().size();
    std::printf("settled in %.2f s to a kinetic energy of %.3g J; largest displacement over the "
                "quiet second %.3g m (%.3g m after half of it), kinetic energy at its end %.3g J\n",
                q.settle_s,
                q.settled_kinetic_J,
                q.drift_m,
                q.half_way_m,
                q.kinetic_end_J);
    return q;
  }
} // namespace

TEST(StaticPack, SlowSettledBedDoesNotCreep)
{
  // The jitter is the largest, 0.5 of the gap (the scene has 0.1): the stacked columns of a
  // nearly regular lattice topple one by one for a long while, and jittered they collapse
  // within the first second. The step, 5 us, is 1/20 of the lead-lead contact time at the
  // settling impacts (< 0.5 m/s), below the contact's stability limit there.
  const QuietSecond q = settle_and_leave_alone(Bed(), 5e-6);
  ASSERT_EQ(q.particles, 1000u) << "no particle was lost";
  EXPECT_LT(q.drift_m, 1e-9);
}

// The bed of the scene itself (jitter 0.1), its drag stopped once its kinetic energy is below
// 1e-15 J (one sphere at 0.8 um/s): without rolling resistance, spheres still rolling then
// roll on at a steady speed, as nothing resists rolling (1.6e-8 m over the quiet second when
// measured). With rolling resistance (Particles/Rolling, mu_r = 0.01) they stop: at most
// 1e-9 m over the quiet second.
TEST(StaticPack, SlowWithRollingResistanceTheSceneBedDoesNotRoll)
{
  Bed bed;
  bed.species.lattice_jitter                                              = 0.1;
  bed.species.contact.coefficients<RollingResistance>().friction_pp       = 0.01;
  bed.species.contact.coefficients<RollingResistance>().friction_boundary = 0.01;
  const QuietSecond resisted = settle_and_leave_alone(bed, 5e-6, 1e-15);
  ASSERT_EQ(resisted.particles, 1000u) << "no particle was lost";
  EXPECT_LT(resisted.drift_m, 1e-9);
}

TEST(StaticPack, ABoxOffTheCentreHoldsItsBedWhereItStands)
{
  // Container/Position x, y = 0.12, 0.38 m: the 0.1 m box spans [0.07, 0.17] x [0.33, 0.43].
  // The paper's 80 lead spheres placed and dropped in it stay inside its walls, and the
  // bed's centre lies at the box's (the lattice is laid about the box's centre).
  ParameterSet parameters;
  ContainerGeometry::declare_parameters(parameters.section("Container"));
  RigidFloor::declare_parameters(parameters.section("Rigid"));
  parameters.apply_override("Container/Position x=0.12");
  parameters.apply_override("Container/Position y=0.38");
  const PlateDescription  plate;
  const ContainerGeometry box =
    ContainerGeometry::parse_parameters(parameters.section("Container"), plate);
  EXPECT_NEAR(box.x_min_m, 0.07, 1e-15);
  EXPECT_NEAR(box.x_max_m, 0.17, 1e-15);
  EXPECT_NEAR(box.y_min_m, 0.33, 1e-15);
  EXPECT_NEAR(box.y_max_m, 0.43, 1e-15);

  ParticleParameters species;
  species.count       = 80;
  species.arrangement = "lattice";
  RigidFloor   floor(parameters.section("Rigid"), plate, ModellingNeeds());
  DemModel     dem(species,
               BoundaryMaterial::isotropic(plate.youngs_modulus_Pa, plate.poissons_ratio),
               box,
               9.81,
               arrange_particles(species, plate, box, ""));
  const double dt = 5e-6;
  floor.prepare({dt, {{"run", 0.0, 0, 0.0}}});
  Coupler coupler(floor, &dem, nullptr, dt, 1);
  double  t = 0;
  dem.set_settling_damping(20);
  run(coupler, t, 0.3);

  const ParticleArrays &p = dem.particles();
  ASSERT_EQ(p.size(), 80u);
  const double r = species.radius_m, overlap = 1e-3 * r;
  double       mean_x = 0, mean_y = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    {
      EXPECT_GE(p.x[i], box.x_min_m + r - overlap) << i;
      EXPECT_LE(p.x[i], box.x_max_m - r + overlap) << i;
      EXPECT_GE(p.y[i], box.y_min_m + r - overlap) << i;
      EXPECT_LE(p.y[i], box.y_max_m - r + overlap) << i;
      mean_x += p.x[i] / p.size(), mean_y += p.y[i] / p.size();
    }
  EXPECT_NEAR(mean_x, 0.12, r);
  EXPECT_NEAR(mean_y, 0.38, r);
  std::printf("the bed's centre at (%.4f, %.4f) m in the box centred at (0.12, 0.38) m\n",
              mean_x,
              mean_y);
}
