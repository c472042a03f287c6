// The `modal` backend (modal/modal_plate.h) against independent references:
//   ExactModalResponse  a bare plate's response at two points to the sampled hammer load
//                       equals the sum over the basis of each oscillator's exact response
//                       (the analytic step response, Duhamel's sum, in long double), to 1e-9
//                       of the peak, in the time domain;
//   AllModesOfFem       with every mode of a coarse `fem` mesh kept, `fem` converges to
//                       `modal` at Newmark's order 2 as its step halves (modal is the exact
//                       limit of the same discretisation);
//   ShapeCache          the first-order reuse of a cached shape errs by at most 1e-8 of the
//                       largest shape value at the reuse radius;
//   ShapePool           2000 points that move on every window (a settling bed) keep the
//                       shape cache within the plate's memory estimate (67 MB), where
//                       entries kept for 64 windows grew to 256 000 of them (665 MB, an
//                       eviction every 64 windows); a point located before
//                       its entry was freed still reads the surface of a fresh location,
//                       to the bit;
//   StaticCorrection    at the static points a point load deflects the modal plate as the
//                       full discretisation's static solve does (1e-9), where the modes alone
//                       miss part of it; between the points the error is printed;
//   ModeCache           a second plate loads the modes from the cache, bit for bit; a corrupt
//                       file is recomputed and replaced, and said so.
#include "fem/fem_plate.h"
#include "modal/modal_plate.h"

#include "src/coupling/coupled_simulation.h"
#include "src/coupling/coupler.h"
#include "src/coupling/scene.h"
#include "src/coupling/time_step.h"
#include "src/dem/dem.h"
#include "src/io/spectra.h"
#include "src/plate/face_blend.h"

#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>

#include "validation/ritz/ritz_plate.h"
#include "validation/ritz/ritz_response.h"

using namespace graindamp;

namespace
{
  const std::string paper_scene =
    std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";

  std::string
  fresh_folder(const std::string &name)
  {
    const auto folder = graindamp::testing::scratch_folder() / name;
    std::filesystem::remove_all(folder);
    return folder.string();
  }

  // The response of q'' + c q' + k q = 1 from rest, g(t) (t >= 0), with the roots of
  // s^2 + c s + k: g = 1/k + (l2 e^{l1 t} - l1 e^{l2 t}) / (k (l1 - l2)).
  long double
  step_response(const long double k, const long double c, const long double t)
  {
    using Complex      = std::complex<long double>;
    const Complex root = std::sqrt(Complex(c * c / 4 - k));
    const Complex l1 = -c / 2 + root, l2 = -c / 2 - root;
    const Complex response = (l2 * std::exp(l1 * t) - l1 * std::exp(l2 * t)) / (k * (l1 - l2));
    return 1 / k + response.real();
  }

  double
  peak_near(const Accelerance &a, double expected);

  ModalPlate
  coarse_modal(const PlateDescription &p,
               const C0ipResolution   &r,
               const ModalOptions     &o,
               const ModellingNeeds   &needs = {})
  {
    return ModalPlate(std::make_unique<FemPlate>(p, r), p, needs, o);
  }

