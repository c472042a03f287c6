// The sizes of one particle species (Particles/Size, Particles/Species N/Size):
//
//   single      every particle of the species' Radius (the default: today's scenes);
//   uniform     radii uniform in [Minimum radius, Maximum radius];
//   lognormal   ln r normal about ln(Median radius) with standard deviation Spread, cut at
//               Minimum and Maximum radius (unless set: the median e^{-+3 Spread});
//   table       radii with their fractions, "r1:f1, r2:f2, ...", the fractions of the number
//               of particles or of their mass (Fractions = number | mass): the counts are
//               the fractions' shares of the species' Count, rounded so that they sum to it.
//
// The radii are drawn from Particles/Seed (each species its own stream), so a scene gives
// the same bed every time.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace graindamp
{
  class ParameterSection;

  struct SizeDistribution
  {
    std::string         kind             = "single"; // single, uniform, lognormal, table
    double              minimum_radius_m = 0, maximum_radius_m = 0; // 0: unset
    double              median_radius_m = 0, spread = 0;
    std::vector<double> table_radii_m, table_fractions;
    bool                mass_fractions = false;

    // The radii of `count` particles (of a distribution that varies: not single); `stream`
    // tells the species' random stream apart.
    std::vector<double>
    sample(long count, long seed, long stream) const;
    // The smallest and largest radius the distribution gives (m), where it varies.
    double
    smallest_radius_m() const;
    double
    largest_radius_m() const;
    // The parameter of the Size subsection that sets the smallest radius, where it varies.
    std::string
    smallest_radius_parameter() const;
    bool
    varies() const
    {
      return kind != "single";
    }

    // `size` is the species' Size subsection.
    static void
    declare_parameters(const ParameterSection &size);
    static SizeDistribution
    parse_parameters(const ParameterSection &size);
  };
} // namespace graindamp
