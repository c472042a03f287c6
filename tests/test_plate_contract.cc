// The contract every plate backend whose surface deforms passes (TEST_P over the names in
// the plate registry, and `fem` with the Reissner-Mindlin theory: tests/contract_variants.h):
// `fdtd`, `fem`, `fem_mindlin`, `modal` and the tests' `piston` (tests/piston_plate.cc,
// the smallest backend; the command-line checks run graindamp_with_test_plates). Each check is an
// invariant of a linear plate coupled to the DEM:
//   Linearity       the bare plate's accelerance at 10 N and 100 N agree to 1e-9, or to
//                   16 units of the plate's round-off if that is larger (`modal` holds
//                   most of its shapes in float: PlateModel::unit_round_off);
//   Reciprocity     the response at B to a load at A equals that at A to a load at B (1e-8);
//   StaticDeflection a particle at rest deflects the plate as the backend's own static
//                   solve under the particle's weight does;
//   Impulse         in a drop, the impulse the particle loses is what the plate gains, the
//                   supports' impulse counted, to 1e-9;
//   Energy          the bare plate's balance closes to 1e-9 with and without each loss
//                   term (mu, xi, corner dashpots); the coupled paper scene closes to the
//                   backend's stated tolerance;
//   DecayRate       a free-plate mode decays at 2 sigma = mu + xi omega^2;
//   StateRoundTrip  save, step, and load, step again: bit-identical;
//   SurfacePatches  a patch reads what surface() reads, at its point and inside its reach;
//   LoadMoments     a load's moments about its point act as the load moved by the offset
//                   (to the round-off tolerance of Linearity);
//   UnknownParameter an unknown parameter in its subsection: exit status 2;
//   BlowUp          a state made non-finite (test hook) is detected: exit status 3, with the
//                   results until then kept.
#include "src/coupling/coupled_simulation.h"
#include "src/coupling/coupler.h"
#include "src/coupling/scene.h"
#include "src/dem/contact/pair_properties.h"
#include "src/dem/dem.h"
#include "src/io/spectra.h"
#include "src/plate/plate_model.h"
#include "src/plate/plate_registry.h"

#include "tests/cli_harness.h"
#include "tests/contract_variants.h"
#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace graindamp;

namespace
{
  const std::string paper_scene =
    std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";
  // A coupled run's coupling defect against the energy that moved in it, on every backend
  // (the run itself fails above coupling_unstable_fraction, 1e-2).
  constexpr double coupled_defect_fraction_bound = 1e-3;

  class PlateContract : public ::testing::TestWithParam<std::string>
  {
  protected:
    // The paper's scene on this backend, with overrides.
    Scene
    scene(std::vector<std::string> overrides) const
    {
      for (const std::string &setting : graindamp::testing::variant_settings(GetParam()))
        overrides.push_back(setting);
      return Scene::load(paper_scene, overrides);
    }

    std::unique_ptr<PlateModel>
    plate(const Scene &s) const
    {
      return s.make_plate();
    }

    // 1e-9, or 16 units of the plate's round-off if that is larger.
    static double
    round_off_tolerance(const PlateModel &p)
    {
      return std::max(1e-9, 16 * tools_of(p).unit_round_off(p));
    }

    // A plate at rest, prepared for `steps` steps of its own automatic step.
    std::unique_ptr<PlateModel>
    prepared_plate(const Scene &s, const long steps, double &dt) const
    {
      auto p = plate(s);
      dt     = choose_time_step(s, nullptr, *p).plate_step_s;
      p->prepare({dt, {{"run", 0.0, steps, 0.0}}});
      p->enter_phase(0);
      return p;
    }
  };

  Accelerance
  bare_accelerance(const Scene &s)
  {
    CoupledSimulation simulation(s);
    const RunResult   r = simulation.simulate();
    EXPECT_EQ(r.status, "ok");
    return compute_accelerance(r.record.spectra, 0, s.simulation.frequency_band_Hz);
  }
} // namespace

