// `fdtd` as a candidate of Backend/Type = auto (src/plate/plate_forecast.h), from closed
// forms, without building the grid (the largest eigenvalue's power iteration alone takes
// 8.9 s on 337 000 nodes):
//   - the grid of feasible_spacing (Simulation/Accuracy's spacing, refused beyond memory);
//   - its largest eigenvalue, that of the interior's 13-point biharmonic,
//         lambda = (D / rho h) (4 / hx^2 + 4 / hy^2)^2
//     (the free edges' rows do not exceed it: the paper's grid at 5 mm has 4.3394e12 1/s^2,
//     this 4.3415e12), and the stable step with the stiffness damping from it;
//   - its set-up, the grid and that power iteration: 7 us n (n / 14 000)^0.4 for n nodes
//     (measured 0.1 s at 13 900 nodes, 8.9 s at 337 000);
//   - its step cost, FdtdPlate::step_cost_estimate_s.
#include "fdtd/fdtd_plate.h"

#include "src/base/text.h"
#include "src/plate/accuracy_models.h"
#include "src/plate/plate_forecast.h"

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
      f.step_base_s                  = FdtdPlate::step_cost_per_node_s * nodes;
      return f;
    }
  } // namespace

  GRAINDAMP_REGISTER_PLATE_FORECAST(forecast_fdtd, "fdtd", "FDTD")
} // namespace graindamp
