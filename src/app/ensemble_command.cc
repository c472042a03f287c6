#include "src/app/ensemble_command.h"

#include "src/app/cli.h"
#include "src/base/errors.h"
#include "src/base/text.h"
#include "src/coupling/coupled_simulation.h"
#include "src/coupling/scene.h"
#include "src/io/json_writer.h"
#include "src/io/results_writer.h"
#include "src/io/spectra.h"
#include "src/io/spectral_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace graindamp
{
  namespace
  {
    // The figures of one member that should agree between members (and between backends):
    // trajectories do not, so these are the ones to compare.
    const std::vector<std::string> figure_names = {"peak_frequency_Hz",
                                                   "peak_level_dB",
                                                   "dissipated_particles_J",
                                                   "peak_acceleration_m_s2",
                                                   "rms_acceleration_m_s2",
                                                   "balance_error",
                                                   "wall_time_s"};

    struct Band
    {
      double low_Hz, high_Hz;
    };

    Band
    parse_band(const std::string &text, const double band_Hz)
    {
      if (text.empty())
        return {20, band_Hz};
      const auto parts = split(text, ':');
      double     low = 0, high = 0;
      if (parts.size() != 2 || !parse_double(parts[0], low) || !parse_double(parts[1], high) ||
          !(low >= 0) || !(high > low))
        throw InputError("--peak-band", text, "LOW:HIGH in Hz, 0 <= LOW < HIGH");
      return {low, high};
    }

    // The first sensor's figures of a finished run.
    std::vector<double>
    member_figures(const RunResult &r, const Scene &scene, const Band band, const double window_s)
    {
      const DecimatedRecord &record = r.record.spectra;
      const Accelerance      a      = compute_accelerance(record,
                                                scene.output.exponential_window_s,
                                                scene.maximum_output_frequency_Hz());
      FrequencyResponse      curve;
      curve.frequency_Hz      = a.frequency_Hz;
      curve.accelerance       = a.accelerance.at(0);
      const SpectralPeak peak = strongest_peak(curve, band.low_Hz, band.high_Hz);
      // In time, the acceleration as far as the band, what every backend resolves: a
      // raised-cosine low-pass from half the band to the band, of the spectra's record
      // (sampled at 8 times its top frequency or more), read at least 64 times a period of
      // the band. Its largest value, between samples, by the parabola through the largest
      // |a| and its neighbours: for a sine at the band at most 2.2e-6 of its amplitude
      // wherever its peak falls between samples (1 - cos(pi / 64) = 0.12 % without).
      const double              top = scene.simulation.frequency_band_Hz;
      const std::size_t         up  = static_cast<std::size_t>(std::ceil(64 * top * record.dt_s()));
      const std::vector<double> acc =
        low_passed(record.acceleration_m_s2.at(0), record.dt_s(), 0.5 * top, top, up);
      double      sum        = 0;
      long        n          = 0;
      std::size_t top_sample = 0;
      for (std::size_t k = 0; k < acc.size(); ++k)
        {
          if (std::abs(acc[k]) > std::abs(acc[top_sample]))
            top_sample = k;
          const double t = record.first_sample * record.dt_s() + k * record.dt_s() / up;
          if (t >= 0 && t <= window_s)
            sum += acc[k] * acc[k], ++n;
        }
      double largest = acc.empty() ? 0.0 : std::abs(acc[top_sample]);
      if (top_sample > 0 && top_sample + 1 < acc.size())
        {
          // Through (-1, y0), (0, y1), (1, y2): the vertex at p = (y0 - y2) / (2 (y0 - 2 y1 +
          // y2)), its value y1 - (y0 - y2) p / 4.
          const double y0 = std::abs(acc[top_sample - 1]), y1 = largest,
                       y2 = std::abs(acc[top_sample + 1]), curvature = y0 - 2 * y1 + y2;
          if (curvature < 0)
            largest = y1 - (y0 - y2) * (y0 - y2) / (8 * curvature);
        }
      return {peak.frequency_Hz,
              peak.level_dB,
              r.energy.dissipated_particles_J,
              largest,
              n > 0 ? std::sqrt(sum / n) : 0.0,
              r.energy.balance_error(),
              r.wall_time_s + r.settle_wall_time_s};
    }

    struct Spread
    {
      double mean, standard_deviation, min, max;
    };

    // About the first member (the shifted algorithm): members that agree to the bit give
    // their value as the mean and a spread of exactly 0, where x/n summed n times need not.
    Spread
    spread_of(const std::vector<std::vector<double>> &members, const std::size_t figure)
    {
      Spread       s{0, 0, INFINITY, -INFINITY};
      const double n = static_cast<double>(members.size()), first = members.front()[figure];
      double       sum = 0, squares = 0;
      for (const auto &m : members)
        {
          const double d = m[figure] - first;
          sum += d, squares += d * d;
          s.min = std::min(s.min, m[figure]), s.max = std::max(s.max, m[figure]);
        }
      s.mean = first + sum / n;
      s.standard_deviation =
        members.size() > 1 ? std::sqrt(std::max(0.0, (squares - sum * sum / n) / (n - 1))) : 0.0;
      return s;
    }

    void
    write_ensemble(const std::string                      &folder,
                   const EnsembleOptions                  &o,
                   const Band                              band,
                   const std::vector<std::vector<double>> &members)
    {
      std::ofstream csv(folder + "/ensemble.csv");
      csv << "member,seed";
      for (const auto &name : figure_names)
        csv << ',' << name;
      csv << '\n';
      csv.precision(10);
      for (std::size_t m = 0; m < members.size(); ++m)
        {
          csv << m + 1 << ',' << m + 1;
          for (const double v : members[m])
            csv << ',' << v;
          csv << '\n';
        }
      std::ofstream out(folder + "/ensemble.json");
      JsonWriter    json(out);
      json.begin_object();
      json.field("scene", o.scene).field("members", static_cast<long>(members.size()));
      json.field("seeds", "Particles/Seed = 1 to " + std::to_string(members.size()));
      json.field("peak_band_low_Hz", band.low_Hz).field("peak_band_high_Hz", band.high_Hz);
      json.field("rms_window_s", o.rms_window_s);
      json.key("figures").begin_object();
      for (std::size_t f = 0; f < figure_names.size(); ++f)
        {
          const Spread s = spread_of(members, f);
          json.key(figure_names[f]).begin_object();
          json.field("mean", s.mean).field("standard_deviation", s.standard_deviation);
          json.field("min", s.min).field("max", s.max);
          json.key("members").begin_array();
          for (const auto &m : members)
            json.value(m[f]);
          json.end_array();
          json.end_object();
        }
      json.end_object();
      json.field("note",
                 "the first sensor: the strongest accelerance peak in the peak band (parabola "
                 "in dB), the particles' dissipated energy, the largest |a| and the RMS of a "
                 "over [0, rms_window_s], a low-passed to the frequency band (a raised cosine "
                 "from half the band to the band); standard deviation over members (N - 1)");
      json.end_object();
      out << "\n";
    }
  } // namespace

  int
  run_ensemble_command(const EnsembleOptions &o)
  {
    if (o.scene.empty())
      throw InputError("SCENE", "", "a scene file (.prm or .json) after 'ensemble'");
    if (o.members < 1)
      throw InputError("--members", std::to_string(o.members), "a whole number of runs, 1 or more");
    for (const auto &s : o.overrides)
      if (s.rfind("Particles/Seed", 0) == 0)
        throw InputError("--set", s, "any parameter but Particles/Seed (the members set it)");
    const Scene first = Scene::load(o.scene, o.overrides);
    if (first.sensors.empty())
      throw InputError("Sensors/Points", "", "at least one sensor (the figures are read there)");
    const Band        band   = parse_band(o.peak_band, first.simulation.frequency_band_Hz);
    const std::string folder = o.output.empty() ? "results/" + first.name + "-ensemble" : o.output;
    create_output_folder(folder);
    // The list of members; a rank of an MPI run will take its share of it.
    std::vector<std::vector<double>> figures(o.members);
    for (int m = 0; m < o.members; ++m)
      {
        std::vector<std::string> overrides = o.overrides;
        overrides.push_back("Particles/Seed=" + std::to_string(m + 1));
        const Scene scene = Scene::load(o.scene, overrides);
        char        name[32];
        std::snprintf(name, sizeof name, "/member-%02d", m + 1);
        create_output_folder(folder + name);
        CoupledSimulation simulation(scene);
        const RunResult   result =
          simulation.simulate(folder + name + "/particles.csv", folder + name + "/timeseries.csv");
        write_results(folder + name, scene, result, simulation.plate());
        if (result.status != "ok")
          {
            std::cerr << "graindamp: numerical blow-up in member " << m + 1 << ": "
                      << result.message << "\n";
            return 3;
          }
        figures[m] = member_figures(result, scene, band, o.rms_window_s);
        std::cerr << "graindamp: member " << m + 1 << " of " << o.members << ": peak "
                  << figures[m][0] << " Hz, " << figures[m][1] << " dB\n";
      }
    write_ensemble(folder, o, band, figures);
    const Spread f = spread_of(figures, 0), l = spread_of(figures, 1);
    std::cerr << "graindamp: " << o.members << " members: peak " << f.mean << " +- "
              << f.standard_deviation << " Hz, " << l.mean << " +- " << l.standard_deviation
              << " dB; results in " << folder << "\n";
    return 0;
  }
} // namespace graindamp
