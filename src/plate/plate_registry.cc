#include "src/plate/plate_registry.h"

#include "src/base/parameters.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace graindamp
{
  namespace
  {
    // 61 nodes along the longer side and as many, at about the same spacing, along the
    // other.
    PictureGrid
    default_picture_grid(const PlateModel &, const PlateDescription &plate)
    {
      const double longer = std::max(plate.length_x_m, plate.length_y_m);
      auto         spread = [&](const double length) {
        const int n = std::max(2, static_cast<int>(std::lround(60 * length / longer)) + 1);
        std::vector<double> nodes(n);
        for (int k = 0; k < n; ++k)
          nodes[k] = length * k / (n - 1);
        nodes.back() = length; // not an ulp beyond the plate, where surface_at gives -inf
        return nodes;
      };
      return {spread(plate.length_x_m), spread(plate.length_y_m)};
    }
  } // namespace

  PlateEntry
  plate_entry_with_defaults(PlateTraits traits)
  {
    PlateEntry entry;
    entry.name                        = traits.name;
    entry.description                 = traits.description;
    entry.traits                      = std::move(traits);
    entry.tools.step_cost_estimate_s  = [](const PlateModel &, std::size_t) { return 0.0; };
    entry.tools.memory_estimate_B     = [](const PlateModel &, std::size_t) { return 0.0; };
    entry.tools.unit_round_off        = [](const PlateModel &) { return 0x1p-53; };
    entry.tools.picture_grid          = &default_picture_grid;
    entry.tools.make_state_non_finite = [](PlateModel &plate) {
      const std::vector<double *> values = plate.state_values();
      if (values.empty())
        throw std::logic_error("the " + plate.name() + " backend gives no blow-up test hook");
      for (double *value : values)
        *value = std::nan("");
    };
    return entry;
  }

  const PlateTools &
  tools_of(const PlateModel &plate)
  {
    return PlateRegistry::instance().find(plate.name(), "Backend/Type").tools;
  }

  void
  declare_backend_parameters(const ParameterSection &backend)
  {
    const auto              &registry = PlateRegistry::instance();
    std::vector<std::string> names    = registry.names();
    names.push_back("auto");
    backend.declare("Type",
                    "fdtd",
                    ValueSpec::selection(names),
                    "Plate backend: " + registry.documentation() +
                      "; auto: the one predicted to meet Simulation/Accuracy (0.5 % if 0) "
                      "fastest for this scene (its plate, band, particles and run length; "
                      "summary.json's backend_choice gives each candidate's predicted cost "
                      "and error).");
    for (const auto &[name, entry] : registry.entries())
      if (!entry.traits.subsection.empty())
        entry.declare(backend.subsection(entry.traits.subsection));
  }

  std::unique_ptr<PlateModel>
  create_plate(const ParameterSection &backend,
               const PlateDescription &plate,
               const ModellingNeeds   &needs)
  {
    return create_plate_of_type(backend.get("Type"), backend, plate, needs);
  }

  std::unique_ptr<PlateModel>
  create_plate_of_type(const std::string      &type,
                       const ParameterSection &backend,
                       const PlateDescription &plate,
                       const ModellingNeeds   &needs)
  {
    const auto &entry = PlateRegistry::instance().find(type, backend.path("Type"));
    return entry.create(backend.subsection(entry.traits.subsection), plate, needs);
  }

  std::vector<std::string>
  deforming_backends()
  {
    std::vector<std::string> names;
    for (const auto &[name, entry] : PlateRegistry::instance().entries())
      if (entry.traits.deforms)
        names.push_back(name);
    return names;
  }

  std::vector<std::string>
  registered_backends()
  {
    return PlateRegistry::instance().names();
  }
} // namespace graindamp