TEST_P(PlateContract, Linearity)
{
  const std::vector<std::string> bare = {"Particles/Count=0", "Simulation/End time=0.05"};
  auto                           at   = [&](const double force) {
    std::vector<std::string> o = bare;
    o.push_back("Excitation/Peak force=" + std::to_string(force));
    return bare_accelerance(scene(o));
  };
  const Accelerance low = at(10), high = at(100);
  ASSERT_EQ(low.frequency_Hz.size(), high.frequency_Hz.size());
  ASSERT_GT(low.frequency_Hz.size(), 20u);
  double worst = 0;
  for (std::size_t k = 1; k < low.frequency_Hz.size(); ++k)
    worst = std::max(worst,
                     std::abs(low.accelerance[0][k] - high.accelerance[0][k]) /
                       std::abs(high.accelerance[0][k]));
  EXPECT_LT(worst, round_off_tolerance(*plate(scene(bare))));
  std::printf("%s: accelerance at 10 N vs 100 N, largest relative difference %.2e\n",
              GetParam().c_str(),
              worst);
}

TEST_P(PlateContract, Reciprocity)
{
  // A short pulse at A, the displacement at B over 2000 steps; then the other way round.
  const Scene        s = scene({});
  const SurfacePoint a{0.13, 0.21}, b{0.37, 0.41};
  auto               history = [&](const SurfacePoint &from, const SurfacePoint &to) {
    double                      dt;
    auto                        p     = prepared_plate(s, 2000, dt);
    const PlateLoads            pulse = p->loads_at({from}, {1.0}), none;
    LocatedPoints               reader;
    std::vector<ResponseSample> sample;
    std::vector<double>         w;
    p->locate({to}, reader);
    for (int n = 0; n < 2000; ++n)
      {
        p->advance(n < 20 ? pulse : none);
        p->response(reader, sample);
        w.push_back(sample[0].displacement_m);
      }
    return w;
  };
  const std::vector<double> ab = history(a, b), ba = history(b, a);
  double                    peak = 0, worst = 0;
  for (std::size_t n = 0; n < ab.size(); ++n)
    peak = std::max(peak, std::abs(ab[n])), worst = std::max(worst, std::abs(ab[n] - ba[n]));
  ASSERT_GT(peak, 0);
  EXPECT_LT(worst / peak, 1e-8);
  std::printf("%s: reciprocity, largest difference %.2e of the peak %.3e m\n",
              GetParam().c_str(),
              worst / peak,
              peak);
}

TEST_P(PlateContract, SlowStaticDeflection)
{
  // One lead sphere off-centre on a plate on stiff corner springs, settled with strong
  // damping; its plate's deflection against the backend's static solve under m g.
  const Scene       s = scene({"Particles/Count=1",
                               "Plate/Corner spring stiffness=1e5",
                               "Excitation/Shape=none",
                               "Simulation/Settling time=0.4",
                               "Simulation/Settling damping=200",
                               "Simulation/End time=0.001"});
  CoupledSimulation simulation(s);
  ASSERT_EQ(simulation.simulate().status, "ok");
  const ParticleArrays     &p = simulation.dem()->particles();
  std::vector<SurfacePoint> points;
  for (int i = 1; i < 5; ++i)
    for (int j = 1; j < 5; ++j)
      points.push_back({0.1 * i, 0.1 * j});
  std::vector<ResponseSample> settled, solved;
  simulation.plate().response_at(points, settled);

  double dt;
  auto   reference = prepared_plate(s, 1, dt);
  reference->solve_static(
    reference->loads_at({{p.x[0], p.y[0]}},
                        {-simulation.dem()->mass() * s.simulation.gravity_m_s2}));
  reference->advance(PlateLoads()); // response() reads the start of the last step
  reference->response_at(points, solved);
  double norm = 0, error = 0;
  for (std::size_t k = 0; k < points.size(); ++k)
    {
      norm += std::pow(solved[k].displacement_m, 2);
      error += std::pow(settled[k].displacement_m - solved[k].displacement_m, 2);
    }
  ASSERT_GT(norm, 0);
  EXPECT_LT(std::sqrt(error / norm), 1e-3);
  std::printf("%s: deflection under a resting particle vs the static solve: %.2e (at (0.1, 0.1): "
              "%.6g vs %.6g m)\n",
              GetParam().c_str(),
              std::sqrt(error / norm),
              settled[0].displacement_m,
              solved[0].displacement_m);
}

