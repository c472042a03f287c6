// Simulation/Accuracy: the resolution a backend needs for a target relative error of its mode
// frequencies up to the band, from models fitted to measured errors. Each backend's model is
// in its own folder (fdtd/fdtd_accuracy.h, fem/fem_accuracy.h, modal/modal_accuracy.h); the
// fits are validation/fit_accuracy_models.py's, on the errors that
// `graindamp validate --full --only speed_accuracy_trade` measures against the Rayleigh-Ritz
// reference (the figures are in doc/validation.md).
//
// The models are in dimensionless variables, so that they carry over to other plates and
// bands: the mesh or grid spacing over the bending wavelength at the band,
//   lambda_b = 2 pi / k,   k^4 = omega_b^2 rho h / D,   omega_b = 2 pi f_band,
// and, for an implicit step, omega_b dt. Each constant is the largest of its fits, so that
// the prediction is never below a measured point.
//
// Under the loads. With particles on the plate, what a user reads of the coupled scene (the
// (1,1) peak the bed shifts, the energy the hammer puts in, the particles' dissipation)
// depends on the plate's point mobility over the spectrum the point loads drive, not only
// the band's: a hammer pulse of duration T drives the plate up to about 1 / T, and its energy
// enters by the point mobility there. The surface must then resolve the bending wavelength
// lambda_r at the loads' reach f_r (ModellingNeeds::load_reach_Hz); each backend's model says
// with how many nodes or modes. With these the input energy and the particles' dissipation
// are within coupled_energy_multiple times Simulation/Accuracy (auto's promise on a coupled
// scene).
#pragma once

#include "src/plate/plate_description.h"

namespace graindamp::accuracy
{
  // The bending wavelength of the plate at `frequency_Hz` (m).
  double
  bending_wavelength_m(const PlateDescription &plate, double frequency_Hz);
  // The bending wavelength at the loads' reach over `count` (infinite without a reach).
  double
  reach_wavelength_share_m(const PlateDescription &plate, double load_reach_Hz, double count);

  // The Kirchhoff plate's model error at `frequency_Hz`: how much too high its bending
  // frequencies are against three-dimensional elasticity (and the Reissner-Mindlin plate),
  //   c_e h P / A + (k h)^2 / 24 (1 + 2 / (kappa (1 - nu))),   kappa = pi^2 / 12:
  // the free edges' boundary layer, first order in h (P / A the perimeter over the area),
  // and the interior shear and rotary inertia, second order (Timoshenko's correction with
  // E / (1 - nu^2)). c_e is the largest of the fits of validation/fit_model_error.py to the
  // gap between the `fem` backend's two theories (doc/validation.md).
  double
  kirchhoff_model_error(const PlateDescription &plate, double frequency_Hz);
  // The edge term's coefficient c_e.
  constexpr double kirchhoff_edge_coefficient = 0.12;
  // The Reissner-Mindlin plate's (Backend/FEM/Theory = mindlin) model error at
  // `frequency_Hz`, |f / f_3D - 1| <= c_m (k h)^2: what the shear correction 5/6 and the
  // plane-stress thickness leave of the three-dimensional dispersion and edge layer, second
  // order in k h. c_m bounds every bending mode up to 1 kHz of the two plates that
  // validation/solid_plate.py compares with CalculiX's bricks (doc/validation.md); its case
  // fails if a mode's gap exceeds the bound.
  double
                   mindlin_model_error(const PlateDescription &plate, double frequency_Hz);
  constexpr double mindlin_model_coefficient = 0.012;
  // The model error of the plate theory a plate is of (PlateTraits::thin_plate_model).
  double
  plate_model_error(const PlateDescription &plate, double frequency_Hz, bool thin_plate_model);

  // The share of the target a discretisation in space gets (fem's mesh; modal's source),
  // the time step or the truncation the rest.
  constexpr double space_share = 0.8;
  // The coupled figures' promise, in multiples of Simulation/Accuracy.
  constexpr double coupled_energy_multiple = 4;
  // The reach is counted up to this multiple of the band: beyond it (a shorter hammer or a
  // lower band) the resolution would grow with the fourth power of the ratio for fem and
  // fdtd, and the promise holds only as far as the resolution at this multiple goes.
  constexpr double largest_reach_over_band = 5;
} // namespace graindamp::accuracy
