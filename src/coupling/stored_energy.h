// The parts of the stored energy of plate and particles at an instant (J): the plate's
// kinetic and strain energy, the particles' kinetic, gravitational and contact energy (zero
// without particles).
#pragma once

#include <array>

namespace graindamp
{
  struct StoredEnergyParts
  {
    double plate_kinetic_J = 0, plate_strain_J = 0;
    double particle_kinetic_J = 0, particle_gravitational_J = 0, particle_contact_J = 0;

    // Their sum, added as the models add them: the plate's, then the particles'.
    double
    stored_J() const
    {
      return (plate_kinetic_J + plate_strain_J) +
             ((particle_kinetic_J + particle_gravitational_J) + particle_contact_J);
    }
    double
    kinetic_J() const
    {
      return plate_kinetic_J + particle_kinetic_J;
    }
    // In the order above (a checkpoint's, and the largest change of one part).
    std::array<double, 5>
    as_array() const
    {
      return {plate_kinetic_J,
              plate_strain_J,
              particle_kinetic_J,
              particle_gravitational_J,
              particle_contact_J};
    }
    static StoredEnergyParts
    from_array(const std::array<double, 5> &parts)
    {
      return {parts[0], parts[1], parts[2], parts[3], parts[4]};
    }
  };
} // namespace graindamp
