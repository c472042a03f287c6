#include "src/dem/particle_parameters.h"

#include "src/base/errors.h"
#include "src/base/material_limits.h"
#include "src/base/text.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace graindamp
{
  namespace
  {
    // Each parameter in its range can still give a particle without mass (a radius of
    // 1e-110 m: r^3 is 0 in double) or with an infinite one; the contact laws and the time
    // steps divide by it. The parameter that drove it there is named.
    void
    check_mass(const SpeciesParameters &p, const ParameterSection &s)
    {
      for (const double r : {p.smallest_radius_m(), p.largest_radius_m()})
        {
          const double      m = p.mass_kg(r), inertia = p.moment_of_inertia_kg_m2(r);
          const std::string accepted =
            " that gives a particle a mass 4/3 pi r^3 rho and a moment of inertia that are "
            "finite and above 0 (here " +
            format_display(m) + " kg and " + format_display(inertia) + " kg m^2)";
          const std::string radius = p.size.varies() ? "Size/Distribution" : "Radius";
          if (!(m > 0) || !(inertia > 0))
            throw InputError(s.path(radius),
                             p.size.varies() ? p.size.kind : format_number(r),
                             "a radius" + accepted);
          if (!std::isfinite(m) || !std::isfinite(inertia))
            throw InputError(s.path("Density"),
                             format_number(p.density_kg_m3),
                             "a density" + accepted);
        }
    }

    std::string
    species_name(const int number)
    {
      return "Species " + std::to_string(number);
    }
    std::string
    pair_name(const int a, const int b)
    {
      return "Pair " + std::to_string(a) + "-" + std::to_string(b);
    }

    // Arrangement, seed and lattice: the bed's, not a species'.
    void
    declare_placement(const ParameterSection &s)
    {
      s.declare("Arrangement",
                "lattice",
                ValueSpec::text("lattice, random, or the path of a CSV file with columns "
                                "x_m,y_m,z_m"),
                "Initial positions: a lattice, random without overlap, or read from a CSV file "
                "(relative paths are taken from the scene file's folder): columns x_m,y_m,z_m, "
                "and optionally vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s (the initial "
                "velocities), radius_m (each particle's radius; a species of one size must "
                "have its Radius), species (1, 2, ...: needed with more than one species) and "
                "time_s, id (a particles.csv of an earlier run: its particles at Arrangement "
                "time).");
      s.declare("Arrangement time",
                "last",
                ValueSpec::text("last, or one of the times (s) of the Arrangement file"),
                "The time of a particles.csv snapshot to start from: last, or a time (s).");
      s.declare("Seed",
                "1",
                ValueSpec::integer(0, 2147483647),
                "Seed of the random arrangement, the lattice jitter and the size distributions.");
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
    }
  } // namespace

  double
  SpeciesParameters::mass_kg(const double r) const
  {
    return density_kg_m3 * 4.0 / 3.0 * M_PI * r * r * r;
  }

  double
  SpeciesParameters::mass_kg() const
  {
    return mass_kg(radius_m);
  }

  double
  SpeciesParameters::moment_of_inertia_kg_m2(const double r) const
  {
    return 0.4 * mass_kg(r) * r * r;
  }

  double
  SpeciesParameters::moment_of_inertia_kg_m2() const
  {
    return moment_of_inertia_kg_m2(radius_m);
  }

  void
  SpeciesParameters::declare_parameters(const ParameterSection &s, const bool first)
  {
    s.declare("Count",
              first ? "80" : "0",
              ValueSpec::integer(0, 10000000),
              first ? "Number of particles; 0 = a bare plate (no DEM)." :
                      "Number of particles of this species; 0 = none (the species is left out).");
    s.declare("Radius",
              "0.004",
              ValueSpec::positive("m", 1),
              "Particle radius r (Size/Distribution = single).");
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
    SizeDistribution::declare_parameters(s.subsection("Size"));
    // The contact law, part by part, each part's coefficients in its own subsection (the
    // first species chooses the parts; the others give their coefficients).
    ContactModel::declare_parameters(s);
    // Aliases of the parts' coefficients at the level of the section: a scene or --set that
    // uses one sets the declared path in the part's subsection, with a note.
    s.declare_alias("Damping coefficient", "Tsuji/Damping coefficient");
    s.declare_alias("Plate damping coefficient", "Tsuji/Plate damping coefficient");
    s.declare_alias("Restitution", "Tsuji/Restitution");
    s.declare_alias("Plate restitution", "Tsuji/Plate restitution");
    s.declare_alias("Friction coefficient", "Mindlin/Friction coefficient");
  }

  SpeciesParameters
  SpeciesParameters::parse_parameters(const ParameterSection &s)
  {
    SpeciesParameters p;
    p.count             = s.get_integer("Count");
    p.radius_m          = s.get_double("Radius");
    p.density_kg_m3     = s.get_double("Density");
    p.youngs_modulus_Pa = s.get_double("Young's modulus");
    p.shear_modulus_Pa  = s.get_double("Shear modulus");
    p.poissons_ratio    = s.get_double("Poisson's ratio");
    p.size              = SizeDistribution::parse_parameters(s.subsection("Size"));
    p.contact           = ContactModel::parse_parameters(s);
    check_mass(p, s);
    return p;
  }

  void
  ParticleParameters::declare_parameters(const ParameterSection &s)
  {
    SpeciesParameters::declare_parameters(s, true);
    declare_placement(s);
    for (int a = 2; a <= max_species; ++a)
      SpeciesParameters::declare_parameters(s.subsection(species_name(a)), false);
    for (int a = 1; a <= max_species; ++a)
      for (int b = a + 1; b <= max_species; ++b)
        ContactModel::declare_pair_parameters(s.subsection(pair_name(a, b)));
  }

  ParticleParameters
  ParticleParameters::parse_parameters(const ParameterSection &s)
  {
    ParticleParameters p;
    static_cast<SpeciesParameters &>(p) = SpeciesParameters::parse_parameters(s);
    p.arrangement                       = s.get("Arrangement");
    p.arrangement_time                  = s.get("Arrangement time");
    p.seed                              = s.get_integer("Seed");
    p.lattice_spacing_m                 = s.get_double("Lattice spacing");
    p.lattice_jitter                    = s.get_double("Lattice jitter");
    // Species 2, 3, ... in turn: a species is present when its Count is > 0, and only
    // after the one before it.
    for (int a = 2; a <= max_species; ++a)
      {
        const ParameterSection species = s.subsection(species_name(a));
        if (species.get_integer("Count") == 0)
          continue;
        if (static_cast<int>(p.more_species.size()) != a - 2)
          throw InputError(species.path("Count"),
                           std::to_string(species.get_integer("Count")),
                           "0 while " + species_name(a - 1) +
                             " is left out (Count 0): species are numbered without gaps");
        p.more_species.push_back(SpeciesParameters::parse_parameters(species));
        // The parts are the bed's; a species gives its coefficients.
        const ContactModel &bed = p.contact, &own = p.more_species.back().contact;
        for (const auto &[name, chosen, bed_choice] :
             {std::tuple{"Normal force", own.normal_force, bed.normal_force},
              std::tuple{"Normal damping", own.normal_damping, bed.normal_damping},
              std::tuple{"Tangential force", own.tangential_force, bed.tangential_force}})
          if (chosen != bed_choice)
            throw InputError(species.path(name),
                             chosen,
                             bed_choice + ", the choice of Particles/" + name +
                               " (the contact parts are the whole bed's)");
      }
    p.pair_models.resize(max_species * max_species);
    const std::vector<SpeciesParameters> all = p.species();
    for (std::size_t a = 0; a < all.size(); ++a)
      for (std::size_t b = a + 1; b < all.size(); ++b)
        p.pair_models[a * max_species + b] =
          ContactModel::parse_pair(s.subsection(
                                     pair_name(static_cast<int>(a + 1), static_cast<int>(b + 1))),
                                   all[a].contact,
                                   all[b].contact);
    return p;
  }

  std::vector<SpeciesParameters>
  ParticleParameters::species() const
  {
    std::vector<SpeciesParameters> all{static_cast<const SpeciesParameters &>(*this)};
    all.insert(all.end(), more_species.begin(), more_species.end());
    return all;
  }

  long
  ParticleParameters::total_count() const
  {
    long total = count;
    for (const SpeciesParameters &s : more_species)
      total += s.count;
    return total;
  }

  bool
  ParticleParameters::mixed() const
  {
    return !more_species.empty() || sizes_vary();
  }

  bool
  ParticleParameters::sizes_vary() const
  {
    bool varies = size.varies();
    for (const SpeciesParameters &s : more_species)
      varies = varies || s.size.varies();
    return varies;
  }

  const ContactModel &
  ParticleParameters::pair_model(const std::size_t a, const std::size_t b) const
  {
    if (a == b)
      return a == 0 ? contact : more_species[a - 1].contact;
    return pair_models[std::min(a, b) * max_species + std::max(a, b)];
  }

  bool
  ParticleParameters::resists_rotation() const
  {
    bool resists = contact.resists_rotation();
    for (const SpeciesParameters &s : more_species)
      resists = resists || s.contact.resists_rotation();
    for (std::size_t a = 0; a < more_species.size() + 1; ++a)
      for (std::size_t b = a + 1; b < more_species.size() + 1; ++b)
        resists = resists || pair_model(a, b).resists_rotation();
    return resists;
  }

  double
  ParticleParameters::smallest_radius_of_all_m() const
  {
    double r = smallest_radius_m();
    for (const SpeciesParameters &s : more_species)
      r = std::min(r, s.smallest_radius_m());
    return r;
  }

  double
  ParticleParameters::representative_radius_m() const
  {
    double particles = 0, square = 0;
    for (const SpeciesParameters &s : species())
      {
        particles += static_cast<double>(s.count);
        square += static_cast<double>(s.count) * 0.5 *
                  (s.smallest_radius_m() * s.smallest_radius_m() +
                   s.largest_radius_m() * s.largest_radius_m());
      }
    return particles > 0 ? std::sqrt(square / particles) : radius_m;
  }

  double
  ParticleParameters::largest_radius_of_all_m() const
  {
    double r = largest_radius_m();
    for (const SpeciesParameters &s : more_species)
      r = std::max(r, s.largest_radius_m());
    return r;
  }
} // namespace graindamp
