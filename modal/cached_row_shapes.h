// The `modal` cache's entries as the basis's rows combined at their centres (entry_shapes.h),
// held in mixed or double precision (mixed_precision_shapes.h).
#pragma once

#include "modal/entry_shapes.h"
#include "modal/mixed_precision_shapes.h"

namespace graindamp
{
  class ModalBasis;

  class CachedRowShapes : public EntryShapes
  {
  public:
    // For `basis` (which must outlive the store), its lowest double_rows vectors in double.
    CachedRowShapes(const ModalBasis &basis, long double_rows);

    void
    clear() override;
    void
    add_entry() override
    {
      rows_.add_entry();
    }
    void
    reserve(const long entries) override
    {
      rows_.reserve(entries);
    }
    // Each entry's B, dB/dx, dB/dy: the basis's rows by its weights (ModalBasis::combine).
    void
    store(const PendingShapes &pending) override;

    void
    set_window_state(const Eigen::VectorXd &q,
                     const Eigen::VectorXd &v,
                     const Eigen::VectorXd &q_before,
                     const Eigen::VectorXd &v_before) override;
    void
    window_products(const int e, double out[4]) const override
    {
      rows_.products<4>(e, {0, 0, 1, 2}, {0, 1, 0, 0}, out);
    }
    void
    before_products(const int e, double out[3]) const override
    {
      rows_.products<3>(e, {0, 1, 2}, {3, 2, 2}, out);
    }
    void
    gather(const std::vector<int>    &entries,
           const std::vector<double> &moments,
           Eigen::VectorXd           &load) const override
    {
      rows_.gather(entries, moments, load);
    }
    void
    combination(const int e, const double dx, const double dy, Eigen::VectorXd &phi) const override
    {
      rows_.combination(e, dx, dy, phi);
    }

    long
    entry_bytes() const override
    {
      return rows_.entry_bytes();
    }
    double
    bytes() const override
    {
      return rows_.bytes();
    }
    double
    unit_round_off() const override
    {
      return rows_.unit_round_off();
    }

  private:
    const ModalBasis    *basis_;
    long                 double_rows_;
    MixedPrecisionShapes rows_;
  };
} // namespace graindamp
