// The run's snapshots in time: particles.csv every Output/Particle interval and the ParaView
// frames every Output/VTK interval (src/io/vtk_series.h), each taken at the start of a plate
// step of the run proper.
#pragma once

#include "src/coupling/run_result.h"
#include "src/coupling/scene.h"
#include "src/dem/dem.h"
#include "src/io/vtk_series.h"
#include "src/plate/plate_model.h"

#include <fstream>
#include <memory>
#include <string>

namespace graindamp
{
  class RunSnapshots
  {
  public:
    // particles.csv at `particles_csv` (none if empty or without particles), cut back to
    // `particles_offset` bytes when resuming from `checkpoint` (-1: a new file); the frames
    // in `vtk_folder` (none if empty).
    void
    open(const Scene       &scene,
         const DemModel    *dem,
         double             plate_step_s,
         const std::string &particles_csv,
         long               particles_offset,
         const std::string &checkpoint,
         const std::string &vtk_folder);
    // At the start of step n (time t) of the run: the snapshots due, their wall time added to
    // the output's.
    void
    take(long n, double t, const PlateModel &plate, const DemModel *dem, RunTimings &timings);
    // particles.csv flushed and on the disk: its bytes so far (-1 if none is written).
    long
    flush_particles();
    // Closes particles.csv, checking that everything was written (`check`).
    void
    close(bool check = true);

  private:
    std::ofstream              particles_out_;
    std::string                particles_path_;
    long                       particle_stride_ = 0;
    std::unique_ptr<VtkSeries> vtk_;
  };
} // namespace graindamp
