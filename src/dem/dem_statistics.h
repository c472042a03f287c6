// What the DEM counts over its steps: its contacts, and the time its parts take.
#pragma once

namespace graindamp
{
  struct ContactStatistics
  {
    long   steps             = 0;
    double particle_particle = 0, particle_wall = 0, particle_plate = 0; // summed over steps
    long   max_particle_particle = 0, max_particle_wall = 0, max_particle_plate = 0;
    double max_overlap_m          = 0;
    double max_approach_speed_m_s = 0; // largest normal speed of a contact
  };

  struct DemTimings
  {
    double neighbour_s = 0, contacts_s = 0, integration_s = 0;
    double coupling_s = 0; // reading the plate's surface (part of contacts_s)
    // The part of coupling_s spent in the plate's calls (locate, surface, surface_patches);
    // the rest is the DEM reading the patches it holds.
    double plate_calls_s = 0;

    DemTimings
    operator-(const DemTimings &o) const
    {
      return {neighbour_s - o.neighbour_s,
              contacts_s - o.contacts_s,
              integration_s - o.integration_s,
              coupling_s - o.coupling_s,
              plate_calls_s - o.plate_calls_s};
    }
  };
} // namespace graindamp
