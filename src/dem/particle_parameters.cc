#include "src/dem/particle_parameters.h"

#include "src/base/errors.h"
#include "src/base/material_limits.h"
#include "src/base/text.h"

#include <cmath>

namespace graindamp
{
  namespace
  {
    // Each parameter in its range can still give a particle without mass (a radius of
    // 1e-110 m: r^3 is 0 in double) or with an infinite one; the contact laws and the time
    // steps divide by it. The parameter that drove it there is named.
    void
    check_mass(const ParticleParameters &p, const ParameterSection &s)
    {
      const double      m = p.mass_kg(), inertia = p.moment_of_inertia_kg_m2();
      const std::string accepted = " that gives a particle a mass 4/3 pi r^3 rho and a moment of "
                                   "inertia that are finite and above 0 (here " +
                                   format_display(m) + " kg and " + format_display(inertia) +
                                   " kg m^2)";
      if (!(m > 0) || !(inertia > 0))
        throw InputError(s.path("Radius"), format_number(p.radius_m), "a radius" + accepted);
      if (!std::isfinite(m) || !std::isfinite(inertia))
        throw InputError(s.path("Density"), format_number(p.density_kg_m3), "a density" + accepted);
    }
  } // namespace

  double
  ParticleParameters::mass_kg() const
  {
    return density_kg_m3 * 4.0 / 3.0 * M_PI * radius_m * radius_m * radius_m;
  }

  double
  ParticleParameters::moment_of_inertia_kg_m2() const
  {
    return 0.4 * mass_kg() * radius_m * radius_m;
  }

  void
  ParticleParameters::declare_parameters(const ParameterSection &s)
  {
    s.declare("Count",
              "80",
              ValueSpec::integer(0, 10000000),
              "Number of particles; 0 = a bare plate (no DEM).");
    s.declare("Radius", "0.004", ValueSpec::positive("m", 1), "Particle radius r.");
    s.declare("Density",
              "11337",
              ValueSpec::real(smallest_density_kg_m3, largest_density_kg_m3, "kg/m^3"),
              "Particle density.");
    s.declare("Young's modulus",
              "17.2e9",
              ValueSpec::positive("Pa", largest_modulus_Pa),
              "Particle Young's modulus E.");
    s.declare("Shear modulus",
              "5.6e9",
              ValueSpec::positive("Pa", largest_modulus_Pa),
              "Particle shear modulus G.");
    s.declare("Poisson's ratio",
              "0.44",
              ValueSpec::real(-1, 0.5, "", true, true),
              "Particle Poisson's ratio.");
    s.declare("Arrangement",
              "lattice",
              ValueSpec::text("lattice, random, or the path of a CSV file with columns "
                              "x_m,y_m,z_m"),
              "Initial positions: a lattice, random without overlap, or read from a CSV file "
              "(relative paths are taken from the scene file's folder): columns x_m,y_m,z_m, "
              "and optionally vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s (the initial "
              "velocities), radius_m (which must be Radius) and time_s, id (a particles.csv "
              "of an earlier run: its particles at Arrangement time).");
    s.declare("Arrangement time",
              "last",
              ValueSpec::text("last, or one of the times (s) of the Arrangement file"),
              "The time of a particles.csv snapshot to start from: last, or a time (s).");
    s.declare("Seed",
              "1",
              ValueSpec::integer(0, 2147483647),
              "Seed of the random arrangement and of the lattice jitter.");
    s.declare("Lattice spacing",
              "0",
              ValueSpec::non_negative("m", 1),
              "Centre distance of the lattice; 0 = spread the particles evenly over the "
              "fewest layers that hold them.");
    s.declare("Lattice jitter",
              "0.1",
              ValueSpec::real(0, 0.5, ""),
              "Random horizontal offset of lattice sites, as a fraction of the free gap "
              "between neighbours (breaks the symmetry of stacked columns).");
    // The contact law, part by part, each part's coefficients in its own subsection.
    ContactModel::declare_parameters(s);
    // Aliases of the parts' coefficients at the level of Particles: a scene or --set that
    // uses one sets the declared path in the part's subsection, with a note.
    s.declare_alias("Damping coefficient", "Tsuji/Damping coefficient");
    s.declare_alias("Plate damping coefficient", "Tsuji/Plate damping coefficient");
    s.declare_alias("Restitution", "Tsuji/Restitution");
    s.declare_alias("Plate restitution", "Tsuji/Plate restitution");
    s.declare_alias("Friction coefficient", "Mindlin/Friction coefficient");
  }

  ParticleParameters
  ParticleParameters::parse_parameters(const ParameterSection &s)
  {
    ParticleParameters p;
    p.count             = s.get_integer("Count");
    p.radius_m          = s.get_double("Radius");
    p.density_kg_m3     = s.get_double("Density");
    p.youngs_modulus_Pa = s.get_double("Young's modulus");
    p.shear_modulus_Pa  = s.get_double("Shear modulus");
    p.poissons_ratio    = s.get_double("Poisson's ratio");
    p.arrangement       = s.get("Arrangement");
    p.arrangement_time  = s.get("Arrangement time");
    p.seed              = s.get_integer("Seed");
    p.lattice_spacing_m = s.get_double("Lattice spacing");
    p.lattice_jitter    = s.get_double("Lattice jitter");
    p.contact           = ContactModel::parse_parameters(s);
    check_mass(p, s);
    return p;
  }
} // namespace graindamp
