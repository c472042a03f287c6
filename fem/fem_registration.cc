// The registration of the `fem` backend (src/plate/plate_registry.h): its traits, its plate,
// its tools, and its forecast as a candidate of Backend/Type = auto: the forecast builds the
// plate (the mesh, the matrices, the checks of the penalty and the point mass) to read its
// step needs and cost off it, and predicts from models (not from its own clock, so that
// every process of an ensemble chooses alike) its set-up, t = a + b n for n dofs (a and b
// fitted to the set-up times runs report, summary.json's setup_wall_time_s), and the
// Cholesky factor each phase of a run makes of Newmark's effective matrix;
// validation/bench_wall_prediction.py checks the predictions against measured runs.
#include "fem/fem_accuracy.h"
#include "fem/fem_plate.h"

#include "src/plate/plate_registry.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace graindamp
{
  namespace
  {
    // t0 (n / n0)^1.5: a nested-dissection factor of a 2-D mesh costs n^1.5; t0 at the
    // paper's plate's n0 dofs, as summary.json's fem_factorisation_time_s reports it for the
    // scene validation/bench_fem.py runs.
    double
    factorisation_s(const double dofs)
    {
      return 9.5e-3 * std::pow(dofs / 1369, 1.5);
    }

    PlateForecast
    forecast_fem(const ParameterSection &own,
                 const PlateDescription &plate,
                 const ModellingNeeds   &needs)
    {
      const auto      built = std::make_shared<const FemPlate>(own, plate, needs);
      const FemPlate &fem   = *built;
      PlateForecast   f;
      f.built            = built;
      const auto &c0ip   = fem.discretisation();
      f.setup_s          = 0.18 + 40e-6 * c0ip.n_dofs();
      f.phase_setup_s    = factorisation_s(c0ip.n_dofs());
      f.setup_note       = "the mesh and the matrices, and a Cholesky factor per phase";
      f.resolution       = fem.resolution();
      f.thin_plate_model = f.built->traits().thin_plate_model;
      f.step_needs       = fem.time_step_needs(needs.frequency_band_Hz);
      // The step a run takes is at most the preferred one (the coupler may take less).
      const double step  = f.step_needs.preferred_s;
      const double omega = 2 * M_PI * needs.frequency_band_Hz;
      f.space_error      = accuracy::fem_error(plate,
                                          needs.frequency_band_Hz,
                                          c0ip.resolution().degree,
                                          std::max(c0ip.cell_size_x(), c0ip.cell_size_y()));
      f.predicted_error  = f.space_error + omega * step * omega * step / 12;
      f.error_model      = "C_p (h_c / lambda_b)^(2 (p - 1)) + (omega_b dt)^2 / 12";
      f.step_base_s      = fem.step_cost_estimate_s(0);
      f.step_per_point_s = fem.step_cost_estimate_s(1) - f.step_base_s;
      return f;
    }

    PlateEntry
    fem_entry()
    {
      PlateEntry entry                  = plate_entry<FemPlate>();
      entry.forecast                    = forecast_fem;
      entry.model_alternatives          = {{"Backend/FEM/Theory", "mindlin"}};
      entry.tools.step_cost_estimate_s  = tool_of<FemPlate>(&FemPlate::step_cost_estimate_s);
      entry.tools.write_surface_picture = tool_of<FemPlate>(&FemPlate::write_surface_picture);
      entry.tools.make_state_non_finite = tool_of<FemPlate>(&FemPlate::make_state_non_finite);
      return entry;
    }
  } // namespace

  PlateTraits
  FemPlate::traits()
  {
    PlateTraits traits;
    traits.name        = "fem";
    traits.subsection  = "FEM";
    traits.description = "the deal.II Kirchhoff-Love plate (C0 interior penalty, Newmark)";
    traits.energy_balance_tolerance = 1e-3;
    return traits;
  }

  GRAINDAMP_REGISTER_PLATE(fem_entry)
} // namespace graindamp
