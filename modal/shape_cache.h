// The `modal` plate's shapes at the contacts: a pool of entries, each B, dB/dx, dB/dy
// (3N values) evaluated at a point, its centre x0, and its window's surface and loads.
//
// An entry serves every point that stays in the same cell of the source within its reuse
// radius of x0, to first order: B(x) ~ B(x0) + grad B(x0) . (x - x0) (across a cell face
// the slopes of C0 elements jump: an entry is never carried over one). The radius,
// shape_reuse_k_dx / k at the highest kept mode's bending wavenumber k (smaller by
// face_blend_width in the bands along the cells' faces where the source blends its
// surface), keeps the first-order error, |x - x0|^2 |grad grad B| / 2, below 1e-8 of the
// largest shape value (tests/test_modal_plate.cc measures it). A particle at rest on the
// plate reuses its entry for the whole run; one that rolls makes a new entry every few
// micrometres.
//
// An entry's shapes are held as the basis's rows at its centre, then per window it costs 4
// dot products of length N (its surface, project()) and, loaded, 3N multiply-adds (its load,
// gather_loads()); or as its centre's weights on the source's nodes, read through the
// basis's nodal fields, which a window evaluates once (`Shape evaluation`, entry_shapes.h).
//
// Memory. An entry unused for entry_lifetime_steps windows is freed for reuse. A point
// that moves makes a new entry every window, so a pool of moving points would grow to that
// many windows' worth of them (10 000 settling particles on a thousand vectors: some
// 10 GB): at shape_pool_budget_B a full pool first frees what the last two windows did not
// use, and grows only when that frees less than a quarter of it (then to twice its size).
// Its largest size is then shape_pool_budget_B or 6 entries per point read, whichever is
// more (memory_estimate_B).
//
// A point located in a window keeps its entry's index and generation; an entry freed since
// (a point located once and then left unused for a while) is replaced by a new one at the
// point, found again through the forwarding table (entry_of).
#pragma once

#include "modal/entry_shapes.h"
#include "modal/modal_basis.h"

#include "src/plate/plate_model.h"

#include <Eigen/Dense>

#include <algorithm>
#include <iosfwd>
#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

namespace graindamp
{
  class ModalShapeCache
  {
  public:
    // Entries unused for this many windows are freed.
    static constexpr long entry_lifetime_steps = 64;
    // A pool of entries this large makes room before it grows (make_room_in_pool()).
    static constexpr double shape_pool_budget_B = 64.0 * (1 << 20);

    // An entry: where its shapes were evaluated, in which cell, and its per-window data,
    // together (a contact's reading touches one or two cache lines of it).
    struct Entry
    {
      double     x = 0, y = 0;
      SurfaceBox cell{0, 0, 0, 0};
      double     reach2_m2         = 0; // the square of its reuse radius (reuse_radius_m)
      int        generation        = 0;
      long       last_used         = 0; // the window it was last used in; -1 = free
      long       projection_window = -1, moment_window = -1;
      double     projection[9] = {}; // the window's surface (see project())
      double     state_dots[4] = {}; // B . q, B . v, dB/dx . q, dB/dy . q of that window
      double     moments[6]    = {}; // the window's F, F dx, F dy: contacts, then hammer
    };

    // For `basis` (which must outlive the cache), its entries' shapes as the basis's rows in
    // double or mixed precision, or as nodal weights read through the basis's nodal fields
    // (entry_shapes.h).
    ModalShapeCache(const ModalBasis &basis, bool double_shapes, bool nodal_fields = false);

    // ---- the windows: one per plate step
    void
    set_time_step(const double dt_s)
    {
      dt_ = dt_s;
    }
    // The window's state vectors q_n, v_n, q_{n-1}, v_{n-1} (the entries' surfaces).
    void
    set_window_state(const Eigen::VectorXd &q,
                     const Eigen::VectorXd &v,
                     const Eigen::VectorXd &q_before,
                     const Eigen::VectorXd &v_before);
    // The next window; every entry_lifetime_steps windows the entries unused since are
    // freed.
    void
    next_window();
    // After a jump of the state (prepare, solve_static): the entries' projections are of
    // the state before, none is read again, nor used as the window before's.
    void
    start_new_history()
    {
      ++window_;
      continuous_since_ = window_;
    }

    // ---- the entries of points
    // Locates the points: each on the plate gets an entry (the one it had if it still
    // serves, else a new one) and its offset from the entry's centre.
    void
    locate(const std::vector<SurfacePoint> &points, LocatedPoints &located) const;
    // The entry of located point k and the point's offset from the entry's centre.
    int
    entry_of(const LocatedPoints &located, std::size_t k, double &dx, double &dy) const;
    const Entry &
    entry(const int e) const
    {
      return entries_[e];
    }
    // Its window's surface: the coefficients of value, x- and y-slope, as quadratics in the
    // lead (p[3 i + j], i the quantity, j the power of the lead), computed once per window.
    const double *
    projection(int e) const;
    // The window's projections of `entries` (repeats allowed), those not yet made computed
    // in parallel: projection() of each is then a look-up, safe from several threads.
    void
    project_window(const std::vector<int> &entries) const;
    // phi = B + dx dB/dx + dy dB/dy at entry e.
    void
    combination(const int e, const double dx, const double dy, Eigen::VectorXd &phi) const
    {
      shapes_->combination(e, dx, dy, phi);
    }

