#include "src/io/record_rows.h"

#include <cstdio>

namespace graindamp
{
  void
  write_csv_number(std::ostream &out, const double x, const char separator)
  {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.10g%c", x, separator);
    out << buffer;
  }

  void
  write_particle_rows(std::ostream &out, const double t, const ParticleArrays &p)
  {
    for (std::size_t i = 0; i < p.size(); ++i)
      {
        write_csv_number(out, t, ',');
        out << p.id[i] << ',';
        for (const double v :
             {p.x[i], p.y[i], p.z[i], p.vx[i], p.vy[i], p.vz[i], p.wx[i], p.wy[i], p.wz[i]})
          write_csv_number(out, v, ',');
        write_csv_number(out, p.radius[i], ',');
        out << p.species[i] + 1 << '\n';
      }
  }

  void
  write_timeseries_header(std::ostream &out, const std::vector<std::string> &sensor_names)
  {
    out << "time_s,force_N";
    for (const auto &name : sensor_names)
      out << ',' << name << "_w_m," << name << "_v_m_s," << name << "_a_m_s2";
    out << '\n';
  }

  void
  write_timeseries_row(std::ostream &out, const double time_s, const std::vector<double> &values)
  {
    write_csv_number(out, time_s, values.empty() ? '\n' : ',');
    for (std::size_t i = 0; i < values.size(); ++i)
      write_csv_number(out, values[i], i + 1 == values.size() ? '\n' : ',');
  }
} // namespace graindamp
