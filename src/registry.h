// A generic registry of named plugins (one per family: plate backends, contact laws, ...).
//
// A plugin registers itself with one line at the bottom of its own file; the parameter
// file chooses it by name. The list of names and descriptions becomes the documentation
// of the choosing parameter and the error message for an unknown name.
#pragma once

#include "src/errors.h"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace graindamp
{
  class ParameterSection;

  template <typename Interface, typename... CreateArgs>
  class PluginRegistry
  {
  public:
    using Declarer = std::function<void(const ParameterSection &)>;
    using Creator =
      std::function<std::unique_ptr<Interface>(const ParameterSection &, CreateArgs...)>;

    struct Entry
    {
      std::string name;        // chosen with this name in the scene file
      std::string subsection;  // the plugin's own parameter subsection ("" = none)
      std::string description; // one line
      Declarer    declare;     // declares the plugin's parameters in its subsection
      Creator     create;      // builds the plugin from its parsed subsection
    };

    static PluginRegistry &instance()
    {
      static PluginRegistry registry;
      return registry;
    }

    bool add(Entry entry)
    {
      const std::string name = entry.name;
      entries_.emplace(name, std::move(entry));
      return true;
    }

    // The entry called `name`; an unknown name is an input error of `parameter`.
    const Entry &find(const std::string &name, const std::string &parameter) const
    {
      const auto it = entries_.find(name);
      if (it == entries_.end())
        throw InputError(parameter, name, "one of " + name_list());
      return it->second;
    }

    std::vector<std::string> names() const
    {
      std::vector<std::string> result;
      for (const auto &[name, entry] : entries_)
        result.push_back(name);
      return result;
    }

    // "a, b or c"
    std::string name_list() const
    {
      std::string list;
      const auto  all = names();
      for (std::size_t i = 0; i < all.size(); ++i)
        list += (i == 0 ? "" : (i + 1 == all.size() ? " or " : ", ")) + all[i];
      return list;
    }

    // "a: description; b: description"
    std::string documentation() const
    {
      std::string doc;
      for (const auto &[name, entry] : entries_)
        doc += (doc.empty() ? "" : "; ") + name + ": " + entry.description;
      return doc;
    }

    const std::map<std::string, Entry> &entries() const { return entries_; }

  private:
    std::map<std::string, Entry> entries_;
  };
} // namespace graindamp
