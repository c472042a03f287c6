// Reading accelerances to compare: a graindamp results folder, a CSV table, or the
// universal file format's dataset 58 (UFF58, .uff/.unv), which measurement systems export.
//
// CSV: a header line naming the columns; `frequency_Hz`, increasing, and per curve NAME
// either
//   NAME_dB                          (dB re 1 (m/s^2)/N; magnitude only), or
//   NAME_mag_m_s2_N | NAME_mag_g_N   (magnitude) with NAME_phase_rad | NAME_phase_deg,
// optionally `force_mag_N_s` (|F(f)|, as graindamp writes it); NAME_coherence columns are
// passed over. A graindamp accelerance.csv is such a table, a run's or an ensemble's (whose
// percentile columns NAME_p10_dB, ... are curves of their own).
//
// UFF58: each dataset 58 whose function type is 4 (a frequency response function) with a
// force (type 13) in the denominator. An accelerance (numerator type 12) is taken as it is,
// a mobility (11) times i omega, a receptance (8) times -omega^2; the units of the
// numerator's axis label may be m/s^2, g (9.80665 m/s^2), m/s or m; an empty label is
// read as SI. A curve is named by its response node and direction ("3:+Z") unless ID
// line 1 gives a name.
//
// Anything else is refused (InputError, naming the file and what is wrong).
#pragma once

#include "src/io/spectral_metrics.h"

#include <string>
#include <vector>

namespace graindamp
{
  // Every curve in `path` (a folder: its accelerance.csv). `parameter` names the input in
  // error messages.
  std::vector<FrequencyResponse>
  read_frequency_responses(const std::string &path, const std::string &parameter);

  std::vector<FrequencyResponse>
  read_frequency_response_csv(const std::string &path, const std::string &parameter);

  std::vector<FrequencyResponse>
  read_uff58(const std::string &path, const std::string &parameter);

} // namespace graindamp
