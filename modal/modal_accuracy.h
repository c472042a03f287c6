// modal's accuracy model (src/plate/accuracy_models.h). `modal` keeps the modes of its
// source, whose mesh it builds for space_share of the target as fem does, and gives the rest
// to its truncation at the cut-off c times the band:
//   eps_t = K / c^2   with the static correction,
// the truncated modes' inertia, which the static correction leaves out, shifting a coupled
// mode by about (omega / omega_cut)^2 of the part of the compliance they carry; K fitted by
// validation/fit_accuracy_models.py. Without the static correction the error does not fall
// with c: modal_uncorrected_error whatever c. Below modal_fewest_cutoff the bare plate's
// accelerance leaves this model.
//
// Under the loads: a cut-off of at least modal_reach_cutoff f_r, f_r the loads' reach; and
// at least modal_contact_cutoff f_c, f_c = 1 / t_c the reach of the particles' own contacts
// (ModellingNeeds::contact_reach_Hz), where the plate has at most
// modal_most_modes_for_contacts modes below it: the static correction holds the truncated
// modes without their inertia, which a contact that lasts t_c drives dynamically up to
// about 1 / t_c.
#pragma once

namespace graindamp::accuracy
{
  constexpr double modal_constant                = 0.0074;
  constexpr double modal_uncorrected_error       = 0.018;
  constexpr double modal_fewest_cutoff           = 1.5;
  constexpr double modal_reach_cutoff            = 1.2;
  constexpr double modal_contact_cutoff          = 1.25;
  constexpr double modal_most_modes_for_contacts = 1000;

  // The truncation's error at cut-off factor c with the static correction, and the factor
  // for an error (at least modal_fewest_cutoff).
  double
  modal_truncation_error(double cutoff_factor);
  double
  modal_cutoff_factor(double error);
} // namespace graindamp::accuracy
