#include "src/base/parameters.h"

#include "src/base/errors.h"
#include "src/base/text.h"

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

namespace graindamp
{
  // ---------------------------------------------------------------- ValueSpec

  ValueSpec
  ValueSpec::real(const double       lower,
                  const double       upper,
                  const std::string &unit,
                  const bool         lower_open,
                  const bool         upper_open)
  {
    ValueSpec spec;
    spec.kind_       = Kind::real;
    spec.lower_      = lower;
    spec.upper_      = upper;
    spec.unit_       = unit;
    spec.lower_open_ = lower_open;
    spec.upper_open_ = upper_open;
    return spec;
  }

  ValueSpec
  ValueSpec::positive(const std::string &unit, const double upper)
  {
    return real(0, upper, unit, true, false);
  }

  ValueSpec
  ValueSpec::non_negative(const std::string &unit, const double upper)
  {
    return real(0, upper, unit, false, false);
  }

  ValueSpec
  ValueSpec::integer(const long lower, const long upper)
  {
    ValueSpec spec;
    spec.kind_  = Kind::integer;
    spec.lower_ = static_cast<double>(lower);
    spec.upper_ = static_cast<double>(upper);
    return spec;
  }

  ValueSpec
  ValueSpec::boolean()
  {
    ValueSpec spec;
    spec.kind_ = Kind::boolean;
    return spec;
  }

  ValueSpec
  ValueSpec::selection(const std::vector<std::string> &options)
  {
    ValueSpec spec;
    spec.kind_    = Kind::selection;
    spec.options_ = options;
    return spec;
  }

  ValueSpec
  ValueSpec::text(const std::string &what)
  {
    ValueSpec spec;
    spec.kind_ = Kind::text;
    spec.what_ = what;
    return spec;
  }

  bool
  ValueSpec::accepts(const std::string &raw) const
  {
    const std::string value = trim(raw);
    switch (kind_)
      {
        case Kind::real:
          {
            double x;
            if (!parse_double(value, x) || !std::isfinite(x))
              return false;
            const bool above = lower_open_ ? x > lower_ : x >= lower_;
            const bool below = upper_open_ ? x < upper_ : x <= upper_;
            return above && below;
          }
        case Kind::integer:
          {
            if (value.empty())
              return false;
            char      *end = nullptr;
            const long n   = std::strtol(value.c_str(), &end, 10);
            return end == value.c_str() + value.size() && n >= lower_ && n <= upper_;
          }
        case Kind::boolean:
          return value == "true" || value == "false" || value == "yes" || value == "no";
        case Kind::selection:
          for (const auto &option : options_)
            if (value == option)
              return true;
          return false;
        case Kind::text:
          return true;
      }
    return false;
  }

  std::string
  ValueSpec::describe() const
  {
    const std::string unit = unit_.empty() ? "" : " (" + unit_ + ")";
    switch (kind_)
      {
        case Kind::real:
          if (std::isinf(upper_))
            return std::string("a number ") + (lower_open_ ? "> " : ">= ") + format_number(lower_) +
                   unit;
          return "a number in " + std::string(lower_open_ ? "(" : "[") + format_number(lower_) +
                 ", " + format_number(upper_) + (upper_open_ ? ")" : "]") + unit;
        case Kind::integer:
          return "an integer in [" + std::to_string(static_cast<long>(lower_)) + ", " +
                 std::to_string(static_cast<long>(upper_)) + "]";
        case Kind::boolean:
          return "true or false";
        case Kind::selection:
          {
            std::string list;
            for (std::size_t i = 0; i < options_.size(); ++i)
              list += (i == 0 ? "" : (i + 1 == options_.size() ? " or " : ", ")) + options_[i];
            return "one of " + list;
          }
        case Kind::text:
          return what_;
      }
    return "";
  }

  // ------------------------------------------------------------- ParameterSet

  namespace
  {
    std::string
    parent_of(const std::string &path)
    {
      const auto slash = path.rfind('/');
      return slash == std::string::npos ? "" : path.substr(0, slash);
    }

    std::string
    leaf_of(const std::string &path)
    {
      const auto slash = path.rfind('/');
      return slash == std::string::npos ? path : path.substr(slash + 1);
    }

    std::string
    join(const std::vector<std::string> &sections)
    {
      std::string path;
      for (const auto &s : sections)
        path += (path.empty() ? "" : "/") + s;
      return path;
    }

    constexpr int deepest_json = 64;

