// The registration of the `modal` backend (src/plate/plate_registry.h): its traits, its
// plate, its tools, and its forecast as a candidate of Backend/Type = auto. The forecast
// takes the source plate its source's forecast built (or builds it: cheap), but not the
// modes: it predicts
//   - the modes the eigen-solve computes, Weyl's law with the cache's margin (modes_below,
//     1.3 W + 13 for Weyl's W), and those kept below the cut-off, 1.3 W (a free plate has
//     more low modes than Weyl counts); the static-correction points as build_basis lays
//     them, of which at most 1.5 times the kept modes stay independent of the modes; the
//     basis as the kept modes, those vectors and the heave;
//   - the eigen-solve's time, 0 if the cache holds the modes, else t = a n N^1.5, n the
//     source's dofs, N the computed count, a fitted by validation/bench_modes.py;
//   - the static correction's time, a Cholesky factor of K and a solve per point P:
//     t = a (n / n0)^1.5 + b P n / n0 (nested dissection on a 2-D mesh), a and b fitted at
//     the paper's plate's n0 dofs;
//   - the smallest point mass of the basis at the contacts: the static correction gives the
//     source's full compliance at its points, so the source's own smallest point mass (at a
//     corner), or four times it when the particles' region keeps off the corners (a point
//     load inside a plate moves about four times the mass one at a free corner does). The
//     basis's own grows as fewer static vectors stay independent, so this is light: the
//     coupling's step is predicted short rather than long, and the cost high;
//   - the fastest lightly damped basis vector, a fixed multiple of the cut-off: larger with
//     static vectors (they reach far above it) than with the modes alone.
// summary.json reports what a run measured of each (modal_mode_solve_s,
// modal_augmentation_s, modal_static_vectors, modal_smallest_point_mass_kg);
// validation/bench_wall_prediction.py checks the predicted wall times against measured runs.
#include "modal/modal_plate.h"

