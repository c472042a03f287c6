#include "src/dem/floor_contacts.h"

#include "src/base/binary_io.h"
#include "src/base/stopwatch.h"
#include "src/dem/dem_blocks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace graindamp
{
  using stopwatch::seconds_since;

  namespace
  {
    // The box of a set of points in x and y, "summed" by taking the box of both (exact in
    // any order); empty at first.
    struct BoxOfPoints
    {
      SurfaceBox box{std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()};
      void
      add(const double x, const double y)
      {
        box.x0_m = std::min(box.x0_m, x), box.x1_m = std::max(box.x1_m, x);
        box.y0_m = std::min(box.y0_m, y), box.y1_m = std::max(box.y1_m, y);
      }
      BoxOfPoints &
      operator+=(const BoxOfPoints &other)
      {
        box.x0_m = std::min(box.x0_m, other.box.x0_m),
        box.x1_m = std::max(box.x1_m, other.box.x1_m);
        box.y0_m = std::min(box.y0_m, other.box.y0_m),
        box.y1_m = std::max(box.y1_m, other.box.y1_m);
        return *this;
      }
    };
  } // namespace

  FloorContacts::FloorContacts(const ContainerGeometry &container)
    : container_(container)
  {}

  void
  FloorContacts::find_contacts(const PlateModel     &plate,
                               const double          lead_s,
                               const ParticleArrays &p,
                               BoundaryContacts     &contacts,
                               DemTimings           &timings)
  {
    select_particles_near(plate, p);
    const auto sampling = stopwatch::now();
    read_surface(plate, lead_s, p, timings);
    timings.coupling_s += seconds_since(sampling);
    push_contacts(p, contacts);
  }

  void
  FloorContacts::select_particles_near(const PlateModel &plate, const ParticleArrays &p)
  {
    // Only particles that can reach the surface (or the lid above it) need the plate's
    // surface under them, and only the surface under the particles counts.
    const std::size_t n = p.size();
    const SurfaceBox  box =
      parallel::sum_blocks<BoxOfPoints>(n,
                                        dem_blocks::particles,
                                        [&](std::size_t begin, std::size_t end) {
                                          BoxOfPoints block;
                                          for (std::size_t i = begin; i < end; ++i)
                                            block.add(p.x[i], p.y[i]);
                                          return block;
                                        })
        .box;
    const auto [lowest, highest] = plate.surface_height_range(box);
    parallel::collect_blocks(n,
                             dem_blocks::particles,
                             floor_particles_,
                             [&](std::size_t begin, std::size_t end, std::vector<int> &found) {
                               for (std::size_t i = begin; i < end; ++i)
                                 {
                                   // (A margin of one radius: the contact is with the tilted
                                   // surface.)
                                   const double r          = p.radius[i];
                                   const bool   near_floor = p.z[i] - 2 * r < highest;
                                   const bool   near_lid   = container_.present &&
                                                         p.z[i] + r > lowest + container_.height_m;
                                   if (near_floor || near_lid)
                                     found.push_back(static_cast<int>(i));
                                 }
                             });
  }

  void
  FloorContacts::read_surface(const PlateModel     &plate,
                              const double          lead_s,
                              const ParticleArrays &p,
                              DemTimings           &timings)
  {
    surface_.resize(floor_particles_.size());
    if (!plate.patches_have_reach())
      {
        // Read where and when needed: point k under particle k, a load of its own.
        read_all_points(plate, lead_s, p, timings);
        return;
      }
    // A new plate step (lead 0) makes every patch stale; so does a renumbering of the
    // particles (one was lost).
    if (lead_s == 0 || patch_of_.size() != p.size())
      {
        read_all_points(plate, lead_s, p, timings);
        for (std::size_t k = 0; k < floor_particles_.size(); ++k)
          {
            const int i = floor_particles_[k];
            surface_[k] = patches_[k].at(p.x[i], p.y[i], lead_s);
          }
        return;
      }
    read_patches_within_step(plate, lead_s, p, timings);
  }

  void
  FloorContacts::read_patches_within_step(const PlateModel     &plate,
                                          const double          lead_s,
                                          const ParticleArrays &p,
                                          DemTimings           &timings)
  {
    // Each particle reads its own patch (tens of flops, as a contact's work); those it no
    // longer serves are listed in order.
    parallel::collect_blocks(floor_particles_.size(),
                             dem_blocks::contacts,
                             missing_,
                             [&](std::size_t begin, std::size_t end, std::vector<int> &found) {
                               for (std::size_t k = begin; k < end; ++k)
                                 {
                                   const int i = floor_particles_[k], patch = patch_of_[i];
                                   if (patch >= 0 && patches_[patch].serves(p.x[i], p.y[i]))
                                     surface_[k] = patches_[patch].at(p.x[i], p.y[i], lead_s);
                                   else
                                     found.push_back(static_cast<int>(k));
                                 }
                             });
    if (missing_.empty())
      return;
    points_.clear();
    for (const int k : missing_)
      {
        const int i = floor_particles_[static_cast<std::size_t>(k)];
        points_.push_back({p.x[i], p.y[i]});
      }
    const auto calls = stopwatch::now();
    plate.locate(points_, missing_located_);
    plate.surface_patches(missing_located_, lead_s, missing_patches_);
    timings.plate_calls_s += seconds_since(calls);
    for (std::size_t m = 0; m < missing_.size(); ++m)
      {
        // A particle keeps its slot (so that the next plate step's locate finds its latest
        // point where it looks for it, in the same place); one new near the floor gets one.
        // Its load so far stays in the plate's loads at the old point.
        const int k = missing_[m], i = floor_particles_[k];
        int      &patch = patch_of_[i];
        if (patch < 0)
          {
            patch = static_cast<int>(patches_.size());
            located_.append_copy(missing_located_, m);
            patches_.push_back(missing_patches_[m]);
            patch_load_.push_back(-1);
          }
        else
          {
            located_.assign_copy(patch, missing_located_, m);
            patches_[patch]    = missing_patches_[m];
            patch_load_[patch] = -1;
          }
        surface_[k] = patches_[patch].at(p.x[i], p.y[i], lead_s);
      }
  }

  void
  FloorContacts::read_all_points(const PlateModel     &plate,
                                 const double          lead_s,
                                 const ParticleArrays &p,
                                 DemTimings           &timings)
  {
    // Point k under particle floor_particles_[k], no load yet; located in place (a plate may
    // find last step's points in the set as hints), then read: the patches, or the surface
    // itself on a plate whose patches have no reach.
    points_.clear();
    patch_of_.assign(p.size(), -1);
    for (std::size_t k = 0; k < floor_particles_.size(); ++k)
      {
        const int i = floor_particles_[k];
        points_.push_back({p.x[i], p.y[i]});
        patch_of_[i] = static_cast<int>(k);
      }
    patch_load_.assign(floor_particles_.size(), -1);
    const auto calls = stopwatch::now();
    plate.locate(points_, located_);
    if (plate.patches_have_reach())
      plate.surface_patches(located_, lead_s, patches_);
    else
      plate.surface(located_, lead_s, surface_);
    timings.plate_calls_s += seconds_since(calls);
  }

  void
  FloorContacts::push_contacts(const ParticleArrays &p, BoundaryContacts &contacts)
  {
    first_contact_ = contacts.batch().size;
    contact_patch_.clear(), contact_offset_x_m_.clear(), contact_offset_y_m_.clear();
    floor_contact_count_ = 0;
    // The scale 1/|(-w_x, -w_y, 1)| of each surface's normal, in a pass of its own over the
    // slopes copied side by side: a loop that vectorises its square roots and divisions.
    const std::size_t n = floor_particles_.size();
    normal_scale_.resize(n), slope_x_.resize(n), slope_y_.resize(n);
    for (std::size_t k = 0; k < n; ++k)
      slope_x_[k] = surface_[k].slope_x, slope_y_[k] = surface_[k].slope_y;
    const double *const __restrict sx = slope_x_.data();
    const double *const __restrict sy = slope_y_.data();
    double *const __restrict scale    = normal_scale_.data();
#pragma omp simd
    for (std::size_t k = 0; k < n; ++k)
      scale[k] = 1.0 / std::sqrt(1.0 + sx[k] * sx[k] + sy[k] * sy[k]);
    for (std::size_t k = 0; k < n; ++k)
      {
        const std::size_t   i = floor_particles_[k];
        const double        r = p.radius[i];
        const SurfaceState &s = surface_[k];
        if (!std::isfinite(s.height_m))
          continue; // off the plate
        // Distance of the centre from the tangent plane, normal (-w_x, -w_y, 1)/|.|.
        const double      norm    = normal_scale_[k];
        const double      overlap = r - (p.z[i] - s.height_m) * norm;
        const std::size_t patch   = static_cast<std::size_t>(patch_of_[i]);
        if (overlap > 0)
          {
            // The contact point, centre - (r - overlap) n, stands off the centre by
            // (r - overlap) (w_x, w_y) / |.| horizontally; the surface moves there with
            // v + dx dw_x/dt + dy dw_y/dt. Read under the centre instead, the contact would
            // miss the work of the surface's turning (F (r - overlap) slope d slope/dt, to
            // first order), which the plate then never gives: a defect in the energy
            // balance of a thin plate whose hammer launches a particle.
            const double lever = r - overlap;
            const double dx = lever * s.slope_x * norm, dy = lever * s.slope_y * norm;
            contacts.push(i,
                          BoundaryContacts::floor,
                          -s.slope_x * norm,
                          -s.slope_y * norm,
                          norm,
                          overlap,
                          {p.x[i] + dx,
                           p.y[i] + dy,
                           s.height_m + dx * s.slope_x + dy * s.slope_y,
                           s.slope_x,
                           s.slope_y},
                          s.velocity_m_s + dx * s.slope_rate_x + dy * s.slope_rate_y);
            contact_patch_.push_back(patch);
            contact_offset_x_m_.push_back(dx), contact_offset_y_m_.push_back(dy);
            ++floor_contact_count_;
          }
        const double lid_overlap = r - (s.height_m + container_.height_m - p.z[i]);
        if (container_.present && lid_overlap > 0)
          {
            contacts.push(i,
                          BoundaryContacts::lid,
                          0,
                          0,
                          -1,
                          lid_overlap,
                          {p.x[i], p.y[i], s.height_m, s.slope_x, s.slope_y},
                          s.velocity_m_s);
            contact_patch_.push_back(patch);
            contact_offset_x_m_.push_back(0), contact_offset_y_m_.push_back(0);
          }
      }
  }

  void
  FloorContacts::load_plate(const BoundaryContacts &contacts,
                            const ParticleArrays   &p,
                            const double            load_weight,
                            PlateLoads             &loads)
  {
    // The patches' loads index `loads`; a set they did not index starts them afresh.
    if (loads.serial() != patch_loads_serial_)
      {
        std::fill(patch_load_.begin(), patch_load_.end(), -1L);
        patch_loads_serial_ = loads.serial();
      }
    const ContactBatch &b = contacts.batch();
    for (std::size_t m = 0; m < contact_patch_.size(); ++m)
      {
        // The plate carries the vertical reaction where the contact stands on it, through
        // its particle's patch: one load per patch and set, with its moment about the
        // patch's point.
        const std::size_t   k     = first_contact_ + m;
        const int           i     = contacts.particle(k);
        const double        force = -b.fz[k] * load_weight;
        const std::size_t   patch = contact_patch_[m];
        const SurfacePoint &at    = located_.point(patch);
        const double        mx    = force * (p.x[i] + contact_offset_x_m_[m] - at.x_m),
                     my           = force * (p.y[i] + contact_offset_y_m_[m] - at.y_m);
        long &load                = patch_load_[patch];
        if (load < 0)
          load = static_cast<long>(loads.add(located_, patch, force, LoadSource::contact, mx, my));
        else
          loads.accumulate(static_cast<std::size_t>(load), force, mx, my);
      }
  }

  void
  FloorContacts::save_state(std::ostream &out) const
  {
    binary::write_tag(out, "floor contacts");
    located_.save_state(out);
    binary::write_vector(out, patches_);
    binary::write_vector(out, patch_of_);
  }

  void
  FloorContacts::load_state(std::istream &in, const std::size_t particle_count)
  {
    binary::expect_tag(in, "floor contacts");
    located_.load_state(in);
    binary::read_vector(in, patches_);
    binary::read_vector(in, patch_of_);
    if (!patch_of_.empty() && patch_of_.size() != particle_count)
      throw std::runtime_error("state file: patches of another number of particles");
    patch_load_.assign(patches_.size(), -1);
    patch_loads_serial_ = 0;
  }
} // namespace graindamp
