// A DEM on a rigid floor without the scene machinery, for tests of the contact physics.
#pragma once

#include "src/dem.h"
#include "src/contact_law.h"
#include "src/parameters.h"
#include "src/rigid_floor.h"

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
    std::vector<PointLoad>      loads;
    double                      dt = 0;

    // `boundary` defaults to the plate's material.
    DemHarness(const ParticleParameters &species, const std::vector<Vec3> &positions, double dt_s,
               double gravity = 9.81, const ContainerGeometry &container = ContainerGeometry(),
               const BoundaryMaterial *boundary = nullptr)
      : dt(dt_s)
    {
      RigidFloor::declare_parameters(ps.section("Rigid"));
      floor = std::make_unique<RigidFloor>(ps.section("Rigid"), plate);
      const double     E = plate.youngs_modulus_Pa, nu = plate.poissons_ratio;
      BoundaryMaterial plate_material{E, nu, E / (2 * (1 + nu))};
      dem = std::make_unique<DemModel>(species, boundary ? *boundary : plate_material, container,
                                       gravity, positions);
      dem->set_time_step(dt);
      floor->initialize(dt, 0);
    }

    void step()
    {
      loads.clear();
      dem->compute_forces(*floor, loads);
      floor->advance(loads);
      dem->advance(*floor);
    }

    ParticleArrays &p() { return dem->particles(); }
    // Height of the floor's top surface.
    double floor_top() const { return 0.5 * plate.thickness_m; }
  };
} // namespace graindamp::testing