TEST_P(PlateContract, Impulse)
{
  // No gravity: a sphere falls on the plate at 1 m/s and bounces off; the corner springs,
  // dashpots and the plate's mass damping act (their impulse is counted). In a 200 mm box
  // that it does not reach, which keeps modal's static correction to the box.
  const Scene s = scene({"Particles/Count=1",
                         "Excitation/Shape=none",
                         "Simulation/Gravity=0",
                         "Plate/Corner spring stiffness=1e4",
                         "Container/Size x=0.2",
                         "Container/Size y=0.2",
                         "Container/Height=0.05"});
  DemModel    dem(s.particles,
               BoundaryMaterial::isotropic(s.plate.youngs_modulus_Pa, s.plate.poissons_ratio),
               s.container,
               0.0,
               {{0.2, 0.3, 0.005 + 0.004 + 1e-5}});
  dem.particles().vz[0]      = -1.0;
  auto                 p     = plate(s);
  const TimeStepChoice c     = choose_time_step(s, &dem, *p);
  const long           steps = static_cast<long>(0.002 / c.plate_step_s);
  p->prepare({c.plate_step_s, {{"run", 0.0, steps, 0.0}}});
  p->enter_phase(0);
  Coupler      coupler(*p, &dem, nullptr, c.time_step_s, c.substeps);
  const double before = dem.mass() * dem.particles().vz[0];
  for (long n = 0; n < steps; ++n)
    coupler.advance(n * c.plate_step_s);
  ASSERT_GT(dem.statistics().particle_plate, 0) << "the particle hit the plate";
  const double        particle_gain = dem.mass() * dem.particles().vz[0] - before;
  const PlateMomentum m             = p->momentum();
  const double        from_loads    = m.momentum_N_s - m.support_impulse_N_s;
  EXPECT_GT(particle_gain, 0.5 * dem.mass());
  EXPECT_NEAR(from_loads / -particle_gain, 1.0, 1e-9);
  std::printf("%s: impulse lost by the particle %.12g N s, gained by the plate %.12g N s "
              "(momentum %.6g, supports %.6g)\n",
              GetParam().c_str(),
              particle_gain,
              from_loads,
              m.momentum_N_s,
              m.support_impulse_N_s);
}

TEST_P(PlateContract, BarePlateEnergyClosesWithEachLoss)
{
  const std::vector<std::vector<std::string>> losses = {
    {"Plate/Mass damping=0", "Plate/Stiffness damping=0", "Plate/Corner spring damping=0"},
    {"Plate/Mass damping=20", "Plate/Stiffness damping=0", "Plate/Corner spring damping=0"},
    {"Plate/Mass damping=0", "Plate/Stiffness damping=5e-7", "Plate/Corner spring damping=0"},
    {"Plate/Mass damping=0", "Plate/Stiffness damping=0", "Plate/Corner spring damping=50"}};
  for (auto overrides : losses)
    {
      overrides.insert(overrides.end(),
                       {"Particles/Count=0",
                        "Simulation/End time=0.01",
                        "Plate/Corner spring stiffness=1e4",
                        "Output/Plots=false"});
      CoupledSimulation simulation(scene(overrides));
      const RunResult   r = simulation.simulate();
      ASSERT_EQ(r.status, "ok");
      EXPECT_GT(r.energy.excitation_work_J, 0);
      EXPECT_LT(r.energy.balance_error(), 1e-9)
        << overrides[0] << ", " << overrides[1] << ", " << overrides[2];
      std::printf("%s: bare plate, %s %s %s: input %.6e J, dissipated %.6e J, balance error %.2e\n",
                  GetParam().c_str(),
                  overrides[0].c_str(),
                  overrides[1].c_str(),
                  overrides[2].c_str(),
                  r.energy.input_J(),
                  r.energy.dissipated_plate_J,
                  r.energy.balance_error());
    }
}

