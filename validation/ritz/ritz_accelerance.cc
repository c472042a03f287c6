// The Rayleigh-Ritz reference's accelerance between two points of a plate with a point
// oscillator (a resting particle, linearised) standing on it, as a CSV that
// `graindamp compare` reads: frequency_Hz,ritz_mag_m_s2_N,ritz_dB,ritz_phase_rad. The
// natural frequencies (extrapolated in the basis) go to stderr.
//
//   build/validation/ritz/ritz_accelerance --lx M --ly M --h M --E PA --rho KG_M3 --nu NU
//       --k N_M --mu 1_S --xi S --cd N_S_M
//       --oscillator X,Y,MASS,STIFFNESS[,INERTIA,TANGENTIAL_STIFFNESS,WEIGHT,LEVER]
//       --sensor X,Y --hammer X,Y --df HZ --fmax HZ > ritz.csv
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "validation/ritz/ritz_response.h"

using namespace graindamp::ritz;

namespace
{
  std::vector<double>
  numbers(const std::string &text)
  {
    std::vector<double> v;
    std::stringstream   in(text);
    for (std::string x; std::getline(in, x, ',');)
      v.push_back(std::atof(x.c_str()));
    return v;
  }
} // namespace

int
main(int argc, char **argv)
{
  RectangularPlate                plate{0.5, 0.5, 0.01, 4.97e9, 1150, 0.388, 500};
  PlateLosses                     losses{20, 5e-7, 2};
  std::vector<AttachedOscillator> oscillators;
  std::vector<double>             sensor = {0.25, 0.25}, hammer = {0.25, 0.25};
  double                          df = 0.5, fmax = 1000;
  for (int i = 1; i + 1 < argc; i += 2)
    {
      const std::string o = argv[i], v = argv[i + 1];
      const double      x = std::atof(v.c_str());
      if (set_plate_option(plate, o, x))
        continue;
      if (o == "--mu")
        losses.mass_damping_1_s = x;
      else if (o == "--xi")
        losses.stiffness_damping_s = x;
      else if (o == "--cd")
        losses.corner_damping_N_s_m = x;
      else if (o == "--sensor")
        sensor = numbers(v);
      else if (o == "--hammer")
        hammer = numbers(v);
      else if (o == "--df")
        df = x;
      else if (o == "--fmax")
        fmax = x;
      else if (o == "--oscillator")
        {
          // A vertical oscillator, or with four more numbers a rocking sphere
          // (validation/ritz/ritz_plate.h).
          const auto s = numbers(v);
          if (s.size() == 4)
            oscillators.push_back({s[0], s[1], s[2], s[3]});
          else if (s.size() == 8)
            oscillators.push_back({s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7]});
          else
            return std::fprintf(stderr,
                                "--oscillator X,Y,MASS,STIFFNESS[,INERTIA,TANGENTIAL_STIFFNESS,"
                                "WEIGHT,LEVER]\n"),
                   1;
        }
      else
        return std::fprintf(stderr, "unknown option %s\n", o.c_str()), 1;
    }
  if (sensor.size() != 2 || hammer.size() != 2 || !(df > 0) || !(fmax > df))
    return std::fprintf(stderr, "--sensor X,Y --hammer X,Y --df HZ --fmax HZ\n"), 1;
  std::vector<double> f, natural;
  for (double x = df; x <= fmax + 1e-9; x += df)
    f.push_back(x);
  const auto h = point_accelerance(
    plate, oscillators, losses, sensor[0], sensor[1], hammer[0], hammer[1], f, {}, &natural);
  std::printf("frequency_Hz,ritz_mag_m_s2_N,ritz_dB,ritz_phase_rad\n");
  for (std::size_t k = 0; k < f.size(); ++k)
    std::printf("%.10g,%.10g,%.10g,%.10g\n",
                f[k],
                std::abs(h[k]),
                20 * std::log10(std::abs(h[k])),
                std::arg(h[k]));
  for (std::size_t j = 0; j < natural.size() && natural[j] <= fmax; ++j)
    std::fprintf(stderr, "natural %zu %.6f Hz\n", j + 1, natural[j]);
  return 0;
}
