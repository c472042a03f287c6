// What a plate backend would cost and how accurate it would be for a scene, before it is
// built for the run: the candidates of `Backend/Type = auto` (src/coupling/backend_choice.h).
//
// A backend that can be a candidate gives a forecast with its registration
// (src/plate/plate_registry.h), a function
//   PlateForecast forecast_fdtd(const ParameterSection &own, const PlateDescription &,
//                               const ModellingNeeds &);
// (`own` its subsection of Backend). It predicts, from the scene's plate and needs (the band, the
// target, the particles' region) and from its own parameters as the scene sets them:
//   - the discretisation it would build and the error of its mode frequencies up to the band
//     (Simulation/Accuracy's measure, from src/plate/accuracy_models.h);
//   - its set-up time: assembly, eigen-solve, one factorisation per phase;
//   - its step needs (as PlateModel::time_step_needs) and its cost per plate step.
// A forecast may build the cheap part of its plate to read these off; it must not do the
// expensive part (`modal`'s eigen-solve). A scene the backend refuses throws the
// InputError the backend would throw.
#pragma once

#include "src/plate/plate_model.h"

#include <functional>
#include <memory>
#include <string>

namespace graindamp
{
  struct PlateForecast
  {
    std::string   resolution;          // the discretisation, as PlateModel::resolution() says it
    double        predicted_error = 0; // of the mode frequencies up to the band
    double        space_error     = 0; // its part from the discretisation in space
    std::string   error_model;         // how predicted_error was predicted
    double        setup_s       = 0;   // building the plate (assembly, eigen-solve), once
    double        phase_setup_s = 0;   // at the start of each phase (a factorisation)
    std::string   setup_note;          // what the set-up is ("mode set cached", ...)
    TimeStepNeeds step_needs;          // as time_step_needs(band) would give them
    // The cost of one plate step with P points read and loaded: base + P per_point (s).
    double step_base_s      = 0;
    double step_per_point_s = 0;
    // The plate the forecast built to read its figures off, if it built one: a forecast that
    // needs it as well (modal's, of its source) takes it rather than building it again.
    std::shared_ptr<const PlateModel> built;
    // The plate theory (PlateTraits::thin_plate_model): its model error against
    // three-dimensional elasticity is accuracy::plate_model_error's.
    bool thin_plate_model = true;

    double
    step_cost_s(const double points) const
    {
      return step_base_s + points * step_per_point_s;
    }
  };
} // namespace graindamp