  void
  exact_response_within(const Scene &s, const std::string &precision, const double tolerance)
  {
    // The bare plate's response to the hammer against Duhamel's sum, as a fraction of its peak.
    auto         plate = s.make_plate();
    auto        &modal = dynamic_cast<ModalPlate &>(*plate);
    const double dt    = choose_time_step(s, nullptr, *plate).plate_step_s;
    const long   steps = static_cast<long>(0.02 / dt);
    plate->prepare({dt, {{"run", 0.0, steps, 0.0}}});
    plate->enter_phase(0);
    Coupler                         coupler(*plate, nullptr, &s.excitation, dt, 1);
    const std::vector<SurfacePoint> at = {{0.25, 0.25}, {0.07, 0.41}};
    LocatedPoints                   readers;
    plate->locate(at, readers);
    std::vector<std::vector<double>> simulated(at.size());
    std::vector<double>              force; // the window averages the plate received
    std::vector<ResponseSample>      sample;
    for (long n = 0; n < steps; ++n)
      {
        force.push_back(coupler.advance(n * dt));
        plate->response(readers, sample); // at t_n
        for (std::size_t j = 0; j < at.size(); ++j)
          simulated[j].push_back(sample[j].displacement_m);
      }
    // Duhamel's sum for each basis vector r under the held loads F_k B_r(x_h) over
    // [t_k, t_k+1]: q_r(t_n) = sum_{k < n} F_k B_r(x_h) (g(t_n - t_k) - g(t_n - t_{k+1})).
    const int                        N      = modal.basis_size();
    const std::vector<double>        hammer = modal.shapes_at(s.excitation.position());
    std::vector<std::vector<double>> shape(at.size());
    for (std::size_t j = 0; j < at.size(); ++j)
      shape[j] = modal.shapes_at(at[j]);
    long loaded = 0;
    while (loaded < steps && force[loaded] != 0)
      ++loaded;
    const PlateDescription &p     = s.plate;
    double                  worst = 0, peak = 0;
    for (long n = 1; n < steps; n += 7)
      for (std::size_t j = 0; j < at.size(); ++j)
        {
          long double w = 0;
          for (int r = 0; r < N; ++r)
            {
              const long double k = modal.omega2()[r];
              const long double c = p.mass_damping_1_s + p.stiffness_damping_s * k;
              long double       q = 0;
              for (long i = 0; i < std::min(n, loaded); ++i)
                q += force[i] * hammer[r] *
                     (step_response(k, c, (n - i) * (long double)dt) -
                      step_response(k, c, (n - i - 1) * (long double)dt));
              w += shape[j][r] * q;
            }
          // response() after step n + 1 reads t_n: compare with simulated[n].
          worst = std::max(worst, std::abs(static_cast<double>(w) - simulated[j][n]));
          peak  = std::max(peak, std::abs(simulated[j][n]));
        }
    ASSERT_GT(peak, 0);
    EXPECT_LT(worst / peak, tolerance);
    std::printf(
      "modal (shapes %s): %d basis vectors, %ld steps of %.3g s: the response at 2 points against "
      "Duhamel's sum of the exact step responses, largest difference %.2e of the peak "
      "%.3e m\n",
      precision.c_str(),
      N,
      steps,
      dt,
      worst / peak,
      peak);
  }
} // namespace

TEST(ModalPlate, ExactModalResponse)
{
  // The paper's bare plate with c_d = xi k, so that the corner dashpots' coupling term
  // (c_d - xi k) vanishes and the basis vectors are independent oscillators. With the
  // shapes in double the integrator is exact to round-off (1e-9); held mixed (the default)
  // the float part's rounding adds at most 16 units of 2^-24.
  const std::string cache = fresh_folder("exact_response_modes");
  for (const std::string precision : {"double", "mixed"})
    exact_response_within(Scene::load(paper_scene,
                                      {"Backend/Type=modal",
                                       "Backend/Modal/Cache=" + cache,
                                       "Backend/Modal/Shape precision=" + precision,
                                       "Particles/Count=0",
                                       "Plate/Corner spring damping=2.5e-4"}),
                          precision,
                          precision == "double" ? 1e-9 : 16 * 0x1p-24);
}

TEST(ModalPlate, AllModesOfACoarseFemMeshAreTheLimitOfFem)
{
  // 4 x 4 Q3 cells (169 dofs), every mode kept; c_d = xi k (see above). A pulse at A for
  // 20 steps, the displacement at B over 2000 steps of dt, on fem at dt and dt / 2.
  PlateDescription p;
  p.mass_damping_1_s     = 20;
  p.stiffness_damping_s  = 5e-7;
  p.corner_stiffness_N_m = 500;
  p.corner_damping_N_s_m = 5e-7 * 500;
  C0ipResolution r;
  r.cells_x = r.cells_y = 4;
  ModalOptions all;
  all.modes             = 169;
  all.static_correction = false;
  ModalPlate modal      = coarse_modal(p, r, all);
  ASSERT_EQ(modal.kept_modes(), 169);
  const SurfacePoint a{0.13, 0.21}, b{0.37, 0.41};
  const double       dt      = 2e-5;
  auto               history = [&](PlateModel &plate, const int per_step) {
    plate.prepare({dt / per_step, {{"run", 0.0, 2000L * per_step, 0.0}}});
    plate.enter_phase(0);
    const PlateLoads            pulse = plate.loads_at({a}, {1.0}), none;
    LocatedPoints               reader;
    std::vector<ResponseSample> sample;
    std::vector<double>         w;
    plate.locate({b}, reader);
    for (int n = 0; n < 2000 * per_step; ++n)
      {
        plate.advance(n < 20 * per_step ? pulse : none);
        plate.response(reader, sample);
        if (n % per_step == 0)
          w.push_back(sample[0].displacement_m);
      }
    return w;
  };
  FemPlate                  fem(p, r);
  const std::vector<double> exact = history(modal, 1), coarse = history(fem, 1),
                            fine = history(fem, 2);
  double peak = 0, e1 = 0, e2 = 0;
  for (std::size_t n = 0; n < exact.size(); ++n)
    {
      peak = std::max(peak, std::abs(exact[n]));
      e1   = std::max(e1, std::abs(coarse[n] - exact[n]));
      e2   = std::max(e2, std::abs(fine[n] - exact[n]));
    }
  ASSERT_GT(peak, 0);
  const double order = std::log2(e1 / e2);
  EXPECT_NEAR(order, 2, 0.15);
  EXPECT_LT(e1 / peak, 0.03);
  std::printf("every mode of 169 dofs: fem at dt = %.0e s differs from modal by %.2e of the peak, "
              "at dt/2 by %.2e: order %.3f\n",
              dt,
              e1 / peak,
              e2 / peak,
              order);
}

