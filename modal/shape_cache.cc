#include "modal/shape_cache.h"

#include "modal/cached_row_shapes.h"
#include "modal/nodal_field_shapes.h"

#include "src/base/binary_io.h"
#include "src/base/parallel_blocks.h"
#include "src/plate/face_blend.h"

#include <array>
#include <cmath>

namespace graindamp
{
  namespace
  {
    // An entry is reused within this fraction of 1 / k, k the bending wavenumber of the
    // highest kept mode, and inside its cell. The first-order error, which goes as the
    // radius squared, is then within 1e-8 of the largest shape value
    // (tests/test_modal_plate.cc measures it on the paper's plate, the static vectors next
    // to their own points and the entries next to a cell face the worst).
    constexpr double shape_reuse_k_dx = 2.5e-5;

    // On the box or its faces: a nodal field's slopes jump across a cell's faces (C0
    // elements, bilinear stencils), so a cached shape is reused only inside its own cell.
    bool
    in_cell(const SurfaceBox &cell, const SurfacePoint &p)
    {
      return p.x_m >= cell.x0_m && p.x_m <= cell.x1_m && p.y_m >= cell.y0_m && p.y_m <= cell.y1_m;
    }
  } // namespace

  ModalShapeCache::ModalShapeCache(const ModalBasis &basis,
                                   const bool        double_shapes,
                                   const bool        nodal_fields)
    : basis_(&basis)
    , nodal_fields_(nodal_fields)
  {
    if (nodal_fields)
      shapes_ = std::make_unique<NodalFieldShapes>(basis.nodal_rows());
    else
      shapes_ = std::make_unique<CachedRowShapes>(
        basis, double_shapes ? basis.size() : MixedPrecisionShapes::mixed_double_rows);
    // The reuse radius from the highest kept mode (the test measures the static vectors'
    // error at it too).
    const double top_kept =
      std::sqrt(std::max(1.0, basis.omega2().head(basis.kept_modes()).maxCoeff()));
    tolerance_m_ = shape_reuse_k_dx / ModalBasis::wavenumber(basis.plate(), top_kept);
    shape_pool_limit_ =
      std::max(1024L,
               static_cast<long>(shape_pool_budget_B / (shapes_->entry_bytes() + sizeof(Entry))));
  }

  void
  ModalShapeCache::set_window_state(const Eigen::VectorXd &q,
                                    const Eigen::VectorXd &v,
                                    const Eigen::VectorXd &q_before,
                                    const Eigen::VectorXd &v_before)
  {
    shapes_->set_window_state(q, v, q_before, v_before);
  }

  void
  ModalShapeCache::next_window()
  {
    ++window_;
    if (window_ % entry_lifetime_steps == 0)
      evict_entries_unused_before(window_ - entry_lifetime_steps);
  }

  int
  ModalShapeCache::new_entry(const SurfacePoint &point) const
  {
    int e;
    if (free_entries_.empty() && static_cast<long>(entries_.size()) >= shape_pool_limit_)
      make_room_in_pool();
    if (!free_entries_.empty())
      {
        e = free_entries_.back();
        free_entries_.pop_back();
      }
    else
      {
        // Grown by doubling up to the limit, not past it (a vector's own growth would).
        const long pool = static_cast<long>(entries_.size());
        if (pool == static_cast<long>(entries_.capacity()))
          {
            const long room = std::min(std::max(64L, 2 * pool), shape_pool_limit_);
            entries_.reserve(room);
            shapes_->reserve(room);
          }
        e = static_cast<int>(entries_.size());
        entries_.emplace_back();
        shapes_->add_entry();
      }
    Entry &entry            = entries_[e];
    entry.x                 = point.x_m;
    entry.y                 = point.y_m;
    entry.cell              = basis_->discrete().cell_around(point);
    entry.reach2_m2         = std::pow(reuse_radius_m(point), 2);
    entry.projection_window = entry.moment_window = -1;
    ++entry.generation;
    basis_->weights_at(point, pending_shapes_.push(e));
    return e;
  }

  void
  ModalShapeCache::store_pending_shapes() const
  {
    shapes_->store(pending_shapes_);
    pending_shapes_.count = 0;
  }

  double
  ModalShapeCache::reuse_radius_m(const SurfacePoint &point) const
  {
    // In a band (and within a radius of one) the blended surface bends over the band's
    // width, some 1 / face_blend_width times faster than in a cell, so an entry there
    // serves within a radius smaller by that factor (a particle at rest there reuses its
    // entry as round-off moves it; one that moves makes new ones). Every face counts (the
    // plate's edges too: no harm).
    const SurfaceBox cell = basis_->discrete().cell_around(point);
    const double     wx = cell.x1_m - cell.x0_m, wy = cell.y1_m - cell.y0_m;
    const double     tx = (point.x_m - cell.x0_m) / wx, ty = (point.y_m - cell.y0_m) / wy;
    const double     mx = tolerance_m_ / wx, my = tolerance_m_ / wy;
    const bool       band = in_face_band(tx, 1, 3, mx) || in_face_band(ty, 1, 3, my);
    return band ? face_blend_width * tolerance_m_ : tolerance_m_;
  }

