#include "src/app/ensemble_command.h"

#include "src/app/cli.h"
#include "src/app/ensemble_group.h"
#include "src/base/errors.h"
#include "src/base/text.h"

#include <iostream>

namespace graindamp
{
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
    const std::string       folder = output_folder_of_runs(o.output, o.resume, o.scene, "ensemble");
    std::vector<MemberTask> tasks;
    const EnsembleGroup     group(o.scene, folder, o.overrides, o.members, o.bare_plate, tasks);
    check_ensemble_scene(group.scene);
    GroupSettings settings =
      group_settings(o.peak_band, o.rms_window_s, group.scene.simulation.frequency_band_Hz);
    settings.title = group.scene.name + ": " + std::to_string(o.members) + " members";
    const std::vector<MemberOutcome> outcomes =
      run_members(o.scene, tasks, !o.resume.empty(), folder);
    std::vector<std::string> options = {"--members", std::to_string(o.members)};
    for (const auto &option : group_options(o.peak_band, o.rms_window_s, o.bare_plate))
      options.push_back(option);
    int status = 0;
    if (this_rank() == 0)
      try
        {
          status =
            stopped_status(outcomes,
                           resume_command("ensemble", o.scene, o.overrides, options, folder));
          if (status == 0)
            {
              const GroupSummary s = summarise_group(group, outcomes, settings);
              report_failures(s.failed);
              std::cerr << "graindamp: " << s.ok << " of " << o.members
                        << " members averaged (H1): (1,1) peak " << s.mode_11.frequency_Hz
                        << " Hz, " << s.mode_11.level_dB << " dB";
              if (group.has_bare)
                std::cerr << " (bare plate " << s.bare_mode_11.frequency_Hz << " Hz, "
                          << s.bare_mode_11.level_dB << " dB)";
              std::cerr << "; results in " << folder << "\n";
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
