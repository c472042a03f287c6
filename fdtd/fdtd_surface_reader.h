// The `fdtd` backend's points: a point (x, y) is located once, as its bilinear stencil on
// the grid (its four nodes, weights and slope weights, blended with the neighbouring cells'
// across grid lines, src/plate/face_blend.h), and the stencil serves the surface, the
// response, the loads and the fields read at the point. Point loads are spread over the
// stencil's nodes with the same weights (total force and moment kept); the slope is the
// gradient of the bilinear interpolant.
#pragma once

#include "fdtd/fdtd_nodal_layout.h"
#include "fdtd/kirchhoff_grid_operator.h"

#include "src/plate/discrete_plate.h"
#include "src/plate/plate_model.h"

#include <utility>
#include <vector>

namespace graindamp
{
  class FdtdSurfaceReader
  {
  public:
    // The plate and the grid must outlive the reader.
    FdtdSurfaceReader(const PlateDescription &plate, const KirchhoffGridOperator &grid);

    // A located point: up to located_entries nodes (padded indices; the four around it, and
    // those of the cells it is blended with) and, in its values, their count, then each
    // node's weights in the value, the x- and the y-slope side by side (node c's at
    // entry(values, c)). Only the count's part is filled (LocatedPoints::set_filled).
    static constexpr int located_entries = 16;
    static constexpr int located_values  = 1 + 3 * located_entries;
    static int
    located_count(const double *values)
    {
      return static_cast<int>(values[0]);
    }
    static const double *
    entry(const double *values, const int c)
    {
      return values + 1 + 3 * c;
    }
    void
    locate(const std::vector<SurfacePoint> &points, LocatedPoints &located) const;

    // The surface at t_n + lead_s from w = w^n, wo = w^{n-1}, woo = w^{n-2} and the step k.
    void
    surface(const LocatedPoints       &located,
            double                     lead_s,
            std::vector<SurfaceState> &states,
            const NodalArray          &w,
            const NodalArray          &wo,
            const NodalArray          &woo,
            double                     k) const;
    // Displacement, velocity and acceleration at t_n from wn = w^n, up = w^{n+1},
    // down = w^{n-1} and the step k.
    void
    response(const LocatedPoints         &located,
             std::vector<ResponseSample> &samples,
             const NodalArray            &wn,
             const NodalArray            &up,
             const NodalArray            &down,
             double                       k) const;
    // The range of the surface of displacement w over the box.
    std::pair<double, double>
    surface_height_range(const SurfaceBox &box, const NodalArray &w) const;

    // Adds each load's shares to the padded nodal `force`, listing their nodes in `loaded`
    // and the shares in `shares`, side by side: load k's at its node c,
    //     F phi_c + M_x d phi_c/dx + M_y d phi_c/dy.
    static void
    spread_loads(const PlateLoads    &loads,
                 NodalArray          &force,
                 std::vector<int>    &loaded,
                 std::vector<double> &shares);

    // DiscretePlate's: the weights of a located point by unpadded node, a field of unpadded
    // nodal values at points, and the cell around a point.
    void
    point_weights(const LocatedPoints &located, std::size_t k, PointWeights &weights) const;
    void
    read_field(const LocatedPoints &located,
               const double        *nodal,
               std::vector<double> &value,
               std::vector<double> &slope_x,
               std::vector<double> &slope_y) const;
    SurfaceBox
    cell_around(const SurfacePoint &point) const;

  private:
    // The stencil at (x, y), a point on the plate, into `nodes` and `values`; returns its
    // count of nodes.
    int
    stencil_at(double x, double y, int *nodes, double *values) const;

    const PlateDescription      &plate_;
    const KirchhoffGridOperator &grid_;
    const NodalLayout            layout_;
    const double                 inverse_spacing_x_, inverse_spacing_y_; // 1/m
  };
} // namespace graindamp
