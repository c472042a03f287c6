// What an input a reader accepts or refuses must satisfy, for the readers' fuzz tests (the
// deterministic one in tests/test_fuzz_readers.cc and the libFuzzer targets here): each
// function returns "" when it holds, otherwise what is wrong.
//
//   - an accepted scene holds finite numbers only, and the quantities the time steps divide
//     by (the plate's flexural rigidity and mass per area, a particle's mass) are above 0;
//   - accepted curves have at least 3 finite frequencies >= 0 that increase, a finite
//     accelerance at each, and a finite force spectrum >= 0 at each or none;
//   - a refusal is an InputError that names its parameter (or the file) and says what is
//     expected.
#pragma once

#include "src/base/errors.h"
#include "src/base/text.h"
#include "src/coupling/scene.h"
#include "src/io/spectral_metrics.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace graindamp::testing
{
  inline std::string
  first_not_finite(const std::vector<std::pair<std::string, double>> &numbers)
  {
    for (const auto &[name, value] : numbers)
      if (!std::isfinite(value))
        return name + " = " + format_number(value) + " is not finite";
    return "";
  }

  // The excitation's numbers are finite, and its impulse from t = 0 is what its force can
  // give from t = 0 (at most the peak force times the time): the force acts from t = 0 only.
  inline std::string
  problem_with_excitation(const Excitation &e)
  {
    const double end = e.end_time_s(), early = 1e-6 * end;
    if (std::string problem =
          first_not_finite({{"excitation peak force", e.peak_force_N()},
                            {"excitation duration", e.duration_s()},
                            {"excitation position x", e.position().x_m},
                            {"excitation position y", e.position().y_m},
                            {"excitation end time", end},
                            {"excitation force at half its end", e.force_N(0.5 * end)},
                            {"excitation impulse", e.impulse_N_s(end)},
                            {"excitation mean force", e.average_force_N(0, end + 1)}});
        !problem.empty())
      return problem;
    for (const double t : {early, end})
      if (!(std::abs(e.impulse_N_s(t)) <= std::abs(e.peak_force_N()) * t * (1 + 1e-9)))
        return "the excitation's impulse over [0, " + format_number(t) + "] s is " +
               format_number(e.impulse_N_s(t)) + " N s, more than its peak force " +
               format_number(e.peak_force_N()) + " N can give";
    return "";
  }

  inline std::string
  problem_with(const Scene &s)
  {
    const PlateDescription                     &p       = s.plate;
    const ParticleParameters                   &q       = s.particles;
    const ContainerGeometry                    &c       = s.container;
    std::vector<std::pair<std::string, double>> numbers = {
      {"Plate/Length x", p.length_x_m},
      {"Plate/Length y", p.length_y_m},
      {"Plate/Thickness", p.thickness_m},
      {"Plate/Young's modulus", p.youngs_modulus_Pa},
      {"Plate/Density", p.density_kg_m3},
      {"Plate/Poisson's ratio", p.poissons_ratio},
      {"Plate/Mass damping", p.mass_damping_1_s},
      {"Plate/Stiffness damping", p.stiffness_damping_s},
      {"Plate/Corner spring stiffness", p.corner_stiffness_N_m},
      {"Plate/Corner spring damping", p.corner_damping_N_s_m},
      {"the plate's flexural rigidity", p.flexural_rigidity_N_m()},
      {"the plate's mass", p.mass_kg()},
      {"Particles/Radius", q.radius_m},
      {"Particles/Density", q.density_kg_m3},
      {"Particles/Young's modulus", q.youngs_modulus_Pa},
      {"Particles/Shear modulus", q.shear_modulus_Pa},
      {"Particles/Poisson's ratio", q.poissons_ratio},
      {"Particles/Lattice spacing", q.lattice_spacing_m},
      {"Particles/Lattice jitter", q.lattice_jitter},
      {"a particle's mass", q.mass_kg()},
      {"a particle's moment of inertia", q.moment_of_inertia_kg_m2()},
      {"Container/Height", c.height_m},
      {"the container's x_min", c.x_min_m},
      {"the container's x_max", c.x_max_m},
      {"the container's y_min", c.y_min_m},
      {"the container's y_max", c.y_max_m},
      {"Simulation/End time", s.simulation.end_time_s},
      {"Simulation/Settling time", s.simulation.settling_time_s},
      {"Simulation/Time step", s.simulation.time_step_s},
      {"Simulation/Gravity", s.simulation.gravity_m_s2},
      {"Simulation/Settling damping", s.simulation.settling_damping_1_s},
      {"Simulation/Frequency band", s.simulation.frequency_band_Hz},
      {"Output/Particle interval", s.output.particle_interval_s},
      {"Output/Sample interval", s.output.sample_interval_s},
      {"Output/Maximum frequency", s.output.maximum_frequency_Hz},
      {"Output/Exponential window", s.output.exponential_window_s}};
    for (const Sensor &sensor : s.sensors)
      {
        numbers.emplace_back("sensor " + sensor.name + " x", sensor.position.x_m);
        numbers.emplace_back("sensor " + sensor.name + " y", sensor.position.y_m);
      }
    if (std::string problem = first_not_finite(numbers); !problem.empty())
      return problem;
    if (!(p.flexural_rigidity_N_m() > 0) || !(p.mass_per_area_kg_m2() > 0))
      return "the plate's flexural rigidity or mass per area is 0";
    if (!(q.mass_kg() > 0))
      return "a particle's mass is 0";
    return problem_with_excitation(s.excitation);
  }

  inline std::string
  problem_with(const std::vector<FrequencyResponse> &curves)
  {
    if (curves.empty())
      return "no curve accepted";
    for (const FrequencyResponse &c : curves)
      {
        const std::size_t n     = c.frequency_Hz.size();
        const std::string curve = "curve '" + c.name + "': ";
        if (c.name.empty())
          return "a curve without a name";
        if (n < 3 || c.accelerance.size() != n || (!c.force_N_s.empty() && c.force_N_s.size() != n))
          return curve + "sizes " + std::to_string(n) + ", " +
                 std::to_string(c.accelerance.size()) + ", " + std::to_string(c.force_N_s.size());
        for (std::size_t k = 0; k < n; ++k)
          {
            const std::string entry = curve + "entry " + std::to_string(k + 1) + ": ";
            if (!std::isfinite(c.frequency_Hz[k]) || c.frequency_Hz[k] < 0 ||
                (k > 0 && !(c.frequency_Hz[k] > c.frequency_Hz[k - 1])))
              return entry + "frequency " + format_number(c.frequency_Hz[k]);
            if (!std::isfinite(c.accelerance[k].real()) || !std::isfinite(c.accelerance[k].imag()))
              return entry + "accelerance not finite";
            if (!c.force_N_s.empty() && !(std::isfinite(c.force_N_s[k]) && c.force_N_s[k] >= 0))
              return entry + "force " + format_number(c.force_N_s[k]);
          }
      }
    return "";
  }

  inline std::string
  problem_with(const InputError &e)
  {
    const std::string message = e.what();
    if (e.parameter().empty())
      return "a refusal that names no parameter: " + message;
    if (message.find("expected ") == std::string::npos)
      return "a refusal that does not say what is expected: " + message;
    return "";
  }
} // namespace graindamp::testing
