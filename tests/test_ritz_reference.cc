// The Rayleigh-Ritz reference (validation/ritz) against published frequencies and exact
// invariants. It links nothing of the project's core: it is the independent method the
// plate backends are checked against, so it must stand on its own.
// - a free square plate (nu = 0.3): three rigid-body modes, then Leissa's (1969, NASA
//   SP-160) lambda = omega a^2 sqrt(rho h / D) to 0.02 %;
// - NAFEMS FV12, the free thin square steel plate, to 0.1 %;
// - very stiff corner springs: the corner-point-supported square plate, lambda_1 = 7.1109;
// - the mode with a node at every corner keeps its frequency on any corner springs;
// - the eigenvalues decrease monotonically with N (nested Ritz spaces) and converge;
// - a plate turned by 90 degrees has the same spectrum and the turned mode shapes;
// - mode shapes are mass-normalised and their slopes are the derivatives of w;
// - point oscillators: the two-body limit of a soft spring, the first-order shifts of a
//   light mass or a soft spring, the frequency equation of a plate with one oscillator,
//   nodal points, and two identical oscillators at one point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "validation/ritz/ritz_plate.h"

using namespace graindamp::ritz;

namespace
{
  // 0.5 m x 0.5 m x 10 mm acrylic, the paper's plate, free unless told.
  RectangularPlate
  acrylic_plate(const double nu = 0.3, const double corner_stiffness_N_m = 0)
  {
    return {0.5, 0.5, 0.01, 4.97e9, 1150, nu, corner_stiffness_N_m};
  }



  // The plate the convergence and oscillator tests use: rectangular (no degenerate modes),
  // on the paper's 500 N/m corner springs.
  RectangularPlate
  rectangular_sprung_plate()
  {
    return {0.5, 0.35, 0.01, 4.97e9, 1150, 0.388, 500};
  }



  double
  relative_difference(const double a, const double b)
  {
    return std::abs(a - b) / std::abs(b);
  }
} // namespace



TEST(RitzReference, FreeSquarePlateMatchesLeissa)
{
  const std::vector<double> leissa = {
    13.468, 19.596, 24.270, 34.801, 34.801, 61.093, 61.093, 63.686, 69.265, 77.172};
  const RectangularPlate plate = acrylic_plate();
  const RitzModes        modes = solve_free_plate_on_corner_springs(plate, 16);
  const double           first = frequency_parameter(plate, modes.eigenvalues_1_s2[3]);
  for (int k = 0; k < 3; ++k)
    {
      const double lambda = frequency_parameter(plate, modes.eigenvalues_1_s2[k]);
      std::printf("rigid mode %d: lambda = %.3e\n", k + 1, lambda);
      EXPECT_LT(std::abs(lambda), 1e-6 * first);
    }
  for (std::size_t k = 0; k < leissa.size(); ++k)
    {
      const double lambda = frequency_parameter(plate, modes.eigenvalues_1_s2[3 + k]);
      std::printf("elastic mode %zu: lambda = %.5f, Leissa %.3f, %+.4f %%\n",
                  k + 1,
                  lambda,
                  leissa[k],
                  100 * (lambda - leissa[k]) / leissa[k]);
      EXPECT_LT(relative_difference(lambda, leissa[k]), 2e-4);
    }
}



// NAFEMS FV12: a free 10 m x 10 m x 0.05 m steel plate.
TEST(RitzReference, NafemsFv12FreeThinSquarePlate)
{
  const std::vector<double> nafems_Hz = {1.622, 2.360, 2.922, 4.190, 4.190, 7.356, 7.356, 7.668};
  const RectangularPlate    plate{10, 10, 0.05, 200e9, 8000, 0.3, 0};
  const RitzModes           modes = solve_free_plate_on_corner_springs(plate, 16);
  for (std::size_t k = 0; k < nafems_Hz.size(); ++k)
    {
      const double f = modes.frequencies_Hz[3 + k];
      std::printf("FV12 mode %zu: %.4f Hz, NAFEMS %.3f Hz, %+.3f %%\n",
                  k + 7,
                  f,
                  nafems_Hz[k],
                  100 * (f - nafems_Hz[k]) / nafems_Hz[k]);
      EXPECT_LT(relative_difference(f, nafems_Hz[k]), 1e-3);
    }
}



