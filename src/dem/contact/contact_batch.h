// What a contact law works on: the touching pairs of one pair type, as a struct of arrays.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace graindamp
{
  // Which bodies touch. A contact part may have coefficients of its own for each pair type
  // (Tsuji's alpha: Particles/Tsuji/Damping coefficient and Plate damping coefficient).
  enum class ContactPairType
  {
    particle_particle,
    particle_boundary // the plate, the walls and the lid
  };

  // The two bodies of a pair type, reduced to what a contact law needs. The coefficients
  // of the model (damping, friction) belong to the parts (ContactModel), not to the pair.
  struct ContactPairProperties
  {
    ContactPairType pair_type;
    double          effective_modulus_Pa;       // E* = 1/((1-nu1^2)/E1 + (1-nu2^2)/E2)
    double          effective_shear_modulus_Pa; // G* = 1/((2-nu1)/G1 + (2-nu2)/G2)
    double          effective_radius_m;         // R* = R1 R2/(R1+R2); R on a flat
    double          effective_mass_kg;          // m* = m1 m2/(m1+m2); m against a wall or plate
  };

  // Per-contact data. Inputs: unit normal n (pointing from the partner into the first
  // body), overlap delta > 0, relative velocity of the first body's contact point with
  // respect to the partner's, and the tangential history. Outputs: the force on the first
  // body, its elastic normal part, and the updated history. In between, the parts of the
  // law hand each other sqrt(delta), the dashpot coefficient and the normal force.
  // The contacts [begin, end) of a batch: a contact law's parts work on one block of its
  // contacts at a time (the blocks of src/base/parallel_blocks.h).
  struct ContactRange
  {
    std::size_t begin, end;
  };

  // What rolling and twisting resistance (contact_parts.h: ContactTorque) work on, per
  // contact. Input: the relative angular velocity w_first - w_partner (rad/s; the
  // boundaries do not turn). Output: the torque on the first body apart from the lever
  // arm's, the partner taking its opposite (N m). History: the rolling spring's displacement
  // (m) and energy (J), the twisting spring's angle (rad) and energy (J);
  // `torque_energy_before` their sum on input.
  // What a contact keeps of its rolling and twisting springs from step to step: rolling
  // displacement x, y, z and its energy, twist angle and its energy.
  using TorqueHistory = std::array<double, 6>;

  struct ContactRotation
  {
    std::vector<double> spin_x, spin_y, spin_z, torque_x, torque_y, torque_z;
    std::vector<double> roll_x, roll_y, roll_z, roll_energy, twist_rad, twist_energy;
    std::vector<double> torque_energy_before;

    // Room for `capacity` contacts.
    void
    reserve(std::size_t capacity);
    // Contact k's history in, and out after the step.
    void
    load_history(const std::size_t k, const TorqueHistory &h)
    {
      roll_x[k] = h[0], roll_y[k] = h[1], roll_z[k] = h[2], roll_energy[k] = h[3];
      twist_rad[k] = h[4], twist_energy[k] = h[5];
    }
    TorqueHistory
    history(const std::size_t k) const
    {
      return {roll_x[k], roll_y[k], roll_z[k], roll_energy[k], twist_rad[k], twist_energy[k]};
    }
    // The energy a history holds.
    static double
    stored_J(const TorqueHistory &h)
    {
      return h[3] + h[5];
    }
  };

  // Where the bodies of a law's contacts are not all alike (ContactKinds::per_contact):
  // each contact's kind and its effective radius R* (m), sqrt(R*) and effective mass m*
  // (kg). The arrays stay empty otherwise, and the parts use their one kind's values.
  struct ContactPairing
  {
    bool                active = false;
    std::vector<int>    kind;
    std::vector<double> radius_m, root_radius, mass_kg;

    void
    reserve(std::size_t capacity);
    void
    set(const std::size_t k, const int contact_kind, const double radius, const double mass)
    {
      kind[k] = contact_kind, radius_m[k] = radius, root_radius[k] = std::sqrt(radius);
      mass_kg[k] = mass;
    }
  };

  struct ContactBatch
  {
    std::size_t         size = 0;
    std::vector<double> nx, ny, nz, overlap, vx, vy, vz;
    // Tangential history: spring displacement (m) and its stored energy (J); `he` holds
    // the stored energy of the last step on input and of this step on output.
    std::vector<double> hx, hy, hz, he, he_before;
    std::vector<double> fx, fy, fz;
    std::vector<double> f_elastic; // magnitude of the conservative normal force (N)
    // Between the parts: sqrt(delta) (m^1/2), the normal dashpot coefficient (N s/m) and
    // the normal force magnitude after damping (N).
    std::vector<double> root_overlap, damping, f_normal;
    // Rolling and twisting resistance, only where the law has them (`resists_rotation`;
    // the arrays stay empty otherwise).
    bool            resists_rotation = false;
    ContactRotation rotation;
    ContactPairing  pairing;
    // Sums over the batch, written by the law.
    double elastic_energy_J = 0; // stored in the contacts after the update
    double max_overlap_m    = 0;

    void
    clear()
    {
      size = 0;
    }
    // Makes room for one more contact and returns its index.
    std::size_t
    push();
    // Sets the size to n (contents of new entries undefined until written).
    void
    resize(std::size_t n);
  };
} // namespace graindamp
