// The variants the plate contract runs (tests/test_plate_contract.cc): every deforming
// backend of the registry by its name, and fem_mindlin, the `fem` backend with the
// Reissner-Mindlin theory, which passes the same contract.
#pragma once

#include "src/plate/plate_registry.h"

#include <string>
#include <vector>

namespace graindamp::testing
{
  inline std::vector<std::string>
  contract_variants()
  {
    std::vector<std::string> variants = deforming_backends();
    variants.push_back("fem_mindlin");
    return variants;
  }

  // The scene settings of a variant: its backend, and for fem_mindlin its theory on cells
  // of 50 mm (the contract's checks are invariants, which hold on any mesh; the automatic
  // one, for the edges' boundary layer, would make the suite's runs four times longer).
  inline std::vector<std::string>
  variant_settings(const std::string &variant)
  {
    if (variant == "fem_mindlin")
      return {"Backend/Type=fem", "Backend/FEM/Theory=mindlin", "Backend/FEM/Cell size=0.05"};
    return {"Backend/Type=" + variant};
  }

  inline std::string
  variant_backend(const std::string &variant)
  {
    return variant == "fem_mindlin" ? "fem" : variant;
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
