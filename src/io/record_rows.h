// The rows of a run's records as CSV, streamed while the run goes (and written from a kept
// record by src/app/results_writer.h): timeseries.csv's header and rows, particles.csv's
// rows. Numbers with 10 significant digits.
#pragma once

#include "src/dem/particle_arrays.h"

#include <ostream>
#include <string>
#include <vector>

namespace graindamp
{
  // x with 10 significant digits, then `separator`.
  void
  write_csv_number(std::ostream &out, double x, char separator);
  // particles.csv: time_s,id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s,
  // radius_m,species (1, 2, ...), one row per particle.
  void
  write_particle_rows(std::ostream &out, double time_s, const ParticleArrays &particles);
  // Its header.
  constexpr const char *particle_rows_header =
    "time_s,id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s,radius_m,species\n";
  // timeseries.csv: time_s,force_N, then NAME_w_m,NAME_v_m_s,NAME_a_m_s2 per sensor.
  void
  write_timeseries_header(std::ostream &out, const std::vector<std::string> &sensor_names);
  // One row: the time, then the force and per sensor w, v, a.
  void
  write_timeseries_row(std::ostream &out, double time_s, const std::vector<double> &values);
} // namespace graindamp
