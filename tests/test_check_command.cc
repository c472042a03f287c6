// `graindamp check`: a scene that run accepts is accepted with a summary whose figures are
// the run's own, a scene that run refuses is refused with run's very message, and nothing
// is run or written in either case.
#include "src/base/text.h"
#include "src/coupling/coupled_simulation.h"
#include "src/coupling/scene.h"

#include "tests/cli_harness.h"
#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace
{
  using graindamp::testing::Outcome;
  using graindamp::testing::run_graindamp;

  const std::filesystem::path folder = graindamp::testing::scratch_folder() / "check";

  std::string
  write_scene(const std::string &name, const std::string &extra)
  {
    return graindamp::testing::write_rigid_scene(folder, name, extra);
  }

  std::string
  output_of(const std::string &name)
  {
    return (folder / ("out_" + name)).string();
  }

  const std::string paper = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";
} // namespace

TEST(CheckCommand, AcceptsAValidSceneAndRunsNothing)
{
  const std::string out = output_of("valid");
  const Outcome     o   = run_graindamp("check " + write_scene("valid", "") + " --output " + out);
  EXPECT_EQ(o.status, 0) << o.output;
  for (const char *line : {"is accepted",
                           "backend:     rigid",
                           "particles:   4 (lattice)",
                           "DEM step:",
                           "plate step:",
                           "plate steps: 0 settling + ",
                           "warnings:    none"})
    EXPECT_NE(o.output.find(line), std::string::npos) << line << "\n" << o.output;
  EXPECT_FALSE(std::filesystem::exists(out)) << "check made the results folder";
}

TEST(CheckCommand, TheSummaryGivesTheRunsStepsAndWhatLimitedThem)
{
  const Outcome o = run_graindamp("check " + paper + " --output " + output_of("paper"));
  ASSERT_EQ(o.status, 0) << o.output;
  const graindamp::Scene             scene = graindamp::Scene::load(paper);
  const graindamp::CoupledSimulation simulation(scene);
  const graindamp::TimeStepChoice   &step = simulation.time_step();
  const long                         settle =
    static_cast<long>(std::ceil(scene.simulation.settling_time_s / step.plate_step_s - 1e-9));
  const long run =
    static_cast<long>(std::ceil(scene.simulation.end_time_s / step.plate_step_s - 1e-9));
  const std::vector<std::string> lines = {
    "backend:     fdtd",
    "particles:   80 (lattice)",
    "DEM step:    " + graindamp::format_display(step.time_step_s) + " s, limited by " +
      step.limited_by,
    "plate step:  " + graindamp::format_display(step.plate_step_s) +
      " s (1 DEM step), limited by " + step.plate_limited_by,
    "plate steps: " + std::to_string(settle) + " settling + " + std::to_string(run) + " run"};
  for (const auto &line : lines)
    EXPECT_NE(o.output.find(line), std::string::npos) << line << "\n" << o.output;
}

TEST(CheckCommand, SaysWhatTheAccuracyPromisesOfTheScene)
{
  // The paper's scene at 1 %: the modes, and, with its particles and its 0.2 ms hammer, the
  // coupled response (4 times the target for the energies, the hammer's reach of 5 kHz, the
  // contacts' 1 / t_c, t_c = 104 us: UnderTheLoads.TheContactsReach...), on the arrangements'
  // mean;
  // the bare plate: the modes only.
  const Outcome coupled = run_graindamp("check " + paper + " --set Simulation/Accuracy=0.01" +
                                        " --output " + output_of("promise"));
  ASSERT_EQ(coupled.status, 0) << coupled.output;
  for (const char *words : {"promise:     Simulation/Accuracy 1 %: the modes up to the band "
                            "within 1 % against the plate theory's exact modes (its model error "
                            "apart: the model line); the coupled response: the (1,1) peak within "
                            "1 %, the hammer's input energy and the particles' dissipation within "
                            "4 %",
                            "reach of 5000 Hz",
                            "the contacts' of 9601.56 Hz (1 / t_c",
                            "on the mean over the bed's arrangements"})
    EXPECT_NE(coupled.output.find(words), std::string::npos) << words << "\n" << coupled.output;
  const Outcome bare = run_graindamp("check " + paper + " --set Particles/Count=0" + " --output " +
                                     output_of("promise_bare"));
  ASSERT_EQ(bare.status, 0) << bare.output;
  EXPECT_NE(bare.output.find("promise:     the defaults, held to auto's 0.5 %: the modes up to "
                             "the band within 0.5 % against the plate theory's exact modes"),
            std::string::npos)
    << bare.output;
}

