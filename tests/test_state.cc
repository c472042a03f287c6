// Save and load of the whole state, for restarts: the DEM (particles, neighbour list with
// its contact histories, boundary histories, energy accounts), the rigid floor and the
// coupler (the contact forces at the present level). A run
// continued from a loaded state is bit-identical to the run that saved it. (Every plate
// backend's round trip is in the contract suite, tests/test_plate_contract.cc.)
#include "src/coupling/coupled_simulation.h"
#include "src/coupling/coupler.h"
#include "src/coupling/scene.h"
#include "src/dem/dem.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

using namespace graindamp;

namespace
{
  const std::string bed = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/shaken_bed.prm";

  struct Bed
  {
    Scene                       scene;
    std::unique_ptr<DemModel>   dem;
    std::unique_ptr<PlateModel> floor;
    std::unique_ptr<Coupler>    coupler;
    double                      dt;

    Bed()
      : scene(Scene::load(bed, {"Particles/Count=300"}))
      , dt(scene.simulation.time_step_s)
    {
      dem   = create_particles(scene);
      floor = scene.make_plate();
      floor->prepare({dt, {{"run", 0.0, 0, 0.0}}});
      coupler = std::make_unique<Coupler>(*floor, dem.get(), nullptr, dt, 1);
    }

    void
    run(const long from, const long steps)
    {
      for (long n = from; n < from + steps; ++n)
        coupler->advance(n * dt);
    }
  };
} // namespace

TEST(State, DemAndRigidFloorRoundTripIsBitIdentical)
{
  // Fall into the shaken box for 100 ms (contacts, walls, histories), save, go on 5 ms.
  Bed a;
  a.run(0, 100000);
  ASSERT_GT(a.dem->statistics().particle_particle, 0);
  // The whole state between two steps: the particles, the floor and the coupler, which holds
  // the contact forces at the present level (computed at the end of the last step).
  std::stringstream state;
  a.dem->save_state(state);
  a.floor->save_state(state);
  a.coupler->save_state(state);
  a.run(100000, 5000);

  Bed b;
  b.dem->load_state(state);
  b.floor->load_state(state);
  b.coupler->load_state(state);
  b.run(100000, 5000);

  const ParticleArrays &pa = a.dem->particles(), &pb = b.dem->particles();
  ASSERT_EQ(pa.size(), pb.size());
  const auto fa = pa.all_doubles(), fb = pb.all_doubles();
  for (std::size_t f = 0; f < fa.size(); ++f)
    for (std::size_t i = 0; i < pa.size(); ++i)
      ASSERT_EQ((*fa[f])[i], (*fb[f])[i]) << "field " << f << ", particle " << i;
  EXPECT_EQ(a.dem->energies().dissipated_J, b.dem->energies().dissipated_J);
  EXPECT_EQ(a.dem->energies().contact_J, b.dem->energies().contact_J);
  EXPECT_EQ(a.floor->energies().supplied_J, b.floor->energies().supplied_J);
  EXPECT_EQ(a.dem->neighbour_builds(), b.dem->neighbour_builds());
}

TEST(State, AStateOfAnotherModelIsRefused)
{
  Bed               a;
  std::stringstream state;
  a.floor->save_state(state);
  EXPECT_THROW(a.dem->load_state(state), std::runtime_error);
}
