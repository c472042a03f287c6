#include "modal/nodal_field_shapes.h"

#include "modal/mixed_precision_shapes.h"

#include "src/base/parallel_blocks.h"

#include <algorithm>
#include <cstring>

namespace graindamp
{
  namespace
  {
    // The fields' nodes in blocks of 32 (a block's two dot products of the basis's length
    // each take some microseconds), in parallel from 128 nodes on.
    constexpr parallel::Blocks field_blocks{32, 128};
    // R^T f in blocks of this many basis vectors, in parallel from gather_parallel_from_nodes
    // loaded nodes on.
    constexpr long gather_block_vectors       = 64;
    constexpr long gather_parallel_from_nodes = 64;

    // sum_j a[j] b[j] over j < n: eight sums of every eighth term, added as a tree, then
    // the tail in order; the same bits wherever a and b lie in memory.
    double
    dot(const double *a, const double *b, const long n)
    {
      simd::Doubles sum = {};
      long          j   = 0;
      for (; j + MixedPrecisionShapes::double_lanes <= n; j += MixedPrecisionShapes::double_lanes)
        sum += simd::load(a + j) * simd::load(b + j);
      double total = simd::total(sum);
      for (; j < n; ++j)
        total += a[j] * b[j];
      return total;
    }

    bool
    same_bits(const Eigen::VectorXd &a, const Eigen::VectorXd &b)
    {
      return a.size() == b.size() &&
             std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) ==
               0;
    }
  } // namespace

  NodalFieldShapes::NodalFieldShapes(const NodalRows &rows)
    : rows_(&rows)
  {
    for (auto &field : field_)
      field.assign(rows.rows(), 0.0);
    uses_.assign(rows.rows(), 0);
    nodal_load_.assign(rows.rows(), 0.0);
  }

  void
  NodalFieldShapes::clear()
  {
    count_.clear(), inline_.clear(), beyond_.clear();
    std::fill(uses_.begin(), uses_.end(), 0);
    nodes_in_use_.clear();
    nodes_in_use_changed_ = false;
  }

  void
  NodalFieldShapes::add_entry()
  {
    count_.push_back(0);
    inline_.resize(inline_.size() + inline_nodes, NodeWeights{0, 0, 0, 0});
    beyond_.emplace_back();
  }

  void
  NodalFieldShapes::reserve(const long entries)
  {
    count_.reserve(entries);
    inline_.reserve(entries * inline_nodes);
    beyond_.reserve(entries);
  }

  void
  NodalFieldShapes::store(const PendingShapes &pending)
  {
    for (std::size_t k = 0; k < pending.count; ++k)
      {
        const PointWeights &w = pending.items[k].weights;
        const long          e = pending.items[k].entry;
        const long          n = static_cast<long>(w.nodes.size());
        count_uses(static_cast<int>(e), -1);
        count_[e] = static_cast<int>(n);
        beyond_[e].clear();
        for (long a = 0; a < n; ++a)
          {
            const NodeWeights node{w.nodes[a], w.value[a], w.slope_x[a], w.slope_y[a]};
            if (a < inline_nodes)
              inline_[e * inline_nodes + a] = node;
            else
              beyond_[e].push_back(node);
          }
        count_uses(static_cast<int>(e), +1);
      }
  }

  void
  NodalFieldShapes::evaluate_fields(const int first)
  {
    if (nodes_in_use_changed_)
      {
        nodes_in_use_.clear();
        for (std::size_t a = 0; a < uses_.size(); ++a)
          if (uses_[a] > 0)
            nodes_in_use_.push_back(static_cast<int>(a));
        nodes_in_use_changed_ = false;
      }
    const long N = rows_->cols();
    parallel::for_blocks(nodes_in_use_.size(),
                         field_blocks,
                         [&](std::size_t begin, std::size_t end) {
                           const double *__restrict x = state_[first].data();
                           const double *__restrict y = state_[first + 1].data();
                           double *__restrict fx      = field_[first].data();
                           double *__restrict fy      = field_[first + 1].data();
                           for (std::size_t k = begin; k < end; ++k)
                             {
                               const int     a   = nodes_in_use_[k];
                               const double *row = rows_->data() + static_cast<long>(a) * N;
                               fx[a]             = dot(row, x, N);
                               fy[a]             = dot(row, y, N);
                             }
                         });
  }

  void
  NodalFieldShapes::count_uses(const int e, const int uses)
  {
    const long N = rows_->cols();
    for_each_node(e, [&](const NodeWeights &w) {
      uses_[w.node] += uses;
      if (uses > 0 && uses_[w.node] == uses)
        {
          // A node in use from now: its four fields, as evaluate_fields() would make them.
          const double *row = rows_->data() + static_cast<long>(w.node) * N;
          for (int s = 0; s < 4; ++s)
            field_[s][w.node] = state_[s].size() == N ? dot(row, state_[s].data(), N) : 0.0;
          nodes_in_use_changed_ = true;
        }
      else if (uses < 0 && uses_[w.node] == 0)
        nodes_in_use_changed_ = true;
    });
  }

  void
  NodalFieldShapes::set_window_state(const Eigen::VectorXd &q,
                                     const Eigen::VectorXd &v,
                                     const Eigen::VectorXd &q_before,
                                     const Eigen::VectorXd &v_before)
  {
    if (same_bits(q_before, state_[0]) && same_bits(v_before, state_[1]))
      {
        state_[2].swap(state_[0]), state_[3].swap(state_[1]);
        field_[2].swap(field_[0]), field_[3].swap(field_[1]);
      }
    else
      {
        state_[2] = q_before, state_[3] = v_before;
        evaluate_fields(2);
      }
    state_[0] = q, state_[1] = v;
    evaluate_fields(0);
  }

  void
  NodalFieldShapes::window_products(const int e, double out[4]) const
  {
    // The four sums in one pass, each over the nodes in order: four chains of adds in
    // flight, not one after another.
    const double *q = field_[0].data(), *v = field_[1].data();
    double        sum[4] = {0, 0, 0, 0};
    for_each_node(e, [&](const NodeWeights &w) {
      const double qa = q[w.node];
      sum[0] += w.value * qa, sum[1] += w.value * v[w.node];
      sum[2] += w.slope_x * qa, sum[3] += w.slope_y * qa;
    });
    std::copy(sum, sum + 4, out);
  }

  void
  NodalFieldShapes::before_products(const int e, double out[3]) const
  {
    const double *q = field_[2].data(), *v = field_[3].data();
    double        sum[3] = {0, 0, 0};
    for_each_node(e, [&](const NodeWeights &w) {
      const double qa = q[w.node];
      sum[0] += w.value * v[w.node], sum[1] += w.slope_x * qa, sum[2] += w.slope_y * qa;
    });
    std::copy(sum, sum + 3, out);
  }

  void
  NodalFieldShapes::gather(const std::vector<int>    &entries,
                           const std::vector<double> &moments,
                           Eigen::VectorXd           &load) const
  {
    // f on the nodes, in the entries' order.
    for (const int a : loaded_nodes_)
      nodal_load_[a] = 0;
    loaded_nodes_.clear();
    for (std::size_t k = 0; k < entries.size(); ++k)
      {
        const double *m = moments.data() + 3 * k;
        for_each_node(entries[k], [&](const NodeWeights &w) {
          const double share = m[0] * w.value + m[1] * w.slope_x + m[2] * w.slope_y;
          if (share == 0)
            return;
          if (nodal_load_[w.node] == 0)
            loaded_nodes_.push_back(w.node);
          nodal_load_[w.node] += share;
        });
      }
    std::sort(loaded_nodes_.begin(), loaded_nodes_.end());
    loaded_nodes_.erase(std::unique(loaded_nodes_.begin(), loaded_nodes_.end()),
                        loaded_nodes_.end());

    // R^T f: each basis vector's sum over the loaded nodes in ascending order.
    const long N = rows_->cols();
    load.setZero(N);
    const auto block = [&](const std::size_t begin, const std::size_t end) {
      for (std::size_t b = begin; b < end; ++b)
        {
          const long first       = static_cast<long>(b) * gather_block_vectors;
          const long last        = std::min(N, first + gather_block_vectors);
          double *__restrict out = load.data();
          for (const int a : loaded_nodes_)
            {
              const double *__restrict row = rows_->data() + static_cast<long>(a) * N;
              const double f               = nodal_load_[a];
              for (long j = first; j < last; ++j)
                out[j] += f * row[j];
            }
        }
    };
    const std::size_t blocks =
      static_cast<std::size_t>((N + gather_block_vectors - 1) / gather_block_vectors);
    if (static_cast<long>(loaded_nodes_.size()) < gather_parallel_from_nodes)
      block(0, blocks);
    else
      parallel::for_blocks(blocks, parallel::Blocks{1, 2}, block);
  }

  void
  NodalFieldShapes::combination(const int        e,
                                const double     dx,
                                const double     dy,
                                Eigen::VectorXd &phi) const
  {
    phi.setZero(rows_->cols());
    for_each_node(e, [&](const NodeWeights &w) {
      phi += (w.value + dx * w.slope_x + dy * w.slope_y) * rows_->row(w.node).transpose();
    });
  }

  double
  NodalFieldShapes::bytes() const
  {
    std::size_t beyond = 0;
    for (const auto &nodes : beyond_)
      beyond += nodes.capacity() * sizeof(NodeWeights);
    return static_cast<double>(count_.capacity() * sizeof(int) +
                               inline_.capacity() * sizeof(NodeWeights) +
                               beyond_.capacity() * sizeof(std::vector<NodeWeights>) + beyond +
                               (4 * field_[0].size() + nodal_load_.size()) * sizeof(double) +
                               2 * uses_.size() * sizeof(int));
  }
} // namespace graindamp
