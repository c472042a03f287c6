// Threads benchmark: the speed-up of one scene on two threads over one, and the DEM's rate
// per particle as the bed grows.
//
// Cases (medians of --repeat runs, one and two threads alternating, in one process; the
// "paired" figure is the median of each repetition's own ratio):
//   static-bed  10 000 lead spheres (r = 4 mm) settled on the rigid floor in a 200 x 200 mm
//               box (settled once and kept in the build folder): particle-steps per second
//               on 1 and 2 threads. Target: 2 threads >= 1.7 x one.
//   shaken-bed  validation/scenes/shaken_bed.prm (1000 spheres, the floor at 50 Hz,
//               0.5 mm). Target: >= 1.5 x.
//   sizes       the settled bed cut to 1000, as it is (10 000), and tiled to 100 000
//               spheres (ten copies side by side): particle-steps per second on 1 and 2
//               threads, and the memory per particle at 100 000 (the process's resident
//               size before and after the bed is made and stepped). The rate per particle
//               should stay within 20 % as the bed grows; at most 1 kB per particle.
//   fdtd        the bare `fdtd` plate on a 401 x 401 grid: grid-point updates per second.
//               Target: >= 1.7 x.
//   modal       the paper's scene on `modal` with 2000 spheres of 4 mm in a 200 x 200 mm
//               box: plate steps per second of the run after settling (each repetition
//               settles afresh). Target: >= 1.5 x.
//
//   build/validation/bench_threads [--case NAME]... [--repeat 5] [--threads 2] [--profile]
//                                  [--size N]
// (--profile: the runs on --threads only, for a profiler; --size N: the sizes case's bed of
// N spheres only.)
// Exit status 1 if a target is missed.
#include "src/base/binary_io.h"
#include "src/base/mpi_session.h"
#include "src/base/threads.h"
#include "src/coupling/checkpoint.h"
#include "src/coupling/coupled_simulation.h"
#include "src/coupling/coupler.h"
#include "src/coupling/scene.h"
#include "src/dem/dem.h"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "validation/bare_fdtd_rate.h"

using namespace graindamp;

namespace
{
  double
  seconds_since(const std::chrono::steady_clock::time_point start)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  double
  median(std::vector<double> values)
  {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
  }

  // The process's resident memory (bytes), from /proc/self/statm: with what the allocator
  // keeps of freed temporaries.
  double
  resident_bytes()
  {
    std::ifstream statm("/proc/self/statm");
    long          pages = 0, resident = 0;
    statm >> pages >> resident;
    return static_cast<double>(resident) * 4096.0;
  }

  // The bytes the heap holds in use (glibc's mallinfo2: its arena and its mapped blocks).
  double
  live_heap_bytes()
  {
    const struct mallinfo2 info = mallinfo2();
    return static_cast<double>(info.uordblks) + static_cast<double>(info.hblkhd);
  }

  // Steps the DEM on its floor through the coupler, one DEM step per floor step, from t0;
  // the wall time.
  double
  step(DemModel &dem, PlateModel &floor, const double dt, const double t0, const long steps)
  {
    floor.prepare({dt, {{"bench", t0, steps, 0.0}}});
    Coupler    coupler(floor, &dem, nullptr, dt, 1);
    const auto start = std::chrono::steady_clock::now();
    for (long n = 0; n < steps; ++n)
      coupler.advance(t0 + n * dt);
    return seconds_since(start);
  }

  // Medians of `measure` (a rate) on 1 and on `threads` threads, alternating; and the
  // median of each repetition's own ratio, its two runs side by side in time (on a shared
  // machine the neighbours' load drifts between repetitions more than within one).
  struct SpeedUp
  {
    double one = 0, many = 0, paired = 0;
    double
    ratio() const
    {
      return many / one;
    }
  };
  // --profile: only the many threads' runs (for a profiler); --size N: of the sizes case,
  // only the bed of N spheres (1000, 10000 or 100000).
  bool profile_only = false;
  int  only_size    = 0;

  SpeedUp
  alternate(const int repeat, const int threads, const std::function<double()> &measure)
  {
    std::vector<double> one, many;
    for (int r = 0; r < repeat; ++r)
      {
        threads::use(1);
        if (!profile_only)
          one.push_back(measure());
        threads::use(threads);
        many.push_back(measure());
      }
    if (profile_only)
      return {0, median(many), 0}; // no one-thread side
    std::vector<double> pairs;
    for (std::size_t r = 0; r < many.size(); ++r)
      pairs.push_back(many[r] / one[r]);
    return {median(one), median(many), median(pairs)};
  }

