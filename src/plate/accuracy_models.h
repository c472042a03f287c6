// The resolution a backend needs for a target error of its mode frequencies up to the band
// (Simulation/Accuracy), from models fitted to measured errors: the mode part of the
// speed/accuracy trade that `graindamp validate --full --only speed_accuracy_trade`
// measures (the worst relative error of the elastic modes against the Rayleigh-Ritz
// reference, for each resolution of each backend, on the paper's plate with a 1 kHz band),
// taken over every mode up to the band as Simulation/Accuracy defines it, by
// validation/fit_accuracy_models.py (the trade's first 20 modes reach 815 Hz only, where
// the errors are up to 20 % smaller).
//
// The models are in dimensionless variables, so that they carry over to other plates and
// bands: the mesh or grid spacing over the bending wavelength at the band,
//   lambda_b = 2 pi / k,   k^4 = omega_b^2 rho h / D,   omega_b = 2 pi f_band,
// and, for an implicit step, omega_b dt.
//   fdtd   eps = C (h / lambda_b)^2, the centred differences' second order: C = 4.12 (h =
//          10, 7.46, 5 and 3.5 mm give 4.07, 4.10, 4.11, 4.12);
//   fem    eps = C_p (h_c / lambda_b)^(2 (p - 1)), the eigenvalues' order for FE_Q(p):
//          C_2 = 1.18 (12, 16, 24 cells: 1.12, 1.15, 1.18), C_3 = 0.68 (the paper's plate
//          at 6, 8, 12 cells: 0.415, 0.527, 0.555; FV12's, nu = 0.3, at bands of 8 to 40 Hz,
//          7 to 14 cells: 0.35 to 0.673, largest where a mode has just entered the band), C_4 =
//          0.235 (4, 6, 8 cells: 0.094, 0.21, 0.235: the order is reached on the finer meshes only,
//          so coarse ones do better than this);
// each C the largest of its fits, so that the prediction is never below a measured point.
//   Newmark's average acceleration lengthens a period by (omega dt)^2 / 12, a frequency
//          error of that size at omega.
// A fem mesh gets 0.8 of the target, its step the rest; `modal` keeps the modes of its
// source, whose mesh it builds for the target the same way (the modes below the band are
// the source's own), and gives the rest to its truncation:
//   modal  eps_t = K / c^2 with the static correction, c the cut-off over the band: the
//          truncated modes' inertia, which the static correction leaves out, shifts a
//          coupled mode by about (omega / omega_cut)^2 of the part of the compliance they
//          carry. K = 0.0074, the largest of the measured points: the paper's scene with
//          80 particles, its (1,1) peak against fem Q4, 0.184 % at c = 2 (K = 0.0074),
//          0.044 % at 3 (0.0040), 0.097 % at 4 (0.0155 by this rule, but within the
//          arrangements' own spread of 0.04 %: not a truncation error); and the resting
//          sphere against Ritz (tests/test_modal_plate.cc), 0.235 % at c = 1.25 to 2 and
//          0.080 % at 3 and 4, set by the static grid's pitch, not by c. Without the static
//          correction the sphere's peaks erred by 1.0 to 1.8 % at every c from 1.25 to 4:
//          modal_uncorrected_error = 0.018, whatever c.
//
// Under the loads. With particles on the plate, what a user reads of the coupled scene (the
// (1,1) peak the bed shifts, the energy the hammer puts in, the particles' dissipation)
// depends on the plate's point mobility over the spectrum the point loads drive, not only
// the band's: a half-sine hammer of 0.2 ms puts 68 % of its energy above 1 kHz and 3 %
// above 5 kHz, and it enters the plate by the point mobility there. (A bare plate's input
// is that of the infinite plate, P^2 T / (16 sqrt(D rho h)), 1.669 mJ on the paper's plate at
// 100 N, where fem Q3 on 24 x 24 cells gives 1.668.) The surface must then resolve the
// bending wavelength lambda_r at the loads' reach f_r (ModellingNeeds::load_reach_Hz, 1 / T):
//   fem    nodes (h_c / p) at most lambda_r / fem_nodes_per_reach_wavelength with the fixed
//          loads (the hammer) on nodes; at most lambda_r / fem_nodes_between_loads where they
//          cannot be put on nodes (a point load between nodes enters through the shape
//          functions, which smooth the near field it drives: the input erred by 5 % with the
//          hammer between nodes 0.14 lambda_r apart, by 0.6 % on a node 0.17 lambda_r apart);
//   fdtd   grid spacing at most lambda_r / fdtd_points_per_reach_wavelength;
//   modal  its source's mesh as fem's, and a cut-off of at least modal_reach_cutoff f_r;
//          and at least modal_contact_cutoff f_c, f_c = 1 / t_c the reach of the particles'
//          own contacts (ModellingNeeds::contact_reach_Hz), where the plate has at most
//          modal_most_modes_for_contacts modes below it. The static correction holds the
//          truncated modes without their inertia, which a contact that lasts t_c drives
//          dynamically up to about 1 / t_c (the particles' dissipation on the box off the
//          plate's centre, against the cut-off, is in the user guide).
// Fitted on the paper's scene (80 particles, the hammer under the bed's centre, 100 N,
// against fem Q3 on 24 x 24 cells), the worst of the meshes that put a node under the hammer
// and those that put it between nodes; the measured figures are in the user guide. With
// these the input energy and the particles' dissipation are within coupled_energy_multiple
// times Simulation/Accuracy (auto's promise on a coupled scene).
#pragma once

