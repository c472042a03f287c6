// A small streaming JSON writer for summary.json and the validation reports.
//
//   JsonWriter json(out);
//   json.begin_object();
//   json.key("backend").value("fdtd");
//   json.key("energy").begin_object(); ... json.end_object();
//   json.end_object();
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace graindamp
{
  class JsonWriter
  {
  public:
    explicit JsonWriter(std::ostream &out);

    JsonWriter &
    begin_object();
    JsonWriter &
    end_object();
    JsonWriter &
    begin_array();
    JsonWriter &
    end_array();
    JsonWriter &
    key(const std::string &name);
    JsonWriter &
    value(const std::string &text);
    JsonWriter &
    value(const char *text);
    JsonWriter &
    value(double number); // non-finite numbers are written as null
    JsonWriter &
    value(long number);
    JsonWriter &
    value(int number)
    {
      return value(static_cast<long>(number));
    }
    JsonWriter &
    value(unsigned long number)
    {
      return value(static_cast<long>(number));
    }
    JsonWriter &
    value(bool flag);
    JsonWriter &
    null();
    // key(name).value(v) in one call.
    template <typename T>
    JsonWriter &
    field(const std::string &name, const T &v)
    {
      key(name);
      return value(v);
    }

  private:
    void
    before_value();
    void
    newline();

    std::ostream     &out_;
    std::vector<bool> first_in_level_; // per open container: no element written yet
    bool              after_key_ = false;
  };

  std::string
  json_escape(const std::string &text);
} // namespace graindamp