TEST_P(PlateContract, SlowCoupledEnergyClosesToTheStatedTolerance)
{
  const Scene s = scene(
    {"Simulation/Settling time=0.3", "Simulation/End time=0.05", "Output/Particle interval=0"});
  CoupledSimulation simulation(s);
  const RunResult   r = simulation.simulate();
  ASSERT_EQ(r.status, "ok");
  EXPECT_GT(r.contacts.particle_plate, 0);
  EXPECT_GT(r.energy.excitation_work_J, 0);
  const double tolerance = simulation.plate().traits().energy_balance_tolerance;
  EXPECT_LT(r.energy.balance_error(), tolerance);
  // The balance closes by counting the coupling's defect: the defect is bounded by itself.
  EXPECT_LT(r.energy.coupling_defect_fraction(), coupled_defect_fraction_bound);
  std::printf("%s: paper scene 50 ms: input %.6g J, stored change %.6g J, dissipated %.6g J, "
              "coupling defect %.3g J (%.2e of the energy that moved), balance error %.2e "
              "(stated tolerance %.1e)\n",
              GetParam().c_str(),
              r.energy.input_J(),
              r.energy.stored_change_J(),
              r.energy.dissipated_J(),
              r.energy.coupling_defect_J,
              r.energy.coupling_defect_fraction(),
              r.energy.balance_error(),
              tolerance);
}

TEST_P(PlateContract, SlowHeavySphereRestingUndampedIsNotFedByTheCoupling)
{
  // A lead sphere of 0.38 kg resting on the paper's plate, its contact undamped, tapped with
  // 0.05 N (validation/scenes/heavy_sphere.prm): nothing damps the contact but the plate,
  // so a coupling that lags feeds it. Its defect stays within 1e-3 of what the run
  // dissipates and of the energy that moved. In a 100 mm box and on 50 mm cells, which keep
  // `modal`'s static correction and `fem`'s solves small (the extremes matrix runs the
  // scene at the default resolution): the coupling's step follows the point mass they give.
  const std::string heavy_sphere =
    std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/heavy_sphere.prm";
  std::vector<std::string> settings = graindamp::testing::variant_settings(GetParam());
  settings.insert(settings.end(),
                  {"Container/Height=0.05",
                   "Backend/FEM/Cell size=0.05",
                   "Simulation/Settling time=0.1",
                   "Simulation/End time=0.1",
                   "Output/Plots=false"});
  const Scene       s = Scene::load(heavy_sphere, settings);
  CoupledSimulation simulation(s);
  const RunResult   r = simulation.simulate();
  ASSERT_EQ(r.status, "ok");
  EXPECT_GT(r.contacts.particle_plate, 0);
  EXPECT_GT(r.energy.dissipated_J(), 0);
  EXPECT_LT(std::abs(r.energy.coupling_defect_J), 1e-3 * r.energy.dissipated_J());
  EXPECT_LT(r.energy.coupling_defect_fraction(), coupled_defect_fraction_bound);
  std::printf("%s: undamped heavy sphere at rest, 0.1 s: input %.3g J, dissipated %.3g J, "
              "coupling defect %.3g J (%.2e of the dissipation, %.2e of the energy that "
              "moved)\n",
              GetParam().c_str(),
              r.energy.input_J(),
              r.energy.dissipated_J(),
              r.energy.coupling_defect_J,
              std::abs(r.energy.coupling_defect_J) / r.energy.dissipated_J(),
              r.energy.coupling_defect_fraction());
}