  void
  ModalShapeCache::evict_entries_unused_before(const long since) const
  {
    for (std::size_t e = 0; e < entries_.size(); ++e)
      if (entries_[e].last_used >= 0 && entries_[e].last_used < since)
        {
          entries_[e].last_used = -1; // free
          ++entries_[e].generation;
          free_entries_.push_back(static_cast<int>(e));
        }
  }

  void
  ModalShapeCache::make_room_in_pool() const
  {
    // The entries of this window and the last stay: a point located again in this window
    // may take its entry of the last one (locate()). A located point whose entry is freed
    // gets a new one when it is read (forwarded_entry()).
    evict_entries_unused_before(window_ - 1);
    const long pool = static_cast<long>(entries_.size());
    if (4 * static_cast<long>(free_entries_.size()) < pool)
      shape_pool_limit_ = 2 * pool; // new_entry() reserves up to it
  }

  double
  ModalShapeCache::bytes() const
  {
    return shapes_->bytes() + static_cast<double>(entries_.capacity() * sizeof(Entry));
  }

  double
  ModalShapeCache::memory_estimate_B(const std::size_t surface_points) const
  {
    const double entry = static_cast<double>(shapes_->entry_bytes() + sizeof(Entry));
    // The pool grows when more than 3/4 of it was used in two windows, at most 2 entries
    // per point, so to less than 2 x 8/3 entries per point.
    return std::max(shape_pool_budget_B, 6.0 * static_cast<double>(surface_points) * entry);
  }

  bool
  ModalShapeCache::reusable(const int e, const SurfacePoint &p) const
  {
    if (e < 0 || e >= static_cast<int>(entries_.size()))
      return false;
    const Entry &entry = entries_[e];
    const double dx = p.x_m - entry.x, dy = p.y_m - entry.y;
    return entry.last_used >= 0 && dx * dx + dy * dy < entry.reach2_m2 && in_cell(entry.cell, p);
  }

  void
  ModalShapeCache::locate(const std::vector<SurfacePoint> &points, LocatedPoints &located) const
  {
    // The entries this set used last time, by position: a contact list keeps its order
    // from step to step, so point k usually finds its entry at k (or next to it).
    const long previous = located.indices_per_point() == 2 && located.values_per_point() == 2 ?
                            static_cast<long>(located.size()) :
                            0;
    previous_entries_.resize(previous);
    for (long k = 0; k < previous; ++k)
      previous_entries_[k] = located.on_plate(k) ? located.indices(k)[0] : -1;
    located.reset(2, 2);
    for (const SurfacePoint &p : points)
      {
        const bool inside = basis_->plate().contains(p.x_m, p.y_m);
        const long k      = static_cast<long>(located.append(p, inside));
        if (!inside)
          continue;
        int e = k < previous ? previous_entries_[k] : -1;
        if (!reusable(e, p))
          {
            e = -1;
            for (const long at : {k + 1, k - 1, k + 2, k - 2})
              if (at >= 0 && at < previous && reusable(previous_entries_[at], p))
                {
                  e = previous_entries_[at];
                  break;
                }
            if (e < 0)
              e = new_entry(p);
          }
        Entry &entry          = entries_[e];
        entry.last_used       = window_;
        located.indices(k)[0] = e;
        located.indices(k)[1] = entry.generation;
        located.values(k)[0]  = p.x_m - entry.x;
        located.values(k)[1]  = p.y_m - entry.y;
      }
    store_pending_shapes();
  }

  int
  ModalShapeCache::forwarded_entry(const LocatedPoints &located,
                                   const std::size_t    k,
                                   double              &dx,
                                   double              &dy) const
  {
    // Freed since it was located (a point located once and left unused for a while, as the
    // hammer's during settling): it gets a new entry, found again through `forwarded_`.
    const int      *index = located.indices(k);
    const long long stale = (static_cast<long long>(index[0]) << 32) | index[1];
    auto            it    = forwarded_.find(stale);
    if (it == forwarded_.end() || entries_[it->second.first].generation != it->second.second)
      {
        if (forwarded_.size() > 4096)
          forwarded_.clear();
        const int fresh = new_entry(located.point(k));
        store_pending_shapes();
        it = forwarded_.insert_or_assign(stale, std::pair{fresh, entries_[fresh].generation}).first;
      }
    const int e           = it->second.first;
    entries_[e].last_used = window_;
    dx                    = located.point(k).x_m - entries_[e].x;
    dy                    = located.point(k).y_m - entries_[e].y;
    return e;
  }

