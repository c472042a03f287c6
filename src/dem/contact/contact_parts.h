// The three parts of a contact law, each a family of small classes chosen by name
// (Particles/Normal force, Particles/Normal damping, Particles/Tangential force) and
// composed at run time by ContactLaw, as LAMMPS's granular sub-models are. Each part
// works on a whole ContactBatch in one call (a short, vectorisable loop over the
// contacts). A new model is a new file that registers itself in one line.
//
// A part class has
//   - a nested `Coefficients` struct: its parameters (defaults as member initialisers),
//     with static declare_parameters / parse_parameters of its own subsection
//     (Particles/<Subsection>), and parse_pair(own, a, b): an unlike pair's coefficients
//     (Particles/Pair a-b/<Subsection>), those set there and the rest mixed from species a's
//     and b's; NoCoefficients for a part without any;
//   - a constructor (const ContactKinds &): the part for the kinds of contact of one pair
//     type (contact_kinds.h), which takes each kind's coefficients of that pair type; its
//     loops read each contact's kind and bodies where the batch carries them
//     (ContactBatch::pairing), and its one kind's constants otherwise.
// The queries for the time step (stiffness, peak_overlap, ...) are of one kind.
// and registers with
//   GRAINDAMP_REGISTER_CONTACT_PART(TangentialForceRegistry, MindlinTangentialForce,
//                                   "mindlin", "Mindlin", "description")
#pragma once

#include "src/base/registry.h"
#include "src/dem/contact/contact_batch.h"
#include "src/dem/contact/contact_kinds.h"
#include "src/dem/contact/contact_model.h"

#include <any>
#include <memory>
#include <string>

namespace graindamp
{
  // The conservative normal force F(delta).
  class NormalForce
  {
  public:
    virtual ~NormalForce() = default;
    // f_elastic and root_overlap of the contacts of `range`; returns the elastic energy
    // they store (J), the potential whose derivative f_elastic is.
    virtual double
    compute(ContactBatch &batch, ContactRange range) const = 0;
    // dF/d(delta) at an overlap (N/m), of kind k.
    virtual double
    stiffness(double overlap_m, std::size_t k) const = 0;
    // Largest overlap and duration of an elastic binary impact of kind k at normal speed v.
    virtual double
    peak_overlap(double impact_speed_m_s, std::size_t k) const = 0;
    virtual double
    contact_time(double impact_speed_m_s, std::size_t k) const = 0;
  };

  // The normal dashpot: F_d = -c(delta) d(delta)/dt.
  class NormalDamping
  {
  public:
    virtual ~NormalDamping() = default;
    // The coefficient c (N s/m) of the contacts of `range`, into batch.damping.
    virtual void
    compute(ContactBatch &batch, ContactRange range) const = 0;
    virtual double
    coefficient(double overlap_m, std::size_t k) const = 0;
    // The normal force this damping is defined for ("" = any).
    virtual std::string
    requires_normal_force() const
    {
      return "";
    }
    // Its dimensionless coefficient alpha of kind k, and the restitution of a binary impact
    // with it.
    virtual double
    damping_coefficient(std::size_t k) const = 0;
    virtual double
    restitution(std::size_t k) const = 0;
  };

  // The tangential force, with its history and the Coulomb limit on batch.f_normal.
  class TangentialForce
  {
  public:
    virtual ~TangentialForce() = default;
    // Adds the tangential force to batch.fx, fy, fz of the contacts of `range` and updates
    // their history; returns the elastic energy their tangential springs store (J).
    virtual double
    compute(ContactBatch &batch, ContactRange range, double dt) const = 0;
    // Stiffness of the tangential spring of kind k at an overlap (N/m; 0 = no spring).
    virtual double
    stiffness(double overlap_m, std::size_t k) const = 0;
  };

  // A resistance to the relative rotation of two bodies in contact (rolling, twisting):
  // a spring-dashpot on an angle the contact keeps, with a Coulomb limit on batch.f_normal.
  // Not chosen by name: each is off unless its friction coefficient is > 0.
  class ContactTorque
  {
  public:
    virtual ~ContactTorque() = default;
    // Adds its torque to batch.torque_x, y, z of the contacts of `range` (the relative
    // angular velocity batch.spin_x, y, z) and updates their history; returns the elastic
    // energy its springs store (J).
    virtual double
    compute(ContactBatch &batch, ContactRange range, double dt) const = 0;
    // The torsional stiffness of its spring of kind k at an overlap (N m/rad).
    virtual double
    angular_stiffness(double overlap_m, std::size_t k) const = 0;
    // The coefficient of its dashpot of kind k (N m s/rad) at an overlap, under a normal
    // dashpot c.
    virtual double
    angular_damping(double overlap_m, double dashpot_N_s_m, std::size_t k) const = 0;
  };

  // The coefficients of a part that has none (and no subsection).
  struct NoCoefficients
  {
    static void
    declare_parameters(const ParameterSection &)
    {}
    static NoCoefficients
    parse_parameters(const ParameterSection &)
    {
      return {};
    }
    static NoCoefficients
    parse_pair(const ParameterSection &, const NoCoefficients &, const NoCoefficients &)
    {
      return {};
    }
  };

  // Each part is built from the kinds of contact it serves (their coefficients and bodies).
  using NormalForceRegistry     = PreparsedPluginRegistry<NormalForce, const ContactKinds &>;
  using NormalDampingRegistry   = PreparsedPluginRegistry<NormalDamping, const ContactKinds &>;
  using TangentialForceRegistry = PreparsedPluginRegistry<TangentialForce, const ContactKinds &>;
} // namespace graindamp

// Registers Class in Registry by name; its coefficients live in Particles/<subsection>
// ("" = none: the part has no parameters).
#define GRAINDAMP_REGISTER_CONTACT_PART(Registry, Class, name, subsection, description)         \
  namespace                                                                                     \
  {                                                                                             \
    const bool Class##_registered = ::graindamp::Registry::instance().add(                      \
      {name,                                                                                    \
       subsection,                                                                              \
       description,                                                                             \
       &Class::Coefficients::declare_parameters,                                                \
       [](const ::graindamp::ParameterSection &own) {                                           \
         return std::any(Class::Coefficients::parse_parameters(own));                           \
       },                                                                                       \
       [](const ::graindamp::ParameterSection &own, const std::any &a, const std::any &b) {     \
         using C = Class::Coefficients;                                                         \
         return std::any(                                                                       \
           C::parse_pair(own, std::any_cast<const C &>(a), std::any_cast<const C &>(b)));       \
       },                                                                                       \
       [](const ::graindamp::ContactKinds &kinds) { return std::make_unique<Class>(kinds); }}); \
  }
