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
  // more degree of freedom z, the mass's displacement, with the energies
  //   U += 1/2 k_s (z - w(x, y))^2,   T += 1/2 m z'^2.
  // This is the linearised model of a particle resting on the plate.
  //
  // With a tangential stiffness k_t > 0 the particle is a rigid sphere that also translates
  // (u, v) and rocks (phi_x, phi_y), four more degrees of freedom, as the DEM's contact moves
  // it (src/dem/floor_contacts.cc: the surface moves only vertically, the normal force
  // tilts with it and passes through the sphere's centre, the tangential spring acts at the
  // contact point, which stands L = r - delta_0 below the centre and off it by L times the
  // slope), linearised about its rest under its weight W on the level plate:
  //   T += 1/2 m (u'^2 + v'^2) + 1/2 I (phi_x'^2 + phi_y'^2),
  //   U += 1/2 k_t [(u - L phi_y)^2 + (v + L phi_x)^2]     the tangential spring,
  //        + W (u w_x + v w_y) + 1/2 W L (w_x^2 + w_y^2)   the weight on the tilting plate,
  // w_x, w_y the plate's slopes at (x, y): the tilted normal force pushes the sphere by
  // -W w_x, and the plate carries the weight where the contact stands, at x + u + L w_x.
  struct AttachedOscillator
  {
    double x_m;
    double y_m;
    double mass_kg;
    double stiffness_N_m;
    double rotary_inertia_kg_m2     = 0; // I
    double tangential_stiffness_N_m = 0; // k_t; 0: the vertical oscillator alone
    double weight_N                 = 0; // W
    double lever_m                  = 0; // L

    bool
    rocks() const
    {
      return tangential_stiffness_N_m > 0;
    }
    // Its degrees of freedom: z, then u, v, phi_x, phi_y if it rocks.
    int
    dofs() const
    {
      return rocks() ? 5 : 1;
    }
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
  // 1/sqrt(kg)). Row i*N + j holds c_ij; the oscillators' degrees of freedom follow in the
  // last rows, in the order the oscillators were given (AttachedOscillator::dofs).
  // `attachment_stiffness` and `attachment_mass` are the parts of K and M that the
  // oscillators add (their springs, also where they act on the plate's block, and the
  // weight's terms): a mode's energy shares, for its damping.
  struct RitzModes
  {
    std::vector<double> eigenvalues_1_s2;
    std::vector<double> frequencies_Hz; // sqrt(omega^2)/(2 pi); round-off below 0 gives 0
    Eigen::MatrixXd     coefficients;
    Eigen::MatrixXd     attachment_stiffness, attachment_mass;
    std::vector<int>    oscillator_rows; // each oscillator's first row (its z)
    int                 terms_per_direction;
    double              length_x_m;
    double              length_y_m;

    int
    mode_count() const;

    // w, dw/dx, dw/dy of mode `mode` at (x, y) on the plate.
    PointValue
    evaluate(int mode, double x_m, double y_m) const;

    // The vertical displacement z of oscillator `oscillator` in mode `mode`.
    double
    oscillator_displacement(int mode, int oscillator) const;
    // c^T A c for mode `mode` of an assembled matrix A (attachment_stiffness, ...).
    double
    quadratic_form(const Eigen::MatrixXd &a, int mode) const;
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