  // The window's surface at an entry, as quadratics in the lead s (its SurfacePatch):
  //   value  B . q_n + s B . v_n + s^2 B . (v_n - v_{n-1}) / (2 Dt),
  //   slopes dB . q_n + s dB . (q_n - q_{n-1}) / Dt,
  // the value extrapolated as the `fem` plate extrapolates its nodes, the slopes (which only
  // tilt the contact's normal, by ~1e-4 here) to first order. Four products of length N per
  // entry and window: B . q_n, B . v_n, dB/dx . q_n, dB/dy . q_n; the window before's are
  // kept, and recomputed only for an entry that was not read then (or after a jump of the
  // state: prepare, solve_static; load restores the window's).
  const double *
  ModalShapeCache::project(const int e) const
  {
    Entry &entry = entries_[e];
    double before[3]; // B . v_{n-1}, dB/dx . q_{n-1}, dB/dy . q_{n-1}
    if (entry.projection_window == window_ - 1 && entry.projection_window >= continuous_since_)
      std::copy(entry.state_dots + 1, entry.state_dots + 4, before);
    else
      shapes_->before_products(e, before);
    double *d = entry.state_dots; // B . q_n, B . v_n, dB/dx . q_n, dB/dy . q_n
    shapes_->window_products(e, d);
    double *p = entry.projection;
    p[0] = d[0], p[1] = d[1], p[2] = (0.5 / dt_) * (d[1] - before[0]);
    p[3] = d[2], p[4] = (d[2] - before[1]) / dt_, p[5] = 0;
    p[6] = d[3], p[7] = (d[3] - before[2]) / dt_, p[8] = 0;
    entry.projection_window = window_;
    return p;
  }

  void
  ModalShapeCache::project_window(const std::vector<int> &entries) const
  {
    // Each entry's projection is its own (its products read the shapes and the window's
    // state only): in blocks of a few entries, from where a second thread pays.
    constexpr parallel::Blocks blocks{4, 32};
    pending_entries_.clear();
    for (const int e : entries)
      if (entries_[e].projection_window != window_)
        pending_entries_.push_back(e);
    std::sort(pending_entries_.begin(), pending_entries_.end());
    pending_entries_.erase(std::unique(pending_entries_.begin(), pending_entries_.end()),
                           pending_entries_.end());
    parallel::for_blocks(pending_entries_.size(), blocks, [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k < end; ++k)
        project(pending_entries_[k]);
    });
  }

  void
  ModalShapeCache::gather_loads(Eigen::VectorXd &contact_load, Eigen::VectorXd &hammer_load) const
  {
    gather_load(loaded_entries_, 0, contact_load);
    gather_load(hammer_entries_, 3, hammer_load);
  }

  void
  ModalShapeCache::gather_load(const std::vector<int> &entries,
                               const int               first_moment,
                               Eigen::VectorXd        &load) const
  {
    // The sum over the entries of F B + F dx dB/dx + F dy dB/dy (their moments from
    // first_moment on: the contacts' or the hammer's) at the entry's centre: the loads at
    // their points to first order in their offsets.
    gather_moments_.resize(3 * entries.size());
    for (std::size_t k = 0; k < entries.size(); ++k)
      {
        const double *m = entries_[entries[k]].moments + first_moment;
        std::copy(m, m + 3, gather_moments_.data() + 3 * k);
      }
    shapes_->gather(entries, gather_moments_, load);
  }

  void
  ModalShapeCache::save(std::ostream &out, const long evaluations) const
  {
    binary::write(out, window_);
    binary::write(out, continuous_since_);
    binary::write(out, evaluations);
    binary::write(out, shape_pool_limit_);
    binary::write_vector(out, entries_);
    binary::write_vector(out, free_entries_);
    std::vector<std::array<long long, 3>> forwarded;
    for (const auto &[stale, fresh] : forwarded_)
      forwarded.push_back({stale, fresh.first, fresh.second});
    // By key: the same bytes for the same map, whatever the hash table's order.
    std::sort(forwarded.begin(), forwarded.end());
    binary::write_vector(out, forwarded);
  }

  long
  ModalShapeCache::load(std::istream &in)
  {
    window_            = binary::read<long>(in);
    continuous_since_  = binary::read<long>(in);
    const long counted = binary::read<long>(in);
    shape_pool_limit_  = binary::read<long>(in);
    binary::read_vector(in, entries_);
    binary::read_vector(in, free_entries_);
    std::vector<std::array<long long, 3>> forwarded;
    binary::read_vector(in, forwarded);
    forwarded_.clear();
    for (const auto &[stale, entry, generation] : forwarded)
      forwarded_[stale] = {static_cast<int>(entry), static_cast<int>(generation)};
    shapes_->clear();
    pending_shapes_.count = 0;
    for (std::size_t e = 0; e < entries_.size(); ++e)
      {
        shapes_->add_entry();
        basis_->weights_at({entries_[e].x, entries_[e].y},
                           pending_shapes_.push(static_cast<int>(e)));
      }
    store_pending_shapes();
    return counted;
  }
} // namespace graindamp