TEST(ModalPlate, SlowAgreesWithFemOnTheSameMeshAtTheDefaults)
{
  // The bare paper plate, 1.5 s recorded (every half-power band spans at least 4 bins), on
  // fem and on modal built from the same mesh: dB RMS over [20 Hz, 1 kHz] (the hammer's
  // spectrum is within 0.33 dB of its peak there) and the peak frequencies (parabolic).
  auto run = [](const std::string &backend) {
    const Scene       s = Scene::load(paper_scene,
                                {"Backend/Type=" + backend,
                                       "Particles/Count=0",
                                       "Simulation/End time=1.5",
                                       "Output/Plots=false"});
    CoupledSimulation simulation(s);
    const RunResult   r = simulation.simulate();
    EXPECT_EQ(r.status, "ok");
    return compute_accelerance(r.record.spectra, 0, 1000);
  };
  const Accelerance fem = run("fem"), modal = run("modal");
  ASSERT_EQ(fem.frequency_Hz.size(), modal.frequency_Hz.size());
  double sum = 0, worst_peak = 0;
  int    bins = 0, peaks = 0;
  for (std::size_t k = 1; k + 1 < fem.frequency_Hz.size(); ++k)
    {
      if (fem.frequency_Hz[k] < 20)
        continue;
      const double a = std::abs(fem.accelerance[0][k]), b = std::abs(modal.accelerance[0][k]);
      sum += std::pow(20 * std::log10(b / a), 2);
      ++bins;
      if (a > std::abs(fem.accelerance[0][k - 1]) && a > std::abs(fem.accelerance[0][k + 1]))
        {
          const double f = peak_near(fem, fem.frequency_Hz[k]), g = peak_near(modal, f);
          worst_peak = std::max(worst_peak, std::isnan(g) ? 1.0 : std::abs(g / f - 1));
          ++peaks;
        }
    }
  const double rms = std::sqrt(sum / bins);
  EXPECT_GE(peaks, 4); // the centre excites and sees the doubly symmetric modes only
  EXPECT_LT(rms, 0.1);
  EXPECT_LT(worst_peak, 2e-4);
  std::printf("modal against fem on the same mesh, bare plate: %.4f dB RMS over %d bins, worst of "
              "%d peaks %.4f %%\n",
              rms,
              bins,
              peaks,
              100 * worst_peak);
}

TEST(ModalPlate, CouplingStepHoldsTheContactOscillationToHalfARadian)
{
  // On the paper's 10 mm plate the plate step spans several DEM steps (the coupling's
  // step near the contacts' resolution); on a 2 mm plate the coupling's oscillation on the
  // basis's point mass sets it, at
  // omega Dt <= 0.5 (at 0.99, 2 DEM steps, the coupling defect was -1.6 times the input).
  for (const char *thickness : {"0.01", "0.002"})
    {
      const Scene s =
        Scene::load(paper_scene,
                    {"Backend/Type=modal", std::string("Plate/Thickness=") + thickness});
      CoupledSimulation    simulation(s);
      const TimeStepChoice c    = simulation.time_step();
      const double         m_pt = simulation.plate().time_step_needs(1000).point_mass_kg;
      const double omega = M_PI / c.contact_time_s * std::sqrt(1 + simulation.dem()->mass() / m_pt);
      if (std::string(thickness) == "0.01")
        {
          EXPECT_GT(c.substeps, 1);
        }
      EXPECT_LE(omega * c.plate_step_s, 0.5 * (1 + 1e-9) + (c.substeps == 1 ? 1.0 : 0.0))
        << "at one DEM step per plate step the DEM's own step binds";
      if (std::string(thickness) == "0.002")
        {
          EXPECT_EQ(c.substeps, 1);
        }
      std::printf("modal, %s m plate: point mass %.3g kg, omega Dt %.2f, %d DEM steps per plate "
                  "step (%s)\n",
                  thickness,
                  m_pt,
                  omega * c.plate_step_s,
                  c.substeps,
                  c.plate_limited_by.c_str());
    }
}

