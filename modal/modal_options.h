// The options of Backend/Modal: the parameters the subsection declares, what a scene's
// Simulation/Accuracy and loads make of them (modal_options_for), and the limit on the modes
// `modal` computes.
#pragma once

#include "modal/mode_cache.h"

#include "src/plate/plate_model.h"

#include <string>

namespace graindamp
{
  class ParameterSection;

  struct ModalOptions
  {
    int    modes             = 0; // 0 = every mode below cutoff_factor x band
    double cutoff_factor     = 4;
    bool   static_correction = true;
    bool   double_shapes     = false; // Shape precision = double
    // Shape evaluation: "auto", "cached rows" or "nodal fields" (entry_shapes.h), and the
    // contact points predicted on the plate at once that `auto` weighs against the nodes.
    std::string shape_evaluation             = "auto";
    double      predicted_points             = 0;
    double      static_points_per_wavelength = 10;
    std::string cache_folder;    // "" = no cache
    double      time_step_s = 0; // 0 = automatic
    // Simulation/Accuracy when it set the cut-off (0 otherwise).
    double accuracy_target = 0;
    // The loads' reach that raised the cut-off (0 = it did not).
    double load_reach_Hz = 0;
    // The contacts' reach that raised the cut-off (above the loads'), and one it left above
    // it (a plate with more than accuracy::modal_most_modes_for_contacts modes below
    // modal_contact_cutoff times it); 0 = none.
    double contact_reach_Hz = 0, contact_reach_left_Hz = 0;
  };

  void
  declare_modal_parameters(const ParameterSection &own);

  // The options of Backend/Modal, with what Simulation/Accuracy and the loads' and contacts'
  // reach set.
  ModalOptions
  modal_options_for(const ParameterSection &own,
                    const PlateDescription &plate,
                    const ModellingNeeds   &needs);

  // Whether the shape cache reads its entries through the basis's nodal fields: asked for,
  // or by `auto` where the predicted contact points are at least the source's nodes (where
  // the nodal fields are the faster; entry_shapes.h, validation/bench_shape_evaluation.py).
  bool
  uses_nodal_fields(const ModalOptions &options, long source_nodes);

  // The model's error of the truncation at these options (accuracy_models.h).
  double
  modal_truncation_error(const ModalOptions &options);

  // The cache folder that `Cache = default` names: $XDG_CACHE_HOME/graindamp/modes, else
  // $HOME/.cache/graindamp/modes.
  std::string
  default_modal_cache_folder();

  // Refuses (InputError) a request (a count, or a cut-off `cutoff_factor` x the band) for
  // more modes than `modal` computes in reasonable time.
  void
  refuse_more_modes_than_computable(const PlateDescription &plate,
                                    const ModeRequest      &request,
                                    double                  cutoff_factor);
} // namespace graindamp
