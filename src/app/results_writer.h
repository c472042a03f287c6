// The results folder of a run:
//   timeseries.csv   time_s,force_N, then NAME_w_m,NAME_v_m_s,NAME_a_m_s2 per sensor (streamed
//                    by CoupledSimulation as the run goes, src/io/record_rows.h, or written
//                    here from the record)
//   accelerance.csv  frequency_Hz, then NAME_mag_m_s2_N,NAME_dB,NAME_phase_rad per sensor
//   particles.csv    time_s,id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s,radius_m
//   summary.json     backend, steps, timings, contacts, energy balance, the parsed scene
//   accelerance.png, acceleration.png (matplotlib)
#pragma once

#include "src/base/parameters.h"
#include "src/coupling/run_result.h"
#include "src/coupling/scene.h"
#include "src/io/run_peaks.h"
#include "src/io/spectra.h"

#include <functional>
#include <ostream>
#include <string>

namespace graindamp
{
  // The rows a record holds (RunRecord::timeseries_csv empty).
  void
  write_timeseries(const std::string         &path,
                   const RunRecord           &record,
                   const std::vector<Sensor> &sensors);
  void
  write_accelerance(const std::string         &path,
                    const Accelerance         &accelerance,
                    const std::vector<Sensor> &sensors);
  // The peaks of a run's accelerance at each sensor in [run_peak_low_Hz, the band]
  // (run_peaks.h).
  constexpr double run_peak_low_Hz = 20;
  using SensorPeaks                = std::vector<std::vector<RunPeak>>;
  SensorPeaks
  peaks_of(const Scene &scene, const Accelerance &accelerance);
  // peaks.csv: sensor, rank (by frequency), frequency_Hz, level_dB, loss_factor,
  // half_power_bandwidth_Hz, note.
  void
  write_peaks(const std::string         &path,
              const std::vector<Sensor> &sensors,
              const SensorPeaks         &peaks);

  // `backend` gives its own facts (describe()); `peaks` those of the run's accelerance (none
  // without an applied excitation).
  void
  write_summary(const std::string &path,
                const Scene       &scene,
                const RunResult   &result,
                const PlateModel  &backend,
                const SensorPeaks &peaks);
  // Every parameter as nested JSON objects (numbers as numbers).
  void
  write_parameters(class JsonWriter &json, const ParameterSet &parameters);
  // Runs src/plot_results.py; false (with a note on stderr) if it cannot.
  bool
  draw_plots(const std::string &folder, const std::string &title);
  // Runs src/io/SCRIPT with the matplotlib Python found at configure time on the folder;
  // false (with a note on stderr) if there is none or it fails.
  bool
  run_plot_script(const std::string &script_name,
                  const std::string &folder,
                  const std::string &title);

  // All of the above into `folder`; returns the peaks it wrote. `before_plots`, if given,
  // is called with the run's accelerance (when an excitation acted) before the plots are
  // drawn, to write what they draw beside it.
  using BeforePlots = std::function<void(const Accelerance &)>;
  SensorPeaks
  write_results(const std::string &folder,
                const Scene       &scene,
                const RunResult   &result,
                const PlateModel  &backend,
                const BeforePlots &before_plots = {});
} // namespace graindamp
