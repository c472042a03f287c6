// The mesh `fem` builds for a scene (Backend/FEM's Degree and Cell size, Simulation/Accuracy
// and the loads' reach, fem/fem_accuracy.h): the cells along each side, at least 4, and the
// fixed loads (the hammer) on nodes where a count up to 1.5 times the minimum puts them there
// (a point load between nodes drives a smoothed near field).
#pragma once

#include "fem/plate_discretisation.h"

#include "src/base/parameters.h"
#include "src/plate/plate_model.h"

namespace graindamp
{
  // The resolution that `Cell size` = 0 picks for a band: cells per bending wavelength at
  // its top frequency (at Q3, the default, every mode of the band within 0.1 % by the
  // accuracy model); for `mindlin` also cells no larger than mindlin_cell_size_m.
  C0ipResolution
  automatic_fem_resolution(const PlateDescription &plate,
                           double                  frequency_band_Hz,
                           int                     degree,
                           PlateTheory             theory = PlateTheory::kirchhoff);
  // The Reissner-Mindlin plate's free edges carry a boundary layer of width ~h: Q3 cells of
  // 3 h resolve its effect on the modes to within 0.1 % (the paper's plate's first mode:
  // 0.12 % at 3.6 h, 0.075 % at 2.9 h, 0.025 % at 2 h). A plate so thin that this asks for
  // more than 64 cells a side takes 64: the layer's whole effect, about 0.1 h P / A (P / A
  // the perimeter over the area; 0.4 h / L on a square), shrinks with h faster than the
  // coarser cell's share of it grows.
  double
  mindlin_cell_size_m(const PlateDescription &plate);
  // The resolution of Backend/FEM for the scene's plate and needs; a mesh beyond 2e6 dofs is
  // refused (InputError naming Cell size).
  C0ipResolution
  fem_resolution_for(const ParameterSection &own,
                     const PlateDescription &plate,
                     const ModellingNeeds   &needs);
  // Whether the scene's fixed loads lie on nodes of the mesh of `r`.
  bool
  fixed_loads_on_nodes(const PlateDescription &plate,
                       const ModellingNeeds   &needs,
                       const C0ipResolution   &r);
} // namespace graindamp
