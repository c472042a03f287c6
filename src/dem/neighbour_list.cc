#include "src/dem/neighbour_list.h"

#include "src/base/binary_io.h"
#include "src/dem/dem_blocks.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graindamp
{
  void
  NeighbourList::build(const ParticleArrays &p, const double cutoff, const double skin)
  {
    const int n = static_cast<int>(p.size());
    ++builds_;
    half_skin2_ = 0.25 * skin * skin;
    x0_ = p.x, y0_ = p.y, z0_ = p.z;

    // Keep the old list to carry the history of persisting pairs over.
    NeighbourList old;
    old.start.swap(start), old.partner.swap(partner);
    old.history.swap(history), old.touching.swap(touching);
    old.torque_history.swap(torque_history);
    start.assign(n + 1, 0);
    if (n == 0)
      {
        index_incoming();
        return;
      }
    size_cells(p, cutoff);
    sort_into_cells(p);
    list_pairs(p, cutoff);
    carry_history(old);
    index_incoming();
  }

  void
  NeighbourList::index_incoming()
  {
    // A counting sort of the slots by partner, in ascending slot order.
    const std::size_t n = start.empty() ? 0 : start.size() - 1;
    incoming_start.assign(n + 1, 0);
    for (const int j : partner)
      ++incoming_start[j + 1];
    for (std::size_t i = 0; i < n; ++i)
      incoming_start[i + 1] += incoming_start[i];
    incoming_slot.resize(partner.size());
    std::vector<int> fill(incoming_start.begin(), incoming_start.begin() + n);
    for (std::size_t s = 0; s < partner.size(); ++s)
      incoming_slot[fill[partner[s]]++] = static_cast<int>(s);
  }

  void
  NeighbourList::size_cells(const ParticleArrays &p, const double cutoff)
  {
    // Cells over the particles' bounding box, at most ~4 per particle.
    const int n = static_cast<int>(p.size());
    for (int d = 0; d < 3; ++d)
      cells_.lo[d] = std::numeric_limits<double>::max();
    double hi[3] = {-cells_.lo[0], -cells_.lo[1], -cells_.lo[2]};
    for (int i = 0; i < n; ++i)
      {
        const double c[3] = {p.x[i], p.y[i], p.z[i]};
        for (int d = 0; d < 3; ++d)
          cells_.lo[d] = std::min(cells_.lo[d], c[d]), hi[d] = std::max(hi[d], c[d]);
      }
    cells_.side      = cutoff;
    auto count_cells = [&] {
      long total = 1;
      for (int d = 0; d < 3; ++d)
        {
          cells_.dims[d] = std::max(1, static_cast<int>((hi[d] - cells_.lo[d]) / cells_.side) + 1);
          total *= cells_.dims[d];
        }
      return total;
    };
    while (count_cells() > 4L * n + 64)
      cells_.side *= 1.5;
  }

  void
  NeighbourList::CellGrid::cell_of(const ParticleArrays &p, const int i, int c[3]) const
  {
    const double r[3] = {p.x[i], p.y[i], p.z[i]};
    for (int d = 0; d < 3; ++d)
      c[d] = std::min(dims[d] - 1, static_cast<int>((r[d] - lo[d]) / side));
  }

  void
  NeighbourList::sort_into_cells(const ParticleArrays &p)
  {
    // Counting sort of the particles into cells.
    const int  n     = static_cast<int>(p.size());
    const long cells = cells_.count();
    cell_start_.assign(cells + 1, 0);
    cell_particles_.resize(n);
    home_cell_.resize(n);
    for (int i = 0; i < n; ++i)
      {
        int c[3];
        cells_.cell_of(p, i, c);
        home_cell_[i] = cells_.index_of(c);
        ++cell_start_[home_cell_[i] + 1];
      }
    for (long c = 0; c < cells; ++c)
      cell_start_[c + 1] += cell_start_[c];
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (int i = 0; i < n; ++i)
      cell_particles_[fill[home_cell_[i]]++] = i;
  }

  void
  NeighbourList::list_pairs(const ParticleArrays &p, const double cutoff)
  {
    // Every partner j > i in the 27 cells around i's cell, closer than the cutoff; rows in
    // blocks, each block's rows after the last's. Each row's length goes to start[i + 1],
    // summed into the rows' starts afterwards.
    const std::size_t n = p.size();
    parallel::collect_blocks(n,
                             dem_blocks::rows,
                             partner,
                             [&](std::size_t begin, std::size_t end, std::vector<int> &found) {
                               for (std::size_t i = begin; i < end; ++i)
                                 {
                                   const std::size_t row_begin = found.size();
                                   list_row(p, static_cast<int>(i), cutoff, found);
                                   start[i + 1] = static_cast<int>(found.size() - row_begin);
                                 }
                             });
    for (std::size_t i = 0; i < n; ++i)
      start[i + 1] += start[i];
    partner.shrink_to_fit(); // collected by push_back: up to twice its size
  }

  void
  NeighbourList::list_row(const ParticleArrays &p,
                          const int             i,
                          const double          cutoff,
                          std::vector<int>     &found) const
  {
    const double cutoff2 = cutoff * cutoff;
    const int   *dims    = cells_.dims;
    int          c[3];
    cells_.cell_of(p, i, c);
    const std::size_t row_begin = found.size();
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          {
            const int nc[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
            if (nc[0] < 0 || nc[1] < 0 || nc[2] < 0 || nc[0] >= dims[0] || nc[1] >= dims[1] ||
                nc[2] >= dims[2])
              continue;
            const long k = cells_.index_of(nc);
            for (int s = cell_start_[k]; s < cell_start_[k + 1]; ++s)
              {
                const int j = cell_particles_[s];
                if (j <= i)
                  continue;
                const double ddx = p.x[i] - p.x[j], ddy = p.y[i] - p.y[j], ddz = p.z[i] - p.z[j];
                if (ddx * ddx + ddy * ddy + ddz * ddz < cutoff2)
                  found.push_back(j);
              }
          }
    // Ascending partners make the list independent of the cell layout.
    std::sort(found.begin() + row_begin, found.end());
  }

  void
  NeighbourList::carry_history(const NeighbourList &old)
  {
    // Both lists have ascending partners per particle: merge each row.
    history.assign(partner.size(), ContactHistory{0, 0, 0, 0});
    touching.assign(partner.size(), 0);
    if (keeps_torque_history)
      torque_history.assign(partner.size(), TorqueHistory{});
    const bool carry_torques =
      keeps_torque_history && old.torque_history.size() == old.partner.size();
    const std::size_t n = start.size() - 1;
    if (old.start.size() != start.size())
      return;
    parallel::for_blocks(n, dem_blocks::rows, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
        {
          int o = old.start[i];
          for (int s = start[i]; s < start[i + 1]; ++s)
            {
              while (o < old.start[i + 1] && old.partner[o] < partner[s])
                ++o;
              if (o < old.start[i + 1] && old.partner[o] == partner[s])
                {
                  history[s] = old.history[o], touching[s] = old.touching[o];
                  if (carry_torques)
                    torque_history[s] = old.torque_history[o];
                }
            }
        }
    });
  }

  void
  NeighbourList::save_state(std::ostream &out) const
  {
    binary::write_tag(out, "neighbours");
    binary::write_vector(out, start);
    binary::write_vector(out, partner);
    binary::write_vector(out, history);
    binary::write_vector(out, touching);
    if (keeps_torque_history)
      binary::write_vector(out, torque_history);
    binary::write_vector(out, x0_);
    binary::write_vector(out, y0_);
    binary::write_vector(out, z0_);
    binary::write(out, half_skin2_);
    binary::write(out, builds_);
  }

  void
  NeighbourList::load_state(std::istream &in)
  {
    binary::expect_tag(in, "neighbours");
    binary::read_vector(in, start);
    binary::read_vector(in, partner);
    binary::read_vector(in, history);
    binary::read_vector(in, touching);
    if (keeps_torque_history)
      binary::read_vector(in, torque_history);
    binary::read_vector(in, x0_);
    binary::read_vector(in, y0_);
    binary::read_vector(in, z0_);
    half_skin2_ = binary::read<double>(in);
    builds_     = binary::read<long>(in);
    index_incoming();
  }

  void
  NeighbourList::renumber(const std::vector<int> &new_index)
  {
    std::vector<int>            new_start{0}, new_partner;
    std::vector<ContactHistory> new_history;
    std::vector<unsigned char>  new_touching;
    std::vector<TorqueHistory>  new_torque_history;
    for (std::size_t i = 0; i + 1 < start.size(); ++i)
      {
        if (new_index[i] < 0)
          continue;
        for (int s = start[i]; s < start[i + 1]; ++s)
          if (new_index[partner[s]] >= 0)
            {
              new_partner.push_back(new_index[partner[s]]);
              new_history.push_back(history[s]);
              new_touching.push_back(touching[s]);
              if (keeps_torque_history)
                new_torque_history.push_back(torque_history[s]);
            }
        new_start.push_back(static_cast<int>(new_partner.size()));
      }
    start          = std::move(new_start);
    partner        = std::move(new_partner);
    history        = std::move(new_history);
    touching       = std::move(new_touching);
    torque_history = std::move(new_torque_history);
    index_incoming();
    x0_.clear(); // forces the next build
  }

  bool
  NeighbourList::needs_rebuild(const ParticleArrays &p) const
  {
    const std::size_t n = p.size();
    if (x0_.size() != n)
      return true;
    const auto block_max = [&](const std::size_t begin, const std::size_t end) {
      double max2 = 0;
#pragma omp simd reduction(max : max2)
      for (std::size_t i = begin; i < end; ++i)
        {
          const double dx = p.x[i] - x0_[i], dy = p.y[i] - y0_[i], dz = p.z[i] - z0_[i];
          max2 = std::max(max2, dx * dx + dy * dy + dz * dz);
        }
      return parallel::Max{max2};
    };
    return parallel::sum_blocks<parallel::Max>(n, dem_blocks::particles, block_max).value >
           half_skin2_;
  }

  std::vector<std::array<int, 2>>
  all_pairs_within(const ParticleArrays &p, const double cutoff)
  {
    std::vector<std::array<int, 2>> pairs;
    const int                       n = static_cast<int>(p.size());
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        {
          const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
          if (dx * dx + dy * dy + dz * dz < cutoff * cutoff)
            pairs.push_back({i, j});
        }
    return pairs;
  }
} // namespace graindamp
