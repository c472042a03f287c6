// A VTK unstructured-grid file (.vtu, ASCII) of fields on a rectangular grid of points of
// the plate's plane, one quadrilateral per grid cell, for ParaView.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace graindamp
{
  // Points (x[i], y[j]) at z = 0, numbered i + nx j; each field one value per point.
  void
  write_vtu_grid(const std::string                                              &file,
                 const std::vector<double>                                      &x,
                 const std::vector<double>                                      &y,
                 const std::vector<std::pair<std::string, std::vector<double>>> &fields);
} // namespace graindamp
