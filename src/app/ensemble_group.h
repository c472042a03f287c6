// One ensemble: the members of a scene that differ only in Particles/Seed (1, 2, ..., N:
// the random arrangement, or the lattice's jitter), and the same scene without particles,
// the bare plate, to compare with. `graindamp ensemble` runs one; `graindamp sweep` one per
// value of its parameter.
//
// Its folder holds member-01/, member-02/, ... and bare-plate/ (each a run's results
// folder), and, from the members that ran to the end:
//   accelerance.csv  the H1 accelerance of the members (src/io/ensemble_average.h), its
//                    coherence, and the members' 10th, 50th and 90th percentiles in dB
//   ensemble.json    each member's status and figures (the first sensor's strongest peak in
//                    the peak band, the particles' dissipation, the peak and RMS
//                    acceleration), their mean and spread, the (1,1) peak of the H1 curve
//                    and of the bare plate, the members that failed
//   ensemble.csv     the members' figures, one row per member
//   accelerance.png  the H1 curve in its 10-90 % band over the bare plate, and the coherence
#pragma once

#include "src/app/member_runs.h"
#include "src/coupling/backend_choice.h"
#include "src/coupling/scene.h"
#include "src/io/spectral_metrics.h"

#include <optional>
#include <string>
#include <vector>

namespace graindamp
{
  struct EnsembleGroup
  {
    std::string              folder;
    std::vector<std::string> overrides; // the --set values that all its runs share
    int                      members = 1;
    Scene                    scene; // its first member's (seed 1)
    bool has_bare;   // the scene has particles and its bare plate was asked for: it runs
    int  first_task; // its tasks: the bare plate (if any), then members
    // Backend/Type = auto's choice, made once for all its runs (their overrides then name
    // the backend, and the target if it was auto's default).
    std::optional<BackendChoice> backend_choice;

    // Loads the scene (refusals are InputErrors of the scene, before anything runs) and
    // appends its runs to `tasks`.
    EnsembleGroup(const std::string       &scene_file,
                  const std::string       &folder,
                  std::vector<std::string> overrides,
                  int                      members,
                  bool                     with_bare_plate,
                  std::vector<MemberTask> &tasks);
    int
    member_task(const int m) const // m = 0 .. members - 1
    {
      return first_task + (has_bare ? 1 : 0) + m;
    }
  };

  struct GroupSettings
  {
    double      low_Hz = 20, high_Hz = 0; // the peak band; 0 = the frequency band
    bool        peak_band_given = false;  // also the window of the (1,1) peak
    double      rms_window_s    = 0.05;
    std::string title; // of the plot
  };

  struct GroupSummary
  {
    int                      ok = 0;
    std::vector<std::string> failed; // "member-03: refused: ..."
    SpectralPeak             mode_11{NAN, NAN}, bare_mode_11{NAN, NAN};
    std::string              accelerance_csv; // "" if no member ran to the end
  };

  // Writes the group's files from the outcomes of all tasks (rank 0).
  GroupSummary
  summarise_group(const EnsembleGroup              &group,
                  const std::vector<MemberOutcome> &outcomes,
                  const GroupSettings              &settings);

  // The exit status of a command whose runs ended so: 0 if every one is ok, else 3 if one
  // blew up, else 2 (refused), else 1.
  int
  exit_status(const std::vector<MemberOutcome> &outcomes);

  // "Section/Name=value" with the seed or count of a member, the form --set takes.
  std::vector<std::string>
  with_setting(std::vector<std::string> overrides, const std::string &setting);

  // --- shared by the commands that run ensembles -------------------------------------------
  // The folder of the runs: --resume DIR, else --output DIR, else results/<scene>-<kind>
  // (InputError if both are given).
  std::string
  output_folder_of_runs(const std::string &output,
                        const std::string &resume,
                        const std::string &scene_file,
                        const std::string &kind);
  // Refuses a scene whose runs have no accelerance: no sensor, no excitation, a rigid floor.
  void
  check_ensemble_scene(const Scene &scene);
  // --peak-band LOW:HIGH ("" = [20 Hz, the band]) and --rms-window.
  GroupSettings
  group_settings(const std::string &peak_band, double rms_window_s, double band_Hz);
  // The command that continues these runs: `graindamp COMMAND SCENE --set ... OPTIONS
  // --resume FOLDER`.
  std::string
  resume_command(const std::string              &command,
                 const std::string              &scene_file,
                 const std::vector<std::string> &overrides,
                 const std::vector<std::string> &options,
                 const std::string              &folder);
  // The options of the group's figures as the command line gives them (--peak-band,
  // --rms-window, --no-bare-plate), for the command that continues the runs.
  std::vector<std::string>
  group_options(const std::string &peak_band, double rms_window_s, bool bare_plate);
  // If a run was stopped by a signal: says so, and how to continue, and returns 128 + the
  // signal; else 0.
  int
  stopped_status(const std::vector<MemberOutcome> &outcomes, const std::string &resume);
  // Names each failed run on stderr.
  void
  report_failures(const std::vector<std::string> &failed);
} // namespace graindamp
