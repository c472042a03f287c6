// The `modal` cache's entries as their centres' weights on the source's nodes, read through
// the basis's nodal fields (entry_shapes.h): a window evaluates u = R q_n and u' = R v_n at
// every node once, and an entry's surface is sum_a N_a u_a (its slopes with dN_a/dx,
// dN_a/dy); the loads are summed on the nodes, f_a = sum_e (F N_a + F dx dN_a/dx + F dy
// dN_a/dy), then taken onto the basis, R^T f. All in double.
//
// The fields are evaluated at the nodes the entries use (a bed's cells, not the whole plate):
// at every window for those in use, and at a node's first use for the window's four state
// vectors. The fields of q_{n-1} and v_{n-1} are those of the window before when its state
// vectors were these (to the bit), else evaluated afresh (after a jump of the state).
#pragma once

#include "modal/entry_shapes.h"

#include <algorithm>

namespace graindamp
{
  class NodalFieldShapes : public EntryShapes
  {
  public:
    using NodalRows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

    // For the basis's rows at the source's nodes, R (n x N; must outlive the store).
    explicit NodalFieldShapes(const NodalRows &rows);

    void
    clear() override;
    void
    add_entry() override;
    void
    reserve(long entries) override;
    // Each entry's weights: its first inline_nodes nodes in its record, the rest beside.
    void
    store(const PendingShapes &pending) override;

    // The nodal fields of q_n and v_n, and of q_{n-1} and v_{n-1} (those of the window
    // before if they are its q_n and v_n), at the nodes in use, each node's in parallel.
    void
    set_window_state(const Eigen::VectorXd &q,
                     const Eigen::VectorXd &v,
                     const Eigen::VectorXd &q_before,
                     const Eigen::VectorXd &v_before) override;
    void
    window_products(int e, double out[4]) const override;
    void
    before_products(int e, double out[3]) const override;
    // f on the nodes in the entries' order, then R^T f over the loaded nodes in ascending
    // order, in parallel by blocks of basis vectors.
    void
    gather(const std::vector<int>    &entries,
           const std::vector<double> &moments,
           Eigen::VectorXd           &load) const override;
    void
    combination(int e, double dx, double dy, Eigen::VectorXd &phi) const override;

    long
    entry_bytes() const override
    {
      return static_cast<long>(sizeof(int) + inline_nodes * sizeof(NodeWeights) +
                               sizeof(std::vector<NodeWeights>));
    }
    double
    bytes() const override;
    double
    unit_round_off() const override
    {
      return 0x1p-53;
    }

  private:
    // A node's weights at an entry's centre: N_a, dN_a/dx, dN_a/dy.
    struct NodeWeights
    {
      int    node;
      double value, slope_x, slope_y;
    };
    // The nodes of an entry held in its record (a cell's 16 of a bicubic element; more in
    // the bands where the source blends its cells, held beside): the record's 512 bytes are
    // read in a row.
    static constexpr long inline_nodes = 16;

    // body(weights) over entry e's nodes in order.
    template <class Body>
    void
    for_each_node(int e, const Body &body) const;
    // The fields of state vectors `first` and `first + 1` at the nodes in use.
    void
    evaluate_fields(int first);
    // Entry e's nodes used by one entry more (uses = +1) or less (-1); a node's first use
    // evaluates the four fields there.
    void
    count_uses(int e, int uses);

    const NodalRows *rows_;
    // Per entry: its node count, its first inline_nodes nodes' weights, and the rest.
    std::vector<int>                      count_;
    std::vector<NodeWeights>              inline_;
    std::vector<std::vector<NodeWeights>> beyond_;
    // The window's state vectors q_n, v_n, q_{n-1}, v_{n-1}, and their nodal fields, R x at
    // the nodes in use (the others' values are stale).
    Eigen::VectorXd     state_[4];
    std::vector<double> field_[4];
    // Per node the entries that use it, and the nodes in use (ascending; possibly some no
    // longer used, until the list is next made).
    std::vector<int> uses_, nodes_in_use_;
    bool             nodes_in_use_changed_ = false;
    // gather()'s: the loads on the nodes and the nodes loaded.
    mutable std::vector<double> nodal_load_;
    mutable std::vector<int>    loaded_nodes_;
  };

  template <class Body>
  inline void
  NodalFieldShapes::for_each_node(const int e, const Body &body) const
  {
    const long         n     = count_[e];
    const NodeWeights *first = inline_.data() + e * inline_nodes;
    for (long a = 0; a < std::min(n, inline_nodes); ++a)
      body(first[a]);
    for (const NodeWeights &w : beyond_[e])
      body(w);
  }
} // namespace graindamp
