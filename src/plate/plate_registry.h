// The registry of plate backends: one entry per backend, given by one registration at the
// bottom of the backend's own folder, with everything the rest of the program asks of it:
//   traits      what the backend is (its name, parameter subsection, whether it deforms,
//               the energy balance it closes to), read by its plates too (PlateModel::traits);
//   declare, create  its parameters and its plate, built from its subsection of `Backend`;
//   forecast    its predicted cost and error for a scene (`Backend/Type = auto`'s
//               candidates, src/coupling/backend_choice.h); empty: not a candidate;
//   tools       what the program reads of a built plate of the backend beside the physics of
//               PlateModel: the run's cost estimate, the surface picture, the round-off the
//               contract suite scales its tolerances by, and the blow-up test hook.
//
// A backend's registration, e.g. fdtd/fdtd_registration.cc:
//   PlateEntry fdtd_entry()
//   {
//     PlateEntry entry = plate_entry<FdtdPlate>();   // traits, declare, create
//     entry.forecast   = forecast_fdtd;
//     entry.tools.picture_grid = tool_of<FdtdPlate>(&FdtdPlate::picture_grid);
//     ...
//     return entry;
//   }
//   GRAINDAMP_REGISTER_PLATE(fdtd_entry)
#pragma once

#include "src/base/registry.h"
#include "src/plate/plate_forecast.h"
#include "src/plate/plate_model.h"

