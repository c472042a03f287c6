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

    // The chosen part of a family in an unlike pair: its coefficients from the pair's
    // subsection over those mixed from species a's and b's (a species' own where it has
    // none stored: a model set up in code keeps the defaults).
    template <class Registry>
    void
    parse_pair_family(const ParameterSection                    &pair,
                      const std::string                         &name,
                      const std::map<std::type_index, std::any> &a,
                      const std::map<std::type_index, std::any> &b,
                      std::map<std::type_index, std::any>       &coefficients)
    {
      const auto &entry = Registry::instance().find(name, pair.path(name));
      if (entry.subsection.empty())
        return;
      const ParameterSection own      = pair.subsection(entry.subsection);
      const std::any         defaults = entry.parse(own);
      const std::type_index  type(defaults.type());
      auto                   of = [&](const std::map<std::type_index, std::any> &species) {
        const auto it = species.find(type);
        return it == species.end() ? defaults : it->second;
      };
      coefficients[type] = entry.parse_pair(own, of(a), of(b));
    }
  } // namespace

  void
  ContactModel::declare_pair_parameters(const ParameterSection &pair)
  {
    auto declare_subsections = [&pair](const auto &registry) {
      for (const auto &[name, entry] : registry.entries())
        if (!entry.subsection.empty())
          entry.declare(pair.subsection(entry.subsection));
    };
    declare_subsections(NormalForceRegistry::instance());
    declare_subsections(NormalDampingRegistry::instance());
    declare_subsections(TangentialForceRegistry::instance());
    RollingResistance::Coefficients::declare_parameters(pair.subsection("Rolling"));
    TwistingResistance::Coefficients::declare_parameters(pair.subsection("Twisting"));
  }

  ContactModel
  ContactModel::parse_pair(const ParameterSection &pair,
                           const ContactModel     &a,
                           const ContactModel     &b)
  {
    ContactModel model = a; // the parts' names
    auto        &c     = model.coefficients_;
    const auto  &ca = a.coefficients_, &cb = b.coefficients_;
    parse_pair_family<NormalForceRegistry>(pair, a.normal_force, ca, cb, c);
    parse_pair_family<NormalDampingRegistry>(pair, a.normal_damping, ca, cb, c);
    parse_pair_family<TangentialForceRegistry>(pair, a.tangential_force, ca, cb, c);
    model.coefficients<RollingResistance>() = {
      ResistanceCoefficients::parse_pair(pair.subsection("Rolling"),
                                         a.coefficients<RollingResistance>(),
                                         b.coefficients<RollingResistance>())};
    model.coefficients<TwistingResistance>() = {
      ResistanceCoefficients::parse_pair(pair.subsection("Twisting"),
                                         a.coefficients<TwistingResistance>(),
                                         b.coefficients<TwistingResistance>())};
    return model;
  }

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