TEST_P(PlateContract, DecayRate)
{
  // A free plate driven at its centre by a burst of 10 cycles near its first mode that the
  // centre excites (102 Hz on the paper's plate, the next at 253 Hz), under a Hann window,
  // so that little else is excited: no net impulse, a narrow band. After the burst the
  // mode rings down; its energy decays at 2 sigma = mu + xi omega^2, omega from the zero
  // crossings of the centre's displacement.
  if (!plate(scene({}))->traits().bends)
    GTEST_SKIP() << GetParam() << " moves as a rigid body: it has no bending mode to ring down";
  const double      mu = 0.5, xi = 5e-7, f0 = 102, cycles = 10, burst = cycles / f0;
  const std::string csv = graindamp::testing::scratch_path("burst.csv");
  {
    std::ofstream out(csv);
    out.precision(17);
    out << "time_s,force_N\n";
    for (int k = 0; k <= 4000; ++k)
      {
        const double t = burst * k / 4000;
        out << t << "," << std::pow(std::sin(M_PI * t / burst), 2) * std::sin(2 * M_PI * f0 * t)
            << "\n";
      }
  }
  std::ostringstream rates;
  rates.precision(17);
  rates << "Plate/Mass damping=" << mu;
  std::ostringstream stiffness;
  stiffness.precision(17);
  stiffness << "Plate/Stiffness damping=" << xi;
  const Scene                 s  = scene({"Particles/Count=0",
                                          "Plate/Corner spring stiffness=0",
                                          "Plate/Corner spring damping=0",
                                          rates.str(),
                                          stiffness.str(),
                                          "Excitation/Shape=" + csv,
                                          "Excitation/Peak force=1"});
  const double                t1 = burst + 0.02, t2 = t1 + 0.1;
  double                      dt;
  auto                        p     = prepared_plate(s, 1, dt);
  const long                  steps = static_cast<long>(t2 / dt) + 1;
  Coupler                     coupler(*p, nullptr, &s.excitation, dt, 1);
  LocatedPoints               centre;
  std::vector<ResponseSample> sample;
  p->locate({{0.25, 0.25}}, centre);
  std::vector<double> crossings;
  double              energy_1 = 0, energy_2 = 0, previous = 0;
  for (long n = 0; n < steps; ++n)
    {
      const double t = n * dt;
      coupler.advance(t);
      p->response(centre, sample);
      const double w = sample[0].displacement_m;
      if (t > t1 && previous * w < 0)
        crossings.push_back(t - dt * w / (w - previous));
      previous = w;
      if (n == static_cast<long>(t1 / dt))
        energy_1 = p->energies().stored_J();
      if (n == static_cast<long>(t2 / dt))
        energy_2 = p->energies().stored_J();
    }
  ASSERT_GT(crossings.size(), 10u);
  const double omega    = M_PI * (crossings.size() - 1) / (crossings.back() - crossings.front());
  const double measured = std::log(energy_1 / energy_2) / (t2 - t1);
  const double expected = mu + xi * omega * omega;
  EXPECT_NEAR(measured / expected, 1.0, 0.01);
  std::printf("%s: mode at %.3f Hz decays at 2 sigma = %.5f 1/s, mu + xi omega^2 = %.5f 1/s "
              "(mu %.2f, xi omega^2 %.5f)\n",
              GetParam().c_str(),
              omega / (2 * M_PI),
              measured,
              expected,
              mu,
              xi * omega * omega);
}

TEST_P(PlateContract, StateRoundTripIsBitIdentical)
{
  double           dt;
  const Scene      s = scene({});
  auto             a = prepared_plate(s, 400, dt), b = prepared_plate(s, 400, dt);
  const PlateLoads pulse = a->loads_at({{0.11, 0.31}, {0.4, 0.2}}, {3.0, -1.5});
  for (int n = 0; n < 200; ++n)
    a->advance(n % 3 ? pulse : PlateLoads());
  std::stringstream state;
  a->save_state(state);
  b->load_state(state);
  std::vector<ResponseSample>     ra, rb;
  const std::vector<SurfacePoint> at = {{0.25, 0.25}, {0.0, 0.5}, {0.41, 0.07}};
  for (int n = 0; n < 200; ++n)
    {
      a->advance(n % 2 ? pulse : PlateLoads());
      b->advance(n % 2 ? pulse : PlateLoads());
    }
  a->response_at(at, ra);
  b->response_at(at, rb);
  for (std::size_t k = 0; k < at.size(); ++k)
    {
      EXPECT_EQ(ra[k].displacement_m, rb[k].displacement_m);
      EXPECT_EQ(ra[k].velocity_m_s, rb[k].velocity_m_s);
      EXPECT_EQ(ra[k].acceleration_m_s2, rb[k].acceleration_m_s2);
    }
  EXPECT_EQ(a->energies().dissipated_J, b->energies().dissipated_J);
  EXPECT_EQ(a->energies().contact_work_J, b->energies().contact_work_J);
}

namespace
{
  // |a - b| / scale, scale the largest |value| of the kind over the points.
  struct Worst
  {
    double height = 0, velocity = 0, slope = 0;
  };