    // The deepest nesting of objects and arrays in JSON text (brackets inside strings are
    // not counted).
    int
    json_depth(const std::string &text)
    {
      int  depth = 0, deepest = 0;
      bool in_string = false;
      for (std::size_t k = 0; k < text.size(); ++k)
        {
          const char c = text[k];
          if (in_string)
            {
              if (c == '\\')
                ++k;
              else if (c == '"')
                in_string = false;
            }
          else if (c == '"')
            in_string = true;
          else if (c == '{' || c == '[')
            deepest = std::max(deepest, ++depth);
          else if (c == '}' || c == ']')
            --depth;
        }
      return deepest;
    }

    // deal.II writes names with characters other than [a-zA-Z0-9] as _XX (hex) in XML
    // and JSON; accept both spellings.
    std::string
    demangle(const std::string &name)
    {
      std::string out;
      for (std::size_t i = 0; i < name.size(); ++i)
        if (name[i] == '_' && i + 2 < name.size() &&
            std::isxdigit(static_cast<unsigned char>(name[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(name[i + 2])))
          {
            out += static_cast<char>(std::stoi(name.substr(i + 1, 2), nullptr, 16));
            i += 2;
          }
        else
          out += name[i];
      return out;
    }
  } // namespace

  ParameterSet::ParameterSet()  = default;
  ParameterSet::~ParameterSet() = default;

  void
  ParameterSet::declare(const std::string &path,
                        const std::string &default_value,
                        const ValueSpec   &spec,
                        const std::string &documentation)
  {
    if (index_.count(path))
      throw std::logic_error("parameter declared twice: " + path);
    if (!spec.accepts(default_value))
      throw std::logic_error("default of " + path + " is not accepted by its own spec");
    index_[path] = entries_.size();
    entries_.push_back({path, default_value, default_value, documentation, spec, false});
  }

  bool
  ParameterSet::is_declared(const std::string &path) const
  {
    return index_.count(path) > 0;
  }

  void
  ParameterSet::declare_alias(const std::string &old_path, const std::string &new_path)
  {
    if (index_.count(old_path) || aliases_.count(old_path))
      throw std::logic_error("alias " + old_path + " is already a parameter or an alias");
    if (!index_.count(new_path))
      throw std::logic_error("alias " + old_path + " names an undeclared parameter " + new_path);
    aliases_[old_path] = new_path;
  }

  bool
  ParameterSet::is_alias(const std::string &path) const
  {
    return aliases_.count(path) > 0;
  }

  std::string
  ParameterSet::resolve_alias(const std::string &path, const std::string &where) const
  {
    const auto it = aliases_.find(path);
    if (it == aliases_.end())
      return path;
    std::cerr << "graindamp: note: " << where << "'" << path << "' is now '" << it->second
              << "'; read as the new path\n";
    return it->second;
  }

  bool
  ParameterSet::is_section(const std::string &path) const
  {
    if (path.empty())
      return true;
    auto below = [&](const std::string &p) {
      return p.compare(0, path.size() + 1, path + "/") == 0;
    };
    for (const auto &e : entries_)
      if (below(e.path))
        return true;
    for (const auto &[old_path, new_path] : aliases_)
      if (below(old_path))
        return true;
    return false;
  }

  std::string
  ParameterSet::accepted_names(const std::string &section) const
  {
    std::vector<std::string> names;
    std::set<std::string>    seen;
    for (const auto &e : entries_)
      {
        if (!section.empty() && e.path.compare(0, section.size() + 1, section + "/") != 0)
          continue;
        // The next name below `section`: a parameter or a subsection.
        const std::string rest  = section.empty() ? e.path : e.path.substr(section.size() + 1);
        const auto        slash = rest.find('/');
        const std::string name =
          slash == std::string::npos ? rest : "subsection " + rest.substr(0, slash);
        if (seen.insert(name).second)
          names.push_back(name);
      }
    std::string list;
    for (const auto &n : names)
      list += (list.empty() ? "" : ", ") + n;
    return list;
  }

  std::string
  ParameterSet::unit(const std::string &path) const
  {
    return entry(path).spec.unit();
  }

  const ParameterSet::Entry &
  ParameterSet::entry(const std::string &path) const
  {
    const auto it = index_.find(path);
    if (it == index_.end())
      throw std::logic_error("parameter not declared: " + path);
    return entries_[it->second];
  }

  void
  ParameterSet::set(const std::string &given_path,
                    const std::string &raw_value,
                    const std::string &where)
  {
    const std::string value = trim(raw_value);
    const std::string path  = resolve_alias(given_path, where);
    const auto        it    = index_.find(path);
    if (it == index_.end())
      {
        const std::string section = parent_of(path);
        if (!is_section(section))
          throw InputError(path,
                           value,
                           "a declared parameter; there is no subsection '" + excerpt(section) +
                             "' (top level has: " + accepted_names("") + ")",
                           where);
        // "set = 0.5": no name to give as the parameter.
        const std::string name = leaf_of(path);
        throw InputError(name.empty() ? std::string("parameter name") : path,
                         name.empty() ? path : value,
                         "a declared parameter; '" + excerpt(name) + "' is not one. " +
                           (section.empty() ? std::string("Top level") : section) +
                           " has: " + accepted_names(section),
                         where);
      }
    Entry &e = entries_[it->second];
    if (!e.spec.accepts(value))
      throw InputError(path, value, e.spec.describe(), where);
    e.value       = value;
    e.set_by_user = true;
  }

  void
  ParameterSet::read_file(const std::string &filename)
  {
    const std::string accepted = "a readable .prm or .json file";
    std::error_code   error;
    if (std::filesystem::is_directory(filename, error))
      throw InputError("scene file", filename, accepted + " (this is a folder)");
    std::ifstream input(filename, std::ios::binary);
    if (!input)
      throw InputError("scene file", filename, accepted);
    std::ostringstream text;
    text << input.rdbuf();
    if (input.bad())
      throw InputError("scene file", filename, accepted + " (reading it failed)");
    std::istringstream in(text.str());
    const bool json = filename.size() >= 5 && filename.substr(filename.size() - 5) == ".json";
    if (json)
      read_json(in, filename);
    else
      read_prm(in, filename);
  }

  // The .prm grammar of deal.II's ParameterHandler: "subsection NAME", "end",
  // "set NAME = VALUE", '#' comments and '\' line continuation (a continued line at the end
  // of the file is read too, not dropped).
  void
  ParameterSet::read_prm(std::istream &input, const std::string &source_name)
  {
    std::vector<std::string> sections;
    std::string              raw_line, line;
    int                      line_number = 0, statement_line = 0;
    auto where = [&] { return source_name + ":" + std::to_string(statement_line) + ": "; };
    while (std::getline(input, raw_line))
      {
        if (++line_number == 1)
          strip_byte_order_mark(raw_line);
        const auto hash = raw_line.find('#');
        if (hash != std::string::npos)
          raw_line.erase(hash);
        if (line.empty())
          statement_line = line_number;
        line += raw_line;
        if (!trim(line).empty() && trim(line).back() == '\\')
          {
            line = trim(line);
            line.pop_back();
            line += ' ';
            continue;
          }
        const std::string statement = trim(line);
        line.clear();
        if (!statement.empty())
          read_prm_statement(statement, sections, where());
      }
    if (!trim(line).empty())
      read_prm_statement(trim(line), sections, where());
    if (!sections.empty())
      throw InputError("subsection",
                       join(sections),
                       "an 'end' for every 'subsection'",
                       source_name + ": ");
  }

  void
  ParameterSet::read_prm_statement(const std::string        &statement,
                                   std::vector<std::string> &sections,
                                   const std::string        &where)
  {
    std::istringstream words(statement);
    std::string        keyword;
    words >> keyword;
    if (keyword == "subsection")
      {
        const std::string name = trim(statement.substr(keyword.size()));
        sections.push_back(name);
        if (name.empty() || !is_section(join(sections)))
          {
            sections.pop_back();
            throw InputError("subsection",
                             name,
                             "a declared subsection of " +
                               (sections.empty() ? std::string("the top level") : join(sections)) +
                               ": " + accepted_names(join(sections)),
                             where);
          }
      }
    else if (keyword == "end")
      {
        if (sections.empty())
          throw InputError("end", statement, "an 'end' only inside a subsection", where);
        sections.pop_back();
      }
    else if (keyword == "set")
      {
        const std::string rest = statement.substr(keyword.size());
        const auto        eq   = rest.find('=');
        if (eq == std::string::npos)
          throw InputError("set", statement, "'set NAME = VALUE'", where);
        std::vector<std::string> path = sections;
        path.push_back(trim(rest.substr(0, eq)));
        set(join(path), rest.substr(eq + 1), where);
      }
    else
      throw InputError("line", statement, "'subsection NAME', 'set NAME = VALUE' or 'end'", where);
  }

  // JSON as written by deal.II's ParameterHandler: nested objects whose leaves are either
  // values or objects with a "value" member.
  void
  ParameterSet::read_json(std::istream &input, const std::string &source_name)
  {
    std::ostringstream whole;
    whole << input.rdbuf();
    std::string text = whole.str();
    strip_byte_order_mark(text);
    // Boost's parser descends once per level of nesting: a million '[' would overflow the
    // stack. A scene nests its sections a few levels deep.
    if (json_depth(text) > deepest_json)
      throw InputError("scene file",
                       source_name,
                       "JSON objects nested at most " + std::to_string(deepest_json) +
                         " deep (a scene's sections nest 4 deep)");
    std::istringstream          in(text);
    boost::property_tree::ptree tree;
    try
      {
        boost::property_tree::read_json(in, tree);
      }
    catch (const boost::property_tree::json_parser_error &e)
      {
        throw InputError("scene file",
                         source_name,
                         "valid JSON (" + e.message() + " at line " + std::to_string(e.line()) +
                           ")");
      }
    const std::string where = source_name + ": ";
    std::function<void(const boost::property_tree::ptree &, const std::string &)> walk =
      [&](const boost::property_tree::ptree &node, const std::string &prefix) {
        for (const auto &[raw_key, child] : node)
          {
            const std::string raw_path = prefix + raw_key;
            const std::string key =
              is_declared(raw_path) || is_alias(raw_path) || is_section(raw_path) ?
                raw_key :
                demangle(raw_key);
            const std::string path = prefix + key;
            if (child.empty())
              set(path, child.data(), where);
            else if (child.count("value") && (is_declared(path) || is_alias(path)))
              set(path, child.get<std::string>("value"), where);
            else if (is_section(path))
              walk(child, path + "/");
            else
              set(path, "{...}", where); // reports the unknown name
          }
      };
    walk(tree, "");
  }

  void
  ParameterSet::apply_override(const std::string &assignment)
  {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos)
      throw InputError("--set", assignment, "\"Section/Name=value\"");
    set(trim(assignment.substr(0, eq)), assignment.substr(eq + 1), "--set: ");
  }

