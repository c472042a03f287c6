// Bad input never runs: every kind of error in a scene or on the command line gives exit
// status 2 and one message that names the parameter path, the value given and what is
// accepted. Each case runs the graindamp program on a small scene.
#include "tests/cli_harness.h"
#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace
{
  const std::filesystem::path folder = graindamp::testing::scratch_folder() / "bad_input";

  std::string
  write_scene(const std::string &name, const std::string &extra)
  {
    return graindamp::testing::write_rigid_scene(folder, name, extra);
  }

  using graindamp::testing::Outcome;

  // Each test writes into its own folder, so that tests may run in parallel.
  Outcome
  run(const std::string &arguments)
  {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    return graindamp::testing::run_graindamp(arguments + " --output " +
                                             (folder / ("out_" + name)).string());
  }

  void
  expect_refused(const Outcome &o, const std::string &parameter, const std::string &value)
  {
    EXPECT_EQ(o.status, 2) << o.output;
    EXPECT_NE(o.output.find(parameter), std::string::npos) << "names " << parameter << ":\n"
                                                           << o.output;
    EXPECT_NE(o.output.find(value), std::string::npos) << "gives the value " << value << ":\n"
                                                       << o.output;
    EXPECT_NE(o.output.find("expected"), std::string::npos) << "says what is accepted:\n"
                                                            << o.output;
    EXPECT_EQ(std::count(o.output.begin(), o.output.end(), '\n'), 1) << "one message:\n"
                                                                     << o.output;
  }
} // namespace

TEST(BadInput, TheValidSceneRuns)
{
  const Outcome o = run("run " + write_scene("valid", ""));
  EXPECT_EQ(o.status, 0) << o.output;
}

TEST(BadInput, UnknownParameter)
{
  expect_refused(run("run " +
                     write_scene("unknown", "subsection Plate\n  set Lenght x = 0.5\nend\n")),
                 "Plate/Lenght x",
                 "0.5");
}

TEST(BadInput, UnknownSubsection)
{
  expect_refused(run("run " +
                     write_scene("subsection", "subsection Plat\n  set Thickness = 0.01\nend\n")),
                 "subsection",
                 "Plat");
}

TEST(BadInput, WrongType)
{
  expect_refused(run("run " +
                     write_scene("type", "subsection Plate\n  set Thickness = thin\nend\n")),
                 "Plate/Thickness",
                 "thin");
}

TEST(BadInput, OutOfRange)
{
  expect_refused(run("run " +
                     write_scene("range", "subsection Plate\n  set Poisson's ratio = 0.7\nend\n")),
                 "Plate/Poisson's ratio",
                 "0.7");
}

TEST(BadInput, OverrideOnTheCommandLine)
{
  expect_refused(run("run " + write_scene("override", "") + " --set 'Particles/Radius=-1'"),
                 "Particles/Radius",
                 "-1");
  expect_refused(run("run " + write_scene("override2", "") + " --set 'Particles/Colour=red'"),
                 "Particles/Colour",
                 "red");
}

TEST(BadInput, ParticlesDoNotFitInTheContainer)
{
  expect_refused(run("run " +
                     write_scene("fit", "subsection Particles\n  set Count = 20000\nend\n")),
                 "Particles/Count",
                 "20000");
}

TEST(BadInput, InitialParticlesOverlap)
{
  std::ofstream(folder / "overlap.csv") << "x_m,y_m,z_m\n0.25,0.25,0.02\n0.253,0.25,0.02\n";
  expect_refused(run("run " + write_scene("overlap",
                                          "subsection Particles\n  set Count = 0\n"
                                          "  set Arrangement = overlap.csv\nend\n")),
                 "Particles/Arrangement",
                 "overlap.csv");
}

TEST(BadInput, ParticleOutsideTheContainer)
{
  std::ofstream(folder / "outside.csv") << "x_m,y_m,z_m\n0.25,0.25,0.02\n0.1,0.1,0.02\n";
  expect_refused(run("run " + write_scene("outside",
                                          "subsection Particles\n  set Count = 0\n"
                                          "  set Arrangement = outside.csv\nend\n")),
                 "Particles/Arrangement",
                 "outside.csv");
}

TEST(BadInput, MissingCsvFile)
{
  expect_refused(run("run " + write_scene("missing",
                                          "subsection Particles\n"
                                          "  set Arrangement = nowhere.csv\nend\n")),
                 "Particles/Arrangement",
                 "nowhere.csv");
  expect_refused(run("run " + write_scene("missing2",
                                          "subsection Excitation\n"
                                          "  set Shape = hammer.csv\nend\n")),
                 "Excitation/Shape",
                 "hammer.csv");
}

TEST(BadInput, SensorOutsideThePlate)
{
  expect_refused(run("run " + write_scene("sensor",
                                          "subsection Sensors\n"
                                          "  set Points = a:0.1,0.1;b:0.6,0.2\nend\n")),
                 "Sensors/Points",
                 "b:0.6,0.2");
}

TEST(BadInput, ExcitationOutsideThePlate)
{
  expect_refused(run("run " + write_scene("hammer",
                                          "subsection Excitation\n"
                                          "  set Position x = 0.7\nend\n")),
                 "Excitation/Position x",
                 "0.7");
}

