// FdtdScheme (fdtd/fdtd_scheme.h) on its own, on small grids with damping, corner springs
// and dashpots, with and without the stiffness damping xi:
// - one step of its kernels equals the centred difference
//       (M/k^2 + C/(2k) + K_s/4) w^{n+1} = 2M/k^2 w^n - (M/k^2 - C/(2k)) w^{n-1} + f
//                                        - K_b w^n - xi K_b (w^n - w^{n-1}) / k
//                                        - K_s (2 w^n + w^{n-1}) / 4,
//   evaluated with the grid operator's matrices (K_s = K - K_b), to round-off;
// - the losses it returns equal c d^2 / (4k) + xi / (2k) (K_b w^n - K_b w^{n-1}) d summed
//   over the nodes, d = w^{n+1} - w^{n-1};
// - from rest and unloaded nothing moves;
// - rotate() moves w^{n+1} to w^n and w^n to w^{n-1}, and the next step takes
//   K_b w^{n-1} from the last.
#include "fdtd/fdtd_grid_sizing.h"
#include "fdtd/fdtd_scheme.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <random>
#include <tuple>
#include <vector>

using namespace graindamp;

namespace
{
  PlateDescription
  damped_plate(const double xi)
  {
    PlateDescription p; // Table 1 acrylic plate
    p.corner_stiffness_N_m = 5e6;
    p.corner_damping_N_s_m = 40;
    p.mass_damping_1_s     = 3;
    p.stiffness_damping_s  = xi;
    return p;
  }

  std::vector<double>
  random_field(const int size, std::mt19937 &random)
  {
    std::uniform_real_distribution<double> u(-1e-4, 1e-4);
    std::vector<double>                    w(size);
    for (double &v : w)
      v = u(random);
    return w;
  }

  // The centred difference solved for w^{n+1} node by node (M, C, K_s diagonal).
  Eigen::VectorXd
  centred_difference(const KirchhoffGridOperator &grid,
                     const PlateDescription      &plate,
                     const double                 k,
                     const Eigen::VectorXd       &w,
                     const Eigen::VectorXd       &wo,
                     const Eigen::VectorXd       &f)
  {
    const KirchhoffGridOperator::SparseMatrix Ks = grid.stiffness() - grid.bending_stiffness();
    const Eigen::VectorXd kb = grid.bending_stiffness() * w, kbo = grid.bending_stiffness() * wo;
    Eigen::VectorXd       next(grid.size());
    for (int q = 0; q < grid.size(); ++q)
      {
        const double m = grid.mass()[q], s = Ks.coeff(q, q);
        double       c = plate.mass_damping_1_s * m;
        for (const int corner : grid.corners())
          if (corner == q)
            c += plate.corner_damping_N_s_m;
        const double rhs = 2 * m / (k * k) * w[q] - (m / (k * k) - c / (2 * k)) * wo[q] + f[q] -
                           kb[q] - plate.stiffness_damping_s * (kb[q] - kbo[q]) / k -
                           s * (2 * w[q] + wo[q]) / 4;
        next[q] = rhs / (m / (k * k) + c / (2 * k) + s / 4);
      }
    return next;
  }

  double
  expected_loss(const KirchhoffGridOperator &grid,
                const PlateDescription      &plate,
                const double                 k,
                const Eigen::VectorXd       &next,
                const Eigen::VectorXd       &w,
                const Eigen::VectorXd       &wo)
  {
    const Eigen::VectorXd dkw = grid.bending_stiffness() * (w - wo), d = next - wo;
    double                loss = 0;
    for (int q = 0; q < grid.size(); ++q)
      {
        double c = plate.mass_damping_1_s * grid.mass()[q];
        for (const int corner : grid.corners())
          if (corner == q)
            c += plate.corner_damping_N_s_m;
        loss += c * d[q] * d[q] / (4 * k) + plate.stiffness_damping_s / (2 * k) * dkw[q] * d[q];
      }
    return loss;
  }