// Corner springs far stiffer than the plate, k a^2 / D = 1e8, act as point supports at the
// corners: lambda_1 = 7.1109, the Ritz value quoted for the square plate point-supported
// at its corners (nu = 0.3). The value must not depend on k any more (1e8 against
// 1e10: the conditioning holds) nor on N; springs of 1e6 give a slightly lower value (the
// springs' compliance lowers it by about 6/(k a^2/D) relative).
TEST(RitzReference, StiffCornerSpringsApproachPointSupports)
{
  const RectangularPlate free = acrylic_plate();
  const double           scale_N_m =
    free.flexural_rigidity_N_m() / (free.length_x_m * free.length_x_m); // D / a^2
  std::vector<double> lambdas;
  for (const double dimensionless_stiffness : {1e6, 1e8, 1e10})
    for (const int n : {16, 24})
      {
        const RectangularPlate plate = acrylic_plate(0.3, dimensionless_stiffness * scale_N_m);
        const double           lambda =
          frequency_parameter(plate,
                              solve_free_plate_on_corner_springs(plate, n).eigenvalues_1_s2[0]);
        std::printf("k a^2/D = %.0e, N = %d: lambda_1 = %.6f\n",
                    dimensionless_stiffness,
                    n,
                    lambda);
        lambdas.push_back(lambda);
      }
  const double point_supported = lambdas[3]; // k a^2/D = 1e8, N = 24
  EXPECT_LT(relative_difference(point_supported, 7.1109), 1e-3);
  EXPECT_LT(relative_difference(lambdas[2], point_supported), 1e-6); // N = 16
  EXPECT_LT(relative_difference(lambdas[5], point_supported), 1e-6); // k a^2/D = 1e10
  EXPECT_LT(lambdas[1], lambdas[3]); // 1e6 is still a little softer than supports
}



// The second elastic mode of the free square plate (lambda = 19.596) is antisymmetric about
// the diagonals, so it vanishes at all four corners: corner springs do not touch it.
TEST(RitzReference, CornerNodalModeIgnoresCornerSprings)
{
  const RitzModes free      = solve_free_plate_on_corner_springs(acrylic_plate(), 14);
  const double    reference = free.eigenvalues_1_s2[4];
  EXPECT_LT(relative_difference(frequency_parameter(acrylic_plate(), reference), 19.596), 2e-4);
  for (const double k_N_m : {0.0, 1e3, 1e6})
    {
      const RitzModes sprung = solve_free_plate_on_corner_springs(acrylic_plate(0.3, k_N_m), 14);
      const auto      nearest =
        std::min_element(sprung.eigenvalues_1_s2.begin(),
                         sprung.eigenvalues_1_s2.end(),
                         [&](double a, double b) {
                           return std::abs(a - reference) < std::abs(b - reference);
                         });
      const int    mode   = static_cast<int>(nearest - sprung.eigenvalues_1_s2.begin());
      const double corner = sprung.evaluate(mode, 0, 0).displacement;
      const double middle = sprung.evaluate(mode, 0.5, 0.25).displacement; // an edge's middle
      std::printf("corner springs %.0e N/m: mode %d, relative change %.2e, w(corner)/w(edge) "
                  "%.1e\n",
                  k_N_m,
                  mode + 1,
                  relative_difference(*nearest, reference),
                  corner / middle);
      EXPECT_LT(relative_difference(*nearest, reference), 1e-8);
      EXPECT_LT(std::abs(corner), 1e-8 * std::abs(middle));
    }
}



