#include "src/dem/particle_arrangement.h"

#include "src/base/csv_table.h"
#include "src/base/errors.h"
#include "src/base/text.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>
#include <unordered_map>

namespace graindamp
{
  namespace
  {
    // The highest a particle may start above the plate without a container (m).
    constexpr double highest_start_without_lid_m = 100;

    // The box the particle centres may occupy, widened by nothing (centres must stay one
    // radius inside it).
    struct Region
    {
      double x0, x1, y0, y1, z0, z1; // z1 may be infinite (no lid)
    };

    Region
    region_of(const PlateDescription &plate, const ContainerGeometry &c)
    {
      const double top = 0.5 * plate.thickness_m;
      if (c.present)
        return {c.x_min_m, c.x_max_m, c.y_min_m, c.y_max_m, top, top + c.height_m};
      return {0, plate.length_x_m, 0, plate.length_y_m, top, INFINITY};
    }

    // A hash grid of cell size 2 r_max for overlap queries while placing particles of
    // radii up to r_max; `shrink` is taken off every sum of radii (an overlap allowed).
    class OccupancyGrid
    {
    public:
      OccupancyGrid(const double largest_radius, const double shrink = 0)
        : cell_(2 * largest_radius)
        , shrink_(shrink)
      {}
      // The first particle closer than r_p + r_k to p (of radius r_p), or -1.
      long
      overlapping(const Vec3                &p,
                  const double               r_p,
                  const std::vector<Vec3>   &all,
                  const std::vector<double> &radii) const
      {
        const long cx = key(p.x), cy = key(p.y), cz = key(p.z);
        for (long dx = -1; dx <= 1; ++dx)
          for (long dy = -1; dy <= 1; ++dy)
            for (long dz = -1; dz <= 1; ++dz)
              {
                const auto it = cells_.find(hash(cx + dx, cy + dy, cz + dz));
                if (it == cells_.end())
                  continue;
                for (const long k : it->second)
                  {
                    const double ex = p.x - all[k].x, ey = p.y - all[k].y, ez = p.z - all[k].z;
                    const double touch = r_p + radii[k] - shrink_;
                    if (ex * ex + ey * ey + ez * ez < touch * touch * (1 - 1e-12))
                      return k;
                  }
              }
        return -1;
      }
      void
      insert(const Vec3 &p, const long index)
      {
        cells_[hash(key(p.x), key(p.y), key(p.z))].push_back(index);
      }

    private:
      // Held within +-1e15 cells: the conversion of a larger one to long is undefined (a
      // radius of 1e-60 m over a 0.5 m plate); far cells then share a key, and the distances
      // are still checked exactly.
      long
      key(const double x) const
      {
        return static_cast<long>(std::clamp(std::floor(x / cell_), -1e15, 1e15));
      }
      // In unsigned arithmetic, which wraps where signed arithmetic would overflow.
      static long
      hash(const long i, const long j, const long k)
      {
        return static_cast<long>((static_cast<unsigned long>(i) * 73856093UL) ^
                                 (static_cast<unsigned long>(j) * 19349663UL) ^
                                 (static_cast<unsigned long>(k) * 83492791UL));
      }
      double                                      cell_, shrink_;
      std::unordered_map<long, std::vector<long>> cells_;
    };

    // Horizontal jitter in [-1, 1] x amplitude, reproducible from the seed.
    void
    jitter(std::vector<Vec3> &sites,
           const double       amplitude,
           const Region      &region,
           const double       radius,
           const long         seed)
    {
      if (amplitude <= 0)
        return;
      std::mt19937_64                        random(static_cast<unsigned long>(seed));
      std::uniform_real_distribution<double> unit(-1, 1);
      for (auto &s : sites)
        {
          s.x = std::clamp(s.x + amplitude * unit(random), region.x0 + radius, region.x1 - radius);
          s.y = std::clamp(s.y + amplitude * unit(random), region.y0 + radius, region.y1 - radius);
        }
    }

