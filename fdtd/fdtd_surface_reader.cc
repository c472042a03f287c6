#include "fdtd/fdtd_surface_reader.h"

#include "src/plate/face_blend.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graindamp
{
  FdtdSurfaceReader::FdtdSurfaceReader(const PlateDescription      &plate,
                                       const KirchhoffGridOperator &grid)
    : plate_(plate)
    , grid_(grid)
    , layout_(grid)
    , inverse_spacing_x_(1 / grid.spacing_x())
    , inverse_spacing_y_(1 / grid.spacing_y())
  {}

  int
  FdtdSurfaceReader::stencil_at(const double  x,
                                const double  y,
                                int *const    node,
                                double *const v) const
  {
    const int    nx = grid_.intervals_x(), ny = grid_.intervals_y();
    const double u = x * inverse_spacing_x_, w = y * inverse_spacing_y_;
    const int    i  = std::min(nx - 1, static_cast<int>(u));
    const int    j  = std::min(ny - 1, static_cast<int>(w));
    const double rx = inverse_spacing_x_, ry = inverse_spacing_y_;
    int          count = 0;
    // Cell (ci, cj)'s bilinear interpolant at (a, b), a little beyond [0, 1] for a
    // neighbour, weighted by beta (src/plate/face_blend.h).
    auto add_cell = [&](const int    ci,
                        const int    cj,
                        const double beta,
                        const double dbeta_dx,
                        const double dbeta_dy) {
      const double a = u - ci, b = w - cj;
      const int    corner[4]  = {layout_.at(ci, cj),
                                 layout_.at(ci + 1, cj),
                                 layout_.at(ci, cj + 1),
                                 layout_.at(ci + 1, cj + 1)};
      const double value[4]   = {(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b};
      const double slope_x[4] = {-(1 - b) * rx, (1 - b) * rx, -b * rx, b * rx};
      const double slope_y[4] = {-(1 - a) * ry, -a * ry, (1 - a) * ry, a * ry};
      for (int c = 0; c < 4; ++c, ++count)
        {
          double *const e = v + 1 + 3 * count;
          node[count]     = corner[c];
          e[0]            = beta * value[c];
          e[1]            = beta * slope_x[c] + dbeta_dx * value[c];
          e[2]            = beta * slope_y[c] + dbeta_dy * value[c];
        }
    };
    if (!in_face_band(u - i, i, nx) && !in_face_band(w - j, j, ny))
      add_cell(i, j, 1.0, 0.0, 0.0); // the blend's one share, off every band
    else
      for (const CellShare &share : cell_blend(u - i, i, nx, w - j, j, ny))
        if (share.weight != 0)
          add_cell(i + share.di,
                   j + share.dj,
                   share.weight,
                   share.d_weight_dt * rx,
                   share.d_weight_ds * ry);
    v[0] = count;
    return count;
  }

  void
  FdtdSurfaceReader::locate(const std::vector<SurfacePoint> &points, LocatedPoints &located) const
  {
    located.reset(located_entries, located_values);
    for (const SurfacePoint &p : points)
      {
        const bool        inside = plate_.contains(p.x_m, p.y_m);
        const std::size_t k      = located.append(p, inside);
        if (inside)
          {
            const int count = stencil_at(p.x_m, p.y_m, located.indices(k), located.values(k));
            located.set_filled(k, count, 1 + 3 * count);
          }
        else
          located.set_filled(k, 0, 0);
      }
  }

  void
  FdtdSurfaceReader::surface(const LocatedPoints       &located,
                             const double               lead_s,
                             std::vector<SurfaceState> &states,
                             const NodalArray          &w,
                             const NodalArray          &wo,
                             const NodalArray          &woo,
                             const double               dt) const
  {
    states.resize(located.size());
    const double top = 0.5 * plate_.thickness_m, half_rate = 0.5 / dt;
    for (std::size_t q = 0; q < located.size(); ++q)
      {
        if (!located.on_plate(q))
          {
            states[q] = {-std::numeric_limits<double>::infinity(), 0, 0, 0};
            continue;
          }
        const int    *node   = located.indices(q);
        const double *values = located.values(q);
        double        height = 0, velocity = 0, sx = 0, sy = 0, rx = 0, ry = 0;
        for (int c = 0; c < located_count(values); ++c)
          {
            const int     p = node[c];
            const double *e = entry(values, c);
            height += e[0] * w[p];
            // Second-order estimate of the velocity at t_n from w^n, w^{n-1}, w^{n-2}.
            const double v = (3 * w[p] - 4 * wo[p] + woo[p]) * half_rate;
            velocity += e[0] * v;
            sx += e[1] * w[p], sy += e[2] * w[p];
            rx += e[1] * v, ry += e[2] * v;
          }
        states[q] = {top + height + velocity * lead_s, velocity, sx, sy, rx, ry};
      }
  }

  void
  FdtdSurfaceReader::response(const LocatedPoints         &located,
                              std::vector<ResponseSample> &samples,
                              const NodalArray            &wn,
                              const NodalArray            &up,
                              const NodalArray            &down,
                              const double                 dt) const
  {
    samples.resize(located.size());
    const double half_rate = 0.5 / dt, rate2 = 1 / (dt * dt);
    for (std::size_t q = 0; q < located.size(); ++q)
      {
        samples[q] = {0, 0, 0};
        if (!located.on_plate(q))
          continue;
        const int    *node   = located.indices(q);
        const double *values = located.values(q);
        for (int c = 0; c < located_count(values); ++c)
          {
            const int    p      = node[c];
            const double weight = entry(values, c)[0];
            samples[q].displacement_m += weight * wn[p];
            samples[q].velocity_m_s += weight * (up[p] - down[p]) * half_rate;
            samples[q].acceleration_m_s2 += weight * (up[p] - 2 * wn[p] + down[p]) * rate2;
          }
      }
  }

  std::pair<double, double>
  FdtdSurfaceReader::surface_height_range(const SurfaceBox &box, const NodalArray &field) const
  {
    // The bilinear surface over a cell lies between its four nodes: the range over the
    // nodes of the cells that the box touches.
    const double inf = std::numeric_limits<double>::infinity();
    const int    nx = grid_.intervals_x(), ny = grid_.intervals_y();
    auto         first_node = [](const double u, const int n) {
      return std::clamp(static_cast<int>(std::floor(u)), 0, n);
    };
    if (box.x1_m < 0 || box.y1_m < 0 || box.x0_m > plate_.length_x_m ||
        box.y0_m > plate_.length_y_m)
      return {inf, -inf};
    const int           i0 = first_node(box.x0_m * inverse_spacing_x_, nx);
    const int           i1 = std::min(nx, first_node(box.x1_m * inverse_spacing_x_, nx) + 1);
    const int           j0 = first_node(box.y0_m * inverse_spacing_y_, ny);
    const int           j1 = std::min(ny, first_node(box.y1_m * inverse_spacing_y_, ny) + 1);
    const double *const w  = field.data();
    double              lo = inf, hi = -inf;
    for (int j = j0; j <= j1; ++j)
      {
        const int first = layout_.at(i0, j), count = i1 - i0 + 1;
#pragma omp simd reduction(min : lo) reduction(max : hi)
        for (int i = 0; i < count; ++i)
          lo = std::min(lo, w[first + i]), hi = std::max(hi, w[first + i]);
      }
    const double top = 0.5 * plate_.thickness_m;
    return {top + lo, top + hi};
  }

  void
  FdtdSurfaceReader::spread_loads(const PlateLoads    &loads,
                                  NodalArray          &force,
                                  std::vector<int>    &loaded,
                                  std::vector<double> &shares)
  {
    // Each load over its four nodes, with its bilinear weights; its moments (a load at a
    // small offset from its point) with the weights' x- and y-derivatives (blended across
    // grid lines, as the slopes the surface shows there).
    const LocatedPoints &where = loads.where();
    for (std::size_t k = 0; k < loads.size(); ++k)
      if (where.on_plate(k))
        {
          const double *values = where.values(k);
          const double F = loads.force_N(k), Mx = loads.moment_x_N_m(k), My = loads.moment_y_N_m(k);
          for (int c = 0; c < located_count(values); ++c)
            {
              const int     node  = where.indices(k)[c];
              const double *e     = entry(values, c);
              const double  share = F * e[0] + Mx * e[1] + My * e[2];
              force[node] += share;
              loaded.push_back(node);
              shares.push_back(share);
            }
        }
  }

  // The located stencils hold padded node indices; nodal fields are unpadded.
  void
  FdtdSurfaceReader::read_field(const LocatedPoints &located,
                                const double        *nodal,
                                std::vector<double> &value,
                                std::vector<double> &slope_x,
                                std::vector<double> &slope_y) const
  {
    value.assign(located.size(), 0.0);
    slope_x.assign(located.size(), 0.0);
    slope_y.assign(located.size(), 0.0);
    PointWeights weights;
    for (std::size_t k = 0; k < located.size(); ++k)
      if (located.on_plate(k))
        {
          point_weights(located, k, weights);
          for (std::size_t c = 0; c < weights.nodes.size(); ++c)
            {
              const double u = nodal[weights.nodes[c]];
              value[k] += weights.value[c] * u;
              slope_x[k] += weights.slope_x[c] * u;
              slope_y[k] += weights.slope_y[c] * u;
            }
        }
  }

  void
  FdtdSurfaceReader::point_weights(const LocatedPoints &located,
                                   const std::size_t    k,
                                   PointWeights        &weights) const
  {
    const double *values = located.values(k);
    const int     count  = located_count(values);
    weights.nodes.resize(count);
    weights.value.resize(count), weights.slope_x.resize(count), weights.slope_y.resize(count);
    for (int c = 0; c < count; ++c)
      {
        const double *e    = entry(values, c);
        weights.nodes[c]   = layout_.node(located.indices(k)[c]);
        weights.value[c]   = e[0];
        weights.slope_x[c] = e[1];
        weights.slope_y[c] = e[2];
      }
  }

  SurfaceBox
  FdtdSurfaceReader::cell_around(const SurfacePoint &point) const
  {
    const int i =
      std::min(grid_.intervals_x() - 1, static_cast<int>(point.x_m * inverse_spacing_x_));
    const int j =
      std::min(grid_.intervals_y() - 1, static_cast<int>(point.y_m * inverse_spacing_y_));
    const double hx = 1 / inverse_spacing_x_, hy = 1 / inverse_spacing_y_;
    return {i * hx, (i + 1) * hx, j * hy, (j + 1) * hy};
  }
} // namespace graindamp
