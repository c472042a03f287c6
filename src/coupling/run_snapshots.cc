#include "src/coupling/run_snapshots.h"

#include "src/base/stopwatch.h"
#include "src/coupling/checkpoint.h"
#include "src/coupling/run_recorder.h"
#include "src/io/record_rows.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace graindamp
{
  void
  RunSnapshots::open(const Scene       &scene,
                     const DemModel    *dem,
                     const double       dt,
                     const std::string &path,
                     const long         particles_offset,
                     const std::string &checkpoint,
                     const std::string &vtk_folder)
  {
    if (dem && scene.output.particle_interval_s > 0 && !path.empty())
      {
        particles_path_ = path;
        if (particles_offset >= 0)
          {
            truncate_to(path, particles_offset, checkpoint);
            particles_out_.open(path, std::ios::app);
          }
        else
          {
            particles_out_.open(path);
            particles_out_ << particle_rows_header;
          }
        if (!particles_out_)
          throw std::runtime_error("cannot write " + path);
        particle_stride_ = std::max(1L, std::lround(scene.output.particle_interval_s / dt));
      }
    if (scene.output.vtk_interval_s > 0 && !vtk_folder.empty())
      vtk_ =
        std::make_unique<VtkSeries>(vtk_folder,
                                    std::max(1L, std::lround(scene.output.vtk_interval_s / dt)),
                                    dt,
                                    scene.plate,
                                    scene.container,
                                    dem != nullptr);
  }

  void
  RunSnapshots::take(const long        n,
                     const double      t,
                     const PlateModel &plate,
                     const DemModel   *dem,
                     RunTimings       &timings)
  {
    if (particle_stride_ > 0 && n % particle_stride_ == 0)
      {
        const auto out_start = stopwatch::now();
        write_particle_rows(particles_out_, t, dem->particles());
        timings.output_s += stopwatch::seconds_since(out_start);
      }
    if (vtk_ && n % vtk_->stride() == 0)
      {
        const auto out_start = stopwatch::now();
        vtk_->write_frame(n, plate, dem ? &dem->particles() : nullptr);
        timings.output_s += stopwatch::seconds_since(out_start);
      }
  }

  long
  RunSnapshots::flush_particles()
  {
    return checkpoint::flush_to_disk(particles_out_, particles_path_);
  }

  void
  RunSnapshots::close(const bool check)
  {
    if (!particles_out_.is_open())
      return;
    particles_out_.close();
    if (check && !particles_out_)
      throw std::runtime_error("cannot write " + particles_path_);
  }
} // namespace graindamp
