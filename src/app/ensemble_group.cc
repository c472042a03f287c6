#include "src/app/ensemble_group.h"

#include "src/app/results_writer.h"
#include "src/base/errors.h"
#include "src/base/json_writer.h"
#include "src/base/text.h"
#include "src/io/ensemble_average.h"
#include "src/io/spectra.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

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

    std::string
    member_name(const int m)
    {
      char name[32];
      std::snprintf(name, sizeof name, "member-%02d", m + 1);
      return name;
    }

    // A member's spectra on the accelerance's bins: F, and A = H F at each sensor.
    MemberSpectra
    spectra_of(const MemberOutcome &o, const Scene &scene)
    {
      const Accelerance a = compute_accelerance(o.record,
                                                scene.output.exponential_window_s,
                                                scene.maximum_output_frequency_Hz());
      MemberSpectra     s{a.frequency_Hz, a.force_spectrum_N_s, {}};
      for (const auto &h : a.accelerance)
        {
          std::vector<std::complex<double>> acceleration(h.size());
          for (std::size_t k = 0; k < h.size(); ++k)
            acceleration[k] = h[k] * a.force_spectrum_N_s[k];
          s.acceleration_m_s.push_back(std::move(acceleration));
        }
      return s;
    }

    FrequencyResponse
    first_sensor(const std::vector<double>               &frequency_Hz,
                 const std::vector<std::complex<double>> &h)
    {
      FrequencyResponse curve;
      curve.frequency_Hz = frequency_Hz;
      curve.accelerance  = h;
      return curve;
    }

    FrequencyResponse
    first_sensor(const MemberSpectra &s)
    {
      std::vector<std::complex<double>> h(s.frequency_Hz.size());
      for (std::size_t k = 0; k < h.size(); ++k)
        h[k] = s.acceleration_m_s.at(0)[k] / s.force_N_s[k];
      return first_sensor(s.frequency_Hz, h);
    }

    // The largest |a| (between samples, by the parabola through the largest sample and its
    // neighbours) and the RMS over [0, window] of the acceleration low-passed to the band.
    std::pair<double, double>
    acceleration_figures(const DecimatedRecord &record, const Scene &scene, const double window_s)
    {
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
      return {largest, n > 0 ? std::sqrt(sum / n) : 0.0};
    }

    std::vector<double>
    member_figures(const MemberOutcome &o,
                   const MemberSpectra &s,
                   const Scene         &scene,
                   const GroupSettings &g)
    {
      const double       high   = g.high_Hz > 0 ? g.high_Hz : scene.simulation.frequency_band_Hz;
      const SpectralPeak peak   = strongest_peak(first_sensor(s), g.low_Hz, high);
      const auto [largest, rms] = acceleration_figures(o.record, scene, g.rms_window_s);
      return {peak.frequency_Hz,
              peak.level_dB,
              o.dissipated_particles_J,
              largest,
              rms,
              o.balance_error,
              o.wall_time_s};
    }

    // The (1,1) bending peak, the lowest of the bare plate that the first sensor sees: the
    // bare plate's lowest peak of 3 dB prominence in the peak band, and of a loaded curve
    // its strongest peak from 1/1.5 of that frequency (particles lower it) to the geometric
    // mean of it and the bare plate's next peak. With a peak band given, the strongest
    // peak in it.
    SpectralPeak
    mode_11_peak(const FrequencyResponse &curve,
                 const FrequencyResponse &bare,
                 const double             low_Hz,
                 const double             high_Hz,
                 const bool               band_given)
    {
      if (band_given)
        return strongest_peak(curve, low_Hz, high_Hz);
      const std::vector<SpectralPeak> peaks = find_peaks(bare, low_Hz, high_Hz, 3.0);
      if (peaks.empty())
        return {NAN, NAN};
      const double f   = peaks[0].frequency_Hz;
      const double top = peaks.size() > 1 ? std::sqrt(f * peaks[1].frequency_Hz) : high_Hz;
      return strongest_peak(curve, std::max(low_Hz, f / 1.5), top);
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
    write_members_csv(const std::string                      &path,
                      const std::vector<int>                 &ok_members,
                      const std::vector<std::vector<double>> &figures)
    {
      std::ofstream csv(path);
      csv << "member,seed";
      for (const auto &name : figure_names)
        csv << ',' << name;
      csv << '\n';
      csv.precision(10);
      for (std::size_t j = 0; j < ok_members.size(); ++j)
        {
          csv << ok_members[j] + 1 << ',' << ok_members[j] + 1;
          for (const double v : figures[j])
            csv << ',' << v;
          csv << '\n';
        }
    }

    void
    write_peak(JsonWriter &json, const std::string &key, const SpectralPeak &p)
    {
      json.key(key).begin_object();
      json.field("frequency_Hz", p.frequency_Hz).field("level_dB", p.level_dB);
      json.end_object();
    }

    struct Averages
    {
      std::vector<int>                 ok_members;
      std::vector<std::vector<double>> figures; // per ok member
      double                           mean_coherence = NAN;
    };

    void
    write_ensemble_json(const std::string                &path,
                        const EnsembleGroup              &group,
                        const std::vector<MemberOutcome> &outcomes,
                        const GroupSettings              &g,
                        const Averages                   &a,
                        const GroupSummary               &summary)
    {
      std::ofstream out(path);
      JsonWriter    json(out);
      json.begin_object();
      json.field("scene", group.scene.name).field("members", static_cast<long>(group.members));
      json.field("members_averaged", static_cast<long>(a.ok_members.size()));
      json.field("seeds", "Particles/Seed = 1 to " + std::to_string(group.members));
      json.key("set").begin_array();
      for (const auto &s : group.overrides)
        json.value(s);
      json.end_array();
      if (group.backend_choice)
        write_backend_choice(json, *group.backend_choice);
      json.field("peak_band_low_Hz", g.low_Hz)
        .field("peak_band_high_Hz",
               g.high_Hz > 0 ? g.high_Hz : group.scene.simulation.frequency_band_Hz);
      json.field("rms_window_s", g.rms_window_s);
      json.key("runs").begin_array();
      for (int m = -1; m < group.members; ++m)
        {
          if (m < 0 && !group.has_bare)
            continue;
          const MemberOutcome &o = outcomes[m < 0 ? group.first_task : group.member_task(m)];
          json.begin_object();
          json.field("folder", m < 0 ? "bare-plate" : member_name(m));
          if (m >= 0)
            json.field("seed", static_cast<long>(m + 1));
          json.field("status", o.status).field("message", o.message);
          json.field("kept_from_earlier_run", o.kept);
          json.end_object();
        }
      json.end_array();
      json.key("failed").begin_array();
      for (const auto &f : summary.failed)
        json.value(f);
      json.end_array();
      if (!a.ok_members.empty())
        {
          json.key("figures").begin_object();
          for (std::size_t f = 0; f < figure_names.size(); ++f)
            {
              const Spread s = spread_of(a.figures, f);
              json.key(figure_names[f]).begin_object();
              json.field("mean", s.mean).field("standard_deviation", s.standard_deviation);
              json.field("min", s.min).field("max", s.max);
              json.key("members").begin_array();
              for (const auto &m : a.figures)
                json.value(m[f]);
              json.end_array();
              json.end_object();
            }
          json.end_object();
          json.key("h1").begin_object();
          write_peak(json, "mode_11", summary.mode_11);
          json.field("mean_coherence_in_peak_band", a.mean_coherence);
          json.end_object();
        }
      if (group.has_bare)
        write_peak(json, "bare_plate_mode_11", summary.bare_mode_11);
      json.field("note",
                 "the first sensor: the strongest accelerance peak in the peak band (parabola "
                 "in dB), the particles' dissipated energy, the largest |a| and the RMS of a "
                 "over [0, rms_window_s], a low-passed to the frequency band (a raised cosine "
                 "from half the band to the band); standard deviation over members (N - 1); "
                 "h1: the H1 accelerance sum conj(F) A / sum |F|^2 of the members that ran to "
                 "the end, its (1,1) peak the strongest from 1/1.5 of the bare plate's lowest "
                 "peak (3 dB prominence, in the peak band) to the geometric mean of that and "
                 "the next");
      json.end_object();
      out << "\n";
    }
  } // namespace

  std::vector<std::string>
  with_setting(std::vector<std::string> overrides, const std::string &setting)
  {
    overrides.push_back(setting);
    return overrides;
  }

  EnsembleGroup::EnsembleGroup(const std::string       &scene_file,
                               const std::string       &folder_,
                               std::vector<std::string> overrides_,
                               const int                members_,
                               const bool               with_bare_plate,
                               std::vector<MemberTask> &tasks)
    : folder(folder_)
    , overrides(std::move(overrides_))
    , members(members_)
    , scene(Scene::load(scene_file, with_setting(overrides, "Particles/Seed=1")))
    , has_bare(with_bare_plate && scene.particles.total_count() > 0)
    , first_task(static_cast<int>(tasks.size()))
  {
    // Backend/Type = auto chooses once for the whole group, on rank 0, for every rank: every
    // run (the bare plate too) is then on the same backend at the same target, whatever a
    // member's run leaves in the mode cache for the next one's forecast and whatever another
    // rank's cache or memory would have said.
    if (scene.backend_type() == "auto")
      {
        std::string chosen, settings, target, error;
        if (this_rank() == 0)
          try
            {
              backend_choice = choose_backend(scene);
              chosen         = backend_choice->chosen;
              for (const std::string &setting : backend_choice->chosen_settings)
                settings += setting + "\n";
              if (backend_choice->target_is_default)
                target = format_number(backend_choice->target);
            }
          catch (const InputError &e)
            {
              error = e.what();
            }
        error = broadcast_text_from_root(error);
        if (!error.empty())
          throw InputError(error);
        overrides.push_back("Backend/Type=" + broadcast_text_from_root(chosen));
        // The model alternative chosen (fem's Theory = mindlin), as explicit settings.
        std::istringstream lines(broadcast_text_from_root(settings));
        for (std::string setting; std::getline(lines, setting);)
          overrides.push_back(setting);
        if (const std::string t = broadcast_text_from_root(target); !t.empty())
          overrides.push_back("Simulation/Accuracy=" + t);
      }
    if (has_bare)
      tasks.push_back({folder + "/bare-plate", with_setting(overrides, "Particles/Count=0")});
    for (int m = 0; m < members; ++m)
      tasks.push_back({folder + "/" + member_name(m),
                       with_setting(overrides, "Particles/Seed=" + std::to_string(m + 1))});
  }

  GroupSummary
  summarise_group(const EnsembleGroup              &group,
                  const std::vector<MemberOutcome> &outcomes,
                  const GroupSettings              &g)
  {
    GroupSummary summary;
    const Scene &scene = group.scene;
    const double high  = g.high_Hz > 0 ? g.high_Hz : scene.simulation.frequency_band_Hz;
    Averages     a;
    std::vector<MemberSpectra> spectra;
    for (int m = 0; m < group.members; ++m)
      {
        const MemberOutcome &o = outcomes[group.member_task(m)];
        if (!o.ok())
          {
            summary.failed.push_back(member_name(m) + ": " + o.status +
                                     (o.message.empty() ? "" : ": " + o.message));
            continue;
          }
        spectra.push_back(spectra_of(o, scene));
        a.ok_members.push_back(m);
        a.figures.push_back(member_figures(o, spectra.back(), scene, g));
      }
    FrequencyResponse bare;
    if (group.has_bare)
      {
        const MemberOutcome &o = outcomes[group.first_task];
        if (o.ok())
          bare = first_sensor(spectra_of(o, scene));
        else
          summary.failed.push_back("bare-plate: " + o.status +
                                   (o.message.empty() ? "" : ": " + o.message));
      }
    summary.ok = static_cast<int>(a.ok_members.size());
    if (!spectra.empty())
      {
        std::vector<const MemberSpectra *> members;
        for (const auto &s : spectra)
          members.push_back(&s);
        const EnsembleAccelerance e = average_members(members);
        std::vector<std::string>  names;
        for (const auto &s : scene.sensors)
          names.push_back(s.name);
        summary.accelerance_csv = group.folder + "/accelerance.csv";
        write_ensemble_accelerance(summary.accelerance_csv, e, names);
        const FrequencyResponse h1 = first_sensor(e.frequency_Hz, e.h1.at(0));
        // Without particles the members are the bare plate.
        const FrequencyResponse &reference = bare.frequency_Hz.empty() ? h1 : bare;
        summary.mode_11 = mode_11_peak(h1, reference, g.low_Hz, high, g.peak_band_given);
        double sum      = 0;
        int    n        = 0;
        for (std::size_t k = 0; k < e.frequency_Hz.size(); ++k)
          if (e.frequency_Hz[k] >= g.low_Hz && e.frequency_Hz[k] <= high)
            sum += e.coherence[0][k], ++n;
        a.mean_coherence = n > 0 ? sum / n : NAN;
      }
    if (!bare.frequency_Hz.empty())
      summary.bare_mode_11 = mode_11_peak(bare, bare, g.low_Hz, high, g.peak_band_given);
    write_ensemble_json(group.folder + "/ensemble.json", group, outcomes, g, a, summary);
    write_members_csv(group.folder + "/ensemble.csv", a.ok_members, a.figures);
    if (!spectra.empty() && scene.output.plots)
      run_plot_script("plot_ensemble.py", group.folder, g.title);
    return summary;
  }

  std::string
  output_folder_of_runs(const std::string &output,
                        const std::string &resume,
                        const std::string &scene_file,
                        const std::string &kind)
  {
    if (!resume.empty() && !output.empty())
      throw InputError("--output",
                       output,
                       "no --output with --resume: the runs continue in the folder they were "
                       "stopped in, " +
                         resume);
    if (!resume.empty())
      {
        if (!std::filesystem::is_directory(resume))
          throw InputError("--resume", resume, "the folder of stopped runs: no such folder");
        return resume;
      }
    return !output.empty() ?
             output :
             "results/" + std::filesystem::path(scene_file).stem().string() + "-" + kind;
  }

  void
  check_ensemble_scene(const Scene &scene)
  {
    if (scene.sensors.empty())
      throw InputError("Sensors/Points", "", "at least one sensor (the accelerance is read there)");
    if (!scene.excitation.active())
      throw InputError("Excitation/Shape",
                       scene.parameters->get("Excitation/Shape"),
                       "an excitation with a peak force other than 0: an ensemble's accelerance "
                       "is the acceleration over the force");
    if (scene.parameters->get("Backend/Type") == "rigid")
      throw InputError("Backend/Type",
                       "rigid",
                       "a backend whose plate deforms (an ensemble's accelerance is the plate's)");
  }

  GroupSettings
  group_settings(const std::string &peak_band, const double rms_window_s, const double band_Hz)
  {
    GroupSettings g;
    g.rms_window_s = rms_window_s;
    g.high_Hz      = band_Hz;
    if (peak_band.empty())
      return g;
    const auto parts = split(peak_band, ':');
    double     low = 0, high = 0;
    if (parts.size() != 2 || !parse_double(parts[0], low) || !parse_double(parts[1], high) ||
        !(low >= 0) || !(high > low))
      throw InputError("--peak-band", peak_band, "LOW:HIGH in Hz, 0 <= LOW < HIGH");
    g.low_Hz = low, g.high_Hz = high, g.peak_band_given = true;
    return g;
  }

  std::string
  resume_command(const std::string              &command,
                 const std::string              &scene_file,
                 const std::vector<std::string> &overrides,
                 const std::vector<std::string> &options,
                 const std::string              &folder)
  {
    std::string text = "graindamp " + command + " " + shell_quote(scene_file);
    for (const std::string &value : overrides)
      text += " --set " + shell_quote(value);
    for (const std::string &option : options)
      text += " " + shell_quote(option);
    return text + " --resume " + shell_quote(folder);
  }

  std::vector<std::string>
  group_options(const std::string &peak_band, const double rms_window_s, const bool bare_plate)
  {
    std::vector<std::string> options;
    if (!peak_band.empty())
      options.insert(options.end(), {"--peak-band", peak_band});
    if (rms_window_s != GroupSettings{}.rms_window_s)
      options.insert(options.end(), {"--rms-window", format_display(rms_window_s)});
    if (!bare_plate)
      options.push_back("--no-bare-plate");
    return options;
  }

  int
  stopped_status(const std::vector<MemberOutcome> &outcomes, const std::string &resume)
  {
    for (const auto &o : outcomes)
      if (o.status == "interrupted")
        {
          std::cerr << "graindamp: stopped: " << o.message
                    << "\ngraindamp: continue with: " << resume << "\n";
          return 128 + o.stop_signal;
        }
    return 0;
  }

  void
  report_failures(const std::vector<std::string> &failed)
  {
    for (const auto &f : failed)
      std::cerr << "graindamp: left out of the average: " << f << "\n";
  }

  int
  exit_status(const std::vector<MemberOutcome> &outcomes)
  {
    int status = 0;
    for (const auto &o : outcomes)
      {
        if (o.status == "blow-up" || o.status == "coupling unstable")
          return 3;
        if (o.status == "refused")
          status = 2;
        else if (!o.ok() && status == 0)
          status = 1;
      }
    return status;
  }
} // namespace graindamp
