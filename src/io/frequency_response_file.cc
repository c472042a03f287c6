#include "src/io/frequency_response_file.h"

#include "src/base/errors.h"
#include "src/base/text.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace graindamp
{
  namespace
  {
    constexpr double standard_gravity = 9.80665; // m/s^2 per g

    std::string
    lower(std::string s)
    {
      std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) {
        return std::tolower(c);
      });
      return s;
    }

    bool
    ends_with(const std::string &s, const std::string &tail)
    {
      return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
    }

    // A header field or a value of the file's numbers: finite.
    bool
    parse_number(const std::string &text, double &value)
    {
      return parse_double(text, value) && std::isfinite(value);
    }

    // ------------------------------------------------------------------------ CSV

    struct Table
    {
      std::vector<std::string>         names;
      std::vector<std::vector<double>> columns;
      int
      find(const std::string &name) const
      {
        const auto it = std::find(names.begin(), names.end(), name);
        return it == names.end() ? -1 : static_cast<int>(it - names.begin());
      }
    };

    Table
    read_table(const std::string &path, const std::string &parameter)
    {
      std::ifstream in(path);
      if (!in)
        throw InputError(parameter, path, "a readable file");
      Table       t;
      std::string line;
      if (!std::getline(in, line))
        throw InputError(parameter, path, "a CSV file with a header line (it is empty)");
      strip_byte_order_mark(line);
      std::stringstream header(line);
      for (std::string name; std::getline(header, name, ',');)
        t.names.push_back(trim(name));
      t.columns.resize(t.names.size());
      for (int row = 2; std::getline(in, line); ++row)
        {
          if (trim(line).empty())
            continue;
          std::stringstream cells(line);
          std::size_t       k = 0;
          for (std::string cell; std::getline(cells, cell, ','); ++k)
            {
              double v;
              // Infinities are read (graindamp writes -inf dB for a magnitude of 0); each
              // column's own check refuses them where they cannot be.
              if (k >= t.names.size() || !parse_double(cell, v) || std::isnan(v))
                throw InputError(parameter,
                                 path,
                                 "a CSV table of numbers (not NaN) under its header (line " +
                                   std::to_string(row) + ", column " + std::to_string(k + 1) +
                                   " is '" + excerpt(trim(cell)) + "')");
              t.columns[k].push_back(v);
            }
          if (k != t.names.size())
            throw InputError(parameter,
                             path,
                             "a CSV table with " + std::to_string(t.names.size()) +
                               " values on each line (line " + std::to_string(row) + " has " +
                               std::to_string(k) + ")");
        }
      return t;
    }

    void
    check_frequencies(const std::vector<double> &f,
                      const std::string         &path,
                      const std::string         &parameter)
    {
      if (f.size() < 3)
        throw InputError(parameter, path, "at least 3 frequencies");
      for (std::size_t k = 0; k < f.size(); ++k)
        if (!(f[k] >= 0 && std::isfinite(f[k])) || (k > 0 && !(f[k] > f[k - 1])))
          throw InputError(parameter,
                           path,
                           "finite frequencies that are >= 0 and increase (entry " +
                             std::to_string(k + 1) + " is " + format_display(f[k]) + " Hz)");
    }

    // The magnitude column of curve `name` and its factor to (m/s^2)/N, or -1.
    int
    magnitude_column(const Table &t, const std::string &name, double &factor)
    {
      for (const auto &[suffix, f] :
           {std::pair{"_mag_m_s2_N", 1.0}, {"_mag_g_N", standard_gravity}})
        if (const int k = t.find(name + suffix); k >= 0)
          {
            factor = f;
            return k;
          }
      return -1;
    }
  } // namespace

  std::vector<FrequencyResponse>
  read_frequency_response_csv(const std::string &path, const std::string &parameter)
  {
    const Table t     = read_table(path, parameter);
    const int   f_col = t.find("frequency_Hz");
    const int   force = t.find("force_mag_N_s");
    if (f_col < 0)
      throw InputError(parameter, path, "a CSV table with a frequency_Hz column");
    check_frequencies(t.columns[f_col], path, parameter);
    // The curves' names, in the order of their first column; every column must be known.
    std::vector<std::string> names;
    for (std::size_t k = 0; k < t.names.size(); ++k)
      {
        const std::string &c = t.names[k];
        // An ensemble's coherence columns go with its curves, and are not curves.
        if (static_cast<int>(k) == f_col || static_cast<int>(k) == force ||
            ends_with(c, "_coherence"))
          continue;
        std::string name;
        for (const char *suffix : {"_dB", "_mag_m_s2_N", "_mag_g_N", "_phase_rad", "_phase_deg"})
          if (ends_with(c, suffix))
            name = c.substr(0, c.size() - std::string(suffix).size());
        if (name.empty())
          throw InputError(parameter,
                           path,
                           "columns frequency_Hz, force_mag_N_s and NAME_dB, NAME_mag_m_s2_N, "
                           "NAME_mag_g_N, NAME_phase_rad or NAME_phase_deg (column '" +
                             excerpt(c) +
                             "' is none of these; magnitudes in other units are not read)");
        if (std::find(names.begin(), names.end(), name) == names.end())
          names.push_back(name);
      }
    if (names.empty())
      throw InputError(parameter, path, "at least one curve column (NAME_dB or NAME_mag_m_s2_N)");
    std::vector<FrequencyResponse> curves;
    for (const std::string &name : names)
      {
        FrequencyResponse c;
        c.name         = name;
        c.frequency_Hz = t.columns[f_col];
        if (force >= 0)
          c.force_N_s = t.columns[force];
        for (std::size_t k = 0; k < c.force_N_s.size(); ++k)
          if (!(c.force_N_s[k] >= 0 && std::isfinite(c.force_N_s[k])))
            throw InputError(parameter,
                             path,
                             "finite force_mag_N_s values of 0 or more (entry " +
                               std::to_string(k + 1) + " is " + format_display(c.force_N_s[k]) +
                               ")");
        double    factor = 1;
        const int mag = magnitude_column(t, name, factor), db = t.find(name + "_dB");
        const int rad = t.find(name + "_phase_rad"), deg = t.find(name + "_phase_deg");
        if (mag < 0 && db < 0)
          throw InputError(parameter,
                           path,
                           "a magnitude column for curve '" + excerpt(name) + "' (" +
                             excerpt(name) + "_dB or " + excerpt(name) + "_mag_m_s2_N)");
        c.has_phase = rad >= 0 || deg >= 0;
        for (std::size_t k = 0; k < c.frequency_Hz.size(); ++k)
          {
            const double m =
              mag >= 0 ? factor * t.columns[mag][k] : std::pow(10, t.columns[db][k] / 20);
            const double phase = rad >= 0 ? t.columns[rad][k] :
                                 deg >= 0 ? t.columns[deg][k] / 180 * M_PI :
                                            0;
            // -inf dB is a magnitude of 0; finite numbers can still give an infinite one:
            // 10^(7000 / 20), or 1e308 g.
            if (!(m >= 0 && std::isfinite(m)) || !std::isfinite(phase))
              throw InputError(parameter,
                               path,
                               "finite magnitudes of 0 or more and finite phases (curve '" +
                                 excerpt(name) + "', entry " + std::to_string(k + 1) + " is " +
                                 format_display(m) + " (m/s^2)/N at " + format_display(phase) +
                                 " rad)");
            c.accelerance.push_back(std::polar(m, phase));
          }
        curves.push_back(std::move(c));
      }
    return curves;
  }

  // ------------------------------------------------------------------------- UFF58

  namespace
  {
    // Records 8 to 10: an axis's specific data type and its units label.
    struct Uff58Axis
    {
      int         kind = 0;
      std::string units;
    };

    struct Uff58Header
    {
      std::string id1;
      int         function_type = 0, response_node = 0, response_direction = 0;
      int         ordinate_type = 0, points = 0, even = 0;
      double      x0 = 0, dx = 0;
      Uff58Axis   abscissa, numerator, denominator;
      bool
      complex() const
      {
        return ordinate_type == 5 || ordinate_type == 6;
      }
    };

    // Fixed-width fields of a record line: the characters [from, from + width).
    std::string
    field(const std::string &line, const std::size_t from, const std::size_t width)
    {
      return from < line.size() ? line.substr(from, width) : "";
    }

    // An integer field, 0 if it is none; held to int's range (a 10-wide field can hold
    // 5555555555, whose conversion to int is undefined: found by the libFuzzer target), so
    // that the header's checks name the value.
    int
    int_field(const std::string &line, std::size_t from, std::size_t width)
    {
      double v = 0;
      if (!parse_number(field(line, from, width), v))
        return 0;
      const double largest = std::numeric_limits<int>::max(); // and -largest: abs() holds
      return static_cast<int>(std::clamp(v, -largest, largest));
    }

    Uff58Axis
    read_axis(const std::string &line)
    {
      return {int_field(line, 0, 10), field(line, 46, 21)}; // I10 3I5, 1X A20, 1X A20
    }

    // Records 1 to 11 from line `start` on.
    Uff58Header
    read_header(const std::vector<std::string> &lines, const std::size_t start)
    {
      Uff58Header h;
      h.id1                 = trim(lines[start]);
      const std::string &r6 = lines[start + 5];
      h.function_type       = int_field(r6, 0, 5);
      h.response_node       = int_field(r6, 41, 10); // I5 I10 I5 I10, 1X A10, I10 I4, ...
      h.response_direction  = int_field(r6, 51, 4);
      const std::string &r7 = lines[start + 6];
      h.ordinate_type       = int_field(r7, 0, 10);
      h.points              = int_field(r7, 10, 10);
      h.even                = int_field(r7, 20, 10);
      parse_number(field(r7, 30, 13), h.x0);
      parse_number(field(r7, 43, 13), h.dx);
      h.abscissa    = read_axis(lines[start + 7]);
      h.numerator   = read_axis(lines[start + 8]);
      h.denominator = read_axis(lines[start + 9]);
      return h;
    }

    // An axis of the kind `kind` (or 0, unknown) in `units` (or none, read as SI).
    void
    require_axis(const Uff58Axis   &axis,
                 const int          kind,
                 const std::string &units,
                 const std::string &name,
                 const std::string &description,
                 const std::string &where)
    {
      if (axis.kind != kind && axis.kind != 0)
        throw InputError("UFF58 " + name, std::to_string(axis.kind), description, where);
      if (const std::string u = lower(trim(axis.units)); !u.empty() && u != lower(units))
        throw InputError("UFF58 " + name + " units", axis.units, units, where);
    }

    // A frequency response's header, or a refusal naming what it is not.
    void
    check_header(const Uff58Header &h, const std::string &where)
    {
      require_axis(h.abscissa, 18, "Hz", "abscissa", "a frequency (18)", where);
      require_axis(h.denominator, 13, "N", "denominator", "an excitation force (13)", where);
      if (h.ordinate_type != 2 && h.ordinate_type != 4 && !h.complex())
        throw InputError("UFF58 ordinate data type",
                         std::to_string(h.ordinate_type),
                         "2 or 4 (real) or 5 or 6 (complex)",
                         where);
      if (h.points < 3 || (h.even == 1 && !(h.dx > 0)))
        throw InputError("UFF58 data",
                         std::to_string(h.points) + " points",
                         "at least 3 points on increasing frequencies",
                         where);
    }

    // The numerator's factor to an acceleration in m/s^2 at omega (i omega for a
    // velocity, -omega^2 for a displacement), or refuses the kind or the units.
    std::complex<double>
    to_accelerance(const Uff58Header &h, const double omega, const std::string &where)
    {
      const std::string units     = lower(trim(h.numerator.units));
      double            scale     = 1;
      auto              units_are = [&](std::initializer_list<const char *> accepted) {
        if (units.empty())
          return true;
        for (const char *a : accepted)
          if (units == a)
            return true;
        return false;
      };
      switch (h.numerator.kind)
        {
          case 12:
            if (units == "g" || units == "g/n")
              scale = standard_gravity;
            else if (!units_are({"m/s^2", "m/s2", "m/s**2", "m/s^2/n", "(m/s^2)/n", "m/s2/n"}))
              break;
            return scale;
          case 11:
            if (!units_are({"m/s", "m/s/n", "(m/s)/n"}))
              break;
            return {0, omega};
          case 8:
            if (!units_are({"m", "m/n"}))
              break;
            return -omega * omega;
          default:
            throw InputError(
              "UFF58 ordinate",
              std::to_string(h.numerator.kind),
              "an acceleration (12), velocity (11) or displacement (8) over a force (13)",
              where);
        }
      throw InputError(
        "UFF58 ordinate units",
        h.numerator.units,
        "m/s^2 or g for an acceleration, m/s for a velocity, m for a displacement, or empty (SI)",
        where);
    }

    // Record 12's fields per point: uneven spacing puts each point's frequency first.
    std::size_t
    values_per_point(const Uff58Header &h)
    {
      return (h.complex() ? 2 : 1) + (h.even == 1 ? 0 : 1);
    }

    // Record 12: the values in fixed-width fields from line j up to the closing -1 (j is
    // left there): 13 characters in single precision, 20 in double; a point's frequency,
    // with uneven spacing, is always 13 wide.
    std::vector<double>
    read_values(const std::vector<std::string> &lines,
                std::size_t                    &j,
                const Uff58Header              &h,
                const std::string              &path,
                const std::string              &parameter)
    {
      const std::size_t        width = (h.ordinate_type == 2 || h.ordinate_type == 5) ? 13 : 20;
      std::vector<std::size_t> widths(h.complex() ? 2 : 1, width);
      if (h.even != 1)
        widths.insert(widths.begin(), 13);
      std::vector<double> values;
      for (; j < lines.size() && trim(lines[j]) != "-1"; ++j)
        for (std::size_t from = 0; from < lines[j].size();)
          {
            const std::size_t w    = widths[values.size() % widths.size()];
            const std::string cell = field(lines[j], from, w);
            from += w;
            if (trim(cell).empty())
              continue;
            double v;
            if (!parse_number(cell, v))
              throw InputError(parameter,
                               path,
                               "numbers in the data of a UFF58 dataset (line " +
                                 std::to_string(j + 1) + " has '" + excerpt(trim(cell)) + "')");
            values.push_back(v);
          }
      return values;
    }

    // Finite numbers can still give an infinite accelerance: a displacement times omega^2.
    void
    check_accelerances(const FrequencyResponse &c,
                       const std::string       &path,
                       const std::string       &parameter,
                       const std::size_t        line)
    {
      for (std::size_t k = 0; k < c.accelerance.size(); ++k)
        if (!std::isfinite(c.accelerance[k].real()) || !std::isfinite(c.accelerance[k].imag()))
          throw InputError(parameter,
                           path,
                           "finite accelerances in the UFF58 dataset at line " +
                             std::to_string(line) + " (entry " + std::to_string(k + 1) + ", at " +
                             format_display(c.frequency_Hz[k]) + " Hz, is not)");
    }

    // The accelerance of a checked dataset, named by ID line 1 or its response node and
    // direction.
    FrequencyResponse
    curve_of(const Uff58Header &h, const std::vector<double> &values, const std::string &where)
    {
      const std::size_t per_point = values_per_point(h);
      FrequencyResponse c;
      c.has_phase = h.complex();
      c.name      = !h.id1.empty() && lower(h.id1) != "none" && lower(h.id1) != "nan" ?
                      h.id1 :
                      std::to_string(h.response_node) + ":" + (h.response_direction < 0 ? "-" : "+") +
                   "XYZ"[std::clamp(std::abs(h.response_direction) - 1, 0, 2)];
      for (int p = 0; p < h.points; ++p)
        {
          const double              *v = values.data() + per_point * p;
          const double               f = h.even == 1 ? h.x0 + p * h.dx : v[0];
          const double              *y = v + (h.even == 1 ? 0 : 1);
          const std::complex<double> value =
            h.complex() ? std::complex<double>(y[0], y[1]) : std::complex<double>(y[0], 0);
          c.frequency_Hz.push_back(f);
          c.accelerance.push_back(value * to_accelerance(h, 2 * M_PI * f, where));
        }
      return c;
    }
  } // namespace

  std::vector<FrequencyResponse>
  read_uff58(const std::string &path, const std::string &parameter)
  {
    std::ifstream in(path);
    if (!in)
      throw InputError(parameter, path, "a readable file");
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
      lines.push_back(line.substr(0, line.find_last_not_of("\r") + 1));
    if (!lines.empty())
      strip_byte_order_mark(lines[0]);
    std::vector<FrequencyResponse> curves;
    int                            skipped = 0;
    for (std::size_t k = 0; k + 1 < lines.size(); ++k)
      {
        if (trim(lines[k]) != "-1")
          continue;
        const std::string kind = trim(lines[k + 1]);
        if (kind.rfind("58b", 0) == 0)
          throw InputError(parameter,
                           path,
                           "ASCII datasets 58 (the one at line " + std::to_string(k + 2) +
                             " is binary, 58b: export it as ASCII)");
        if (kind != "58")
          continue;
        const std::size_t start = k + 2; // records 1 to 11 on the next 11 lines
        const std::string where = path + ":" + std::to_string(start + 1) + ": ";
        if (start + 11 > lines.size())
          throw InputError(parameter,
                           path,
                           "complete UFF58 datasets (the one at line " + std::to_string(k + 1) +
                             " is cut short)");
        const Uff58Header h = read_header(lines, start);
        if (h.function_type != 4)
          {
            ++skipped; // a time record or a spectrum: not a frequency response
            continue;
          }
        check_header(h, where);
        std::size_t               j      = start + 11;
        const std::vector<double> values = read_values(lines, j, h, path, parameter);
        if (values.size() != values_per_point(h) * static_cast<std::size_t>(h.points))
          throw InputError(parameter,
                           path,
                           std::to_string(h.points) + " data points in the UFF58 dataset at line " +
                             std::to_string(k + 1) + " (it has " + std::to_string(values.size()) +
                             " values for " + std::to_string(values_per_point(h)) + " per point)");
        FrequencyResponse c = curve_of(h, values, where);
        check_frequencies(c.frequency_Hz, path, parameter);
        check_accelerances(c, path, parameter, k + 1);
        curves.push_back(std::move(c));
        k = j;
      }
    if (curves.empty())
      throw InputError(parameter,
                       path,
                       "a UFF58 file with a frequency response function (function type 4)" +
                         std::string(skipped > 0 ? " (its " + std::to_string(skipped) +
                                                     " datasets 58 are of other function types)" :
                                                   " (no dataset 58 found)"));
    return curves;
  }

  std::vector<FrequencyResponse>
  read_frequency_responses(const std::string &path, const std::string &parameter)
  {
    if (std::filesystem::is_directory(path))
      {
        const std::string file = path + "/accelerance.csv";
        if (!std::filesystem::exists(file))
          throw InputError(
            parameter,
            path,
            "a results folder with an accelerance.csv (a run with an applied excitation)");
        return read_frequency_response_csv(file, parameter);
      }
    const std::string extension = lower(std::filesystem::path(path).extension().string());
    if (extension == ".uff" || extension == ".unv" || extension == ".uf")
      return read_uff58(path, parameter);
    if (!std::filesystem::exists(path))
      throw InputError(parameter,
                       path,
                       "an existing results folder, CSV file or UFF58 file (.uff, .unv)");
    return read_frequency_response_csv(path, parameter);
  }

} // namespace graindamp