  Worst
  compare_states(const std::vector<SurfaceState> &a,
                 const std::vector<SurfaceState> &b,
                 const double                     top_m)
  {
    double h = 0, v = 0, g = 0;
    for (const SurfaceState &s : b)
      if (std::isfinite(s.height_m))
        h = std::max(h, std::abs(s.height_m - top_m)), v = std::max(v, std::abs(s.velocity_m_s)),
        g = std::max({g, std::abs(s.slope_x), std::abs(s.slope_y)});
    Worst worst;
    for (std::size_t k = 0; k < a.size(); ++k)
      {
        if (!std::isfinite(b[k].height_m))
          {
            EXPECT_EQ(a[k].height_m, b[k].height_m) << "off the plate at point " << k;
            continue;
          }
        worst.height = std::max(worst.height, std::abs(a[k].height_m - b[k].height_m) / h);
        worst.velocity =
          std::max(worst.velocity, std::abs(a[k].velocity_m_s - b[k].velocity_m_s) / v);
        worst.slope = std::max({worst.slope,
                                std::abs(a[k].slope_x - b[k].slope_x) / g,
                                std::abs(a[k].slope_y - b[k].slope_y) / g});
      }
    return worst;
  }
} // namespace

// A patch (SurfacePatch) reads what surface() reads at its own point and lead, and, where it
// has reach, what a fresh locate reads at a point inside its reach, at leads through the
// plate step, to first order in the offset: 1e-7 of the height; 1e-6 of the velocity (a
// patch may take the slopes' rate in its offset term from the last step's difference:
// `modal` does, 3e-7); 1e-4 of the slopes, which a patch does not move with the offset.
TEST_P(PlateContract, SurfacePatchesReadTheSurface)
{
  double           dt;
  const Scene      s     = scene({});
  auto             p     = prepared_plate(s, 400, dt);
  const PlateLoads pulse = p->loads_at({{0.11, 0.31}, {0.4, 0.2}}, {3.0, -1.5});
  for (int n = 0; n < 300; ++n)
    p->advance(n % 3 || n > 150 ? PlateLoads() : pulse);
  const std::vector<SurfacePoint> points = {{0.13, 0.21}, {0.25, 0.25}, {0.37, 0.41}, {-0.1, 0.2}};
  LocatedPoints                   located;
  p->locate(points, located);
  std::vector<SurfacePatch> patches;
  std::vector<SurfaceState> direct, read(points.size());
  const double              top = 0.5 * s.plate.thickness_m;
  p->surface_patches(located, 0, patches);
  p->surface(located, 0, direct);
  for (std::size_t k = 0; k < points.size(); ++k)
    read[k] = patches[k].at(points[k].x_m, points[k].y_m, 0);
  const Worst own = compare_states(read, direct, top);
  EXPECT_LT(own.height, 1e-12);
  EXPECT_LT(own.velocity, 1e-12);
  EXPECT_LT(own.slope, 1e-12);
  EXPECT_EQ(p->patches_have_reach(), patches[0].reach2_m2 > 0);
  if (patches[0].reach2_m2 == 0)
    {
      // A patch without reach serves where and when it was read only.
      for (const SurfacePatch &patch : patches)
        EXPECT_EQ(patch.reach2_m2, 0);
      std::printf("%s: patches without reach; at their points %.1e of the height\n",
                  GetParam().c_str(),
                  own.height);
      return;
    }
  // Inside the reach: a point moved by 0.6 of it, read at leads through the step.
  std::vector<SurfacePoint> moved;
  for (std::size_t k = 0; k + 1 < points.size(); ++k)
    {
      // (Each coordinate moved towards the inside of the patch's cell.)
      const double       d    = 0.6 * std::sqrt(patches[k].reach2_m2 / 2);
      const SurfaceBox  &cell = patches[k].cell;
      const SurfacePoint x{points[k].x_m + (points[k].x_m + d <= cell.x1_m ? d : -d),
                           points[k].y_m + (points[k].y_m + d <= cell.y1_m ? d : -d)};
      ASSERT_TRUE(patches[k].serves(x.x_m, x.y_m)) << "point " << k;
      moved.push_back(x);
    }
  Worst worst;
  for (const double lead : {0.0, 0.4 * p->time_step(), 0.9 * p->time_step()})
    {
      LocatedPoints fresh;
      p->locate(moved, fresh);
      p->surface(fresh, lead, direct);
      read.resize(moved.size());
      for (std::size_t k = 0; k < moved.size(); ++k)
        read[k] = patches[k].at(moved[k].x_m, moved[k].y_m, lead);
      const Worst w  = compare_states(read, direct, top);
      worst.height   = std::max(worst.height, w.height);
      worst.velocity = std::max(worst.velocity, w.velocity);
      worst.slope    = std::max(worst.slope, w.slope);
    }
  EXPECT_LT(worst.height, 1e-7);
  EXPECT_LT(worst.velocity, 1e-6);
  EXPECT_LT(worst.slope, 1e-4);
  std::printf("%s: patches at their points %.1e; inside their reach (%.2e m) height %.1e, "
              "velocity %.1e, slopes %.1e\n",
              GetParam().c_str(),
              own.height,
              std::sqrt(patches[0].reach2_m2),
              worst.height,
              worst.velocity,
              worst.slope);
}