TEST(CheckCommand, RefusesWhatRunRefusesWithRunsMessage)
{
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "overlap.csv") << "x_m,y_m,z_m\n0.25,0.25,0.02\n0.253,0.25,0.02\n";
  std::ofstream(folder / "backwards.csv") << "time_s,force_N\n0,0\n1e-4,5\n5e-5,0\n";
  // One fault each, from the scene's reading to the plate's construction and the steps.
  const std::vector<std::pair<std::string, std::string>> faults = {
    {"unknown", "subsection Plate\n  set Lenght x = 0.5\nend\n"},
    {"range", "subsection Plate\n  set Poisson's ratio = 0.7\nend\n"},
    {"box", "subsection Container\n  set Size x = 0.8\nend\n"},
    {"sensor", "subsection Sensors\n  set Points = a:0.1,0.1;b:0.6,0.2\nend\n"},
    {"record", "subsection Excitation\n  set Shape = backwards.csv\nend\n"},
    {"overlap", "subsection Particles\n  set Count = 0\n  set Arrangement = overlap.csv\nend\n"},
    {"missing", "subsection Particles\n  set Arrangement = nowhere.csv\nend\n"},
    {"fit", "subsection Particles\n  set Count = 20000\nend\n"},
    {"contact", "subsection Particles\n  set Normal force = linear\nend\n"},
    {"backend", "subsection Backend\n  set Type = spectral\nend\n"},
    {"grid",
     "subsection Backend\n  set Type = fdtd\n  subsection FDTD\n    set Grid spacing = 1e-5\n"
     "  end\nend\n"},
    {"step", "subsection Simulation\n  set Time step = 1e-4\nend\n"}};
  for (const auto &[name, extra] : faults)
    {
      const std::string scene   = write_scene(name, extra);
      const std::string out     = output_of(name);
      const Outcome     checked = run_graindamp("check " + scene + " --output " + out);
      const Outcome     ran     = run_graindamp("run " + scene + " --output " + out);
      EXPECT_EQ(checked.status, 2) << name << ": " << checked.output;
      EXPECT_EQ(checked.output, ran.output) << name;
      EXPECT_NE(checked.output.find("graindamp: error: "), std::string::npos) << checked.output;
      EXPECT_FALSE(std::filesystem::exists(out)) << name;
    }
}

TEST(CheckCommand, RefusesAResultsFolderThatCannotBeMade)
{
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "a_file") << "not a folder\n";
  const std::string below_a_file = (folder / "a_file" / "results").string();
  const Outcome     by_option =
    run_graindamp("check " + write_scene("option", "") + " --output " + below_a_file);
  EXPECT_EQ(by_option.status, 2) << by_option.output;
  EXPECT_NE(by_option.output.find("--output = '" + below_a_file + "'"), std::string::npos)
    << by_option.output;
  const Outcome by_scene = run_graindamp(
    "check " +
    write_scene("directory", "subsection Output\n  set Directory = " + below_a_file + "\nend\n"));
  EXPECT_EQ(by_scene.status, 2) << by_scene.output;
  EXPECT_NE(by_scene.output.find("Output/Directory = '" + below_a_file + "'"), std::string::npos)
    << by_scene.output;
  EXPECT_FALSE(std::filesystem::exists(folder / "a_file" / ".graindamp-check-probe"));
}

TEST(CheckCommand, WarnsOfAnExcitationTheBackendIgnores)
{
  const Outcome o = run_graindamp(
    "check " + write_scene("ignored", "subsection Excitation\n  set Shape = half-sine\nend\n") +
    " --output " + output_of("ignored"));
  EXPECT_EQ(o.status, 0) << o.output;
  EXPECT_NE(o.output.find("warning:     the excitation is ignored: the rigid backend does not "
                          "deform"),
            std::string::npos)
    << o.output;
}

// The paper's scene on a 0.2 m plate (h / L = 0.4): before anything runs, check says that
// the run would take hours (xi shrinks fdtd's step to 2.1e-9 s), that the Kirchhoff model is
// far outside its range (its model error about 40 % at 1 kHz), and that xi sets the step.
TEST(CheckCommand, WarnsOfALongRunOfAThickPlate)
{
  const Outcome o =
    run_graindamp("check " + paper + " --set Plate/Thickness=0.2 --output " + output_of("thick"));
  EXPECT_EQ(o.status, 0) << o.output;
  for (const char *topic :
       {"(long run) this run will take about", "(thin plate)", "(stiffness damping)"})
    EXPECT_NE(o.output.find(topic), std::string::npos) << topic << ": " << o.output;
  EXPECT_NE(o.output.find(" h ("), std::string::npos) << "hours: " << o.output;
  // The paper's own scene warns of none of these.
  const Outcome paper_scene = run_graindamp("check " + paper + " --output " + output_of("paper"));
  EXPECT_EQ(paper_scene.status, 0) << paper_scene.output;
  EXPECT_NE(paper_scene.output.find("warnings:    none"), std::string::npos) << paper_scene.output;
}

