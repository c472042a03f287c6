#include "modal/modal_basis.h"

#include "modal/truncation_augmentation.h"

#include "src/base/errors.h"
#include "src/base/stopwatch.h"
#include "src/base/text.h"

#include <algorithm>
#include <cmath>

namespace graindamp
{
  ModalBasis::ModalBasis(std::unique_ptr<PlateModel> source,
                         const PlateDescription     &plate,
                         const ModellingNeeds       &needs,
                         const ModalOptions         &options)
    : plate_(plate)
    , source_(std::move(source))
  {
    discrete_ = dynamic_cast<const DiscretePlate *>(source_.get());
    if (!discrete_)
      throw InputError("Backend/Modal/Source",
                       source_->name(),
                       "a discretised plate (fem or fdtd)");
    keep_modes(needs, options);
    const std::vector<SurfacePoint> region =
      static_correction_points(needs, static_pitch_target(options));
    static_pitch_m_ = static_pitch_target(options);
    add_augmentation(options.static_correction ? region : std::vector<SurfacePoint>());
    read_supports_and_point_mass(region);
  }

  double
  ModalBasis::wavenumber(const PlateDescription &p, const double omega)
  {
    return std::pow(omega * omega * p.mass_per_area_kg_m2() / p.flexural_rigidity_N_m(), 0.25);
  }

  double
  ModalBasis::static_pitch_target(const ModalOptions &options) const
  {
    const double top = std::sqrt(std::max(0.0, omega2_.maxCoeff()));
    return 2 * M_PI / wavenumber(plate_, std::max(top, 1.0)) / options.static_points_per_wavelength;
  }

  std::vector<SurfacePoint>
  ModalBasis::static_correction_points(const ModellingNeeds &needs, const double pitch_m)
  {
    std::vector<SurfacePoint> points = needs.load_points;
    if (!needs.has_particle_region)
      return points;
    const SurfaceBox &r  = needs.particle_region;
    const int         nx = 1 + static_cast<int>(std::ceil((r.x1_m - r.x0_m) / pitch_m));
    const int         ny = 1 + static_cast<int>(std::ceil((r.y1_m - r.y0_m) / pitch_m));
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        points.push_back({r.x0_m + (r.x1_m - r.x0_m) * i / std::max(1, nx - 1),
                          r.y0_m + (r.y1_m - r.y0_m) * j / std::max(1, ny - 1)});
    return points;
  }

  void
  ModalBasis::keep_modes(const ModellingNeeds &needs, const ModalOptions &options)
  {
    ModeRequest request;
    request.count     = options.modes;
    request.cutoff_Hz = options.cutoff_factor * needs.frequency_band_Hz;
    refuse_more_modes_than_computable(plate_, request, options.cutoff_factor);
    obtained_            = obtain_modes(*discrete_, plate_, request, options.cache_folder);
    const ModeSet &modes = obtained_.modes;
    kept_modes_          = modes.count();
    if (kept_modes_ == 0)
      throw InputError("Backend/Modal/Cutoff factor",
                       format_display(options.cutoff_factor),
                       "a cut-off above the plate's lowest mode (no mode lies below it)");
    omega2_.resize(kept_modes_);
    for (int r = 0; r < kept_modes_; ++r)
      omega2_[r] = std::max(0.0, modes.eigenvalues_1_s2[r]);
  }

