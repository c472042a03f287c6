#include "src/dem/contact/contact_model.h"

#include "src/base/parameters.h"
#include "src/dem/contact/contact_parts.h"
#include "src/dem/contact/rolling_resistance.h"
#include "src/dem/contact/twisting_resistance.h"

namespace graindamp
{
  namespace
  {
    // The parameter choosing a part of `registry`, and the subsection of every registered part.
    template <class Registry>
    void
    declare_family(const ParameterSection &particles,
                   const std::string      &parameter,
                   const std::string      &default_name,
                   const std::string      &what)
    {
      const auto &registry = Registry::instance();
      particles.declare(parameter,
                        default_name,
                        ValueSpec::selection(registry.names()),
                        what + ": " + registry.documentation() + ".");
      for (const auto &[name, entry] : registry.entries())
        if (!entry.subsection.empty())
          entry.declare(particles.subsection(entry.subsection));
    }

    // The chosen name of a family, and the coefficients of the chosen part.
    template <class Registry>
    std::string
    parse_family(const ParameterSection              &particles,
                 const std::string                   &parameter,
                 std::map<std::type_index, std::any> &coefficients)
    {
      const std::string name  = particles.get(parameter);
      const auto       &entry = Registry::instance().find(name, particles.path(parameter));
      if (!entry.subsection.empty())
        {
          std::any parsed = entry.parse(particles.subsection(entry.subsection));
          coefficients[std::type_index(parsed.type())] = std::move(parsed);
        }
      return name;
    }
  } // namespace

  void
  ContactModel::declare_parameters(const ParameterSection &particles)
  {
    const ContactModel defaults;
    declare_family<NormalForceRegistry>(particles,
                                        "Normal force",
                                        defaults.normal_force,
                                        "Normal contact force");
    declare_family<NormalDampingRegistry>(particles,
                                          "Normal damping",
                                          defaults.normal_damping,
                                          "Normal dashpot");
    declare_family<TangentialForceRegistry>(particles,
                                            "Tangential force",
                                            defaults.tangential_force,
                                            "Tangential contact force");
    RollingResistance::Coefficients::declare_parameters(particles.subsection("Rolling"));
    TwistingResistance::Coefficients::declare_parameters(particles.subsection("Twisting"));
  }

  bool
  ContactModel::resists_rotation() const
  {
    const ResistanceCoefficients &rolling  = coefficients<RollingResistance>();
    const ResistanceCoefficients &twisting = coefficients<TwistingResistance>();
    return rolling.friction_pp > 0 || rolling.friction_boundary > 0 || twisting.friction_pp > 0 ||
           twisting.friction_boundary > 0;
  }

  ContactModel
  ContactModel::parse_parameters(const ParameterSection &particles)
  {
    ContactModel model;
    auto        &c       = model.coefficients_;
    model.normal_force   = parse_family<NormalForceRegistry>(particles, "Normal force", c);
    model.normal_damping = parse_family<NormalDampingRegistry>(particles, "Normal damping", c);
    model.tangential_force =
      parse_family<TangentialForceRegistry>(particles, "Tangential force", c);
    model.coefficients<RollingResistance>() =
      RollingResistance::Coefficients::parse_parameters(particles.subsection("Rolling"));
    model.coefficients<TwistingResistance>() =
      TwistingResistance::Coefficients::parse_parameters(particles.subsection("Twisting"));
    return model;
  }
} // namespace graindamp
