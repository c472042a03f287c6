#include "src/plate/plate_model.h"

#include "src/base/parameters.h"

#include <algorithm>
#include <cmath>

namespace graindamp
{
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
      if (!entry.subsection.empty())
        entry.declare(backend.subsection(entry.subsection));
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
    return entry.create(backend.subsection(entry.subsection), plate, needs);
  }

  std::vector<std::string>
  deforming_backends()
  {
    ParameterSet parameters;
    declare_backend_parameters(parameters.section("Backend"));
    const ParameterSection   backend = parameters.section("Backend");
    std::vector<std::string> names;
    // Only deforms() is asked of each: a 1 Hz band gives the coarsest discretisation a
    // backend that follows the band builds (every test program of the contract suite pays
    // for this at its start).
    ModellingNeeds coarsest;
    coarsest.frequency_band_Hz = 1.0;
    for (const auto &[name, entry] : PlateRegistry::instance().entries())
      if (entry.create(backend.subsection(entry.subsection), PlateDescription(), coarsest)
            ->deforms())
        names.push_back(name);
    return names;
  }

  void
  PlateModel::surface_patches(const LocatedPoints       &located,
                              const double               lead_s,
                              std::vector<SurfacePatch> &patches) const
  {
    std::vector<SurfaceState> &states = patch_states_;
    surface(located, lead_s, states);
    patches.resize(located.size());
    for (std::size_t k = 0; k < located.size(); ++k)
      {
        SurfacePatch &p = patches[k];
        p               = SurfacePatch();
        p.height_m[0] = states[k].height_m, p.height_m[1] = states[k].velocity_m_s;
        p.slope_x[0] = states[k].slope_x, p.slope_y[0] = states[k].slope_y;
        p.lead_s = lead_s;
        p.x_m = p.centre_x_m = located.point(k).x_m;
        p.y_m = p.centre_y_m = located.point(k).y_m;
      }
  }

  std::pair<std::vector<double>, std::vector<double>>
  PlateModel::picture_grid(const PlateDescription &plate) const
  {
    const double longer = std::max(plate.length_x_m, plate.length_y_m);
    auto         spread = [&](const double length) {
      const int           n = std::max(2, static_cast<int>(std::lround(60 * length / longer)) + 1);
      std::vector<double> nodes(n);
      for (int k = 0; k < n; ++k)
        nodes[k] = length * k / (n - 1);
      nodes.back() = length; // not an ulp beyond the plate, where surface_at gives -inf
      return nodes;
    };
    return {spread(plate.length_x_m), spread(plate.length_y_m)};
  }

  std::string
  PlateModel::write_surface_picture(const std::string & /*stem*/,
                                    const PlateDescription & /*plate*/) const
  {
    return "";
  }

  void
  PlateModel::surface_at(const std::vector<SurfacePoint> &points,
                         std::vector<SurfaceState>       &states) const
  {
    LocatedPoints located;
    locate(points, located);
    surface(located, 0.0, states);
  }

  void
  PlateModel::response_at(const std::vector<SurfacePoint> &points,
                          std::vector<ResponseSample>     &samples) const
  {
    LocatedPoints located;
    locate(points, located);
    response(located, samples);
  }

  PlateLoads
  PlateModel::loads_at(const std::vector<SurfacePoint> &points,
                       const std::vector<double>       &forces,
                       const LoadSource                 source) const
  {
    LocatedPoints located;
    locate(points, located);
    PlateLoads loads;
    for (std::size_t k = 0; k < points.size(); ++k)
      loads.add(located, k, forces[k], source);
    return loads;
  }
} // namespace graindamp
