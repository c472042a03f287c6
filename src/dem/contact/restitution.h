// Restitution of a Hertz contact with Tsuji's viscous damping, computed from the law.
//
// The normal force is F = max(0, k delta^{3/2} + alpha sqrt(m* k) delta^{1/4} d(delta)/dt).
// With delta = L s, t = (L/v) tau, L = (m* v^2/k)^{2/5}, an impact at speed v becomes
//     s'' = -max(0, s^{3/2} + alpha s^{1/4} s'),   s(0) = 0, s'(0) = 1,
// which contains neither v, m* nor k: the restitution e = -s'(end) depends on alpha alone
// (Tsuji et al. 1992). graindamp integrates this equation (RK4, fine steps) rather than
// using a fitted polynomial, and inverts it to find the alpha that gives a requested e.
#pragma once

namespace graindamp
{
  // Restitution of a binary impact for damping coefficient alpha >= 0.
  double
  hertz_tsuji_restitution(double alpha);
  // The alpha >= 0 for which hertz_tsuji_restitution(alpha) = e, 0 < e <= 1.
  double
  hertz_tsuji_alpha_for_restitution(double e);
} // namespace graindamp
