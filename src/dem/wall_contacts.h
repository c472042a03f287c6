// The particles' contacts with the four walls of the container. The walls ride on the plate
// at their foot, below the contact: a contact moves with the surface there, and its
// vertical reaction loads the plate there.
#pragma once

#include "src/dem/boundary_contacts.h"
#include "src/dem/container.h"
#include "src/dem/dem_statistics.h"
#include "src/dem/particle_arrays.h"
#include "src/plate/plate_model.h"

#include <cstddef>
#include <iosfwd>
#include <vector>

namespace graindamp
{
  class WallContacts
  {
  public:
    // The spheres in `container`.
    explicit WallContacts(const ContainerGeometry &container);

    // The wall contacts of the particles on the surface at t + lead, added to `contacts`;
    // their count goes to `statistics`, the time spent reading the plate to `timings`.
    void
    find_contacts(const PlateModel     &plate,
                  double                lead_s,
                  const ParticleArrays &particles,
                  BoundaryContacts     &contacts,
                  ContactStatistics    &statistics,
                  DemTimings           &timings);
    // The vertical reactions of the contacts found, times `load_weight`, into `loads` at the
    // foot of the walls.
    void
    load_plate(const BoundaryContacts &contacts, double load_weight, PlateLoads &loads) const;

    // The points located last at the foot of the walls (a plate may take them as hints when
    // it locates the next step's).
    void
    save_state(std::ostream &out) const;
    void
    load_state(std::istream &in);

  private:
    struct WallContact
    {
      std::size_t i;
      int         wall;
      double      nx, ny, overlap;
    };
    // A contact with the point at the foot of its wall.
    struct WallTouch
    {
      WallContact  contact;
      SurfacePoint foot;
    };

    ContainerGeometry container_;
    // The contacts found, from first_contact_ on in the batch, and the point at the foot of
    // the wall below each, where the plate is read and loaded.
    std::size_t               first_contact_ = 0;
    std::vector<WallContact>  walls_;
    std::vector<SurfacePoint> foot_points_;
    std::vector<WallTouch>    touches_;
    LocatedPoints             foot_located_;
    std::vector<SurfaceState> foot_states_;
  };
} // namespace graindamp
