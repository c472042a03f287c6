// The particle-particle contacts of a step: which pairs of the neighbour list touch, the
// relative velocity of their contact points, the contact law, and the equal and opposite
// forces and torques on the two spheres.
#pragma once

#include "src/dem/contact/contact_batch.h"
#include "src/dem/contact/contact_law.h"
#include "src/dem/dem_statistics.h"
#include "src/dem/neighbour_list.h"
#include "src/dem/particle_arrays.h"

#include <array>
#include <memory>
#include <vector>

namespace graindamp
{
  class DemEnergyAccounts;

  class PairContacts
  {
  public:
    // Spheres of `species_count` species under `law` (immutable: copies share it), whose
    // kinds are the species' pairs (contact_kinds.h).
    PairContacts(std::shared_ptr<const ContactLaw> law, std::size_t species_count);

    // Which listed pairs touch (centres closer than r_i + r_j), in a compact list; a pair that
    // stopped touching loses its history, and what the history still held is dissipated.
    void
    find_touching(NeighbourList        &neighbours,
                  const ParticleArrays &particles,
                  DemEnergyAccounts    &accounts);
    // The touching pairs' forces over a step dt, block by block while each is in the
    // cache: the geometry of each pair and the relative velocity of its contact points from
    // the velocity estimate (the largest approach speed goes to `statistics`), the contact
    // law, and the torques on both spheres; the pairs' histories go back to the neighbour
    // list.
    void
    compute_forces(NeighbourList            &neighbours,
                   const ParticleArrays     &particles,
                   const ParticleVelocities &estimate,
                   ContactStatistics        &statistics,
                   double                    dt_s);
    // The forces and torques on the particles.
    void
    apply_forces(const NeighbourList &neighbours, ParticleArrays &particles);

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
    // The law's work on each block of contacts (ContactLaw::BlockWork).
    class BlockWork;
    // The steps of find_touching, compute_forces and apply_forces, on the rows [begin, end)
    // of the neighbour list or the contacts [begin, end).
    std::size_t
    mark_touching(NeighbourList        &neighbours,
                  const ParticleArrays &particles,
                  std::size_t           begin,
                  std::size_t           end,
                  std::vector<int>     &released) const;
    void
    list_touching(const NeighbourList &neighbours,
                  std::size_t          begin,
                  std::size_t          end,
                  std::size_t          first_contact,
                  std::size_t          end_contact);
    // The kinematics of the contacts [begin, end); `alike`: the particles are (one radius,
    // one kind: the scalars of a bed of one species and size).
    template <bool alike>
    double
    gather_block(const NeighbourList      &neighbours,
                 const ParticleArrays     &particles,
                 const ParticleVelocities &estimate,
                 std::size_t               begin,
                 std::size_t               end);
    void
    gather_rotation(const NeighbourList      &neighbours,
                    const ParticleVelocities &estimate,
                    std::size_t               begin,
                    std::size_t               end);
    void
    contact_torques(NeighbourList        &neighbours,
                    const ParticleArrays &particles,
                    std::size_t           begin,
                    std::size_t           end);
    // The torques on the second spheres: those on the first but for a rolling or
    // twisting resistance, whose torque is opposite on the two, and for spheres of
    // different radii (different lever arms).
    bool
    second_torque_differs() const
    {
      return batch_.resists_rotation || !alike_;
    }
    const double *
    second_torque(const std::vector<double> &first, const std::vector<double> &second) const
    {
      return second_torque_differs() ? second.data() : first.data();
    }
    void
    scatter_forces(ParticleArrays &particles) const;
    void
    gather_forces(const NeighbourList &neighbours,
                  ParticleArrays      &particles,
                  std::size_t          begin,
                  std::size_t          end) const;

    std::shared_ptr<const ContactLaw> law_;
    bool                              alike_;
    int                               species_count_;
    // The touching pairs of this step: the two particles and the pair's slot in the
    // neighbour list (where its history is kept).
    ContactBatch     batch_;
    std::vector<int> first_, second_, slot_;
    // Each listed pair's contact in the batch (-1: not touching); the first contact of each
    // row (its contacts are the next row's first less its own), of each block of rows, and
    // the slots of the pairs that stopped touching in it.
    std::vector<int> contact_of_slot_, row_first_;
    // One thread's scatter_forces: each particle's force and torque side by side.
    using ForceTorque = std::array<double, 6>;
    mutable std::vector<ForceTorque> force_torque_;
    // The largest approach speed of each block of contacts (m/s).
    std::vector<double>           block_approach_m_s_;
    std::vector<std::size_t>      block_first_;
    std::vector<std::vector<int>> released_;
    // The torque on the first sphere of each contact, and on the second where it differs
    // (N m).
    std::vector<double> qx_, qy_, qz_, px_, py_, pz_;
  };
} // namespace graindamp
