// The basis of the `modal` plate, w = B q, B = [Phi Psi] (n x N), B^T M B = I,
// B^T K B = diag(omega^2): the kept eigenmodes Phi of the source discretisation (obtained
// from the mode cache or SLEPc) and the augmentation Psi (the rigid heave, and with the
// static correction the residual static responses to unit loads at the static points),
// M-orthogonalised with K diagonal on their span (truncation_augmentation). Held with it:
// B's rows at the source's nodes, from which B, dB/dx, dB/dy at any point follow by the
// source's shape functions (evaluate); the corners' shapes (the dashpots' rank-4 term);
// the momentum weights m = B^T M 1; the amplitude bounds, |w| <= sum_r |q_r| bound_r; and
// the smallest point mass 1 / max_x |B(x)|^2 over the corners and the particles' region.
#pragma once

#include "modal/modal_options.h"
#include "modal/mode_cache.h"

#include "src/plate/discrete_plate.h"
#include "src/plate/plate_model.h"

#include <Eigen/Dense>

#include <memory>
#include <vector>

namespace graindamp
{
  class ModalBasis
  {
  public:
    // Refuses (InputError) a source that is not a DiscretePlate, and a request for more
    // modes than `modal` computes.
    ModalBasis(std::unique_ptr<PlateModel> source,
               const PlateDescription     &plate,
               const ModellingNeeds       &needs,
               const ModalOptions         &options);

    // The static correction's load points: the load points, and a grid over the particles'
    // region at `pitch_m`.
    static std::vector<SurfacePoint>
    static_correction_points(const ModellingNeeds &needs, double pitch_m);
    // The bending wavenumber k = (omega^2 rho h / D)^(1/4) (1/m).
    static double
    wavenumber(const PlateDescription &plate, double omega);

    // N vectors, the first kept_modes() of them eigenmodes.
    int
    size() const
    {
      return static_cast<int>(omega2_.size());
    }
    int
    kept_modes() const
    {
      return kept_modes_;
    }
    int
    static_vectors() const
    {
      return static_vectors_;
    }
    bool
    heave_added() const
    {
      return heave_added_;
    }
    const Eigen::VectorXd &
    omega2() const
    {
      return omega2_;
    }
    const Eigen::VectorXd &
    momentum_weights() const
    {
      return momentum_weights_;
    }
    const Eigen::VectorXd &
    amplitude_bound() const
    {
      return amplitude_bound_;
    }
    const Eigen::MatrixXd &
    corner_shapes() const
    {
      return corner_shapes_;
    }
    // c_d - xi k: the corner dashpots less the stiffness damping of their springs (N s/m).
    double
    dashpot_N_s_m() const
    {
      return dashpot_N_s_m_;
    }
    double
    point_mass_kg() const
    {
      return point_mass_kg_;
    }
    const ObtainedModes &
    mode_source() const
    {
      return obtained_;
    }
    double
    augmentation_s() const
    {
      return augmentation_s_;
    }
    const PlateModel &
    source() const
    {
      return *source_;
    }
    const PlateDescription &
    plate() const
    {
      return plate_;
    }
    const DiscretePlate &
    discrete() const
    {
      return *discrete_;
    }
    double
    static_pitch_m() const
    {
      return static_pitch_m_;
    }
    const std::vector<SurfacePoint> &
    static_points() const
    {
      return static_points_;
    }

    // B, dB/dx, dB/dy at a point (3 x N values, `stride` apart), and as a vector (tests).
    void
    evaluate(const SurfacePoint &point, double *out, long stride) const;
    // evaluate() in two steps: where the point lies on the source (its nodes and weights;
    // none off the plate), then the rows of B they combine. combine() reads the basis alone,
    // so points located in turn may be combined on any threads.
    void
    weights_at(const SurfacePoint &point, PointWeights &weights) const;
    void
    combine(const PointWeights &weights, double *out, long stride) const;
    std::vector<double>
    shapes_at(const SurfacePoint &point) const;
    // B's rows at the source's nodes (n x N): B(x) = sum_a N_a(x) row a.
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> &
    nodal_rows() const
    {
      return rows_;
    }
    // How many points evaluate() evaluated (restored with a saved state).
    long
    evaluations() const
    {
      return evaluations_;
    }
    void
    restore_evaluations(const long count)
    {
      evaluations_ = count;
    }

  private:
    void
    keep_modes(const ModellingNeeds &needs, const ModalOptions &options);
    double
    static_pitch_target(const ModalOptions &options) const;
    void
    add_augmentation(const std::vector<SurfacePoint> &points);
    void
    read_supports_and_point_mass(const std::vector<SurfacePoint> &region);

    PlateDescription            plate_;
    std::unique_ptr<PlateModel> source_;
    const DiscretePlate        *discrete_ = nullptr;
    ObtainedModes               obtained_;
    int                         kept_modes_ = 0, static_vectors_ = 0;
    bool                        heave_added_ = false;
    std::vector<SurfacePoint>   static_points_;
    double                      static_pitch_m_ = 0, point_mass_kg_ = 0, augmentation_s_ = 0;
    Eigen::VectorXd             omega2_, momentum_weights_, amplitude_bound_;
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows_; // B, by node
    Eigen::MatrixXd                                                        corner_shapes_; // 4 x N
    double                                                                 dashpot_N_s_m_ = 0;
    // evaluate()'s
    mutable LocatedPoints source_located_;
    mutable PointWeights  weights_;
    mutable long          evaluations_ = 0;
  };
} // namespace graindamp
