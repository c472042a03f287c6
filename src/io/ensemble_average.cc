#include "src/io/ensemble_average.h"

#include "src/io/spectra.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace graindamp
{
  double
  percentile(std::vector<double> values, const double p)
  {
    // A member without a level at a bin (no force there: A / F is not finite) has none.
    values.erase(std::remove_if(values.begin(),
                                values.end(),
                                [](const double v) { return !std::isfinite(v); }),
                 values.end());
    if (values.empty())
      return NAN;
    std::sort(values.begin(), values.end());
    const double      rank = (static_cast<double>(values.size()) - 1) * p / 100;
    const std::size_t low  = static_cast<std::size_t>(std::floor(rank));
    const std::size_t high = std::min(low + 1, values.size() - 1);
    return values[low] + (rank - static_cast<double>(low)) * (values[high] - values[low]);
  }

  namespace
  {
    void
    check_alike(const std::vector<const MemberSpectra *> &members)
    {
      if (members.empty())
        throw std::invalid_argument("an ensemble average of no members");
      const MemberSpectra &first = *members.front();
      for (const MemberSpectra *m : members)
        {
          bool alike = m->frequency_Hz == first.frequency_Hz &&
                       m->force_N_s.size() == first.frequency_Hz.size() &&
                       m->acceleration_m_s.size() == first.acceleration_m_s.size();
          for (const auto &a : m->acceleration_m_s)
            alike = alike && a.size() == first.frequency_Hz.size();
          if (!alike)
            throw std::invalid_argument("members with other frequency bins or sensors: their "
                                        "scenes differ in more than Particles/Seed");
        }
    }
  } // namespace

  EnsembleAccelerance
  average_members(const std::vector<const MemberSpectra *> &members,
                  const std::vector<double>                &percentiles)
  {
    check_alike(members);
    const std::size_t bins    = members.front()->frequency_Hz.size(),
                      sensors = members.front()->acceleration_m_s.size();
    const double        n     = static_cast<double>(members.size());
    EnsembleAccelerance e;
    e.frequency_Hz = members.front()->frequency_Hz;
    e.percentiles  = percentiles;
    e.force_rms_N_s.assign(bins, 0.0);
    e.h1.assign(sensors, std::vector<std::complex<double>>(bins));
    e.coherence.assign(sensors, std::vector<double>(bins));
    e.spread_dB.assign(sensors,
                       std::vector<std::vector<double>>(percentiles.size(),
                                                        std::vector<double>(bins)));
    std::vector<double> levels(members.size());
    for (std::size_t k = 0; k < bins; ++k)
      {
        double force_power = 0; // sum_m |F_m|^2
        for (const MemberSpectra *m : members)
          force_power += std::norm(m->force_N_s[k]);
        e.force_rms_N_s[k] = std::sqrt(force_power / n);
        for (std::size_t s = 0; s < sensors; ++s)
          {
            std::complex<double> cross              = 0; // sum_m conj(F_m) A_m
            double               acceleration_power = 0;
            for (std::size_t j = 0; j < members.size(); ++j)
              {
                const std::complex<double> f = members[j]->force_N_s[k],
                                           a = members[j]->acceleration_m_s[s][k];
                cross += std::conj(f) * a;
                acceleration_power += std::norm(a);
                levels[j] = decibels(a / f);
              }
            e.h1[s][k] = cross / force_power;
            // 0/0 (a bin where no member moves) counts as incoherent.
            const double denominator = force_power * acceleration_power;
            e.coherence[s][k] =
              denominator > 0 ? std::min(1.0, std::norm(cross) / denominator) : 0.0;
            for (std::size_t p = 0; p < percentiles.size(); ++p)
              e.spread_dB[s][p][k] = percentile(levels, percentiles[p]);
          }
      }
    return e;
  }

  void
  write_ensemble_accelerance(const std::string              &path,
                             const EnsembleAccelerance      &e,
                             const std::vector<std::string> &names)
  {
    std::ofstream out(path);
    if (!out)
      throw std::runtime_error("cannot write " + path);
    auto put = [&out](const double x, const char separator) {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%.10g%c", x, separator);
      out << buffer;
    };
    auto percentile_name = [](const double p) {
      char buffer[16];
      std::snprintf(buffer, sizeof buffer, "_p%02.0f_dB", p);
      return std::string(buffer);
    };
    out << "frequency_Hz";
    for (const auto &name : names)
      out << ',' << name << "_mag_m_s2_N," << name << "_dB," << name << "_phase_rad";
    for (const auto &name : names)
      {
        out << ',' << name << "_coherence";
        for (const double p : e.percentiles)
          out << ',' << name << percentile_name(p);
      }
    out << ",force_mag_N_s\n"; // the members' RMS |F|: which bins a comparison can trust
    for (std::size_t k = 0; k < e.frequency_Hz.size(); ++k)
      {
        put(e.frequency_Hz[k], ',');
        for (std::size_t s = 0; s < names.size(); ++s)
          {
            put(std::abs(e.h1[s][k]), ',');
            put(decibels(e.h1[s][k]), ',');
            put(std::arg(e.h1[s][k]), ',');
          }
        for (std::size_t s = 0; s < names.size(); ++s)
          {
            put(e.coherence[s][k], ',');
            for (std::size_t p = 0; p < e.percentiles.size(); ++p)
              put(e.spread_dB[s][p][k], ',');
          }
        put(e.force_rms_N_s[k], '\n');
      }
  }
} // namespace graindamp
