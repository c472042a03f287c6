// Mutations of a text file for the readers' fuzz test (tests/test_fuzz_readers.cc): one to
// three of truncation, bit flips, byte insertions (random, or a token of the readers'
// grammars) and deletions, a number replaced by an extreme (1e308, 1e-308, -0, 1e400, NaN,
// inf, ...), an empty file, a UTF-8 byte order mark, CRLF line ends, a 1 MB line, a line
// duplicated, removed or swapped, a CSV column removed or duplicated. Deterministic: the same
// seed gives the same inputs. Each mutation describes itself, so that a failure names it.
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace graindamp::testing
{
  class Mutator
  {
  public:
    explicit Mutator(const std::uint64_t seed)
      : random_(seed)
    {}

    // `text` mutated; `description` receives what was done, in order.
    std::string
    mutate(std::string text, std::string &description)
    {
      description.clear();
      const int count = 1 + static_cast<int>(below(3));
      for (int k = 0; k < count; ++k)
        description += (k == 0 ? "" : "; ") + mutate_once(text);
      return text;
    }

  private:
    static constexpr std::size_t long_line_bytes = 1 << 20;

    std::size_t
    below(const std::size_t n)
    {
      return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(random_);
    }

    template <typename T>
    const T &
    one_of(const std::vector<T> &options)
    {
      return options[below(options.size())];
    }

    // Long lines are rare (one mutation in 40): each costs a megabyte written and read.
    std::string
    mutate_once(std::string &text)
    {
      const std::size_t kind = below(400);
      if (kind < 10)
        return long_line(text);
      switch (kind % 16)
        {
          case 0:
            return truncate(text);
          case 1:
            return flip_bits(text);
          case 2:
            return insert_bytes(text);
          case 3:
          case 4:
            return insert_token(text);
          case 5:
            return delete_bytes(text);
          case 6:
          case 7:
          case 8:
            return replace_number(text);
          case 9:
            text.clear();
            return "emptied";
          case 10:
            text.insert(0, "\xEF\xBB\xBF");
            return "UTF-8 byte order mark";
          case 11:
            return crlf(text);
          case 12:
            return duplicate_line(text);
          case 13:
            return delete_line(text);
          case 14:
            return swap_lines(text);
          default:
            return change_column(text);
        }
    }

    std::string
    truncate(std::string &text)
    {
      const std::size_t at = below(text.size() + 1);
      text.resize(at);
      return "truncated at " + std::to_string(at);
    }

    std::string
    flip_bits(std::string &text)
    {
      if (text.empty())
        return "no bit to flip";
      std::string what = "bits flipped at";
      for (std::size_t n = 1 + below(4); n > 0; --n)
        {
          const std::size_t at = below(text.size());
          text[at]             = static_cast<char>(text[at] ^ (1 << below(8)));
          what += " " + std::to_string(at);
        }
      return what;
    }

    std::string
    insert_bytes(std::string &text)
    {
      const std::size_t at = below(text.size() + 1);
      std::string       bytes(1 + below(8), '\0');
      for (char &c : bytes)
        c = static_cast<char>(below(256));
      text.insert(at, bytes);
      return std::to_string(bytes.size()) + " random bytes inserted at " + std::to_string(at);
    }

    std::string
    insert_token(std::string &text)
    {
      static const std::vector<std::string> tokens = {",",
                                                      "=",
                                                      "set ",
                                                      "subsection ",
                                                      "end\n",
                                                      "{",
                                                      "}",
                                                      "[",
                                                      "]",
                                                      "\"",
                                                      ":",
                                                      "\\\n",
                                                      "\\",
                                                      "#",
                                                      "\n",
                                                      "\t",
                                                      "\r",
                                                      "-1\n",
                                                      "    -1\n    58\n",
                                                      ";",
                                                      "\"value\": ",
                                                      "x_m",
                                                      "time_s",
                                                      "frequency_Hz",
                                                      "_dB",
                                                      "\xC3\xA9",
                                                      "\xE6\x97\xA5",
                                                      std::string(1, '\0'),
                                                      "center",
                                                      "lattice",
                                                      "random",
                                                      "e999",
                                                      "_20"};
      const std::size_t                     at     = below(text.size() + 1);
      const std::string                    &token  = one_of(tokens);
      text.insert(at, token);
      return "token '" + token + "' inserted at " + std::to_string(at);
    }

    std::string
    delete_bytes(std::string &text)
    {
      const std::size_t at = below(text.size() + 1), n = 1 + below(16);
      text.erase(at, n);
      return std::to_string(n) + " bytes deleted at " + std::to_string(at);
    }

    // The start and length of every number in the text.
    static std::vector<std::pair<std::size_t, std::size_t>>
    numbers_in(const std::string &text)
    {
      std::vector<std::pair<std::size_t, std::size_t>> found;
      auto                                             is_part = [](const char c) {
        return (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '-' || c == '+';
      };
      for (std::size_t k = 0; k < text.size();)
        {
          if (!(text[k] >= '0' && text[k] <= '9'))
            {
              ++k;
              continue;
            }
          std::size_t start = k;
          if (start > 0 && (text[start - 1] == '-' || text[start - 1] == '.'))
            --start;
          std::size_t end = k;
          while (end < text.size() && is_part(text[end]))
            ++end;
          found.emplace_back(start, end - start);
          k = end;
        }
      return found;
    }

    std::string
    replace_number(std::string &text)
    {
      static const std::vector<std::string> extremes = {"1e308",
                                                        "-1e308",
                                                        "1.7976931348623157e308",
                                                        "1e-308",
                                                        "-1e-308",
                                                        "4.9e-324",
                                                        "1e-320",
                                                        "-0",
                                                        "-0.0",
                                                        "1e400",
                                                        "-1e400",
                                                        "nan",
                                                        "NaN",
                                                        "-nan",
                                                        "inf",
                                                        "-inf",
                                                        "Infinity",
                                                        "0",
                                                        "-1",
                                                        "1e-300",
                                                        "1e300",
                                                        "0x1p3",
                                                        "2147483648",
                                                        "-2147483649",
                                                        "9223372036854775808",
                                                        "99999999999999999999",
                                                        "1e9",
                                                        "1e-9",
                                                        "3",
                                                        "1.5",
                                                        ""};
      const auto                            numbers  = numbers_in(text);
      if (numbers.empty())
        return "no number to replace";
      const auto [at, length]     = one_of(numbers);
      const std::string &extreme  = one_of(extremes);
      const std::string  original = text.substr(at, length);
      text.replace(at, length, extreme);
      return "number '" + original + "' at " + std::to_string(at) + " replaced by '" + extreme +
             "'";
    }

    std::string
    crlf(std::string &text)
    {
      std::string out;
      for (const char c : text)
        out += c == '\n' ? std::string("\r\n") : std::string(1, c);
      text = out;
      return "CRLF line ends";
    }

    // The lines of the text, each with its '\n' (the last may have none).
    static std::vector<std::string>
    lines_of(const std::string &text)
    {
      std::vector<std::string> lines;
      std::size_t              start = 0;
      while (start < text.size())
        {
          const std::size_t end = text.find('\n', start);
          if (end == std::string::npos)
            {
              lines.push_back(text.substr(start));
              break;
            }
          lines.push_back(text.substr(start, end - start + 1));
          start = end + 1;
        }
      return lines;
    }

    static std::string
    joined(const std::vector<std::string> &lines)
    {
      std::string text;
      for (const auto &l : lines)
        text += l;
      return text;
    }

    std::string
    duplicate_line(std::string &text)
    {
      auto lines = lines_of(text);
      if (lines.empty())
        return "no line to duplicate";
      const std::size_t from = below(lines.size()), to = below(lines.size() + 1);
      lines.insert(lines.begin() + to, lines[from]);
      text = joined(lines);
      return "line " + std::to_string(from + 1) + " repeated before line " + std::to_string(to + 1);
    }

    std::string
    delete_line(std::string &text)
    {
      auto lines = lines_of(text);
      if (lines.empty())
        return "no line to delete";
      const std::size_t at = below(lines.size());
      lines.erase(lines.begin() + at);
      text = joined(lines);
      return "line " + std::to_string(at + 1) + " deleted";
    }

    std::string
    swap_lines(std::string &text)
    {
      auto lines = lines_of(text);
      if (lines.size() < 2)
        return "no lines to swap";
      const std::size_t a = below(lines.size()), b = below(lines.size());
      std::swap(lines[a], lines[b]);
      text = joined(lines);
      return "lines " + std::to_string(a + 1) + " and " + std::to_string(b + 1) + " swapped";
    }

    // A CSV column (its field on every line) removed or repeated beside itself.
    std::string
    change_column(std::string &text)
    {
      auto lines = lines_of(text);
      if (lines.empty())
        return "no column to change";
      const std::size_t column = below(1 + std::count(lines[0].begin(), lines[0].end(), ','));
      const bool        remove = below(2) == 0;
      for (auto &line : lines)
        {
          const bool newline = !line.empty() && line.back() == '\n';
          auto       fields  = fields_of(newline ? line.substr(0, line.size() - 1) : line);
          if (column >= fields.size())
            continue;
          if (remove)
            fields.erase(fields.begin() + column);
          else
            fields.insert(fields.begin() + column, fields[column]);
          line.clear();
          for (std::size_t k = 0; k < fields.size(); ++k)
            line += (k == 0 ? "" : ",") + fields[k];
          line += newline ? "\n" : "";
        }
      text = joined(lines);
      return "column " + std::to_string(column + 1) + (remove ? " removed" : " repeated");
    }

    static std::vector<std::string>
    fields_of(const std::string &line)
    {
      std::vector<std::string> fields;
      std::size_t              start = 0;
      for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos;
           start = comma + 1)
        fields.push_back(line.substr(start, comma - start));
      fields.push_back(line.substr(start));
      return fields;
    }

    // A 1 MB line at a line boundary: one character repeated (a JSON scene's brackets nest a
    // million deep), digits, a parameter's value, or a comment.
    std::string
    long_line(std::string &text)
    {
      static const std::vector<std::string> kinds = {
        "a", "9", "[", "{\"a\":", ",", "1,", "#", " ", "\xC3\xA9"};
      const std::string &unit = one_of(kinds);
      std::string        line;
      line.reserve(long_line_bytes + 16);
      if (below(3) == 0)
        line = "set Count = ";
      while (line.size() < long_line_bytes)
        line += unit;
      line += "\n";
      auto              lines = lines_of(text);
      const std::size_t at    = below(lines.size() + 1);
      lines.insert(lines.begin() + at, line);
      text = joined(lines);
      return "a 1 MB line of '" + unit + "' before line " + std::to_string(at + 1);
    }

    std::mt19937_64 random_;
  };
} // namespace graindamp::testing