TEST(BadInput, ContainerLargerThanThePlate)
{
  expect_refused(run("run " +
                     write_scene("box", "subsection Container\n  set Size x = 0.8\nend\n")),
                 "Container/Size x",
                 "0.8");
}

TEST(BadInput, ContainerThatHangsOverAnEdge)
{
  // A 0.1 m box centred 0.04 m from the edge would hang 0.01 m over it: the accepted range
  // [0.05, 0.45] m is named.
  const Outcome o =
    run("run " + write_scene("box_edge", "subsection Container\n  set Position y = 0.04\nend\n"));
  expect_refused(o, "Container/Position y", "0.04");
  EXPECT_NE(o.output.find("[0.05, 0.45]"), std::string::npos) << o.output;
}

TEST(BadInput, UnknownBackend)
{
  const Outcome o =
    run("run " + write_scene("backend", "subsection Backend\n  set Type = spectral\nend\n"));
  expect_refused(o, "Backend/Type", "spectral");
  EXPECT_NE(o.output.find("rigid"), std::string::npos) << "lists the known backends";
}

TEST(BadInput, TimeStepAboveTheStableLimit)
{
  const Outcome o =
    run("run " + write_scene("step", "subsection Simulation\n  set Time step = 1e-4\nend\n"));
  expect_refused(o, "Simulation/Time step", "0.0001");
  EXPECT_NE(o.output.find("at most"), std::string::npos) << "gives the limit";
}

TEST(BadInput, MissingSceneFile)
{
  expect_refused(run("run /nonexistent/scene.prm"), "scene file", "/nonexistent/scene.prm");
}

TEST(BadInput, OutputFolderCannotBeCreated)
{
  // The folder that run() passes with --output is made a plain file.
  std::filesystem::create_directories(folder);
  const auto blocked = folder / "out_OutputFolderCannotBeCreated";
  std::filesystem::remove_all(blocked);
  std::ofstream(blocked) << "not a folder\n";
  expect_refused(run("run " + write_scene("blocked", "")), "--output", blocked.string());
}

TEST(BadInput, GridThatDoesNotFitInMemory)
{
  // 10 um on a 0.5 m plate: 2.5e9 nodes, terabytes.
  const Outcome o =
    run("run " + write_scene("fine",
                             "subsection Backend\n  set Type = fdtd\n"
                             "  subsection FDTD\n    set Grid spacing = 1e-5\n  end\nend\n"));
  expect_refused(o, "Backend/FDTD/Grid spacing", "1e-05");
  EXPECT_NE(o.output.find("at least"), std::string::npos) << "gives the smallest spacing";
}

TEST(BadInput, UnknownContactModel)
{
  const Outcome o = run(
    "run " + write_scene("contact", "subsection Particles\n  set Normal force = linear\nend\n"));
  expect_refused(o, "Particles/Normal force", "linear");
  EXPECT_NE(o.output.find("hertz"), std::string::npos) << "lists the known models";
}

TEST(BadInput, DampingAndSpringsBeyondAnyMountOrMaterial)
{
  // Coefficients whose products overflowed a step: a corner dashpot of 1e308 N s/m blew up
  // in settling, 1e308 1/s of mass damping gave modal a balance of NaN, a stiffness damping
  // of 1 s gave fdtd a step of 7e-12 s and record filters of 1e8 taps, a restitution of
  // 1e-300 had no Tsuji coefficient (an internal error).
  const std::vector<std::pair<std::string, std::string>> beyond = {
    {"Plate/Corner spring damping", "1e308"},
    {"Plate/Corner spring stiffness", "1e308"},
    {"Plate/Mass damping", "1e308"},
    {"Plate/Stiffness damping", "1"},
    {"Particles/Tsuji/Restitution", "1e-300"},
    {"Particles/Tsuji/Plate restitution", "1e-300"},
  };
  int n = 0;
  for (const auto &[parameter, value] : beyond)
    expect_refused(run("check " + write_scene("beyond" + std::to_string(n++), "") + " --set '" +
                       parameter + "=" + value + "'"),
                   parameter,
                   value);
}

TEST(BadInput, AThreadCountBelowOneOrNotAWholeNumber)
{
  const std::string scene = write_scene("threads", "");
  expect_refused(run("run " + scene + " --threads 0"), "--threads", "0");
  expect_refused(run("run " + scene + " --threads two"), "--threads", "two");
  expect_refused(run("run " + scene + " --threads 1.5"), "--threads", "1.5");
}

TEST(BadInput, AnEndlessRunNamesTheSpeciesWithTheShortestContact)
{
  // Two species, the second's 10 um spheres setting a contact of about 1e-8 s: 1e4 s on
  // fdtd, which shares the DEM's step, would take over 1e12 steps. The refusal names the
  // second species' radius, not the first's (whose sizes its Size subsection sets).
  const std::string scene =
    std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/two_species_bed.prm";
  const Outcome o = run("check " + scene +
                        " --set Backend/Type=fdtd --set \"Plate/Corner spring stiffness=1e6\" "
                        "--set \"Simulation/Time step=0\" --set \"Simulation/End time=10000\" "
                        "--set \"Particles/Species 2/Radius=1e-5\"");
  expect_refused(o, "Particles/Species 2/Radius", "1e-05");
  EXPECT_NE(o.output.find("plate steps"), std::string::npos) << o.output;
}
