// The particles' contacts with the floor, the plate's surface under them, and with the lid
// above it (the lid rides on the plate at the particle's own position, Container/Height above
// its surface): the surface read under the particles near either, the contacts found on it,
// and the vertical reactions of those contacts gathered into the plate's loads.
//
// Under the particles the DEM reads the plate's surface patches (SurfacePatch): located and
// read once per plate step (at lead 0: the coupler subcycles the DEM inside a plate step,
// lead being the time since the plate's level), and again only for a particle that moved
// out of its patch; at every DEM step on a plate whose patches have no reach. A patch loads
// the plate once per set of loads, adding to its load at the later DEM steps that load the
// same set (PlateLoads::serial tells a set the DEM has not loaded yet: the Coupler gives
// some DEM steps of a window sets of their own).
#pragma once

#include "src/dem/boundary_contacts.h"
#include "src/dem/container.h"
#include "src/dem/dem_statistics.h"
#include "src/dem/particle_arrays.h"
#include "src/plate/plate_model.h"

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <vector>

namespace graindamp
{
  class FloorContacts
  {
  public:
    // The spheres in `container` (without one: the floor alone).
    explicit FloorContacts(const ContainerGeometry &container);

    // The floor and lid contacts of the particles on the surface at t + lead, added to
    // `contacts`; the time spent reading the plate goes to `timings`.
    void
    find_contacts(const PlateModel     &plate,
                  double                lead_s,
                  const ParticleArrays &particles,
                  BoundaryContacts     &contacts,
                  DemTimings           &timings);
    // Floor contacts (not lid contacts) that find_contacts found.
    long
    floor_contact_count() const
    {
      return floor_contact_count_;
    }
    // The vertical reactions of the contacts found, on the surface, times `load_weight`,
    // into `loads`: one load per patch and set of loads, at the patch's point, with the
    // moments about it of the reactions at their contact points.
    void
    load_plate(const BoundaryContacts &contacts,
               const ParticleArrays   &particles,
               double                  load_weight,
               PlateLoads             &loads);

    // The points located last under the particles (a plate may take them as hints when it
    // locates the next step's: `modal` reuses their shape entries, whose first-order values
    // depend on where an entry was made) and the patches read at the plate step's start,
    // which its later DEM steps read again.
    void
    save_state(std::ostream &out) const;
    void
    load_state(std::istream &in, std::size_t particle_count);

  private:
    // The particles near the floor or the lid (floor_particles_), whose surface the step
    // reads: those within two radii of the surface's highest point under the particles' box,
    // or within one of the lid's lowest.
    void
    select_particles_near(const PlateModel &plate, const ParticleArrays &particles);
    // The surface under each of them (surface_), from a patch that serves where it is now.
    void
    read_surface(const PlateModel     &plate,
                 double                lead_s,
                 const ParticleArrays &particles,
                 DemTimings           &timings);
    // Locates the points under all of them afresh and reads the plate there.
    void
    read_all_points(const PlateModel     &plate,
                    double                lead_s,
                    const ParticleArrays &particles,
                    DemTimings           &timings);
    // Inside a plate step: the patches that still serve, and new ones for the particles
    // whose patch does not serve where they are now.
    void
    read_patches_within_step(const PlateModel     &plate,
                             double                lead_s,
                             const ParticleArrays &particles,
                             DemTimings           &timings);
    // The floor contacts (the centre within r of the surface's tangent plane) and the lid
    // contacts, added to `contacts`.
    void
    push_contacts(const ParticleArrays &particles, BoundaryContacts &contacts);

    ContainerGeometry container_;
    // The particles near the floor or the lid, and the surface under each.
    std::vector<int>          floor_particles_;
    std::vector<SurfaceState> surface_;
    // push_contacts' scratch: the slopes under each and its normal's 1/|(-w_x, -w_y, 1)|.
    std::vector<double> slope_x_, slope_y_, normal_scale_;
    // The patches: located_'s point k is patch k's, patch_of_ gives each particle's patch
    // (-1: none), patch_load_ the load it put in the plate's loads (-1: none yet), of the
    // set with serial patch_loads_serial_.
    std::vector<SurfacePoint> points_;
    LocatedPoints             located_;
    std::vector<SurfacePatch> patches_;
    std::vector<int>          patch_of_;
    std::vector<long>         patch_load_;
    std::uint64_t             patch_loads_serial_ = 0;
    // The particles (positions in floor_particles_) whose patch is replaced, and theirs.
    std::vector<int>          missing_;
    LocatedPoints             missing_located_;
    std::vector<SurfacePatch> missing_patches_;
    // The contacts found, from first_contact_ on in the batch: the patch each loads and the
    // horizontal offset of its point from its particle's centre (m): on the tilted floor
    // the plate carries the reaction there, as a load with its moments about the patch's
    // point.
    std::size_t              first_contact_       = 0;
    long                     floor_contact_count_ = 0;
    std::vector<std::size_t> contact_patch_;
    std::vector<double>      contact_offset_x_m_, contact_offset_y_m_;
  };
} // namespace graindamp
