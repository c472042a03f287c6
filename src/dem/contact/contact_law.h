// A contact law: how two touching bodies push on each other, composed at run time of a
// normal force, a normal damping and a tangential force chosen by name (contact_parts.h),
// each with the coefficients the scene gave it (ContactModel, contact_model.h) for the
// pair type of the law (ContactPairProperties::pair_type), and of the rolling and twisting
// resistance where the scene turns them on.
//
// The DEM finds the touching pairs and gathers their kinematics into a ContactBatch; the
// law turns the batch into forces in one call: each part runs one short loop over the
// contacts, and between them the law assembles the normal force
//     F_n = max(0, F(delta) - c(delta) d(delta)/dt)   (a contact cannot pull).
#pragma once

#include "src/dem/contact/contact_batch.h"
#include "src/dem/contact/contact_kinds.h"
#include "src/dem/contact/contact_model.h"
#include "src/dem/contact/contact_parts.h"

#include <memory>
#include <string>

namespace graindamp
{
  class ContactLaw
  {
  public:
    // The chosen parts for the kinds of contact of one pair type (contact_kinds.h), each
    // with its coefficients of that pair type. Unknown or incompatible names are input
    // errors of their parameter. The parts are chosen by the first kind's model (the
    // scene's Particles section): every kind has the same parts.
    explicit ContactLaw(const ContactKinds &kinds);
    // One kind of bodies all alike.
    ContactLaw(const ContactModel &model, const ContactPairProperties &pair)
      : ContactLaw(ContactKinds::one(model, pair))
    {}

    // What a caller does with each block of contacts while the block is in the cache: fill
    // its kinematics before the law, and take its forces after.
    class BlockWork
    {
    public:
      virtual ~BlockWork() = default;
      virtual void
      before(ContactRange range) = 0;
      virtual void
      after(ContactRange range) = 0;
    };
    // Forces and history for every contact of the batch over a step dt, block by block
    // (dem_blocks::contacts), each block between `work`'s before and after where given.
    void
    compute(ContactBatch &batch, double dt, BlockWork *work = nullptr) const;
    // Duration of an elastic binary impact at normal speed v (s): the shortest of the kinds.
    double
    contact_time(double impact_speed_m_s) const;
    // Largest stable explicit step for an impact at speed v (s): the smallest of the kinds.
    double
    stable_time_step(double impact_speed_m_s) const;
    // The normal dashpot's coefficient c(delta) at the largest overlap of an impact at speed
    // v (N s/m): the strongest the contact's damping gets, of any kind.
    double
    peak_dashpot_N_s_m(double impact_speed_m_s) const;
    // The damping coefficient of kind k in use (after any restitution conversion), and the
    // restitution of a binary impact that it gives.
    double
    damping_coefficient(const std::size_t k = 0) const
    {
      return damping_->damping_coefficient(k);
    }
    double
    restitution(const std::size_t k = 0) const
    {
      return damping_->restitution(k);
    }
    // Whether the law resists rolling or twisting: its batches then carry the relative
    // angular velocity, the torques and their history (ContactBatch::resists_rotation).
    bool
    resists_rotation() const
    {
      return rolling_ || twisting_;
    }
    // The first kind's bodies (a bed of one species and size: its only kind).
    const ContactPairProperties &
    pair() const
    {
      return kinds_.pairs[0];
    }
    const ContactKinds &
    kinds() const
    {
      return kinds_;
    }

  private:
    double
    stable_time_step(double impact_speed_m_s, std::size_t k) const;

    ContactKinds                     kinds_;
    std::unique_ptr<NormalForce>     normal_;
    std::unique_ptr<NormalDamping>   damping_;
    std::unique_ptr<TangentialForce> tangential_;
    // Null where off.
    std::unique_ptr<ContactTorque> rolling_, twisting_;
  };
} // namespace graindamp
