// An independent reference for the plate backends: the Rayleigh-Ritz method with a
// global basis of Legendre-polynomial products for a rectangular Kirchhoff plate with
// free edges, a linear spring at each corner and, optionally, point oscillators (a mass
// on a spring) standing on it.
//
// It shares no code with src/, fdtd/ or fem/ and depends on Eigen only, so that an
// agreement between it and a backend is evidence and not a shared mistake.
//
// The plate occupies [0, a] x [0, b] and its deflection is sought as
//
//   w(x, y) = sum_{i,j < N} c_ij P_i(xi) P_j(eta),   xi = 2x/a - 1,  eta = 2y/b - 1,
//
// with the Legendre polynomials P_n. Every such w is admissible (free edges impose no
// essential condition), so the Ritz eigenvalues are upper bounds of the plate's that
// decrease monotonically as N grows: the spaces are nested. The method is described in
// ritz_plate.cc.
#ifndef GRAINDAMP_VALIDATION_RITZ_RITZ_PLATE_H
#define GRAINDAMP_VALIDATION_RITZ_RITZ_PLATE_H

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace graindamp::ritz
{
  // A homogeneous isotropic plate [0, a] x [0, b] with free edges and a vertical linear
  // spring of stiffness k at each of its four corners (k = 0: a free plate; k -> infinity:
  // point supports at the corners).
  struct RectangularPlate
  {
    double length_x_m;
    double length_y_m;
    double thickness_m;
    double youngs_modulus_Pa;
    double density_kg_m3;
    double poissons_ratio;
    double corner_stiffness_N_m = 0;

    // D = E h^3 / (12 (1 - nu^2))
    double
    flexural_rigidity_N_m() const;

    // rho h
    double
    mass_per_area_kg_m2() const;

    // rho h a b
    double
    mass_kg() const;
  };

  // A point mass m on a vertical linear spring k_s standing on the plate at (x, y): one
  // more degree of freedom u, the mass's displacement, with the energies
  //   U += 1/2 k_s (u - w(x, y))^2,   T += 1/2 m u'^2.
  // This is the linearised model of a particle resting on the plate.
  struct AttachedOscillator
  {
    double x_m;
    double y_m;
    double mass_kg;
    double stiffness_N_m;
  };

  // The plate's deflection and slopes at a point, for one mode.
  struct PointValue
  {
    double displacement;
    double slope_x;
    double slope_y;
  };

  // The eigenpairs of K c = omega^2 M c, ascending in omega^2. The coefficient vectors are
  // the columns of `coefficients`, normalised to c^T M c = 1 (so a mode's w has units of
  // 1/sqrt(kg)). Row i*N + j holds c_ij; the oscillators' displacements follow in the
  // last rows, in the order the oscillators were given.
  struct RitzModes
  {
    std::vector<double> eigenvalues_1_s2;
    std::vector<double> frequencies_Hz; // sqrt(omega^2)/(2 pi); round-off below 0 gives 0
    Eigen::MatrixXd     coefficients;
    int                 terms_per_direction;
    double              length_x_m;
    double              length_y_m;

    int
    mode_count() const;

    // w, dw/dx, dw/dy of mode `mode` at (x, y) on the plate.
    PointValue
    evaluate(int mode, double x_m, double y_m) const;

    // The displacement u of oscillator `oscillator` in mode `mode`.
    double
    oscillator_displacement(int mode, int oscillator) const;
  };

  // All (N^2 + number of oscillators) eigenpairs of the plate with N Legendre polynomials
  // in each direction. N of 2 to about 30 is well conditioned (see ritz_plate.cc).
  RitzModes
  solve_free_plate_on_corner_springs(const RectangularPlate                &plate,
                                     int                                    terms_per_direction,
                                     const std::vector<AttachedOscillator> &oscillators = {});

  // The command-line options of the Ritz programs that set a plate's properties: --lx,
  // --ly, --h (m), --E (Pa), --rho (kg/m^3), --nu, --k (N/m). False for any other option.
  bool
  set_plate_option(RectangularPlate &plate, const std::string &option, double value);

  // The frequency parameter lambda = omega a^2 sqrt(rho h / D) with a the plate's length
  // in x (the side of a square plate). A round-off negative omega^2 gives a negative lambda
  // of the same size, so that rigid-body modes show as |lambda| ~ 0.
  double
  frequency_parameter(const RectangularPlate &plate, double eigenvalue_1_s2);
} // namespace graindamp::ritz

#endif
