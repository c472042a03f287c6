#include "src/coupling/backend_choice.h"

#include "src/base/errors.h"
#include "src/base/json_writer.h"
#include "src/base/parameters.h"
#include "src/base/text.h"
#include "src/coupling/coupled_simulation.h"
#include "src/coupling/run_warnings.h"
#include "src/coupling/time_step.h"
#include "src/dem/dem.h"
#include "src/plate/accuracy_models.h"
#include "src/plate/plate_registry.h"

#include <cmath>
#include <cstdio>
#include <utility>

namespace graindamp
{
  namespace
  {
    // The candidate's cost on this scene, from its forecast.
    // `backend`: the Backend section, the scene's or one with a model alternative's settings.
    BackendCandidate
    cost_of(const Scene                    &scene,
            const ParameterSection         &backend,
            const std::vector<std::string> &settings,
            const DemModel                 *dem,
            const PlateEntry               &entry,
            const ModellingNeeds           &needs)
    {
      BackendCandidate c;
      c.backend  = entry.name;
      c.settings = settings;
      try
        {
          const PlateForecast forecast =
            entry.forecast(backend.subsection(entry.traits.subsection), scene.plate, needs);
          const TimeStepChoice step =
            choose_time_step(scene, dem, PlateStepFacts{entry.name, true, 0, forecast.step_needs});
          const double particles = dem ? static_cast<double>(dem->particles().size()) : 0;
          const double settle =
            dem ? plate_steps_for(scene.simulation.settling_time_s, step.plate_step_s) : 0;
          const double run   = plate_steps_for(scene.simulation.end_time_s, step.plate_step_s);
          c.resolution       = forecast.resolution;
          c.predicted_error  = forecast.predicted_error;
          c.error_model      = forecast.error_model;
          c.thin_plate_model = forecast.thin_plate_model;
          c.model_error      = accuracy::plate_model_error(scene.plate,
                                                      needs.frequency_band_Hz,
                                                      forecast.thin_plate_model);
          c.setup_note       = forecast.setup_note;
          c.step_limited_by  = step.plate_limited_by;
          c.plate_step_s     = step.plate_step_s;
          c.plate_steps      = settle + run;
          c.setup_s          = forecast.setup_s + (settle > 0 ? 2 : 1) * forecast.phase_setup_s;
          c.plate_s =
            c.plate_steps * forecast.step_cost_s(predicted_points_on_plate(scene, particles));
          c.dem_steps = dem ? c.plate_steps * step.substeps : 0;
          c.dem_s     = c.dem_steps * dem_step_cost_s(scene, particles);
          c.wall_s    = c.setup_s + c.plate_s + c.dem_s;
        }
      catch (const InputError &e)
        {
          c.refusal = e.what();
        }
      catch (const std::exception &e) // a forecast that fails otherwise is no candidate
        {
          c.refusal = std::string("its forecast failed: ") + e.what();
        }
      return c;
    }

    // Three significant digits: a prediction's figure.
    std::string
    percent(const double fraction)
    {
      char text[32];
      std::snprintf(text, sizeof text, "%.3g %%", 100 * fraction);
      return text;
    }

    std::string
    seconds(const double s)
    {
      return format_display(s < 10 ? std::round(10 * s) / 10 : std::round(s)) + " s";
    }

    // The error a candidate is held to the target with: its discretisation's, and its
    // model's where the choice counts it.
    double
    held_error(const BackendChoice &choice, const BackendCandidate &c)
    {
      return c.predicted_error + (choice.counts_model_error ? c.model_error : 0);
    }

    std::string
    error_text(const BackendChoice &choice, const BackendCandidate &c)
    {
      return percent(held_error(choice, c)) +
             (choice.counts_model_error ? " (the model's " + percent(c.model_error) + ")" : "");
    }

    void
    mark_the_target(BackendChoice &choice)
    {
      for (auto &c : choice.candidates)
        c.meets_target = c.refusal.empty() && held_error(choice, c) <= choice.target * (1 + 1e-9);
    }

    bool
    any_meets_the_target(const BackendChoice &choice)
    {
      for (const auto &c : choice.candidates)
        if (c.meets_target)
          return true;
      return false;
    }

    // The fastest within the target, else the most accurate.
    void
    pick(BackendChoice &choice)
    {
      const BackendCandidate *best = nullptr;
      for (const auto &c : choice.candidates)
        if (c.meets_target && (!best || c.wall_s < best->wall_s))
          best = &c;
      std::string why = "the fastest predicted within the target of " + percent(choice.target);
      if (!best)
        {
          for (const auto &c : choice.candidates)
            if (c.refusal.empty() && (!best || held_error(choice, c) < held_error(choice, *best)))
              best = &c;
          why = "no candidate is predicted within the target of " + percent(choice.target) +
                " (explicit Backend parameters keep their values): the most accurate";
        }
      if (!best)
        {
          std::string reasons;
          for (const auto &c : choice.candidates)
            reasons += (reasons.empty() ? "" : "; ") + c.backend + ": " + c.refusal;
          throw InputError("Backend/Type",
                           "auto",
                           "a scene some backend can run (" + reasons + ")");
        }
      choice.chosen          = best->backend;
      choice.chosen_settings = best->settings;
      choice.reason = why + ": " + seconds(best->wall_s) + " at " + error_text(choice, *best);
      for (const auto &c : choice.candidates)
        if (&c != best && c.refusal.empty())
          choice.reason += "; " + candidate_key(c.backend, c.settings) + " " + seconds(c.wall_s) +
                           " at " + error_text(choice, c);
    }

