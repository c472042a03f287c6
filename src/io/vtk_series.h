// The ParaView output of a run (Output/VTK interval > 0): in the results folder's vtk/,
//   plate-NNNNNN.vtr|.vtu   the plate's surface at frame N (PlateModel::write_surface_picture:
//                           w_m and v_m_s on the backend's grid or mesh)
//   particles-NNNNNN.vtp    the particles as points: radius_m, velocity_m_s,
//                           angular_velocity_rad_s, id, species
//   container.vtp           the container's outline (it rides on the plate, which moves by
//                           micrometres: drawn at rest)
//   plate.pvd, particles.pvd, container.pvd   the time series ParaView opens, rewritten at
//                           every frame, so that they list the frames written so far (a
//                           stopped or blown-up run's too)
// Frame N is the state at t = N stride dt, from t = 0 (the settled particles) on.
#pragma once

#include "src/dem/container.h"
#include "src/dem/particle_arrays.h"
#include "src/plate/plate_description.h"
#include "src/plate/plate_model.h"

#include <string>

namespace graindamp
{
  class VtkSeries
  {
  public:
    // Frames every `stride` plate steps of `dt` s into `folder` (created), the container's
    // outline written once if there is one.
    VtkSeries(const std::string       &folder,
              long                     stride,
              double                   dt,
              const PlateDescription  &plate,
              const ContainerGeometry &container,
              bool                     has_particles);

    long
    stride() const
    {
      return stride_;
    }
    // The frame of plate step `step` (a multiple of the stride); `particles` may be null.
    void
    write_frame(long step, const PlateModel &plate, const ParticleArrays *particles);

  private:
    std::string      folder_;
    long             stride_;
    double           dt_;
    PlateDescription plate_;
    bool             has_particles_, has_container_;
    std::string      plate_extension_;

    void
    write_collections(long last_frame) const;
  };
} // namespace graindamp
