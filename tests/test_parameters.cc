// The parameter template: every parameter is documented with what it accepts, and the
// template that `graindamp parameters` prints is itself a scene file that reads back to
// the same values (so a user can start from it), in both the .prm and the .json style.
#include "src/base/parameters.h"
#include "src/coupling/scene.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

using namespace graindamp;

namespace
{
  const std::string paper_scene =
    std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";

  void
  declare(ParameterSet &p)
  {
    Scene::declare_parameters(p);
  }
} // namespace

TEST(Parameters, EveryParameterIsDocumentedWithWhatItAccepts)
{
  ParameterSet p;
  declare(p);
  std::ostringstream out;
  p.print_template(out, false);
  const std::string text = out.str();
  std::size_t       sets = 0, accepted = 0;
  for (std::size_t at = text.find("  set "); at != std::string::npos;
       at             = text.find("  set ", at + 1))
    ++sets;
  for (std::size_t at = text.find("Accepted:"); at != std::string::npos;
       at             = text.find("Accepted:", at + 1))
    ++accepted;
  EXPECT_EQ(sets, p.values().size());
  EXPECT_EQ(accepted, sets) << text;
}

TEST(Parameters, TemplateReadsBackToTheSameValues)
{
  for (const bool json : {false, true})
    {
      ParameterSet original;
      declare(original);
      original.read_file(paper_scene);
      original.apply_override("Excitation/Peak force=20");
      original.apply_override("Sensors/Points=a:0.1,0.2;b:0.3,0.4");
      std::stringstream text;
      original.print_template(text, json);

      ParameterSet copy;
      declare(copy);
      if (json)
        copy.read_json(text, "template.json");
      else
        copy.read_prm(text, "template.prm");
      EXPECT_EQ(copy.values(), original.values()) << (json ? "json" : "prm");
      EXPECT_EQ(copy.get("Excitation/Peak force"), "20");
      EXPECT_EQ(copy.get_double("Plate/Mass damping"), 20);
    }
}
