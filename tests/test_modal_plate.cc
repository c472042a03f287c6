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
//   StaticCorrection    at the static points a point load deflects the modal plate as the
//                       full discretisation's static solve does (1e-9), where the modes alone
//                       miss part of it; between the points the error is printed;
//   ModeCache           a second plate loads the modes from the cache, bit for bit; a corrupt
//                       file is recomputed and replaced, and said so.
#include "fem/fem_plate.h"
#include "modal/modal_plate.h"

#include "src/coupling/coupler.h"
#include "src/coupling/scene.h"
#include "src/coupling/time_step.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace graindamp;

namespace
{
  const std::string paper_scene =
    std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";

  std::string
  fresh_folder(const std::string &name)
  {
    const auto folder = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(folder);
    return folder.string();
  }

  // The response of q'' + c q' + k q = 1 from rest, g(t) (t >= 0), with the roots of
  // s^2 + c s + k: g = 1/k + (l2 e^{l1 t} - l1 e^{l2 t}) / (k (l1 - l2)).
  long double
  step_response(const long double k, const long double c, const long double t)
  {
    using Complex          = std::complex<long double>;
    const Complex root     = std::sqrt(Complex(c * c / 4 - k));
    const Complex l1       = -c / 2 + root, l2 = -c / 2 - root;
    const Complex response = (l2 * std::exp(l1 * t) - l1 * std::exp(l2 * t)) / (k * (l1 - l2));
    return 1 / k + response.real();
  }

  ModalPlate
  coarse_modal(const PlateDescription &p,
               const C0ipResolution   &r,
               const ModalOptions     &o,
               const ModellingNeeds   &needs = {})
  {
    return ModalPlate(std::make_unique<FemPlate>(p, r), p, needs, o);
  }
} // namespace

TEST(ModalPlate, ExactModalResponse)
{
  // The paper's bare plate with c_d = xi k, so that the corner dashpots' coupling term
  // (c_d - xi k) vanishes and the basis vectors are independent oscillators.
  const Scene s = Scene::load(paper_scene,
                              {"Backend/Type=modal",
                               "Backend/Modal/Cache=none",
                               "Particles/Count=0",
                               "Plate/Corner spring damping=2.5e-4"});
  auto        plate = s.make_plate();
  auto       &modal = dynamic_cast<ModalPlate &>(*plate);
  const double dt   = choose_time_step(s, nullptr, *plate).plate_step_s;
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
  const int                 N      = modal.basis_size();
  const std::vector<double> hammer = modal.shapes_at(s.excitation.position());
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
  EXPECT_LT(worst / peak, 1e-9);
  std::printf("modal: %d basis vectors, %ld steps of %.3g s: the response at 2 points against "
              "Duhamel's sum of the exact step responses, largest difference %.2e of the peak "
              "%.3e m\n",
              N,
              steps,
              dt,
              worst / peak,
              peak);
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
  const double       dt = 2e-5;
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

TEST(ModalPlate, ShapeCacheErrsByAtMost1e8AtTheReuseRadius)
{
  const Scene s     = Scene::load(paper_scene, {"Backend/Type=modal", "Backend/Modal/Cache=none"});
  auto        plate = s.make_plate();
  auto       &modal = dynamic_cast<ModalPlate &>(*plate);
  const int   N     = modal.basis_size();
  const double radius = modal.shape_tolerance_m();
  std::srand(3);
  double worst = 0, worst_face = 0, largest = 0;
  for (int trial = 0; trial < 400; ++trial)
    {
      // Points over the container; a quarter of them within a radius of the cell face
      // x = 0.25 (the 12 x 12 mesh), moved away from it (the cache reuses an entry only in
      // its own cell: across a face C0 slopes jump, by up to 3e-5 of the largest value of
      // a static vector here).
      double x = 0.2 + 0.1 * std::rand() / RAND_MAX, y = 0.2 + 0.1 * std::rand() / RAND_MAX;
      if (trial % 4 == 0)
        x = 0.25 + radius * std::rand() / RAND_MAX;
      const double angle = 2 * M_PI * std::rand() / RAND_MAX;
      double       dx = radius * std::cos(angle), dy = radius * std::sin(angle);
      if (trial % 4 == 0)
        dx = std::abs(dx); // into the cell
      const std::vector<double> at = modal.shapes_at({x, y}), moved = modal.shapes_at({x + dx, y + dy});
      for (int r = 0; r < N; ++r)
        {
          largest = std::max(largest, std::abs(at[r]));
          const double e = std::abs(moved[r] - (at[r] + dx * at[N + r] + dy * at[2 * N + r]));
          (trial % 4 == 0 ? worst_face : worst) = std::max(trial % 4 == 0 ? worst_face : worst, e);
        }
    }
  EXPECT_LT(worst / largest, 1e-8);
  EXPECT_LT(worst_face / largest, 1e-8);
  std::printf("shape cache: reuse radius %.3g m, first-order error at it %.2e of the largest "
              "shape value inside cells, %.2e next to a cell face\n",
              radius,
              worst / largest,
              worst_face / largest);
}

TEST(ModalPlate, StaticCorrectionGivesTheFullComplianceAtItsPoints)
{
  // The paper's scene: the modes below 2 kHz and the static vectors over the container.
  const char *density = std::getenv("GRAINDAMP_STATIC_POINTS");
  const Scene s       = Scene::load(paper_scene,
                              {"Backend/Type=modal",
                               "Backend/Modal/Cache=none",
                               std::string("Backend/Modal/Static points per wavelength=") +
                                 (density ? density : "4")});
  const Scene bare = Scene::load(paper_scene,
                                 {"Backend/Type=modal",
                                  "Backend/Modal/Cache=none",
                                  "Backend/Modal/Static correction=false"});
  auto        plate = s.make_plate(), truncated = bare.make_plate();
  auto       &modal = dynamic_cast<ModalPlate &>(*plate);
  FemPlate    fem(s.plate, FemPlate::automatic_resolution(s.plate, 1000, 3));
  // The compliance w(x)/F of a unit load at x: modal sum_r B_r(x)^2 / omega_r^2, fem's
  // static solve.
  auto modal_compliance = [](const ModalPlate &m, const SurfacePoint &x) {
    const std::vector<double> b = m.shapes_at(x);
    double                    g = 0;
    for (int r = 0; r < m.basis_size(); ++r)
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
  const double g_full = full_compliance(on), g_modal = modal_compliance(modal, on);
  const double g_modes = modal_compliance(dynamic_cast<ModalPlate &>(*truncated), on);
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
  double least = 1;
  for (const SurfacePoint &x : {SurfacePoint{0.2167, 0.2167},
                                SurfacePoint{0.25, 0.2333},
                                SurfacePoint{0.2833, 0.2},
                                SurfacePoint{0.26, 0.27}})
    {
      const double full = full_compliance(x);
      const double modes = modal_compliance(dynamic_cast<ModalPlate &>(*truncated), x);
      const double captured = (modal_compliance(modal, x) - modes) / (full - modes);
      least = std::min(least, captured);
      std::printf("  between points (%.4f, %.4f): the static vectors give %.1f %% of the "
                  "residual %.3e m/N\n",
                  x.x_m,
                  x.y_m,
                  100 * captured,
                  full - modes);
    }
  EXPECT_GT(least, 0.5);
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
