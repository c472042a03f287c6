#include "src/coupling/coupler.h"

#include "src/base/binary_io.h"
#include "src/base/stopwatch.h"

#include <stdexcept>
#include <utility>

namespace graindamp
{
  Coupler::Coupler(PlateModel       &plate,
                   DemModel         *dem,
                   const Excitation *hammer,
                   const double      dem_step_s,
                   const int         substeps)
    : plate_(plate)
    , dem_(dem)
    , hammer_(hammer)
    , dem_step_(dem_step_s)
    , substeps_(substeps)
    , trapezoidal_(plate.time_step_needs(0).holds_load_over_step)
  {
    if (!(dem_step_s > 0) || substeps < 1)
      throw std::invalid_argument(
        "Coupler: the DEM step must be positive, the substeps at least 1");
    if (dem_)
      {
        dem_->set_time_step(dem_step_s);
        dem_->set_surface_work_rule(trapezoidal_ ? SurfaceWorkRule::between_levels :
                                                   SurfaceWorkRule::at_each_kick);
      }
    if (hammer_)
      plate_.locate({hammer_->position()}, hammer_point_);
  }

  double
  Coupler::advance(const double t)
  {
    loads_.clear();
    if (dem_)
      {
        const auto start = stopwatch::now();
        step_particles();
        timings_.dem_s += stopwatch::seconds_since(start);
      }
    const double plate_step = plate_step_s();
    const double force      = hammer_ ? hammer_->average_force_N(t, t + plate_step) : 0.0;
    if (force != 0)
      loads_.add(hammer_point_, 0, force, LoadSource::hammer);

    const auto start = stopwatch::now();
    plate_.advance(loads_);
    timings_.plate_s += stopwatch::seconds_since(start);

    if (dem_)
      {
        // F_m, against the plate's new state: the next window's F_0. With m = 1 the window's
        // prediction is its own F_0 (the buffer the new forces would overwrite).
        const auto forces = stopwatch::now();
        if (trapezoidal_ && substeps_ == 1)
          std::swap(predicted_end_, start_forces_);
        start_forces_.clear();
        dem_->compute_forces(plate_, 0, 1.0, start_forces_);
        timings_.dem_s += stopwatch::seconds_since(forces);
      }
    return force;
  }

  void
  Coupler::compute_start_forces()
  {
    if (dem_ && !have_start_forces_)
      {
        start_forces_.clear();
        dem_->compute_forces(plate_, 0, 1.0, start_forces_);
        have_start_forces_ = true;
      }
  }

  void
  Coupler::step_particles()
  {
    // Each buffer of forces enters the window's loads once, with its whole weight:
    //   F_0          1/m (1/(2m) in the first window, which follows no prediction),
    //   P_prev      -1/(2m), the last window's prediction of F_0,
    //   F_1..F_{m-2} 1/m,
    //   F_{m-1}      3/(2m): its own and the prediction of F_m (m = 1: F_0, 3/2).
    const double w = 1.0 / substeps_;
    compute_start_forces();
    if (!trapezoidal_ && substeps_ == 1)
      loads_.swap(start_forces_); // weight 1: they are the window's loads (loads_ is empty)
    else if (!trapezoidal_)
      loads_.add_scaled(start_forces_, w);
    else
      {
        const double own = have_prediction_ ? w : 0.5 * w;
        loads_.add_scaled(start_forces_, substeps_ == 1 ? own + 0.5 * w : own);
        if (have_prediction_)
          loads_.add_scaled(predicted_end_, -0.5 * w);
      }
    for (int s = 0; s < substeps_; ++s)
      {
        dem_->advance();
        const int next = s + 1;
        if (next == substeps_)
          break;
        if (trapezoidal_ && next == substeps_ - 1)
          {
            // The last DEM step's forces, F_{m-1}: also the prediction of F_m.
            predicted_end_.clear();
            dem_->compute_forces(plate_, next * dem_step_, 1.0, predicted_end_);
            loads_.add_scaled(predicted_end_, 1.5 * w);
          }
        else
          dem_->compute_forces(plate_, next * dem_step_, w, loads_);
      }
    have_prediction_ = trapezoidal_;
  }

  double
  Coupler::pending_impulse_N_s() const
  {
    if (!trapezoidal_ || !have_prediction_)
      return 0;
    double pending = 0;
    for (std::size_t k = 0; k < start_forces_.size(); ++k)
      pending += start_forces_.force_N(k);
    for (std::size_t k = 0; k < predicted_end_.size(); ++k)
      pending -= predicted_end_.force_N(k);
    return 0.5 * dem_step_ * pending;
  }

  void
  Coupler::save_state(std::ostream &out) const
  {
    binary::write_tag(out, "coupler");
    binary::write(out, dem_step_);
    binary::write(out, substeps_);
    binary::write(out, timings_);
    binary::write<int>(out, have_start_forces_);
    binary::write<int>(out, have_prediction_);
    start_forces_.save_state(out);
    predicted_end_.save_state(out);
  }

  void
  Coupler::load_state(std::istream &in)
  {
    binary::expect_tag(in, "coupler");
    if (binary::read<double>(in) != dem_step_ || binary::read<int>(in) != substeps_)
      throw std::runtime_error("coupler state: another DEM step or subcycling");
    timings_           = binary::read<RunTimings>(in);
    have_start_forces_ = binary::read<int>(in) != 0;
    have_prediction_   = binary::read<int>(in) != 0;
    start_forces_.load_state(in);
    predicted_end_.load_state(in);
  }

  double
  Coupler::coupling_defect_J() const
  {
    const double seen = dem_ ? dem_->energies().surface_work_J : 0.0;
    return seen - plate_.energies().contact_work_J;
  }
} // namespace graindamp
