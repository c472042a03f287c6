// The modes a modal plate keeps: loaded from a cache folder, or computed by SLEPc and kept
// there for the next run of the same plate.
//
// A request is either a count (the lowest N) or a cut-off (every mode below it). The cache
// holds one file per plate and discretisation, <folder>/<key>.modes (ModeSet's key): a file
// that holds enough modes for the request is a hit; one that holds too few, or is stale or
// corrupt (load_mode_set refuses it), is recomputed and replaced. Files are written
// atomically (save_mode_set), so that the processes of an ensemble may share a folder.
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
