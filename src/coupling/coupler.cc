#include "src/coupling/coupler.h"

#include "src/base/binary_io.h"
#include "src/base/stopwatch.h"

#include <stdexcept>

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
  {
    if (!(dem_step_s > 0) || substeps < 1)
      throw std::invalid_argument(
        "Coupler: the DEM step must be positive, the substeps at least 1");
    if (dem_)
      dem_->set_time_step(dem_step_s);
    if (hammer_)
      plate_.locate({hammer_->position()}, hammer_point_);
  }

  double
  Coupler::advance(const double t)
  {
    loads_.clear();
    if (dem_)
      {
        const auto   start  = stopwatch::now();
        const double weight = 1.0 / substeps_;
        for (int s = 0; s < substeps_; ++s)
          {
            dem_->compute_forces(plate_, s * dem_step_, weight, loads_);
            dem_->advance();
          }
        timings_.dem_s += stopwatch::seconds_since(start);
      }
    const double plate_step = plate_step_s();
    const double force      = hammer_ ? hammer_->average_force_N(t, t + plate_step) : 0.0;
    if (force != 0)
      loads_.add(hammer_point_, 0, force, LoadSource::hammer);

    const auto start = stopwatch::now();
    plate_.advance(loads_);
    timings_.plate_s += stopwatch::seconds_since(start);
    return force;
  }

  void
  Coupler::save_state(std::ostream &out) const
  {
    binary::write_tag(out, "coupler");
    binary::write(out, dem_step_);
    binary::write(out, substeps_);
    binary::write(out, timings_);
  }

  void
  Coupler::load_state(std::istream &in)
  {
    binary::expect_tag(in, "coupler");
    if (binary::read<double>(in) != dem_step_ || binary::read<int>(in) != substeps_)
      throw std::runtime_error("coupler state: another DEM step or subcycling");
    timings_ = binary::read<RunTimings>(in);
  }

  double
  Coupler::coupling_defect_J() const
  {
    const double seen = dem_ ? dem_->energies().surface_work_J : 0.0;
    return seen - plate_.energies().contact_work_J;
  }
} // namespace graindamp
