// A DEM on a rigid floor without the scene machinery, for tests of the contact physics.
// It steps through the Coupler, the one step sequence of the program.
#pragma once

#include "src/base/parameters.h"
#include "src/coupling/coupler.h"
#include "src/dem/contact/contact_law.h"
#include "src/dem/contact/mindlin_tangential_force.h"
#include "src/dem/contact/pair_properties.h"
#include "src/dem/contact/tsuji_damping.h"
#include "src/dem/dem.h"
#include "src/plate/rigid_floor.h"

#include <memory>
#include <vector>

namespace graindamp::testing
{
  struct DemHarness
  {
    ParameterSet                ps;
    PlateDescription            plate;
    std::unique_ptr<RigidFloor> floor;
    std::unique_ptr<DemModel>   dem;
    std::unique_ptr<Coupler>    coupler;
    double                      dt = 0, t = 0;

    // `boundary` defaults to the plate's material; `radii` and `species` (0-based) to each
    // particle of the first species' Radius.
    DemHarness(const ParticleParameters  &species,
               const std::vector<Vec3>   &positions,
               double                     dt_s,
               double                     gravity   = 9.81,
               const ContainerGeometry   &container = ContainerGeometry(),
               const BoundaryMaterial    *boundary  = nullptr,
               const std::vector<double> &radii     = {},
               const std::vector<int>    &kinds     = {})
      : dt(dt_s)
    {
      RigidFloor::declare_parameters(ps.section("Rigid"));
      floor = std::make_unique<RigidFloor>(ps.section("Rigid"), plate, ModellingNeeds());
      const BoundaryMaterial plate_material =
        BoundaryMaterial::isotropic(plate.youngs_modulus_Pa, plate.poissons_ratio);
      dem = std::make_unique<DemModel>(species,
                                       boundary ? *boundary : plate_material,
                                       container,
                                       gravity,
                                       positions,
                                       radii,
                                       kinds);
      floor->prepare({dt, {{"run", 0.0, 0, 0.0}}});
      coupler = std::make_unique<Coupler>(*floor, dem.get(), nullptr, dt, 1);
    }

    void
    step()
    {
      coupler->advance(t);
      t += dt;
    }

    ParticleArrays &
    p()
    {
      return dem->particles();
    }
    // The vertical force of the first contact on the floor at the level the particles are
    // at (N, downward positive), 0 without one: the forces the coupler computed at the end
    // of its last step.
    double
    floor_force() const
    {
      const PlateLoads &loads = coupler->forces_now();
      return loads.size() == 0 ? 0.0 : -loads.force_N(0);
    }
    // Height of the floor's top surface.
    double
    floor_top() const
    {
      return 0.5 * plate.thickness_m;
    }
  };
} // namespace graindamp::testing