TEST(ModalPlate, ShapeCacheErrsByAtMost1e8AtTheReuseRadius)
{
  const Scene  s      = Scene::load(paper_scene,
                              {"Backend/Type=modal",
                                     "Backend/Modal/Cache=none",
                                     "Backend/FEM/Cell size=0.0416666667"});
  auto         plate  = s.make_plate();
  auto        &modal  = dynamic_cast<ModalPlate &>(*plate);
  const int    N      = modal.basis_size();
  const double radius = modal.shape_tolerance_m();
  std::srand(3);
  double worst = 0, worst_face = 0, largest = 0;
  for (int trial = 0; trial < 400; ++trial)
    {
      // Points over the container; a quarter of them on the cell face x = 0.25 (the 12 x 12
      // mesh), in the band where the source blends its surface across the face
      // (src/plate/face_blend.h) and the entry's radius is smaller, moved into the cell (the
      // cache reuses an entry only in its own cell: across a face C0 slopes jump, by up to
      // 3e-5 of the largest value of a static vector here).
      double x = 0.2 + 0.1 * std::rand() / RAND_MAX, y = 0.2 + 0.1 * std::rand() / RAND_MAX;
      if (trial % 4 == 0)
        x = 0.25 + 0.5 * face_blend_width * 0.5 / 12 * std::rand() / RAND_MAX;
      const double reach = modal.reuse_radius_m({x, y});
      const double angle = 2 * M_PI * std::rand() / RAND_MAX;
      double       dx = reach * std::cos(angle), dy = reach * std::sin(angle);
      if (trial % 4 == 0)
        dx = std::abs(dx); // into the cell
      const std::vector<double> at    = modal.shapes_at({x, y}),
                                moved = modal.shapes_at({x + dx, y + dy});
      for (int r = 0; r < N; ++r)
        {
          largest        = std::max(largest, std::abs(at[r]));
          const double e = std::abs(moved[r] - (at[r] + dx * at[N + r] + dy * at[2 * N + r]));
          (trial % 4 == 0 ? worst_face : worst) = std::max(trial % 4 == 0 ? worst_face : worst, e);
        }
    }
  EXPECT_LT(worst / largest, 1e-8);
  EXPECT_LT(worst_face / largest, 1e-8);
  EXPECT_EQ(modal.reuse_radius_m({0.25, 0.27}), face_blend_width * radius)
    << "a smaller radius in a band";
  std::printf("shape cache: reuse radius %.3g m (%.3g m in the bands along cell faces), "
              "first-order error at it %.2e of the largest shape value inside cells, %.2e in the "
              "band along a face\n",
              radius,
              face_blend_width * radius,
              worst / largest,
              worst_face / largest);
}

TEST(ModalPlate, ShapePoolOfMovingPointsStaysWithinTheEstimate)
{
  const Scene  s     = Scene::load(paper_scene, {"Backend/Type=modal"});
  auto         plate = s.make_plate();
  auto        &modal = dynamic_cast<ModalPlate &>(*plate);
  const double dt    = choose_time_step(s, nullptr, *plate).plate_step_s;
  const long   steps = 200;
  plate->prepare({dt, {{"run", 0.0, steps, 0.0}}});
  plate->enter_phase(0);
  Coupler coupler(*plate, nullptr, &s.excitation, dt, 1);
  // Read once at the start, then left alone while the pool churns (as a sensor between
  // its readings); its entry is freed and it must read as a point located afresh.
  const std::vector<SurfacePoint> early = {{0.21, 0.33}};
  LocatedPoints                   early_located, moving, fresh;
  std::vector<ResponseSample>     early_sample, fresh_sample;
  plate->locate(early, early_located);
  // 2000 points on a 40 x 50 grid over the container, each moved by 3 reuse radii per
  // window: a new entry each, every window.
  const int                 count = 2000;
  const double              step  = 3 * modal.shape_tolerance_m();
  std::vector<SurfacePoint> points(count);
  for (long n = 0; n < steps; ++n)
    {
      for (int k = 0; k < count; ++k)
        points[k] = {0.15 + 0.2 * (k % 40) / 40 + n * step, 0.15 + 0.2 * (k / 40) / 50};
      plate->locate(points, moving);
      coupler.advance(n * dt);
    }
  const long evaluations = modal.shape_evaluations();
  EXPECT_GE(evaluations, count * steps);
  EXPECT_LE(modal.shape_cache_bytes(), modal.memory_estimate_B(count));
  plate->response(early_located, early_sample);
  plate->locate(early, fresh);
  plate->response(fresh, fresh_sample);
  EXPECT_EQ(early_sample[0].displacement_m, fresh_sample[0].displacement_m);
  EXPECT_EQ(early_sample[0].velocity_m_s, fresh_sample[0].velocity_m_s);
  EXPECT_NE(fresh_sample[0].displacement_m, 0.0); // the hammer's wave has reached it
  std::printf("shape pool: %ld evaluations over %ld windows of %d moving points, pool of %ld "
              "entries, %.1f MB (estimate %.1f MB; freed only after 64 windows unused, up to %d)\n",
              evaluations,
              steps,
              count,
              modal.shape_entry_pool(),
              modal.shape_cache_bytes() / 1e6,
              modal.memory_estimate_B(count) / 1e6,
              128 * count);
}

