// Under the loads (src/plate/accuracy_models.h): with particles on the plate, the coupled
// response depends on the plate's point mobility over the spectrum the hammer drives, which
// reaches 1 / T, far beyond the band.
//   - The reason, on the bare plate against a closed form: a half-sine of peak P and
//     duration T, over which no wave returns from an edge, puts into the plate the energy
//     it puts into the infinite plate, whose point mobility is real, 1 / (8 sqrt(D rho h)):
//         E = P^2 T / (16 sqrt(D rho h))   (the integral of P^2 sin^2 over T is P^2 T / 2).
//     fem with a node under the hammer 0.17 of the bending wavelength at 1 / T apart, and
//     fdtd at its default 5 mm, give it within 1 %; fem with the hammer between nodes 0.14
//     wavelengths apart misses it by more than 2 %: why the rule puts the hammer on a node.
//   - The rule: a scene with particles and a hammer asks fem for nodes at most a sixth of
//     that wavelength apart with the hammer on a node (a thirteenth where it cannot be put
//     on one), fdtd for a spacing of at most a thirteenth, modal for a cut-off of at least
//     1.2 / T; the bare plate keeps the band's resolution (model only what a scene needs).
#include "fdtd/fdtd_accuracy.h"
#include "fdtd/fdtd_plate.h"
#include "fem/fem_accuracy.h"
#include "fem/fem_plate.h"
#include "modal/modal_accuracy.h"
#include "modal/modal_plate.h"

#include "src/coupling/scene.h"
#include "src/plate/accuracy_models.h"

#include "tests/cli_harness.h"
#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <cmath>
#include <string>

using namespace graindamp;

namespace
{
  const std::string paper_scene =
    std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";

  // The hammer's input energy (J) of a 1 ms run of the bare paper plate on `backend_sets`.
  double
  bare_input_J(const std::string &label, const std::string &backend_sets)
  {
    const std::string folder = graindamp::testing::scratch_path("under_loads_" + label);
    const auto        o      = graindamp::testing::run_graindamp(
      "run " + paper_scene + " --set Particles/Count=0 --set \"Simulation/End time=0.001\" " +
      "--set Output/Plots=false " + backend_sets + " --output " + folder);
    EXPECT_EQ(o.status, 0) << o.output;
    boost::property_tree::ptree json;
    boost::property_tree::read_json(folder + "/summary.json", json);
    return json.get<double>("energy.input_J");
  }

  int
  fem_cells(const Scene &scene)
  {
    const auto plate = scene.make_plate("fem");
    return dynamic_cast<const FemPlate &>(*plate).discretisation().resolution().cells_x;
  }
} // namespace

TEST(UnderTheLoads, TheBarePlateTakesTheHammersEnergyAsTheInfinitePlate)
{
  const PlateDescription p = Scene::load(paper_scene).plate;
  const double           closed_form =
    100.0 * 100.0 * 2e-4 / (16 * std::sqrt(p.flexural_rigidity_N_m() * p.mass_per_area_kg_m2()));
  const double on_node = bare_input_J("q3_24",
                                      "--set Backend/Type=fem --set \"Backend/FEM/Cell "
                                      "size=0.0208333333\"");
  const double fdtd    = bare_input_J("fdtd_5mm", "--set Backend/Type=fdtd");
  const double between = bare_input_J("q3_13",
                                      "--set Backend/Type=fem --set \"Backend/FEM/Cell "
                                      "size=0.0384615385\"");
  std::printf("input energy (mJ): closed form %.5f; fem Q3 24 x 24, the hammer on a node, "
              "%.5f (%+.2f %%); fdtd 5 mm %.5f (%+.2f %%); fem Q3 13 x 13, the hammer "
              "between nodes, %.5f (%+.2f %%)\n",
              1e3 * closed_form,
              1e3 * on_node,
              100 * (on_node / closed_form - 1),
              1e3 * fdtd,
              100 * (fdtd / closed_form - 1),
              1e3 * between,
              100 * (between / closed_form - 1));
  EXPECT_NEAR(on_node / closed_form, 1, 0.01);
  EXPECT_NEAR(fdtd / closed_form, 1, 0.01);
  EXPECT_GT(std::abs(between / closed_form - 1), 0.02);
}

