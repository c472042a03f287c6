// VTK XML files for ParaView (ASCII, readable by VTK's own readers):
//   .vtr  a rectilinear grid: the plate's surface on a tensor grid of its plane (only the
//         two coordinate axes are stored, not every point)
//   .vtp  poly data: the particles as points (vertices), the container as an outline (lines)
//   .pvd  a collection: the time series of one kind of file, each file with its time
// Arrays are named with their units as in the CSVs (w_m, v_m_s, radius_m, velocity_m_s, ...).
#pragma once

#include "src/dem/container.h"
#include "src/dem/particle_arrays.h"

#include <string>
#include <utility>
#include <vector>

namespace graindamp
{
  using NamedField = std::pair<std::string, std::vector<double>>; // one value per point

  // Points (x[i], y[j], 0), numbered i + nx j, as a rectilinear grid.
  void
  write_vtr_grid(const std::string             &file,
                 const std::vector<double>     &x,
                 const std::vector<double>     &y,
                 const std::vector<NamedField> &fields);

  // The particles as points with radius_m, velocity_m_s (3 components), angular_velocity_rad_s
  // (3 components), id and species (1, 2, ...).
  void
  write_vtp_particles(const std::string &file, const ParticleArrays &particles);

  // The container's box as its 12 edges, from the plate's top surface at rest (z = h/2) to
  // its lid.
  void
  write_vtp_container(const std::string &file, const ContainerGeometry &box, double plate_top_m);

  // A collection of `entries` (time s, file name relative to the .pvd's folder).
  void
  write_pvd(const std::string &file, const std::vector<std::pair<double, std::string>> &entries);
} // namespace graindamp
