// Backend/Type = auto: the plate backend predicted to meet the scene's accuracy fastest.
//
// Every backend that registered a forecast (src/plate/plate_forecast.h) is a candidate: the
// plate the user would get choosing it by hand, at the scene's Simulation/Accuracy (at 0,
// its defaults, held against auto_default_accuracy) and with the scene's own Backend
// parameters. For each:
//   error   its forecast's predicted error of the mode frequencies up to the band;
//   steps   the steps choose_time_step would take with its step needs and the scene's
//           particles (settling and run);
//   wall    set-up + a set-up per phase + plate steps x its step cost with the particles
//           read and loaded + DEM steps x the DEM's cost per step (dem_step_cost_s in
//           run_warnings.h, the same for every candidate: it counts contacts).
// The chosen one is the fastest of those whose predicted error is within the target, or,
// if none is, the most accurate. A candidate the scene is refused on (too many modes,
// a grid too large for the machine) is listed with its reason.
//
// The plate's model. With Simulation/Accuracy set, the target is against the plate itself,
// three-dimensional elasticity: a candidate's error is its discretisation's plus its plate
// theory's model error at the band (accuracy::plate_model_error; Kirchhoff's about 3 % on the
// paper's plate at 1 kHz). If no candidate meets the target so, the backends' model
// alternatives (PlateEntry::model_alternatives: fem's Theory = mindlin, and modal on it) that
// the scene leaves unset are candidates too. A scene that sets such a parameter otherwise
// (Backend/FEM/Theory = kirchhoff) has chosen its model: its candidates' discretisations
// alone are held against the target, as they are at Simulation/Accuracy = 0 (the backends'
// defaults: the paper's Kirchhoff plate).
#pragma once

#include "src/coupling/scene.h"

#include <string>
#include <vector>

namespace graindamp
{
  class DemModel;
  class JsonWriter;

  // Without Simulation/Accuracy, auto holds the backends' defaults against this (0.5 %;
  // their predicted errors on the paper's plate: fdtd at 5 mm 0.25 %, fem Q3 0.08 %).
  constexpr double auto_default_accuracy = 0.005;

  struct BackendCandidate
  {
    std::string              backend;
    std::vector<std::string> settings; // "Section/Name=value": a model alternative's
    std::string              refusal;  // why the scene is refused on it ("" = it is not)
    std::string              resolution, error_model, setup_note, step_limited_by;
    double                   predicted_error  = 0; // the discretisation's
    double                   model_error      = 0; // the plate theory's, at the band
    bool                     thin_plate_model = true;
    bool                     meets_target     = false;
    double setup_s = 0, plate_steps = 0, plate_step_s = 0, plate_s = 0, dem_steps = 0, dem_s = 0,
           wall_s = 0;
  };

  struct BackendChoice
  {
    std::string                   chosen;
    std::vector<std::string>      chosen_settings; // the chosen candidate's settings
    std::string                   reason;
    double                        target             = 0;
    bool                          target_is_default  = false;
    bool                          counts_model_error = false;
    std::vector<BackendCandidate> candidates;
  };

  // A candidate's name, as the choice's text and a checkpoint give it: "fem", or
  // "fem with Backend/FEM/Theory=mindlin".
  std::string
  candidate_key(const std::string &backend, const std::vector<std::string> &settings);

  // `kept`: a candidate the choice must keep (a resumed run's, its candidate_key), with the
  // candidates' forecasts still given; "" = the fastest within the target.
  BackendChoice
  choose_backend(const Scene &scene, const std::string &kept = "");

  // summary.json's backend_choice, and the lines `graindamp run` and `check` print.
  void
  write_backend_choice(JsonWriter &json, const BackendChoice &choice);
  std::string
  backend_choice_text(const BackendChoice &choice, const std::string &chosen_as_built = "");
  // What Simulation/Accuracy (or, at 0, the defaults' 0.5 %) promises of the scene, in a
  // user's words: the modes up to the band, and with particles the coupled response (the
  // (1,1) peak, the input energy and the particles' dissipation; accuracy_models.h), against
  // three-dimensional elasticity where auto counted the model error, else against the plate's
  // own theory.
  std::string
  accuracy_promise_text(const Scene &scene, bool counts_model_error = false);
} // namespace graindamp