// check states the plate's model: Kirchhoff's and its error at the band (the paper's plate:
// about 3 % at 1 kHz), above a target of 0.5 % said so with what models it; the
// Reissner-Mindlin plate, which no thin-plate warning concerns even on a thick plate.
TEST(CheckCommand, StatesThePlatesModelAndItsError)
{
  const Outcome kirchhoff = run_graindamp(
    "check " + paper + " --set Simulation/Accuracy=0.005 --output " + output_of("model_error"));
  EXPECT_EQ(kirchhoff.status, 0) << kirchhoff.output;
  EXPECT_NE(kirchhoff.output.find("model:       Kirchhoff's thin plate, about 3 % too stiff at "
                                  "1000 Hz"),
            std::string::npos)
    << kirchhoff.output;
  EXPECT_NE(kirchhoff.output.find("above Simulation/Accuracy's 0.5 %: Backend/FEM/Theory = "
                                  "mindlin models it"),
            std::string::npos)
    << kirchhoff.output;
  const Outcome mindlin =
    run_graindamp("check " + paper +
                  " --set Plate/Thickness=0.1 --set Backend/Type=fem --set "
                  "Backend/FEM/Theory=mindlin --set \"Backend/FEM/Cell size=0.1\" "
                  "--set Particles/Count=0 --output " +
                  output_of("mindlin"));
  EXPECT_EQ(mindlin.status, 0) << mindlin.output;
  EXPECT_NE(mindlin.output.find("model:       the Reissner-Mindlin plate"), std::string::npos)
    << mindlin.output;
  EXPECT_NE(mindlin.output.find("boundary layer), within about "), std::string::npos)
    << mindlin.output;
  EXPECT_EQ(mindlin.output.find("(thin plate)"), std::string::npos) << mindlin.output;
}

// Materials beyond every solid, and a contact so short that the run could not end: refused
// in a second, naming the parameter. Before, E = 1e300 Pa on the plate left fdtd's search of
// its largest eigenvalue looping on inf, particles of 1e300 Pa stopped with an internal error
// (a step of 0 s), and of 1e100 Pa were accepted with an estimate of "0 s".
TEST(CheckCommand, RefusesMaterialsBeyondEverySolidAndARunThatCouldNotEnd)
{
  const std::vector<std::pair<std::string, std::string>> cases = {
    {"Plate/Young's modulus=1e300", "Plate/Young's modulus = '1e300' is not accepted"},
    {"Plate/Density=1e-300", "Plate/Density = '1e-300' is not accepted"},
    {"Particles/Young's modulus=1e100", "Particles/Young's modulus = '1e100' is not accepted"},
    {"Particles/Density=1e300", "Particles/Density = '1e300' is not accepted"},
    // In range each, and a contact of about 1.6e-13 s: 5e12 plate steps.
    {"Particles/Radius=1e-9",
     "Particles/Radius = '1e-09' is not accepted: expected a run of "
     "at most 1e+12 plate steps"}};
  for (const auto &[setting, refusal] : cases)
    {
      const Outcome o = run_graindamp("check " + paper + " --set \"" + setting + "\" --output " +
                                      output_of("extreme"));
      EXPECT_EQ(o.status, 2) << setting << ": " << o.output;
      EXPECT_NE(o.output.find(refusal), std::string::npos) << setting << ": " << o.output;
    }
}

TEST(CheckCommand, NeedsAScene)
{
  const Outcome o = run_graindamp("check");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("SCENE"), std::string::npos) << o.output;
}

TEST(CheckCommand, WarnsOfACouplingThatHoldsThePlateStep)
{
  // A 0.38 kg lead sphere on the paper's plate: on fem its contact rings on the plate's point
  // mass, and the coupling holds the plate step below what the contact needs; a contact
  // dashpot stronger than a 1 mm plate's impedance likewise. The paper's lead shot on its
  // 10 mm plate needs neither.
  const std::string heavy_sphere =
    std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/heavy_sphere.prm";
  const Outcome heavy = run_graindamp("check " + heavy_sphere + " --set Backend/Type=fem");
  ASSERT_EQ(heavy.status, 0) << heavy.output;
  EXPECT_NE(heavy.output.find("(coupling) the coupling holds the plate step"), std::string::npos)
    << heavy.output;
  EXPECT_NE(heavy.output.find("oscillation on the plate's point mass"), std::string::npos)
    << heavy.output;
  const Outcome thin = run_graindamp("check " + paper +
                                     " --set Backend/Type=modal --set Plate/Thickness=0.001 "
                                     "--set \"Simulation/Frequency band=250\"");
  ASSERT_EQ(thin.status, 0) << thin.output;
  EXPECT_NE(thin.output.find("the contact's dashpot"), std::string::npos) << thin.output;
  const Outcome shot = run_graindamp("check " + paper + " --set Backend/Type=fem");
  ASSERT_EQ(shot.status, 0) << shot.output;
  EXPECT_EQ(shot.output.find("(coupling)"), std::string::npos) << shot.output;
}
