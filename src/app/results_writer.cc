#include "src/app/results_writer.h"

#include "src/base/json_writer.h"
#include "src/base/text.h"
#include "src/base/threads.h"
#include "src/io/record_rows.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace graindamp
{
  namespace
  {
    std::ofstream
    open_for_writing(const std::string &path)
    {
      std::ofstream out(path);
      if (!out)
        throw std::runtime_error("cannot write " + path);
      return out;
    }
  } // namespace

  void
  write_timeseries(const std::string &path, const RunRecord &r, const std::vector<Sensor> &sensors)
  {
    std::ofstream out = open_for_writing(path);
    write_timeseries_header(out, sensor_names(sensors));
    std::vector<double> values(1 + 3 * sensors.size());
    for (std::size_t n = 0; n < r.sample_time_s.size(); ++n)
      {
        values[0] = r.sample_force_N[n];
        for (std::size_t k = 0; k < sensors.size(); ++k)
          {
            const ResponseSample &x = r.samples[k][n];
            values[1 + 3 * k]       = x.displacement_m;
            values[2 + 3 * k]       = x.velocity_m_s;
            values[3 + 3 * k]       = x.acceleration_m_s2;
          }
        write_timeseries_row(out, r.sample_time_s[n], values);
      }
  }

  void
  write_accelerance(const std::string         &path,
                    const Accelerance         &a,
                    const std::vector<Sensor> &sensors)
  {
    std::ofstream out = open_for_writing(path);
    out << "frequency_Hz";
    for (const auto &s : sensors)
      out << ',' << s.name << "_mag_m_s2_N," << s.name << "_dB," << s.name << "_phase_rad";
    out << ",force_mag_N_s\n"; // |F(f)|: which bins a comparison can trust
    for (std::size_t k = 0; k < a.frequency_Hz.size(); ++k)
      {
        write_csv_number(out, a.frequency_Hz[k], ',');
        for (std::size_t s = 0; s < sensors.size(); ++s)
          {
            const auto h = a.accelerance[s][k];
            write_csv_number(out, std::abs(h), ',');
            write_csv_number(out, decibels(h), ',');
            write_csv_number(out, std::arg(h), ',');
          }
        write_csv_number(out, std::abs(a.force_spectrum_N_s[k]), '\n');
      }
  }

  void
  write_parameters(JsonWriter &json, const ParameterSet &parameters)
  {
    // Paths come grouped by section (declaration order); open and close objects as the
    // section path changes.
    std::vector<std::string> open;
    json.begin_object();
    for (const auto &[path, value] : parameters.values())
      {
        std::vector<std::string> parts = split(path, '/');
        const std::string        name  = parts.back();
        parts.pop_back();
        std::size_t common = 0;
        while (common < open.size() && common < parts.size() && open[common] == parts[common])
          ++common;
        while (open.size() > common)
          json.end_object(), open.pop_back();
        while (open.size() < parts.size())
          {
            json.key(parts[open.size()]).begin_object();
            open.push_back(parts[open.size()]);
          }
        double number;
        if (parse_double(value, number))
          json.field(name, number);
        else
          json.field(name, value);
      }
    while (!open.empty())
      json.end_object(), open.pop_back();
    json.end_object();
  }

  namespace
  {
    void
    write_time_step(JsonWriter &json, const TimeStepChoice &c)
    {
      json.field("time_step_s", c.time_step_s);
      json.field("plate_time_step_s", c.plate_step_s);
      json.field("substeps", c.substeps);
      json.key("time_step_limits").begin_object();
      json.field("limited_by", c.limited_by);
      json.field("plate_limited_by", c.plate_limited_by);
      json.field("largest_impact_speed_m_s", c.impact_speed_m_s);
      json.field("contact_time_s", c.contact_time_s);
      json.field("contact_stable_step_s", c.dem_stable_step_s);
      json.field("plate_stable_step_s", c.plate_stable_step_s);
      json.field("plate_preferred_step_s", c.plate_preferred_step_s);
      json.field("band_step_s", c.band_step_s);
      if (std::isfinite(c.contact_step_s))
        json.field("contact_resolution_step_s", c.contact_step_s);
      if (std::isfinite(c.coupling_step_s))
        json.field("coupling_stability_step_s", c.coupling_step_s);
      json.end_object();
    }

    void
    write_contacts(JsonWriter &json, const RunResult &r)
    {
      json.key("contacts").begin_object();
      const double steps = std::max<double>(1, r.contacts.steps);
      json.field("particle_particle_mean", r.contacts.particle_particle / steps);
      json.field("particle_wall_mean", r.contacts.particle_wall / steps);
      json.field("particle_plate_mean", r.contacts.particle_plate / steps);
      json.field("particle_particle_max", r.contacts.max_particle_particle);
      json.field("particle_wall_max", r.contacts.max_particle_wall);
      json.field("particle_plate_max", r.contacts.max_particle_plate);
      json.field("max_overlap_m", r.contacts.max_overlap_m);
      json.field("max_approach_speed_m_s", r.contacts.max_approach_speed_m_s);
      if (r.facts.has_particles)
        {
          json.field("max_overlap_over_radius",
                     r.contacts.max_overlap_m / r.facts.particle_radius_m);
          json.field("damping_coefficient_particle_particle", r.facts.damping_coefficient_pp);
          json.field("damping_coefficient_particle_boundary", r.facts.damping_coefficient_pb);
          json.field("restitution_particle_particle", r.facts.restitution_pp);
          json.field("restitution_particle_boundary", r.facts.restitution_pb);
          json.field("neighbour_list_builds", r.facts.neighbour_list_builds);
        }
      json.end_object();
    }

    void
    write_energy(JsonWriter &json, const EnergyBalance &e)
    {
      json.key("energy").begin_object();
      json.field("input_J", e.input_J());
      json.field("excitation_work_J", e.excitation_work_J);
      json.field("supplied_by_floor_J", e.supplied_J);
      json.field("stored_J", e.stored_change_J());
      json.field("stored_at_start_J", e.stored_start_J);
      json.field("stored_at_end_J", e.stored_end_J);
      json.field("largest_part_change_J", e.largest_part_change_J);
      json.field("dissipated_J", e.dissipated_J());
      json.field("dissipated_plate_J", e.dissipated_plate_J);
      json.field("dissipated_particles_J", e.dissipated_particles_J);
      json.field("lost_J", e.lost_J);
      json.field("coupling_defect_J", e.coupling_defect_J);
      json.field("coupling_defect_fraction", e.coupling_defect_fraction());
      json.field("coupling_defect_fraction_limit", coupling_unstable_fraction);
      json.field("balance_error", e.balance_error());
      json.field("note",
                 "from t = 0: input = stored (change) + dissipated + lost + coupling defect, "
                 "up to balance_error; coupling_defect_fraction = |coupling defect| / (input + "
                 "largest_part_change_J), above its limit the run's status is coupling "
                 "unstable");
      json.end_object();
    }

    void
    write_filter(JsonWriter &json, const DecimatingFilter::Figures &f)
    {
      const DecimatingFilter::Specification &s = f.specification;
      json.field("stride", s.stride);
      json.field("sample_interval_s", s.stride * s.input_step_s);
      if (s.stride == 1)
        {
          json.field("filter", "none: every plate step");
          return;
        }
      json.field("filter", "linear-phase FIR low-pass, Kaiser-windowed sinc, streaming");
      json.field("taps", f.taps);
      json.field("group_delay_s", f.group_delay_s());
      json.field("group_delay_compensated", true);
      json.field("passband_edge_Hz", s.passband_edge_Hz);
      json.field("stopband_edge_Hz", s.stopband_edge_Hz);
      json.field("stopband_attenuation_dB", s.attenuation_dB);
      json.field("measured_stopband_attenuation_dB", f.stopband_attenuation_dB);
      json.field("measured_passband_ripple_dB", f.passband_ripple_dB);
    }

    void
    write_records(JsonWriter &json, const RunRecord &r)
    {
      json.key("records").begin_object();
      json.key("timeseries").begin_object();
      write_filter(json, r.timeseries_filter);
      json.field("rows", r.rows);
      if (r.rows > 0)
        {
          json.field("first_time_s", static_cast<double>(r.first_row * r.stride) * r.plate_step_s);
          json.field("last_time_s",
                     static_cast<double>((r.first_row + r.rows - 1) * r.stride) * r.plate_step_s);
        }
      json.end_object();
      json.key("spectra").begin_object();
      // None without an excitation: the accelerance is A / F.
      if (!r.spectra_kept)
        json.field("kept", "no: no excitation acted on the plate, so there is no accelerance");
      else
        write_filter(json, r.spectra_filter);
      json.field("samples", static_cast<long>(r.spectra.force_N.size()));
      if (!r.spectra.force_N.empty())
        json.field("first_time_s", r.spectra.time_s(0));
      json.field("full_rate_steps", r.spectra.full_rate_steps);
      json.end_object();
      json.field("note",
                 "each record low-passed as it arrives, then every stride-th plate step kept, "
                 "all its columns through the same filter; the sample at time t is centred "
                 "on the plate step at t (the filter's delay compensated). Outside the run "
                 "the record is taken at rest (force, v and a at 0, w at its value at t = 0), "
                 "and the filter's whole answer is kept: samples from before t = 0 to after "
                 "the end, so that the DTFT of the samples is the filter's response times "
                 "that of the full-rate record. The spectra are taken on the full-rate "
                 "record's bins k / (full_rate_steps plate_time_step_s)");
      json.end_object();
    }

    void
    write_timings(JsonWriter &json, const RunResult &r)
    {
      json.key("timings_s").begin_object();
      json.field("plate", r.timings.plate_s);
      json.field("dem", r.timings.dem_s);
      json.field("coupling", r.timings.coupling_s);
      if (r.facts.has_particles)
        json.field("coupling_plate_calls", r.timings.dem_parts.plate_calls_s);
      json.field("output", r.timings.output_s);
      if (r.facts.has_particles)
        {
          json.field("dem_neighbour_search", r.timings.dem_parts.neighbour_s);
          json.field("dem_contacts", r.timings.dem_parts.contacts_s);
          json.field("dem_integration", r.timings.dem_parts.integration_s);
        }
      json.field("note",
                 "after settling (t >= 0); dem_* split the dem time; coupling_plate_calls is "
                 "the part of coupling in the plate's locate and surface calls, the rest the "
                 "DEM reading the surface patches it holds");
      json.end_object();
    }

    void
    write_run_counts(JsonWriter &json, const Scene &scene, const RunResult &r)
    {
      json.field("steps", r.steps);
      json.field("wall_time_s", r.wall_time_s);
      json.field("steps_per_second", r.wall_time_s > 0 ? r.steps / r.wall_time_s : 0.0);
      json.field("settle_steps", r.settle_steps);
      json.field("settle_wall_time_s", r.settle_wall_time_s);
      json.field("setup_wall_time_s", r.setup_wall_time_s);
      json.field("threads", threads::count());
      json.key("settling").begin_object();
      const double damping = r.settle_steps > 0 ? scene.simulation.settling_damping_1_s : 0.0;
      json.field("time_s", r.settle_steps * r.time_step.plate_step_s);
      json.field("particle_drag_1_s", damping);
      json.field("plate_mass_damping_1_s", damping);
      json.field("note", "extra damping acts only before t = 0");
      json.end_object();
      json.field("particles", r.particles);
      json.field("particles_lost", r.particles_lost);
    }

    void
    write_checkpoints(JsonWriter &json, const Scene &scene, const RunResult &r)
    {
      const CheckpointFacts &c = r.checkpoints;
      json.key("checkpoints").begin_object();
      json.field("interval_s", scene.output.checkpoint_interval_s);
      json.field("written", c.written);
      json.field("last_bytes", c.last_bytes);
      json.field("write_time_s", c.write_s);
      json.field("resumed_from_step", c.resumed_from_step);
      json.field("note",
                 "written by this process (a resumed run counts its own); the last is removed "
                 "when the run is complete; resumed_from_step -1: not resumed");
      json.end_object();
    }

    // The estimate made before the run, and the warnings (run_warnings.h).
    void
    write_warnings(JsonWriter &json, const RunResult &r)
    {
      if (r.backend_choice)
        write_backend_choice(json, *r.backend_choice);
      json.key("estimate").begin_object();
      json.field("plate_steps", r.estimate.plate_steps);
      json.field("wall_time_s", r.estimate.wall_s);
      json.field("memory_B", r.estimate.memory_B);
      json.field("cause", r.estimate.cause);
      json.end_object();
      json.key("warnings").begin_array();
      for (const RunWarning &w : r.warnings)
        {
          json.begin_object();
          json.field("topic", w.topic).field("message", w.message).field("figure", w.figure);
          json.end_object();
        }
      json.end_array();
    }
  } // namespace

  SensorPeaks
  peaks_of(const Scene &scene, const Accelerance &a)
  {
    SensorPeaks peaks(scene.sensors.size());
    for (std::size_t s = 0; s < scene.sensors.size(); ++s)
      {
        FrequencyResponse curve;
        curve.frequency_Hz = a.frequency_Hz;
        curve.accelerance  = a.accelerance[s];
        peaks[s]           = run_peaks(curve,
                             run_peak_low_Hz,
                             scene.simulation.frequency_band_Hz,
                             scene.output.exponential_window_s);
      }
    return peaks;
  }

  void
  write_peaks(const std::string &path, const std::vector<Sensor> &sensors, const SensorPeaks &peaks)
  {
    std::ofstream out = open_for_writing(path);
    out.precision(10);
    out << "sensor,rank,frequency_Hz,level_dB,loss_factor,half_power_bandwidth_Hz,note\n";
    for (std::size_t s = 0; s < sensors.size(); ++s)
      for (std::size_t k = 0; k < peaks[s].size(); ++k)
        {
          const RunPeak &p = peaks[s][k];
          out << sensors[s].name << ',' << k + 1 << ',' << p.frequency_Hz << ',' << p.level_dB
              << ',' << (std::isnan(p.loss_factor) ? std::string() : format_number(p.loss_factor))
              << ','
              << (std::isnan(p.half_power_bandwidth_Hz) ? std::string() :
                                                          format_number(p.half_power_bandwidth_Hz))
              << ",\"" << p.note << "\"\n";
        }
  }

  namespace
  {
    void
    write_peaks_json(JsonWriter &json, const Scene &scene, const SensorPeaks &peaks)
    {
      // Null loss factors where the record does not resolve them (the note says why).
      json.key("peaks").begin_object();
      json.field("band_low_Hz", run_peak_low_Hz);
      json.field("band_high_Hz", scene.simulation.frequency_band_Hz);
      json.field("loss_factor_from",
                 "the half-power bandwidth, (f_2 - f_1) / f_0, less the exponential window's "
                 "1 / (pi f_0 tau); given where the half-power band spans at least " +
                   format_display(resolved_half_power_bins) + " bins");
      for (std::size_t s = 0; s < scene.sensors.size(); ++s)
        {
          json.key(scene.sensors[s].name).begin_array();
          for (const RunPeak &p : peaks[s])
            {
              json.begin_object();
              json.field("frequency_Hz", p.frequency_Hz).field("level_dB", p.level_dB);
              json.field("loss_factor", p.loss_factor);
              json.field("half_power_bandwidth_Hz", p.half_power_bandwidth_Hz);
              if (!p.note.empty())
                json.field("note", p.note);
              json.end_object();
            }
          json.end_array();
        }
      json.end_object();
    }
  } // namespace

  void
  write_summary(const std::string &path,
                const Scene       &scene,
                const RunResult   &r,
                const PlateModel  &backend,
                const SensorPeaks &peaks)
  {
    std::ofstream out = open_for_writing(path);
    JsonWriter    json(out);
    json.begin_object();
    json.field("scene_name", scene.name);
    json.field("status", r.status);
    json.field("message", r.message);
    json.field("backend", r.facts.backend);
    // The backend's own facts (fdtd: grid_nx, grid_ny, grid_spacing_m, stable_time_step_s, ...).
    backend.describe(json);
    json.field("excitation", r.facts.excitation_status);
    json.field("frequency_band_Hz", scene.simulation.frequency_band_Hz);
    write_time_step(json, r.time_step);
    write_run_counts(json, scene, r);
    write_checkpoints(json, scene, r);
    write_warnings(json, r);
    write_contacts(json, r);
    write_energy(json, r.energy);
    write_timings(json, r);
    write_records(json, r.record);
    write_peaks_json(json, scene, peaks);
    json.key("sensors").begin_array();
    for (const auto &s : scene.sensors)
      {
        json.begin_object();
        json.field("name", s.name).field("x_m", s.position.x_m).field("y_m", s.position.y_m);
        json.end_object();
      }
    json.end_array();
    json.key("scene");
    write_parameters(json, *scene.parameters);
    json.end_object();
  }

  bool
  draw_plots(const std::string &folder, const std::string &title)
  {
    return run_plot_script("plot_results.py", folder, title);
  }

  bool
  run_plot_script(const std::string &script_name,
                  const std::string &folder,
                  const std::string &title)
  {
    const std::string python = GRAINDAMP_PYTHON;
    const std::string script = std::string(GRAINDAMP_SOURCE_DIR) + "/src/io/" + script_name;
    if (python.empty())
      {
        std::cerr << "graindamp: no Python with matplotlib was found at configure time; "
                     "skipping plots\n";
        return false;
      }
    const std::string command = shell_quote(python) + " " + shell_quote(script) + " " +
                                shell_quote(folder) + " " + shell_quote(title);
    if (std::system(command.c_str()) != 0)
      {
        std::cerr << "graindamp: plotting failed (" << command << ")\n";
        return false;
      }
    return true;
  }

  SensorPeaks
  write_results(const std::string &folder,
                const Scene       &scene,
                const RunResult   &result,
                const PlateModel  &backend,
                const BeforePlots &before_plots)
  {
    std::filesystem::create_directories(folder);
    const std::string timeseries = folder + "/timeseries.csv";
    if (result.record.timeseries_csv.empty())
      write_timeseries(timeseries, result.record, scene.sensors);
    else if (!std::filesystem::exists(timeseries) ||
             !std::filesystem::equivalent(result.record.timeseries_csv, timeseries))
      std::filesystem::copy_file(result.record.timeseries_csv,
                                 timeseries,
                                 std::filesystem::copy_options::overwrite_existing);
    // The accelerance A/F needs a force: none without an applied excitation.
    const bool excited = result.facts.excitation_applied;
    std::filesystem::remove(folder + "/accelerance.csv");
    std::filesystem::remove(folder + "/accelerance.png");
    std::filesystem::remove(folder + "/peaks.csv");
    SensorPeaks peaks(scene.sensors.size());
    if (excited)
      {
        const Accelerance accelerance = compute_accelerance(result.record.spectra,
                                                            scene.output.exponential_window_s,
                                                            scene.maximum_output_frequency_Hz());
        write_accelerance(folder + "/accelerance.csv", accelerance, scene.sensors);
        peaks = peaks_of(scene, accelerance);
        write_peaks(folder + "/peaks.csv", scene.sensors, peaks);
        if (before_plots)
          before_plots(accelerance);
      }
    write_summary(folder + "/summary.json", scene, result, backend, peaks);
    if (scene.output.plots)
      {
        std::string title = scene.name + ": " + result.facts.backend + ", " +
                            std::to_string(result.particles) + " particles";
        if (excited)
          title += ", " + scene.excitation.shape() + " " +
                   format_number(scene.excitation.peak_force_N()) + " N";
        draw_plots(folder, title);
      }
    return peaks;
  }
} // namespace graindamp
