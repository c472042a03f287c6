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
    s.declare("Position x",
              "center",
              ValueSpec::text("center or a number in [Size x / 2, Length x - Size x / 2] (m)"),
              "Where the box's centre stands, x from the plate's corner at the origin.");
    s.declare("Position y",
              "center",
              ValueSpec::text("center or a number in [Size y / 2, Length y - Size y / 2] (m)"),
              "Where the box's centre stands, y from the plate's corner at the origin.");
  }

  namespace
  {
    // The box of width `size` centred at `centre` must stand on [0, length] (a relative
    // 1e-12 of slack, so that a box flush with an edge given in decimals is accepted).
    void
    refuse_a_box_off_the_plate(const ParameterSection &s,
                               const std::string      &axis,
                               const double            centre,
                               const double            size,
                               const double            length)
    {
      const double slack = 1e-12 * length;
      if (centre - 0.5 * size >= -slack && centre + 0.5 * size <= length + slack)
        return;
      throw InputError(s.path("Position " + axis),
                       format_display(centre),
                       "a number in [" + format_display(0.5 * size) + ", " +
                         format_display(length - 0.5 * size) + "] m: the box of Size " + axis +
                         " = " + format_display(size) + " m stands on the plate (Plate/Length " +
                         axis + " = " + format_display(length) + " m)");
    }
  } // namespace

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
    const double x = plate_coordinate(s, "Position x", plate.length_x_m, "Plate/Length x");
    const double y = plate_coordinate(s, "Position y", plate.length_y_m, "Plate/Length y");
    refuse_a_box_off_the_plate(s, "x", x, sx, plate.length_x_m);
    refuse_a_box_off_the_plate(s, "y", y, sy, plate.length_y_m);
    c.x_min_m = x - 0.5 * sx;
    c.x_max_m = x + 0.5 * sx;
    c.y_min_m = y - 0.5 * sy;
    c.y_max_m = y + 0.5 * sy;
    return c;
  }
} // namespace graindamp