// The Ritz spaces are nested (N -> N + 2 adds polynomials), so every eigenvalue can only
// decrease (Cauchy interlacing), down to round-off (1e-11 allowed); by N = 24 -> 26 the
// first 20 have converged to 1e-6.
TEST(RitzReference, EigenvaluesDecreaseMonotonicallyAndConverge)
{
  const RectangularPlate           plate = rectangular_sprung_plate();
  const std::vector<int>           terms = {8, 10, 12, 14, 16, 18, 20, 22, 24, 26};
  std::vector<std::vector<double>> eigenvalues;
  for (const int n : terms)
    eigenvalues.push_back(solve_free_plate_on_corner_springs(plate, n).eigenvalues_1_s2);

  std::printf("0.5 m x 0.35 m, nu = 0.388, 500 N/m corner springs: frequencies (Hz)\nmode");
  for (const int n : terms)
    std::printf("     N=%-4d", n);
  std::printf("  change(24->26)\n");
  for (int k = 0; k < 20; ++k)
    {
      std::printf("%4d", k + 1);
      for (std::size_t t = 0; t < terms.size(); ++t)
        {
          std::printf("  %9.4f", std::sqrt(eigenvalues[t][k]) / (2 * M_PI));
          if (t > 0)
            {
              EXPECT_LE(eigenvalues[t][k], eigenvalues[t - 1][k] * (1 + 1e-11))
                << "mode " << k + 1 << ", N = " << terms[t];
            }
        }
      const double change =
        (eigenvalues[terms.size() - 2][k] - eigenvalues.back()[k]) / eigenvalues.back()[k];
      std::printf("  %.2e\n", change);
      EXPECT_LT(std::abs(change), 1e-6) << "mode " << k + 1;
    }
}



// a x b and b x a are the same plate turned by 90 degrees: the same spectrum, and mode k
// of one at (x, y) is mode k of the other at (y, x), up to sign, with the slopes exchanged.
TEST(RitzReference, TurningThePlateKeepsTheSpectrum)
{
  RectangularPlate       plate                     = rectangular_sprung_plate();
  const RitzModes        modes                     = solve_free_plate_on_corner_springs(plate, 16);
  const RectangularPlate turned                    = {plate.length_y_m,
                                                      plate.length_x_m,
                                                      plate.thickness_m,
                                                      plate.youngs_modulus_Pa,
                                                      plate.density_kg_m3,
                                                      plate.poissons_ratio,
                                                      plate.corner_stiffness_N_m};
  const RitzModes        turned_modes              = solve_free_plate_on_corner_springs(turned, 16);
  double                 largest_eigenvalue_change = 0;
  double                 largest_shape_change      = 0;
  const double           x = 0.13, y = 0.29; // a point inside both plates' [0,a]x[0,b]
  for (int k = 0; k < 30; ++k)
    {
      largest_eigenvalue_change =
        std::max(largest_eigenvalue_change,
                 relative_difference(turned_modes.eigenvalues_1_s2[k], modes.eigenvalues_1_s2[k]));
      const PointValue p    = modes.evaluate(k, y, x);
      const PointValue q    = turned_modes.evaluate(k, x, y);
      const double     sign = (p.displacement * q.displacement < 0) ? -1 : 1;
      const double     size = std::abs(p.displacement) + std::abs(p.slope_x) + std::abs(p.slope_y);
      largest_shape_change  = std::max({largest_shape_change,
                                        std::abs(sign * q.displacement - p.displacement) / size,
                                        std::abs(sign * q.slope_x - p.slope_y) / size,
                                        std::abs(sign * q.slope_y - p.slope_x) / size});
    }
  std::printf("turned plate, first 30 modes: eigenvalues %.1e, shapes %.1e relative\n",
              largest_eigenvalue_change,
              largest_shape_change);
  EXPECT_LT(largest_eigenvalue_change, 1e-10);
  EXPECT_LT(largest_shape_change, 1e-8);
}