TEST(ModalPlate, StaticCorrectionGivesTheFullComplianceAtItsPoints)
{
  // The paper's scene: the modes below 4 kHz and the static vectors over the container.
  const char *density = std::getenv("GRAINDAMP_STATIC_POINTS");
  // The band's own mesh (13 x 13 Q3, fem's automatic one) and cut-off (4), not the finer
  // ones the hammer's reach asks under the particles: the fem plate below is that mesh.
  const Scene s     = Scene::load(paper_scene,
                              {"Backend/Type=modal",
                                   "Backend/Modal/Cache=none",
                                   "Backend/FEM/Cell size=0.0384615385",
                                   "Backend/Modal/Cutoff factor=4",
                                   std::string("Backend/Modal/Static points per wavelength=") +
                                     (density ? density : "10")});
  const Scene bare  = Scene::load(paper_scene,
                                 {"Backend/Type=modal",
                                   "Backend/Modal/Cache=none",
                                   "Backend/FEM/Cell size=0.0384615385",
                                   "Backend/Modal/Cutoff factor=4",
                                   "Backend/Modal/Static correction=false"});
  auto        plate = s.make_plate(), truncated = bare.make_plate();
  auto       &modal = dynamic_cast<ModalPlate &>(*plate);
  FemPlate    fem(s.plate, FemPlate::automatic_resolution(s.plate, 1000, 3));
  // The compliance w(x)/F of a unit load at x: modal sum_r B_r(x)^2 / omega_r^2, fem's
  // static solve.
  // Over the first `count` basis vectors (all by default).
  auto modal_compliance = [](const ModalPlate &m, const SurfacePoint &x, int count = -1) {
    const std::vector<double> b = m.shapes_at(x);
    double                    g = 0;
    for (int r = 0; r < (count < 0 ? m.basis_size() : count); ++r)
      g += b[r] * b[r] / m.omega2()[r];
    return g;
  };
  auto full_compliance = [&](const SurfacePoint &x) {
    fem.prepare({1e-6, {{"run", 0.0, 1L, 0.0}}});
    fem.solve_static(fem.loads_at({x}, {1.0}));
    fem.advance(PlateLoads());
    std::vector<ResponseSample> w;
    fem.response_at({x}, w);
    return w[0].displacement_m;
  };
  // A grid point of the static correction (the container's corner), and points between.
  const SurfacePoint on{0.2, 0.2};
  const double       g_full = full_compliance(on), g_modal = modal_compliance(modal, on);
  const double       g_modes = modal_compliance(dynamic_cast<ModalPlate &>(*truncated), on);
  // The part the modes leave out (on soft springs most of the compliance is the springs').
  const double residual = g_full - g_modes;
  EXPECT_GT(residual, 0);
  EXPECT_NEAR((g_modal - g_modes) / residual, 1, 1e-3);
  std::printf("static correction: at a static point the %d modes leave out %.4e m/N of the "
              "compliance %.4e m/N; the %d static vectors give that part to %.1e\n",
              modal.kept_modes(),
              residual,
              g_full,
              modal.basis_size() - modal.kept_modes(),
              std::abs((g_modal - g_modes) / residual - 1));
  // Its energy: under a unit load at the point, at rest, the augmentation vectors hold
  // 1/2 F^T G_res F, G_res the part of the compliance the kept modes leave out. (The
  // truncated plate above keeps the heave's remainder as well, 0.3 % of that part at the
  // default cut-off; here it is one of the augmentation vectors.)
  {
    const double left_out = g_full - modal_compliance(modal, on, modal.kept_modes());
    modal.prepare({1e-6, {{"run", 0.0, 1L, 0.0}}});
    modal.solve_static(modal.loads_at({on}, {1.0}));
    EXPECT_NEAR(modal.static_correction_energy_J() / (0.5 * left_out), 1, 1e-3);
    std::printf("  its energy under 1 N there: %.6e J, 1/2 F^2 G_res = %.6e J\n",
                modal.static_correction_energy_J(),
                0.5 * left_out);
  }
  // Between the points, at the centres of the grid's squares (the farthest from every
  // point), and at the middle of their sides.
  const std::vector<SurfacePoint> &grid  = modal.static_points();
  const double                     pitch = grid[2].x_m - grid[1].x_m; // [0] is the hammer's
  double                           least = 1;
  for (const SurfacePoint &x : {SurfacePoint{grid[1].x_m + pitch / 2, grid[1].y_m + pitch / 2},
                                SurfacePoint{grid[2].x_m + pitch / 2, grid[2].y_m + pitch / 2},
                                SurfacePoint{grid[2].x_m + pitch / 2, grid[2].y_m},
                                SurfacePoint{grid[1].x_m + pitch / 3, grid[1].y_m + pitch / 4}})
    {
      const double full     = full_compliance(x);
      const double modes    = modal_compliance(dynamic_cast<ModalPlate &>(*truncated), x);
      const double captured = (modal_compliance(modal, x) - modes) / (full - modes);
      least                 = std::min(least, captured);
      std::printf("  between points (%.4f, %.4f), pitch %.4f m: the static vectors give %.2f %% "
                  "of the residual %.3e m/N\n",
                  x.x_m,
                  x.y_m,
                  pitch,
                  100 * captured,
                  full - modes);
    }
  EXPECT_GT(least, 0.98);
}

