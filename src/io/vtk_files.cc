#include "src/io/vtk_files.h"

#include <fstream>
#include <stdexcept>

namespace graindamp
{
  namespace
  {
    std::ofstream
    open(const std::string &file)
    {
      std::ofstream out(file);
      if (!out)
        throw std::runtime_error("cannot write " + file);
      out.precision(9);
      return out;
    }

    void
    close(std::ofstream &out, const std::string &file)
    {
      out.close();
      if (!out)
        throw std::runtime_error("cannot write " + file);
    }

    void
    data_array(std::ostream              &out,
               const std::string         &name,
               const std::vector<double> &values,
               const int                  components = 1)
    {
      out << "<DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfComponents=\""
          << components << "\" format=\"ascii\">\n";
      for (std::size_t k = 0; k < values.size(); ++k)
        out << values[k] << ((k + 1) % components == 0 ? '\n' : ' ');
      out << "</DataArray>\n";
    }

    std::vector<double>
    interleave(const std::vector<double> &a,
               const std::vector<double> &b,
               const std::vector<double> &c)
    {
      std::vector<double> v;
      v.reserve(3 * a.size());
      for (std::size_t k = 0; k < a.size(); ++k)
        v.insert(v.end(), {a[k], b[k], c[k]});
      return v;
    }

    // Poly data of points with vertices or lines (pairs of point numbers).
    void
    write_poly_data(const std::string             &file,
                    const std::vector<double>     &points,
                    const std::vector<long>       &connectivity,
                    const std::string             &kind, // "Verts" or "Lines"
                    const int                      per_cell,
                    const std::vector<NamedField> &fields,
                    const std::vector<int>        &components)
    {
      std::ofstream     out   = open(file);
      const std::size_t cells = connectivity.size() / per_cell;
      out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\">\n<PolyData>\n"
          << "<Piece NumberOfPoints=\"" << points.size() / 3 << "\" NumberOfVerts=\""
          << (kind == "Verts" ? cells : 0) << "\" NumberOfLines=\"" << (kind == "Lines" ? cells : 0)
          << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n<Points>\n";
      data_array(out, "points_m", points, 3);
      out << "</Points>\n<PointData>\n";
      for (std::size_t f = 0; f < fields.size(); ++f)
        data_array(out, fields[f].first, fields[f].second, components[f]);
      out << "</PointData>\n<" << kind << ">\n"
          << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
      for (const long p : connectivity)
        out << p << '\n';
      out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
      for (std::size_t c = 1; c <= cells; ++c)
        out << per_cell * c << '\n';
      out << "</DataArray>\n</" << kind << ">\n</Piece>\n</PolyData>\n</VTKFile>\n";
      close(out, file);
    }
  } // namespace

  void
  write_vtr_grid(const std::string             &file,
                 const std::vector<double>     &x,
                 const std::vector<double>     &y,
                 const std::vector<NamedField> &fields)
  {
    std::ofstream     out = open(file);
    const std::size_t nx = x.size(), ny = y.size();
    const std::string extent =
      "0 " + std::to_string(nx - 1) + " 0 " + std::to_string(ny - 1) + " 0 0";
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"RectilinearGrid\" version=\"0.1\">\n"
        << "<RectilinearGrid WholeExtent=\"" << extent << "\">\n<Piece Extent=\"" << extent
        << "\">\n<PointData>\n";
    for (const auto &[name, values] : fields)
      data_array(out, name, values);
    out << "</PointData>\n<Coordinates>\n";
    data_array(out, "x_m", x);
    data_array(out, "y_m", y);
    data_array(out, "z_m", {0.0});
    out << "</Coordinates>\n</Piece>\n</RectilinearGrid>\n</VTKFile>\n";
    close(out, file);
  }

  void
  write_vtp_particles(const std::string &file, const ParticleArrays &p)
  {
    std::vector<long>   vertices(p.size());
    std::vector<double> id(p.size()), species(p.size());
    for (std::size_t k = 0; k < p.size(); ++k)
      {
        vertices[k] = static_cast<long>(k), id[k] = static_cast<double>(p.id[k]);
        species[k] = p.species[k] + 1;
      }
    write_poly_data(file,
                    interleave(p.x, p.y, p.z),
                    vertices,
                    "Verts",
                    1,
                    {{"radius_m", p.radius},
                     {"velocity_m_s", interleave(p.vx, p.vy, p.vz)},
                     {"angular_velocity_rad_s", interleave(p.wx, p.wy, p.wz)},
                     {"id", id},
                     {"species", species}},
                    {1, 3, 3, 1, 1});
  }

  void
  write_vtp_container(const std::string &file, const ContainerGeometry &b, const double plate_top_m)
  {
    // The corners: bottom (k = 0..3) then top (4..7), counter-clockwise.
    const double xs[4] = {b.x_min_m, b.x_max_m, b.x_max_m, b.x_min_m},
                 ys[4] = {b.y_min_m, b.y_min_m, b.y_max_m, b.y_max_m};
    std::vector<double> points;
    for (const double z : {plate_top_m, plate_top_m + b.height_m})
      for (int k = 0; k < 4; ++k)
        points.insert(points.end(), {xs[k], ys[k], z});
    std::vector<long> edges;
    for (long k = 0; k < 4; ++k)
      edges.insert(edges.end(), {k, (k + 1) % 4, 4 + k, 4 + (k + 1) % 4, k, 4 + k});
    write_poly_data(file, points, edges, "Lines", 2, {}, {});
  }

  void
  write_pvd(const std::string &file, const std::vector<std::pair<double, std::string>> &entries)
  {
    std::ofstream out = open(file);
    out.precision(12);
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (const auto &[time, name] : entries)
      out << "<DataSet timestep=\"" << time << "\" part=\"0\" file=\"" << name << "\"/>\n";
    out << "</Collection>\n</VTKFile>\n";
    close(out, file);
  }
} // namespace graindamp
