#include "src/dem/wall_contacts.h"

#include "src/base/stopwatch.h"
#include "src/dem/dem_blocks.h"

#include <algorithm>

namespace graindamp
{
  using stopwatch::seconds_since;

  WallContacts::WallContacts(const ContainerGeometry &container)
    : container_(container)
  {}

  void
  WallContacts::find_contacts(const PlateModel     &plate,
                              const double          lead_s,
                              const ParticleArrays &p,
                              BoundaryContacts     &contacts,
                              ContactStatistics    &statistics,
                              DemTimings           &timings)
  {
    const ContainerGeometry &c = container_;
    first_contact_             = contacts.batch().size;
    // The particles that touch a wall, block by block in the order of the particles.
    parallel::collect_blocks(
      p.size(),
      dem_blocks::particles,
      touches_,
      [&](std::size_t begin, std::size_t end, std::vector<WallTouch> &found) {
        for (std::size_t i = begin; i < end; ++i)
          {
            const double x = p.x[i], y = p.y[i], r = p.radius[i];
            const double to_x_min = r - (x - c.x_min_m), to_x_max = r - (c.x_max_m - x);
            const double to_y_min = r - (y - c.y_min_m), to_y_max = r - (c.y_max_m - y);
            if (std::max(std::max(to_x_min, to_x_max), std::max(to_y_min, to_y_max)) <= 0)
              continue;
            if (to_x_min > 0)
              found.push_back({{i, BoundaryContacts::wall_x_min, 1, 0, to_x_min}, {c.x_min_m, y}});
            if (to_x_max > 0)
              found.push_back({{i, BoundaryContacts::wall_x_max, -1, 0, to_x_max}, {c.x_max_m, y}});
            if (to_y_min > 0)
              found.push_back({{i, BoundaryContacts::wall_y_min, 0, 1, to_y_min}, {x, c.y_min_m}});
            if (to_y_max > 0)
              found.push_back({{i, BoundaryContacts::wall_y_max, 0, -1, to_y_max}, {x, c.y_max_m}});
          }
      });
    walls_.resize(touches_.size()), foot_points_.resize(touches_.size());
    for (std::size_t k = 0; k < touches_.size(); ++k)
      walls_[k] = touches_[k].contact, foot_points_[k] = touches_[k].foot;
    if (walls_.empty())
      return;
    const auto sampling = stopwatch::now();
    plate.locate(foot_points_, foot_located_);
    plate.surface(foot_located_, lead_s, foot_states_);
    timings.coupling_s += seconds_since(sampling);
    timings.plate_calls_s += seconds_since(sampling);
    for (std::size_t k = 0; k < walls_.size(); ++k)
      contacts.push(walls_[k].i,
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
                    foot_states_[k].velocity_m_s);
    const std::size_t count = walls_.size();
    statistics.particle_wall += static_cast<double>(count);
    statistics.max_particle_wall = std::max(statistics.max_particle_wall, static_cast<long>(count));
  }

  void
  WallContacts::load_plate(const BoundaryContacts &contacts,
                           const double            load_weight,
                           PlateLoads             &loads) const
  {
    const ContactBatch &b = contacts.batch();
    for (std::size_t m = 0; m < walls_.size(); ++m)
      {
        const double force = -b.fz[first_contact_ + m] * load_weight;
        loads.add(foot_located_, m, force, LoadSource::contact);
      }
  }

  void
  WallContacts::save_state(std::ostream &out) const
  {
    foot_located_.save_state(out);
  }

  void
  WallContacts::load_state(std::istream &in)
  {
    foot_located_.load_state(in);
  }
} // namespace graindamp