// int rho h w_j w_k dA = delta_jk, integrated from evaluate() by the test's own composite
// 5-point Gauss-Legendre rule on 20 x 20 cells (exact to degree 9 on a cell; the products,
// of degree 2 (N - 1) = 22 in each direction, are smooth on a cell and integrated to
// round-off); and the slopes are central differences of w.
TEST(RitzReference, ModeShapesAreMassNormalisedAndSlopesAreDerivatives)
{
  const RectangularPlate plate     = rectangular_sprung_plate();
  const RitzModes        modes     = solve_free_plate_on_corner_springs(plate, 12);
  const double           inner     = std::sqrt(5 - 2 * std::sqrt(10.0 / 7)) / 3;
  const double           outer     = std::sqrt(5 + 2 * std::sqrt(10.0 / 7)) / 3;
  const double           nodes[5]  = {-outer, -inner, 0, inner, outer};
  const double           w_inner   = (322 + 13 * std::sqrt(70.0)) / 900;
  const double           w_outer   = (322 - 13 * std::sqrt(70.0)) / 900;
  const double           weight[5] = {w_outer, w_inner, 128.0 / 225, w_inner, w_outer};
  const int              cells     = 20;
  const double           hx = plate.length_x_m / cells, hy = plate.length_y_m / cells;
  const std::vector<int> probes = {0, 5, 17};
  std::vector<double>    gram(probes.size() * probes.size(), 0.0);
  for (int cx = 0; cx < cells; ++cx)
    for (int cy = 0; cy < cells; ++cy)
      for (int qx = 0; qx < 5; ++qx)
        for (int qy = 0; qy < 5; ++qy)
          {
            const double x = (cx + 0.5 + 0.5 * nodes[qx]) * hx;
            const double y = (cy + 0.5 + 0.5 * nodes[qy]) * hy;
            const double w = weight[qx] * weight[qy] * hx * hy / 4 * plate.mass_per_area_kg_m2();
            std::vector<double> values;
            for (const int k : probes)
              values.push_back(modes.evaluate(k, x, y).displacement);
            for (std::size_t j = 0; j < probes.size(); ++j)
              for (std::size_t k = 0; k < probes.size(); ++k)
                gram[j * probes.size() + k] += w * values[j] * values[k];
          }
  for (std::size_t j = 0; j < probes.size(); ++j)
    for (std::size_t k = 0; k < probes.size(); ++k)
      {
        std::printf("int rho h w_%d w_%d dA = %.10f\n",
                    probes[j] + 1,
                    probes[k] + 1,
                    gram[j * probes.size() + k]);
        EXPECT_NEAR(gram[j * probes.size() + k], j == k ? 1.0 : 0.0, 1e-9);
      }

  const double x = 0.31, y = 0.12, step = 1e-5;
  for (const int k : probes)
    {
      const PointValue p  = modes.evaluate(k, x, y);
      const double     dx = (modes.evaluate(k, x + step, y).displacement -
                         modes.evaluate(k, x - step, y).displacement) /
                        (2 * step);
      const double dy = (modes.evaluate(k, x, y + step).displacement -
                         modes.evaluate(k, x, y - step).displacement) /
                        (2 * step);
      std::printf("mode %d: w_x %.8f (difference %.8f), w_y %.8f (difference %.8f)\n",
                  k + 1,
                  p.slope_x,
                  dx,
                  p.slope_y,
                  dy);
      const double size = std::abs(p.slope_x) + std::abs(p.slope_y);
      EXPECT_LT(std::abs(dx - p.slope_x), 1e-6 * size);
      EXPECT_LT(std::abs(dy - p.slope_y), 1e-6 * size);
    }
}



// A soft spring k_s with a mass m at the centre of a free plate of mass M: below the
// plate's elastic modes the plate moves as a rigid body, and the two bodies on a spring
// vibrate at omega^2 = k_s (1/m + 1/M). The three rigid modes stay (the joint translation
// and the two rotations, which do not move the centre). The error is of the order of
// omega^2 / omega_elastic^2 and falls with k_s.
TEST(RitzReference, SoftOscillatorOnFreePlateIsATwoBodySystem)
{
  const RectangularPlate plate          = acrylic_plate(0.388);
  const double           m_kg           = 0.01;
  double                 previous_error = 1;
  for (const double k_s : {10.0, 1.0})
    {
      const RitzModes modes =
        solve_free_plate_on_corner_springs(plate, 12, {{0.25, 0.25, m_kg, k_s}});
      const double two_body = k_s * (1 / m_kg + 1 / plate.mass_kg());
      const double error    = relative_difference(modes.eigenvalues_1_s2[3], two_body);
      std::printf("k_s = %g N/m: omega^2 = %.6f, two-body %.6f, relative error %.2e; rigid "
                  "%.1e %.1e %.1e 1/s^2\n",
                  k_s,
                  modes.eigenvalues_1_s2[3],
                  two_body,
                  error,
                  modes.eigenvalues_1_s2[0],
                  modes.eigenvalues_1_s2[1],
                  modes.eigenvalues_1_s2[2]);
      for (int k = 0; k < 3; ++k)
        EXPECT_LT(std::abs(modes.eigenvalues_1_s2[k]), 1e-9 * two_body);
      EXPECT_LT(error, k_s == 1.0 ? 1e-3 : 1e-2);
      EXPECT_LT(error, 0.2 * previous_error); // falls like k_s
      previous_error = error;
      // The mode's oscillator and centre move against each other, in the ratio of masses.
      const double u = modes.oscillator_displacement(3, 0);
      const double w = modes.evaluate(3, 0.25, 0.25).displacement;
      EXPECT_NEAR(-u / w, plate.mass_kg() / m_kg, 0.05 * plate.mass_kg() / m_kg);
    }
}



