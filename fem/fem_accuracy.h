// fem's accuracy model (src/plate/accuracy_models.h): the eigenvalues' order for FE_Q(p),
//   eps = C_p (h_c / lambda_b)^(2 (p - 1)),
// h_c the cell size, C_p fitted by validation/fit_accuracy_models.py for p = 2, 3, 4 (the
// order is reached on the finer meshes only, so coarse ones do better than this); and
// Newmark's average acceleration, which lengthens a period by (omega dt)^2 / 12, a frequency
// error of that size at omega. The mesh gets space_share of the target, the step the rest.
//
// Under the loads: nodes (h_c / p) at most lambda_r / fem_nodes_per_reach_wavelength apart
// with the fixed loads (the hammer) on nodes, and at most lambda_r / fem_nodes_between_loads
// where they cannot be put on nodes: a point load between nodes enters through the shape
// functions, which smooth the near field it drives.
#pragma once

#include "src/plate/accuracy_models.h"

namespace graindamp::accuracy
{
  constexpr double fem_constants[]                = {0, 0, 1.18, 0.68, 0.235}; // by degree
  constexpr double fem_nodes_per_reach_wavelength = 6;
  constexpr double fem_nodes_between_loads        = 13;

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
  // The node spacing the loads' reach asks for, with the loads on nodes and between them
  // (infinite without a reach).
  double
  fem_node_spacing_under_loads_m(const PlateDescription &plate, double load_reach_Hz);
  double
  fem_node_spacing_between_loads_m(const PlateDescription &plate, double load_reach_Hz);
} // namespace graindamp::accuracy
