// The contact-law family: how two touching bodies push on each other.
//
// The DEM finds the touching pairs and gathers their kinematics into a ContactBatch
// (struct of arrays, one entry per contact); a ContactLaw turns the batch into forces in
// one call, so its inner loop is short, branch-free and vectorisable. Laws register by
// name (`Particles/Contact law`) with GRAINDAMP_REGISTER_CONTACT_LAW in their own file.
#pragma once

#include "src/registry.h"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace graindamp
{
  // The two bodies of a pair type, reduced to what a contact law needs.
  struct ContactPairProperties
  {
    double effective_modulus_Pa;       // E* = 1/((1-nu1^2)/E1 + (1-nu2^2)/E2)
    double effective_shear_modulus_Pa; // G* = 1/((2-nu1)/G1 + (2-nu2)/G2)
    double effective_radius_m;         // R* = R1 R2/(R1+R2); R on a flat
    double effective_mass_kg;          // m* = m1 m2/(m1+m2); m against a wall or plate
    double damping_coefficient;        // alpha of the paper's Eqs. (6)-(9)
    double restitution;                // > 0: replaces alpha (alpha derived from it)
    double friction_coefficient;       // Coulomb mu
  };

  // Per-contact data, struct of arrays. Inputs: unit normal n (pointing from the partner
  // into the first body), overlap delta > 0, relative velocity of the first body's contact
  // point with respect to the partner's, and the tangential history. Outputs: the force
  // on the first body, its elastic normal part, and the updated history.
  struct ContactBatch
  {
    std::size_t         size = 0;
    std::vector<double> nx, ny, nz, overlap, vx, vy, vz;
    // Tangential history: spring displacement (m) and its stored energy (J); `he` holds
    // the stored energy of the last step on input and of this step on output.
    std::vector<double> hx, hy, hz, he, he_before;
    std::vector<double> fx, fy, fz;
    std::vector<double> f_elastic; // magnitude of the conservative normal force (N)
    // Sums over the batch, written by the law.
    double elastic_energy_J = 0; // stored in the contacts after the update
    double max_overlap_m    = 0;

    void clear() { size = 0; }
    // Makes room for one more contact and returns its index.
    std::size_t push();
    // Sets the size to n (contents of new entries undefined until written).
    void resize(std::size_t n);
  };

  class ContactLaw
  {
  public:
    virtual ~ContactLaw() = default;
    // Forces and history for every contact of the batch over a step dt.
    virtual void compute(ContactBatch &batch, double dt) const = 0;
    // Duration of an elastic binary impact at normal speed v (s).
    virtual double contact_time(double impact_speed_m_s) const = 0;
    // Largest stable explicit step for an impact at speed v (s).
    virtual double stable_time_step(double impact_speed_m_s) const = 0;
    // The damping coefficient in use (after any restitution conversion).
    virtual double damping_coefficient() const = 0;
    // Restitution of a binary impact predicted by the law itself.
    virtual double restitution() const = 0;
  };

  using ContactLawRegistry = PluginRegistry<ContactLaw, const ContactPairProperties &>;
} // namespace graindamp

#define GRAINDAMP_REGISTER_CONTACT_LAW(Class, name, description)                              \
  namespace                                                                                   \
  {                                                                                           \
    const bool Class##_registered = ::graindamp::ContactLawRegistry::instance().add(          \
      {name, "", description, [](const ::graindamp::ParameterSection &) {},                   \
       [](const ::graindamp::ParameterSection &, const ::graindamp::ContactPairProperties &p) \
         -> std::unique_ptr<::graindamp::ContactLaw> { return std::make_unique<Class>(p); }}); \
  }
