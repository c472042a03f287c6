// DEM benchmark: a dense bed of 1000 lead spheres shaken by the rigid floor.
//
// The scene is validation/scenes/shaken_bed.prm (Table 1 lead, r = 4 mm, a 10 x 10 x 10
// lattice at 10 mm in a 100 x 100 x 100 mm container): it settles once, then the shaken
// phase (50 Hz, 0.5 mm, dt = 1 us, 20 000 steps, one core) is run `--repeat` times from
// the same settled state. Prints particle-steps per second of each repetition, their
// median, and the time split (neighbour search, contacts, integration).
//
//   build/validation/bench_dem [--repeat 5] [--steps 20000] [--settle 0.5] [--set "A/B=v"]...
#include "src/coupling/coupled_simulation.h"
#include "src/coupling/coupler.h"
#include "src/coupling/scene.h"
#include "src/dem/dem.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace graindamp;

namespace
{
  struct Phase
  {
    double     seconds = 0;
    DemTimings parts;
    double     contacts_per_step = 0;
  };

  // Steps DEM and floor through the coupler, one DEM step per floor step, from t0.
  Phase
  run(DemModel &dem, PlateModel &plate, const double dt, const double t0, const long steps)
  {
    plate.prepare({dt, {{"bench", t0, steps, 0.0}}});
    Coupler          coupler(plate, &dem, nullptr, dt, 1);
    const DemTimings before = dem.timings();
    const auto       stats  = dem.statistics();
    const auto       start  = std::chrono::steady_clock::now();
    for (long n = 0; n < steps; ++n)
      coupler.advance(t0 + n * dt);
    Phase p;
    p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    p.parts   = dem.timings() - before;
    p.contacts_per_step = (dem.statistics().particle_particle - stats.particle_particle) / steps;
    return p;
  }
} // namespace

int
main(int argc, char **argv)
{
  int                      repeat = 5;
  long                     steps  = 20000;
  double                   settle = 0.5;
  std::vector<std::string> overrides;
  for (int k = 1; k < argc; ++k)
    {
      const bool has_value = k + 1 < argc;
      if (!std::strcmp(argv[k], "--set") && has_value)
        overrides.push_back(argv[++k]);
      else if (!std::strcmp(argv[k], "--repeat") && has_value)
        repeat = std::atoi(argv[++k]);
      else if (!std::strcmp(argv[k], "--steps") && has_value)
        steps = std::atol(argv[++k]);
      else if (!std::strcmp(argv[k], "--settle") && has_value)
        settle = std::atof(argv[++k]);
      else
        {
          std::fprintf(stderr,
                       "usage: bench_dem [--repeat N] [--steps N] [--settle S] [--set A/B=v]...\n");
          return 2;
        }
    }

  // 1. The scene, through the same parameter code as `graindamp run`.
  const std::string file  = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/shaken_bed.prm";
  const Scene       scene = Scene::load(file, overrides);
  const double      dt    = scene.simulation.time_step_s;

  // 2. Settle on the motionless floor, with the scene's settling damping.
  DemModel dem    = *create_particles(scene);
  auto     shaker = scene.make_plate();
  dem.set_settling_damping(scene.simulation.settling_damping_1_s);
  run(dem, *shaker, dt, -settle, static_cast<long>(settle / dt));
  dem.set_settling_damping(0);
  std::printf("settled %zu particles for %.2f s: %.0f particle-particle contacts\n",
              dem.particles().size(),
              settle,
              dem.statistics().particle_particle / std::max<long>(1, dem.statistics().steps));

  // 3. The shaken phase, repeated from the same settled state.
  std::vector<double> rates;
  Phase               last;
  for (int r = 0; r < repeat; ++r)
    {
      DemModel copy  = dem;
      auto     floor = scene.make_plate();
      last           = run(copy, *floor, dt, 0.0, steps);
      rates.push_back(copy.particles().size() * steps / last.seconds);
      std::printf("repetition %d: %.4g particle-steps/s (%.3f s, %.0f contacts/step)\n",
                  r + 1,
                  rates.back(),
                  last.seconds,
                  last.contacts_per_step);
    }
  std::sort(rates.begin(), rates.end());
  const double median = rates[rates.size() / 2];
  const double total  = last.seconds;
  std::printf(
    "median: %.4g particle-steps/s over %d repetitions (target 2.5e7, 2x LAMMPS 1.25e7)\n",
    median,
    repeat);
  std::printf("time split of the last repetition: neighbour search %.1f%%, contacts %.1f%% "
              "(of which reading the floor %.1f%%), integration %.1f%%, other %.1f%%\n",
              100 * last.parts.neighbour_s / total,
              100 * last.parts.contacts_s / total,
              100 * last.parts.coupling_s / total,
              100 * last.parts.integration_s / total,
              100 *
                (total - last.parts.neighbour_s - last.parts.contacts_s -
                 last.parts.integration_s) /
                total);
  return median >= 2.5e7 ? 0 : 1;
}
