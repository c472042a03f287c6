// The eigenmodes of a discretised plate on its corner springs, K phi = omega^2 M phi, as a
// mode set that can be saved, identified and reloaded (the modal backend is built from it).
//
// A mode set holds the lowest eigenpairs of one discretisation of one plate, M-orthonormal
// (phi_i . M phi_j = delta_ij), with what identifies them: a key hashed from the plate's
// geometry, material, losses-free stiffness and springs and the discretisation's
// description. A file of another plate or discretisation (stale), or one whose bytes do not
// match its checksum (corrupt), is refused on loading. Files are written atomically: to a
// temporary name in the same folder, then renamed.
#pragma once

#include "modal/slepc_eigensolver.h"

#include "src/plate/discrete_plate.h"
#include "src/plate/plate_description.h"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace graindamp
{
  struct ModeSet
  {
    std::string         key;            // hash of plate and discretisation (16 hex digits)
    std::string         discretisation; // its description
    std::vector<double> eigenvalues_1_s2;
    Eigen::MatrixXd     shapes; // nodal values, one M-orthonormal column per mode
    // Per mode: "rigid" (a rigid-body motion, or one carried by the springs rather than by
    // bending: phi.K_b phi below half of phi.K phi) or "elastic".
    std::vector<std::string> kinds;

    int
    count() const
    {
      return static_cast<int>(eigenvalues_1_s2.size());
    }
    double
    frequency_Hz(int mode) const;
  };

  // The key of a plate's mode set on a discretisation.
  std::string
  mode_set_key(const PlateDescription &plate, const std::string &discretisation);

  // The `count` lowest modes by SLEPc (shift-and-invert below zero, so that a free plate's
  // zero modes are found). `solve` receives the solver's report (residuals, timings).
  ModeSet
  compute_plate_modes(const DiscretePlate    &plate,
                      const PlateDescription &description,
                      int                     count,
                      const std::string      &inner_solver,
                      EigenPairs             &solve);

  // The shift used: a fifth of the first free-plate eigenvalue's order of magnitude,
  // negated, (D / rho h) / (L_x L_y)^2 * 13.5^2 / 5 (13.5: Leissa's first free lambda).
  double
  mode_shift_1_s2(const PlateDescription &plate);

  // Written atomically (a file of this process renamed over `file`).
  void
  save_mode_set(const ModeSet &modes, const std::string &file);
  // Written atomically only if `file` does not exist: false, and nothing written, if it
  // does (another process stored it first).
  bool
  save_mode_set_if_absent(const ModeSet &modes, const std::string &file);
  // Throws std::runtime_error for a corrupt file or one whose key is not `expected_key`.
  ModeSet
  load_mode_set(const std::string &file, const std::string &expected_key);
} // namespace graindamp