  std::string
  ParameterSet::get(const std::string &path) const
  {
    return entry(path).value;
  }

  double
  ParameterSet::get_double(const std::string &path) const
  {
    double x = 0;
    if (!parse_double(get(path), x))
      throw InputError(path, get(path), "a number");
    return x;
  }

  long
  ParameterSet::get_integer(const std::string &path) const
  {
    return std::strtol(get(path).c_str(), nullptr, 10);
  }

  bool
  ParameterSet::get_bool(const std::string &path) const
  {
    const std::string v = get(path);
    return v == "true" || v == "yes";
  }

  bool
  ParameterSet::was_set(const std::string &path) const
  {
    return entry(path).set_by_user;
  }

  std::vector<std::pair<std::string, std::string>>
  ParameterSet::values() const
  {
    std::vector<std::pair<std::string, std::string>> result;
    for (const auto &e : entries_)
      result.emplace_back(e.path, e.value);
    return result;
  }

  ParameterSection
  ParameterSet::section(const std::string &path)
  {
    return ParameterSection(this, path);
  }

  ParameterSection
  ParameterSet::section(const std::string &path) const
  {
    // Read-only use: declare() through this view is a logic error caught by declare().
    return ParameterSection(const_cast<ParameterSet *>(this), path);
  }

  // --------------------------------------------------------- ParameterSection