    // Lattice sites of n particles of radii up to r; `pitch` receives the smallest
    // horizontal distance between sites.
    std::vector<Vec3>
    lattice(const ParticleParameters &p,
            const double              r,
            const long                n,
            const Region             &region,
            const bool                has_lid,
            double                   &pitch)
    {
      const double      sx = region.x1 - region.x0, sy = region.y1 - region.y0;
      std::vector<Vec3> sites;
      if (p.lattice_spacing_m > 0)
        {
          // Rows at the given pitch, centred, layers from the floor up.
          const double s = p.lattice_spacing_m;
          pitch          = s;
          if (s < 2 * r)
            throw InputError("Particles/Lattice spacing",
                             format_display(s),
                             "0 (automatic) or at least 2 r = " + format_display(2 * r) +
                               " m, so that lattice sites do not overlap");
          const long nx = std::max(0L, static_cast<long>(std::floor((sx - 2 * r) / s + 1e-9)) + 1);
          const long ny = std::max(0L, static_cast<long>(std::floor((sy - 2 * r) / s + 1e-9)) + 1);
          const long nz = has_lid ? std::max(0L,
                                             static_cast<long>(std::floor(
                                               (region.z1 - region.z0 - 0.5 * s - r) / s + 1e-9)) +
                                               1) :
                                    n;
          if (nx * ny * nz < n || sx < 2 * r || sy < 2 * r)
            throw InputError("Particles/Count",
                             std::to_string(n),
                             "at most " + std::to_string(std::max(0L, nx * ny * nz)) +
                               " particles: the lattice at Particles/Lattice spacing = " +
                               format_display(s) + " m has " + std::to_string(nx) + " x " +
                               std::to_string(ny) + " x " + std::to_string(nz) + " sites");
          const double x0 = 0.5 * (region.x0 + region.x1) - 0.5 * (nx - 1) * s;
          const double y0 = 0.5 * (region.y0 + region.y1) - 0.5 * (ny - 1) * s;
          for (long k = 0; k < n; ++k)
            sites.push_back({x0 + (k % nx) * s,
                             y0 + ((k / nx) % ny) * s,
                             region.z0 + 0.5 * s + (k / (nx * ny)) * s});
          return sites;
        }
      // Automatic: the fewest layers (pitch 2.2 r) whose sites, spread evenly over the
      // floor with at least 2.2 r between centres, hold all particles.
      const double min_pitch = 2.2 * r;
      for (long layers = 1;; ++layers)
        {
          const double z_top = region.z0 + 1.1 * r + (layers - 1) * min_pitch;
          if (z_top + r > region.z1)
            {
              const long per_layer = static_cast<long>(std::floor(sx / min_pitch)) *
                                     static_cast<long>(std::floor(sy / min_pitch));
              throw InputError("Particles/Count",
                               std::to_string(n),
                               "at most " + std::to_string(per_layer * (layers - 1)) +
                                 " particles in the container (" + std::to_string(layers - 1) +
                                 " layers of " + std::to_string(per_layer) + ")");
            }
          const long per_layer = (n + layers - 1) / layers;
          const long nx =
            std::max(1L, static_cast<long>(std::ceil(std::sqrt(per_layer * sx / sy))));
          const long   ny = (per_layer + nx - 1) / nx;
          const double dx = sx / nx, dy = sy / ny;
          if (dx < min_pitch || dy < min_pitch)
            continue;
          pitch = std::min(dx, dy);
          for (long k = 0; k < n; ++k)
            {
              const long in_layer = k % per_layer, layer = k / per_layer;
              sites.push_back({region.x0 + (in_layer % nx + 0.5) * dx,
                               region.y0 + (in_layer / nx + 0.5) * dy,
                               region.z0 + 1.1 * r + layer * min_pitch});
            }
          return sites;
        }
    }

