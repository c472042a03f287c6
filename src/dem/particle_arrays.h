// The particles as a struct of arrays, for the hot loops of the DEM.
#pragma once

#include <cstddef>
#include <type_traits>
#include <vector>

namespace graindamp
{
  struct Vec3
  {
    double x, y, z;
  };

  struct ParticleArrays
  {
    std::vector<long>   id;         // stable identity (output column `id`)
    std::vector<int>    species;    // 0-based (output column `species`: 1-based)
    std::vector<double> radius;     // (m)
    std::vector<double> mass;       // (kg)
    std::vector<double> inertia;    // moment of inertia 2/5 m r^2 (kg m^2)
    std::vector<double> x, y, z;    // centre (m)
    std::vector<double> vx, vy, vz; // velocity at the last half step (m/s)
    std::vector<double> wx, wy, wz; // angular velocity at the last half step (rad/s)
    std::vector<double> fx, fy, fz; // force of the current step (N)
    std::vector<double> tx, ty, tz; // torque of the current step (N m)

    std::size_t
    size() const
    {
      return x.size();
    }

    void
    resize(std::size_t n)
    {
      id.resize(n);
      species.resize(n);
      for (auto *a : all_doubles())
        a->resize(n, 0.0);
    }

    // Moves particle `from` into slot `to` (used to drop particles that left the scene).
    void
    move(std::size_t from, std::size_t to)
    {
      id[to]      = id[from];
      species[to] = species[from];
      for (auto *a : all_doubles())
        (*a)[to] = (*a)[from];
    }

    // Every array of doubles, in the order of the state files.
    std::vector<std::vector<double> *>
    all_doubles()
    {
      return doubles_of(*this);
    }
    std::vector<const std::vector<double> *>
    all_doubles() const
    {
      return doubles_of(*this);
    }

  private:
    // The arrays of doubles of p, const where p is.
    template <class Self>
    using Doubles =
      std::conditional_t<std::is_const_v<Self>, const std::vector<double>, std::vector<double>>;
    template <class Self>
    static std::vector<Doubles<Self> *>
    doubles_of(Self &p)
    {
      return {&p.radius,
              &p.mass,
              &p.inertia,
              &p.x,
              &p.y,
              &p.z,
              &p.vx,
              &p.vy,
              &p.vz,
              &p.wx,
              &p.wy,
              &p.wz,
              &p.fx,
              &p.fy,
              &p.fz,
              &p.tx,
              &p.ty,
              &p.tz};
    }
  };

  // A property of the particles in a hot loop, read as property[i] either way: one value
  // for all (a bed of one species and one size, whose loops then keep their scalars), or
  // one per particle (a pointer into ParticleArrays).
  struct SameForAll
  {
    double value;
    double
    operator[](std::size_t) const
    {
      return value;
    }
  };

  // Every particle's velocity (m/s) and spin (rad/s) at an integer time level, where the
  // leapfrog keeps its own at the half steps (ParticleArrays): estimated for the
  // velocity-dependent forces, or centred for the energy accounts (dem_energy_accounts.h).
  struct ParticleVelocities
  {
    std::vector<double> vx, vy, vz, wx, wy, wz;

    void
    resize(const std::size_t n)
    {
      for (auto *component : {&vx, &vy, &vz, &wx, &wy, &wz})
        component->resize(n);
    }
  };
} // namespace graindamp
