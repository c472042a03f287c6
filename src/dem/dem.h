// The discrete element model: spheres with translation and rotation on a plate.
//
// Contacts: particle-particle (Verlet list from linked cells), particle-wall and
// particle-lid (the container), particle-plate through the PlateModel interface. The
// forces come from a ContactLaw composed of parts chosen by name (src/contact_parts.h). Time
// integration is leapfrog (velocity Verlet with the velocities kept at half steps), symplectic for
// the elastic forces:
//     v^{n+1/2} = v^{n-1/2} + dt F^n / m,     x^{n+1} = x^n + dt v^{n+1/2},
// where F^n is computed from x^n. Its velocity-dependent parts (dashpots, drag) see the
// second-order estimate v^n ~ v^{n-1/2} + dt/2 F^{n-1}/m: with the half-step velocity
// alone a strongly damped impact would lose an O(dt / t_c) part of its restitution.
//
// A step is compute_forces(plate, lead, weight, loads), then advance(). compute_forces
// reads the surface at t + lead (the coupler subcycles the DEM inside a plate step: lead is
// the time since the plate's level; lead 0 starts a plate step) under the particles near
// the floor or the lid, and at the foot of the walls, and appends the vertical reactions
// (floor contacts at the particle's position, wall contacts at the foot of the wall), times
// `weight`, to the plate's loads. Under the particles it reads the plate's surface patches:
// located and read once per plate step, and again only for a particle that moved out of
// its patch (at every DEM step on a plate whose patches have no reach). A patch loads the
// plate once per set of loads, adding to its load at the later DEM steps that load the same
// set (PlateLoads::serial tells a set the DEM has not loaded yet: the Coupler gives some DEM
// steps of a window sets of their own).
//
// Energy accounts, all at an integer time level n: that of the last compute_forces, or with
// the rule at_each_kick (below) that of the last kick, the plate's energy being then
// centred half a step on, as the kick's work is. Kinetic energy from the centred velocity
// v^n = v^{n-1/2} + dt/2 F^n/m, gravity m g z^n, the elastic energy of the contacts
// (2/5 k_n delta^{5/2} and the tangential spring's) at x^n.
// The dissipation of each contact is computed with the centred relative velocity (and, for
// a boundary contact, the surface velocity the contact saw): the dashpot's power, and what
// the tangential element takes in and does not store. The work the boundary contacts do on
// the plate as the particles see it is `surface_work_J`, by the rule of the plate's time
// levels (SurfaceWorkRule):
//   - at each kick, R^n v_seen^n dt (R the vertical reaction on the surface, v_seen the
//     surface's velocity the contact read): a step centred on the level n, for a plate that
//     takes the force at its level (fdtd's central difference, whose own work is centred
//     alike);
//   - between levels, for each contact over each step from level n-1 to n that it stood
//     through, the trapezoidal rule
//         (R^{n-1} + R^n) / 2 (h^n - h^{n-1} - s . dx),
//     h the surface's height where the contact stands, as the contact read it, dx the
//     contact point's displacement and s the mean of the slopes read: the surface's own
//     displacement there. That is the rule by which the leapfrog's own energy changes (the
//     kinetic energy from the centred velocity and the contact's elastic energy at the
//     levels both move by the step's mean force times the step's displacement), so the
//     particles' accounts close on it, and a jump of the surface they read (a subcycled
//     plate's, from its extrapolation to its new state) is work they see; for a plate that
//     holds a step's load over the step.
// The plate reports the work it received, and the difference is the coupling's defect in
// the energy balance. What is left in a run's energy balance is the error of the time
// integration.
#pragma once

#include "src/dem/contact/contact_law.h"
#include "src/dem/contact/pair_properties.h"
#include "src/dem/container.h"
#include "src/dem/neighbour_list.h"
#include "src/dem/particle_arrays.h"
#include "src/dem/particle_parameters.h"
#include "src/plate/plate_model.h"

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <vector>

namespace graindamp
{
  struct DemEnergies
  {
    double kinetic_J       = 0; // translation and rotation, at the integer time level
    double gravitational_J = 0; // m g z
    double contact_J       = 0; // elastic energy stored in the contacts
    double dissipated_J    = 0; // contacts (dashpots, sliding) and settling damping
    double lost_J          = 0; // carried away by particles that fell off the scene
    double surface_work_J  = 0; // done on the plate and walls by the contacts as they saw it
    double
    stored_J() const
    {
      return kinetic_J + gravitational_J + contact_J;
    }
  };

