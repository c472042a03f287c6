// The Rayleigh-Ritz reference's forced response: the accelerance between two points of the
// plate with point oscillators standing on it (a resting particle, linearised), from the
// Ritz modes, each damped as the paper's Eq. (1) damps it, by its energy shares.
//
// Frequencies are extrapolated in the basis: a point oscillator's eigenvalues converge as
// N^-2 (a point load in a global basis), so two bases N1 < N2 give
//   f = (N2^2 f(N2) - N1^2 f(N1)) / (N2^2 - N1^2)
// for the modes well below both bases' highest (below `extrapolate_below_Hz`).
//
// The damping of mode j, with mass-normalised modes c_j (c_j^T M c_j = 1), M_a and K_a the
// parts of M and K that the oscillators add (their masses; their springs and the weight's
// terms: RitzModes::attachment_mass and _stiffness) and w_c the plate's deflections at the
// corners:
//   c_j = mu (1 - c_j^T M_a c_j) + xi (omega_j^2 - c_j^T K_a c_j - k_s sum_c w_c^2)
//         + c_d sum_c w_c^2
// (mu acts on the plate's mass only, xi on its bending stiffness only, the corner
// dashpots c_d on the corners), and H(f) = -omega^2 sum_j phi_j(s) phi_j(h) /
// (omega_j^2 - omega^2 + i omega c_j).
#ifndef GRAINDAMP_VALIDATION_RITZ_RITZ_RESPONSE_H
#define GRAINDAMP_VALIDATION_RITZ_RITZ_RESPONSE_H

#include <complex>
#include <vector>

#include "validation/ritz/ritz_plate.h"

namespace graindamp::ritz
{
  struct PlateLosses
  {
    double mass_damping_1_s     = 0; // mu
    double stiffness_damping_s  = 0; // xi
    double corner_damping_N_s_m = 0; // c_d
  };

  struct ResponseSettings
  {
    int    terms_coarse = 24, terms_fine = 28;
    double extrapolate_below_Hz = 3000;
  };

  // H(f) (m/s^2)/N at (sensor_x, sensor_y) for a force at (hammer_x, hammer_y), at each
  // of `frequencies_Hz`; the extrapolated natural frequencies in `natural_Hz` if given.
  std::vector<std::complex<double>>
  point_accelerance(const RectangularPlate                &plate,
                    const std::vector<AttachedOscillator> &oscillators,
                    const PlateLosses                     &losses,
                    double                                 sensor_x,
                    double                                 sensor_y,
                    double                                 hammer_x,
                    double                                 hammer_y,
                    const std::vector<double>             &frequencies_Hz,
                    const ResponseSettings                &settings   = {},
                    std::vector<double>                   *natural_Hz = nullptr);
} // namespace graindamp::ritz

#endif
