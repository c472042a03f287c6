// Checkpoints of a run, for `graindamp run SCENE --resume DIR`.
//
// A checkpoint is one file in the results folder, checkpoint-NNNNNNNNNN.bin, NNNNNNNNNN the
// plate steps taken since the start of the plan (settling counted): a header, then the
// run's whole state as CoupledSimulation writes it (the step and phase, the energy
// accounts, the records with the filters' states and the byte lengths of timeseries.csv
// and particles.csv so far, the coupler, the plate, the particles). The header names
//   - the format of the file (checkpoint_format below, raised whenever the layout of any
//     block changes),
//   - the build that wrote it (generated/build_version.h: version, commit, "-dirty" for
//     uncommitted changes, compiler, build type): another build may compute other bits,
//     and a continued run is only worth having if it is bit-identical to an
//     uninterrupted one,
//   - the scene's parameters, "path=value" lines (every parsed value, but those that do
//     not reach the run's state: Output/Directory, Plots, Checkpoint interval),
// and resume_header() refuses a checkpoint whose format, build or scene differ, saying
// which: for a scene, the parameters whose values differ, with both values.
//
// Writing is atomic: the bytes go to a temporary file in the same folder
// (checkpoint-NNNNNNNNNN.bin.tmp), which is flushed and fsync'ed, then renamed over its
// final name and the folder fsync'ed; only then are the older checkpoints removed. A run
// killed at any moment leaves the last complete checkpoint (and perhaps a temporary file,
// which is never read).
#pragma once

#include "src/base/parameters.h"

#include <cstdint>
#include <fstream>
#include <istream>
#include <ostream>
#include <string>

namespace graindamp::checkpoint
{
  constexpr int checkpoint_format = 9; // 9: boundary contacts hold a history only while they stand

  // The build that runs (generated/build_version.h).
  std::string
  build_version();
  // "path=value\n" of the parameters that reach the run's state, in declaration order.
  std::string
  scene_text(const ParameterSet &parameters);
  // The parameters whose values differ between two scene_text()s, "P = 'a' (the
  // checkpoint's: 'b')", joined by "; "; "" if none does.
  std::string
  scene_differences(const std::string &checkpoint, const std::string &here);

  struct Header
  {
    int         format = checkpoint_format;
    std::string build;
    std::string scene;    // scene_text() of the run that wrote it
    long        step = 0; // plate steps since the start of the plan
    // The backend its plate is of (Backend/Type = auto: the one the run chose).
    std::string plate_backend;
  };
  void
  write_header(std::ostream &out, const Header &header);
  // Throws std::runtime_error if the bytes are not a checkpoint's header.
  Header
  read_header(std::istream &in);

  // The newest checkpoint in `folder` (the largest step), "" if there is none.
  std::string
  latest(const std::string &folder);
  // Reads the header of `file` and refuses (InputError naming --resume, exit status 2) a
  // file that is not a checkpoint, or one of another format, build or scene.
  Header
  resume_header(const std::string &file, const ParameterSet &parameters);

  // Writes `bytes` as the checkpoint of step `step` in `folder`, atomically, and removes the
  // older ones; returns its path. Test hook: with the environment variable
  // GRAINDAMP_TEST_KILL_IN_CHECKPOINT_AT_STEP = step, the process kills itself (SIGKILL)
  // between the complete temporary file and the rename.
  std::string
  write(const std::string &folder, long step, const std::string &bytes);

  // Removes the checkpoints of `folder` (and their temporary files): of a complete run.
  void
  remove_all(const std::string &folder);

  // Flushes what the system holds of `path` to the disk (fsync): a CSV file that a
  // checkpoint says is this long must be.
  void
  sync_file(const std::string &path);
  // `out`, written to `path`, flushed and on the disk: its bytes so far (-1 if it is not
  // open).
  long
  flush_to_disk(std::ofstream &out, const std::string &path);
} // namespace graindamp::checkpoint
