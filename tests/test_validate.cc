// `graindamp validate` on two small cases (tests/data/validate): one that holds and one
// that cannot (fdtd on a 25 mm grid asked for 0.01 %). The suite must fail on the second,
// name it and say by how much; write report.md, the plots and a validation.json that
// parses, with {value, tolerance, holds} per figure; and refuse bad input with status 2.
// (The real suite, --quick, runs as the ctest test ValidateQuick.)
#include "tests/cli_harness.h"
#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <filesystem>
#include <fstream>
#include <string>

using graindamp::testing::read_text;
using graindamp::testing::run_graindamp;
using graindamp::testing::scratch_path;

namespace
{
  const std::string cases = std::string(GRAINDAMP_SOURCE_DIR) + "/tests/data/validate";
}

TEST(Validate, AWrongCaseFailsByNameAndTheReportParses)
{
  const std::string out     = scratch_path("validation");
  const auto        outcome = run_graindamp("validate --cases " + cases + " --output " + out);
  EXPECT_EQ(outcome.status, 1) << outcome.output;
  EXPECT_NE(outcome.output.find("case wrong: fdtd_worst_frequency_error"), std::string::npos)
    << outcome.output;
  EXPECT_NE(outcome.output.find("value/tolerance"), std::string::npos) << outcome.output;
  EXPECT_EQ(outcome.output.find("case right:"), std::string::npos) << outcome.output;

  boost::property_tree::ptree json;
  ASSERT_NO_THROW(boost::property_tree::read_json(out + "/validation.json", json));
  EXPECT_FALSE(json.get<bool>("holds"));
  EXPECT_TRUE(json.get<bool>("cases.right.holds"));
  EXPECT_FALSE(json.get<bool>("cases.wrong.holds"));
  const auto &figure = json.get_child("cases.wrong.figures.fdtd_worst_frequency_error");
  EXPECT_GT(figure.get<double>("value"), 100 * figure.get<double>("tolerance"));
  EXPECT_FALSE(figure.get<bool>("holds"));
  const double right = json.get<double>("cases.right.figures.fem_worst_frequency_error.value");
  EXPECT_LT(right, 1e-3);

  const std::string report = read_text(out + "/report.md");
  EXPECT_NE(report.find("## right"), std::string::npos);
  // A case of the other mode is named, not run; dimensionless figures are in percent, each
  // with what it is.
  EXPECT_EQ(report.find("## full_only"), std::string::npos);
  EXPECT_NE(report.find("Left to `--full` (not run in this mode): `full_only`"), std::string::npos)
    << report;
  EXPECT_NE(outcome.output.find("left to --full: full_only"), std::string::npos) << outcome.output;
  EXPECT_NE(report.find("| wrong | fdtd_worst_frequency_error | "), std::string::npos);
  EXPECT_NE(report.find(" % | ≤ 0.01 % | **no** | modes 4-7 against Leissa (1969) |"),
            std::string::npos)
    << report;
  EXPECT_NE(report.find("## wrong"), std::string::npos);
  EXPECT_NE(report.find("![wrong.png](wrong.png)"), std::string::npos);
  EXPECT_TRUE(std::filesystem::file_size(out + "/wrong.png") > 1000);
  EXPECT_TRUE(std::filesystem::file_size(out + "/right.png") > 1000);

  const auto only = run_graindamp("validate --cases " + cases + " --only right --output " + out);
  EXPECT_EQ(only.status, 0) << only.output;
}

TEST(Validate, RefusesAnUnknownCaseOrKind)
{
  const auto unknown =
    run_graindamp("validate --cases " + cases + " --only nosuch --output " + scratch_path("v"));
  EXPECT_EQ(unknown.status, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("expected one of full_only, right, wrong"), std::string::npos)
    << unknown.output;
  const std::string folder = scratch_path("kinds");
  std::filesystem::create_directories(folder);
  std::ofstream(folder + "/odd.json") << "{\"kind\": \"poetry\"}\n";
  const auto kind = run_graindamp("validate --cases " + folder + " --output " + scratch_path("v"));
  EXPECT_EQ(kind.status, 2) << kind.output;
  EXPECT_NE(kind.output.find("kind = 'poetry'"), std::string::npos) << kind.output;
}