    // ---- the window's loads
    void
    begin_loads()
    {
      loaded_entries_.clear(), hammer_entries_.clear();
    }
    // A force f with moments (moment_x, moment_y) about located point k, the hammer's or
    // a contact's: the force moments (F, F dx + M_x, F dy + M_y) of its entry grow by it.
    void
    add_load(const LocatedPoints &located,
             std::size_t          k,
             double               f,
             double               moment_x,
             double               moment_y,
             bool                 hammer);
    // The modal loads of the window's contacts and of its hammer, sum_e F B + F dx dB/dx +
    // F dy dB/dy at the entries' centres.
    void
    gather_loads(Eigen::VectorXd &contact_load, Eigen::VectorXd &hammer_load) const;

    // ---- what it holds
    double
    tolerance_m() const
    {
      return tolerance_m_;
    }
    // The reuse radius of an entry made at `point`: tolerance_m, face_blend_width times
    // that in the bands along the source's cell faces where its surface is blended
    // (src/plate/face_blend.h).
    double
    reuse_radius_m(const SurfacePoint &point) const;
    // Its entries (free ones too), the live ones and the bytes it holds.
    long
    pool() const
    {
      return static_cast<long>(entries_.size());
    }
    long
    live_entries() const
    {
      return static_cast<long>(entries_.size() - free_entries_.size());
    }
    double
    bytes() const;
    // The pool at its largest: 6 entries per point, at least shape_pool_budget_B.
    double
    memory_estimate_B(std::size_t surface_points) const;
    double
    unit_round_off() const
    {
      return shapes_->unit_round_off();
    }
    bool
    nodal_fields() const
    {
      return nodal_fields_;
    }

    // The entries (centre, cell, generation, last use, the window's projections and
    // moments) and the bookkeeping, with the basis's evaluation count; load() evaluates the
    // shapes again at the entries' centres, as new_entry() did, to the same bits, and
    // returns the count saved.
    void
    save(std::ostream &out, long evaluations) const;
    long
    load(std::istream &in);

  private:
    // True if entry e may serve point p (alive, near its centre, in its cell).
    bool
    reusable(int e, const SurfacePoint &p) const;
    // entry_of() for a point whose entry was freed since it was located.
    int
    forwarded_entry(const LocatedPoints &located, std::size_t k, double &dx, double &dy) const;
    const double *
    project(int e) const;
    // A new entry at `point`, located on the basis's source; its shapes wait in
    // pending_shapes_ for store_pending_shapes().
    int
    new_entry(const SurfacePoint &point) const;
    // The pending entries' shapes, combined in parallel (each its own) and stored.
    void
    store_pending_shapes() const;
    // Frees the entries unused since window `since` (exclusive).
    void
    evict_entries_unused_before(long since) const;
    // A full pool: frees what the last two windows did not use, or lets the pool grow.
    void
    make_room_in_pool() const;
    // `load` from these entries' window moments (F, F dx, F dy) from first_moment on (0: the
    // contacts', 3: the hammer's).
    void
    gather_load(const std::vector<int> &entries, int first_moment, Eigen::VectorXd &load) const;

    const ModalBasis *basis_;
    bool              nodal_fields_;
    double            tolerance_m_ = 0;
    double            dt_          = 0;
    // Mutable: locate() and the readers are const.
    mutable std::vector<Entry>   entries_;
    std::unique_ptr<EntryShapes> shapes_;         // per entry B, dB/dx, dB/dy; the window's state
    mutable PendingShapes        pending_shapes_; // new_entry()'s
    mutable std::vector<int>     free_entries_;
    // The pool's size at which new_entry() makes room first (make_room_in_pool()).
    mutable long                shape_pool_limit_ = 0;
    std::vector<int>            loaded_entries_, hammer_entries_; // of the current window
    mutable std::vector<double> gather_moments_;
    mutable std::vector<int>    previous_entries_; // locate()'s
    mutable std::vector<int>    pending_entries_;  // project_window()'s
    // (freed entry, its generation) -> (the entry that replaced it, its generation)
    mutable std::unordered_map<long long, std::pair<int, int>> forwarded_;
    long                                                       window_ = 0;
    long continuous_since_ = 0; // the first window whose predecessor's state is q_{n-1}
  };

  inline int
  ModalShapeCache::entry_of(const LocatedPoints &located,
                            const std::size_t    k,
                            double              &dx,
                            double              &dy) const
  {
    const int *index = located.indices(k);
    const int  e     = index[0];
    if (e < static_cast<int>(entries_.size()) && entries_[e].generation == index[1])
      {
        // As located (the offset is the entry's still).
        entries_[e].last_used = window_;
        dx = located.values(k)[0], dy = located.values(k)[1];
        return e;
      }
    return forwarded_entry(located, k, dx, dy);
  }

  inline const double *
  ModalShapeCache::projection(const int e) const
  {
    const Entry &entry = entries_[e];
    return entry.projection_window == window_ ? entry.projection : project(e);
  }

  inline void
  ModalShapeCache::add_load(const LocatedPoints &located,
                            const std::size_t    k,
                            const double         f,
                            const double         moment_x,
                            const double         moment_y,
                            const bool           hammer)
  {
    double    dx, dy;
    const int e = entry_of(located, k, dx, dy);
    double   *m = entries_[e].moments;
    if (entries_[e].moment_window != window_)
      {
        std::fill(m, m + 6, 0.0);
        entries_[e].moment_window = window_;
        loaded_entries_.push_back(e);
      }
    double *own = m + (hammer ? 3 : 0);
    if (hammer &&
        std::find(hammer_entries_.begin(), hammer_entries_.end(), e) == hammer_entries_.end())
      hammer_entries_.push_back(e);
    own[0] += f, own[1] += f * dx + moment_x, own[2] += f * dy + moment_y;
  }
} // namespace graindamp
