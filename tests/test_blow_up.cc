// A numerical blow-up is detected and reported: exit status 3, a message naming the
// time, and the results recorded until then kept on disk. The plate here is a deliberately
// unstable scheme (its displacement doubles every step), registered only in this test.
#include "src/cli.h"
#include "src/json_writer.h"
#include "src/plate_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

using namespace graindamp;

namespace
{
  class DoublingPlate : public PlateModel
  {
  public:
    DoublingPlate(const ParameterSection &, const PlateDescription &plate)
      : plate_(plate)
    {}
    static void declare_parameters(const ParameterSection &) {}
    std::string name() const override { return "doubling"; }
    double stable_time_step() const override { return std::numeric_limits<double>::infinity(); }
    void   initialize(double dt, double start) override { dt_ = dt, t_ = start; }
    double time() const override { return t_; }
    void   surface(const std::vector<SurfacePoint> &p, std::vector<SurfaceState> &s) const override
    {
      s.assign(p.size(), {0.5 * plate_.thickness_m + w_, 0, 0, 0});
    }
    void advance(const std::vector<PointLoad> &) override
    {
      w_ = w_ == 0 ? 1e-9 : 2 * w_;
      t_ += dt_;
    }
    std::pair<double, double> surface_height_range(const SurfaceBox &) const override
    {
      return {0.5 * plate_.thickness_m + w_, 0.5 * plate_.thickness_m + w_};
    }
    void response(const std::vector<SurfacePoint> &p, std::vector<ResponseSample> &s) const override
    {
      s.assign(p.size(), {w_, w_ / dt_, w_ / (dt_ * dt_)});
    }
    PlateEnergies energies() const override { return {}; }
    void          reset_energy_accounts() override {}
    void          set_settling_damping(double) override {}
    bool          state_is_sane() const override { return std::abs(w_) < 1; }
    void          describe(JsonWriter &) const override {}

  private:
    PlateDescription plate_;
    double           dt_ = 0, t_ = 0, w_ = 0;
  };

  GRAINDAMP_REGISTER_PLATE(DoublingPlate, "doubling", "", "an unstable plate for this test")
} // namespace

TEST(BlowUp, ReportedWithExitStatusThreeAndPartialResultsKept)
{
  const auto folder = std::filesystem::temp_directory_path() / "graindamp_blow_up";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  {
    std::ofstream scene(folder / "scene.prm");
    scene << "subsection Backend\n  set Type = doubling\nend\n"
             "subsection Particles\n  set Count = 0\nend\n"
             "subsection Simulation\n  set End time = 0.1\n  set Time step = 1e-6\nend\n"
             "subsection Output\n  set Plots = false\n  set Sample interval = 0\nend\n";
  }
  const std::string scene = (folder / "scene.prm").string(), out = (folder / "out").string();
  const char       *argv[] = {"graindamp", "run", scene.c_str(), "--output", out.c_str()};
  testing::internal::CaptureStderr();
  const int status = run_command_line(5, const_cast<char **>(argv));
  const std::string message = testing::internal::GetCapturedStderr();
  EXPECT_EQ(status, 3) << message;
  EXPECT_NE(message.find("blow-up"), std::string::npos) << message;
  EXPECT_NE(message.find("t = "), std::string::npos) << "names the time: " << message;

  // The results until the blow-up are there: summary says so, the time series has rows.
  std::ifstream     summary(folder / "out" / "summary.json");
  std::stringstream text;
  text << summary.rdbuf();
  EXPECT_NE(text.str().find("\"status\": \"blow-up\""), std::string::npos) << text.str();
  std::ifstream timeseries(folder / "out" / "timeseries.csv");
  long          rows = 0;
  for (std::string line; std::getline(timeseries, line);)
    ++rows;
  EXPECT_GT(rows, 10);
  EXPECT_LT(rows, 2000) << "stopped soon after the state became unbounded";
}
