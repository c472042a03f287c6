// The contact law of a particle species as the scene chose it: the name of each of its
// three parts and the coefficients each chosen part read from its own subsection.
//
// The parts are chosen in `Particles` (Normal force, Normal damping, Tangential force);
// each part declares and parses its coefficients itself, in its own subsection, as the
// plate backends do in `Backend/<Name>`:
//
//     subsection Particles
//       set Normal damping = tsuji
//       subsection Tsuji
//         set Damping coefficient = 0.912    # particle-particle alpha
//         set Plate restitution   = 0.4      # particle-boundary: alpha from e
//       end
//       subsection Mindlin
//         set Friction coefficient = 0.3
//       end
//       subsection Rolling                     # off unless its friction coefficient > 0
//         set Friction coefficient = 0.01
//       end
//     end
//
// Rolling and twisting resistance (Particles/Rolling, Particles/Twisting) are not chosen by
// name: each acts where its friction coefficient is > 0.
//
// A part's coefficients are a plain struct of the part class (Part::Coefficients) whose
// member initialisers are the declared defaults; a ContactModel holds those of the chosen
// parts by value, so it copies like any parameter struct, and a program or a test sets
// them by type:
//
//     species.contact.coefficients<TsujiDamping>().restitution_pp = 0.5;
//
// The coefficients cover every pair type; the part picks those of its pair when it is
// built for one (ContactLaw, with the pair's ContactPairProperties).
#pragma once

#include <any>
#include <map>
#include <string>
#include <typeindex>

namespace graindamp
{
  class ParameterSection;

  class ContactModel
  {
  public:
    // The parts by name (Particles/Normal force, Normal damping, Tangential force).
    std::string normal_force = "hertz", normal_damping = "tsuji", tangential_force = "mindlin";

    // The coefficients of part class Part: as parsed, or Part's defaults if none were
    // parsed or set (a part that is not chosen keeps its values but does not act).
    template <class Part>
    const typename Part::Coefficients &
    coefficients() const;
    template <class Part>
    typename Part::Coefficients &
    coefficients();

    // Whether a rolling or twisting resistance acts on some pair type.
    bool
    resists_rotation() const;

    // The choosing parameters in `particles`, and every registered part's own subsection.
    static void
    declare_parameters(const ParameterSection &particles);
    // The chosen names, and the coefficients of the chosen parts from their subsections.
    static ContactModel
    parse_parameters(const ParameterSection &particles);

    // An unlike pair of species a and b (Particles/Pair a-b): each chosen part's (and the
    // rolling and twisting resistance's) subsection, whose coefficients, where set, replace
    // those mixed from the two species' by the part's rule.
    static void
    declare_pair_parameters(const ParameterSection &pair);
    static ContactModel
    parse_pair(const ParameterSection &pair, const ContactModel &a, const ContactModel &b);

  private:
    // Part::Coefficients by its type.
    std::map<std::type_index, std::any> coefficients_;
  };

  template <class Part>
  const typename Part::Coefficients &
  ContactModel::coefficients() const
  {
    using Coefficients = typename Part::Coefficients;
    const auto it      = coefficients_.find(std::type_index(typeid(Coefficients)));
    if (it == coefficients_.end())
      {
        static const Coefficients defaults{};
        return defaults;
      }
    return std::any_cast<const Coefficients &>(it->second);
  }

  template <class Part>
  typename Part::Coefficients &
  ContactModel::coefficients()
  {
    using Coefficients = typename Part::Coefficients;
    std::any &stored   = coefficients_[std::type_index(typeid(Coefficients))];
    if (!stored.has_value())
      stored = Coefficients{};
    return std::any_cast<Coefficients &>(stored);
  }
} // namespace graindamp
