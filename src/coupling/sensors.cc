#include "src/coupling/sensors.h"

#include "src/base/errors.h"
#include "src/base/text.h"

#include <cctype>
#include <set>

namespace graindamp
{
  void
  declare_sensor_parameters(const ParameterSection &s)
  {
    s.declare("Points",
              "center",
              ValueSpec::text("name:x,y;name:x,y (m), or center"),
              "Where the plate's displacement, velocity and acceleration are recorded; "
              "'center' is the plate centre.");
  }

  std::vector<Sensor>
  parse_sensor_parameters(const ParameterSection &s, const PlateDescription &plate)
  {
    const std::string raw      = s.get("Points");
    const std::string accepted = "name:x,y;name:x,y with names of letters, digits, _ or - and "
                                 "points on the plate, x in [0, " +
                                 format_display(plate.length_x_m) + "], y in [0, " +
                                 format_display(plate.length_y_m) + "] m, or center";
    std::vector<Sensor>   sensors;
    std::set<std::string> names;
    for (const auto &item : split(raw, ';'))
      {
        if (item.empty())
          continue;
        Sensor sensor;
        if (item == "center")
          sensor = {"center", {0.5 * plate.length_x_m, 0.5 * plate.length_y_m}};
        else
          {
            const auto colon = item.find(':');
            if (colon == std::string::npos)
              throw InputError(s.path("Points"),
                               raw,
                               accepted + " ('" + excerpt(item) + "' has no ':')");
            sensor.name   = trim(item.substr(0, colon));
            const auto xy = split(item.substr(colon + 1), ',');
            if (xy.size() != 2 || !parse_double(xy[0], sensor.position.x_m) ||
                !parse_double(xy[1], sensor.position.y_m))
              throw InputError(s.path("Points"),
                               raw,
                               accepted + " ('" + excerpt(item) + "' is not name:x,y)");
          }
        bool valid_name = !sensor.name.empty();
        for (const char c : sensor.name)
          valid_name =
            valid_name && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-');
        if (!valid_name)
          throw InputError(s.path("Points"),
                           raw,
                           accepted + " ('" + excerpt(sensor.name) + "' is not a name)");
        if (!names.insert(sensor.name).second)
          throw InputError(s.path("Points"),
                           raw,
                           accepted + " (the name '" + excerpt(sensor.name) + "' is used twice)");
        if (!plate.contains(sensor.position.x_m, sensor.position.y_m))
          throw InputError(s.path("Points"),
                           raw,
                           accepted + " ('" + excerpt(sensor.name) + "' is outside the plate)");
        sensors.push_back(sensor);
      }
    if (sensors.empty())
      throw InputError(s.path("Points"), raw, accepted);
    return sensors;
  }
  std::vector<std::string>
  sensor_names(const std::vector<Sensor> &sensors)
  {
    std::vector<std::string> names;
    for (const Sensor &s : sensors)
      names.push_back(s.name);
    return names;
  }
} // namespace graindamp