TEST(ModalPlate, ModeCacheHitsAndRecomputesACorruptFile)
{
  const std::string folder = fresh_folder("graindamp_mode_cache");
  PlateDescription  p;
  p.corner_stiffness_N_m = 500;
  C0ipResolution r;
  r.cells_x = r.cells_y = 6;
  ModalOptions o;
  o.cache_folder = folder;
  ModellingNeeds needs;
  needs.frequency_band_Hz = 400;
  const ModalPlate first = coarse_modal(p, r, o, needs), second = coarse_modal(p, r, o, needs);
  EXPECT_FALSE(first.mode_source().cache_hit);
  EXPECT_TRUE(second.mode_source().cache_hit);
  ASSERT_EQ(first.basis_size(), second.basis_size());
  for (int k = 0; k < first.basis_size(); ++k)
    EXPECT_EQ(first.omega2()[k], second.omega2()[k]);
  // A byte changed in the middle of the file: detected, recomputed, replaced.
  const std::string file = first.mode_source().file;
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(std::filesystem::file_size(file) / 2));
    f.put('\x5a');
  }
  const ModalPlate third = coarse_modal(p, r, o, needs);
  EXPECT_FALSE(third.mode_source().cache_hit);
  EXPECT_NE(third.mode_source().note.find("corrupt"), std::string::npos)
    << third.mode_source().note;
  const ModalPlate fourth = coarse_modal(p, r, o, needs);
  EXPECT_TRUE(fourth.mode_source().cache_hit);
  // A wider band needs more modes than the file holds: recomputed.
  needs.frequency_band_Hz = 900;
  const ModalPlate wider  = coarse_modal(p, r, o, needs);
  EXPECT_FALSE(wider.mode_source().cache_hit);
  EXPECT_GT(wider.kept_modes(), first.kept_modes());
  std::printf("mode cache: %d modes below %.0f Hz, a second plate loads them; a corrupt file: "
              "\"%s\"\n",
              first.kept_modes(),
              800.0,
              third.mode_source().note.c_str());
}

namespace
{
  // The largest local maximum of |A| (linear) within +-2 % of `expected`, by a parabola
  // through its bin and the neighbours; NaN if there is none (a mode that the sensor or the
  // hammer hardly sees shows no peak of its own).
  double
  peak_near(const Accelerance &a, const double expected)
  {
    const std::vector<std::complex<double>> &v    = a.accelerance[0];
    std::size_t                              best = 0;
    for (std::size_t k = 1; k + 1 < v.size(); ++k)
      if (std::abs(a.frequency_Hz[k] / expected - 1) < 0.02 &&
          std::abs(v[k]) > std::abs(v[k - 1]) && std::abs(v[k]) > std::abs(v[k + 1]) &&
          (best == 0 || std::abs(v[k]) > std::abs(v[best])))
        best = k;
    if (best == 0)
      {
        return std::numeric_limits<double>::quiet_NaN();
      }
    const double l = std::abs(v[best - 1]), c = std::abs(v[best]), r = std::abs(v[best + 1]);
    const double shift = 0.5 * (l - r) / (l - 2 * c + r);
    return a.frequency_Hz[best] + shift * (a.frequency_Hz[1] - a.frequency_Hz[0]);
  }
} // namespace

