// What the `modal` shape cache holds for each entry (modal/shape_cache.h), and the two
// products a window makes of it: the surface at the entry's centre (B . q and its slopes)
// and the entries' modal load (sum of F B + F dx dB/dx + F dy dB/dy).
//
// B(x) = sum_a N_a(x) R_a: the basis's rows R_a at the source's nodes a (R is n x N),
// combined by the source's shape functions N_a at x. Two stores hold it:
//
// - CachedRowShapes: per entry the combined rows B, dB/dx, dB/dy (3N values); a window reads
//   4N of them per entry for its surface and 3N per loaded entry for its load.
// - NodalFieldShapes: per entry its weights N_a, dN_a/dx, dN_a/dy on the few nodes of its
//   cell; a window evaluates the nodal fields R q and R v once (2 n N multiply-adds) and each
//   entry reads them at its nodes; the loads are summed on the nodes, f = sum N_a F, then
//   taken onto the basis once, R^T f.
//
// The rows cost 24N bytes per contact point and window, the nodal fields at most 16 n N
// bytes per window however many points, and the rows' bytes stay in the caches for the
// smaller beds: the second pays from about n points on (a bed covering the plate;
// Backend/Modal/Shape evaluation, modal_options.h; validation/bench_shape_evaluation.py
// times both). Both read the surface and take the load through the same numbers, so the
// work that the plate receives (load . Delta q) and the work that the DEM gives (F . surface
// velocity) stay equal to round-off either way.
#pragma once

#include "src/plate/discrete_plate.h"

#include <Eigen/Dense>

#include <cstddef>
#include <vector>

namespace graindamp
{
  // New entries whose shapes are still to be stored: the entry and its centre's weights
  // on the source. The weights' vectors are kept from window to window.
  struct PendingShapes
  {
    struct Item
    {
      int          entry;
      PointWeights weights;
    };
    std::vector<Item> items;
    std::size_t       count = 0;

    PointWeights &
    push(const int entry)
    {
      if (count == items.size())
        items.emplace_back();
      items[count].entry = entry;
      return items[count++].weights;
    }
  };

  class EntryShapes
  {
  public:
    virtual ~EntryShapes() = default;

    // ---- the entries
    // No entries (a checkpoint's load adds them again).
    virtual void
    clear() = 0;
    // One more entry (its shapes zero), and room for this many without a reallocation.
    virtual void
    add_entry() = 0;
    virtual void
    reserve(long entries) = 0;
    // The pending entries' shapes, each stored as it would be alone (in parallel).
    virtual void
    store(const PendingShapes &pending) = 0;

    // ---- a window
    // The window's state vectors q_n, v_n, q_{n-1}, v_{n-1}.
    virtual void
    set_window_state(const Eigen::VectorXd &q,
                     const Eigen::VectorXd &v,
                     const Eigen::VectorXd &q_before,
                     const Eigen::VectorXd &v_before) = 0;
    // Entry e's B . q_n, B . v_n, dB/dx . q_n, dB/dy . q_n; safe from several threads.
    virtual void
    window_products(int e, double out[4]) const = 0;
    // Entry e's B . v_{n-1}, dB/dx . q_{n-1}, dB/dy . q_{n-1}; safe from several threads.
    virtual void
    before_products(int e, double out[3]) const = 0;
    // load = sum over the entries of m0 B + m1 dB/dx + m2 dB/dy, the moments three per
    // entry (moments[3 k + i] for entries[k]).
    virtual void
    gather(const std::vector<int>    &entries,
           const std::vector<double> &moments,
           Eigen::VectorXd           &load) const = 0;
    // phi = B + dx dB/dx + dy dB/dy at entry e, in double (resized to the basis's size).
    virtual void
    combination(int e, double dx, double dy, Eigen::VectorXd &phi) const = 0;

    // ---- what it holds
    // The bytes of one entry, and of all held.
    virtual long
    entry_bytes() const = 0;
    virtual double
    bytes() const = 0;
    // The relative rounding of the stored shapes.
    virtual double
    unit_round_off() const = 0;
  };
} // namespace graindamp
