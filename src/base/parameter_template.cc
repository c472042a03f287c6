// ParameterSet::print_template, apart from the reader: it prints through deal.II's
// ParameterHandler, and the reader links without deal.II (the readers' fuzz target).
#include "src/base/parameters.h"
#include "src/base/text.h"

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace graindamp
{
  namespace
  {
    // Lets deal.II's ParameterHandler print a ValueSpec in the template.
    class SpecPattern : public dealii::Patterns::PatternBase
    {
    public:
      explicit SpecPattern(ValueSpec spec)
        : spec_(std::move(spec))
      {}
      bool
      match(const std::string &value) const override
      {
        return spec_.accepts(value);
      }
      std::string
      description(const OutputStyle) const override
      {
        return "[" + spec_.describe() + "]";
      }
      std::unique_ptr<dealii::Patterns::PatternBase>
      clone() const override
      {
        return std::make_unique<SpecPattern>(spec_);
      }

    private:
      ValueSpec spec_;
    };

    // The sections and the name of a parameter's path.
    std::pair<std::vector<std::string>, std::string>
    sections_and_name(const std::string &path)
    {
      const auto slash = path.rfind('/');
      if (slash == std::string::npos)
        return {{}, path};
      return {split(path.substr(0, slash), '/'), path.substr(slash + 1)};
    }
  } // namespace

  void
  ParameterSet::print_template(std::ostream &out, const bool json) const
  {
    dealii::ParameterHandler prm;
    for (const auto &e : entries_)
      {
        const auto [sections, name] = sections_and_name(e.path);
        for (const auto &section : sections)
          prm.enter_subsection(section);
        prm.declare_entry(name,
                          e.value,
                          SpecPattern(e.spec),
                          e.documentation + " Accepted: " + e.spec.describe() + ".");
        for (std::size_t i = 0; i < sections.size(); ++i)
          prm.leave_subsection();
      }
    const auto style = json ? dealii::ParameterHandler::JSON : dealii::ParameterHandler::PRM;
    prm.print_parameters(out, style | dealii::ParameterHandler::KeepDeclarationOrder);
  }
} // namespace graindamp
