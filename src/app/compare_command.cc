#include "src/app/compare_command.h"

#include "src/app/cli.h"
#include "src/app/results_writer.h"
#include "src/base/errors.h"
#include "src/base/json_writer.h"
#include "src/io/frequency_response_file.h"

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace graindamp
{
  namespace
  {
    // The last component of a path, a trailing slash ignored.
    std::string
    base_name(std::string path)
    {
      while (path.size() > 1 && path.back() == '/')
        path.pop_back();
      return std::filesystem::path(path).filename().string();
    }

    std::string
    names_of(const std::vector<FrequencyResponse> &curves)
    {
      std::string names;
      for (const auto &c : curves)
        names += (names.empty() ? "" : ", ") + c.name;
      return names;
    }

    // The curve called `name`, or (name empty) `fallback`'s namesake, or the only one.
    const FrequencyResponse &
    pick(const std::vector<FrequencyResponse> &curves,
         const std::string                    &name,
         const std::string                    &fallback,
         const std::string                    &option)
    {
      for (const auto &c : curves)
        if (c.name == (name.empty() ? fallback : name))
          return c;
      if (name.empty() && (curves.size() == 1 || fallback.empty()))
        return curves.front();
      throw InputError(option,
                       name.empty() ? fallback : name,
                       "one of the curves " + names_of(curves));
    }

    // The results folder's Simulation/Frequency band, or 0 when it has no summary.json.
    double
    band_of(const std::string &folder)
    {
      const std::string file = folder + "/summary.json";
      if (!std::filesystem::exists(file))
        return 0;
      boost::property_tree::ptree tree;
      try
        {
          boost::property_tree::read_json(file, tree);
          return tree.get<double>("frequency_band_Hz", 0);
        }
      catch (const std::exception &)
        {
          return 0;
        }
    }

    ComparisonSettings
    settings_for(const CompareOptions &o, const FrequencyResponse &reference)
    {
      ComparisonSettings s;
      if (o.band.empty())
        {
          const double band = band_of(o.reference);
          s.high_Hz         = band > 0 ? band : reference.frequency_Hz.back();
          return s;
        }
      const auto        colon = o.band.find(':');
      char             *end   = nullptr;
      const std::string low   = colon == std::string::npos ? "" : o.band.substr(0, colon);
      const std::string high  = colon == std::string::npos ? o.band : o.band.substr(colon + 1);
      if (!low.empty())
        {
          s.low_Hz = std::strtod(low.c_str(), &end);
          if (*end != '\0')
            s.low_Hz = -1;
        }
      s.high_Hz = std::strtod(high.c_str(), &end);
      if (*end != '\0' || high.empty() || !(s.low_Hz >= 0) || !(s.high_Hz > s.low_Hz))
        throw InputError("--band", o.band, "HIGH or LOW:HIGH in Hz, 0 <= LOW < HIGH");
      return s;
    }

    void
    write_json(const std::string       &file,
               const CompareOptions    &o,
               const FrequencyResponse &reference,
               const FrequencyResponse &other,
               const CurveComparison   &c)
    {
      std::ofstream out(file);
      JsonWriter    json(out);
      json.begin_object();
      json.field("reference", o.reference).field("reference_curve", reference.name);
      json.field("other", o.other).field("other_curve", other.name);
      json.field("band_low_Hz", c.low_Hz).field("band_high_Hz", c.high_Hz);
      json.field("db_rms", c.db_rms).field("bins", c.bins);
      json.field("worst_peak_frequency_error", c.worst_frequency_error);
      json.field("worst_peak_level_difference_dB", c.worst_level_difference_dB);
      json.field("unmatched_peaks", c.unmatched_peaks);
      json.key("peaks").begin_array();
      for (const PeakPair &p : c.peaks)
        {
          json.begin_object();
          json.field("reference_frequency_Hz", p.reference.frequency_Hz);
          json.field("reference_level_dB", p.reference.level_dB);
          json.field("other_frequency_Hz", p.other.frequency_Hz);
          json.field("other_level_dB", p.other.level_dB);
          json.field("frequency_error", p.frequency_error);
          json.field("level_difference_dB", p.level_difference_dB);
          json.end_object();
        }
      json.end_array();
      json.field("note",
                 "dB RMS over the reference's bins in the band where |F| > 0.1 max |F| (every "
                 "bin of a curve without a force spectrum), the other read at the same "
                 "frequencies (linear in log f and dB); peaks at least 3 dB prominent (the "
                 "other's 0.5 dB), refined by a parabola in dB, paired within 5 %");
      json.end_object();
      out << "\n";
    }

    void
    write_csv(const std::string       &file,
              const FrequencyResponse &reference,
              const FrequencyResponse &other)
    {
      std::ofstream out(file);
      out << "frequency_Hz,reference_dB,other_dB,difference_dB\n";
      out.precision(10);
      for (std::size_t k = 0; k < reference.frequency_Hz.size(); ++k)
        {
          const double f = reference.frequency_Hz[k], a = level_dB_at(reference, f),
                       b = level_dB_at(other, f);
          if (f <= 0 || std::isnan(b))
            continue;
          out << f << ',' << a << ',' << b << ',' << b - a << '\n';
        }
    }

    void
    print(const CurveComparison   &c,
          const FrequencyResponse &reference,
          const FrequencyResponse &other)
    {
      std::printf("%s against %s: %.3f dB RMS over %d bins in [%g, %g] Hz\n",
                  other.name.c_str(),
                  reference.name.c_str(),
                  c.db_rms,
                  c.bins,
                  c.low_Hz,
                  c.high_Hz);
      std::printf("  peak Hz (reference)  dB      peak Hz (other)  dB      frequency   level\n");
      for (const PeakPair &p : c.peaks)
        if (std::isnan(p.other.frequency_Hz))
          std::printf("  %12.2f %9.2f      (none within 5 %%)\n",
                      p.reference.frequency_Hz,
                      p.reference.level_dB);
        else
          std::printf("  %12.2f %9.2f  %12.2f %9.2f  %+9.3f %%  %+6.2f dB\n",
                      p.reference.frequency_Hz,
                      p.reference.level_dB,
                      p.other.frequency_Hz,
                      p.other.level_dB,
                      100 * p.frequency_error,
                      p.level_difference_dB);
    }
  } // namespace

  int
  run_compare_command(const CompareOptions &o)
  {
    if (o.reference.empty() || o.other.empty())
      throw InputError("RESULT_DIR OTHER",
                       o.reference + " " + o.other,
                       "a results folder and a results folder, CSV or UFF58 file after 'compare'");
    if (!std::filesystem::is_directory(o.reference))
      throw InputError("RESULT_DIR", o.reference, "a results folder (with accelerance.csv)");
    const auto               ours      = read_frequency_responses(o.reference, "RESULT_DIR");
    const auto               theirs    = read_frequency_responses(o.other, "OTHER");
    const FrequencyResponse &reference = pick(ours, o.sensor, "", "--sensor");
    const FrequencyResponse &other     = pick(theirs, o.curve, reference.name, "--curve");
    const ComparisonSettings s         = settings_for(o, reference);
    const CurveComparison    c         = compare_curves(reference, other, s);
    if (c.bins == 0)
      throw InputError("--band",
                       o.band.empty() ? std::to_string(s.high_Hz) : o.band,
                       "a band where both curves have data (the other's frequencies span " +
                         std::to_string(other.frequency_Hz.front()) + " to " +
                         std::to_string(other.frequency_Hz.back()) + " Hz)");
    const std::string folder = o.output.empty() ? o.reference + "/comparison" : o.output;
    create_output_folder(folder);
    write_json(folder + "/comparison.json", o, reference, other, c);
    write_csv(folder + "/comparison.csv", reference, other);
    print(c, reference, other);
    if (o.plots)
      run_plot_script("plot_comparison.py",
                      folder,
                      other.name + " (" + base_name(o.other) + ") against " + reference.name +
                        " (" + base_name(o.reference) + ")");
    std::cerr << "graindamp: comparison in " << folder << "\n";
    return 0;
  }
} // namespace graindamp
