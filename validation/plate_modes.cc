// Lists the lowest modes of a scene's plate on the FDTD grid: frequency (Hz) and the
// mode's amplitude at the scene's sensors and hammer point relative to its largest
// amplitude, so one sees which modes the hammer and the sensor excite and read.
//
//   build/validation/plate_modes [SCENE] [COUNT]
#include "fdtd/fdtd_modes.h"
#include "fdtd/kirchhoff_grid_operator.h"

#include "src/base/parameters.h"
#include "src/coupling/scene.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace graindamp;

int
main(int argc, char **argv)
{
  const std::string file =
    argc > 1 ? argv[1] : std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";
  const int                   count   = argc > 2 ? std::atoi(argv[2]) : 30;
  const Scene                 scene   = Scene::load(file);
  const double                spacing = scene.parameters->get_double("Backend/FDTD/Grid spacing");
  const KirchhoffGridOperator grid(scene.plate,
                                   std::lround(scene.plate.length_x_m / spacing),
                                   std::lround(scene.plate.length_y_m / spacing));
  const double                omega1 =
    std::sqrt(scene.plate.flexural_rigidity_N_m() / scene.plate.mass_per_area_kg_m2()) /
    (scene.plate.length_x_m * scene.plate.length_y_m);
  const PlateModes   modes   = lowest_modes(grid, count, std::pow(0.5 * omega1, 2));
  const SurfacePoint hammer  = scene.excitation.position();
  auto               nearest = [&](const SurfacePoint &p) {
    return grid.index(std::lround(p.x_m / grid.spacing_x()), std::lround(p.y_m / grid.spacing_y()));
  };
  std::printf("# %s: %d modes of the %dx%d grid\n# mode  frequency_Hz  lambda  hammer_amplitude",
              file.c_str(),
              count,
              grid.nodes_x(),
              grid.nodes_y());
  for (const auto &s : scene.sensors)
    std::printf("  %s_amplitude", s.name.c_str());
  std::printf("\n");
  for (int k = 0; k < count; ++k)
    {
      const double omega = std::sqrt(std::max(0.0, modes.eigenvalues_1_s2[k]));
      const double peak  = modes.shapes.col(k).cwiseAbs().maxCoeff();
      std::printf("%5d  %12.3f  %7.3f  %8.3f",
                  k + 1,
                  omega / (2 * M_PI),
                  omega / omega1,
                  modes.shapes(nearest(hammer), k) / peak);
      for (const auto &s : scene.sensors)
        std::printf("  %8.3f", modes.shapes(nearest(s.position), k) / peak);
      std::printf("\n");
    }
}
