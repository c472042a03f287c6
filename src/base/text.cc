#include "src/base/text.h"

#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace graindamp
{
  std::string
  format_number(const double value)
  {
    char buffer[32];
    for (int precision = 6; precision <= 17; ++precision)
      {
        std::snprintf(buffer, sizeof(buffer), "%.*g", precision, value);
        if (std::strtod(buffer, nullptr) == value || !std::isfinite(value))
          break;
      }
    return buffer;
  }

  std::string
  format_display(const double value)
  {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.6g", value);
    return buffer;
  }

  std::string
  format_estimate(const double value)
  {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.2g", value);
    return buffer;
  }

  std::string
  format_limit(const double value)
  {
    if (!std::isfinite(value) || value == 0)
      return format_display(value);
    const double scale = std::pow(10.0, std::floor(std::log10(std::abs(value))) - 5);
    return format_display(std::trunc(value / scale) * scale);
  }

  std::string
  trim(const std::string &s)
  {
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string::npos)
      return "";
    const auto last = s.find_last_not_of(" \t\r\n");
    return s.substr(first, last - first + 1);
  }

  std::vector<std::string>
  split(const std::string &s, const char separator)
  {
    std::vector<std::string> pieces;
    std::string::size_type   start = 0;
    while (true)
      {
        const auto end = s.find(separator, start);
        pieces.push_back(trim(s.substr(start, end - start)));
        if (end == std::string::npos)
          break;
        start = end + 1;
      }
    return pieces;
  }

  std::string
  shell_quote(const std::string &s)
  {
    std::string q = "'";
    for (const char c : s)
      q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  }

  void
  strip_byte_order_mark(std::string &text)
  {
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0)
      text.erase(0, 3);
  }

  bool
  parse_double(const std::string &s, double &value)
  {
    const std::string t = trim(s);
    if (t.empty())
      return false;
    char *end = nullptr;
    errno     = 0;
    value     = std::strtod(t.c_str(), &end);
    // A number below the smallest normal double (a particle's velocity of 1e-315 m/s, which
    // graindamp itself writes) is read as the nearest double: strtod flags its underflow
    // with ERANGE. An overflow (HUGE_VAL) is refused.
    const bool underflow = errno == ERANGE && std::abs(value) <= DBL_MIN;
    return (errno == 0 || underflow) && end == t.c_str() + t.size();
  }
} // namespace graindamp