  bool
  report(const char *what, const SpeedUp s, const int threads, const double target)
  {
    if (profile_only)
      {
        // No one-thread side to compare with, and no verdict.
        std::printf("%s: %d threads %.4g (--profile: no speed-up measured)\n",
                    what,
                    threads,
                    s.many);
        return true;
      }
    const bool met = s.ratio() >= target;
    std::printf("%s: 1 thread %.4g, %d threads %.4g: %.2f x, paired %.2f x (target %.1f x: %s)\n",
                what,
                s.one,
                threads,
                s.many,
                s.ratio(),
                s.paired,
                target,
                met ? "met" : "missed");
    return met;
  }

  // ------------------------------------------------------------------ the beds

  std::string
  scene_file(const char *name)
  {
    return std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/" + name;
  }

  // The static bed's scene: shaken_bed.prm's lead spheres, 10 000 of them from a lattice
  // in a 200 x 200 mm box on a motionless floor.
  Scene
  static_bed_scene()
  {
    return Scene::load(scene_file("shaken_bed.prm"),
                       {"Plate/Length x=1.2",
                        "Plate/Length y=1.2",
                        "Particles/Count=10000",
                        "Particles/Lattice spacing=0.0085",
                        "Particles/Lattice jitter=0.5",
                        "Container/Size x=0.2",
                        "Container/Size y=0.2",
                        "Container/Height=0.2",
                        "Backend/Rigid/Motion amplitude=0"});
  }

  // The static bed, settled for 0.15 s with the scene's settling damping; kept in the
  // benchmark's build folder after the first run, under the checkpoint format's number (a
  // bed kept by another build that does not load is settled again).
  DemModel
  settled_static_bed(const Scene &scene)
  {
    const std::string cache = std::string(GRAINDAMP_BENCH_FOLDER) + "/bench_threads_static_bed." +
                              std::to_string(checkpoint::checkpoint_format) + ".bin";
    DemModel     dem = *create_particles(scene);
    const double dt  = scene.simulation.time_step_s;
    if (std::ifstream in{cache, std::ios::binary})
      try
        {
          DemModel kept = dem;
          kept.load_state(in);
          return kept;
        }
      catch (const std::exception &e)
        {
          std::printf("the kept bed is of another build (%s)\n", e.what());
        }
    std::printf("settling the static bed once (kept in %s)...\n", cache.c_str());
    auto floor = scene.make_plate();
    dem.set_settling_damping(scene.simulation.settling_damping_1_s);
    step(dem, *floor, dt, -0.15, static_cast<long>(0.15 / dt));
    dem.set_settling_damping(0);
    dem.reset_statistics();
    std::ofstream out(cache, std::ios::binary);
    dem.save_state(out);
    return dem;
  }

  // `bed`'s particles, kept where `keep` says, or copied `copies` times side by side
  // (shifted by the box's width in x), at rest, in a box that holds them all.
  DemModel
  reshaped_bed(const Scene                             &scene,
               const DemModel                          &bed,
               const std::function<bool(const Vec3 &)> &keep,
               const int                                copies)
  {
    const ParticleArrays &p     = bed.particles();
    ContainerGeometry     box   = scene.container;
    const double          width = box.x_max_m - box.x_min_m;
    std::vector<Vec3>     positions;
    for (int c = 0; c < copies; ++c)
      for (std::size_t i = 0; i < p.size(); ++i)
        if (const Vec3 at{p.x[i] + c * width, p.y[i], p.z[i]}; keep(at))
          positions.push_back(at);
    box.x_max_m += (copies - 1) * width;
    const BoundaryMaterial boundary =
      BoundaryMaterial::isotropic(scene.plate.youngs_modulus_Pa, scene.plate.poissons_ratio);
    return DemModel(scene.particles, boundary, box, scene.simulation.gravity_m_s2, positions);
  }

  // Steps `bed` itself `steps` steps from t = 0.
  void
  step_in_place(DemModel &bed, const Scene &scene, const long steps)
  {
    auto floor = scene.make_plate();
    step(bed, *floor, scene.simulation.time_step_s, 0.0, steps);
  }

