// The modes a modal plate keeps: loaded from a cache folder, or computed by SLEPc and kept
// there for the next run of the same plate.
//
// A request is either a count (the lowest N) or a cut-off (every mode below it). The cache
// holds the sets of a plate and discretisation under its key (ModeSet's key):
// <folder>/<key>.modes, and beside it any larger set a later request needed,
// <key>.more-<count>.modes. A lookup reads them in that order and takes the first that holds
// the request. An entry, once stored, is what every later run reads, bit for bit (an
// eigen-solve may differ from another in the last bits): it is written only where no file
// is (atomically, save_mode_set_if_absent), a process that solved while another stored the
// same file takes the stored modes, and only a stale or corrupt file (load_mode_set refuses
// it) is replaced. So the processes of an ensemble may share a folder.
//
// How many to compute for a cut-off: Weyl's law for a plate, N(omega) ~ A omega / (4 pi
// kappa), kappa = sqrt(D / rho h), plus the three rigid modes and a margin; if the highest
// computed mode still lies below the cut-off, twice as many, until it does (or every mode
// of the discretisation is in).
#pragma once

#include "modal/plate_modes.h"

#include <string>

namespace graindamp
{
  struct ModeRequest
  {
    int    count     = 0; // > 0: the lowest `count` modes
    double cutoff_Hz = 0; // count = 0: every mode below it
  };

  struct ObtainedModes
  {
    ModeSet     modes; // exactly the requested ones
    bool        cache_hit = false;
    std::string file; // the cache file ("" without a cache)
    std::string note; // why a cache file was not used, if one was there
    double      solve_s = 0;
    std::string solver;
  };

  // `folder` "" = no cache.
  ObtainedModes
  obtain_modes(const DiscretePlate    &plate,
               const PlateDescription &description,
               const ModeRequest      &request,
               const std::string      &folder);

  // True if `folder` holds a mode set of this plate and discretisation that answers the
  // request (without computing anything: the forecast of Backend/Type = auto).
  bool
  mode_cache_holds(const DiscreteOperators &operators,
                   const PlateDescription  &description,
                   const ModeRequest       &request,
                   const std::string       &folder);

  // The number of modes below `frequency_Hz` that Weyl's law predicts, with a margin.
  int
  modes_below(const PlateDescription &plate, double frequency_Hz);
} // namespace graindamp
