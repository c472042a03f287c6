#include "modal/plate_modes.h"

#include "src/base/binary_io.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace graindamp
{
  namespace
  {
    constexpr char     magic[]        = "graindamp-modes";
    constexpr uint32_t format_version = 1;

    // FNV-1a, 64 bits.
    uint64_t
    fnv1a(const char *data, const std::size_t size, uint64_t hash = 14695981039346656037ull)
    {
      for (std::size_t k = 0; k < size; ++k)
        hash = (hash ^ static_cast<unsigned char>(data[k])) * 1099511628211ull;
      return hash;
    }

    std::string
    hex(const uint64_t value)
    {
      char text[17];
      std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
      return text;
    }
  } // namespace

  double
  ModeSet::frequency_Hz(const int mode) const
  {
    return std::sqrt(std::max(0.0, eigenvalues_1_s2[mode])) / (2 * M_PI);
  }

  std::string
  mode_set_key(const PlateDescription &p, const std::string &discretisation)
  {
    // Everything K and M depend on, at full precision (the losses do not enter them).
    std::ostringstream text;
    text.precision(17);
    text << p.length_x_m << ' ' << p.length_y_m << ' ' << p.thickness_m << ' '
         << p.youngs_modulus_Pa << ' ' << p.density_kg_m3 << ' ' << p.poissons_ratio << ' '
         << p.corner_stiffness_N_m << ' ' << discretisation;
    const std::string s = text.str();
    return hex(fnv1a(s.data(), s.size()));
  }

  double
  mode_shift_1_s2(const PlateDescription &p)
  {
    const double scale = p.flexural_rigidity_N_m() / p.mass_per_area_kg_m2() /
                         std::pow(p.length_x_m * p.length_y_m, 2);
    return -scale * 13.5 * 13.5 / 5;
  }

  ModeSet
  compute_plate_modes(const DiscretePlate    &plate,
                      const PlateDescription &description,
                      const int               count,
                      const std::string      &inner_solver,
                      EigenPairs             &solve)
  {
    const DiscreteOperators o = plate.discrete_operators();
    EigenRequest            request;
    // A few more than wanted: when the last wanted mode is one of a degenerate pair (a square
    // plate's modes (m,n) and (n,m) share a frequency), the Krylov-Schur iteration may stop
    // with one member converged and return the next mode instead of its partner.
    const int wanted     = std::min<int>(count, o.mass.rows());
    request.count        = std::min<int>(wanted + std::max(3, wanted / 10), o.mass.rows());
    request.target_1_s2  = mode_shift_1_s2(description);
    request.inner_solver = inner_solver;
    solve                = lowest_eigenpairs(o.stiffness, o.mass, request);
    const int kept       = std::min(wanted, solve.converged);
    solve.eigenvalues_1_s2.resize(kept);
    solve.residuals.resize(kept);
    solve.residual_floors.resize(kept);
    solve.vectors.conservativeResize(Eigen::NoChange, kept);
    solve.requested = wanted;
    solve.converged = kept;

    ModeSet modes;
    modes.discretisation   = o.description;
    modes.key              = mode_set_key(description, o.description);
    modes.eigenvalues_1_s2 = solve.eigenvalues_1_s2;
    modes.shapes           = solve.vectors;
    const double zero      = 1e-8 * std::abs(request.target_1_s2);
    for (int m = 0; m < modes.count(); ++m)
      {
        const Eigen::VectorXd phi     = modes.shapes.col(m);
        const double          bending = phi.dot(o.bending_stiffness * phi);
        const double          total   = modes.eigenvalues_1_s2[m];
        modes.kinds.push_back(total < zero || bending < 0.5 * total ? "rigid" : "elastic");
      }
    return modes;
  }

  namespace
  {
    // The file's bytes, under a name of this process beside `file`; returns that name.
    std::string
    write_beside(const ModeSet &modes, const std::string &file)
    {
      std::ostringstream payload;
      binary::write_tag(payload, modes.key);
      binary::write_tag(payload, modes.discretisation);
      binary::write<int64_t>(payload, modes.shapes.rows());
      binary::write_vector(payload, modes.eigenvalues_1_s2);
      for (const std::string &kind : modes.kinds)
        binary::write<char>(payload, kind == "rigid" ? 'r' : 'e');
      payload.write(reinterpret_cast<const char *>(modes.shapes.data()),
                    modes.shapes.size() * sizeof(double));
      const std::string bytes = payload.str();

      const std::string temporary = file + ".tmp." + std::to_string(getpid());
      {
        std::ofstream out(temporary, std::ios::binary);
        out.write(magic, sizeof magic);
        binary::write(out, format_version);
        binary::write<uint64_t>(out, bytes.size());
        binary::write<uint64_t>(out, fnv1a(bytes.data(), bytes.size()));
        out.write(bytes.data(), bytes.size());
        if (!out)
          throw std::runtime_error("mode set: cannot write " + temporary);
      }
      return temporary;
    }
  } // namespace

  void
  save_mode_set(const ModeSet &modes, const std::string &file)
  {
    std::filesystem::rename(write_beside(modes, file), file);
  }

  bool
  save_mode_set_if_absent(const ModeSet &modes, const std::string &file)
  {
    // link() creates `file` only if no file of that name exists, atomically: of processes
    // that store the same key at once, exactly one succeeds.
    const std::string temporary = write_beside(modes, file);
    const bool        stored    = ::link(temporary.c_str(), file.c_str()) == 0;
    const int         error     = errno;
    std::filesystem::remove(temporary);
    if (!stored && error != EEXIST)
      throw std::runtime_error("mode set: cannot store " + file + ": " + std::strerror(error));
    return stored;
  }

  ModeSet
  load_mode_set(const std::string &file, const std::string &expected_key)
  {
    std::ifstream in(file, std::ios::binary);
    char          head[sizeof magic];
    in.read(head, sizeof head);
    if (!in || std::string(head, sizeof head) != std::string(magic, sizeof magic) ||
        binary::read<uint32_t>(in) != format_version)
      throw std::runtime_error("mode set " + file + ": not a graindamp mode set of version " +
                               std::to_string(format_version));
    const auto  size     = binary::read<uint64_t>(in);
    const auto  checksum = binary::read<uint64_t>(in);
    std::string bytes(size < (1ull << 36) ? size : 0, '\0');
    in.read(bytes.data(), bytes.size());
    if (!in || bytes.size() != size || fnv1a(bytes.data(), bytes.size()) != checksum)
      throw std::runtime_error("mode set " + file + ": corrupt (its checksum does not match)");
    std::istringstream payload(bytes);
    ModeSet            modes;
    modes.key = expected_key;
    binary::expect_tag(payload, expected_key); // a stale file names another key
    const auto discretisation_size = binary::read<std::size_t>(payload);
    modes.discretisation.resize(discretisation_size);
    payload.read(modes.discretisation.data(), discretisation_size);
    const auto rows = binary::read<int64_t>(payload);
    binary::read_vector(payload, modes.eigenvalues_1_s2);
    for (int m = 0; m < modes.count(); ++m)
      modes.kinds.push_back(binary::read<char>(payload) == 'r' ? "rigid" : "elastic");
    modes.shapes.resize(rows, modes.count());
    payload.read(reinterpret_cast<char *>(modes.shapes.data()),
                 modes.shapes.size() * sizeof(double));
    if (!payload)
      throw std::runtime_error("mode set " + file + ": corrupt (ends early)");
    return modes;
  }
} // namespace graindamp
