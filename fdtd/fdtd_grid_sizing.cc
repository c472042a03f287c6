#include "fdtd/fdtd_grid_sizing.h"

#include "fdtd/fdtd_accuracy.h"

#include "src/base/errors.h"
#include "src/base/text.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace graindamp::fdtd_grid
{
  namespace
  {
    // Cells along a side (at least 4), counted in floating point so that an absurd spacing
    // can be judged before it becomes an int.
    double
    interval_count(const double length, const double spacing)
    {
      return std::max(4.0, std::round(length / spacing));
    }
  } // namespace

  int
  intervals(const double length, const double spacing)
  {
    return static_cast<int>(interval_count(length, spacing));
  }

  double
  spacing_without_loads(const ParameterSection &own,
                        const PlateDescription &plate,
                        const ModellingNeeds   &needs)
  {
    return needs.accuracy > 0 && !own.was_set("Grid spacing") ?
             accuracy::fdtd_spacing_m(plate, needs.frequency_band_Hz, needs.accuracy) :
             own.get_double("Grid spacing");
  }

  double
  feasible_spacing(const ParameterSection &own,
                   const PlateDescription &plate,
                   const ModellingNeeds   &needs)
  {
    // Simulation/Accuracy sets the spacing unless it was given: the model's, made to divide
    // each side evenly without growing (the error grows with it); under the loads, at most
    // the spacing the loads' reach asks.
    double       spacing = own.get_double("Grid spacing");
    const double h       = std::min(spacing_without_loads(own, plate, needs),
                              accuracy::fdtd_spacing_under_loads_m(plate, needs.load_reach_Hz));
    if (!own.was_set("Grid spacing") && (needs.accuracy > 0 || h < spacing))
      spacing = std::min(plate.length_x_m / std::ceil(plate.length_x_m / h),
                         plate.length_y_m / std::ceil(plate.length_y_m / h));
    // Set-up and stepping need about 2.6 kB per node (the operator, its assembly and the
    // nodal arrays); refuse a grid that would not fit in half of this machine's memory.
    const double nodes = (interval_count(plate.length_x_m, spacing) + 1) *
                         (interval_count(plate.length_y_m, spacing) + 1);
    const double bytes_per_node = 2600;
    const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * sysconf(_SC_PAGE_SIZE);
    if (memory > 0 && nodes * bytes_per_node > 0.5 * memory)
      {
        const double smallest =
          std::sqrt(plate.length_x_m * plate.length_y_m * bytes_per_node / (0.5 * memory));
        throw InputError(own.path("Grid spacing"),
                         format_display(spacing),
                         "a spacing of at least " + format_display(smallest) +
                           " m on this machine: " + format_display(spacing) + " m gives " +
                           format_display(nodes) + " nodes, about " +
                           format_display(nodes * bytes_per_node / 1e9) +
                           " GB, more than half of its " + format_display(memory / 1e9) + " GB");
      }
    return spacing;
  }

  double
  stable_step_s(const double lambda, const double stiffness_damping_s)
  {
    const double xi_lambda = stiffness_damping_s * lambda;
    return (std::sqrt(xi_lambda * xi_lambda + 4 * lambda) - xi_lambda) / lambda;
  }
} // namespace graindamp::fdtd_grid