  // Particle-steps per second of `steps` steps of a copy of `bed`; the particle-particle
  // contacts per step and the split of the DEM's time into `contacts` and `split`.
  double
  rate(const Scene &scene, const DemModel &bed, const long steps, double *contacts = nullptr)
  {
    DemModel     copy    = bed;
    auto         floor   = scene.make_plate();
    const double seconds = step(copy, *floor, scene.simulation.time_step_s, 0.0, steps);
    if (contacts)
      *contacts = (copy.statistics().particle_particle - bed.statistics().particle_particle) /
                  static_cast<double>(steps);
    return copy.particles().size() * steps / seconds;
  }

  // ------------------------------------------------------------------ the cases

  bool
  static_bed_case(const int repeat, const int threads)
  {
    const Scene    scene    = static_bed_scene();
    const DemModel bed      = settled_static_bed(scene);
    double         contacts = 0;
    rate(scene, bed, 100, &contacts);
    std::printf("static bed: %zu particles, %.0f particle-particle contacts per step\n",
                bed.particles().size(),
                contacts);
    const SpeedUp s = alternate(repeat, threads, [&] { return rate(scene, bed, 2000); });
    return report("static bed, particle-steps/s", s, threads, 1.7);
  }

  bool
  shaken_bed_case(const int repeat, const int threads)
  {
    const Scene  scene = Scene::load(scene_file("shaken_bed.prm"));
    const double dt    = scene.simulation.time_step_s;
    DemModel     bed   = *create_particles(scene);
    auto         still = scene.make_plate();
    bed.set_settling_damping(scene.simulation.settling_damping_1_s);
    step(bed, *still, dt, -scene.simulation.settling_time_s, scene.simulation.settling_time_s / dt);
    bed.set_settling_damping(0);
    const SpeedUp s = alternate(repeat, threads, [&] { return rate(scene, bed, 10000); });
    return report("shaken bed, particle-steps/s", s, threads, 1.5);
  }

  bool
  sizes_case(const int repeat, const int threads)
  {
    const Scene    scene  = static_bed_scene();
    const DemModel bed    = settled_static_bed(scene);
    const double   centre = 0.5 * (scene.container.x_min_m + scene.container.x_max_m);
    const double   half   = 0.5 * 0.2 / std::sqrt(10.0);
    const auto     near   = [&](const Vec3 &at) {
      return std::abs(at.x - centre) < half && std::abs(at.y - centre) < half;
    };
    const auto          all = [](const Vec3 &) { return true; };
    std::vector<double> per_particle;
    bool                flat = true;
    for (const int size : {1000, 10000, 100000})
      {
        if (only_size > 0 && size != only_size)
          continue;
        // The memory of the bed and of its stepping, before the copies the rates step.
        const double before = resident_bytes(), live_before = live_heap_bytes();
        DemModel     shaped = size == 1000  ? reshaped_bed(scene, bed, near, 1) :
                              size == 10000 ? bed :
                                              reshaped_bed(scene, bed, all, 10);
        step_in_place(shaped, scene, 20);
        const double bytes = (resident_bytes() - before) / shaped.particles().size();
        const double live  = (live_heap_bytes() - live_before) / shaped.particles().size();
        const long steps = std::max(100L, 20000000L / static_cast<long>(shaped.particles().size()));
        double     contacts = 0;
        rate(scene, shaped, 10, &contacts);
        const SpeedUp s = alternate(repeat, threads, [&] { return rate(scene, shaped, steps); });
        if (profile_only)
          {
            std::printf("%zu particles: %.4g particle-steps/s on %d threads (--profile)\n",
                        shaped.particles().size(),
                        s.many,
                        threads);
            continue;
          }
        std::printf("%zu particles (%.2f particle-particle contacts a particle): %.4g "
                    "particle-steps/s on 1 thread, %.4g on %d (%.2f x)\n",
                    shaped.particles().size(),
                    contacts / static_cast<double>(shaped.particles().size()),
                    s.one,
                    s.many,
                    threads,
                    s.ratio());
        per_particle.push_back(s.one);
        if (size == 100000)
          {
            // The target on what the bed holds; the resident figure beside it counts what
            // the allocator kept of the temporaries that built and stepped it.
            std::printf("memory: %.0f bytes per particle held at %zu particles (target 1024: "
                        "%s); %.0f resident\n",
                        live,
                        shaped.particles().size(),
                        live <= 1024 ? "met" : "missed",
                        bytes);
            flat = flat && live <= 1024;
          }
      }
    if (per_particle.size() < 3)
      return flat; // one size (--size): no spread to judge
    const auto [low, high] = std::minmax_element(per_particle.begin(), per_particle.end());
    const double spread    = *high / *low - 1;
    std::printf("rate per particle on 1 thread varies by %.0f %% over 1000 to 100 000 "
                "particles (target 20 %%: %s)\n",
                100 * spread,
                spread <= 0.2 ? "met" : "missed");
    return flat && spread <= 0.2;
  }