// A load with its moments about its point (PlateLoads), as the DEM applies a contact's load
// through a patch or on a tilted surface (whose contact point stands off the particle's
// centre, on every backend), acts as the load at the offset point, to first order; without
// the moments it would not.
TEST_P(PlateContract, LoadMomentsActAsOffsetLoads)
{
  double      dt;
  const Scene s = scene({});
  // Inside a cell of every backend's (away from fdtd's grid lines and fem's faces, where the
  // slopes are blended across them and the offset load differs from the moments at second
  // order in the blend).
  SurfacePoint at{0.1913, 0.2718};
  auto         probe = prepared_plate(s, 10, dt);
  // Three plates: F at x with the moments of the offset d, F at x + d, F at x alone.
  const double       d = 0.5e-6, force = 2.0;
  const SurfacePoint offset{at.x_m + d, at.y_m + d};
  auto               history = [&](const int kind) {
    auto          p = prepared_plate(s, 200, dt);
    LocatedPoints located;
    p->locate({kind == 1 ? offset : at}, located);
    PlateLoads pulse;
    pulse.add(
      located, 0, force, LoadSource::contact, kind == 0 ? force * d : 0, kind == 0 ? force * d : 0);
    std::vector<ResponseSample> sample;
    std::vector<double>         w;
    for (int n = 0; n < 200; ++n)
      {
        p->advance(n < 5 ? pulse : PlateLoads());
        p->response_at({{0.41, 0.12}, {0.2, 0.28}}, sample);
        w.push_back(sample[0].displacement_m), w.push_back(sample[1].displacement_m);
      }
    return w;
  };
  const std::vector<double> with_moments = history(0), moved = history(1), without = history(2);
  double                    peak = 0, error = 0, effect = 0;
  for (std::size_t n = 0; n < moved.size(); ++n)
    {
      peak   = std::max(peak, std::abs(moved[n]));
      error  = std::max(error, std::abs(with_moments[n] - moved[n]));
      effect = std::max(effect, std::abs(without[n] - moved[n]));
    }
  // The moments are the offset's first order: what is left is of second order in the
  // offset over the backend's interpolation length (fdtd's bilinear cross term: 5.5e-5 of
  // the effect at 0.5 um on a 5 mm grid), or the backend's round-off.
  EXPECT_LT(error, std::max(1e-3 * effect, round_off_tolerance(*probe) * peak));
  std::printf("%s: a load with the moments of a %.1e m offset against the moved load: %.1e of "
              "the peak; without them %.1e\n",
              GetParam().c_str(),
              d,
              error / peak,
              effect / peak);
}

TEST_P(PlateContract, UnknownParameterIsRefused)
{
  const auto &entry =
    PlateRegistry::instance().find(graindamp::testing::variant_backend(GetParam()), "Backend/Type");
  const std::string path =
    "Backend/" +
    (entry.traits.subsection.empty() ? std::string("") : entry.traits.subsection + "/") +
    "No such parameter";
  const auto outcome = graindamp::testing::run_graindamp(
    "run " + paper_scene + graindamp::testing::variant_options(GetParam()) + "--set \"" + path +
    "=1\" --output " + graindamp::testing::scratch_path("unknown"));
  EXPECT_EQ(outcome.status, 2) << outcome.output;
  EXPECT_NE(outcome.output.find("No such parameter"), std::string::npos) << outcome.output;
}

