// Small text helpers shared by the scene reader, the CSV readers and the messages.
#pragma once

#include <string>
#include <vector>

namespace graindamp
{
  // Shortest form that reads back to the same double ("0.5", "1e-06").
  std::string
  format_number(double value);
  // Six significant digits, for messages ("0.204", "1.01078e-05").
  std::string
  format_display(double value);
  // Two significant digits, for an estimate's figure ("3", "0.84").
  std::string
  format_estimate(double value);
  // Six significant digits rounded towards zero: a limit shown this way is never exceeded
  // by a user who types it back in.
  std::string
  format_limit(double value);
  // Strips spaces and tabs at both ends.
  std::string
  trim(const std::string &s);
  // Splits at every `separator`; pieces are trimmed.
  std::vector<std::string>
  split(const std::string &s, char separator);
  // The string in single quotes for a POSIX shell.
  std::string
  shell_quote(const std::string &s);
  // Removes a UTF-8 byte order mark (EF BB BF) at the start of `text`, as editors and
  // spreadsheets write one before the first line of a file.
  void
  strip_byte_order_mark(std::string &text);
  // Parses the whole string as a double; false if it is not one.
  bool
  parse_double(const std::string &s, double &value);
} // namespace graindamp