// Small oscillators perturb the plate's mode r (shape w_r, mass-normalised) to first order
// by exact amounts: a light mass m on a stiff spring adds mass, omega^2 changes by
// -m w_r(p)^2 omega_r^2; a soft spring k_s on a mass holds the plate to an immobile point,
// omega^2 changes by +k_s w_r(p)^2. At the centre of the rectangle, modes odd in x or y
// have w_r(p) = 0 and do not change.
TEST(RitzReference, LightOrSoftOscillatorShiftsModesToFirstOrder)
{
  const RectangularPlate plate = rectangular_sprung_plate();
  const double           x = 0.25, y = 0.175; // the centre
  const int              n    = 14;
  const RitzModes        bare = solve_free_plate_on_corner_springs(plate, n);
  struct Case
  {
    const char        *name;
    AttachedOscillator oscillator;
    int                skip; // the oscillator's own mode lies below the plate's (soft spring)
  };
  for (const Case &c :
       {Case{"light mass", {x, y, 1e-6, 1e4}, 0}, Case{"soft spring", {x, y, 0.01, 1e-3}, 1}})
    {
      const RitzModes loaded        = solve_free_plate_on_corner_springs(plate, n, {c.oscillator});
      double          largest_shift = 0, largest_error = 0;
      for (int r = 0; r < 20; ++r)
        {
          const double omega2 = bare.eigenvalues_1_s2[r];
          const double w      = bare.evaluate(r, x, y).displacement;
          const double predicted =
            c.skip ? c.oscillator.stiffness_N_m * w * w : -c.oscillator.mass_kg * w * w * omega2;
          const double shift = loaded.eigenvalues_1_s2[r + c.skip] - omega2;
          largest_shift      = std::max(largest_shift, std::abs(shift / omega2));
          largest_error      = std::max(largest_error, std::abs(shift - predicted) / omega2);
          EXPECT_LT(std::abs(shift - predicted), 0.01 * std::abs(predicted) + 1e-12 * omega2)
            << c.name << ", mode " << r + 1;
        }
      std::printf("%s: largest relative shift %.2e, largest relative error of the first-order "
                  "shift %.2e\n",
                  c.name,
                  largest_shift,
                  largest_error);
      EXPECT_LT(largest_shift, 1e-5); // the bare plate's frequencies are recovered
    }
}



// The exact frequency equation of a plate carrying one oscillator (m, k_s) at p: with the
// bare plate's modes (omega_r, w_r), mass-normalised, the plate's receptance at p is
// H(omega^2) = sum_r w_r(p)^2 / (omega_r^2 - omega^2) over all N^2 Ritz modes, and
//   1 / (m omega^2) - 1 / k_s = H(omega^2)
// holds at every eigenvalue of the coupled system. A heavy oscillator at a generic point,
// tuned into the plate's band, so that the coupling is strong.
TEST(RitzReference, OscillatorSatisfiesTheFrequencyEquation)
{
  const RectangularPlate   plate = rectangular_sprung_plate();
  const int                n     = 12;
  const AttachedOscillator oscillator{0.11, 0.23, 0.2, 0.2 * std::pow(2 * M_PI * 150, 2)};
  const RitzModes          bare    = solve_free_plate_on_corner_springs(plate, n);
  const RitzModes          coupled = solve_free_plate_on_corner_springs(plate, n, {oscillator});
  std::vector<double>      w2;
  for (int r = 0; r < bare.mode_count(); ++r)
    w2.push_back(std::pow(bare.evaluate(r, oscillator.x_m, oscillator.y_m).displacement, 2));
  double largest = 0;
  for (int k = 0; k < 16; ++k)
    {
      const double omega2 = coupled.eigenvalues_1_s2[k];
      double       h = 0, size = 0;
      for (int r = 0; r < bare.mode_count(); ++r)
        {
          h += w2[r] / (bare.eigenvalues_1_s2[r] - omega2);
          size += std::abs(w2[r] / (bare.eigenvalues_1_s2[r] - omega2));
        }
      const double lhs = 1 / (oscillator.mass_kg * omega2) - 1 / oscillator.stiffness_N_m;
      const double residual =
        std::abs(lhs - h) / (size + std::abs(1 / (oscillator.mass_kg * omega2)));
      std::printf("coupled mode %2d: %9.4f Hz (bare %9.4f Hz), residual %.1e\n",
                  k + 1,
                  coupled.frequencies_Hz[k],
                  bare.frequencies_Hz[k],
                  residual);
      largest = std::max(largest, residual);
    }
  EXPECT_LT(largest, 1e-9);
}



