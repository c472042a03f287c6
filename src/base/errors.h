// Errors that carry the exit status of the command-line program.
//
//   InputError  -> exit status 2: the scene or the command line asks for something
//                  graindamp does not accept. The message names the parameter, the
//                  value given and what is accepted.
//   BlowUpError -> exit status 3: the simulation became non-finite or unbounded;
//                  the results recorded until then are written before exiting.
#pragma once

#include <stdexcept>
#include <string>

namespace graindamp
{
  // Text from the input as a message shows it: control characters as \xNN (a NUL would end
  // the message where its C string ends, a carriage return would overwrite it), newlines
  // kept if asked.
  inline std::string
  printable(const std::string &text, const bool keep_newlines = false)
  {
    static const char hex[] = "0123456789abcdef";
    std::string       out;
    for (const char c : text)
      {
        const auto u = static_cast<unsigned char>(c);
        if ((u < 0x20 && c != '\t' && !(keep_newlines && c == '\n')) || u == 0x7f)
          out += std::string("\\x") + hex[u >> 4] + hex[u & 15];
        else
          out += c;
      }
    return out;
  }

  // The same, cut after `longest` bytes (at a character's start) with the length given: a
  // value of a megabyte is not echoed whole.
  inline std::string
  excerpt(const std::string &text, const std::size_t longest = 200)
  {
    if (text.size() <= longest)
      return printable(text);
    std::size_t cut = longest;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80)
      --cut;
    return printable(text.substr(0, cut)) + "... (" + std::to_string(text.size()) + " bytes)";
  }

  class InputError : public std::runtime_error
  {
  public:
    // A free-form message (used when no single parameter is at fault).
    explicit InputError(const std::string &message)
      : std::runtime_error(message)
    {}

    // "Plate/Thickness = '-1' is not accepted: expected <accepted>".
    // `where` (optional) locates the value, e.g. "scene.prm:12: ". Each part is shown
    // printable, the parameter and the value cut to an excerpt; an `accepted` that quotes
    // the input should quote an excerpt().
    InputError(const std::string &parameter,
               const std::string &value,
               const std::string &accepted,
               const std::string &where = "")
      : std::runtime_error(printable(where) + excerpt(parameter) + " = '" + excerpt(value) +
                           "' is not accepted: expected " + printable(accepted, true))
      , parameter_(parameter)
    {}

    const std::string &
    parameter() const
    {
      return parameter_;
    }

  private:
    std::string parameter_;
  };

  class BlowUpError : public std::runtime_error
  {
  public:
    explicit BlowUpError(const std::string &message)
      : std::runtime_error(message)
    {}
  };
} // namespace graindamp