TEST(ModalPlate, SlowRestingSphereShiftsTheModesAsTheRitzReferenceSays)
{
  // One lead sphere, r = 20 mm, at rest at the centre of the paper's plate, a light contact
  // damping, the
  // paper's plate losses; a gentle hammer (0.02 N: the dynamic overlap stays within 1 % of
  // the static one), 2 s recorded. The reference: the Ritz solver (validation/ritz) with
  // the sphere as a mass on its Hertz spring linearised at its weight,
  // k = 3/2 m g / delta_0, extrapolated in the basis size (a point load converges as N^-2).
  // The sphere rests at the plate's centre (anywhere else the sagging plate would roll it),
  // and the container around it, the static correction's region, is sized so that its grid
  // has an odd number of squares: the centre is then the middle of a square, where the
  // correction is least exact.
  const std::string csv = graindamp::testing::scratch_path("sphere.csv");
  {
    std::ofstream out(csv);
    out << "x_m,y_m,z_m\n0.25,0.25,0.0251\n";
  }
  std::vector<std::string> scene_overrides = {"Backend/Type=modal",
                                              "Particles/Count=1",
                                              "Particles/Radius=0.02",
                                              "Particles/Arrangement=" + csv,
                                              "Particles/Tsuji/Plate damping coefficient=0.02",
                                              "Excitation/Peak force=0.02",
                                              "Excitation/Position x=0.13",
                                              "Excitation/Position y=0.21",
                                              "Sensors/Points=s:0.37,0.41",
                                              "Simulation/Settling time=1",
                                              "Simulation/End time=2",
                                              "Output/Plots=false"};
  if (const char *density = std::getenv("GRAINDAMP_STATIC_POINTS"))
    scene_overrides.push_back(std::string("Backend/Modal/Static points per wavelength=") + density);
  {
    const auto   probe   = Scene::load(paper_scene, scene_overrides).make_plate();
    const double pitch   = dynamic_cast<const ModalPlate &>(*probe).static_pitch_m();
    int          squares = 1;
    while (squares * pitch < 0.05) // room for the sphere, 4 cm across
      squares += 2;
    const std::string size = std::to_string(0.99999 * squares * pitch);
    scene_overrides.push_back("Container/Size x=" + size);
    scene_overrides.push_back("Container/Size y=" + size);
  }
  struct Run
  {
    Accelerance accelerance;
    double      max_overlap_m, x_m, y_m, mass_kg, wall_s;
    int         basis;
  };
  auto run = [&](const std::vector<std::string> &extra) {
    std::vector<std::string> o = scene_overrides;
    o.insert(o.end(), extra.begin(), extra.end());
    CoupledSimulation simulation(Scene::load(paper_scene, o));
    const RunResult   result = simulation.simulate();
    EXPECT_EQ(result.status, "ok");
    const ParticleArrays &p = simulation.dem()->particles();
    return Run{compute_accelerance(result.record.spectra, 0, 1000),
               result.contacts.max_overlap_m,
               p.x[0],
               p.y[0],
               simulation.dem()->mass(),
               result.wall_time_s,
               dynamic_cast<const ModalPlate &>(simulation.plate()).basis_size()};
  };
  const Scene       s   = Scene::load(paper_scene, scene_overrides);
  const Run         def = run({});
  const Accelerance a   = def.accelerance;
  // The linearised contact.
  const double m      = def.mass_kg;
  const double weight = m * s.simulation.gravity_m_s2;
  const double e_star =
    1 / ((1 - std::pow(s.particles.poissons_ratio, 2)) / s.particles.youngs_modulus_Pa +
         (1 - std::pow(s.plate.poissons_ratio, 2)) / s.plate.youngs_modulus_Pa);
  const double delta0 = std::pow(3 * weight / (4 * e_star * std::sqrt(0.02)), 2.0 / 3);
  const double k      = 1.5 * weight / delta0;
  EXPECT_LT(def.max_overlap_m / delta0, 1.01) << "a gentle excitation";
  // Ritz: plate alone and with the sphere, N = 24 and 28, extrapolated as N^-2.
  const ritz::RectangularPlate                plate{s.plate.length_x_m,
                                     s.plate.length_y_m,
                                     s.plate.thickness_m,
                                     s.plate.youngs_modulus_Pa,
                                     s.plate.density_kg_m3,
                                     s.plate.poissons_ratio,
                                     s.plate.corner_stiffness_N_m};
  const std::vector<ritz::AttachedOscillator> sphere = {{def.x_m, def.y_m, m, k}};
  const ritz::RitzModes bare = ritz::solve_free_plate_on_corner_springs(plate, 24);
  const ritz::RitzModes r20  = ritz::solve_free_plate_on_corner_springs(plate, 20, sphere);
  const ritz::RitzModes r24  = ritz::solve_free_plate_on_corner_springs(plate, 24, sphere);
  // The reference accelerance at the record's bins (validation/ritz/ritz_response.h: the
  // N = 24 and 28 frequencies extrapolated as N^-2, each mode damped by Eq. (1) by its
  // energy shares), read at its peaks as the record is: by a parabola through the largest
  // bin.
  const SurfacePoint  sensor = s.sensors[0].position, hammer = s.excitation.position();
  std::vector<double> natural_Hz;
  Accelerance         reference = a;
  reference.accelerance[0]      = ritz::point_accelerance(plate,
                                                     sphere,
                                                     {s.plate.mass_damping_1_s,
                                                           s.plate.stiffness_damping_s,
                                                           s.plate.corner_damping_N_s_m},
                                                     sensor.x_m,
                                                     sensor.y_m,
                                                     hammer.x_m,
                                                     hammer.y_m,
                                                     a.frequency_Hz,
                                                     {24, 28, 3000},
                                                     &natural_Hz);
  std::vector<double> omega;
  for (const double f : natural_Hz)
    omega.push_back(2 * M_PI * f);
  double                                 worst    = 0;
  int                                    compared = 0;
  std::vector<std::pair<double, double>> expected_peaks; // (natural, peak)
  for (std::size_t j = 3; j < omega.size() && omega[j] < 2 * M_PI * 900; ++j)
    {
      const double natural = omega[j] / (2 * M_PI);
      // The modes the sphere shifts: more than 1 % from every bare-plate mode, and not
      // within 3 % of another mode (their peaks merge).
      double nearest = 1, neighbour = 1;
      for (const double f : bare.frequencies_Hz)
        nearest = std::min(nearest, std::abs(natural / f - 1));
      for (std::size_t i = 3; i < omega.size(); ++i)
        if (i != j)
          neighbour = std::min(neighbour, std::abs(omega[i] / omega[j] - 1));
      if (nearest < 0.01 || neighbour < 0.03)
        continue;
      const double expected = peak_near(reference, natural);
      if (std::isnan(expected))
        continue;
      const double measured = peak_near(a, natural);
      expected_peaks.push_back({natural, expected});
      worst = std::isnan(measured) ? 1.0 : std::max(worst, std::abs(measured / expected - 1));
      ++compared;
      const double from_20 =
        (24.0 * 24 * r24.frequencies_Hz[j] - 20.0 * 20 * r20.frequencies_Hz[j]) /
        (24.0 * 24 - 20.0 * 20);
      std::printf("sphere-shifted mode: Ritz %.3f Hz (N = 24: %.3f; extrapolated from 20 and "
                  "24: %+.3f %%), its accelerance peak %.3f Hz, modal peak %.3f Hz: %+.3f %%\n",
                  natural,
                  r24.frequencies_Hz[j],
                  100 * (from_20 / natural - 1),
                  expected,
                  measured,
                  100 * (measured / expected - 1));
    }
  EXPECT_GE(compared, 2);
  EXPECT_LT(worst, 0.003);
  std::printf(
    "resting sphere at (%.4f, %.4f) (k = %.4g N/m, delta_0 = %.3g m, largest overlap %.4f delta_0): "
    "worst of %d shifted modes %.3f %%\n",
    def.x_m,
    def.y_m,
    k,
    delta0,
    def.max_overlap_m / delta0,
    compared,
    100 * worst);
  // How the worst converges with the cut-off, with and without the static correction.
  std::printf("cut-off factor | basis (with / without) | worst shifted peak, with | without | "
              "wall s (with)\n");
  for (const double factor : {1.25, 1.5, 2.0, 3.0, 4.0})
    {
      double      worst_of[2] = {0, 0}, wall = 0;
      std::string each;
      int         basis[2] = {0, 0};
      const int   sides[2] = {1, 0};
      for (const int with : sides)
        {
          const Run r =
            run({"Backend/Modal/Cutoff factor=" + std::to_string(factor),
                 std::string("Backend/Modal/Static correction=") + (with ? "true" : "false")});
          for (const auto &[natural, e] : expected_peaks)
            {
              const double error = peak_near(r.accelerance, natural) / e - 1;
              worst_of[with]     = std::max(worst_of[with], std::abs(error));
              each += " " + std::to_string(100 * error);
            }
          basis[with] = r.basis;
          if (with)
            wall = r.wall_s;
        }
      std::printf("%.2f | %d / %d | %.3f %% | %.3f %% | %.2f  (each, with and without:%s)\n",
                  factor,
                  basis[1],
                  basis[0],
                  100 * worst_of[1],
                  100 * worst_of[0],
                  wall,
                  each.c_str());
    }
}
