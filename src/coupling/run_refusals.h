// The refusals of a run that need its plate built and its steps chosen (beyond
// scene_validation.h's, which need neither): each an InputError naming the parameter at
// fault, the value and what would be accepted.
#pragma once

#include "src/coupling/scene.h"
#include "src/coupling/time_step.h"
#include "src/plate/plate_model.h"

namespace graindamp
{
  // A free plate (no corner springs) under particles and gravity has no equilibrium: their
  // weight, unopposed, drives plate and particles down together, the whole system
  // accelerating at m_p g / (M + m_p). Modelled consistently it falls freely, and in its
  // frame the particles weigh nothing and rest on nothing: the damping that the scene asks
  // about (particles pressed on the plate by their weight) would not be there. A measured
  // free plate hangs on soft supports, so the scene must say what holds it up.
  void
  refuse_free_plate_under_weight(const Scene &scene, const PlateModel &plate, bool particles);

  // A run of more than most_plate_steps plate steps: such a step comes from a parameter at
  // an absurd value, and counting its steps would overflow. The parameter named is the one
  // that set the step (the particle parameter that shortened the contact most, or the end
  // time).
  constexpr double most_plate_steps = 1e12;
  void
  refuse_an_endless_run(const Scene &scene, const TimeStepChoice &step, bool particles);
} // namespace graindamp
