// The coupling's error on a persistent contact (src/coupling/coupler.h): a heavy lead sphere
// (r = 20 mm, 0.38 kg) at rest on the paper's plate's centre, the plate in its static
// equilibrium under the sphere's weight, its contact elastic (no damping), set moving down at
// 1 mm/s: it oscillates on its contact and the plate with it, and the contact never opens. The
// particles see the surface and the plate receives their loads each in its own time levels; what
// the particles saw the plate do minus what it received is the coupling defect, the coupling's
// error in the energy balance. On the two plates that hold a step's load over the step
// (`modal`, with its shapes in double so that their float rounding does not hide the
// error, and a coarse `fem`, to keep the test short; the sphere in a 100 mm box, which keeps
// modal's static correction to the box):
// - the defect's largest magnitude over 10 ms falls as dt^2 (the coupling's order): the
//   trapezoidal rule on the DEM's levels, its end predicted (an O(dt) lag held the force
//   dt/2 late before, a negative damping k dt / 2);
// - with the plate stepping 8 DEM steps at a time, the defect it makes over the second half
//   of the run is no larger than over the first: the coupling's energy error does not grow
//   from one oscillation of the contact to the next.
#include "src/coupling/coupler.h"
#include "src/coupling/scene.h"
#include "src/dem/contact/pair_properties.h"
#include "src/dem/dem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace graindamp;

namespace
{
  const std::string paper = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";

  // The coupling defect at `samples` equal intervals of a run of `end_s`.
  std::vector<double>
  defect_history(const std::string &backend,
                 const double       dem_step_s,
                 const int          substeps,
                 const double       end_s,
                 const int          samples = 40)
  {
    const Scene s = Scene::load(paper,
                                {"Backend/Type=" + backend,
                                 "Backend/Modal/Shape precision=double",
                                 "Backend/FEM/Cell size=0.125",
                                 "Particles/Count=1",
                                 "Particles/Radius=0.02",
                                 "Particles/Tsuji/Plate damping coefficient=0",
                                 "Container/Height=0.05"});
    // The overlap under the sphere's weight, W = 4/3 E* sqrt(r) delta^(3/2).
    const double r      = s.particles.radius_m,
                 weight = s.particles.mass_kg() * s.simulation.gravity_m_s2;
    const double e_star =
      1 / ((1 - std::pow(s.particles.poissons_ratio, 2)) / s.particles.youngs_modulus_Pa +
           (1 - std::pow(s.plate.poissons_ratio, 2)) / s.plate.youngs_modulus_Pa);
    const double overlap = std::pow(weight / (4.0 / 3.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
    // The plate at rest under the weight, the sphere on it with that overlap, moving down.
    auto plate = s.make_plate();
    plate->prepare({substeps * dem_step_s, {{"run", 0.0, 0, 0.0}}});
    plate->enter_phase(0);
    const SurfacePoint centre{0.25, 0.25};
    plate->solve_static(plate->loads_at({centre}, {-weight}));
    std::vector<SurfaceState> surface;
    plate->surface_at({centre}, surface);
    DemModel dem(s.particles,
                 BoundaryMaterial::isotropic(s.plate.youngs_modulus_Pa, s.plate.poissons_ratio),
                 s.container,
                 s.simulation.gravity_m_s2,
                 {{centre.x_m, centre.y_m, surface[0].height_m + r - overlap}});
    dem.particles().vz[0] = -1e-3;
    Coupler             coupler(*plate, &dem, nullptr, dem_step_s, substeps);
    const long          windows = std::lround(end_s / (substeps * dem_step_s));
    std::vector<double> history;
    for (long n = 0; n < windows; ++n)
      {
        coupler.advance(n * substeps * dem_step_s);
        if ((n + 1) % (windows / samples) == 0)
          history.push_back(coupler.coupling_defect_J());
      }
    EXPECT_GT(dem.statistics().particle_plate, 0);
    EXPECT_EQ(dem.statistics().particle_plate, static_cast<double>(dem.statistics().steps))
      << "the contact never opens";
    return history;
  }

  double
  largest_magnitude(const std::vector<double> &values)
  {
    double largest = 0;
    for (const double v : values)
      largest = std::max(largest, std::abs(v));
    return largest;
  }

  class CouplingOrder : public ::testing::TestWithParam<std::string>
  {};
} // namespace

TEST_P(CouplingOrder, TheDefectOnAPersistentContactFallsAsTheStepSquared)
{
  std::vector<double> peaks;
  for (const double dt : {8e-7, 4e-7, 2e-7})
    peaks.push_back(largest_magnitude(defect_history(GetParam(), dt, 1, 0.004)));
  for (std::size_t k = 1; k < peaks.size(); ++k)
    {
      const double order = std::log2(peaks[k - 1] / peaks[k]);
      EXPECT_GT(order, 1.8) << "from dt = " << 8e-7 / (1 << (k - 1)) << " s";
      std::printf("%s: largest |defect| over 4 ms %.3e J at dt = %.1e s, %.3e J at %.1e s: "
                  "order %.2f\n",
                  GetParam().c_str(),
                  peaks[k - 1],
                  8e-7 / (1 << (k - 1)),
                  peaks[k],
                  8e-7 / (1 << k),
                  order);
    }
}

TEST_P(CouplingOrder, TheDefectPerOscillationDoesNotGrow)
{
  // 8 DEM steps of 2e-7 s per plate step, 20 ms: some 7 oscillations of the sphere on its
  // contact (the coupled mode near 350 Hz) and hundreds of the plate's local ones (the first
  // sample, after 0.5 ms, is the start of the first half).
  const std::vector<double> d     = defect_history(GetParam(), 2e-7, 8, 0.02);
  const std::size_t         half  = d.size() / 2;
  const double              first = d[half] - d[1], second = d.back() - d[half];
  EXPECT_LE(std::abs(second), std::abs(first) + 1e-14);
  std::printf("%s, 8 DEM steps per plate step: defect %.3e J after 1 ms, %.3e J at 10 ms, "
              "%.3e J at 20 ms: %.3e J over the first half, %.3e J over the second\n",
              GetParam().c_str(),
              d[1],
              d[half],
              d.back(),
              first,
              second);
}

INSTANTIATE_TEST_SUITE_P(PlatesThatHoldTheLoadOverTheStep,
                         CouplingOrder,
                         ::testing::Values("modal", "fem"),
                         [](const ::testing::TestParamInfo<std::string> &param) {
                           return param.param;
                         });
