// The FDTD plate's point loads and point readings (issue: bilinear weights, total force and
// moment kept, reading with the same weights, slope from a consistent derivative).
// - A load F at (x, y), seen through the first step from rest (w^1 = g f at each node, so
//   f = (m/k^2 + c/(2k)) w^1), is spread with total force F and moments F x, F y.
// - The height read at (x, y) from any nodal field is the same weighted sum of the nodes
//   (reading is the transpose of spreading, so a load's work is F times the height change).
// - The slope read at a point is the derivative of the heights read around it.
// Points inside cells, on cell edges, at nodes, at the plate's edges and corners.
#include "fdtd/fdtd_plate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace graindamp;

namespace
{
  PlateDescription
  plate_on_a_rectangle()
  {
    PlateDescription p;
    p.length_x_m = 0.5, p.length_y_m = 0.312; // at 5 mm: 100 x 62 cells, hx = 5 mm, hy = 5.03 mm
    return p;
  }

  const std::vector<std::pair<double, double>> points = {{0.2512, 0.1733},
                                                         {0.25, 0.1509677},
                                                         {0.005, 0.0050323},
                                                         {0.0, 0.1},
                                                         {0.5, 0.312},
                                                         {0.4999, 0.0001},
                                                         {0.123, 0.312}};

  // A nodal field of `nodes` values uniform in [-0.1, 0.1] mm.
  std::vector<double>
  random_field(const int nodes, const unsigned seed)
  {
    std::mt19937                           random(seed);
    std::uniform_real_distribution<double> u(-1e-4, 1e-4);
    std::vector<double>                    field(nodes);
    for (double &w : field)
      w = u(random);
    return field;
  }
} // namespace

TEST(FdtdInterpolation, LoadsKeepTheirForceAndMoments)
{
  const PlateDescription p = plate_on_a_rectangle();
  for (const auto &[x, y] : points)
    {
      FdtdPlate    plate(p, 0.005);
      const double k = 0.5 * plate.stable_time_step();
      plate.initialize(k, 0);
      const double force = 7.0;
      plate.advance(plate.loads_at({{x, y}}, {force}));
      const KirchhoffGridOperator &grid  = plate.grid();
      const std::vector<double>    w1    = plate.displacement();
      double                       total = 0, moment_x = 0, moment_y = 0;
      for (int node = 0; node < grid.size(); ++node)
        {
          const double f = grid.mass()[node] / (k * k) * w1[node]; // undamped plate
          total += f;
          moment_x += f * (node % grid.nodes_x()) * grid.spacing_x();
          moment_y += f * (node / grid.nodes_x()) * grid.spacing_y();
        }
      EXPECT_NEAR(total / force, 1.0, 1e-12) << x << ", " << y;
      EXPECT_NEAR(moment_x / force, x, 1e-12) << x << ", " << y;
      EXPECT_NEAR(moment_y / force, y, 1e-12) << x << ", " << y;
    }
}

TEST(FdtdInterpolation, ReadingUsesTheWeightsOfTheLoads)
{
  const PlateDescription    p = plate_on_a_rectangle();
  FdtdPlate                 probe(p, 0.005);
  const int                 n     = probe.grid().size();
  const std::vector<double> field = random_field(n, 3);
  FdtdPlate                 reader(p, 0.005);
  reader.initialize(0.5 * reader.stable_time_step(), 0);
  reader.set_displacement(field, field);
  for (const auto &[x, y] : points)
    {
      // The weights: the nodal loads of a unit load, as in the first test.
      FdtdPlate    plate(p, 0.005);
      const double k = 0.5 * plate.stable_time_step();
      plate.initialize(k, 0);
      plate.advance(plate.loads_at({{x, y}}, {1.0}));
      const std::vector<double> w1       = plate.displacement();
      double                    expected = 0;
      for (int node = 0; node < n; ++node)
        expected += plate.grid().mass()[node] / (k * k) * w1[node] * field[node];
      std::vector<SurfaceState> s;
      reader.surface_at({{x, y}}, s);
      EXPECT_NEAR(s[0].height_m - 0.5 * p.thickness_m, expected, 1e-12 * 1e-4) << x << ", " << y;
    }
}

TEST(FdtdInterpolation, SlopeIsTheDerivativeOfTheHeight)
{
  const PlateDescription p = plate_on_a_rectangle();
  FdtdPlate              plate(p, 0.005);
  plate.initialize(0.5 * plate.stable_time_step(), 0);
  std::vector<double> field(plate.grid().size());
  for (int node = 0; node < plate.grid().size(); ++node)
    field[node] = 1e-4 * std::sin(0.7 * node) * std::cos(0.013 * node);
  plate.set_displacement(field, field);
  // Inside cells (the bilinear height is linear in x along a line of constant y within a
  // cell, so a centred difference there is exact).
  for (const auto &[x, y] :
       {std::pair{0.2512, 0.1733}, std::pair{0.0731, 0.2802}, std::pair{0.4412, 0.0123}})
    {
      const double              e = 1e-4;
      std::vector<SurfaceState> s;
      plate.surface_at({{x, y}, {x - e, y}, {x + e, y}, {x, y - e}, {x, y + e}}, s);
      EXPECT_NEAR(s[0].slope_x,
                  (s[2].height_m - s[1].height_m) / (2 * e),
                  1e-9 * std::abs(s[0].slope_x) + 1e-12);
      EXPECT_NEAR(s[0].slope_y,
                  (s[4].height_m - s[3].height_m) / (2 * e),
                  1e-9 * std::abs(s[0].slope_y) + 1e-12);
    }
}

TEST(FdtdInterpolation, AFieldIsReadAsTheSurfaceIs)
{
  // DiscretePlate::read_field (the modes' shapes at points: graindamp modes, the bare plate's
  // response) reads a nodal field with every weight the surface uses, the blended cells'
  // at a face or a node included (it took the first cell's four, a quarter of the value at a
  // node).
  const PlateDescription    p = plate_on_a_rectangle();
  FdtdPlate                 plate(p, 0.005);
  const std::vector<double> field = random_field(plate.grid().size(), 5);
  plate.initialize(0.5 * plate.stable_time_step(), 0);
  plate.set_displacement(field, field);
  std::vector<SurfacePoint> at;
  for (const auto &[x, y] : points)
    at.push_back({x, y});
  LocatedPoints located;
  plate.locate(at, located);
  std::vector<double>       value, sx, sy;
  std::vector<SurfaceState> s;
  plate.read_field(located, field.data(), value, sx, sy);
  plate.surface_at(at, s);
  for (std::size_t k = 0; k < at.size(); ++k)
    {
      EXPECT_NEAR(value[k], s[k].height_m - 0.5 * p.thickness_m, 1e-12 * 1e-4) << k;
      EXPECT_NEAR(sx[k], s[k].slope_x, 1e-9) << k;
      EXPECT_NEAR(sy[k], s[k].slope_y, 1e-9) << k;
    }
}
