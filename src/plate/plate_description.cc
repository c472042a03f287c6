#include "src/plate/plate_description.h"

#include "src/base/errors.h"
#include "src/base/material_limits.h"
#include "src/base/text.h"

#include <cmath>

namespace graindamp
{
  namespace
  {
    // Each parameter in its range can still give a plate without stiffness or mass (a
    // thickness of 1e-300 m: h^3 is 0 in double) or with an infinite one; the time steps
    // divide by both. The parameter that drove them there is named.
    void
    check_stiffness_and_mass(const PlateDescription &p, const ParameterSection &s)
    {
      const double      D = p.flexural_rigidity_N_m(), m = p.mass_kg();
      const std::string accepted =
        " that gives the plate a flexural rigidity E h^3 / (12 (1 - nu^2)) and a mass that are "
        "finite and above 0 (here " +
        format_display(D) + " N m and " + format_display(m) + " kg)";
      if (!(D > 0) || !(p.mass_per_area_kg_m2() > 0))
        throw InputError(s.path("Thickness"),
                         format_number(p.thickness_m),
                         "a thickness" + accepted);
      if (!std::isfinite(D))
        throw InputError(s.path("Young's modulus"),
                         format_number(p.youngs_modulus_Pa),
                         "a modulus" + accepted);
      if (!std::isfinite(m))
        throw InputError(s.path("Density"), format_number(p.density_kg_m3), "a density" + accepted);
    }
  } // namespace

  double
  PlateDescription::flexural_rigidity_N_m() const
  {
    return youngs_modulus_Pa * std::pow(thickness_m, 3) /
           (12.0 * (1.0 - poissons_ratio * poissons_ratio));
  }

  void
  PlateDescription::declare_parameters(const ParameterSection &s)
  {
    s.declare("Length x", "0.5", ValueSpec::positive("m", 100), "Plate side along x.");
    s.declare("Length y", "0.5", ValueSpec::positive("m", 100), "Plate side along y.");
    s.declare("Thickness", "0.01", ValueSpec::positive("m", 1), "Plate thickness h.");
    s.declare("Young's modulus",
              "4.97e9",
              ValueSpec::positive("Pa", largest_modulus_Pa),
              "Plate Young's modulus E.");
    s.declare("Density",
              "1150",
              ValueSpec::real(smallest_density_kg_m3, largest_density_kg_m3, "kg/m^3"),
              "Plate density rho.");
    s.declare("Poisson's ratio",
              "0.388",
              ValueSpec::real(-1, 0.5, "", true, true),
              "Plate Poisson's ratio nu.");
    // The losses' bounds lie beyond every material and mount (and keep the products of a
    // step finite): a mass damping that stops the plate within a microsecond, a stiffness
    // damping of loss factor xi omega 0.6 already at 10 Hz (rubber's is about 1 at its glass
    // transition), corner dashpots and springs stiffer than a steel column of 1 m^2 and
    // 0.2 m (E A / L = 1e12 N/m).
    s.declare("Mass damping",
              "0",
              ValueSpec::non_negative("1/s", 1e6),
              "Mass-proportional loss mu of the paper's Eq. (1): rho h mu dw/dt.");
    s.declare("Stiffness damping",
              "0",
              ValueSpec::non_negative("s", 0.01),
              "Stiffness-proportional loss xi of the paper's Eq. (1): xi D d/dt del^4 w, on the "
              "bending stiffness alone (the corner springs have their own dashpots).");
    s.declare("Corner spring stiffness",
              "0",
              ValueSpec::non_negative("N/m", 1e12),
              "Vertical spring under each of the four corners; 0 = free corners.");
    s.declare("Corner spring damping",
              "0",
              ValueSpec::non_negative("N s/m", 1e9),
              "Vertical dashpot beside each corner spring.");
  }

  PlateDescription
  PlateDescription::parse_parameters(const ParameterSection &s)
  {
    PlateDescription p;
    p.length_x_m           = s.get_double("Length x");
    p.length_y_m           = s.get_double("Length y");
    p.thickness_m          = s.get_double("Thickness");
    p.youngs_modulus_Pa    = s.get_double("Young's modulus");
    p.density_kg_m3        = s.get_double("Density");
    p.poissons_ratio       = s.get_double("Poisson's ratio");
    p.mass_damping_1_s     = s.get_double("Mass damping");
    p.stiffness_damping_s  = s.get_double("Stiffness damping");
    p.corner_stiffness_N_m = s.get_double("Corner spring stiffness");
    p.corner_damping_N_s_m = s.get_double("Corner spring damping");
    check_stiffness_and_mass(p, s);
    return p;
  }

  double
  plate_coordinate(const ParameterSection &s,
                   const std::string      &name,
                   const double            length,
                   const std::string      &length_parameter)
  {
    const std::string raw = s.get(name);
    if (raw == "center")
      return 0.5 * length;
    double x;
    if (!parse_double(raw, x) || !(x >= 0 && x <= length))
      throw InputError(s.path(name),
                       raw,
                       "center or a number in [0, " + format_display(length) + "] m (" +
                         length_parameter + "), measured from the plate's corner at the origin");
    return x;
  }

} // namespace graindamp
