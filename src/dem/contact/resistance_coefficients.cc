#include "src/dem/contact/resistance_coefficients.h"

#include "src/base/parameters.h"
#include "src/base/text.h"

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
} // namespace graindamp
