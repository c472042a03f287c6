// The particle-particle contacts of a step: which pairs of the neighbour list touch, the
// relative velocity of their contact points, the contact law, and the equal and opposite
// forces and torques on the two spheres.
#pragma once

#include "src/dem/contact/contact_batch.h"
#include "src/dem/contact/contact_law.h"
#include "src/dem/dem_statistics.h"
#include "src/dem/neighbour_list.h"
#include "src/dem/particle_arrays.h"

#include <memory>
#include <vector>

namespace graindamp
{
  class DemEnergyAccounts;

  class PairContacts
  {
  public:
    // Spheres of radius `radius_m`, all alike, under `law` (immutable: copies share it).
    PairContacts(std::shared_ptr<const ContactLaw> law, double radius_m);

    // Which listed pairs touch (centres closer than 2 r), in a compact list; a pair that
    // stopped touching loses its history, and what the history still held is dissipated.
    void
    find_touching(NeighbourList        &neighbours,
                  const ParticleArrays &particles,
                  DemEnergyAccounts    &accounts);
    // The geometry of each touching pair and the relative velocity of its contact points,
    // from the velocity estimate; the largest approach speed goes to `statistics`.
    void
    gather_kinematics(const NeighbourList      &neighbours,
                      const ParticleArrays     &particles,
                      const ParticleVelocities &estimate,
                      ContactStatistics        &statistics);
    void
    compute_forces(const double dt_s)
    {
      law_->compute(batch_, dt_s);
    }
    // The forces and torques on both spheres of each pair; the pairs' histories go back to
    // the neighbour list.
    void
    apply_forces(NeighbourList &neighbours, ParticleArrays &particles) const;

    const ContactLaw &
    law() const
    {
      return *law_;
    }
    // The touching pairs: contact k is between particles first()[k] and second()[k].
    const ContactBatch &
    batch() const
    {
      return batch_;
    }
    const std::vector<int> &
    first() const
    {
      return first_;
    }
    const std::vector<int> &
    second() const
    {
      return second_;
    }

  private:
    std::shared_ptr<const ContactLaw> law_;
    double                            radius_m_;
    // The touching pairs of this step: the two particles and the pair's slot in the
    // neighbour list (where its history is kept).
    ContactBatch     batch_;
    std::vector<int> first_, second_, slot_;
  };
} // namespace graindamp
