// The `fdtd` backend's grid and step before a grid is built: the spacing the parameters and
// the modelling needs ask for (refused if the grid would not fit in memory), the intervals
// along a side, and the explicit scheme's stable step (fdtd/fdtd_scheme.h).
#pragma once

#include "src/base/parameters.h"
#include "src/plate/plate_model.h"

namespace graindamp::fdtd_grid
{
  // Backend/FDTD/Grid spacing, refused (input error) if the grid would not fit in memory.
  double
  feasible_spacing(const ParameterSection &own,
                   const PlateDescription &plate,
                   const ModellingNeeds   &needs);
  // The spacing before the loads' reach is counted: Simulation/Accuracy's (the model's),
  // unless the spacing was given, else Grid spacing.
  double
  spacing_without_loads(const ParameterSection &own,
                        const PlateDescription &plate,
                        const ModellingNeeds   &needs);
  // The intervals along a side of `length_m` at `spacing_m` (at least 4).
  int
  intervals(double length_m, double spacing_m);
  // The stable step k^2 lambda + 2 xi k lambda <= 4 for the largest eigenvalue lambda of
  // M^-1 K_b (1/s^2) and the stiffness damping xi (s).
  double
  stable_step_s(double lambda, double stiffness_damping_s);
} // namespace graindamp::fdtd_grid
