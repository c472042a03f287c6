// FDTD benchmark: the paper's scene on the `fdtd` backend at 5 mm.
//
// 1. The bare plate update over the scene's grid and time step: grid-point updates per
//    second (median of --repeat runs of --steps steps, before and after the coupled run:
//    the machine may be shared). Target: >= 1e9 on one core.
// 2. The coupled scene (settling, then the run) through the coupling driver: wall time of
//    the run after settling and its split (plate, DEM, coupling, output), and its ratio to
//    the bare plate update over the same grid and number of steps. Target: <= 2.
//
//   build/validation/bench_fdtd [--repeat 5] [--steps 20000] [--plate-only] [--set "A/B=v"]...
#include "fdtd/fdtd_plate.h"

#include "src/base/parameters.h"
#include "src/coupling/coupled_simulation.h"
#include "src/coupling/scene.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "validation/bare_fdtd_rate.h"

using namespace graindamp;

namespace
{
  double
  seconds(const std::chrono::steady_clock::time_point start)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
} // namespace

int
main(int argc, char **argv)
{
  int                      repeat = 5;
  long                     steps  = 20000;
  std::vector<std::string> overrides;
  bool                     plate_only = false;
  for (int k = 1; k < argc; ++k)
    {
      const bool has_value = k + 1 < argc;
      if (!std::strcmp(argv[k], "--plate-only"))
        plate_only = true;
      else if (!std::strcmp(argv[k], "--repeat") && has_value)
        repeat = std::atoi(argv[++k]);
      else if (!std::strcmp(argv[k], "--steps") && has_value)
        steps = std::atol(argv[++k]);
      else if (!std::strcmp(argv[k], "--set") && has_value)
        overrides.push_back(argv[++k]);
      else
        {
          std::fprintf(
            stderr, "usage: bench_fdtd [--repeat N] [--steps N] [--plate-only] [--set A/B=v]...\n");
          return 2;
        }
    }
  const std::string file  = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";
  const Scene       scene = Scene::load(file, overrides);

  // The bare plate update, same grid and step, no loads: `repeat` runs of `steps` steps.
  const double spacing    = scene.parameters->get_double("Backend/FDTD/Grid spacing");
  auto         bare_rates = [&](const double dt, std::vector<double> &rates) {
    for (int r = 0; r < repeat; ++r)
      rates.push_back(bench::bare_fdtd_rate(scene.plate, spacing, dt, steps));
  };

  // The coupled scene fixes the time step and the number of steps. The machine is shared:
  // the bare update is timed both before and after the coupled run, and the ratio uses
  // the median of all those runs.
  CoupledSimulation   simulation(scene);
  const double        dt     = simulation.time_step().time_step_s;
  const int           points = dynamic_cast<const FdtdPlate &>(simulation.plate()).grid().size();
  std::vector<double> rates;
  bare_rates(dt, rates);
  const auto      start  = std::chrono::steady_clock::now();
  const RunResult result = plate_only ? RunResult() : simulation.simulate();
  const double    total  = seconds(start);
  if (!plate_only)
    bare_rates(dt, rates);
  std::sort(rates.begin(), rates.end());
  const double rate       = rates[rates.size() / 2];
  const double bare_run_s = double(points) * result.steps / rate;

  std::printf("grid %d points, dt %.4g s\n", points, dt);
  std::printf("bare plate update: median %.4g grid-point updates/s over %zu runs of %ld steps "
              "(target 1e9); min %.4g, max %.4g\n",
              rate,
              rates.size(),
              steps,
              rates.front(),
              rates.back());
  if (plate_only)
    return rate >= 1e9 ? 0 : 1;
  std::printf("coupled scene: %ld steps after settling in %.3f s (settling %ld steps in %.3f s; "
              "whole simulate() %.3f s)\n",
              result.steps,
              result.wall_time_s,
              result.settle_steps,
              result.settle_wall_time_s,
              total);
  const RunTimings &t = result.timings;
  std::printf("  split: plate %.3f s (%.1f%%), DEM %.3f s (%.1f%%), coupling %.3f s (%.1f%%), "
              "output %.3f s (%.1f%%)\n",
              t.plate_s,
              100 * t.plate_s / result.wall_time_s,
              t.dem_s,
              100 * t.dem_s / result.wall_time_s,
              t.coupling_s,
              100 * t.coupling_s / result.wall_time_s,
              t.output_s,
              100 * t.output_s / result.wall_time_s);
  std::printf("  ratio to the bare plate update over the same steps: %.3f (target <= 2)\n",
              result.wall_time_s / bare_run_s);
  std::printf("  energy balance error %.3g\n", result.energy.balance_error());
  return rate >= 1e9 && result.wall_time_s / bare_run_s <= 2 ? 0 : 1;
}