    // Particles of the given radii placed at random without overlap, the largest first.
    std::vector<Vec3>
    random_packing(const ParticleParameters  &p,
                   const std::vector<double> &radii,
                   Region                     region,
                   const bool                 has_lid)
    {
      const long   n     = static_cast<long>(radii.size());
      const double r_max = radii.empty() ? 0 : *std::max_element(radii.begin(), radii.end());
      if (!has_lid)
        {
          // A layer just thick enough for a volume fraction of 0.3, at least one particle high.
          double volume = 0;
          for (const double r : radii)
            volume += 4.0 / 3.0 * M_PI * r * r * r;
          const double area = (region.x1 - region.x0) * (region.y1 - region.y0);
          region.z1         = region.z0 + std::max(2.2 * r_max, volume / (0.3 * area));
        }
      if (region.x1 - region.x0 < 2 * r_max || region.y1 - region.y0 < 2 * r_max ||
          region.z1 - region.z0 < 2 * r_max)
        throw InputError("Particles/Radius",
                         format_display(r_max),
                         "a radius whose particle fits in the container");
      std::vector<std::size_t> order(radii.size());
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return radii[a] > radii[b];
      });
      std::mt19937_64     random(static_cast<unsigned long>(p.seed));
      OccupancyGrid       grid(r_max);
      std::vector<Vec3>   sites(radii.size());
      std::vector<Vec3>   placed_sites;
      std::vector<double> placed_radii;
      for (long m = 0; m < n; ++m)
        {
          const std::size_t                      k = order[static_cast<std::size_t>(m)];
          const double                           r = radii[k];
          std::uniform_real_distribution<double> ux(region.x0 + r, region.x1 - r),
            uy(region.y0 + r, region.y1 - r), uz(region.z0 + r, region.z1 - r);
          bool placed = false;
          for (int attempt = 0; attempt < 2000 && !placed; ++attempt)
            {
              const Vec3 candidate{ux(random), uy(random), uz(random)};
              if (grid.overlapping(candidate, r, placed_sites, placed_radii) < 0)
                {
                  grid.insert(candidate, static_cast<long>(placed_sites.size()));
                  placed_sites.push_back(candidate), placed_radii.push_back(r);
                  sites[k] = candidate;
                  placed   = true;
                }
            }
          if (!placed)
            throw InputError("Particles/Count",
                             std::to_string(n),
                             "at most about " + std::to_string(m) +
                               " particles for Particles/Arrangement = random here (random "
                               "placement stalls near a volume fraction of 0.35); use lattice");
        }
      return sites;
    }

    // The rows of a particles.csv snapshot at Particles/Arrangement time (its last time by
    // default); every row of a file without a time_s column.
    std::vector<std::size_t>
    snapshot_rows(const CsvTable &table, const ParticleParameters &p)
    {
      const std::string        parameter = "Particles/Arrangement time";
      std::vector<std::size_t> rows;
      if (!table.has("time_s"))
        {
          if (p.arrangement_time != "last")
            throw InputError(parameter,
                             p.arrangement_time,
                             "last: " + p.arrangement + " has no time_s column");
          for (std::size_t k = 0; k < table.rows(); ++k)
            rows.push_back(k);
          return rows;
        }
      const std::vector<double> &times = table.column("time_s");
      const auto [first, last]         = std::minmax_element(times.begin(), times.end());
      double wanted                    = *last;
      if (p.arrangement_time != "last" && !parse_double(p.arrangement_time, wanted))
        throw InputError(parameter, p.arrangement_time, "last, or a time in seconds");
      double nearest = times[0];
      for (const double t : times)
        if (std::abs(t - wanted) < std::abs(nearest - wanted))
          nearest = t;
      if (std::abs(nearest - wanted) > 1e-9 * std::max(1.0, std::abs(wanted)))
        throw InputError(parameter,
                         p.arrangement_time,
                         "last, or one of the times of " + p.arrangement + " (from " +
                           format_display(*first) + " to " + format_display(*last) + " s)");
      for (std::size_t k = 0; k < table.rows(); ++k)
        if (times[k] == nearest)
          rows.push_back(k);
      return rows;
    }

    // A column of the chosen rows as vectors (x, y, z of the named columns; a missing
    // column is 0); empty if none of the three is in the file.
    std::vector<Vec3>
    vectors(const CsvTable                   &table,
            const std::vector<std::size_t>   &rows,
            const std::array<std::string, 3> &names)
    {
      std::vector<Vec3> v;
      if (!table.has(names[0]) && !table.has(names[1]) && !table.has(names[2]))
        return v;
      auto value = [&](const int d, const std::size_t k) {
        return table.has(names[d]) ? table.column(names[d])[k] : 0.0;
      };
      for (const std::size_t k : rows)
        v.push_back({value(0, k), value(1, k), value(2, k)});
      return v;
    }

    // The parameter path of species a (0-based): Particles, Particles/Species 2, ...
    std::string
    species_path(const std::size_t a)
    {
      return a == 0 ? std::string("Particles") : "Particles/Species " + std::to_string(a + 1);
    }

    // Each particle's species and radius from the file's species and radius_m columns, the
    // counts checked against the species' (Particles/Count 0: the file's).
    void
    csv_species_and_radii(const CsvTable                 &table,
                          const std::vector<std::size_t> &rows,
                          const ParticleParameters       &p,
                          ParticleStart                  &start)
    {
      const std::string                    parameter = "Particles/Arrangement";
      const std::vector<SpeciesParameters> all       = p.species();
      if (all.size() > 1 && !table.has("species"))
        throw InputError(parameter,
                         p.arrangement,
                         "a file with a species column (the scene has " +
                           std::to_string(all.size()) + " species)");
      std::vector<long> counts(all.size(), 0);
      for (const std::size_t k : rows)
        {
          const double number = table.has("species") ? table.column("species")[k] : 1;
          if (!(number >= 1 && number <= static_cast<double>(all.size())) ||
              number != std::floor(number))
            throw InputError(parameter,
                             p.arrangement,
                             "species 1 to " + std::to_string(all.size()) + ", but data row " +
                               std::to_string(k + 1) + " has species " + format_display(number));
          const std::size_t        a = static_cast<std::size_t>(number) - 1;
          const SpeciesParameters &s = all[a];
          double                   r = s.radius_m;
          if (table.has("radius_m"))
            r = table.column("radius_m")[k];
          else if (s.size.varies())
            throw InputError(parameter,
                             p.arrangement,
                             "a file with a radius_m column (the sizes of " + species_path(a) +
                               " vary)");
          const bool one_size = !s.size.varies();
          if (one_size ? std::abs(r - s.radius_m) > 1e-9 * s.radius_m :
                         !(r >= s.smallest_radius_m() * (1 - 1e-9) &&
                           r <= s.largest_radius_m() * (1 + 1e-9)))
            throw InputError(parameter,
                             p.arrangement,
                             "particles of " + species_path(a) + "'s sizes (" +
                               (one_size ? "Radius = " + format_display(s.radius_m) + " m" :
                                           "from " + format_display(s.smallest_radius_m()) +
                                             " to " + format_display(s.largest_radius_m()) + " m") +
                               "), but data row " + std::to_string(k + 1) +
                               " has radius_m = " + format_display(r));
          start.species.push_back(static_cast<int>(a));
          start.radii.push_back(r);
          ++counts[a];
        }
      for (std::size_t a = 0; a < all.size(); ++a)
        if (!(a == 0 && all[a].count == 0) && all[a].count != counts[a])
          throw InputError(species_path(a) + "/Count",
                           std::to_string(all[a].count),
                           std::string(a == 0 ? "0 or " : "") + "the number of particles of " +
                             (all.size() > 1 ? "species " + std::to_string(a + 1) + " in " : "") +
                             p.arrangement + " (" + std::to_string(counts[a]) + ")");
    }

    ParticleStart
    from_csv(const ParticleParameters &p, const std::string &scene_folder)
    {
      const std::string              parameter = "Particles/Arrangement";
      const CsvTable                 table     = read_csv_with_header(p.arrangement,
                                                  scene_folder,
                                                  parameter,
                                                  {"x_m", "y_m", "z_m"},
                                                  {"time_s",
                                                                       "id",
                                                                       "species",
                                                                       "radius_m",
                                                                       "vx_m_s",
                                                                       "vy_m_s",
                                                                       "vz_m_s",
                                                                       "wx_rad_s",
                                                                       "wy_rad_s",
                                                                       "wz_rad_s"});
      const std::vector<std::size_t> rows      = snapshot_rows(table, p);
      ParticleStart                  start;
      csv_species_and_radii(table, rows, p, start);
      start.positions  = vectors(table, rows, {"x_m", "y_m", "z_m"});
      start.velocities = vectors(table, rows, {"vx_m_s", "vy_m_s", "vz_m_s"});
      start.spins      = vectors(table, rows, {"wx_rad_s", "wy_rad_s", "wz_rad_s"});
      return start;
    }

    // Each particle's species and radius for a lattice or a random packing: every species'
    // count, its radii drawn from its distribution; mixed in an order shuffled with the
    // seed where the particles are not all alike.
    void
    draw_species_and_radii(const ParticleParameters &p, ParticleStart &start)
    {
      const std::vector<SpeciesParameters> all = p.species();
      for (std::size_t a = 0; a < all.size(); ++a)
        {
          const std::vector<double> radii =
            all[a].sample_radii(all[a].count, p.seed, static_cast<long>(a));
          start.radii.insert(start.radii.end(), radii.begin(), radii.end());
          start.species.insert(start.species.end(), radii.size(), static_cast<int>(a));
        }
      if (!p.mixed())
        return;
      std::vector<std::size_t> order(start.radii.size());
      std::iota(order.begin(), order.end(), 0);
      std::mt19937_64 random(static_cast<unsigned long>(p.seed) + 7919);
      std::shuffle(order.begin(), order.end(), random);
      const ParticleStart drawn = start;
      for (std::size_t m = 0; m < order.size(); ++m)
        start.radii[m] = drawn.radii[order[m]], start.species[m] = drawn.species[order[m]];
    }

    // A species whose largest particle does not fit the region, or a bed whose particles
    // fill more of the container than a random close packing (0.64) can: an input error
    // naming the size distribution.
    void
    check_bed_fits(const ParticleParameters &p, const Region &region, const bool has_lid)
    {
      const std::vector<SpeciesParameters> all = p.species();
      const double width = std::min(region.x1 - region.x0, region.y1 - region.y0);
      const double room  = has_lid ? std::min(width, region.z1 - region.z0) : width;
      double       solid = 0;
      for (std::size_t a = 0; a < all.size(); ++a)
        {
          const SpeciesParameters &s = all[a];
          const std::string        size =
            species_path(a) + (s.size.varies() ? "/Size/Distribution" : "/Radius");
          const std::string value = s.size.varies() ? s.size.kind : format_number(s.radius_m);
          if (s.count > 0 && 2 * s.largest_radius_m() > room)
            throw InputError(size,
                             value,
                             "sizes whose largest particle (r = " +
                               format_display(s.largest_radius_m()) + " m) fits the container (" +
                               format_display(room) + " m across)");
          const double r_mean3 =
            0.5 * (std::pow(s.smallest_radius_m(), 3) + std::pow(s.largest_radius_m(), 3));
          solid += static_cast<double>(s.count) * 4.0 / 3.0 * M_PI * r_mean3;
        }
      const double volume =
        (region.x1 - region.x0) * (region.y1 - region.y0) * (region.z1 - region.z0);
      if (has_lid && p.mixed() && solid > 0.64 * volume)
        throw InputError("Particles/Count",
                         std::to_string(p.total_count()),
                         "a bed that fits the container: its particles' volume (about " +
                           format_display(solid) + " m^3 by their size distributions) is " +
                           "above 0.64 of the container's " + format_display(volume) +
                           " m^3, the most a random packing holds");
    }
  } // namespace

  void
  check_arrangement(const std::vector<Vec3>   &sites,
                    const std::vector<double> &radii,
                    const PlateDescription    &plate,
                    const ContainerGeometry   &container,
                    const std::string         &parameter,
                    const std::string         &value,
                    const double               allowed_overlap_m)
  {
    auto name = [](const std::size_t k) {
      return "particle " + std::to_string(k) + " (data row " + std::to_string(k + 1) +
             " of a CSV file)";
    };
    Region region = region_of(plate, container);
    // Without a lid, as high as the tallest container (Container/Height's limit): a particle
    // that falls from z hits at sqrt(2 g z), which sets the contact time t_c and with it the
    // time step; an unbounded z would drive the step towards 0.
    if (!container.present)
      region.z1 = region.z0 + highest_start_without_lid_m;
    double r_max = 0;
    for (std::size_t k = 0; k < sites.size(); ++k)
      {
        const Vec3  &s         = sites[k];
        const double r         = radii[k];
        const double tolerance = std::max(1e-9 * r, allowed_overlap_m);
        r_max                  = std::max(r_max, r);
        const bool inside = s.x >= region.x0 + r - tolerance && s.x <= region.x1 - r + tolerance &&
                            s.y >= region.y0 + r - tolerance && s.y <= region.y1 - r + tolerance &&
                            s.z >= region.z0 + r - tolerance && s.z <= region.z1 - r + tolerance;
        if (!inside)
          throw InputError(parameter,
                           value,
                           std::string("particles whose spheres lie ") +
                             (container.present ? "inside the container" : "above the plate") +
                             ", x in [" + format_display(region.x0 + r) + ", " +
                             format_display(region.x1 - r) + "], y in [" +
                             format_display(region.y0 + r) + ", " + format_display(region.y1 - r) +
                             "], z in [" + format_display(region.z0 + r) + ", " +
                             format_display(region.z1 - r) + "] (r = " + format_display(r) +
                             " m), but " + name(k) + " is at (" + format_display(s.x) + ", " +
                             format_display(s.y) + ", " + format_display(s.z) + ") m");
      }
    // Closer than r_k + r_other less the overlap allowed.
    OccupancyGrid grid(r_max, allowed_overlap_m);
    for (std::size_t k = 0; k < sites.size(); ++k)
      {
        const long other = grid.overlapping(sites[k], radii[k], sites, radii);
        if (other >= 0)
          {
            const double d = std::sqrt(std::pow(sites[k].x - sites[other].x, 2) +
                                       std::pow(sites[k].y - sites[other].y, 2) +
                                       std::pow(sites[k].z - sites[other].z, 2));
            throw InputError(parameter,
                             value,
                             "particles that do not overlap (centres at least r_1 + r_2 - " +
                               format_display(allowed_overlap_m) + " m apart), but " + name(other) +
                               " and " + name(k) + " are " + format_display(d) + " m apart (r " +
                               format_display(radii[other]) + " and " + format_display(radii[k]) +
                               " m)");
          }
        grid.insert(sites[k], static_cast<long>(k));
      }
  }

  ParticleStart
  start_particles(const ParticleParameters &p,
                  const PlateDescription   &plate,
                  const ContainerGeometry  &container,
                  const std::string        &scene_folder)
  {
    const Region  region = region_of(plate, container);
    ParticleStart start;
    double        allowed_overlap_m = 0;
    if (p.arrangement == "lattice" || p.arrangement == "random")
      {
        check_bed_fits(p, region, container.present);
        draw_species_and_radii(p, start);
      }
    const double r_max =
      start.radii.empty() ? p.radius_m : *std::max_element(start.radii.begin(), start.radii.end());
    if (p.arrangement == "lattice")
      {
        double pitch    = 0;
        start.positions = lattice(p, r_max, p.total_count(), region, container.present, pitch);
        // Each site moves by at most a fraction of half the free gap between neighbours.
        jitter(
          start.positions, p.lattice_jitter * 0.5 * (pitch - 2 * r_max), region, r_max, p.seed);
      }
    else if (p.arrangement == "random")
      start.positions = random_packing(p, start.radii, region, container.present);
    else
      {
        start = from_csv(p, scene_folder);
        // A settled bed's contacts overlap (a particles.csv snapshot of one).
        allowed_overlap_m = settled_overlap_fraction * p.smallest_radius_of_all_m();
      }
    check_arrangement(start.positions,
                      start.radii,
                      plate,
                      container,
                      "Particles/Arrangement",
                      p.arrangement,
                      allowed_overlap_m);
    return start;
  }

  std::vector<Vec3>
  arrange_particles(const ParticleParameters &p,
                    const PlateDescription   &plate,
                    const ContainerGeometry  &container,
                    const std::string        &scene_folder)
  {
    return start_particles(p, plate, container, scene_folder).positions;
  }
} // namespace graindamp