    // The model alternatives auto may try: those of every backend whose parameter the scene
    // leaves unset; `pinned` if the scene sets one to another value (it has chosen its
    // plate's model).
    struct OpenAlternatives
    {
      std::vector<PlateEntry::ModelAlternative> open;
      bool                                      pinned = false;
    };

    OpenAlternatives
    open_alternatives(const Scene &scene)
    {
      OpenAlternatives result;
      for (const auto &[name, entry] : PlateRegistry::instance().entries())
        for (const auto &alternative : entry.model_alternatives)
          if (!scene.parameters->was_set(alternative.parameter))
            result.open.push_back(alternative);
          else if (scene.parameters->get(alternative.parameter) != alternative.value)
            result.pinned = true;
      return result;
    }

    // Every backend's candidate with the alternative's setting, where it models the plate
    // otherwise than the backend's candidate on the scene's own parameters.
    void
    add_alternative(BackendChoice                      &choice,
                    const Scene                        &scene,
                    const DemModel                     *dem,
                    const PlateEntry::ModelAlternative &alternative,
                    const ModellingNeeds               &needs)
    {
      const std::vector<std::string> settings = {alternative.parameter + "=" + alternative.value};
      const auto                     with     = scene.parameters_with(settings);
      const std::size_t              base     = choice.candidates.size();
      for (std::size_t k = 0; k < base; ++k)
        {
          // By value: the push below may move the candidates.
          const std::string backend = choice.candidates[k].backend;
          const bool        thin    = choice.candidates[k].thin_plate_model;
          if (!choice.candidates[k].settings.empty() || !choice.candidates[k].refusal.empty())
            continue;
          const auto      &entry = PlateRegistry::instance().find(backend, "Backend/Type");
          BackendCandidate c =
            cost_of(scene, with->section("Backend"), settings, dem, entry, needs);
          if (!c.refusal.empty() || c.thin_plate_model != thin)
            choice.candidates.push_back(std::move(c));
        }
    }

    // A resumed run keeps the candidate its first process chose (`kept`, its candidate_key).
    void
    keep_the_resumed(BackendChoice &choice, const std::string &kept)
    {
      const std::string now = candidate_key(choice.chosen, choice.chosen_settings);
      if (kept.empty() || kept == now)
        return;
      for (const auto &c : choice.candidates)
        if (candidate_key(c.backend, c.settings) == kept)
          {
            choice.reason = "kept from the checkpoint the run continues (its first process "
                            "chose " +
                            kept + "; now " + now + " would be chosen, " + choice.reason + ")";
            choice.chosen          = c.backend;
            choice.chosen_settings = c.settings;
            return;
          }
      throw InputError("--resume",
                       kept,
                       "a checkpoint of a candidate of Backend/Type = auto on this scene (" + now +
                         " would be chosen)");
    }
  } // namespace

  std::string
  candidate_key(const std::string &backend, const std::vector<std::string> &settings)
  {
    std::string key = backend;
    for (std::size_t k = 0; k < settings.size(); ++k)
      key += (k == 0 ? " with " : "; ") + settings[k];
    return key;
  }

  BackendChoice
  choose_backend(const Scene &scene, const std::string &kept)
  {
    BackendChoice        choice;
    const ModellingNeeds needs = scene.modelling_needs();
    choice.target              = needs.accuracy > 0 ? needs.accuracy : auto_default_accuracy;
    choice.target_is_default   = scene.simulation.accuracy == 0;
    const OpenAlternatives alternatives = open_alternatives(scene);
    choice.counts_model_error           = needs.accuracy > 0 && !alternatives.pinned;
    // The particles as the run places them (their count, the highest one's fall).
    const std::unique_ptr<DemModel> dem = create_particles(scene);
    for (const auto &[name, entry] : PlateRegistry::instance().entries())
      if (entry.forecast)
        choice.candidates.push_back(
          cost_of(scene, scene.parameters->section("Backend"), {}, dem.get(), entry, needs));
    mark_the_target(choice);
    // A resumed run whose candidate is none of these kept an alternative.
    bool keeps_an_alternative = !kept.empty();
    for (const auto &c : choice.candidates)
      keeps_an_alternative = keeps_an_alternative && candidate_key(c.backend, c.settings) != kept;
    if (choice.counts_model_error && (!any_meets_the_target(choice) || keeps_an_alternative))
      for (const auto &alternative : alternatives.open)
        add_alternative(choice, scene, dem.get(), alternative, needs);
    mark_the_target(choice);
    pick(choice);
    keep_the_resumed(choice, kept);
    return choice;
  }

