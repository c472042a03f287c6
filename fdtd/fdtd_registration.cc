// The registration of the `fdtd` backend (src/plate/plate_registry.h): its traits, its plate,
// its tools, and its forecast as a candidate of Backend/Type = auto, from closed forms,
// without building the grid (whose largest-eigenvalue search grows faster than the grid):
//   - the grid of feasible_spacing (Simulation/Accuracy's spacing, refused beyond memory);
//   - its largest eigenvalue, that of the interior's 13-point biharmonic at the grid's
//     checkerboard mode (the square of the 5-point Laplacian's largest),
//         lambda = (D / rho h) (4 / hx^2 + 4 / hy^2)^2,
//     and the stable step with the stiffness damping from it; the free edges' rows do not
//     raise it (tests/test_backend_choice.cc, ForecastsAgreeWithThePlatesBuilt, compares
//     this stable step with the built grid's);
//   - its set-up, the grid and that eigenvalue search: t = a n (n / n0)^0.4 for n nodes,
//     a and n0 fitted to the set-up times runs report (summary.json's setup_wall_time_s;
//     validation/bench_wall_prediction.py checks the predictions);
//   - its step cost, FdtdPlate::step_cost_estimate_s.
#include "fdtd/fdtd_accuracy.h"
#include "fdtd/fdtd_plate.h"

#include "src/base/text.h"
#include "src/plate/plate_registry.h"

#include <algorithm>
#include <cmath>

namespace graindamp
{
  namespace
  {
    PlateForecast
    forecast_fdtd(const ParameterSection &own,
                  const PlateDescription &plate,
                  const ModellingNeeds   &needs)
    {
      const double spacing = FdtdPlate::feasible_spacing(own, plate, needs);
      const int    nx      = FdtdPlate::grid_intervals(plate.length_x_m, spacing);
      const int    ny      = FdtdPlate::grid_intervals(plate.length_y_m, spacing);
      const double hx = plate.length_x_m / nx, hy = plate.length_y_m / ny;
      const double nodes  = (nx + 1.0) * (ny + 1.0);
      const double kappa2 = plate.flexural_rigidity_N_m() / plate.mass_per_area_kg_m2();
      const double lambda = kappa2 * std::pow(4 / (hx * hx) + 4 / (hy * hy), 2);

      PlateForecast f;
      f.setup_s    = 7e-6 * nodes * std::pow(nodes / 14000, 0.4);
      f.setup_note = "the grid and its largest eigenvalue";
      f.resolution = "grid " + format_display(nx + 1) + " x " + format_display(ny + 1) +
                     " nodes, spacing " + format_display(hx) + " m";
      f.predicted_error = accuracy::fdtd_error(plate, needs.frequency_band_Hz, std::max(hx, hy));
      f.space_error     = f.predicted_error; // the explicit step's is in the fit
      f.error_model     = "4.12 (h / lambda_b)^2";
      f.step_needs.stable_s          = FdtdPlate::stable_step_s(lambda, plate.stiffness_damping_s);
      f.step_needs.undamped_stable_s = 2 / std::sqrt(lambda);
      f.step_base_s                  = FdtdPlate::step_cost_s(static_cast<std::size_t>(nodes));
      return f;
    }

    PlateEntry
    fdtd_entry()
    {
      PlateEntry entry                  = plate_entry<FdtdPlate>();
      entry.forecast                    = forecast_fdtd;
      entry.tools.step_cost_estimate_s  = tool_of<FdtdPlate>(&FdtdPlate::step_cost_estimate_s);
      entry.tools.picture_grid          = tool_of<FdtdPlate>(&FdtdPlate::picture_grid);
      entry.tools.make_state_non_finite = tool_of<FdtdPlate>(&FdtdPlate::make_state_non_finite);
      return entry;
    }
  } // namespace

  PlateTraits
  FdtdPlate::traits()
  {
    PlateTraits traits;
    traits.name        = "fdtd";
    traits.subsection  = "FDTD";
    traits.description = "the paper's finite-difference Kirchhoff plate (Grid spacing)";
    // The balance the paper's scene closes to while the particles still move after a short
    // settling.
    traits.energy_balance_tolerance = 1e-3;
    return traits;
  }

  GRAINDAMP_REGISTER_PLATE(fdtd_entry)
} // namespace graindamp
