// The Rayleigh-Ritz reference's convergence table: the frequencies (Hz) of a free
// rectangular plate on four corner springs for N = 8, 10, ... Legendre polynomials per
// direction, one column per N. Since the Ritz spaces are nested, each row decreases
// monotonically towards the plate's frequency; the last columns give an estimate of the
// limit (Aitken's delta-squared extrapolation of the last three columns where they
// decrease geometrically, else the last value) and the relative change between the last
// two N, an indication of the remaining error.
//
// The defaults are the paper's plate: 0.5 m x 0.5 m x 10 mm acrylic (E = 4.97 GPa,
// rho = 1150 kg/m^3, nu = 0.388) on 500 N/m corner springs.
//
//   build/validation/ritz/ritz_modes [--lx M] [--ly M] [--h M] [--E PA] [--rho KG_M3]
//                                    [--nu NU] [--k N_M] [--count MODES] [--terms NMAX]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "validation/ritz/ritz_plate.h"

using namespace graindamp::ritz;

namespace
{
  struct Options
  {
    RectangularPlate plate{0.5, 0.5, 0.01, 4.97e9, 1150, 0.388, 500};
    int              count     = 20;
    int              max_terms = 26;
  };



  void
  usage()
  {
    std::printf("usage: ritz_modes [--lx M] [--ly M] [--h M] [--E PA] [--rho KG_M3] [--nu NU]\n"
                "                  [--k N_M] [--count MODES] [--terms NMAX]\n");
  }



  Options
  parse(const int argc, char **argv)
  {
    Options           options;
    RectangularPlate &p = options.plate;
    for (int i = 1; i < argc; ++i)
      {
        const std::string option = argv[i];
        if (option == "--help" || i + 1 == argc)
          {
            usage();
            std::exit(option == "--help" ? 0 : 1);
          }
        const double value = std::atof(argv[++i]);
        if (set_plate_option(p, option, value))
          continue;
        if (option == "--count")
          options.count = static_cast<int>(value);
        else if (option == "--terms")
          options.max_terms = static_cast<int>(value);
        else
          {
            usage();
            std::exit(1);
          }
      }
    return options;
  }



  // Aitken's delta-squared limit of f1 > f2 > f3 when the differences shrink, else f3.
  double
  extrapolated(const double f1, const double f2, const double f3)
  {
    const double d1 = f1 - f2;
    const double d2 = f2 - f3;
    return (d1 > 0 && d2 > 0 && d2 < d1) ? f3 - d2 * d2 / (d1 - d2) : f3;
  }
} // namespace



int
main(int argc, char **argv)
{
  const Options           options = parse(argc, argv);
  const RectangularPlate &p       = options.plate;
  std::vector<int>        terms;
  for (int n = 8; n <= options.max_terms; n += 2)
    terms.push_back(n);
  if (terms.empty() || options.count < 1 || options.count > terms.front() * terms.front())
    {
      usage();
      return 1;
    }

  std::vector<std::vector<double>> frequencies_Hz; // [N][mode]
  for (const int n : terms)
    frequencies_Hz.push_back(solve_free_plate_on_corner_springs(p, n).frequencies_Hz);

  std::printf("# Rayleigh-Ritz, Legendre products: %g m x %g m x %g m, E = %g Pa, rho = %g "
              "kg/m^3, nu = %g, corner springs %g N/m (k a b / D = %.4g)\n",
              p.length_x_m,
              p.length_y_m,
              p.thickness_m,
              p.youngs_modulus_Pa,
              p.density_kg_m3,
              p.poissons_ratio,
              p.corner_stiffness_N_m,
              p.corner_stiffness_N_m * p.length_x_m * p.length_y_m / p.flexural_rigidity_N_m());
  std::printf("# frequencies (Hz) for N terms per direction\n# mode");
  for (const int n : terms)
    std::printf("     N=%-6d", n);
  std::printf("   estimate_Hz  rel_change\n");
  for (int k = 0; k < options.count; ++k)
    {
      std::printf("%6d", k + 1);
      for (std::size_t t = 0; t < terms.size(); ++t)
        std::printf("  %11.5f", frequencies_Hz[t][k]);
      const std::size_t last  = terms.size() - 1;
      const double      f_end = frequencies_Hz[last][k];
      const double      f_one = last >= 1 ? frequencies_Hz[last - 1][k] : f_end;
      const double      f_two = last >= 2 ? frequencies_Hz[last - 2][k] : f_one;
      std::printf("  %12.6f  %10.2e\n",
                  extrapolated(f_two, f_one, f_end),
                  f_end > 0 ? (f_one - f_end) / f_end : 0.0);
    }
}