TEST_P(PlateContract, SlowACouplingThatMakesEnergyFailsTheRunWithItsRecords)
{
  // Contacts that kill their rebound (restitution 0.01) on a plate that subcycles: their
  // dashpot, above the plate's impedance, is held stable by the plate step's dashpot limit
  // (time_step.cc). Without it the explicit dashpot overshoots and the coupling makes
  // energy: the run ends 'coupling unstable', exit status 3, its records kept, and the
  // message says what to change. fdtd shares the DEM's step and needs no such limit.
  if (!plate(scene({}))->time_step_needs(0).subcycles)
    GTEST_SKIP() << GetParam() << " does not subcycle";
  // Where the plate's point mass is heavy enough that the limit does not bind, there is
  // nothing to take away (a rigid piston moves as a whole: its point mass is the plate's).
  const std::string binding = CoupledSimulation(scene({"Particles/Tsuji/Restitution=0.01",
                                                       "Particles/Tsuji/Plate restitution=0.01"}))
                                .time_step()
                                .plate_limited_by;
  if (binding.find("dashpot") == std::string::npos)
    GTEST_SKIP() << GetParam() << ": the dashpot limit does not bind (" << binding << ")";
  const auto folder =
    std::filesystem::path(graindamp::testing::scratch_path("coupling_unstable_" + GetParam()));
  const std::string run =
    "run " + paper_scene + graindamp::testing::variant_options(GetParam()) +
    "--set \"Particles/Tsuji/Restitution=0.01\" --set "
    "\"Particles/Tsuji/Plate restitution=0.01\" --set \"Simulation/Settling "
    "time=0.01\" --set \"Simulation/End time=0.005\" --set Output/Plots=false "
    "--set \"Output/Particle interval=0\" --output ";
  std::filesystem::remove_all(folder);
  const auto unlimited =
    graindamp::testing::run_graindamp(run + folder.string(), "GRAINDAMP_TEST_NO_DASHPOT_LIMIT=1");
  EXPECT_EQ(unlimited.status, 3) << unlimited.output;
  EXPECT_NE(unlimited.output.find("coupling unstable"), std::string::npos) << unlimited.output;
  EXPECT_NE(unlimited.output.find("Simulation/Time step"), std::string::npos) << unlimited.output;
  const std::string summary = graindamp::testing::read_text((folder / "summary.json").string());
  EXPECT_NE(summary.find("\"status\": \"coupling unstable\""), std::string::npos) << summary;
  EXPECT_TRUE(std::filesystem::exists(folder / "timeseries.csv"));
  EXPECT_TRUE(std::filesystem::exists(folder / "accelerance.csv"));

  const auto limited = graindamp::testing::run_graindamp(run + (folder / "limited").string());
  EXPECT_EQ(limited.status, 0) << limited.output;
  const std::string held =
    graindamp::testing::read_text((folder / "limited" / "summary.json").string());
  EXPECT_NE(held.find("\"status\": \"ok\""), std::string::npos) << held;
}

TEST_P(PlateContract, BlowUpIsDetectedWithPartialResults)
{
  // The run ends at the blow-up at step 400: its end time only has to lie beyond that step on
  // every backend's own step (the piston's follows the band, 1e-4 s).
  const auto folder =
    std::filesystem::path(graindamp::testing::scratch_path("blow_up_" + GetParam()));
  std::filesystem::remove_all(folder);
  const auto outcome = graindamp::testing::run_graindamp(
    "run " + paper_scene + graindamp::testing::variant_options(GetParam()) +
      "--set Particles/Count=0 --set \"Simulation/End time=0.1\" --set Output/Plots=false "
      "--output " +
      folder.string(),
    "GRAINDAMP_TEST_BLOW_UP_AT_STEP=400");
  EXPECT_EQ(outcome.status, 3) << outcome.output;
  EXPECT_NE(outcome.output.find("blow-up"), std::string::npos) << outcome.output;
  const std::string summary = graindamp::testing::read_text((folder / "summary.json").string());
  EXPECT_NE(summary.find("\"status\": \"blow-up\""), std::string::npos) << summary;
  std::ifstream timeseries(folder / "timeseries.csv");
  long          rows = 0;
  for (std::string line; std::getline(timeseries, line);)
    ++rows;
  EXPECT_GT(rows, 10) << "the records until the blow-up are kept";
}

INSTANTIATE_TEST_SUITE_P(EveryDeformingBackend,
                         PlateContract,
                         ::testing::ValuesIn(graindamp::testing::contract_variants()),
                         [](const ::testing::TestParamInfo<std::string> &param) {
                           return param.param;
                         });