TEST(UnderTheLoads, ParticlesAndAHammerAskForTheHammersReach)
{
  const Scene  scene  = Scene::load(paper_scene);
  const auto   needs  = scene.modelling_needs();
  const double lambda = accuracy::bending_wavelength_m(scene.plate, 5000);
  EXPECT_DOUBLE_EQ(needs.load_reach_Hz, 5000); // 1 / T, T = 0.2 ms
  // At most 5 times the band: at 250 Hz, 1250 Hz.
  EXPECT_DOUBLE_EQ(
    Scene::load(paper_scene, {"Simulation/Frequency band=250"}).modelling_needs().load_reach_Hz,
    1250);

  // fem: nodes at most lambda / 6 apart and the hammer (the centre) on a node.
  const int on_node = fem_cells(scene);
  EXPECT_LE(0.5 / (3 * on_node), lambda / 6);
  EXPECT_EQ(on_node % 2, 0) << "an even count puts the centre on a node";
  // The hammer at (0.13, 0.21) m lies on no node of any count near it: lambda / 13.
  const int between = fem_cells(
    Scene::load(paper_scene, {"Excitation/Position x=0.13", "Excitation/Position y=0.21"}));
  EXPECT_LE(0.5 / (3 * between), lambda / 13);
  // Without particles: the band's mesh (13 cells), nudged to 14 to put the hammer on a node.
  const Scene bare = Scene::load(paper_scene, {"Particles/Count=0"});
  EXPECT_EQ(bare.modelling_needs().load_reach_Hz, 0);
  EXPECT_EQ(fem_cells(bare), 14);
  std::printf("fem Q3 cells: %d with the hammer at the centre, %d at (0.13, 0.21) m, %d on "
              "the bare plate\n",
              on_node,
              between,
              fem_cells(bare));

  // fdtd, its spacing not given: at most lambda / 13 (4 mm acrylic: 4.4 mm < 5 mm).
  ParameterSet parameters;
  FdtdPlate::declare_parameters(parameters.section("FDTD"));
  PlateDescription thin = scene.plate;
  thin.thickness_m      = 0.004;
  const double spacing  = FdtdPlate::feasible_spacing(parameters.section("FDTD"), thin, needs);
  EXPECT_LE(spacing, accuracy::bending_wavelength_m(thin, 5000) / 13);
  EXPECT_EQ(FdtdPlate::feasible_spacing(parameters.section("FDTD"), thin, bare.modelling_needs()),
            0.005);

  // modal: a cut-off of at least 1.2 times the hammer's reach, where Simulation/Accuracy =
  // 1 % alone would take 1.92 x the band (the contacts' reach left out here) ...
  ModalPlate::declare_parameters(parameters.section("Modal"));
  const ParameterSection modal          = parameters.section("Modal");
  ModellingNeeds         at_one_percent = needs;
  at_one_percent.accuracy               = 0.01;
  at_one_percent.contact_reach_Hz       = 0;
  EXPECT_DOUBLE_EQ(ModalPlate::options_for(modal, scene.plate, at_one_percent).cutoff_factor, 6.0);
  ModellingNeeds bare_needs = bare.modelling_needs();
  bare_needs.accuracy       = 0.01;
  EXPECT_EQ(bare_needs.contact_reach_Hz, 0);
  EXPECT_LT(ModalPlate::options_for(modal, scene.plate, bare_needs).cutoff_factor, 2);
  // ... and of 1.25 times the contacts' reach, 1 / t_c, above it on the paper's scene.
  const ModalOptions with_contacts = ModalPlate::options_for(modal, scene.plate, needs);
  EXPECT_DOUBLE_EQ(with_contacts.cutoff_factor, 1.25 * needs.contact_reach_Hz / 1000);
  EXPECT_DOUBLE_EQ(with_contacts.contact_reach_Hz, needs.contact_reach_Hz);
  // A 5 m plate has more than 1000 modes below it: the cut-off stays at the hammer's reach,
  // and says it left the contacts' above it.
  PlateDescription wide = scene.plate;
  wide.length_x_m = wide.length_y_m = 5;
  const ModalOptions on_wide        = ModalPlate::options_for(modal, wide, needs);
  EXPECT_DOUBLE_EQ(on_wide.cutoff_factor, 6.0);
  EXPECT_DOUBLE_EQ(on_wide.contact_reach_left_Hz, needs.contact_reach_Hz);
}

TEST(UnderTheLoads, TheContactsReachIsOneOverHertzsContactTimeOnThePlate)
{
  // Hertz (REFERENCES.md): t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5), a lead sphere on the
  // acrylic plate (m* = m, R* = R), v the time step's largest impact speed: the fall from
  // the lid (0.1 m) and twice the plate's point speed under the peak hammer force.
  const Scene  scene = Scene::load(paper_scene);
  const double r = 0.004, m = 11337 * 4 * M_PI / 3 * r * r * r;
  const double e_star   = 1 / ((1 - 0.44 * 0.44) / 17.2e9 + (1 - 0.388 * 0.388) / 4.97e9);
  const double rigidity = 4.97e9 * 1e-6 / (12 * (1 - 0.388 * 0.388));
  const double v   = std::sqrt(2 * 9.81 * 0.1) + 2 * 100 / (8 * std::sqrt(rigidity * 1150 * 0.01));
  const double t_c = 2.868 * std::pow(m * m / (r * e_star * e_star * v), 0.2);
  EXPECT_NEAR(scene.modelling_needs().contact_reach_Hz * t_c, 1, 1e-3);
  std::printf("the contacts' reach 1 / t_c = %.1f Hz (t_c = %.1f us at %.3f m/s)\n",
              1 / t_c,
              1e6 * t_c,
              v);
  EXPECT_EQ(Scene::load(paper_scene, {"Particles/Count=0"}).modelling_needs().contact_reach_Hz, 0);
}