  ParameterSection::ParameterSection(ParameterSet *set, std::string path)
    : set_(set)
    , path_(std::move(path))
  {}

  ParameterSection
  ParameterSection::subsection(const std::string &name) const
  {
    return ParameterSection(set_, path(name));
  }

  ParameterSection
  ParameterSection::sibling(const std::string &name) const
  {
    const std::size_t slash = path_.rfind('/');
    return ParameterSection(set_,
                            slash == std::string::npos ? name : path_.substr(0, slash + 1) + name);
  }

  std::string
  ParameterSection::path(const std::string &name) const
  {
    return path_.empty() ? name : path_ + "/" + name;
  }

  void
  ParameterSection::declare(const std::string &name,
                            const std::string &default_value,
                            const ValueSpec   &spec,
                            const std::string &documentation) const
  {
    set_->declare(path(name), default_value, spec, documentation);
  }

  void
  ParameterSection::declare_alias(const std::string &old_name, const std::string &new_name) const
  {
    set_->declare_alias(path(old_name), path(new_name));
  }

  std::string
  ParameterSection::get(const std::string &name) const
  {
    return set_->get(path(name));
  }
  double
  ParameterSection::get_double(const std::string &name) const
  {
    return set_->get_double(path(name));
  }
  long
  ParameterSection::get_integer(const std::string &name) const
  {
    return set_->get_integer(path(name));
  }
  bool
  ParameterSection::get_bool(const std::string &name) const
  {
    return set_->get_bool(path(name));
  }
  bool
  ParameterSection::was_set(const std::string &name) const
  {
    return set_->was_set(path(name));
  }
} // namespace graindamp