  // One step of the scheme from random w^n, w^{n-1} and loads against the formula.
  void
  check_one_step(const int nx, const int ny, const double xi)
  {
    const PlateDescription      plate = damped_plate(xi);
    const KirchhoffGridOperator grid(plate, nx, ny);
    const double                k =
      0.9 * fdtd_grid::stable_step_s(grid.largest_eigenvalue(grid.bending_stiffness()), xi);
    FdtdScheme scheme(grid);
    scheme.start_at_rest(xi / k);
    scheme.set_coefficients(plate, k, 0.5);
    PlateDescription effective = plate; // the extra mass damping on top of the plate's
    effective.mass_damping_1_s += 0.5;

    std::mt19937              random(nx * 100 + ny);
    const std::vector<double> now    = random_field(grid.size(), random),
                              before = random_field(grid.size(), random);
    scheme.set_levels(now, before);
    // Loads at an interior node, an edge node, a corner (listed twice: loaded once) and a
    // node next to a corner.
    Eigen::VectorXd  f = Eigen::VectorXd::Zero(grid.size());
    NodalArray       force(scheme.layout().padded_size, 0.0);
    std::vector<int> loaded;
    for (const auto &[i, j, value] : {std::tuple{nx / 2, ny / 3, 2.5},
                                      std::tuple{0, ny / 2, -1.5},
                                      std::tuple{nx, ny, 0.75},
                                      std::tuple{1, 1, 3.0}})
      {
        f[grid.index(i, j)] = value;
        force[scheme.layout().at(i, j)] += value;
        loaded.push_back(scheme.layout().at(i, j));
      }
    loaded.push_back(scheme.layout().at(nx, ny));

    const Eigen::Map<const Eigen::VectorXd> w(now.data(), grid.size()),
      wo(before.data(), grid.size());
    const double          loss     = scheme.update(force.data(), loaded);
    const Eigen::VectorXd next     = scheme.unpadded(scheme.next());
    const Eigen::VectorXd expected = centred_difference(grid, effective, k, w, wo, f);
    const double          scale    = expected.cwiseAbs().maxCoeff();
    EXPECT_LE((next - expected).cwiseAbs().maxCoeff(), 1e-12 * scale)
      << nx << " x " << ny << ", xi " << xi;
    const double loss_expected = expected_loss(grid, effective, k, expected, w, wo);
    EXPECT_NEAR(loss, loss_expected, 1e-9 * std::abs(loss_expected))
      << nx << " x " << ny << ", xi " << xi;
    for (const int p : loaded)
      EXPECT_EQ(force[p], 0.0) << "the loads are cleared as they are applied";

    // The next step from the rotated levels, unloaded: K_b w^{n-1} now from the last step.
    scheme.rotate();
    EXPECT_EQ(scheme.unpadded(scheme.current()), next);
    EXPECT_EQ(scheme.unpadded(scheme.previous()), w);
    scheme.update(force.data(), {});
    const Eigen::VectorXd second = scheme.unpadded(scheme.next());
    const Eigen::VectorXd second_expected =
      centred_difference(grid, effective, k, next, w, Eigen::VectorXd::Zero(grid.size()));
    EXPECT_LE((second - second_expected).cwiseAbs().maxCoeff(),
              1e-12 * second_expected.cwiseAbs().maxCoeff())
      << nx << " x " << ny << ", xi " << xi;
  }
} // namespace

// An odd and an even number of interior rows (the interior kernel takes them in pairs).
TEST(FdtdScheme, OneStepIsTheCentredDifference)
{
  for (const double xi : {0.0, 2e-6})
    {
      check_one_step(14, 12, xi);
      check_one_step(11, 9, xi);
    }
}

// From rest and unloaded nothing moves and nothing is lost.
TEST(FdtdScheme, RestIsKept)
{
  const PlateDescription      plate = damped_plate(1e-6);
  const KirchhoffGridOperator grid(plate, 8, 10);
  FdtdScheme                  scheme(grid);
  const double                k = 1e-6;
  scheme.start_at_rest(plate.stiffness_damping_s / k);
  scheme.set_coefficients(plate, k, 0);
  NodalArray force(scheme.layout().padded_size, 0.0);
  EXPECT_EQ(scheme.update(force.data(), {}), 0.0);
  EXPECT_EQ(scheme.unpadded(scheme.next()).cwiseAbs().maxCoeff(), 0.0);
}
