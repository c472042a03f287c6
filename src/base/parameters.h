// Scene parameters: declaration, documentation, reading and typed access.
//
// Every parameter has a path ("Plate/Thickness"), a default, a ValueSpec (type and
// range) and one line of documentation. Scene files use deal.II's ParameterHandler
// formats: .prm (subsection / set / end) and .json (nested objects); `--set
// "Section/Name=value"` overrides any of them. The documented template of all
// parameters is printed by deal.II's ParameterHandler (`graindamp parameters`).
//
// Modules declare and parse their own parameters through a ParameterSection, a view
// of one subsection, so a subsection name is written once.
//
// A parameter may have aliases (declare_alias): a scene file (.prm, .json) or `--set` that
// uses an alias sets the declared path, with a one-line note on stderr naming both. The
// template shows only the declared paths.
#pragma once

#include <iosfwd>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace graindamp
{
  // What a parameter accepts; checks a value and describes itself in words.
  class ValueSpec
  {
  public:
    enum class Kind
    {
      real,
      integer,
      boolean,
      selection,
      text
    };

    // A real number in the interval from `lower` to `upper`; each end open or closed.
    static ValueSpec
    real(double             lower,
         double             upper,
         const std::string &unit,
         bool               lower_open = false,
         bool               upper_open = false);
    // (0, upper]
    static ValueSpec
    positive(const std::string &unit, double upper = std::numeric_limits<double>::infinity());
    // [0, upper]
    static ValueSpec
    non_negative(const std::string &unit, double upper = std::numeric_limits<double>::infinity());
    static ValueSpec
    integer(long lower, long upper);
    static ValueSpec
    boolean();
    static ValueSpec
    selection(const std::vector<std::string> &options);
    // Free text; `what` says what it must be (the consumer checks it).
    static ValueSpec
    text(const std::string &what);

    bool
    accepts(const std::string &value) const;
    std::string
    describe() const;
    Kind
    kind() const
    {
      return kind_;
    }
    // The unit of a real value ("" if it has none).
    const std::string &
    unit() const
    {
      return unit_;
    }

  private:
    Kind                     kind_  = Kind::text;
    double                   lower_ = 0, upper_ = 0;
    bool                     lower_open_ = false, upper_open_ = false;
    std::string              unit_, what_;
    std::vector<std::string> options_;
  };

  class ParameterSection;

  class ParameterSet
  {
  public:
    ParameterSet();
    ~ParameterSet();
    ParameterSet(const ParameterSet &) = delete;
    ParameterSet &
    operator=(const ParameterSet &) = delete;

    void
    declare(const std::string &path,
            const std::string &default_value,
            const ValueSpec   &spec,
            const std::string &documentation);
    bool
    is_declared(const std::string &path) const;
    // `old_path`, an alias and not a parameter itself, is read as the declared `new_path`.
    void
    declare_alias(const std::string &old_path, const std::string &new_path);
    bool
    is_alias(const std::string &path) const;

    // Reads a scene file (.prm or .json; a UTF-8 byte order mark is skipped). Unknown names
    // and values that are not accepted are input errors that give the file, the line, the
    // path and the value; so is a file that cannot be read, or a folder.
    void
    read_file(const std::string &filename);
    void
    read_prm(std::istream &input, const std::string &source_name);
    void
    read_json(std::istream &input, const std::string &source_name);
    // "Section/Name=value" from the command line.
    void
    apply_override(const std::string &assignment);
    // Sets one value after checking it; `where` prefixes error messages.
    void
    set(const std::string &path, const std::string &value, const std::string &where = "");

    std::string
    get(const std::string &path) const;
    double
    get_double(const std::string &path) const;
    long
    get_integer(const std::string &path) const;
    bool
    get_bool(const std::string &path) const;
    // True when the scene file or the command line gave this parameter a value.
    bool
    was_set(const std::string &path) const;
    // The unit of a declared parameter's value ("" if none).
    std::string
    unit(const std::string &path) const;

    // The documented template of every parameter with its current value (the default
    // unless read or set), through deal.II's ParameterHandler.
    void
    print_template(std::ostream &out, bool json) const;
    // (path, value) of every parameter, in declaration order.
    std::vector<std::pair<std::string, std::string>>
    values() const;

    ParameterSection
    section(const std::string &path);
    ParameterSection
    section(const std::string &path) const;

  private:
    struct Entry
    {
      std::string path, default_value, value, documentation;
      ValueSpec   spec;
      bool        set_by_user = false;
    };
    const Entry &
    entry(const std::string &path) const;
    std::string
    accepted_names(const std::string &section) const;
    bool
    is_section(const std::string &path) const;
    // One statement of a .prm file (subsection, end, set), inside `sections`.
    void
    read_prm_statement(const std::string        &statement,
                       std::vector<std::string> &sections,
                       const std::string        &where);
    // The declared path an alias stands for (with a note on stderr); other paths unchanged.
    std::string
    resolve_alias(const std::string &path, const std::string &where) const;

    std::vector<Entry>                 entries_;
    std::map<std::string, std::size_t> index_;
    std::map<std::string, std::string> aliases_; // alias -> declared path
  };

  // A view of one subsection of a ParameterSet.
  class ParameterSection
  {
  public:
    ParameterSection(ParameterSet *set, std::string path);

    ParameterSection
    subsection(const std::string &name) const;
    // The subsection `name` of this section's parent: Backend/FEM from Backend/Modal.
    ParameterSection
    sibling(const std::string &name) const;
    const std::string &
    path() const
    {
      return path_;
    }
    // The full path of a parameter of this section: "Plate/Thickness".
    std::string
    path(const std::string &name) const;

    void
    declare(const std::string &name,
            const std::string &default_value,
            const ValueSpec   &spec,
            const std::string &documentation) const;
    // Both names relative to this section: declare_alias("Friction coefficient",
    // "Mindlin/Friction coefficient").
    void
    declare_alias(const std::string &old_name, const std::string &new_name) const;

    std::string
    get(const std::string &name) const;
    double
    get_double(const std::string &name) const;
    long
    get_integer(const std::string &name) const;
    bool
    get_bool(const std::string &name) const;
    bool
    was_set(const std::string &name) const;

  private:
    ParameterSet *set_;
    std::string   path_;
  };
} // namespace graindamp
