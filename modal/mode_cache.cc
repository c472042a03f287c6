#include "modal/mode_cache.h"

#include "src/base/stopwatch.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>

namespace graindamp
{
  namespace
  {
    // Does `modes` hold every mode the request asks for?
    bool
    holds(const ModeSet &modes, const ModeRequest &request, const long dofs)
    {
      if (request.count > 0)
        return modes.count() >= std::min<long>(request.count, dofs);
      return modes.count() == dofs ||
             (modes.count() > 0 && modes.frequency_Hz(modes.count() - 1) >= request.cutoff_Hz);
    }

    // The requested leading part of a set that holds it.
    ModeSet
    leading(ModeSet modes, const ModeRequest &request)
    {
      int kept = modes.count();
      if (request.count > 0)
        kept = std::min(kept, request.count);
      else
        while (kept > 0 && modes.frequency_Hz(kept - 1) >= request.cutoff_Hz)
          --kept;
      modes.eigenvalues_1_s2.resize(kept);
      modes.kinds.resize(kept);
      modes.shapes.conservativeResize(Eigen::NoChange, kept);
      return modes;
    }

    // The cache file's set if it holds the request; else nothing, and `note` says why a file
    // that was there was not used.
    std::optional<ModeSet>
    cached_mode_set(const std::string &file,
                    const std::string &key,
                    const ModeRequest &request,
                    const long         dofs,
                    std::string       &note)
    {
      if (!std::filesystem::exists(file))
        return std::nullopt;
      try
        {
          ModeSet cached = load_mode_set(file, key);
          if (holds(cached, request, dofs))
            return cached;
          note = "the cache file held too few modes: recomputed";
        }
      catch (const std::runtime_error &e)
        {
          note = std::string(e.what()) + ": recomputed";
        }
      return std::nullopt;
    }
  } // namespace

  bool
  mode_cache_holds(const DiscreteOperators &o,
                   const PlateDescription  &description,
                   const ModeRequest       &request,
                   const std::string       &folder)
  {
    if (folder.empty())
      return false;
    const std::string key = mode_set_key(description, o.description);
    std::string       note;
    return cached_mode_set((std::filesystem::path(folder) / (key + ".modes")).string(),
                           key,
                           request,
                           o.mass.rows(),
                           note)
      .has_value();
  }

  int
  modes_below(const PlateDescription &p, const double frequency_Hz)
  {
    const double kappa = std::sqrt(p.flexural_rigidity_N_m() / p.mass_per_area_kg_m2());
    const double weyl  = p.length_x_m * p.length_y_m * 2 * M_PI * frequency_Hz / (4 * M_PI * kappa);
    return static_cast<int>(1.3 * weyl) + 13;
  }

  ObtainedModes
  obtain_modes(const DiscretePlate    &plate,
               const PlateDescription &description,
               const ModeRequest      &request,
               const std::string      &folder)
  {
    const DiscreteOperators o    = plate.discrete_operators();
    const long              dofs = o.mass.rows();
    ObtainedModes           result;
    const std::string       key = mode_set_key(description, o.description);
    if (!folder.empty())
      {
        result.file = (std::filesystem::path(folder) / (key + ".modes")).string();
        if (auto cached = cached_mode_set(result.file, key, request, dofs, result.note))
          {
            result.modes     = leading(std::move(*cached), request);
            result.cache_hit = true;
            return result;
          }
      }
    const auto start = stopwatch::now();
    int     count = request.count > 0 ? request.count : modes_below(description, request.cutoff_Hz);
    ModeSet modes;
    for (;;)
      {
        EigenPairs solve;
        modes =
          compute_plate_modes(plate, description, std::min<long>(count, dofs), "mumps", solve);
        result.solver = solve.solver;
        if (holds(modes, request, dofs) || count >= dofs)
          break;
        count *= 2;
      }
    result.solve_s = stopwatch::seconds_since(start);
    if (!folder.empty())
      {
        std::filesystem::create_directories(folder);
        save_mode_set(modes, result.file);
      }
    result.modes = leading(std::move(modes), request);
    return result;
  }
} // namespace graindamp
