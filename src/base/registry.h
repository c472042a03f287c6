// Generic registries of named plugins (one per family: plate backends, contact parts, ...).
//
// A plugin registers itself with one line at the bottom of its own file; the parameter
// file chooses it by name. The list of names and descriptions becomes the documentation
// of the choosing parameter and the error message for an unknown name. A name chooses
// exactly one plugin: registering a name twice in one family is a programming error and
// stops the program with a message naming the family and the name (registration runs
// during static initialisation, where the exception ends the program with its text).
//
// Two kinds of entry, one registry behind them (NamedRegistry):
//   PluginRegistry           the plugin is built once, from its parsed subsection and the
//                            family's arguments (plate backends);
//   PreparsedPluginRegistry  the plugin's subsection is parsed once, with the scene, into
//                            a value (its coefficients); the plugin is then built from the
//                            family's arguments as often as needed (contact parts: once
//                            per pair type, long after the parameters were read).
#pragma once

#include "src/base/errors.h"

#include <cxxabi.h>

#include <any>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <utility>
#include <vector>

namespace graindamp
{
  class ParameterSection;

  // "graindamp::PlateModel" for typeid(PlateModel): the name of a family in messages.
  inline std::string
  family_name(const std::type_info &type)
  {
    int         status    = 0;
    char *const demangled = abi::__cxa_demangle(type.name(), nullptr, nullptr, &status);
    std::string name      = status == 0 && demangled ? demangled : type.name();
    std::free(demangled);
    return name;
  }

  // The entries of one family by name. Entry has at least `name` and `description`.
  template <typename EntryType>
  class NamedRegistry
  {
  public:
    using Entry = EntryType;

    explicit NamedRegistry(std::string family)
      : family_(std::move(family))
    {}

    // Adds a plugin; a name that is already registered is refused (std::logic_error).
    bool
    add(Entry entry)
    {
      const std::string name = entry.name;
      if (!entries_.emplace(name, std::move(entry)).second)
        throw std::logic_error("registry of " + family_ + ": the name '" + name +
                               "' is registered twice (each name must choose exactly one plugin)");
      return true;
    }

    // The entry called `name`; an unknown name is an input error of `parameter`.
    const Entry &
    find(const std::string &name, const std::string &parameter) const
    {
      const auto it = entries_.find(name);
      if (it == entries_.end())
        throw InputError(parameter, name, "one of " + name_list());
      return it->second;
    }

    std::vector<std::string>
    names() const
    {
      std::vector<std::string> result;
      for (const auto &[name, entry] : entries_)
        result.push_back(name);
      return result;
    }

    // "a, b or c"
    std::string
    name_list() const
    {
      std::string list;
      const auto  all = names();
      for (std::size_t i = 0; i < all.size(); ++i)
        list += (i == 0 ? "" : (i + 1 == all.size() ? " or " : ", ")) + all[i];
      return list;
    }

    // "a: description; b: description"
    std::string
    documentation() const
    {
      std::string doc;
      for (const auto &[name, entry] : entries_)
        doc += (doc.empty() ? "" : "; ") + name + ": " + entry.description;
      return doc;
    }

    const std::map<std::string, Entry> &
    entries() const
    {
      return entries_;
    }
    const std::string &
    family() const
    {
      return family_;
    }

  private:
    std::string                  family_;
    std::map<std::string, Entry> entries_;
  };

  template <typename Interface, typename... CreateArgs>
  struct PluginEntry
  {
    using Declarer = std::function<void(const ParameterSection &)>;
    using Creator =
      std::function<std::unique_ptr<Interface>(const ParameterSection &, CreateArgs...)>;

    std::string name;        // chosen with this name in the scene file
    std::string subsection;  // the plugin's own parameter subsection ("" = none)
    std::string description; // one line
    Declarer    declare;     // declares the plugin's parameters in its subsection
    Creator     create;      // builds the plugin from its parsed subsection
  };

  template <typename Interface, typename... CreateArgs>
  class PluginRegistry : public NamedRegistry<PluginEntry<Interface, CreateArgs...>>
  {
  public:
    using Declarer = typename PluginEntry<Interface, CreateArgs...>::Declarer;
    using Creator  = typename PluginEntry<Interface, CreateArgs...>::Creator;

    // The family's registry. Other instances (tests) start empty.
    static PluginRegistry &
    instance()
    {
      static PluginRegistry registry;
      return registry;
    }

    PluginRegistry()
      : NamedRegistry<PluginEntry<Interface, CreateArgs...>>(family_name(typeid(Interface)))
    {}
  };

  template <typename Interface, typename... CreateArgs>
  struct PreparsedPluginEntry
  {
    using Declarer = std::function<void(const ParameterSection &)>;
    using Parser   = std::function<std::any(const ParameterSection &)>;
    using PairParser =
      std::function<std::any(const ParameterSection &, const std::any &, const std::any &)>;
    using Creator = std::function<std::unique_ptr<Interface>(CreateArgs...)>;

    std::string name;        // chosen with this name in the scene file
    std::string subsection;  // the plugin's own parameter subsection ("" = none)
    std::string description; // one line
    Declarer    declare;     // declares the plugin's parameters in its subsection
    Parser      parse;       // reads its subsection into the plugin's coefficients
    // The coefficients of a pair of two others (contact parts: of an unlike pair of
    // species): those its subsection sets, the rest mixed from the two.
    PairParser parse_pair;
    Creator    create; // builds the plugin (the arguments carry the coefficients)
  };

  template <typename Interface, typename... CreateArgs>
  class PreparsedPluginRegistry
    : public NamedRegistry<PreparsedPluginEntry<Interface, CreateArgs...>>
  {
  public:
    static PreparsedPluginRegistry &
    instance()
    {
      static PreparsedPluginRegistry registry;
      return registry;
    }

    PreparsedPluginRegistry()
      : NamedRegistry<PreparsedPluginEntry<Interface, CreateArgs...>>(
          family_name(typeid(Interface)))
    {}
  };
} // namespace graindamp
