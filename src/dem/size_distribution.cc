#include "src/dem/size_distribution.h"

#include "src/base/errors.h"
#include "src/base/parameters.h"
#include "src/base/text.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace graindamp
{
  namespace
  {
    // "r1:f1, r2:f2, ..." into radii and fractions; an input error of `parameter` otherwise.
    void
    parse_table(const std::string   &text,
                const std::string   &parameter,
                std::vector<double> &radii,
                std::vector<double> &fractions)
    {
      const std::string accepted =
        "pairs radius:fraction separated by commas (\"0.002:0.3, 0.003:0.7\"), radii > 0 m, "
        "fractions >= 0 and not all 0";
      std::size_t begin = 0;
      while (begin <= text.size())
        {
          const std::size_t end   = std::min(text.find(',', begin), text.size());
          const std::string entry = text.substr(begin, end - begin);
          const std::size_t colon = entry.find(':');
          double            r = 0, f = 0;
          if (colon == std::string::npos || !parse_double(entry.substr(0, colon), r) ||
              !parse_double(entry.substr(colon + 1), f) || !(r > 0) || !(f >= 0) ||
              !std::isfinite(r) || !std::isfinite(f))
            throw InputError(parameter, text, accepted);
          radii.push_back(r), fractions.push_back(f);
          begin = end + 1;
        }
      if (std::accumulate(fractions.begin(), fractions.end(), 0.0) <= 0)
        throw InputError(parameter, text, accepted);
    }

    // The counts of the table's radii: their number fractions' shares of `count`, rounded
    // by the largest remainders so that they sum to it.
    std::vector<long>
    table_counts(const SizeDistribution &d, const long count)
    {
      std::vector<double> share(d.table_radii_m.size());
      for (std::size_t k = 0; k < share.size(); ++k)
        share[k] = d.mass_fractions ? d.table_fractions[k] / std::pow(d.table_radii_m[k], 3) :
                                      d.table_fractions[k];
      const double             total = std::accumulate(share.begin(), share.end(), 0.0);
      std::vector<long>        counts(share.size());
      std::vector<std::size_t> order(share.size());
      long                     given = 0;
      for (std::size_t k = 0; k < share.size(); ++k)
        {
          share[k] *= static_cast<double>(count) / total;
          counts[k] = static_cast<long>(std::floor(share[k]));
          given += counts[k];
          order[k] = k;
        }
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return share[a] - std::floor(share[a]) > share[b] - std::floor(share[b]);
      });
      for (std::size_t m = 0; given < count; ++m, ++given)
        ++counts[order[m % order.size()]];
      return counts;
    }
  } // namespace

  double
  SizeDistribution::smallest_radius_m() const
  {
    if (kind == "uniform")
      return minimum_radius_m;
    if (kind == "lognormal")
      return minimum_radius_m > 0 ? minimum_radius_m : median_radius_m * std::exp(-3 * spread);
    if (kind == "table")
      return *std::min_element(table_radii_m.begin(), table_radii_m.end());
    return 0;
  }

  std::string
  SizeDistribution::smallest_radius_parameter() const
  {
    if (kind == "table")
      return "Table";
    return kind == "lognormal" && !(minimum_radius_m > 0) ? "Median radius" : "Minimum radius";
  }

  double
  SizeDistribution::largest_radius_m() const
  {
    if (kind == "uniform")
      return maximum_radius_m;
    if (kind == "lognormal")
      return maximum_radius_m > 0 ? maximum_radius_m : median_radius_m * std::exp(3 * spread);
    if (kind == "table")
      return *std::max_element(table_radii_m.begin(), table_radii_m.end());
    return 0;
  }

  std::vector<double>
  SizeDistribution::sample(const long count, const long seed, const long stream) const
  {
    std::vector<double> radii;
    std::seed_seq       seeds{seed, stream};
    std::mt19937_64     random(seeds);
    if (kind == "table")
      {
        const std::vector<long> counts = table_counts(*this, count);
        for (std::size_t k = 0; k < counts.size(); ++k)
          radii.insert(radii.end(), static_cast<std::size_t>(counts[k]), table_radii_m[k]);
        std::shuffle(radii.begin(), radii.end(), random);
        return radii;
      }
    const double lowest = smallest_radius_m(), highest = largest_radius_m();
    std::uniform_real_distribution<double> uniform(lowest, highest);
    std::normal_distribution<double>       normal(std::log(median_radius_m), spread);
    while (static_cast<long>(radii.size()) < count)
      {
        const double r = kind == "uniform" ? uniform(random) : std::exp(normal(random));
        if (r >= lowest && r <= highest) // the lognormal's cut
          radii.push_back(r);
      }
    return radii;
  }

  void
  SizeDistribution::declare_parameters(const ParameterSection &s)
  {
    s.declare("Distribution",
              "single",
              ValueSpec::selection({"single", "uniform", "lognormal", "table"}),
              "The species' sizes: single (every particle of Radius), uniform (between Minimum "
              "and Maximum radius), lognormal (Median radius, Spread), table (Table).");
    s.declare("Minimum radius",
              "0",
              ValueSpec::non_negative("m", 1),
              "uniform: the smallest radius; lognormal: the lower cut (0 = median e^{-3 Spread}).");
    s.declare("Maximum radius",
              "0",
              ValueSpec::non_negative("m", 1),
              "uniform: the largest radius; lognormal: the upper cut (0 = median e^{3 Spread}).");
    s.declare("Median radius",
              "0",
              ValueSpec::non_negative("m", 1),
              "lognormal: the median radius.");
    s.declare("Spread",
              "0",
              ValueSpec::real(0, 2, ""),
              "lognormal: the standard deviation of ln r.");
    s.declare("Table",
              "",
              ValueSpec::text("radius:fraction pairs separated by commas"),
              "table: the radii (m) and their fractions, \"0.002:0.3, 0.003:0.7\".");
    s.declare("Fractions",
              "number",
              ValueSpec::selection({"number", "mass"}),
              "table: whether the fractions are of the number of particles or of their mass.");
  }

  SizeDistribution
  SizeDistribution::parse_parameters(const ParameterSection &s)
  {
    SizeDistribution d;
    d.kind             = s.get("Distribution");
    d.minimum_radius_m = s.get_double("Minimum radius");
    d.maximum_radius_m = s.get_double("Maximum radius");
    d.median_radius_m  = s.get_double("Median radius");
    d.spread           = s.get_double("Spread");
    d.mass_fractions   = s.get("Fractions") == "mass";
    if (d.kind == "uniform")
      {
        if (!(d.minimum_radius_m > 0))
          throw InputError(s.path("Minimum radius"),
                           format_number(d.minimum_radius_m),
                           "a radius > 0 m (Distribution = uniform)");
        if (!(d.maximum_radius_m >= d.minimum_radius_m))
          throw InputError(s.path("Maximum radius"),
                           format_number(d.maximum_radius_m),
                           "a radius at least Minimum radius = " +
                             format_display(d.minimum_radius_m) + " m (Distribution = uniform)");
      }
    if (d.kind == "lognormal")
      {
        if (!(d.median_radius_m > 0))
          throw InputError(s.path("Median radius"),
                           format_number(d.median_radius_m),
                           "a radius > 0 m (Distribution = lognormal)");
        if (!(d.smallest_radius_m() <= d.median_radius_m &&
              d.largest_radius_m() >= d.median_radius_m) ||
            !(d.largest_radius_m() <= 1))
          throw InputError(s.path(d.minimum_radius_m > 0 || d.maximum_radius_m > 0 ?
                                    "Maximum radius" :
                                    "Spread"),
                           format_number(d.maximum_radius_m > 0 ? d.maximum_radius_m : d.spread),
                           "cuts that hold the median between them, the largest radius at "
                           "most 1 m (Distribution = lognormal)");
      }
    if (d.kind == "table")
      parse_table(s.get("Table"), s.path("Table"), d.table_radii_m, d.table_fractions);
    return d;
  }
} // namespace graindamp
