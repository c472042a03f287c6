#include "src/dem/dem.h"

#include "src/base/binary_io.h"
#include "src/base/stopwatch.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graindamp
{
  namespace
  {
    using stopwatch::seconds_since;

    // A particle this far below the plate's mid-surface has fallen off the scene.
    constexpr double lost_below_m = -1.0;
  } // namespace

  DemModel::DemModel(const ParticleParameters &species,
                     const BoundaryMaterial   &boundary,
                     const ContainerGeometry  &container,
                     const double              gravity,
                     const std::vector<Vec3>  &positions)
    : species_(species)
    , container_(container)
    , gravity_(gravity)
    , radius_(species.radius_m)
    , mass_(species.mass_kg())
    , inertia_(species.moment_of_inertia_kg_m2())
    , particle_law_(
        std::make_shared<const ContactLaw>(species.contact, particle_pair_properties(species)))
    , boundary_law_(std::make_shared<const ContactLaw>(species.contact,
                                                       boundary_pair_properties(species, boundary)))
    , skin_(0.2 * species.radius_m)
  {
    p_.resize(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i)
      {
        p_.id[i] = static_cast<long>(i);
        p_.x[i] = positions[i].x, p_.y[i] = positions[i].y, p_.z[i] = positions[i].z;
      }
    boundary_history_.assign(boundary_count * p_.size(), ContactHistory{0, 0, 0, 0});
    surface_track_.assign(boundary_count * p_.size(), SurfaceTrack{0, 0, {0, 0, 0, 0, 0}, -1});
    touched_before_.assign(p_.size(), 0);
    // The energies of the initial state, before any step (the particles start at rest and
    // apart, so neither kinetic nor contact energy): a run without settling starts its
    // balance from them.
    for (const double z : p_.z)
      gravitational_ += mass_ * gravity_ * z;
    kicked_ = {0, gravitational_, 0};
  }

  // ------------------------------------------------------------------ forces

  void
  DemModel::compute_forces(const PlateModel &plate,
                           const double      lead_s,
                           const double      load_weight,
                           PlateLoads       &loads)
  {
    auto start = stopwatch::now();
    update_neighbours();
    timings_.neighbour_s += seconds_since(start);

    start = stopwatch::now();
    ++force_level_;
    estimate_velocities();
    add_body_forces();
    particle_particle_contacts();
    boundary_contacts(plate, lead_s, load_weight, loads);
    account_step();
    ++stats_.steps;
    timings_.contacts_s += seconds_since(start);
  }

  void
  DemModel::update_neighbours()
  {
    if (!neighbours_.needs_rebuild(p_))
      return;
    drop_lost_particles();
    neighbours_.build(p_, 2 * radius_ + skin_, skin_);
  }

  void
  DemModel::drop_lost_particles()
  {
    const std::size_t n = p_.size();
    std::vector<int>  new_index(n, -1);
    std::size_t       kept = 0;
    for (std::size_t i = 0; i < n; ++i)
      {
        if (p_.z[i] < lost_below_m || !std::isfinite(p_.z[i]))
          {
            // Its energy leaves the scene with it.
            const double v2 = p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i] + p_.vz[i] * p_.vz[i];
            const double w2 = p_.wx[i] * p_.wx[i] + p_.wy[i] * p_.wy[i] + p_.wz[i] * p_.wz[i];
            lost_energy_ += 0.5 * mass_ * v2 + 0.5 * inertia_ * w2 + mass_ * gravity_ * p_.z[i];
            ++lost_count_;
            continue;
          }
        for (int b = 0; b < boundary_count; ++b)
          {
            boundary_history_[kept * boundary_count + b] =
              boundary_history_[i * boundary_count + b];
            surface_track_[kept * boundary_count + b] = surface_track_[i * boundary_count + b];
          }
        touched_before_[kept] = touched_before_[i];
        if (kept != i)
          p_.move(i, kept);
        new_index[i] = static_cast<int>(kept++);
      }
    if (kept == n)
      return;
    p_.resize(kept);
    boundary_history_.resize(kept * boundary_count);
    surface_track_.resize(kept * boundary_count);
    touched_before_.resize(kept);
    neighbours_.renumber(new_index);
  }

  void
  DemModel::estimate_velocities()
  {
    // The force arrays still hold F^{n-1}: v^n ~ v^{n-1/2} + dt/2 F^{n-1}/m.
    const std::size_t n = p_.size();
    Velocities       &e = estimate_;
    for (auto *component : {&e.vx, &e.vy, &e.vz, &e.wx, &e.wy, &e.wz})
      component->resize(n);
    const double a = 0.5 * dt_ / mass_, b = 0.5 * dt_ / inertia_;
#pragma omp simd
    for (std::size_t i = 0; i < n; ++i)
      {
        e.vx[i] = p_.vx[i] + a * p_.fx[i], e.vy[i] = p_.vy[i] + a * p_.fy[i],
        e.vz[i] = p_.vz[i] + a * p_.fz[i];
        e.wx[i] = p_.wx[i] + b * p_.tx[i], e.wy[i] = p_.wy[i] + b * p_.ty[i],
        e.wz[i] = p_.wz[i] + b * p_.tz[i];
      }
  }

  void
  DemModel::add_body_forces()
  {
    const std::size_t n      = p_.size();
    const double      weight = mass_ * gravity_;
    drag_rate_of_forces_     = settling_damping_;
    const double drag = settling_damping_ * mass_, spin_drag = settling_damping_ * inertia_;
#pragma omp simd
    for (std::size_t i = 0; i < n; ++i)
      {
        p_.fx[i] = -drag * estimate_.vx[i];
        p_.fy[i] = -drag * estimate_.vy[i];
        p_.fz[i] = -drag * estimate_.vz[i] - weight;
        p_.tx[i] = -spin_drag * estimate_.wx[i];
        p_.ty[i] = -spin_drag * estimate_.wy[i];
        p_.tz[i] = -spin_drag * estimate_.wz[i];
      }
  }

  void
  DemModel::particle_particle_contacts()
  {
    const std::size_t count = find_touching_pairs();
    gather_pair_kinematics(count);
    particle_law_->compute(pair_batch_, dt_);
    apply_pair_forces(count);
    contact_energy_ = pair_batch_.elastic_energy_J;
    stats_.particle_particle += static_cast<double>(count);
    stats_.max_particle_particle = std::max(stats_.max_particle_particle, static_cast<long>(count));
    stats_.max_overlap_m         = std::max(stats_.max_overlap_m, pair_batch_.max_overlap_m);
  }

  std::size_t
  DemModel::find_touching_pairs()
  {
    // Which listed pairs touch, in a compact list; the history of pairs that stopped
    // touching goes, and what it still held is dissipated.
    const double touch = 2 * radius_, touch2 = touch * touch;
    const int *__restrict partner      = neighbours_.partner.data();
    const int *__restrict start        = neighbours_.start.data();
    ContactHistory *__restrict hist    = neighbours_.history.data();
    unsigned char *__restrict touching = neighbours_.touching.data();
    const double *__restrict x = p_.x.data(), *__restrict y = p_.y.data(),
                             *__restrict z = p_.z.data();
    const int         n                    = static_cast<int>(p_.size());
    const std::size_t listed               = neighbours_.partner.size();
    pair_first_.resize(listed), pair_second_.resize(listed), pair_slot_.resize(listed);
    int *__restrict first = pair_first_.data(), *__restrict second = pair_second_.data(),
                    *__restrict slot = pair_slot_.data();
    std::size_t count                = 0;
    for (int i = 0; i < n; ++i)
      for (int s = start[i]; s < start[i + 1]; ++s)
        {
          const int    j  = partner[s];
          const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
          if (dx * dx + dy * dy + dz * dz < touch2)
            {
              first[count] = i, second[count] = j, slot[count] = s;
              ++count;
              touching[s] = 1;
            }
          else if (touching[s])
            {
              dissipated_ += hist[s][3];
              hist[s]     = ContactHistory{0, 0, 0, 0};
              touching[s] = 0;
            }
        }
    pair_batch_.clear();
    pair_batch_.resize(count);
    return count;
  }

  void
  DemModel::gather_pair_kinematics(const std::size_t count)
  {
    // The geometry of each pair and the relative velocity of the contact points,
    //     v_i - v_j - lever (w_i + w_j) x n,   lever = r - delta/2.
    ContactBatch &b          = pair_batch_;
    const int *__restrict ci = pair_first_.data(), *__restrict cj = pair_second_.data(),
                          *__restrict cs  = pair_slot_.data();
    const ContactHistory *__restrict hist = neighbours_.history.data();
    const double *__restrict x = p_.x.data(), *__restrict y = p_.y.data(),
                             *__restrict z = p_.z.data();
    const Velocities &e                    = estimate_;
    const double *__restrict vx = e.vx.data(), *__restrict vy = e.vy.data(),
                             *__restrict vz = e.vz.data();
    const double *__restrict wx = e.wx.data(), *__restrict wy = e.wy.data(),
                             *__restrict wz = e.wz.data();
    double *__restrict bnx = b.nx.data(), *__restrict bny = b.ny.data(),
                       *__restrict bnz = b.nz.data();
    double *__restrict bvx = b.vx.data(), *__restrict bvy = b.vy.data(),
                       *__restrict bvz = b.vz.data();
    double *__restrict bov             = b.overlap.data();
    double *__restrict bhx = b.hx.data(), *__restrict bhy = b.hy.data(),
                       *__restrict bhz = b.hz.data(), *__restrict bhe = b.he.data();
    const double radius = radius_, touch = 2 * radius_;
    double       max_approach = stats_.max_approach_speed_m_s;
#pragma omp simd reduction(max : max_approach)
    for (std::size_t k = 0; k < count; ++k)
      {
        const int    i = ci[k], j = cj[k];
        const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
        const double dist = std::sqrt(dx * dx + dy * dy + dz * dz), inv = 1.0 / dist;
        const double nx = dx * inv, ny = dy * inv, nz = dz * inv;
        const double overlap = touch - dist, lever = radius - 0.5 * overlap;
        const double sx = wx[i] + wx[j], sy = wy[i] + wy[j], sz = wz[i] + wz[j];
        const double ux = vx[i] - vx[j] - lever * (sy * nz - sz * ny);
        const double uy = vy[i] - vy[j] - lever * (sz * nx - sx * nz);
        const double uz = vz[i] - vz[j] - lever * (sx * ny - sy * nx);
        bnx[k] = nx, bny[k] = ny, bnz[k] = nz, bov[k] = overlap;
        bvx[k] = ux, bvy[k] = uy, bvz[k] = uz;
        max_approach            = std::max(max_approach, -(ux * nx + uy * ny + uz * nz));
        const ContactHistory &h = hist[cs[k]];
        bhx[k] = h[0], bhy[k] = h[1], bhz[k] = h[2], bhe[k] = h[3];
      }
    stats_.max_approach_speed_m_s = max_approach;
  }

  void
  DemModel::apply_pair_forces(const std::size_t count)
  {
    // Equal and opposite forces; both spheres feel the torque -lever n x f.
    const ContactBatch &b    = pair_batch_;
    const int *__restrict ci = pair_first_.data(), *__restrict cj = pair_second_.data(),
                          *__restrict cs = pair_slot_.data();
    ContactHistory *__restrict hist      = neighbours_.history.data();
    double *__restrict fx = p_.fx.data(), *__restrict fy = p_.fy.data(),
                       *__restrict fz = p_.fz.data();
    double *__restrict tx = p_.tx.data(), *__restrict ty = p_.ty.data(),
                       *__restrict tz = p_.tz.data();
    const double *__restrict bfx = b.fx.data(), *__restrict bfy = b.fy.data(),
                             *__restrict bfz = b.fz.data();
    const double *__restrict bnx = b.nx.data(), *__restrict bny = b.ny.data(),
                             *__restrict bnz = b.nz.data();
    const double *__restrict bov             = b.overlap.data();
    const double radius                      = radius_;
    for (std::size_t k = 0; k < count; ++k)
      {
        const int    i = ci[k], j = cj[k];
        const double gx = bfx[k], gy = bfy[k], gz = bfz[k];
        const double lever = radius - 0.5 * bov[k];
        const double qx    = -lever * (bny[k] * gz - bnz[k] * gy);
        const double qy    = -lever * (bnz[k] * gx - bnx[k] * gz);
        const double qz    = -lever * (bnx[k] * gy - bny[k] * gx);
        fx[i] += gx, fy[i] += gy, fz[i] += gz;
        fx[j] -= gx, fy[j] -= gy, fz[j] -= gz;
        tx[i] += qx, ty[i] += qy, tz[i] += qz;
        tx[j] += qx, ty[j] += qy, tz[j] += qz;
        hist[cs[k]] = ContactHistory{b.hx[k], b.hy[k], b.hz[k], b.he[k]};
      }
  }

  void
  DemModel::push_boundary_contact(const std::size_t    i,
                                  const int            boundary,
                                  const double         nx,
                                  const double         ny,
                                  const double         nz,
                                  const double         overlap,
                                  const SurfaceSample &surface,
                                  const double         surface_velocity,
                                  const LocatedSet     set,
                                  const std::size_t    point,
                                  const double         offset_x_m,
                                  const double         offset_y_m)
  {
    touched_now_[i] |= static_cast<unsigned char>(1u << boundary);
    ContactBatch     &b     = boundary_batch_;
    const double      lever = radius_ - overlap;
    ContactHistory   &h     = boundary_history_[i * boundary_count + boundary];
    const Velocities &e     = estimate_;
    const std::size_t k     = b.push();
    b.nx[k] = nx, b.ny[k] = ny, b.nz[k] = nz, b.overlap[k] = overlap;
    // Contact point velocity v + w x (-lever n), relative to the boundary's (0, 0, w_dot).
    b.vx[k] = e.vx[i] - lever * (e.wy[i] * nz - e.wz[i] * ny);
    b.vy[k] = e.vy[i] - lever * (e.wz[i] * nx - e.wx[i] * nz);
    b.vz[k] = e.vz[i] - lever * (e.wx[i] * ny - e.wy[i] * nx) - surface_velocity;
    b.hx[k] = h[0], b.hy[k] = h[1], b.hz[k] = h[2], b.he[k] = h[3];
    stats_.max_approach_speed_m_s =
      std::max(stats_.max_approach_speed_m_s, -(b.vx[k] * nx + b.vy[k] * ny + b.vz[k] * nz));
    boundary_particle_.push_back(static_cast<int>(i));
    boundary_kind_.push_back(boundary);
    boundary_lever_m_.push_back(lever);
    boundary_surface_.push_back(surface);
    boundary_surface_velocity_m_s_.push_back(surface_velocity);
    boundary_load_set_.push_back(set);
    boundary_load_point_.push_back(point);
    boundary_offset_x_m_.push_back(offset_x_m);
    boundary_offset_y_m_.push_back(offset_y_m);
  }

  void
  DemModel::boundary_contacts(const PlateModel &plate,
                              const double      lead_s,
                              const double      load_weight,
                              PlateLoads       &loads)
  {
    boundary_batch_.clear();
    boundary_particle_.clear(), boundary_kind_.clear(), boundary_lever_m_.clear();
    boundary_offset_x_m_.clear(), boundary_offset_y_m_.clear();
    boundary_surface_.clear(), boundary_surface_velocity_m_s_.clear(), boundary_load_set_.clear(),
      boundary_load_point_.clear();
    touched_now_.assign(p_.size(), 0);
    floor_and_lid_contacts(plate, lead_s);
    if (container_.present)
      wall_contacts(plate, lead_s);
    end_released_boundary_contacts();
    boundary_law_->compute(boundary_batch_, dt_);
    apply_boundary_forces(load_weight, loads);
  }

  void
  DemModel::floor_and_lid_contacts(const PlateModel &plate, const double lead_s)
  {
    // Only particles that can reach the surface (or the lid above it) need the plate's
    // surface under them, and only the surface under the particles counts.
    const std::size_t n   = p_.size();
    const double      r   = radius_;
    const double      inf = std::numeric_limits<double>::infinity();
    SurfaceBox        box{inf, -inf, inf, -inf};
    for (std::size_t i = 0; i < n; ++i)
      {
        box.x0_m = std::min(box.x0_m, p_.x[i]), box.x1_m = std::max(box.x1_m, p_.x[i]);
        box.y0_m = std::min(box.y0_m, p_.y[i]), box.y1_m = std::max(box.y1_m, p_.y[i]);
      }
    const auto [lowest, highest] = plate.surface_height_range(box);
    floor_particle_.clear();
    for (std::size_t i = 0; i < n; ++i)
      {
        // (A margin of one radius: the contact is with the tilted surface.)
        const bool near_floor = p_.z[i] - 2 * r < highest;
        const bool near_lid   = container_.present && p_.z[i] + r > lowest + container_.height_m;
        if (near_floor || near_lid)
          floor_particle_.push_back(static_cast<int>(i));
      }
    const auto sampling = stopwatch::now();
    read_floor_surface(plate, lead_s);
    timings_.coupling_s += seconds_since(sampling);
    for (std::size_t k = 0; k < floor_particle_.size(); ++k)
      {
        const std::size_t   i = floor_particle_[k];
        const SurfaceState &s = floor_states_[k];
        if (!std::isfinite(s.height_m))
          continue; // off the plate
        // Distance of the centre from the tangent plane, normal (-w_x, -w_y, 1)/|.|.
        const double norm    = 1.0 / std::sqrt(1.0 + s.slope_x * s.slope_x + s.slope_y * s.slope_y);
        const double overlap = r - (p_.z[i] - s.height_m) * norm;
        const int    patch   = floor_patch_of_[i];
        if (overlap > 0)
          {
            // The contact point, centre - (r - overlap) n, stands off the centre by
            // (r - overlap) (w_x, w_y) / |.| horizontally; the surface moves there with
            // v + dx dw_x/dt + dy dw_y/dt. Read under the centre instead, the contact would
            // miss the work of the surface's turning (F (r - overlap) slope d slope/dt, to
            // first order), which the plate then never gives: 4.5 % of the input on a 1 mm
            // plate whose hammer launches a particle.
            const double lever = r - overlap;
            const double dx = lever * s.slope_x * norm, dy = lever * s.slope_y * norm;
            push_boundary_contact(i,
                                  floor,
                                  -s.slope_x * norm,
                                  -s.slope_y * norm,
                                  norm,
                                  overlap,
                                  {p_.x[i] + dx,
                                   p_.y[i] + dy,
                                   s.height_m + dx * s.slope_x + dy * s.slope_y,
                                   s.slope_x,
                                   s.slope_y},
                                  s.velocity_m_s + dx * s.slope_rate_x + dy * s.slope_rate_y,
                                  floor_set,
                                  patch,
                                  dx,
                                  dy);
          }
        const double lid_overlap = r - (s.height_m + container_.height_m - p_.z[i]);
        if (container_.present && lid_overlap > 0)
          push_boundary_contact(i,
                                lid,
                                0,
                                0,
                                -1,
                                lid_overlap,
                                {p_.x[i], p_.y[i], s.height_m, s.slope_x, s.slope_y},
                                s.velocity_m_s,
                                floor_set,
                                patch);
      }
  }

  void
  DemModel::read_floor_surface(const PlateModel &plate, const double lead_s)
  {
    floor_states_.resize(floor_particle_.size());
    if (!plate.patches_have_reach())
      {
        // Read where and when needed: point k under particle k, a load of its own.
        read_all_floor_points(plate, lead_s);
        return;
      }
    // A new plate step (lead 0) makes every patch stale; so does a renumbering of the
    // particles (one was lost).
    if (lead_s == 0 || floor_patch_of_.size() != p_.size())
      {
        read_all_floor_points(plate, lead_s);
        for (std::size_t k = 0; k < floor_particle_.size(); ++k)
          {
            const int i      = floor_particle_[k];
            floor_states_[k] = floor_patches_[k].at(p_.x[i], p_.y[i], lead_s);
          }
        return;
      }
    // Inside the step: read the patches that still serve; the particles whose patch does
    // not serve where they are now get a new one.
    floor_points_.clear(), missing_.clear();
    for (std::size_t k = 0; k < floor_particle_.size(); ++k)
      {
        const int i = floor_particle_[k], patch = floor_patch_of_[i];
        if (patch >= 0 && floor_patches_[patch].serves(p_.x[i], p_.y[i]))
          floor_states_[k] = floor_patches_[patch].at(p_.x[i], p_.y[i], lead_s);
        else
          floor_points_.push_back({p_.x[i], p_.y[i]}), missing_.push_back(static_cast<int>(k));
      }
    if (missing_.empty())
      return;
    const auto calls = stopwatch::now();
    plate.locate(floor_points_, missing_located_);
    plate.surface_patches(missing_located_, lead_s, missing_patches_);
    timings_.plate_calls_s += seconds_since(calls);
    for (std::size_t m = 0; m < missing_.size(); ++m)
      {
        // A particle keeps its slot (so that the next plate step's locate finds its latest
        // point where it looks for it, in the same place); one new near the floor gets one.
        // Its load so far stays in the plate's loads at the old point.
        const int k = missing_[m], i = floor_particle_[k];
        int      &patch = floor_patch_of_[i];
        if (patch < 0)
          {
            patch = static_cast<int>(floor_patches_.size());
            floor_located_.append_copy(missing_located_, m);
            floor_patches_.push_back(missing_patches_[m]);
            floor_patch_load_.push_back(-1);
          }
        else
          {
            floor_located_.assign_copy(patch, missing_located_, m);
            floor_patches_[patch]    = missing_patches_[m];
            floor_patch_load_[patch] = -1;
          }
        floor_states_[k] = floor_patches_[patch].at(p_.x[i], p_.y[i], lead_s);
      }
  }

  void
  DemModel::read_all_floor_points(const PlateModel &plate, const double lead_s)
  {
    // Point k under particle floor_particle_[k], no load yet; located in place (a plate may
    // find last step's points in the set as hints), then read: the patches, or the surface
    // itself on a plate whose patches have no reach.
    floor_points_.clear();
    floor_patch_of_.assign(p_.size(), -1);
    for (std::size_t k = 0; k < floor_particle_.size(); ++k)
      {
        const int i = floor_particle_[k];
        floor_points_.push_back({p_.x[i], p_.y[i]});
        floor_patch_of_[i] = static_cast<int>(k);
      }
    floor_patch_load_.assign(floor_particle_.size(), -1);
    const auto calls = stopwatch::now();
    plate.locate(floor_points_, floor_located_);
    if (plate.patches_have_reach())
      plate.surface_patches(floor_located_, lead_s, floor_patches_);
    else
      plate.surface(floor_located_, lead_s, floor_states_);
    timings_.plate_calls_s += seconds_since(calls);
  }

  void
  DemModel::wall_contacts(const PlateModel &plate, const double lead_s)
  {
    // The walls ride on the plate at their foot, below the contact.
    const std::size_t        first_wall_contact = boundary_batch_.size;
    const double             r                  = radius_;
    const ContainerGeometry &c                  = container_;
    foot_points_.clear(), walls_.clear();
    for (std::size_t i = 0; i < p_.size(); ++i)
      {
        const double x = p_.x[i], y = p_.y[i];
        const double to_x_min = r - (x - c.x_min_m), to_x_max = r - (c.x_max_m - x);
        const double to_y_min = r - (y - c.y_min_m), to_y_max = r - (c.y_max_m - y);
        if (std::max(std::max(to_x_min, to_x_max), std::max(to_y_min, to_y_max)) <= 0)
          continue;
        if (to_x_min > 0)
          walls_.push_back({i, wall_x_min, 1, 0, to_x_min}), foot_points_.push_back({c.x_min_m, y});
        if (to_x_max > 0)
          walls_.push_back({i, wall_x_max, -1, 0, to_x_max}),
            foot_points_.push_back({c.x_max_m, y});
        if (to_y_min > 0)
          walls_.push_back({i, wall_y_min, 0, 1, to_y_min}), foot_points_.push_back({x, c.y_min_m});
        if (to_y_max > 0)
          walls_.push_back({i, wall_y_max, 0, -1, to_y_max}),
            foot_points_.push_back({x, c.y_max_m});
      }
    if (walls_.empty())
      return;
    const auto sampling = stopwatch::now();
    plate.locate(foot_points_, foot_located_);
    plate.surface(foot_located_, lead_s, foot_states_);
    timings_.coupling_s += seconds_since(sampling);
    timings_.plate_calls_s += seconds_since(sampling);
    for (std::size_t k = 0; k < walls_.size(); ++k)
      push_boundary_contact(walls_[k].i,
                            walls_[k].wall,
                            walls_[k].nx,
                            walls_[k].ny,
                            0,
                            walls_[k].overlap,
                            {foot_points_[k].x_m,
                             foot_points_[k].y_m,
                             foot_states_[k].height_m,
                             foot_states_[k].slope_x,
                             foot_states_[k].slope_y},
                            foot_states_[k].velocity_m_s,
                            foot_set,
                            k);
    const std::size_t count = boundary_batch_.size - first_wall_contact;
    stats_.particle_wall += static_cast<double>(count);
    stats_.max_particle_wall = std::max(stats_.max_particle_wall, static_cast<long>(count));
  }

  void
  DemModel::end_released_boundary_contacts()
  {
    // Contacts that ended since the last step: their history goes, with what it stored.
    for (std::size_t i = 0; i < p_.size(); ++i)
      if (const unsigned released = touched_before_[i] & ~touched_now_[i])
        for (int boundary = 0; boundary < boundary_count; ++boundary)
          if (released & (1u << boundary))
            {
              ContactHistory &h = boundary_history_[i * boundary_count + boundary];
              dissipated_ += h[3];
              // The step to the level without it, by the trapezoidal rule with no force at
              // its end: half the last force over the surface's motion there.
              const SurfaceTrack &track = surface_track_[i * boundary_count + boundary];
              if (surface_work_rule_ == SurfaceWorkRule::between_levels &&
                  track.level == force_level_ - 1)
                surface_work_ += 0.5 * track.reaction_N * track.velocity_m_s * dt_;
              h = ContactHistory{0, 0, 0, 0};
            }
    touched_before_.swap(touched_now_);
  }

  void
  DemModel::apply_boundary_forces(const double load_weight, PlateLoads &loads)
  {
    const ContactBatch &b              = boundary_batch_;
    long                floor_contacts = 0;
    double              surface_work   = 0; // of the step just closed, by the trapezoidal rule
    // The patches' loads index `loads`; a set they did not index starts them afresh.
    if (loads.serial() != floor_patch_loads_serial_)
      {
        std::fill(floor_patch_load_.begin(), floor_patch_load_.end(), -1L);
        floor_patch_loads_serial_ = loads.serial();
      }
    for (std::size_t k = 0; k < b.size; ++k)
      {
        const int    i  = boundary_particle_[k];
        const double fx = b.fx[k], fy = b.fy[k], fz = b.fz[k], lever = boundary_lever_m_[k];
        p_.fx[i] += fx, p_.fy[i] += fy, p_.fz[i] += fz;
        p_.tx[i] += -lever * (b.ny[k] * fz - b.nz[k] * fy);
        p_.ty[i] += -lever * (b.nz[k] * fx - b.nx[k] * fz);
        p_.tz[i] += -lever * (b.nx[k] * fy - b.ny[k] * fx);
        boundary_history_[i * boundary_count + boundary_kind_[k]] =
          ContactHistory{b.hx[k], b.hy[k], b.hz[k], b.he[k]};
        // The plate carries the vertical reaction where the contact stands on it: a floor
        // or lid contact through its particle's patch (one load per patch and plate step,
        // with its moment about the patch's point), a wall contact at the wall's foot.
        const double force = -fz * load_weight;
        if (boundary_load_set_[k] == floor_set)
          {
            const std::size_t   patch = boundary_load_point_[k];
            const SurfacePoint &at    = floor_located_.point(patch);
            const double        mx    = force * (p_.x[i] + boundary_offset_x_m_[k] - at.x_m),
                         my           = force * (p_.y[i] + boundary_offset_y_m_[k] - at.y_m);
            long &load                = floor_patch_load_[patch];
            if (load < 0)
              load = static_cast<long>(
                loads.add(floor_located_, patch, force, LoadSource::contact, mx, my));
            else
              loads.accumulate(static_cast<std::size_t>(load), force, mx, my);
          }
        else
          loads.add(foot_located_, boundary_load_point_[k], force, LoadSource::contact);
        // Between levels: the work of the step from the level before, where the contact
        // stood too, by the trapezoidal rule (R^{n-1} + R^n) / 2 (h^n - h^{n-1} - s . dx),
        // h the surface's height where the contact stands, dx the contact point's
        // displacement and s the mean of the slopes it read there: the surface's own motion
        // (a particle that rolls along a tilted surface does not move it; the normal force's
        // horizontal part does the work of the roll on the particle, by the same rule).
        SurfaceTrack        &track    = surface_track_[i * boundary_count + boundary_kind_[k]];
        const SurfaceSample &at       = boundary_surface_[k];
        const double         velocity = boundary_surface_velocity_m_s_[k];
        if (surface_work_rule_ == SurfaceWorkRule::between_levels)
          {
            if (track.level == force_level_ - 1)
              {
                const SurfaceSample &before = track.at;
                const double         moved  = at.height_m - before.height_m -
                                     0.5 * ((at.slope_x + before.slope_x) * (at.x_m - before.x_m) +
                                            (at.slope_y + before.slope_y) * (at.y_m - before.y_m));
                surface_work += 0.5 * (track.reaction_N - fz) * moved;
              }
            else
              // The step from the level without it: half the force over the surface's
              // motion there.
              surface_work += -0.5 * fz * velocity * dt_;
          }
        track = {-fz, velocity, at, force_level_};
        floor_contacts += boundary_kind_[k] == floor;
      }
    surface_work_ += surface_work;
    contact_energy_ += b.elastic_energy_J;
    stats_.particle_plate += static_cast<double>(floor_contacts);
    stats_.max_particle_plate = std::max(stats_.max_particle_plate, floor_contacts);
    stats_.max_overlap_m      = std::max(stats_.max_overlap_m, b.max_overlap_m);
  }

  // ------------------------------------------------------------- integration

  void
  DemModel::advance()
  {
    const auto        start = stopwatch::now();
    const std::size_t n     = p_.size();
    const double      dt = dt_, inv_m = 1.0 / mass_, inv_i = 1.0 / inertia_;
    double *__restrict x = p_.x.data(), *__restrict y = p_.y.data(), *__restrict z = p_.z.data();
    double *__restrict vx = p_.vx.data(), *__restrict vy = p_.vy.data(),
                       *__restrict vz = p_.vz.data();
    double *__restrict wx = p_.wx.data(), *__restrict wy = p_.wy.data(),
                       *__restrict wz = p_.wz.data();
    const double *__restrict fx = p_.fx.data(), *__restrict fy = p_.fy.data(),
                             *__restrict fz = p_.fz.data();
    const double *__restrict tx = p_.tx.data(), *__restrict ty = p_.ty.data(),
                             *__restrict tz = p_.tz.data();
#pragma omp simd
    for (std::size_t i = 0; i < n; ++i)
      {
        vx[i] += dt * fx[i] * inv_m, vy[i] += dt * fy[i] * inv_m, vz[i] += dt * fz[i] * inv_m;
        wx[i] += dt * tx[i] * inv_i, wy[i] += dt * ty[i] * inv_i, wz[i] += dt * tz[i] * inv_i;
        x[i] += dt * vx[i], y[i] += dt * vy[i], z[i] += dt * vz[i];
      }
    // The kick's step, centred on its level: what its forces dissipated and did on the
    // surface at each kick (account_step, from the forces' own level).
    dissipated_ += step_dissipation_J_;
    if (surface_work_rule_ == SurfaceWorkRule::at_each_kick)
      surface_work_ += step_kick_work_J_;
    kicked_             = {kinetic_, gravitational_, contact_energy_};
    step_dissipation_J_ = step_kick_work_J_ = 0;
    timings_.integration_s += seconds_since(start);
  }

  void
  DemModel::account_step()
  {
    // The centred velocities v^n = v^{n-1/2} + dt/2 F^n/m at the level of the forces just
    // computed: the kinetic energy there, and the dissipation of the step about it.
    const std::size_t n = p_.size();
    const double      a = 0.5 * dt_ / mass_, b = 0.5 * dt_ / inertia_;
    Velocities       &c = centred_;
    for (auto *component : {&c.vx, &c.vy, &c.vz, &c.wx, &c.wy, &c.wz})
      component->resize(n);
    double speed2 = 0, spin2 = 0, height = 0, drag_power = 0;
    const double *__restrict vx = p_.vx.data(), *__restrict vy = p_.vy.data(),
                             *__restrict vz = p_.vz.data();
    const double *__restrict wx = p_.wx.data(), *__restrict wy = p_.wy.data(),
                             *__restrict wz = p_.wz.data();
    const double *__restrict fx = p_.fx.data(), *__restrict fy = p_.fy.data(),
                             *__restrict fz = p_.fz.data();
    const double *__restrict tx = p_.tx.data(), *__restrict ty = p_.ty.data(),
                             *__restrict tz = p_.tz.data();
    const double *__restrict z              = p_.z.data();
    const double *__restrict ex = estimate_.vx.data(), *__restrict ey = estimate_.vy.data(),
                             *__restrict ez = estimate_.vz.data();
    const double *__restrict gx = estimate_.wx.data(), *__restrict gy = estimate_.wy.data(),
                             *__restrict gz = estimate_.wz.data();
    double *__restrict cx = c.vx.data(), *__restrict cy = c.vy.data(), *__restrict cz = c.vz.data();
    double *__restrict ox = c.wx.data(), *__restrict oy = c.wy.data(), *__restrict oz = c.wz.data();
    const double mass = mass_, inertia = inertia_;
#pragma omp simd reduction(+ : speed2, spin2, height, drag_power)
    for (std::size_t i = 0; i < n; ++i)
      {
        cx[i] = vx[i] + a * fx[i], cy[i] = vy[i] + a * fy[i], cz[i] = vz[i] + a * fz[i];
        ox[i] = wx[i] + b * tx[i], oy[i] = wy[i] + b * ty[i], oz[i] = wz[i] + b * tz[i];
        speed2 += cx[i] * cx[i] + cy[i] * cy[i] + cz[i] * cz[i];
        spin2 += ox[i] * ox[i] + oy[i] * oy[i] + oz[i] * oz[i];
        height += z[i];
        // The settling drag -c m e (e: the velocity estimate) over the centred velocity.
        drag_power += mass * (ex[i] * cx[i] + ey[i] * cy[i] + ez[i] * cz[i]) +
                      inertia * (gx[i] * ox[i] + gy[i] * oy[i] + gz[i] * oz[i]);
      }
    kinetic_            = 0.5 * mass_ * speed2 + 0.5 * inertia_ * spin2;
    gravitational_      = mass_ * gravity_ * height;
    step_dissipation_J_ = drag_rate_of_forces_ * drag_power * dt_ + contact_dissipation_J();
    double kick_power   = 0;
    for (std::size_t k = 0; k < boundary_batch_.size; ++k)
      kick_power -= boundary_batch_.fz[k] * boundary_surface_velocity_m_s_[k];
    step_kick_work_J_ = kick_power * dt_;
  }

  double
  DemModel::contact_dissipation_J() const
  {
    // The dissipation of one contact over the step, from the centred relative velocity
    // (vx, vy, vz): the damping part of the normal force times the closing speed, plus the
    // tangential work that the tangential element did not store.
    const double dt          = dt_;
    auto         dissipation = [dt](const ContactBatch &b,
                            const std::size_t   k,
                            const double        vx,
                            const double        vy,
                            const double        vz) {
      const double nx = b.nx[k], ny = b.ny[k], nz = b.nz[k];
      const double vn  = vx * nx + vy * ny + vz * nz;
      const double fn  = b.fx[k] * nx + b.fy[k] * ny + b.fz[k] * nz;
      const double ftx = b.fx[k] - fn * nx, fty = b.fy[k] - fn * ny, ftz = b.fz[k] - fn * nz;
      const double tangential_work = -(ftx * vx + fty * vy + ftz * vz) * dt; // f_t . v_n = 0
      return -(fn - b.f_elastic[k]) * vn * dt + tangential_work - (b.he[k] - b.he_before[k]);
    };

    const Velocities   &c          = centred_;
    double              dissipated = 0;
    const ContactBatch &pp         = pair_batch_;
    const int *__restrict ci = pair_first_.data(), *__restrict cj = pair_second_.data();
    const double *__restrict vx = c.vx.data(), *__restrict vy = c.vy.data(),
                             *__restrict vz = c.vz.data();
    const double *__restrict wx = c.wx.data(), *__restrict wy = c.wy.data(),
                             *__restrict wz = c.wz.data();
    const double radius                     = radius_;
#pragma omp simd reduction(+ : dissipated)
    for (std::size_t k = 0; k < pp.size; ++k)
      {
        const int    i = ci[k], j = cj[k];
        const double lever = radius - 0.5 * pp.overlap[k];
        const double nx = pp.nx[k], ny = pp.ny[k], nz = pp.nz[k];
        const double sx = wx[i] + wx[j], sy = wy[i] + wy[j], sz = wz[i] + wz[j];
        dissipated += dissipation(pp,
                                  k,
                                  vx[i] - vx[j] - lever * (sy * nz - sz * ny),
                                  vy[i] - vy[j] - lever * (sz * nx - sx * nz),
                                  vz[i] - vz[j] - lever * (sx * ny - sy * nx));
      }

    // Boundary contacts: relative to the surface velocity the contact saw (what the plate
    // received instead is the coupler's business: its defect).
    const ContactBatch &bd = boundary_batch_;
    for (std::size_t k = 0; k < bd.size; ++k)
      {
        const int    i     = boundary_particle_[k];
        const double lever = boundary_lever_m_[k];
        const double nx = bd.nx[k], ny = bd.ny[k], nz = bd.nz[k];
        dissipated += dissipation(bd,
                                  k,
                                  vx[i] - lever * (wy[i] * nz - wz[i] * ny),
                                  vy[i] - lever * (wz[i] * nx - wx[i] * nz),
                                  vz[i] - lever * (wx[i] * ny - wy[i] * nx) -
                                    boundary_surface_velocity_m_s_[k]);
      }
    return dissipated;
  }

  // ----------------------------------------------------------------- energies

  DemEnergies
  DemModel::energies() const
  {
    // At the level of the last kick for a plate at its levels (whose energy is centred half a
    // step on, as the kick's work), else at the level of the last forces.
    const bool  kicked = surface_work_rule_ == SurfaceWorkRule::at_each_kick;
    DemEnergies e;
    e.kinetic_J       = kicked ? kicked_.kinetic_J : kinetic_;
    e.gravitational_J = kicked ? kicked_.gravitational_J : gravitational_;
    e.contact_J       = kicked ? kicked_.contact_J : contact_energy_;
    e.dissipated_J    = dissipated_;
    e.lost_J          = lost_energy_;
    e.surface_work_J  = surface_work_;
    return e;
  }

  void
  DemModel::reset_energy_accounts()
  {
    dissipated_   = 0;
    lost_energy_  = 0;
    surface_work_ = 0;
  }

  bool
  DemModel::state_is_sane(const double speed_limit) const
  {
    const double limit2 = speed_limit * speed_limit;
    for (std::size_t i = 0; i < p_.size(); ++i)
      {
        const double v2 = p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i] + p_.vz[i] * p_.vz[i];
        if (!std::isfinite(p_.x[i] + p_.y[i] + p_.z[i]) || !(v2 <= limit2))
          return false;
      }
    return true;
  }

  // -------------------------------------------------------------------- state

  void
  DemModel::save_state(std::ostream &out) const
  {
    binary::write_tag(out, "dem");
    for (const double v : {dt_,
                           settling_damping_,
                           kinetic_,
                           gravitational_,
                           contact_energy_,
                           dissipated_,
                           lost_energy_,
                           surface_work_})
      binary::write(out, v);
    binary::write(out, lost_count_);
    binary::write(out, force_level_);
    binary::write(out, drag_rate_of_forces_);
    binary::write(out, step_dissipation_J_);
    binary::write(out, step_kick_work_J_);
    binary::write(out, kicked_);
    binary::write(out, stats_);
    binary::write(out, timings_);
    binary::write_vector(out, p_.id);
    for (const std::vector<double> *a : p_.all_doubles())
      binary::write_vector(out, *a);
    binary::write_vector(out, boundary_history_);
    binary::write_vector(out, surface_track_);
    binary::write_vector(out, touched_before_);
    neighbours_.save_state(out);
    // The points located last under the particles and at the walls' foot: the plate may take
    // them as hints when it locates the next step's (`modal` reuses their shape entries,
    // whose first-order values depend on where an entry was made).
    floor_located_.save_state(out);
    foot_located_.save_state(out);
    // The patches read at the window's start (the end of the last one), which its later
    // DEM steps read again.
    binary::write_vector(out, floor_patches_);
    binary::write_vector(out, floor_patch_of_);
  }

  void
  DemModel::load_state(std::istream &in)
  {
    binary::expect_tag(in, "dem");
    for (double *v : {&dt_,
                      &settling_damping_,
                      &kinetic_,
                      &gravitational_,
                      &contact_energy_,
                      &dissipated_,
                      &lost_energy_,
                      &surface_work_})
      *v = binary::read<double>(in);
    lost_count_          = binary::read<long>(in);
    force_level_         = binary::read<long>(in);
    drag_rate_of_forces_ = binary::read<double>(in);
    step_dissipation_J_  = binary::read<double>(in);
    step_kick_work_J_    = binary::read<double>(in);
    kicked_              = binary::read<LevelEnergies>(in);
    stats_               = binary::read<ContactStatistics>(in);
    timings_             = binary::read<DemTimings>(in);
    binary::read_vector(in, p_.id);
    for (std::vector<double> *a : p_.all_doubles())
      binary::read_vector(in, *a);
    binary::read_vector(in, boundary_history_);
    binary::read_vector(in, surface_track_, static_cast<long>(boundary_history_.size()));
    binary::read_vector(in, touched_before_);
    neighbours_.load_state(in);
    floor_located_.load_state(in);
    foot_located_.load_state(in);
    binary::read_vector(in, floor_patches_);
    binary::read_vector(in, floor_patch_of_);
    if (!floor_patch_of_.empty() && floor_patch_of_.size() != p_.size())
      throw std::runtime_error("state file: patches of another number of particles");
    floor_patch_load_.assign(floor_patches_.size(), -1);
    floor_patch_loads_serial_ = 0;
  }
} // namespace graindamp
