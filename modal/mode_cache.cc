#include "modal/mode_cache.h"

#include "src/base/stopwatch.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <utility>
#include <vector>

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

    // What a cache entry answers to a request.
    enum class Entry
    {
      absent,
      holds,
      too_few,
      unusable // corrupt, stale or of another key
    };

    Entry
    read_entry(const std::string &file,
               const std::string &key,
               const ModeRequest &request,
               const long         dofs,
               ModeSet           &modes,
               std::string       &note)
    {
      if (!std::filesystem::exists(file))
        return Entry::absent;
      try
        {
          modes = load_mode_set(file, key);
          return holds(modes, request, dofs) ? Entry::holds : Entry::too_few;
        }
      catch (const std::runtime_error &e)
        {
          note = std::string(e.what()) + ": recomputed";
          return Entry::unusable;
        }
    }

    // A key's entries in the order a lookup reads them: <key>.modes, then the larger sets
    // stored beside it, <key>.more-<count>.modes, by count. An entry is never rewritten
    // (unless unusable), so that a request reads the same entry, bit for bit, on every later
    // run: a request for more modes than it holds stores its larger set beside it.
    std::string
    first_entry(const std::string &folder, const std::string &key)
    {
      return (std::filesystem::path(folder) / (key + ".modes")).string();
    }

    std::string
    larger_entry(const std::string &folder, const std::string &key, const int count)
    {
      return (std::filesystem::path(folder) / (key + ".more-" + std::to_string(count) + ".modes"))
        .string();
    }

    std::vector<std::pair<long, std::string>>
    entries_of(const std::string &folder, const std::string &key)
    {
      std::vector<std::pair<long, std::string>> entries{{0, first_entry(folder, key)}};
      const std::string                         prefix = key + ".more-";
      std::error_code                           error;
      for (const auto &e : std::filesystem::directory_iterator(folder, error))
        {
          const std::string name = e.path().filename().string();
          if (name.rfind(prefix, 0) == 0 && e.path().extension() == ".modes")
            entries.push_back({std::atol(name.c_str() + prefix.size()), e.path().string()});
        }
      std::sort(entries.begin() + 1, entries.end());
      return entries;
    }

    // The first entry that holds the request, into `result`; else where a solve is to be
    // stored (`store`) and whether that file is to be replaced (it is unusable).
    bool
    look_up(const std::string &folder,
            const std::string &key,
            const ModeRequest &request,
            const long         dofs,
            ObtainedModes     &result,
            std::string       &store,
            bool              &replace)
    {
      store   = first_entry(folder, key);
      replace = false;
      for (const auto &[count, file] : entries_of(folder, key))
        {
          ModeSet     modes;
          const Entry entry = read_entry(file, key, request, dofs, modes, result.note);
          if (entry == Entry::holds)
            {
              result.modes = leading(std::move(modes), request), result.file = file;
              result.cache_hit = true;
              return true;
            }
          if (entry == Entry::unusable && count == 0)
            replace = true;
          if (entry == Entry::too_few && count == 0)
            {
              store.clear(); // named by the solve's count, beside the first
              result.note = "the cache held too few modes: a larger set is stored beside it";
            }
        }
      return false;
    }

    // After a solve: stored at `file` ("" = beside the first entry, named by its count),
    // replacing it if it is unusable. If another process stored that file since this one
    // looked, its modes replace this solve's if they hold the request (they may differ in
    // the last bits); if they hold fewer, the solve goes beside them.
    void
    store_or_take_the_stored(ModeSet           &modes,
                             ObtainedModes     &result,
                             const std::string &folder,
                             const std::string &key,
                             const ModeRequest &request,
                             const long         dofs,
                             const std::string &file,
                             const bool         replace)
    {
      const std::string beside = larger_entry(folder, key, modes.count());
      std::filesystem::create_directories(folder);
      result.file = file.empty() ? beside : file;
      if (replace)
        return save_mode_set(modes, result.file);
      for (const std::string &candidate : {result.file, beside})
        {
          result.file = candidate;
          if (save_mode_set_if_absent(modes, candidate))
            return;
          ModeSet     stored;
          std::string note;
          if (read_entry(candidate, key, request, dofs, stored, note) == Entry::holds)
            {
              modes       = std::move(stored);
              result.note = "another process stored these modes first: they are used";
              return;
            }
        }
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
    ObtainedModes     found;
    std::string       store;
    bool              replace;
    return look_up(folder, key, request, o.mass.rows(), found, store, replace);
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
    // (GRAINDAMP_TEST_SOLVE_AS_IF_UNCACHED: a process that solves while another stores the
    // same key, for the tests.)
    const bool  as_if_uncached = std::getenv("GRAINDAMP_TEST_SOLVE_AS_IF_UNCACHED") != nullptr;
    std::string store          = folder.empty() ? "" : first_entry(folder, key);
    bool        replace        = false;
    if (!folder.empty() && !as_if_uncached &&
        look_up(folder, key, request, dofs, result, store, replace))
      return result;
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
      store_or_take_the_stored(modes, result, folder, key, request, dofs, store, replace);
    result.modes = leading(std::move(modes), request);
    return result;
  }
} // namespace graindamp