// An oscillator at the centre of a free square plate, where the modes odd in x or in y
// (lambda = 13.468, 34.801 twice) and the one odd about the diagonals (19.596) vanish: they
// stay exactly; the even modes (24.270) move.
TEST(RitzReference, OscillatorAtANodeLeavesTheModeAlone)
{
  const RectangularPlate plate = acrylic_plate();
  const RitzModes        bare  = solve_free_plate_on_corner_springs(plate, 14);
  const RitzModes loaded = solve_free_plate_on_corner_springs(plate, 14, {{0.25, 0.25, 0.05, 2e5}});
  for (int r = 3; r < 8; ++r)
    {
      const double omega2  = bare.eigenvalues_1_s2[r];
      const bool   nodal   = std::abs(bare.evaluate(r, 0.25, 0.25).displacement) < 1e-8;
      double       nearest = loaded.eigenvalues_1_s2[0];
      for (const double e : loaded.eigenvalues_1_s2)
        if (std::abs(e - omega2) < std::abs(nearest - omega2))
          nearest = e;
      std::printf("lambda %.3f (%s at the centre): nearest loaded eigenvalue %.2e relative\n",
                  frequency_parameter(plate, omega2),
                  nodal ? "node" : "moves",
                  relative_difference(nearest, omega2));
      if (nodal)
        {
          EXPECT_LT(relative_difference(nearest, omega2), 1e-10);
        }
      else
        {
          EXPECT_GT(relative_difference(nearest, omega2), 1e-3);
        }
    }
}



// Two identical oscillators (m, k_s) at one point move either together, like one
// oscillator (2m, 2k_s), or against each other at omega^2 = k_s/m without loading the
// plate: the two spectra are the same but for that one eigenvalue. The order of the list
// does not matter.
TEST(RitzReference, TwoOscillatorsAtOnePoint)
{
  const RectangularPlate   plate = rectangular_sprung_plate();
  const AttachedOscillator single{0.31, 0.08, 0.02, 3e4};
  const AttachedOscillator other{0.12, 0.27, 0.05, 1e5};
  const AttachedOscillator doubled{single.x_m,
                                   single.y_m,
                                   2 * single.mass_kg,
                                   2 * single.stiffness_N_m};
  const RitzModes          pair = solve_free_plate_on_corner_springs(plate, 12, {single, single});
  std::vector<double>      expected =
    solve_free_plate_on_corner_springs(plate, 12, {doubled}).eigenvalues_1_s2;
  expected.push_back(single.stiffness_N_m / single.mass_kg);
  std::sort(expected.begin(), expected.end());
  double largest = 0;
  for (int k = 0; k < 30; ++k)
    largest = std::max(largest, relative_difference(pair.eigenvalues_1_s2[k], expected[k]));
  const RitzModes one_way   = solve_free_plate_on_corner_springs(plate, 12, {single, other});
  const RitzModes other_way = solve_free_plate_on_corner_springs(plate, 12, {other, single});
  double          order     = 0;
  for (int k = 0; k < 30; ++k)
    order =
      std::max(order,
               relative_difference(one_way.eigenvalues_1_s2[k], other_way.eigenvalues_1_s2[k]));
  std::printf("two at one point against one doubled + k_s/m: %.1e; list order: %.1e\n",
              largest,
              order);
  EXPECT_LT(largest, 1e-10);
  EXPECT_LT(order, 1e-10);
}