#include "src/base/text.h"
#include "src/plate/accuracy_models.h"
#include "src/plate/plate_registry.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace graindamp
{
  namespace
  {
    double
    eigen_solve_s(const double dofs, const double modes)
    {
      return 2.3e-7 * dofs * std::pow(modes, 1.5);
    }

    double
    static_correction_s(const double dofs, const double points)
    {
      const double scale = dofs / 1369;
      return 0.012 * std::pow(scale, 1.5) + 6.3e-4 * points * scale;
    }

    bool
    region_reaches_a_corner(const ModellingNeeds &needs, const PlateDescription &plate)
    {
      const SurfaceBox &r    = needs.particle_region;
      const double      tol  = 1e-9 * std::max(plate.length_x_m, plate.length_y_m);
      const bool        in_x = r.x0_m <= tol || r.x1_m >= plate.length_x_m - tol;
      const bool        in_y = r.y0_m <= tol || r.y1_m >= plate.length_y_m - tol;
      return in_x && in_y;
    }

    PlateForecast
    forecast_modal(const ParameterSection &own,
                   const PlateDescription &plate,
                   const ModellingNeeds   &needs)
    {
      const ModalOptions o = ModalPlate::options_for(own, plate, needs);
      ModalPlate::refuse_a_band_beyond_the_mode_limit(own, plate, needs);
      // The source's forecast, and the source plate it built (or, if it built none, one
      // built here): the mode count, the cache and the point mass are read off it.
      const auto &source_entry =
        PlateRegistry::instance().find(own.get("Source"), own.path("Source"));
      const PlateForecast of_source =
        source_entry.forecast(own.sibling(source_entry.traits.subsection),
                              plate,
                              ModalPlate::source_needs(own, needs));
      const std::shared_ptr<const PlateModel> source =
        of_source.built ? of_source.built : ModalPlate::make_source(own, plate, needs);
      const DiscreteOperators operators =
        dynamic_cast<const DiscretePlate &>(*source).discrete_operators();
      PlateForecast f;

      // With a mode count instead of a cut-off, the cut-off that count reaches by Weyl's
      // law, N(f) = A f / (2 kappa), kappa = sqrt(D / rho h).
      ModalOptions as_cutoff = o;
      const double band      = needs.frequency_band_Hz;
      if (o.modes > 0)
        as_cutoff.cutoff_factor =
          o.modes * 2 * std::sqrt(plate.flexural_rigidity_N_m() / plate.mass_per_area_kg_m2()) /
          (plate.length_x_m * plate.length_y_m * band);
      const double cutoff = as_cutoff.cutoff_factor * band;
      ModeRequest  request;
      request.count         = o.modes;
      request.cutoff_Hz     = cutoff;
      const double computed = o.modes > 0 ? o.modes : modes_below(plate, cutoff);
      const double dofs     = static_cast<double>(operators.mass.rows());
      const bool   cached   = mode_cache_holds(operators, plate, request, o.cache_folder);
      // The points build_basis lays, at the pitch of the highest kept mode (here the
      // cut-off's).
      const double points =
        o.static_correction ?
          static_cast<double>(
            ModalPlate::static_correction_points(needs,
                                                 accuracy::bending_wavelength_m(plate, cutoff) /
                                                   o.static_points_per_wavelength)
              .size()) :
          0.0;
      const double kept  = o.modes > 0 ? o.modes : std::max(1.0, computed - 13);
      const double basis = kept + std::min(points, 1.5 * kept) + 1;
      f.setup_s          = of_source.setup_s + (cached ? 0.0 : eigen_solve_s(dofs, computed)) +
                  static_correction_s(dofs, points);
      f.setup_note = std::string(cached ? "the modes from the cache" :
                                          "the eigen-solve of about " +
                                            format_display(std::round(computed)) + " modes") +
                     " on " + format_display(dofs) + " dofs, and " + format_display(points) +
                     " static-correction points";
      f.resolution = "about " + format_display(std::round(kept)) + " modes below " +
                     format_display(cutoff) + " Hz and " + format_display(std::round(basis)) +
                     " basis vectors, of " + source->resolution();

      // The source's modes are its modes: their error is the source's mesh's (its time
      // step plays no part; accuracy_models.h).
      f.space_error      = of_source.space_error;
      f.thin_plate_model = of_source.thin_plate_model;
      f.predicted_error  = f.space_error + ModalPlate::truncation_error(as_cutoff);
      f.error_model = "the source's modes, " + of_source.error_model + ", and the truncation's " +
                      (o.static_correction ? "0.0074 / c^2" : "0.018 (no static correction)");

      const double point_mass =
        source->time_step_needs(band).point_mass_kg *
        (needs.has_particle_region && !region_reaches_a_corner(needs, plate) ? 4.0 : 1.0);
      const double top     = 2 * M_PI * cutoff * (points > 0 ? 43.0 : 1.9);
      double       fastest = 0;
      if (ModalPlate::lightly_damped(plate, top))
        fastest = top;
      else if (plate.stiffness_damping_s > 0)
        fastest = std::min(top, 2 * 0.02 / plate.stiffness_damping_s); // zeta ~ xi omega / 2
      f.step_needs       = ModalPlate::step_needs(o, band, point_mass, fastest);
      const bool nodal   = uses_nodal_fields(o, static_cast<long>(dofs));
      f.step_base_s      = ModalPlate::step_cost_s(basis, 0, nodal);
      f.step_per_point_s = ModalPlate::step_cost_s(basis, 1, nodal) - f.step_base_s;
      return f;
    }

    PlateEntry
    modal_entry()
    {
      PlateEntry entry                  = plate_entry<ModalPlate>();
      entry.forecast                    = forecast_modal;
      entry.tools.step_cost_estimate_s  = tool_of<ModalPlate>(&ModalPlate::step_cost_estimate_s);
      entry.tools.memory_estimate_B     = tool_of<ModalPlate>(&ModalPlate::memory_estimate_B);
      entry.tools.unit_round_off        = tool_of<ModalPlate>(&ModalPlate::unit_round_off);
      entry.tools.make_state_non_finite = tool_of<ModalPlate>(&ModalPlate::make_state_non_finite);
      return entry;
    }
  } // namespace

  PlateTraits
  ModalPlate::traits()
  {
    PlateTraits traits;
    traits.name        = "modal";
    traits.subsection  = "Modal";
    traits.description = "the plate reduced to its eigenmodes (SLEPc), stepped exactly";
    traits.energy_balance_tolerance = 1e-3;
    return traits;
  }

  GRAINDAMP_REGISTER_PLATE(modal_entry)
} // namespace graindamp
