#include "src/dem/contact/restitution.h"

#include <cmath>
#include <stdexcept>

namespace graindamp
{
  namespace
  {
    // Dimensionless contact force (the right-hand side without its sign).
    double
    force(const double s, const double ds, const double alpha)
    {
      if (s <= 0)
        return 0;
      const double q = std::sqrt(std::sqrt(s));
      return std::max(0.0, s * std::sqrt(s) + alpha * q * ds);
    }
  } // namespace

  double
  hertz_tsuji_restitution(const double alpha)
  {
    if (!(alpha >= 0))
      throw std::invalid_argument("hertz_tsuji_restitution: alpha must be >= 0");
    // The elastic contact lasts tau = 3.218; 2e4 RK4 steps per unit resolve the
    // delta^{1/4} start to better than 1e-7 in e.
    const double h = 5e-5;
    double       s = 0, ds = 1;
    for (long step = 0; step < 10000000; ++step)
      {
        const double k1s = ds, k1v = -force(s, ds, alpha);
        const double k2s = ds + 0.5 * h * k1v, k2v = -force(s + 0.5 * h * k1s, k2s, alpha);
        const double k3s = ds + 0.5 * h * k2v, k3v = -force(s + 0.5 * h * k2s, k3s, alpha);
        const double k4s = ds + h * k3v, k4v = -force(s + h * k3s, k4s, alpha);
        s += h / 6 * (k1s + 2 * k2s + 2 * k3s + k4s);
        ds += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        // Separation: moving apart and no longer pushed (the force, once zero during
        // restitution, stays zero: k delta^{3/2} falls faster than the damping term).
        if (ds < 0 && (s <= 0 || force(s, ds, alpha) == 0))
          return -ds;
      }
    throw std::runtime_error("hertz_tsuji_restitution: impact did not end");
  }

  double
  hertz_tsuji_alpha_for_restitution(const double e)
  {
    if (!(e > 0 && e <= 1))
      throw std::invalid_argument("hertz_tsuji_alpha_for_restitution: need 0 < e <= 1");
    if (e == 1)
      return 0;
    // e(alpha) decreases monotonically from 1 at alpha = 0; bracket, then Illinois.
    double a = 0, fa = 1 - e;
    double b = 0.5, fb = hertz_tsuji_restitution(b) - e;
    while (fb > 0)
      {
        a = b, fa = fb;
        b *= 2;
        if (b > 1e6)
          throw std::runtime_error("hertz_tsuji_alpha_for_restitution: no bracket");
        fb = hertz_tsuji_restitution(b) - e;
      }
    int side = 0;
    for (int iteration = 0; iteration < 100; ++iteration)
      {
        const double c  = (a * fb - b * fa) / (fb - fa);
        const double fc = hertz_tsuji_restitution(c) - e;
        if (std::abs(fc) < 1e-12 || std::abs(b - a) < 1e-13 * (1 + c))
          return c;
        if (fc * fb > 0)
          {
            b = c, fb = fc;
            if (side == -1)
              fa *= 0.5;
            side = -1;
          }
        else
          {
            a = c, fa = fc;
            if (side == +1)
              fb *= 0.5;
            side = +1;
          }
      }
    return (a + b) / 2;
  }
} // namespace graindamp