// A rocking sphere (validation/ritz/ritz_plate.h) without weight: its horizontal motion and
// its rocking couple to the plate only through the weight, so they are a system of their
// own, a sliding-rocking mode on the tangential spring at
//   omega^2 = k_t (1/m + L^2 / I)
// (twice, along x and y) and a rolling one at 0 (u = L phi: the spring unstretched), and the
// plate's spectrum with the vertical oscillator is unchanged. With its weight the modes with
// no slope at the sphere (a square plate's modes even in x and y, at its centre) stay.
TEST(RitzReference, RockingSphereSlidesOnItsTangentialSpring)
{
  const RectangularPlate   plate = rectangular_sprung_plate();
  const AttachedOscillator vertical{0.31, 0.08, 0.38, 2.1e6};
  AttachedOscillator       sphere = vertical;
  sphere.rotary_inertia_kg_m2     = 0.4 * 0.38 * 0.02 * 0.02;
  sphere.tangential_stiffness_N_m = 1.6e6;
  sphere.lever_m                  = 0.02;
  const RitzModes     alone       = solve_free_plate_on_corner_springs(plate, 12, {vertical});
  const RitzModes     rocks       = solve_free_plate_on_corner_springs(plate, 12, {sphere});
  std::vector<double> expected    = alone.eigenvalues_1_s2;
  const double        sliding =
    sphere.tangential_stiffness_N_m *
    (1 / sphere.mass_kg + std::pow(sphere.lever_m, 2) / sphere.rotary_inertia_kg_m2);
  for (const double extra : {0.0, 0.0, sliding, sliding})
    expected.push_back(extra);
  std::sort(expected.begin(), expected.end());
  double largest = 0;
  for (int k = 0; k < 40; ++k)
    largest = std::max(largest,
                       std::abs(rocks.eigenvalues_1_s2[k] - expected[k]) /
                         std::max(expected[k], alone.eigenvalues_1_s2[3]));
  std::printf("rocking sphere without weight: sliding-rocking mode at %.3f Hz, the spectrum "
              "against the vertical oscillator's and the sphere's own: %.1e\n",
              std::sqrt(sliding) / (2 * M_PI),
              largest);
  EXPECT_LT(largest, 1e-9);

  // With its weight, at the centre of a square plate.
  RectangularPlate square    = plate;
  square.length_y_m          = square.length_x_m;
  AttachedOscillator centred = sphere, centred_vertical = vertical;
  centred.x_m = centred.y_m = centred_vertical.x_m = centred_vertical.y_m = 0.25;
  centred.weight_N                                                        = 0.38 * 9.81;
  const RitzModes with_weight = solve_free_plate_on_corner_springs(square, 12, {centred});
  const RitzModes upright     = solve_free_plate_on_corner_springs(square, 12, {centred_vertical});
  int             kept = 0, moved = 0;
  for (int k = 0; k < upright.mode_count() && upright.frequencies_Hz[k] < 1000; ++k)
    {
      const PointValue at = upright.evaluate(k, 0.25, 0.25);
      if (std::hypot(at.slope_x, at.slope_y) > 1e-9)
        continue; // a mode that tilts the plate under the sphere
      // The same mode among the rocking sphere's (it has two more modes at 0 Hz, two more at
      // the sliding frequency): the nearest frequency.
      double nearest = 1;
      for (int j = 0; j < with_weight.mode_count(); ++j)
        nearest = std::min(nearest,
                           relative_difference(with_weight.eigenvalues_1_s2[j],
                                               upright.eigenvalues_1_s2[k]));
      EXPECT_LT(nearest, 1e-9) << "mode " << k << " at " << upright.frequencies_Hz[k] << " Hz";
      ++kept;
      moved += nearest > 1e-9;
    }
  EXPECT_GE(kept, 5);
  std::printf("with its weight at the square's centre: %d modes without slope there kept, %d "
              "moved\n",
              kept,
              moved);
}
