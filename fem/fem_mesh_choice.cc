#include "fem/fem_mesh_choice.h"

#include "fem/fem_accuracy.h"

#include "src/base/errors.h"
#include "src/base/text.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace graindamp
{
  namespace
  {
    // The automatic resolution, by degree 2, 3, 4: cells per bending wavelength at the
    // band's top frequency. At Q3, the default, every mode of the band within 0.1 % by the
    // accuracy model, C_3 (h / lambda_b)^4 <= 1e-3 (src/plate/accuracy_models.h: 5.1 cells);
    // at Q2 and Q4 the model predicts 1.5 % and 0.013 % of these counts. The count along a
    // side is rounded up, so that a cell is never larger than the rule's.
    constexpr double cells_per_wavelength[] = {0, 0, 9.0, 0, 3.5};
    constexpr double default_mode_error     = 1e-3; // at Q3
    constexpr int    fewest_cells           = 4;

    int
    cells_along(const double length_m, const double cell_size_m)
    {
      return std::max(fewest_cells, static_cast<int>(std::lround(length_m / cell_size_m)));
    }

    // The fewest cells along `length_m` no larger than `cell_size_m` (a relative 1e-9 of
    // slack, so that a length that holds a whole number of cells is not given one more).
    int
    cells_no_larger_than(const double length_m, const double cell_size_m)
    {
      return std::max(fewest_cells, static_cast<int>(std::ceil(length_m / cell_size_m - 1e-9)));
    }

    // Whether every coordinate in `at` lies on a node of n cells of degree p along `length_m`.
    bool
    on_nodes(const std::vector<double> &at, const double length_m, const int n, const int p)
    {
      for (const double x : at)
        {
          const double node = x / length_m * n * p;
          if (std::abs(node - std::round(node)) > 1e-6)
            return false;
        }
      return true;
    }

    // The x and the y of the fixed loads (the hammer).
    std::pair<std::vector<double>, std::vector<double>>
    load_coordinates(const ModellingNeeds &needs)
    {
      std::vector<double> xs, ys;
      for (const SurfacePoint &q : needs.load_points)
        xs.push_back(q.x_m), ys.push_back(q.y_m);
      return {xs, ys};
    }

    // The first count of cells from `from` up to 1.5 times it that puts every coordinate in
    // `at` on a node, or `otherwise` if none does.
    int
    count_with_loads_on_nodes(const std::vector<double> &at,
                              const double               length_m,
                              const int                  from,
                              const int                  p,
                              const int                  otherwise)
    {
      for (int n = from; n <= (3 * from) / 2; ++n)
        if (on_nodes(at, length_m, n, p))
          return n;
      return otherwise;
    }

    // The cells along a side (at least `fewest`) that the loads' reach asks: nodes a sixth of
    // its bending wavelength apart, with the fixed loads (`at`) on nodes, where a count up to
    // 1.5 times that puts them there; else nodes a thirteenth apart (accuracy_models.h).
    int
    cells_under_loads(const PlateDescription    &plate,
                      const double               load_reach_Hz,
                      const int                  p,
                      const double               length_m,
                      const std::vector<double> &at,
                      const int                  fewest)
    {
      const int on_node =
        std::max(fewest,
                 cells_no_larger_than(
                   length_m, p * accuracy::fem_node_spacing_under_loads_m(plate, load_reach_Hz)));
      const int between =
        std::max(fewest,
                 cells_no_larger_than(
                   length_m, p * accuracy::fem_node_spacing_between_loads_m(plate, load_reach_Hz)));
      return count_with_loads_on_nodes(at, length_m, on_node, p, between);
    }

  } // namespace

  double
  mindlin_cell_size_m(const PlateDescription &plate)
  {
    return std::max(3 * plate.thickness_m, std::min(plate.length_x_m, plate.length_y_m) / 64);
  }

  namespace
  {
    // A cell the interior asks for, no larger than the theory's edges need.
    double
    cell_for_theory_m(const double cell_m, const PlateDescription &plate, const PlateTheory theory)
    {
      return theory == PlateTheory::mindlin ? std::min(cell_m, mindlin_cell_size_m(plate)) : cell_m;
    }
  } // namespace

  C0ipResolution
  automatic_fem_resolution(const PlateDescription &plate,
                           const double            frequency_band_Hz,
                           const int               degree,
                           const PlateTheory       theory)
  {
    const double cell = cell_for_theory_m(
      degree == 3 ?
        accuracy::fem_resolution(plate, frequency_band_Hz, default_mode_error, 3).cell_size_m :
        accuracy::bending_wavelength_m(plate, frequency_band_Hz) / cells_per_wavelength[degree],
      plate,
      theory);
    C0ipResolution r;
    r.theory  = theory;
    r.degree  = degree;
    r.cells_x = cells_no_larger_than(plate.length_x_m, cell);
    r.cells_y = cells_no_larger_than(plate.length_y_m, cell);
    return r;
  }

  C0ipResolution
  fem_resolution_for(const ParameterSection &own,
                     const PlateDescription &plate,
                     const ModellingNeeds   &needs)
  {
    int               degree = static_cast<int>(own.get_integer("Degree"));
    const PlateTheory theory = theory_from_name(own.get("Theory"));
    C0ipResolution    r = automatic_fem_resolution(plate, needs.frequency_band_Hz, degree, theory);
    r.penalty_factor    = own.get_double("Penalty factor");
    const double size   = own.get_double("Cell size");
    if (size > 0)
      {
        r.cells_x = cells_along(plate.length_x_m, size);
        r.cells_y = cells_along(plate.length_y_m, size);
      }
    else if (needs.accuracy > 0)
      {
        // Simulation/Accuracy: the mesh's share of the target, at the degree given, or
        // at the one that needs the fewest dofs; the cells no larger than the model's.
        const accuracy::FemResolution a =
          accuracy::fem_resolution(plate,
                                   needs.frequency_band_Hz,
                                   accuracy::space_share * needs.accuracy,
                                   own.was_set("Degree") ? degree : 0);
        const double cell = cell_for_theory_m(a.cell_size_m, plate, theory);
        degree            = a.degree;
        r.degree          = degree;
        r.cells_x         = cells_no_larger_than(plate.length_x_m, cell);
        r.cells_y         = cells_no_larger_than(plate.length_y_m, cell);
      }
    // Unless the cell size was given: the fixed loads (the hammer) on nodes where a count
    // up to 1.5 times puts them there (a point load between nodes drives a smoothed near
    // field); under the particles, nodes no farther apart than the loads' reach asks.
    if (size == 0)
      {
        const auto [xs, ys] = load_coordinates(needs);
        const double reach  = needs.load_reach_Hz;
        if (reach > 0)
          {
            r.cells_x = cells_under_loads(plate, reach, degree, plate.length_x_m, xs, r.cells_x);
            r.cells_y = cells_under_loads(plate, reach, degree, plate.length_y_m, ys, r.cells_y);
          }
        else
          {
            r.cells_x =
              count_with_loads_on_nodes(xs, plate.length_x_m, r.cells_x, degree, r.cells_x);
            r.cells_y =
              count_with_loads_on_nodes(ys, plate.length_y_m, r.cells_y, degree, r.cells_y);
          }
      }
    // About 1 kB per dof (matrices, factor, vectors): refuse a mesh beyond 2e6 dofs.
    const double dofs = (theory == PlateTheory::mindlin ? 3 : 1) * (r.cells_x * degree + 1.0) *
                        (r.cells_y * degree + 1.0);
    if (dofs > 2e6)
      throw InputError(own.path("Cell size"),
                       format_display(size),
                       "a cell size that gives at most 2e6 dofs (this one gives " +
                         format_display(dofs) + ")");
    return r;
  }

  bool
  fixed_loads_on_nodes(const PlateDescription &plate,
                       const ModellingNeeds   &needs,
                       const C0ipResolution   &r)
  {
    const auto [xs, ys] = load_coordinates(needs);
    return on_nodes(xs, plate.length_x_m, r.cells_x, r.degree) &&
           on_nodes(ys, plate.length_y_m, r.cells_y, r.degree);
  }
} // namespace graindamp
