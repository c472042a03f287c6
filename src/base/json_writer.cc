#include "src/base/json_writer.h"

#include "src/base/text.h"

#include <cmath>
#include <cstdio>

namespace graindamp
{
  std::string
  json_escape(const std::string &text)
  {
    std::string out = "\"";
    for (const char c : text)
      switch (c)
        {
          case '"':
            out += "\\\"";
            break;
          case '\\':
            out += "\\\\";
            break;
          case '\n':
            out += "\\n";
            break;
          case '\t':
            out += "\\t";
            break;
          case '\r':
            out += "\\r";
            break;
          default:
            if (static_cast<unsigned char>(c) < 0x20)
              {
                char buffer[8];
                std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
                out += buffer;
              }
            else
              out += c;
        }
    return out + "\"";
  }

  JsonWriter::JsonWriter(std::ostream &out)
    : out_(out)
  {}

  void
  JsonWriter::newline()
  {
    out_ << '\n' << std::string(2 * first_in_level_.size(), ' ');
  }

  void
  JsonWriter::before_value()
  {
    if (after_key_)
      {
        after_key_ = false;
        return;
      }
    if (!first_in_level_.empty())
      {
        if (!first_in_level_.back())
          out_ << ',';
        first_in_level_.back() = false;
        newline();
      }
  }

  JsonWriter &
  JsonWriter::begin_object()
  {
    before_value();
    out_ << '{';
    first_in_level_.push_back(true);
    return *this;
  }

  JsonWriter &
  JsonWriter::end_object()
  {
    const bool empty = first_in_level_.back();
    first_in_level_.pop_back();
    if (!empty)
      newline();
    out_ << '}';
    if (first_in_level_.empty())
      out_ << '\n';
    return *this;
  }

  JsonWriter &
  JsonWriter::begin_array()
  {
    before_value();
    out_ << '[';
    first_in_level_.push_back(true);
    return *this;
  }

  JsonWriter &
  JsonWriter::end_array()
  {
    const bool empty = first_in_level_.back();
    first_in_level_.pop_back();
    if (!empty)
      newline();
    out_ << ']';
    return *this;
  }

  JsonWriter &
  JsonWriter::key(const std::string &name)
  {
    before_value();
    out_ << json_escape(name) << ": ";
    after_key_ = true;
    return *this;
  }

  JsonWriter &
  JsonWriter::value(const std::string &text)
  {
    before_value();
    out_ << json_escape(text);
    return *this;
  }

  JsonWriter &
  JsonWriter::value(const char *text)
  {
    return value(std::string(text));
  }

  JsonWriter &
  JsonWriter::value(const double number)
  {
    before_value();
    if (std::isfinite(number))
      out_ << format_number(number);
    else
      out_ << "null";
    return *this;
  }

  JsonWriter &
  JsonWriter::value(const long number)
  {
    before_value();
    out_ << number;
    return *this;
  }

  JsonWriter &
  JsonWriter::value(const bool flag)
  {
    before_value();
    out_ << (flag ? "true" : "false");
    return *this;
  }

  JsonWriter &
  JsonWriter::null()
  {
    before_value();
    out_ << "null";
    return *this;
  }
} // namespace graindamp
