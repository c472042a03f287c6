#include "src/io/vtu_writer.h"

#include <fstream>
#include <stdexcept>

namespace graindamp
{
  void
  write_vtu_grid(const std::string                                              &file,
                 const std::vector<double>                                      &x,
                 const std::vector<double>                                      &y,
                 const std::vector<std::pair<std::string, std::vector<double>>> &fields)
  {
    const std::size_t nx = x.size(), ny = y.size(), cells = (nx - 1) * (ny - 1);
    std::ofstream     out(file);
    out.precision(9);
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n"
        << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << nx * ny << "\" NumberOfCells=\""
        << cells << "\">\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
        << "format=\"ascii\">\n";
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i)
        out << x[i] << ' ' << y[j] << " 0\n";
    out << "</DataArray>\n</Points>\n<Cells>\n"
        << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (std::size_t j = 0; j + 1 < ny; ++j)
      for (std::size_t i = 0; i + 1 < nx; ++i)
        {
          const std::size_t p = i + nx * j;
          out << p << ' ' << p + 1 << ' ' << p + 1 + nx << ' ' << p + nx << '\n';
        }
    out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t c = 1; c <= cells; ++c)
      out << 4 * c << '\n';
    out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
    for (std::size_t c = 0; c < cells; ++c)
      out << "9\n"; // VTK_QUAD
    out << "</DataArray>\n</Cells>\n<PointData>\n";
    for (const auto &[name, values] : fields)
      {
        out << "<DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
        for (const double v : values)
          out << v << '\n';
        out << "</DataArray>\n";
      }
    out << "</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    if (!out)
      throw std::runtime_error("cannot write " + file);
  }
} // namespace graindamp
