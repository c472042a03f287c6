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
  class InputError : public std::runtime_error
  {
  public:
    // A free-form message (used when no single parameter is at fault).
    explicit InputError(const std::string &message)
      : std::runtime_error(message)
    {}

    // "Plate/Thickness = '-1' is not accepted: expected <accepted>".
    // `where` (optional) locates the value, e.g. "scene.prm:12: ".
    InputError(const std::string &parameter,
               const std::string &value,
               const std::string &accepted,
               const std::string &where = "")
      : std::runtime_error(where + parameter + " = '" + value + "' is not accepted: expected " +
                           accepted)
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
