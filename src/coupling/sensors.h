// The `Sensors` section: named points where the plate's response is recorded.
//
// `Sensors/Points` is "name:x,y;name:x,y" (m from the plate's corner at the origin);
// the word `center` alone stands for "center:Lx/2,Ly/2".
#pragma once

#include "src/base/parameters.h"
#include "src/plate/plate_model.h"

#include <string>
#include <vector>

namespace graindamp
{
  struct Sensor
  {
    std::string  name;
    SurfacePoint position;
  };

  void
  declare_sensor_parameters(const ParameterSection &section);
  // The sensors' names, in their order.
  std::vector<std::string>
  sensor_names(const std::vector<Sensor> &sensors);
  std::vector<Sensor>
  parse_sensor_parameters(const ParameterSection &section, const PlateDescription &plate);
} // namespace graindamp
