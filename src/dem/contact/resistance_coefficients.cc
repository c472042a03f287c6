#include "src/dem/contact/resistance_coefficients.h"

#include "src/base/parameters.h"
#include "src/base/text.h"

#include <cmath>

namespace graindamp
{
  void
  ResistanceCoefficients::declare(const ParameterSection &own,
                                  const std::string      &what,
                                  const std::string      &limit)
  {
    const ResistanceCoefficients defaults;
    own.declare("Friction coefficient",
                format_number(defaults.friction_pp),
                ValueSpec::non_negative("", 10),
                what + " friction coefficient of particle-particle contacts: " + limit +
                  " (0: no " + what + " resistance).");
    own.declare("Plate friction coefficient",
                format_number(defaults.friction_boundary),
                ValueSpec::non_negative("", 10),
                what + " friction coefficient of particle-plate, -wall and -lid contacts; "
                       "unless set, that of particle-particle contacts.");
    own.declare("Stiffness ratio",
                format_number(defaults.stiffness_ratio),
                ValueSpec::positive("", 100),
                "Stiffness of the " + what + " spring over the one it scales by (see the theory).");
    own.declare("Damping ratio",
                format_number(defaults.damping_ratio),
                ValueSpec::non_negative("", 100),
                "Coefficient of the " + what +
                  " dashpot over the one it scales by (see the theory).");
  }

  ResistanceCoefficients
  ResistanceCoefficients::parse(const ParameterSection &own)
  {
    ResistanceCoefficients c;
    c.friction_pp       = own.get_double("Friction coefficient");
    c.friction_boundary = own.was_set("Plate friction coefficient") ?
                            own.get_double("Plate friction coefficient") :
                            c.friction_pp;
    c.stiffness_ratio   = own.get_double("Stiffness ratio");
    c.damping_ratio     = own.get_double("Damping ratio");
    return c;
  }

  ResistanceCoefficients
  ResistanceCoefficients::parse_pair(const ParameterSection       &own,
                                     const ResistanceCoefficients &a,
                                     const ResistanceCoefficients &b)
  {
    const ResistanceCoefficients parsed = parse(own);
    ResistanceCoefficients       pair;
    auto either = [&own](const char *name, const double set, const double mixed) {
      return own.was_set(name) ? set : mixed;
    };
    pair.friction_pp =
      either("Friction coefficient", parsed.friction_pp, std::sqrt(a.friction_pp * b.friction_pp));
    pair.friction_boundary = pair.friction_pp; // a pair touches no boundary
    pair.stiffness_ratio   = either("Stiffness ratio",
                                  parsed.stiffness_ratio,
                                  0.5 * (a.stiffness_ratio + b.stiffness_ratio));
    pair.damping_ratio =
      either("Damping ratio", parsed.damping_ratio, 0.5 * (a.damping_ratio + b.damping_ratio));
    return pair;
  }
} // namespace graindamp