  bool
  fdtd_case(const int repeat, const int threads)
  {
    // The paper's plate (0.5 x 0.5 m) on a 401 x 401 grid, at its stable step.
    const Scene  scene   = Scene::load(scene_file("paper.prm"), {"Particles/Count=0"});
    const double spacing = scene.plate.length_x_m / 400;
    FdtdPlate    probe(scene.plate, spacing);
    const double dt      = 0.9 * probe.stable_time_step();
    const long   steps   = 500;
    const auto   measure = [&] { return bench::bare_fdtd_rate(scene.plate, spacing, dt, steps); };
    std::printf("fdtd: %d grid points\n", probe.grid().size());
    return report("fdtd bare plate, grid-point updates/s",
                  alternate(repeat, threads, measure),
                  threads,
                  1.7);
  }

  bool
  modal_case(const int repeat, const int threads)
  {
    // The paper's scene on modal with 2000 spheres of 4 mm in a 200 x 200 mm box: settled
    // once, then 2 ms of the run from the settled state, timed.
    const Scene scene   = Scene::load(scene_file("paper.prm"),
                                    {"Backend/Type=modal",
                                       "Particles/Count=2000",
                                       "Container/Size x=0.2",
                                       "Container/Size y=0.2",
                                       "Simulation/Settling time=0.05",
                                       "Simulation/End time=0.004",
                                       "Output/Plots=false",
                                       "Output/Particle interval=0"});
    const auto  measure = [&] {
      CoupledSimulation simulation(scene);
      const RunResult   result = simulation.simulate();
      return result.steps / result.wall_time_s;
    };
    return report("modal, paper scene with 2000 spheres, plate steps/s after settling",
                  alternate(repeat, threads, measure),
                  threads,
                  1.5);
  }
} // namespace

int
main(int argc, char **argv)
{
  const MpiSession mpi(argc, argv);
  std::setvbuf(stdout, nullptr, _IOLBF, 0); // each figure as it is measured
  int                      repeat = 5, threads = 2;
  std::vector<std::string> cases;
  for (int k = 1; k < argc; ++k)
    {
      const bool has_value = k + 1 < argc;
      if (!std::strcmp(argv[k], "--case") && has_value)
        cases.push_back(argv[++k]);
      else if (!std::strcmp(argv[k], "--repeat") && has_value)
        repeat = std::atoi(argv[++k]);
      else if (!std::strcmp(argv[k], "--threads") && has_value)
        threads = std::atoi(argv[++k]);
      else if (!std::strcmp(argv[k], "--profile"))
        profile_only = true;
      else if (!std::strcmp(argv[k], "--size") && has_value)
        only_size = std::atoi(argv[++k]);
      else
        {
          std::fprintf(stderr,
                       "usage: bench_threads [--case static-bed|shaken-bed|sizes|fdtd|modal]... "
                       "[--repeat N] [--threads N] [--profile] [--size N]\n");
          return 2;
        }
    }
  if (cases.empty())
    cases = {"static-bed", "shaken-bed", "sizes", "fdtd", "modal"};
  threads::use(threads); // for the settling
  bool met = true;
  for (const std::string &name : cases)
    {
      if (name == "static-bed")
        met = static_bed_case(repeat, threads) && met;
      else if (name == "shaken-bed")
        met = shaken_bed_case(repeat, threads) && met;
      else if (name == "sizes")
        met = sizes_case(repeat, threads) && met;
      else if (name == "fdtd")
        met = fdtd_case(repeat, threads) && met;
      else if (name == "modal")
        met = modal_case(repeat, threads) && met;
      else
        {
          std::fprintf(stderr, "bench_threads: no case %s\n", name.c_str());
          return 2;
        }
    }
  return met ? 0 : 1;
}
