#include "src/dem/dem.h"

#include "src/base/binary_io.h"
#include "src/base/parallel_blocks.h"
#include "src/base/stopwatch.h"
#include "src/dem/dem_blocks.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace graindamp
{
  namespace
  {
    using stopwatch::seconds_since;

    // A particle this far below the plate's mid-surface has fallen off the scene.
    constexpr double lost_below_m = -1.0;
  } // namespace

  DemModel::DemModel(const ParticleParameters  &particles,
                     const BoundaryMaterial    &boundary,
                     const ContainerGeometry   &container,
                     const double               gravity,
                     const std::vector<Vec3>   &positions,
                     const std::vector<double> &radii,
                     const std::vector<int>    &species)
    : container_(container)
    , alike_(!particles.mixed())
    , gravity_(gravity)
    , radius_(particles.largest_radius_of_all_m())
    , mass_(particles.mass_kg())
    , inertia_(particles.moment_of_inertia_kg_m2())
    , skin_(0.2 * radius_)
    , pairs_(std::make_shared<const ContactLaw>(particle_contact_kinds(particles)),
             1 + particles.more_species.size())
    , boundaries_(std::make_shared<const ContactLaw>(boundary_contact_kinds(particles, boundary)),
                  positions.size())
    , floor_(container)
    , walls_(container)
    , accounts_(gravity)
  {
    neighbours_.keeps_torque_history         = pairs_.law().resists_rotation();
    const std::vector<SpeciesParameters> all = particles.species();
    p_.resize(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i)
      {
        p_.id[i]                   = static_cast<long>(i);
        p_.species[i]              = species.empty() ? 0 : species[i];
        const SpeciesParameters &s = all[static_cast<std::size_t>(p_.species[i])];
        p_.radius[i]               = radii.empty() ? s.radius_m : radii[i];
        p_.mass[i]                 = s.mass_kg(p_.radius[i]);
        p_.inertia[i]              = s.moment_of_inertia_kg_m2(p_.radius[i]);
        p_.x[i] = positions[i].x, p_.y[i] = positions[i].y, p_.z[i] = positions[i].z;
        heaviest_kg_ = std::max(heaviest_kg_, p_.mass[i]);
      }
    if (alike_)
      heaviest_kg_ = mass_; // also of a bed without particles yet
    accounts_.start_at_rest(p_);
  }

  void
  DemModel::set_initial_motion(const std::vector<Vec3> &velocities, const std::vector<Vec3> &spins)
  {
    for (std::size_t i = 0; i < velocities.size(); ++i)
      p_.vx[i] = velocities[i].x, p_.vy[i] = velocities[i].y, p_.vz[i] = velocities[i].z;
    for (std::size_t i = 0; i < spins.size(); ++i)
      p_.wx[i] = spins[i].x, p_.wy[i] = spins[i].y, p_.wz[i] = spins[i].z;
    accounts_.start_moving(p_);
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
    accounts_.begin_level();
    estimate_velocities();
    add_body_forces();
    particle_particle_contacts();
    boundary_contacts(plate, lead_s, load_weight, loads);
    accounts_.account_level(p_, alike_, estimate_, settling_damping_, dt_, pairs_, boundaries_);
    ++stats_.steps;
    timings_.contacts_s += seconds_since(start);
  }

  void
  DemModel::update_neighbours()
  {
    if (!neighbours_.needs_rebuild(p_))
      return;
    drop_lost_particles();
    neighbours_.build(p_, 2 * radius_ + skin_, skin_); // radius_: the largest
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
            accounts_.book_lost_particle(p_, i);
            continue;
          }
        boundaries_.move_particle(i, kept);
        if (kept != i)
          p_.move(i, kept);
        new_index[i] = static_cast<int>(kept++);
      }
    if (kept == n)
      return;
    p_.resize(kept);
    boundaries_.keep_particles(kept);
    neighbours_.renumber(new_index);
  }

  void
  DemModel::estimate_velocities()
  {
    // The force arrays still hold F^{n-1}: v^n ~ v^{n-1/2} + dt/2 F^{n-1}/m.
    const std::size_t   n = p_.size();
    ParticleVelocities &e = estimate_;
    e.resize(n);
    const double half_dt = 0.5 * dt_;
    with_mass_and_inertia([&](const auto mass, const auto inertia) {
      parallel::for_blocks(n, dem_blocks::particles, [&](std::size_t begin, std::size_t end) {
#pragma omp simd
        for (std::size_t i = begin; i < end; ++i)
          {
            const double a = half_dt / mass[i], b = half_dt / inertia[i];
            e.vx[i] = p_.vx[i] + a * p_.fx[i], e.vy[i] = p_.vy[i] + a * p_.fy[i],
            e.vz[i] = p_.vz[i] + a * p_.fz[i];
            e.wx[i] = p_.wx[i] + b * p_.tx[i], e.wy[i] = p_.wy[i] + b * p_.ty[i],
            e.wz[i] = p_.wz[i] + b * p_.tz[i];
          }
      });
    });
  }

  void
  DemModel::add_body_forces()
  {
    // Gravity, and the settling drag on the estimated velocity and spin.
    const std::size_t n = p_.size();
    const double      g = gravity_, rate = settling_damping_;
    with_mass_and_inertia([&](const auto mass, const auto inertia) {
      parallel::for_blocks(n, dem_blocks::particles, [&](std::size_t begin, std::size_t end) {
#pragma omp simd
        for (std::size_t i = begin; i < end; ++i)
          {
            const double drag = rate * mass[i], spin_drag = rate * inertia[i];
            p_.fx[i] = -drag * estimate_.vx[i];
            p_.fy[i] = -drag * estimate_.vy[i];
            p_.fz[i] = -drag * estimate_.vz[i] - mass[i] * g;
            p_.tx[i] = -spin_drag * estimate_.wx[i];
            p_.ty[i] = -spin_drag * estimate_.wy[i];
            p_.tz[i] = -spin_drag * estimate_.wz[i];
          }
      });
    });
  }

  void
  DemModel::particle_particle_contacts()
  {
    pairs_.find_touching(neighbours_, p_, accounts_);
    pairs_.compute_forces(neighbours_, p_, estimate_, stats_, dt_);
    pairs_.apply_forces(neighbours_, p_);
    const ContactBatch &b     = pairs_.batch();
    const long          count = static_cast<long>(b.size);
    accounts_.set_pair_contact_energy_J(b.elastic_energy_J);
    stats_.particle_particle += static_cast<double>(count);
    stats_.max_particle_particle = std::max(stats_.max_particle_particle, count);
    stats_.max_overlap_m         = std::max(stats_.max_overlap_m, b.max_overlap_m);
  }

  void
  DemModel::boundary_contacts(const PlateModel &plate,
                              const double      lead_s,
                              const double      load_weight,
                              PlateLoads       &loads)
  {
    // The contacts, floor and lid first, walls after: their order in the batch is that of
    // the plate's loads.
    boundaries_.begin_step(p_);
    floor_.find_contacts(plate, lead_s, p_, boundaries_, timings_);
    if (container_.present)
      walls_.find_contacts(plate, lead_s, p_, boundaries_, stats_, timings_);
    boundaries_.gather_kinematics(estimate_, stats_);
    boundaries_.end_released(accounts_, dt_);
    boundaries_.compute_forces(dt_);
    boundaries_.apply_forces(p_);
    floor_.load_plate(boundaries_, p_, load_weight, loads);
    walls_.load_plate(boundaries_, load_weight, loads);
    accounts_.book_surface_work(boundaries_, dt_);
    const ContactBatch &b = boundaries_.batch();
    accounts_.add_boundary_contact_energy_J(b.elastic_energy_J);
    const long floor_contacts = floor_.floor_contact_count();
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
    const double      dt    = dt_;
    double *__restrict x = p_.x.data(), *__restrict y = p_.y.data(), *__restrict z = p_.z.data();
    double *__restrict vx = p_.vx.data(), *__restrict vy = p_.vy.data(),
                       *__restrict vz = p_.vz.data();
    double *__restrict wx = p_.wx.data(), *__restrict wy = p_.wy.data(),
                       *__restrict wz = p_.wz.data();
    const double *__restrict fx = p_.fx.data(), *__restrict fy = p_.fy.data(),
                             *__restrict fz = p_.fz.data();
    const double *__restrict tx = p_.tx.data(), *__restrict ty = p_.ty.data(),
                             *__restrict tz = p_.tz.data();
    with_mass_and_inertia([&](const auto mass, const auto inertia) {
      parallel::for_blocks(n, dem_blocks::particles, [&](std::size_t begin, std::size_t end) {
#pragma omp simd
        for (std::size_t i = begin; i < end; ++i)
          {
            const double inv_m = 1.0 / mass[i], inv_i = 1.0 / inertia[i];
            vx[i] += dt * fx[i] * inv_m, vy[i] += dt * fy[i] * inv_m, vz[i] += dt * fz[i] * inv_m;
            wx[i] += dt * tx[i] * inv_i, wy[i] += dt * ty[i] * inv_i, wz[i] += dt * tz[i] * inv_i;
            x[i] += dt * vx[i], y[i] += dt * vy[i], z[i] += dt * vz[i];
          }
      });
    });
    accounts_.book_kick();
    timings_.integration_s += seconds_since(start);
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
    binary::write(out, dt_);
    binary::write(out, settling_damping_);
    binary::write(out, stats_);
    binary::write(out, timings_);
    binary::write_vector(out, p_.id);
    for (const std::vector<double> *a : p_.all_doubles())
      binary::write_vector(out, *a);
    neighbours_.save_state(out);
    boundaries_.save_state(out);
    accounts_.save_state(out);
    floor_.save_state(out);
    walls_.save_state(out);
  }

  void
  DemModel::load_state(std::istream &in)
  {
    binary::expect_tag(in, "dem");
    dt_               = binary::read<double>(in);
    settling_damping_ = binary::read<double>(in);
    stats_            = binary::read<ContactStatistics>(in);
    timings_          = binary::read<DemTimings>(in);
    binary::read_vector(in, p_.id);
    for (std::vector<double> *a : p_.all_doubles())
      binary::read_vector(in, *a);
    neighbours_.load_state(in);
    boundaries_.load_state(in);
    accounts_.load_state(in, boundaries_.record_count());
    floor_.load_state(in, p_.size());
    walls_.load_state(in);
  }
} // namespace graindamp