#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace graindamp
{
  class ParameterSection;

  // The nodes of a picture of the surface (x and y increasing, m).
  using PictureGrid = std::pair<std::vector<double>, std::vector<double>>;

  // Functions of a built plate of the entry's backend (each given a PlateModel of that type).
  struct PlateTools
  {
    // About the wall time of one plate step (s) with P points read and loaded, from the
    // plate's size and the backend's cost model: for the estimate before a long run only.
    std::function<double(const PlateModel &, std::size_t points)> step_cost_estimate_s;
    // About the largest memory (bytes) the plate adds during the run with P points read and
    // loaded beyond what it holds once prepared (a cache that grows with the points).
    std::function<double(const PlateModel &, std::size_t points)> memory_estimate_B;
    // The relative rounding by which the plate reads its surface and takes its loads
    // (2^-53 in double): the contract suite's round-off tolerances scale with it.
    std::function<double(const PlateModel &)> unit_round_off;
    // The nodes of the sampled surface picture (src/io/vtk_series.h); by default 61 along
    // the longer side and as many, at about the same spacing, along the other.
    std::function<PictureGrid(const PlateModel &, const PlateDescription &)> picture_grid;
    // A picture of the surface on the backend's own mesh, written to `stem` plus its
    // format's extension, which it returns: the mid-surface in the plane z = 0 with the
    // point arrays w_m and v_m_s. Empty: the sampled picture on picture_grid's nodes.
    std::function<std::string(const PlateModel &, const std::string &, const PlateDescription &)>
      write_surface_picture;
    // Test hook: makes the state non-finite, so that the detection of a blow-up is tested on
    // every backend, unconditionally stable ones too (GRAINDAMP_TEST_BLOW_UP_AT_STEP). By
    // default every value of the plate's state_values() becomes NaN.
    std::function<void(PlateModel &)> make_state_non_finite;
  };

  struct PlateEntry
  {
    using Declarer   = std::function<void(const ParameterSection &)>;
    using Creator    = std::function<std::unique_ptr<PlateModel>(const ParameterSection &,
                                                              const PlateDescription &,
                                                              const ModellingNeeds &)>;
    using Forecaster = std::function<
      PlateForecast(const ParameterSection &, const PlateDescription &, const ModellingNeeds &)>;

    PlateTraits traits;
    std::string name;        // = traits.name: the registry's key
    std::string description; // = traits.description
    Declarer    declare;
    Creator     create;
    Forecaster  forecast;
    PlateTools  tools;

    // A setting of the backend's parameters that models the plate otherwise (fem's
    // Theory = mindlin): Backend/Type = auto tries it where the scene leaves `parameter` unset
    // and no candidate meets the target on the plate's default model
    // (src/coupling/backend_choice.h).
    struct ModelAlternative
    {
      std::string parameter; // its path: "Backend/FEM/Theory"
      std::string value;
    };
    std::vector<ModelAlternative> model_alternatives;
  };

  class PlateRegistry : public NamedRegistry<PlateEntry>
  {
  public:
    static PlateRegistry &
    instance()
    {
      static PlateRegistry registry;
      return registry;
    }
    PlateRegistry()
      : NamedRegistry<PlateEntry>("graindamp::PlateModel")
    {}
  };

  // The entry of a backend class: its traits (Plate::traits()), its parameters
  // (Plate::declare_parameters, if it has any) and its constructor (own subsection, plate,
  // needs), with the default tools.
  PlateEntry
  plate_entry_with_defaults(PlateTraits traits);
  template <typename Plate, typename = void>
  struct DeclaresParameters : std::false_type
  {};
  template <typename Plate>
  struct DeclaresParameters<Plate, std::void_t<decltype(&Plate::declare_parameters)>>
    : std::true_type
  {};
  template <typename Plate>
  PlateEntry
  plate_entry()
  {
    PlateEntry entry = plate_entry_with_defaults(Plate::traits());
    if constexpr (DeclaresParameters<Plate>::value)
      entry.declare = &Plate::declare_parameters;
    else
      entry.declare = [](const ParameterSection &) {};
    entry.create = [](const ParameterSection &own,
                      const PlateDescription &plate,
                      const ModellingNeeds   &needs) -> std::unique_ptr<PlateModel> {
      return std::make_unique<Plate>(own, plate, needs);
    };
    return entry;
  }

  // A member function of the backend class as a tool on any PlateModel of that type.
  template <typename Plate, typename Result, typename... Args>
  std::function<Result(const PlateModel &, Args...)>
  tool_of(Result (Plate::*member)(Args...) const)
  {
    return [member](const PlateModel &plate, Args... args) {
      return (dynamic_cast<const Plate &>(plate).*member)(args...);
    };
  }
  template <typename Plate>
  std::function<void(PlateModel &)>
  tool_of(void (Plate::*member)())
  {
    return [member](PlateModel &plate) { (dynamic_cast<Plate &>(plate).*member)(); };
  }

  // The tools of the backend that built `plate`.
  const PlateTools &
  tools_of(const PlateModel &plate);

  void
  declare_backend_parameters(const ParameterSection &backend_section);
  std::unique_ptr<PlateModel>
  create_plate(const ParameterSection &backend_section,
               const PlateDescription &plate,
               const ModellingNeeds   &needs);
  // The backend `type` (not "auto": src/coupling/backend_choice.h resolves that).
  std::unique_ptr<PlateModel>
  create_plate_of_type(const std::string      &type,
                       const ParameterSection &backend_section,
                       const PlateDescription &plate,
                       const ModellingNeeds   &needs);
  // The names of the registered backends whose surface deforms (the contract suite's list).
  std::vector<std::string>
  deforming_backends();
  // The names of every registered backend.
  std::vector<std::string>
  registered_backends();
} // namespace graindamp

// One line at the bottom of a backend's registration file, with the function that gives its
// entry: GRAINDAMP_REGISTER_PLATE(fdtd_entry), or plate_entry<Plate> for a backend with the
// default tools.
#define GRAINDAMP_REGISTER_PLATE(entry_function) \
  GRAINDAMP_REGISTER_PLATE_AS(entry_function, __COUNTER__)
#define GRAINDAMP_REGISTER_PLATE_AS(entry_function, counter) \
  GRAINDAMP_REGISTER_PLATE_NAMED(entry_function, counter)
#define GRAINDAMP_REGISTER_PLATE_NAMED(entry_function, counter)     \
  namespace                                                         \
  {                                                                 \
    const bool plate_registered_##counter =                         \
      ::graindamp::PlateRegistry::instance().add(entry_function()); \
  }
