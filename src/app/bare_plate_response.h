// The bare plate's accelerance beside a run with particles, from the plate's own modes:
// what the particles changed, without a second run.
//
// The modes below 4 times the band (modal's default cut-off) of the run's discretisation
// (fem's or fdtd's; modal's source), by SLEPc, superposed with the plate's own damping:
//     H(w) = sum_r phi_r(s) phi_r(h) (-w^2) / (w_r^2 - w^2 + i w d_r),
//     d_r  = mu + xi w_r^2 + (c_d - xi k) sum_corners phi_r(x_c)^2,
// the corner dashpots (and the springs' share that xi K counted) taken on each mode's own
// diagonal (they couple the modes a little: exact for a plate without them). Exact for the
// linear bare plate otherwise, up to the modes left out above 4 times the band.
#pragma once

#include "src/coupling/scene.h"

#include <complex>
#include <string>
#include <vector>

namespace graindamp
{
  struct BarePlateResponse
  {
    int                                            modes = 0;
    std::vector<std::vector<std::complex<double>>> accelerance; // per sensor, (m/s^2)/N
  };

  // `backend`: the run's (fem, fdtd or modal; rigid has no bending: no response).
  BarePlateResponse
  bare_plate_response(const Scene               &scene,
                      const std::string         &backend,
                      const std::vector<double> &frequency_Hz);

  // bare_accelerance.csv: frequency_Hz, then NAME_dB per sensor.
  void
  write_bare_plate_accelerance(const std::string         &path,
                               const Scene               &scene,
                               const std::string         &backend,
                               const std::vector<double> &frequency_Hz);
} // namespace graindamp
