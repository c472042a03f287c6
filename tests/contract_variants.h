// The variants the plate contract runs (tests/test_plate_contract.cc): every deforming
// backend of the registry by its name, fem_mindlin, the `fem` backend with the
// Reissner-Mindlin theory, and modal_nodal_fields, `modal` reading its shapes through the
// basis's nodal fields (modal/entry_shapes.h), which pass the same contract.
#pragma once

#include "src/plate/plate_registry.h"

#include <map>
#include <string>
#include <vector>

namespace graindamp::testing
{
  // A variant beyond the registry's backends: the backend it runs and its extra settings.
  struct ContractVariant
  {
    std::string              backend;
    std::vector<std::string> settings;
  };

  // fem_mindlin's theory on cells of 50 mm (the contract's checks are invariants, which hold
  // on any mesh; the automatic one, for the edges' boundary layer, would make the suite's
  // runs four times longer).
  inline const std::map<std::string, ContractVariant> &
  extra_variants()
  {
    static const std::map<std::string, ContractVariant> variants = {
      {"fem_mindlin", {"fem", {"Backend/FEM/Theory=mindlin", "Backend/FEM/Cell size=0.05"}}},
      {"modal_nodal_fields", {"modal", {"Backend/Modal/Shape evaluation=nodal fields"}}}};
    return variants;
  }

  inline std::vector<std::string>
  contract_variants()
  {
    std::vector<std::string> variants = deforming_backends();
    for (const auto &[name, variant] : extra_variants())
      variants.push_back(name);
    return variants;
  }

  inline std::string
  variant_backend(const std::string &variant)
  {
    const auto extra = extra_variants().find(variant);
    return extra == extra_variants().end() ? variant : extra->second.backend;
  }

  // The scene settings of a variant: its backend, and a variant's own.
  inline std::vector<std::string>
  variant_settings(const std::string &variant)
  {
    std::vector<std::string> settings = {"Backend/Type=" + variant_backend(variant)};
    const auto               extra    = extra_variants().find(variant);
    if (extra != extra_variants().end())
      settings.insert(settings.end(), extra->second.settings.begin(), extra->second.settings.end());
    return settings;
  }

  // The settings as command-line options.
  inline std::string
  variant_options(const std::string &variant)
  {
    std::string options;
    for (const std::string &setting : variant_settings(variant))
      options += " --set \"" + setting + "\"";
    return options + " ";
  }
} // namespace graindamp::testing
