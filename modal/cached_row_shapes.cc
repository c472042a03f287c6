#include "modal/cached_row_shapes.h"

#include "modal/modal_basis.h"

#include "src/base/parallel_blocks.h"

namespace graindamp
{
  CachedRowShapes::CachedRowShapes(const ModalBasis &basis, const long double_rows)
    : basis_(&basis)
    , double_rows_(double_rows)
  {
    clear();
  }

  void
  CachedRowShapes::clear()
  {
    rows_.reset(basis_->size(), double_rows_);
  }

  void
  CachedRowShapes::store(const PendingShapes &pending)
  {
    // Each entry's shapes are its own (the basis's rows by its weights): in blocks of a few
    // entries, each combined as it would be alone.
    constexpr parallel::Blocks blocks{2, 8};
    const long                 N = basis_->size();
    parallel::for_blocks(pending.count, blocks, [&](std::size_t begin, std::size_t end) {
      thread_local std::vector<double> rows;
      rows.resize(3 * N);
      for (std::size_t k = begin; k < end; ++k)
        {
          const PendingShapes::Item &item = pending.items[k];
          basis_->combine(item.weights, rows.data(), N);
          rows_.store(item.entry, rows.data(), N);
        }
    });
  }

  void
  CachedRowShapes::set_window_state(const Eigen::VectorXd &q,
                                    const Eigen::VectorXd &v,
                                    const Eigen::VectorXd &q_before,
                                    const Eigen::VectorXd &v_before)
  {
    // q_n, v_n, q_{n-1}, v_{n-1}, as the entries' rows are held.
    rows_.set_state(0, q);
    rows_.set_state(1, v);
    rows_.set_state(2, q_before);
    rows_.set_state(3, v_before);
  }
} // namespace graindamp
