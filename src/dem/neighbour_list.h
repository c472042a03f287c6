// Verlet neighbour list built by linked cells, with the tangential history of each pair.
//
// The list holds every pair (i, j), j > i, closer than the cutoff (2 r + skin), in
// compressed rows: the partners of i are partner[start[i] .. start[i+1]). Building
// sorts the particles into cubic cells of side >= cutoff and looks at the 27 cells around
// each one, so its cost is linear in the number of particles. The list stays valid while
// no particle has moved more than skin/2 since the build. On a rebuild the history of
// pairs that persist is carried over.
#pragma once

#include "src/dem/contact/contact_batch.h"
#include "src/dem/particle_arrays.h"

#include <array>
#include <iosfwd>
#include <vector>

namespace graindamp
{
  using ContactHistory = std::array<double, 4>; // spring displacement x, y, z; stored energy

  class NeighbourList
  {
  public:
    void
    build(const ParticleArrays &particles, double cutoff_m, double skin_m);
    bool
    needs_rebuild(const ParticleArrays &particles) const;
    // After particles were dropped: new_index[i] is the new index of old particle i, or
    // -1 if it is gone (the order of the rest is kept). The next build() then carries
    // the history over as usual.
    void
    renumber(const std::vector<int> &new_index);

    std::vector<int>            start;    // size n + 1
    std::vector<int>            partner;  // j of each pair
    std::vector<ContactHistory> history;  // one per pair
    std::vector<unsigned char>  touching; // one per pair: in contact at the last step
    // One per pair where the contacts resist rolling or twisting (keeps_torque_history, set
    // before the first build), else empty.
    bool                       keeps_torque_history = false;
    std::vector<TorqueHistory> torque_history;
    // The pairs where a particle is the partner j: the slots of particle j's pairs (i, j),
    // i < j, are incoming_slot[incoming_start[j] .. incoming_start[j+1]), ascending, so
    // that a particle's forces can be gathered in the order a loop over the slots adds them.
    std::vector<int> incoming_start, incoming_slot;

    long
    builds() const
    {
      return builds_;
    }

    // The whole list with its histories, bit for bit.
    void
    save_state(std::ostream &out) const;
    void
    load_state(std::istream &in);

  private:
    // The linked cells of a build: cubes of side >= cutoff over the particles' box.
    struct CellGrid
    {
      double lo[3] = {0, 0, 0}, side = 0;
      int    dims[3] = {1, 1, 1};
      long
      count() const
      {
        return static_cast<long>(dims[0]) * dims[1] * dims[2];
      }
      long
      index_of(const int c[3]) const
      {
        return (static_cast<long>(c[2]) * dims[1] + c[1]) * dims[0] + c[0];
      }
      void
      cell_of(const ParticleArrays &p, int i, int c[3]) const;
    };
    void
    size_cells(const ParticleArrays &p, double cutoff_m);
    void
    sort_into_cells(const ParticleArrays &p);
    void
    list_pairs(const ParticleArrays &p, double cutoff_m);
    // The partners of particle i, ascending, appended to `found`.
    void
    list_row(const ParticleArrays &p, int i, double cutoff_m, std::vector<int> &found) const;
    void
    carry_history(const NeighbourList &old);
    void
    index_incoming();

    std::vector<double> x0_, y0_, z0_; // positions at the last build
    double              half_skin2_ = 0;
    long                builds_     = 0;
    CellGrid            cells_;
    std::vector<int>    cell_start_, cell_particles_;
    std::vector<long>   home_cell_;
  };

  // Every pair closer than `cutoff` by comparing all pairs (a reference for tests).
  std::vector<std::array<int, 2>>
  all_pairs_within(const ParticleArrays &particles, double cutoff_m);
} // namespace graindamp