  // How the particles count the work they do on the surface they touch (surface_work_J): by
  // the rule of the plate's own time levels, so that the coupling defect is the coupling's.
  enum class SurfaceWorkRule
  {
    // R^n v_seen^n dt at each kick, the step centred on the level n: for a plate that takes
    // the force at its level (a central difference).
    at_each_kick,
    // The trapezoidal rule between levels (dem.h, top): for a plate that holds a step's
    // load over the step [t_n, t_{n+1}], which the coupler gives by the same rule.
    between_levels
  };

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

  class DemModel
  {
  public:
    DemModel(const ParticleParameters &species,
             const BoundaryMaterial   &boundary,
             const ContainerGeometry  &container,
             double                    gravity_m_s2,
             const std::vector<Vec3>  &positions);

    void
    set_time_step(double dt)
    {
      dt_ = dt;
    }
    void
    set_surface_work_rule(const SurfaceWorkRule rule)
    {
      surface_work_rule_ = rule;
    }
    // Viscous drag (1/s) on every particle's velocity and spin, for settling; 0 = none.
    void
    set_settling_damping(double rate_1_s)
    {
      settling_damping_ = rate_1_s;
    }

    void
    compute_forces(const PlateModel &plate,
                   double            lead_s,
                   double            load_weight,
                   PlateLoads       &plate_loads);
    // Leapfrog update and the energy accounts of the step.
    void
    advance();

    DemEnergies
    energies() const;
    void
    reset_energy_accounts();
    // False if a particle has a non-finite state or moves faster than `speed_limit`.
    bool
    state_is_sane(double speed_limit_m_s) const;
    // The whole state (particles, neighbour list, contact histories, accounts), bit for bit.
    void
    save_state(std::ostream &out) const;
    void
    load_state(std::istream &in);

    const ParticleArrays &
    particles() const
    {
      return p_;
    }
    ParticleArrays &
    particles()
    {
      return p_;
    }
    const ContactStatistics &
    statistics() const
    {
      return stats_;
    }
    void
    reset_statistics()
    {
      stats_ = ContactStatistics();
    }
    const DemTimings &
    timings() const
    {
      return timings_;
    }
    const ContactLaw &
    particle_law() const
    {
      return *particle_law_;
    }
    const ContactLaw &
    boundary_law() const
    {
      return *boundary_law_;
    }
    double
    radius() const
    {
      return radius_;
    }
    double
    mass() const
    {
      return mass_;
    }
    long
    neighbour_builds() const
    {
      return neighbours_.builds();
    }
    long
    lost_particles() const
    {
      return lost_count_;
    }

  private:
    // Boundaries a particle can touch, for its per-particle contact history.
    enum Boundary
    {
      floor = 0,
      lid,
      wall_x_min,
      wall_x_max,
      wall_y_min,
      wall_y_max,
      boundary_count
    };

    void
    update_neighbours();
    void
    drop_lost_particles();
    void
    estimate_velocities();
    void
    add_body_forces();
    // Particle-particle contacts: which listed pairs touch, their kinematics, the law, and
    // the equal and opposite forces.
    void
    particle_particle_contacts();
    std::size_t
    find_touching_pairs();
    void
    gather_pair_kinematics(std::size_t count);
    void
    apply_pair_forces(std::size_t count);
    // Boundary contacts (floor and lid, walls), the law, the forces and the plate's loads.
    void
    boundary_contacts(const PlateModel &plate,
                      double            lead_s,
                      double            load_weight,
                      PlateLoads       &loads);
    void
    floor_and_lid_contacts(const PlateModel &plate, double lead_s);
    // The surface under each particle near the floor (floor_states_), from a patch that
    // serves where it is now.
    void
    read_floor_surface(const PlateModel &plate, double lead_s);
    // Locates the points under all of them afresh and reads the plate there.
    void
    read_all_floor_points(const PlateModel &plate, double lead_s);
    void
    wall_contacts(const PlateModel &plate, double lead_s);
    void
    end_released_boundary_contacts();
    void
    apply_boundary_forces(double load_weight, PlateLoads &loads);
    // After the forces of a level: the energies there and the step's dissipation and kick
    // work, which advance() books.
    void
    account_step();
    double
    contact_dissipation_J() const;
    // Where a boundary contact stands on the surface: the point (m), the surface's height
    // there and its slopes, as the contact read them.
    struct SurfaceSample
    {
      double x_m, y_m, height_m, slope_x, slope_y;
    };
    // Adds a contact against a boundary (no rotation, vertical velocity `surface_velocity`)
    // to the batch; it loads the plate at point `point` of the located set `set`.
    enum LocatedSet : unsigned char
    {
      floor_set,
      foot_set
    };
    void
    push_boundary_contact(std::size_t          i,
                          int                  boundary,
                          double               nx,
                          double               ny,
                          double               nz,
                          double               overlap,
                          const SurfaceSample &surface,
                          double               surface_velocity,
                          LocatedSet           set,
                          std::size_t          point,
                          double               offset_x_m = 0,
                          double               offset_y_m = 0);