#include "src/plate/plate_description.h"

namespace graindamp::accuracy
{
  // The bending wavelength of the plate at `frequency_Hz` (m).
  double
  bending_wavelength_m(const PlateDescription &plate, double frequency_Hz);

  // fdtd: the error of a grid spacing, and the spacing for an error.
  double
  fdtd_error(const PlateDescription &plate, double band_Hz, double spacing_m);
  double
  fdtd_spacing_m(const PlateDescription &plate, double band_Hz, double error);

  // fem: the share of the target the mesh gets (the step the rest).
  constexpr double fem_space_share = 0.8;
  struct FemResolution
  {
    int    degree;
    double cell_size_m;
    double predicted_error; // of the mesh
  };
  double
  fem_error(const PlateDescription &plate, double band_Hz, int degree, double cell_size_m);
  // The mesh for `error` at `degree`, or, with degree 0, at the degree of 2 to 4 that needs
  // the fewest dofs.
  FemResolution
  fem_resolution(const PlateDescription &plate, double band_Hz, double error, int degree);
  // Newmark's step for a frequency error `error` at the band.
  double
  newmark_step_s(double band_Hz, double error);

  // modal: the truncation's error at cut-off factor c with the static correction, and the
  // factor for an error (at least modal_fewest_cutoff: below it the bare plate's
  // accelerance erred by 0.68 dB at 1.25 against 0.12 at 1.5, validate's trade).
  // Under the loads (above): resolutions at the loads' reach, and the promise they keep.
  constexpr double fem_nodes_per_reach_wavelength   = 6;
  constexpr double fem_nodes_between_loads          = 13;
  constexpr double fdtd_points_per_reach_wavelength = 13;
  constexpr double modal_reach_cutoff               = 1.2;
  constexpr double modal_contact_cutoff             = 1.25;
  constexpr double modal_most_modes_for_contacts    = 1000;
  constexpr double coupled_energy_multiple          = 4;
  // The reach is counted up to this multiple of the band: the paper's scene, 1/T = 5 times
  // its band, is measured within it; a shorter hammer or a lower band would multiply the
  // cost (on a 1 mm plate at a 250 Hz band, fem's mesh 13 times the dofs and its step, held
  // by the point mass, 13 times shorter; on a 5 m plate at 20 Hz, modal's cut-off at 300
  // times the band), so beyond it the promise holds only as far as that resolution goes.
  constexpr double largest_reach_over_band = 5;
  // The node spacing of fem, and the grid spacing of fdtd, the loads' reach asks for
  // (infinite without one).
  double
  fem_node_spacing_under_loads_m(const PlateDescription &plate, double load_reach_Hz);
  double
  fem_node_spacing_between_loads_m(const PlateDescription &plate, double load_reach_Hz);
  double
  fdtd_spacing_under_loads_m(const PlateDescription &plate, double load_reach_Hz);

  constexpr double modal_uncorrected_error = 0.018;
  constexpr double modal_fewest_cutoff     = 1.5;
  double
  modal_truncation_error(double cutoff_factor);
  double
  modal_cutoff_factor(double error);
} // namespace graindamp::accuracy
