#include "src/app/sweep_command.h"

#include "src/app/cli.h"
#include "src/app/ensemble_group.h"
#include "src/app/results_writer.h"
#include "src/base/errors.h"
#include "src/base/json_writer.h"
#include "src/base/text.h"

#include <cctype>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>

namespace graindamp
{
  namespace
  {
    struct Sweep
    {
      std::string              parameter;
      std::vector<std::string> values;
    };

    Sweep
    parse_over(const std::string &over)
    {
      const std::string accepted = "\"Section/Name=v1,v2,...\": a parameter of the scene and "
                                   "one or more values, separated by commas";
      const auto        equals   = over.find('=');
      if (equals == std::string::npos || equals == 0)
        throw InputError("--over", over, accepted);
      Sweep s{trim(over.substr(0, equals)), {}};
      for (const std::string &v : split(over.substr(equals + 1), ','))
        if (!trim(v).empty())
          s.values.push_back(trim(v));
      if (s.values.empty() || s.parameter.find('/') == std::string::npos)
        throw InputError("--over", over, accepted);
      if (s.parameter == "Particles/Seed")
        throw InputError("--over",
                         over,
                         "a parameter other than Particles/Seed (the members of an ensemble "
                         "differ in it: graindamp ensemble)");
      return s;
    }

    // "Excitation/Peak force" = "20" -> "peak-force-20": the name's last part and the value,
    // lower case, anything but letters, digits, '.', '+' and '-' as '-'.
    std::string
    value_folder(const std::string &parameter, const std::string &value)
    {
      std::string name = parameter.substr(parameter.rfind('/') + 1) + "-" + value, folder;
      for (const char c : name)
        {
          const auto u = static_cast<unsigned char>(c);
          const char d = std::isalnum(u) || c == '.' || c == '+' || c == '-' ?
                           static_cast<char>(std::tolower(u)) :
                           '-';
          if (!(d == '-' && !folder.empty() && folder.back() == '-'))
            folder += d;
        }
      return folder;
    }

    void
    write_sweep_files(const std::string               &folder,
                      const Sweep                     &sweep,
                      const std::string               &unit,
                      const std::vector<std::string>  &value_folders,
                      const std::vector<GroupSummary> &summaries)
    {
      std::ofstream csv(folder + "/sweep.csv");
      csv << "value,folder,members_averaged,mode_11_frequency_Hz,mode_11_level_dB,"
             "bare_mode_11_frequency_Hz,bare_mode_11_level_dB,frequency_shift_Hz,"
             "level_change_dB\n";
      csv.precision(10);
      for (std::size_t k = 0; k < summaries.size(); ++k)
        {
          const GroupSummary &s = summaries[k];
          csv << sweep.values[k] << ',' << value_folders[k] << ',' << s.ok << ','
              << s.mode_11.frequency_Hz << ',' << s.mode_11.level_dB << ','
              << s.bare_mode_11.frequency_Hz << ',' << s.bare_mode_11.level_dB << ','
              << s.mode_11.frequency_Hz - s.bare_mode_11.frequency_Hz << ','
              << s.mode_11.level_dB - s.bare_mode_11.level_dB << '\n';
        }
      std::ofstream out(folder + "/sweep.json");
      JsonWriter    json(out);
      json.begin_object();
      json.field("parameter", sweep.parameter);
      json.field("unit", unit);
      json.key("values").begin_array();
      for (std::size_t k = 0; k < summaries.size(); ++k)
        {
          const GroupSummary &s = summaries[k];
          json.begin_object();
          json.field("value", sweep.values[k]).field("folder", value_folders[k]);
          json.field("members_averaged", static_cast<long>(s.ok));
          json.field("mode_11_frequency_Hz", s.mode_11.frequency_Hz);
          json.field("mode_11_level_dB", s.mode_11.level_dB);
          json.field("bare_mode_11_frequency_Hz", s.bare_mode_11.frequency_Hz);
          json.field("bare_mode_11_level_dB", s.bare_mode_11.level_dB);
          json.key("failed").begin_array();
          for (const auto &f : s.failed)
            json.value(f);
          json.end_array();
          json.end_object();
        }
      json.end_array();
      json.end_object();
      out << "\n";
    }
  } // namespace

  int
  run_sweep_command(const SweepOptions &o)
  {
    if (o.scene.empty())
      throw InputError("SCENE", "", "a scene file (.prm or .json) after 'sweep'");
    if (o.over.empty())
      throw InputError("--over", "", "\"Section/Name=v1,v2,...\": the parameter to sweep");
    if (o.members < 1)
      throw InputError("--members", std::to_string(o.members), "a whole number of runs, 1 or more");
    const Sweep sweep = parse_over(o.over);
    for (const auto &s : o.overrides)
      if (s.rfind("Particles/Seed", 0) == 0)
        throw InputError("--set", s, "any parameter but Particles/Seed (the members set it)");
    const std::string          folder = output_folder_of_runs(o.output, o.resume, o.scene, "sweep");
    std::vector<MemberTask>    tasks;
    std::vector<EnsembleGroup> groups;
    std::vector<std::string>   value_folders;
    std::set<std::string>      taken;
    for (const std::string &value : sweep.values)
      {
        std::string name = value_folder(sweep.parameter, value);
        while (!taken.insert(name).second)
          name += "-again";
        value_folders.push_back(name);
        groups.emplace_back(o.scene,
                            folder + "/" + name,
                            with_setting(o.overrides, sweep.parameter + "=" + value),
                            o.members,
                            o.bare_plate,
                            tasks);
        check_ensemble_scene(groups.back().scene);
      }
    const std::vector<MemberOutcome> outcomes =
      run_members(o.scene, tasks, !o.resume.empty(), folder);
    std::vector<std::string> options = {"--over", o.over, "--members", std::to_string(o.members)};
    for (const auto &option : group_options(o.peak_band, o.rms_window_s, o.bare_plate))
      options.push_back(option);
    int status = 0;
    if (this_rank() == 0)
      try
        {
          status = stopped_status(outcomes,
                                  resume_command("sweep", o.scene, o.overrides, options, folder));
          if (status == 0)
            {
              std::vector<GroupSummary> summaries;
              for (std::size_t k = 0; k < groups.size(); ++k)
                {
                  GroupSettings g = group_settings(o.peak_band,
                                                   o.rms_window_s,
                                                   groups[k].scene.simulation.frequency_band_Hz);
                  g.title = groups[k].scene.name + ": " + sweep.parameter + " = " + sweep.values[k];
                  summaries.push_back(summarise_group(groups[k], outcomes, g));
                  report_failures(summaries.back().failed);
                  std::cerr << "graindamp: " << sweep.parameter << " = " << sweep.values[k]
                            << ": (1,1) peak " << summaries.back().mode_11.frequency_Hz << " Hz, "
                            << summaries.back().mode_11.level_dB << " dB\n";
                }
              write_sweep_files(folder,
                                sweep,
                                groups.front().scene.parameters->unit(sweep.parameter),
                                value_folders,
                                summaries);
              if (groups.front().scene.output.plots)
                run_plot_script("plot_sweep.py", folder, groups.front().scene.name);
              std::cerr << "graindamp: sweep of " << sweep.parameter << " over "
                        << sweep.values.size() << " values; results in " << folder << "\n";
              status = exit_status(outcomes);
            }
        }
      catch (const std::exception &e)
        {
          std::cerr << "graindamp: error: " << e.what() << "\n";
          status = 1;
        }
    return broadcast_from_root(status);
  }
} // namespace graindamp