    ParticleParameters species_;
    ContainerGeometry  container_;
    double             gravity_, radius_, mass_, inertia_;
    double             dt_ = 0, settling_damping_ = 0;
    SurfaceWorkRule    surface_work_rule_ = SurfaceWorkRule::at_each_kick;
    // The settling drag in the forces of the current step (advance() accounts its work).
    double drag_rate_of_forces_ = 0;
    // compute_forces() calls so far: the level of the current forces.
    long force_level_ = 0;
    // What the step of the current forces dissipates and does on the surface at its kick,
    // booked when advance() takes it.
    double step_dissipation_J_ = 0, step_kick_work_J_ = 0;

    // Laws are immutable: copies of the model share them.
    std::shared_ptr<const ContactLaw> particle_law_, boundary_law_;
    ParticleArrays                    p_;
    // Velocity and spin at the current integer level: estimated, for velocity-dependent
    // forces, and centred, from the forces of the level, for the energy accounts.
    struct Velocities
    {
      std::vector<double> vx, vy, vz, wx, wy, wz;
    };
    Velocities                  estimate_, centred_;
    NeighbourList               neighbours_;
    double                      skin_;
    std::vector<ContactHistory> boundary_history_; // boundary_count per particle
    // Each boundary contact's vertical reaction on the surface, the surface's velocity and
    // where it stood, at the level it last stood there (for the trapezoidal rule of its work).
    struct SurfaceTrack
    {
      double        reaction_N, velocity_m_s;
      SurfaceSample at;
      long          level;
    };
    std::vector<SurfaceTrack> surface_track_; // boundary_count per particle
    // Bit b: the particle touched boundary b at the last step, and at this one.
    std::vector<unsigned char> touched_before_, touched_now_;

    // The touching pairs of this step: the two particles and the pair's slot in the
    // neighbour list (where its history is kept).
    ContactBatch     pair_batch_;
    std::vector<int> pair_first_, pair_second_, pair_slot_;
    // The boundary contacts of this step: the particle, the boundary it touches, the lever
    // arm of its contact point, the surface velocity it saw, and where it loads the plate.
    ContactBatch               boundary_batch_;
    std::vector<int>           boundary_particle_, boundary_kind_;
    std::vector<double>        boundary_lever_m_, boundary_surface_velocity_m_s_;
    std::vector<SurfaceSample> boundary_surface_;
    std::vector<LocatedSet>    boundary_load_set_;
    std::vector<std::size_t>   boundary_load_point_;
    // The horizontal offset of each boundary contact's point from its particle's centre
    // (m): on the tilted floor the plate carries the reaction there, as a load with its
    // moments about the load's point.
    std::vector<double> boundary_offset_x_m_, boundary_offset_y_m_;
    // The points the step reads on the plate: under the particles near the floor or the lid,
    // and at the foot of the walls. Under the particles the surface comes from patches
    // (SurfacePatch), located and read at the plate step's first DEM step and kept through
    // it while they serve: floor_located_'s point k is patch k's, and floor_patch_of_ gives
    // each particle's patch (-1: none), floor_patch_load_ the load it put in the plate's
    // loads (-1: none yet).
    std::vector<SurfacePoint> floor_points_, foot_points_;
    LocatedPoints             floor_located_, foot_located_, missing_located_;
    std::vector<SurfacePatch> floor_patches_, missing_patches_;
    std::vector<int>          floor_patch_of_, missing_; // missing_: positions in floor_particle_
    std::vector<long>         floor_patch_load_;
    std::uint64_t             floor_patch_loads_serial_ = 0; // the loads floor_patch_load_ indexes
    std::vector<SurfaceState> floor_states_, foot_states_;
    std::vector<int>          floor_particle_; // the particles near the floor or the lid
    struct WallContact
    {
      std::size_t i;
      int         wall;
      double      nx, ny, overlap;
    };
    std::vector<WallContact> walls_;

    // Energy accounts.
    double kinetic_ = 0, gravitational_ = 0, contact_energy_ = 0;
    // The stored energies at the level of the last kick (energies() with at_each_kick).
    struct LevelEnergies
    {
      double kinetic_J, gravitational_J, contact_J;
    };
    LevelEnergies     kicked_{0, 0, 0};
    double            dissipated_ = 0, lost_energy_ = 0, surface_work_ = 0;
    long              lost_count_ = 0;
    ContactStatistics stats_;
    DemTimings        timings_;
  };

} // namespace graindamp
