#include "src/coupling/run_recorder.h"

#include "src/base/binary_io.h"
#include "src/base/errors.h"
#include "src/coupling/checkpoint.h"
#include "src/coupling/sensors.h"
#include "src/io/record_rows.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace graindamp
{
  void
  truncate_to(const std::string &path, const long bytes, const std::string &checkpoint)
  {
    std::error_code   error;
    const std::size_t size = std::filesystem::file_size(path, error);
    if (error || size < static_cast<std::size_t>(bytes))
      throw InputError("--resume",
                       checkpoint,
                       "a checkpoint whose results folder holds what it wrote: " + path +
                         " is shorter than the " + std::to_string(bytes) +
                         " bytes the checkpoint recorded");
    std::filesystem::resize_file(path, static_cast<std::size_t>(bytes));
  }

  RunRecorder::RunRecorder(const Scene      &scene,
                           const PlateModel &plate,
                           const double      plate_step_s,
                           const bool        with_spectra)
    : scene_(scene)
    , plate_(plate)
    , plate_step_s_(plate_step_s)
    , with_spectra_(with_spectra)
  {
    std::vector<SurfacePoint> sensors;
    for (const auto &sensor : scene.sensors)
      sensors.push_back(sensor.position);
    plate.locate(sensors, sensor_points_);
  }

  RunRecorder::~RunRecorder() = default;

  double
  RunRecorder::record_bytes(const Scene &scene, const double dt, const bool with_spectra)
  {
    // The spectra's record: the force and each sensor's acceleration at 8 times the top
    // frequency (DecimatingFilter::spectra), kept with an excitation only; timeseries.csv
    // is written as the run goes. And the records' filters, whose length grows with their
    // stride (a plate step far below the sample interval).
    const std::size_t sensors = scene.sensors.size();
    const double      filters =
      DecimatingFilter::memory_bytes(DecimatingFilter::timeseries(timeseries_stride(scene, dt), dt),
                                     1 + 3 * sensors);
    if (!with_spectra)
      return filters;
    const double top =
      std::max(scene.simulation.frequency_band_Hz, scene.maximum_output_frequency_Hz());
    return filters +
           DecimatingFilter::memory_bytes(DecimatingFilter::spectra(top, dt), 1 + sensors) +
           8.0 * (1 + static_cast<double>(sensors)) * (scene.simulation.end_time_s * 8 * top + 2);
  }

  long
  RunRecorder::timeseries_stride(const Scene &scene, const double plate_step_s)
  {
    const double interval = scene.output.sample_interval_s;
    return interval > 0 ? std::max(1L, std::lround(interval / plate_step_s)) : 1L;
  }

  void
  RunRecorder::start(const long run_steps, RunRecord &r)
  {
    const double      dt      = plate_step_s_;
    const std::size_t sensors = scene_.sensors.size();
    r.plate_step_s            = dt;
    r.stride                  = timeseries_stride(scene_, dt);
    timeseries_filter_ =
      std::make_unique<DecimatingFilter>(DecimatingFilter::timeseries(r.stride, dt),
                                         1 + 3 * sensors);
    timeseries_input_.assign(1 + 3 * sensors, 0.0);
    r.timeseries_filter = timeseries_filter_->figures();
    r.samples.assign(sensors, {});
    r.spectra.plate_step_s = dt;
    r.spectra.acceleration_m_s2.assign(sensors, {});
    // The spectra's record serves the accelerance, A / F: none without a force on the plate.
    if (!with_spectra_)
      return;
    // The spectra reach the band (the ensemble's figures in time) and the output's
    // highest frequency.
    const double top =
      std::max(scene_.simulation.frequency_band_Hz, scene_.maximum_output_frequency_Hz());
    spectra_filter_ =
      std::make_unique<DecimatingFilter>(DecimatingFilter::spectra(top, dt), 1 + sensors);
    spectra_input_.assign(1 + sensors, 0.0);
    r.spectra_filter = spectra_filter_->figures();
    r.spectra_kept   = true;
    r.spectra.stride = r.spectra_filter.specification.stride;
    const std::size_t samples =
      run_steps / r.spectra.stride + 2 * r.spectra_filter.taps / r.spectra.stride + 2;
    r.spectra.force_N.reserve(samples);
    for (auto &a : r.spectra.acceleration_m_s2)
      a.reserve(samples);
  }

  void
  RunRecorder::open_timeseries(const std::string &path,
                               const long         offset,
                               const std::string &checkpoint,
                               RunRecord         &r)
  {
    if (path.empty())
      return;
    timeseries_path_ = path;
    if (offset >= 0)
      {
        truncate_to(path, offset, checkpoint);
        timeseries_out_.open(path, std::ios::app);
      }
    else
      timeseries_out_.open(path);
    if (!timeseries_out_)
      throw std::runtime_error("cannot write " + path);
    if (offset < 0)
      write_timeseries_header(timeseries_out_, sensor_names(scene_.sensors));
    r.timeseries_csv = path;
  }

  void
  RunRecorder::record(const double force, const long step, RunRecord &r)
  {
    plate_.response(sensor_points_, sensor_samples_);
    const std::size_t sensors = sensor_samples_.size();
    if (step == 0)
      {
        // At rest outside the record: the force, v and a at 0, w where the plate settled
        // (under the particles' weight; 0 for the bare plate, w's zero).
        std::vector<double> rest(1 + 3 * sensors, 0.0);
        for (std::size_t k = 0; k < sensors; ++k)
          rest[1 + 3 * k] = sensor_samples_[k].displacement_m;
        timeseries_filter_->set_rest_values(rest);
      }
    timeseries_input_[0] = force;
    for (std::size_t k = 0; k < sensors; ++k)
      {
        const ResponseSample &x      = sensor_samples_[k];
        timeseries_input_[1 + 3 * k] = x.displacement_m;
        timeseries_input_[2 + 3 * k] = x.velocity_m_s;
        timeseries_input_[3 + 3 * k] = x.acceleration_m_s2;
      }
    ++r.steps;
    if (spectra_filter_)
      {
        spectra_input_[0] = force;
        for (std::size_t k = 0; k < sensors; ++k)
          spectra_input_[1 + k] = sensor_samples_[k].acceleration_m_s2;
        if (spectra_filter_->push(spectra_input_.data()))
          keep_spectra_sample(r);
      }
    if (timeseries_filter_->push(timeseries_input_.data()))
      keep_timeseries_row(r);
  }

  void
  RunRecorder::keep_spectra_sample(RunRecord &r)
  {
    const std::vector<double> &y = spectra_filter_->output();
    if (r.spectra.force_N.empty())
      r.spectra.first_sample = spectra_filter_->output_index();
    r.spectra.force_N.push_back(y[0]);
    for (std::size_t k = 0; k < r.spectra.acceleration_m_s2.size(); ++k)
      r.spectra.acceleration_m_s2[k].push_back(y[1 + k]);
  }

  void
  RunRecorder::keep_timeseries_row(RunRecord &r)
  {
    const std::vector<double> &y = timeseries_filter_->output();
    const long                 m = timeseries_filter_->output_index();
    if (r.rows++ == 0)
      r.first_row = m;
    const double t = static_cast<double>(m * r.stride) * r.plate_step_s;
    if (timeseries_out_.is_open())
      {
        write_timeseries_row(timeseries_out_, t, y);
        return;
      }
    r.sample_time_s.push_back(t);
    r.sample_force_N.push_back(y[0]);
    for (std::size_t k = 0; k < r.samples.size(); ++k)
      r.samples[k].push_back({y[1 + 3 * k], y[2 + 3 * k], y[3 + 3 * k]});
  }

  void
  RunRecorder::finish(RunRecord &r)
  {
    if (!timeseries_filter_)
      return;
    while (spectra_filter_ && spectra_filter_->drain())
      keep_spectra_sample(r);
    while (timeseries_filter_->drain())
      keep_timeseries_row(r);
    r.spectra.full_rate_steps = r.steps;
    if (timeseries_out_.is_open())
      {
        timeseries_out_.close();
        if (!timeseries_out_)
          throw std::runtime_error("cannot write " + r.timeseries_csv);
      }
  }

  long
  RunRecorder::flush_timeseries()
  {
    return checkpoint::flush_to_disk(timeseries_out_, timeseries_path_);
  }

  void
  RunRecorder::close()
  {
    timeseries_out_.close();
  }

  void
  RunRecorder::save(std::ostream &out, const RunRecord &r) const
  {
    binary::write_tag(out, "records");
    for (const long v : {r.steps, r.stride, r.first_row, r.rows, r.spectra.first_sample})
      binary::write(out, v);
    binary::write_vector(out, r.spectra.force_N);
    for (const std::vector<double> &a : r.spectra.acceleration_m_s2)
      binary::write_vector(out, a);
    binary::write_vector(out, r.sample_time_s);
    binary::write_vector(out, r.sample_force_N);
    for (const std::vector<ResponseSample> &x : r.samples)
      binary::write_vector(out, x);
    if (spectra_filter_)
      spectra_filter_->save_state(out);
    timeseries_filter_->save_state(out);
  }

  void
  RunRecorder::load(std::istream &in, RunRecord &r)
  {
    binary::expect_tag(in, "records");
    r.steps = binary::read<long>(in);
    if (binary::read<long>(in) != r.stride)
      throw std::runtime_error("records of another sample interval");
    r.first_row            = binary::read<long>(in);
    r.rows                 = binary::read<long>(in);
    r.spectra.first_sample = binary::read<long>(in);
    binary::read_vector(in, r.spectra.force_N);
    for (std::vector<double> &a : r.spectra.acceleration_m_s2)
      binary::read_vector(in, a);
    binary::read_vector(in, r.sample_time_s);
    binary::read_vector(in, r.sample_force_N);
    for (std::vector<ResponseSample> &x : r.samples)
      binary::read_vector(in, x);
    if (spectra_filter_)
      spectra_filter_->load_state(in);
    timeseries_filter_->load_state(in);
  }
} // namespace graindamp