  // The heave and the static-correction vectors at `points` join the kept modes: B = [Phi Psi].
  void
  ModalBasis::add_augmentation(const std::vector<SurfacePoint> &points)
  {
    const auto              start = stopwatch::now();
    const ModeSet          &modes = obtained_.modes;
    const DiscreteOperators o     = discrete_->discrete_operators();
    const long              n     = o.mass.rows();
    Eigen::MatrixXd         loads = Eigen::MatrixXd::Zero(n, static_cast<long>(points.size()));
    source_located_.reset(0, 0);
    source_->locate(points, source_located_);
    for (std::size_t j = 0; j < points.size(); ++j)
      if (source_located_.on_plate(j))
        {
          discrete_->point_weights(source_located_, j, weights_);
          for (std::size_t a = 0; a < weights_.nodes.size(); ++a)
            loads(weights_.nodes[a], static_cast<long>(j)) += weights_.value[a];
        }
    // On springs K is positive definite: the residual responses are then K^-1 b exactly
    // (the static compliance at the points is the full discretisation's); a free plate
    // needs the shift below zero, which leaves a relative error of sigma / omega_cut^2.
    const double           shift = plate_.corner_stiffness_N_m > 0 ? 0.0 : mode_shift_1_s2(plate_);
    const Eigen::VectorXd &heave = o.heave;
    const AugmentationVectors aug =
      truncation_augmentation(o.mass, o.stiffness, modes.shapes, omega2_, loads, shift, heave);
    augmentation_s_ = stopwatch::seconds_since(start);
    static_points_  = points;
    // The heave is in the span unless the modes spanned it (then it was dropped).
    const Eigen::VectorXd heave_left =
      heave - modes.shapes * (modes.shapes.transpose() * (o.mass * heave));
    heave_added_ =
      std::sqrt(heave_left.dot(o.mass * heave_left) / heave.dot(o.mass * heave)) > 1e-8;
    const int extra = static_cast<int>(aug.shapes.cols());
    static_vectors_ = extra - (heave_added_ ? 1 : 0);

    const int N = kept_modes_ + extra;
    rows_.resize(n, N);
    rows_.leftCols(kept_modes_) = modes.shapes;
    if (extra > 0)
      rows_.rightCols(extra) = aug.shapes;
    Eigen::VectorXd all(N);
    all << omega2_, aug.omega2.cwiseMax(0.0);
    omega2_           = all;
    momentum_weights_ = rows_.transpose() * (o.mass * heave);
    // |w| <= sum_r |q_r| bound_r: the largest nodal value of w (the heave's dofs: not a
    // Reissner-Mindlin plate's rotations), twice (an interpolant between nodes overshoots
    // them by less than its Lebesgue constant, below 2 for p <= 4).
    Eigen::VectorXd largest = Eigen::VectorXd::Zero(N);
    for (Eigen::Index i = 0; i < rows_.rows(); ++i)
      if (heave[i] != 0)
        largest = largest.cwiseMax(rows_.row(i).cwiseAbs().transpose());
    amplitude_bound_ = 2 * largest;
  }

  // The corners' shapes (the dashpots' rank-4 term) and the smallest mass a point load sees
  // over a short time, 1 / max_x sum_r B_r(x)^2, over the corners and the load region (for
  // the coupling's step, time_step.h).
  void
  ModalBasis::read_supports_and_point_mass(const std::vector<SurfacePoint> &region)
  {
    const long                      N       = size();
    const std::vector<SurfacePoint> corners = {{0, 0},
                                               {plate_.length_x_m, 0},
                                               {0, plate_.length_y_m},
                                               {plate_.length_x_m, plate_.length_y_m}};
    corner_shapes_.resize(4, N);
    double largest = 0;
    for (int c = 0; c < 4; ++c)
      {
        corner_shapes_.row(c) =
          Eigen::Map<const Eigen::RowVectorXd>(shapes_at(corners[c]).data(), N);
        largest = std::max(largest, corner_shapes_.row(c).squaredNorm());
      }
    for (const SurfacePoint &x : region)
      largest =
        std::max(largest, Eigen::Map<const Eigen::VectorXd>(shapes_at(x).data(), N).squaredNorm());
    point_mass_kg_ = 1 / largest;
    dashpot_N_s_m_ =
      plate_.corner_damping_N_s_m - plate_.stiffness_damping_s * plate_.corner_stiffness_N_m;
  }

  std::vector<double>
  ModalBasis::shapes_at(const SurfacePoint &point) const
  {
    std::vector<double> out(3 * rows_.cols(), 0.0);
    evaluate(point, out.data(), rows_.cols());
    return out;
  }

  void
  ModalBasis::evaluate(const SurfacePoint &point, double *out, const long stride) const
  {
    weights_at(point, weights_);
    combine(weights_, out, stride);
  }

  void
  ModalBasis::weights_at(const SurfacePoint &point, PointWeights &weights) const
  {
    // Located afresh (no hints from the last point): an entry's shapes depend on its centre
    // alone, so that load_state evaluates them again to the same bits.
    source_located_.reset(0, 0);
    source_->locate({point}, source_located_);
    ++evaluations_;
    if (source_located_.on_plate(0))
      discrete_->point_weights(source_located_, 0, weights);
    else
      weights = PointWeights{};
  }

  // B, dB/dx, dB/dy at a point: its nodes' rows of B, weighted by the source's shape
  // functions there.
  void
  ModalBasis::combine(const PointWeights &weights, double *out, const long stride) const
  {
    const long N = rows_.cols();
    std::fill(out, out + 3 * stride, 0.0);
    Eigen::Map<Eigen::VectorXd> value(out, N), dx(out + stride, N), dy(out + 2 * stride, N);
    for (std::size_t a = 0; a < weights.nodes.size(); ++a)
      {
        const auto row = rows_.row(weights.nodes[a]).transpose();
        value += weights.value[a] * row;
        dx += weights.slope_x[a] * row;
        dy += weights.slope_y[a] * row;
      }
  }
} // namespace graindamp
