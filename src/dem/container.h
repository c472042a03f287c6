// The container: four vertical walls and a lid, a box standing on the plate.
//
// The box's centre stands at Container/Position x, y (the plate's centre by default, or
// where a user would mount a damper). It is rigid and massless and rides on the plate:
// each contact with it moves with, and loads, the plate at the point below the contact
// (the foot of the wall, or the particle's own position for the lid). Its lid is
// `Container/Height` above the plate's top surface.
#pragma once

#include "src/base/parameters.h"
#include "src/plate/plate_model.h"

namespace graindamp
{
  struct ContainerGeometry
  {
    bool   present = false;
    double x_min_m = 0, x_max_m = 0, y_min_m = 0, y_max_m = 0;
    double height_m = 0; // of the lid above the plate's top surface

    static void
    declare_parameters(const ParameterSection &section);
    // The sizes are checked against the plate: the box must stand on it.
    static ContainerGeometry
    parse_parameters(const ParameterSection &section, const PlateDescription &plate);
  };
} // namespace graindamp
