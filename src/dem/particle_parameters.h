// The `Particles` section: the granular material and how it is first placed.
//
// The section itself describes the first species; up to max_species - 1 more are
// subsections `Species 2`, `Species 3`, ... with the same material, size and contact
// parameters (a Count of 0, the default, leaves a species out), and each unlike pair that
// is present has a subsection `Pair a-b` whose contact coefficients, where set, replace
// those mixed from the two species' (contact_model.h):
//
//     subsection Particles                # species 1: lead shot, 3 to 5 mm
//       set Count = 600
//       subsection Size
//         set Distribution = uniform
//         set Minimum radius = 0.0015
//         set Maximum radius = 0.0025
//       end
//       subsection Species 2              # steel shot, 2 mm
//         set Count = 300
//         set Radius = 0.001
//         set Density = 7850
//       end
//       subsection Pair 1-2
//         subsection Mindlin
//           set Friction coefficient = 0.2
//         end
//       end
//     end
#pragma once

#include "src/base/parameters.h"
#include "src/dem/contact/contact_law.h"
#include "src/dem/size_distribution.h"

#include <string>
#include <vector>

namespace graindamp
{
  // The most species a scene may have.
  constexpr int max_species = 4;

  // One species: how many, its material, its sizes and its contact coefficients.
  struct SpeciesParameters
  {
    long             count    = 80;
    double           radius_m = 0.004, density_kg_m3 = 11337;
    double           youngs_modulus_Pa = 17.2e9, shear_modulus_Pa = 5.6e9, poissons_ratio = 0.44;
    SizeDistribution size;
    // The contact law: its parts by name and their coefficients (damping, restitution,
    // friction), e.g. contact.coefficients<TsujiDamping>().restitution_pp.
    ContactModel contact;

    // Of a particle of Radius, or of radius r.
    double
    mass_kg() const;
    double
    mass_kg(double radius_m) const;
    double
    moment_of_inertia_kg_m2() const; // solid sphere: 2/5 m r^2
    double
    moment_of_inertia_kg_m2(double radius_m) const;
    // The smallest and largest radius of its sizes.
    double
    smallest_radius_m() const
    {
      return size.varies() ? size.smallest_radius_m() : radius_m;
    }
    double
    largest_radius_m() const
    {
      return size.varies() ? size.largest_radius_m() : radius_m;
    }
    // The radii of n of its particles, drawn from `seed` in the random stream `stream`
    // where its sizes vary.
    std::vector<double>
    sample_radii(long n, long seed, long stream) const
    {
      return size.varies() ? size.sample(n, seed, stream) :
                             std::vector<double>(static_cast<std::size_t>(n), radius_m);
    }

    // Count, the material, Size and the contact parts' subsections; `first` is the
    // Particles section (it alone chooses the contact parts and counts 80 by default).
    static void
    declare_parameters(const ParameterSection &section, bool first);
    static SpeciesParameters
    parse_parameters(const ParameterSection &section);
  };

  struct ParticleParameters : SpeciesParameters
  {
    std::string arrangement       = "lattice"; // lattice, random, or a CSV path x_m,y_m,z_m
    std::string arrangement_time  = "last";    // of a snapshot file: last, or a time (s)
    long        seed              = 1;
    double      lattice_spacing_m = 0;   // 0 = spread evenly over the fewest layers
    double      lattice_jitter    = 0.1; // fraction of the free gap
    // Species 2, 3, ... that are present (Count > 0), and the contact model of each unlike
    // pair a < b (0-based) at pair_models[a * max_species + b].
    std::vector<SpeciesParameters> more_species;
    std::vector<ContactModel>      pair_models;

    // Every species, the first (this section) first.
    std::vector<SpeciesParameters>
    species() const;
    long
    total_count() const;
    // Whether the particles are not all alike: more than one species, or sizes that vary.
    bool
    mixed() const;
    // Whether some species' sizes vary.
    bool
    sizes_vary() const;
    // The contact model of species a against b (0-based): a species' own, or the pair's.
    const ContactModel &
    pair_model(std::size_t a, std::size_t b) const;
    // Whether some species or pair resists rolling or twisting.
    bool
    resists_rotation() const;
    // The smallest and largest radius of any species.
    double
    smallest_radius_of_all_m() const;
    double
    largest_radius_of_all_m() const;
    // The radius of a bed of one size with the same floor area per particle: the root of
    // the particles' mean r^2 (each species' taken as the mean of its extremes').
    double
    representative_radius_m() const;

    static void
    declare_parameters(const ParameterSection &section);
    static ParticleParameters
    parse_parameters(const ParameterSection &section);
  };
} // namespace graindamp