  void
  write_backend_choice(JsonWriter &json, const BackendChoice &choice)
  {
    json.key("backend_choice").begin_object();
    json.field("chosen", choice.chosen).field("reason", choice.reason);
    json.key("chosen_settings").begin_array();
    for (const std::string &setting : choice.chosen_settings)
      json.value(setting);
    json.end_array();
    json.field("target", choice.target);
    json.field("counts_model_error", choice.counts_model_error);
    json.field("target_from",
               std::string(choice.target_is_default ?
                             "the default of auto (Simulation/Accuracy = 0)" :
                             "Simulation/Accuracy"));
    json.key("candidates").begin_array();
    for (const auto &c : choice.candidates)
      {
        json.begin_object();
        json.field("backend", c.backend);
        json.field("candidate", candidate_key(c.backend, c.settings));
        if (!c.refusal.empty())
          json.field("refused", c.refusal);
        else
          {
            json.field("resolution", c.resolution);
            json.field("predicted_mode_error", c.predicted_error);
            json.field("error_model", c.error_model);
            json.field("predicted_model_error", c.model_error);
            json.field("plate_theory", std::string(c.thin_plate_model ? "kirchhoff" : "mindlin"));
            json.field("meets_target", c.meets_target);
            json.field("predicted_wall_time_s", c.wall_s);
            json.field("predicted_setup_s", c.setup_s).field("setup", c.setup_note);
            json.field("plate_steps", c.plate_steps).field("plate_step_s", c.plate_step_s);
            json.field("plate_step_set_by", c.step_limited_by);
            json.field("predicted_plate_s", c.plate_s);
            json.field("dem_steps", c.dem_steps).field("predicted_dem_s", c.dem_s);
          }
        json.end_object();
      }
    json.end_array();
    json.end_object();
  }

  std::string
  accuracy_promise_text(const Scene &scene, const bool counts_model_error)
  {
    const ModellingNeeds needs  = scene.modelling_needs();
    const double         target = needs.accuracy > 0 ? needs.accuracy : auto_default_accuracy;
    const std::string    source =
      needs.accuracy > 0 ? "Simulation/Accuracy" : "the defaults, held to auto's";
    std::string text =
      source + " " + percent(target) + ": the modes up to the band within " + percent(target) +
      (counts_model_error ? " against three-dimensional elasticity (the plate theory's "
                            "model error counted)" :
                            " against the plate theory's exact modes (its model "
                            "error apart: the model line)");
    if (scene.particles.total_count() == 0)
      return text + " (no particles: nothing coupled to promise)";
    text += "; the coupled response: the (1,1) peak within " + percent(target) +
            ", the hammer's input energy and the particles' dissipation within " +
            percent(accuracy::coupled_energy_multiple * target);
    if (needs.load_reach_Hz > 0)
      text += ", the surface under the loads resolved to the hammer's reach of " +
              format_display(needs.load_reach_Hz) + " Hz (1 / its duration, at most " +
              format_display(accuracy::largest_reach_over_band) +
              " x the band) and to the contacts' of " + format_display(needs.contact_reach_Hz) +
              " Hz (1 / t_c, the modes a truncated basis keeps)";
    else
      text += " only as far as the band resolves the loads (a recorded or absent hammer has no "
              "reach the plate is refined for)";
    return text + "; on the mean over the bed's arrangements: one run of a bed the blows "
                  "rearrange scatters beyond it (graindamp ensemble gives the spread)";
  }

  std::string
  backend_choice_text(const BackendChoice &choice, const std::string &chosen_as_built)
  {
    // The chosen candidate's resolution as built, where the plate was built (its forecast
    // counts its basis before building it: modal's static vectors, of which the build drops
    // those that add nothing), so that one screen gives one set of figures.
    const std::string chosen = candidate_key(choice.chosen, choice.chosen_settings);
    std::string       text =
      "Backend/Type = auto chose " + chosen + ", " + choice.reason +
      (choice.target_is_default ? " (Simulation/Accuracy = 0: auto's 0.5 %)" : "") +
      (choice.counts_model_error ? " (each error with its plate theory's against "
                                   "three-dimensional elasticity)" :
                                   "") +
      "\n";
    for (const auto &c : choice.candidates)
      {
        const std::string key = candidate_key(c.backend, c.settings);
        if (!c.refusal.empty())
          text += "  " + key + ": refused, " + c.refusal + "\n";
        else
          text += "  " + key + ": " + seconds(c.wall_s) + " predicted (set-up " +
                  seconds(c.setup_s) + ", plate " + seconds(c.plate_s) + ", DEM " +
                  seconds(c.dem_s) + "), modes up to the band within " +
                  percent(c.predicted_error) + " predicted, the model's " + percent(c.model_error) +
                  (choice.counts_model_error ? "" : " (not counted)") + "; " +
                  (key == chosen && !chosen_as_built.empty() ? chosen_as_built + " (as built)" :
                                                               c.resolution) +
                  "\n";
      }
    return text;
  }
} // namespace graindamp
