#include "src/dem/container.h"

#include "src/base/errors.h"
#include "src/base/text.h"

namespace graindamp
{
  void
  ContainerGeometry::declare_parameters(const ParameterSection &s)
  {
    s.declare("Size x", "0.1", ValueSpec::positive("m", 100), "Inner size of the box along x.");
    s.declare("Size y", "0.1", ValueSpec::positive("m", 100), "Inner size of the box along y.");
    s.declare("Height",
              "0.1",
              ValueSpec::non_negative("m", 100),
              "Height of the lid above the plate's top surface; 0 = no container (the sizes "
              "are then ignored).");
  }

  ContainerGeometry
  ContainerGeometry::parse_parameters(const ParameterSection &s, const PlateDescription &plate)
  {
    ContainerGeometry c;
    c.height_m = s.get_double("Height");
    c.present  = c.height_m > 0;
    if (!c.present)
      return c;
    const double sx = s.get_double("Size x"), sy = s.get_double("Size y");
    if (sx > plate.length_x_m)
      throw InputError(s.path("Size x"),
                       format_display(sx),
                       "at most Plate/Length x = " + format_display(plate.length_x_m) +
                         " m (the box stands on the plate)");
    if (sy > plate.length_y_m)
      throw InputError(s.path("Size y"),
                       format_display(sy),
                       "at most Plate/Length y = " + format_display(plate.length_y_m) +
                         " m (the box stands on the plate)");
    c.x_min_m = 0.5 * (plate.length_x_m - sx);
    c.x_max_m = 0.5 * (plate.length_x_m + sx);
    c.y_min_m = 0.5 * (plate.length_y_m - sy);
    c.y_max_m = 0.5 * (plate.length_y_m + sy);
    return c;
  }
} // namespace graindamp
