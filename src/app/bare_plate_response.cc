#include "src/app/bare_plate_response.h"

#include "modal/mode_cache.h"
#include "modal/plate_modes.h"

#include "src/plate/discrete_plate.h"

#include <Eigen/SparseCholesky>

#include <cmath>
#include <fstream>

namespace graindamp
{
  namespace
  {
    // The discretisation the run's plate stands on: its own, or modal's source's.
    std::string
    discretisation_of(const Scene &scene, const std::string &backend)
    {
      return backend == "modal" ? scene.parameters->get("Backend/Modal/Source") : backend;
    }

    // Each mode's value at the located points, [mode][point].
    std::vector<std::vector<double>>
    modes_at(const DiscretePlate &discrete, const ModeSet &modes, const LocatedPoints &located)
    {
      std::vector<std::vector<double>> at(modes.count());
      std::vector<double>              sx, sy;
      for (int r = 0; r < modes.count(); ++r)
        discrete.read_field(located, modes.shapes.col(r).data(), at[r], sx, sy);
      return at;
    }

    // The modes left out, as their static compliance between each sensor and the hammer
    // (the last of the located points, `at` the modes there): G(s, h) - sum_r phi_r(s)
    // phi_r(h) / w_r^2, G = K^{-1} the plate's static compliance (the residual modes answer
    // in phase below their frequencies, as a stiff spring). None on a free plate (K
    // singular): its rigid modes are all kept.
    std::vector<double>
    residual_compliance(const DiscretePlate                    &discrete,
                        const ModeSet                          &modes,
                        const LocatedPoints                    &located,
                        const std::vector<std::vector<double>> &at,
                        const PlateDescription                 &p)
    {
      const std::size_t   sensors = located.size() - 1;
      std::vector<double> residual(sensors, 0.0);
      if (!(p.corner_stiffness_N_m > 0))
        return residual;
      const DiscreteOperators                            o = discrete.discrete_operators();
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> stiffness(
        Eigen::SparseMatrix<double>(o.stiffness));
      if (stiffness.info() != Eigen::Success)
        return residual;
      PointWeights hammer;
      discrete.point_weights(located, sensors, hammer);
      Eigen::VectorXd load = Eigen::VectorXd::Zero(o.stiffness.rows());
      for (std::size_t a = 0; a < hammer.nodes.size(); ++a)
        load[hammer.nodes[a]] += hammer.value[a];
      const Eigen::VectorXd static_deflection = stiffness.solve(load);
      std::vector<double>   value, sx, sy;
      discrete.read_field(located, static_deflection.data(), value, sx, sy);
      for (std::size_t s = 0; s < sensors; ++s)
        {
          residual[s] = value[s];
          for (int r = 0; r < modes.count(); ++r)
            if (modes.eigenvalues_1_s2[r] > 0)
              residual[s] -= at[r][s] * at[r][sensors] / modes.eigenvalues_1_s2[r];
        }
      return residual;
    }
  } // namespace

  BarePlateResponse
  bare_plate_response(const Scene               &scene,
                      const std::string         &backend,
                      const std::vector<double> &frequency_Hz)
  {
    BarePlateResponse       response;
    const auto              plate    = scene.make_plate(discretisation_of(scene, backend));
    const DiscretePlate    *discrete = dynamic_cast<const DiscretePlate *>(plate.get());
    const PlateDescription &p        = scene.plate;
    if (!discrete)
      return response;
    EigenPairs    solve;
    const ModeSet modes = compute_plate_modes(
      *discrete, p, modes_below(p, 4 * scene.simulation.frequency_band_Hz), "mumps", solve);
    response.modes = modes.count();
    std::vector<SurfacePoint> points;
    for (const Sensor &s : scene.sensors)
      points.push_back(s.position);
    points.push_back(scene.excitation.position());
    LocatedPoints located, corner_points;
    plate->locate(points, located);
    plate->locate({{0, 0}, {p.length_x_m, 0}, {0, p.length_y_m}, {p.length_x_m, p.length_y_m}},
                  corner_points);
    const auto        at       = modes_at(*discrete, modes, located);
    const auto        corners  = modes_at(*discrete, modes, corner_points);
    const std::size_t hammer   = scene.sensors.size();
    const auto        residual = residual_compliance(*discrete, modes, located, at, p);
    response.accelerance.assign(scene.sensors.size(),
                                std::vector<std::complex<double>>(frequency_Hz.size()));
    for (int r = 0; r < modes.count(); ++r)
      {
        const double w2     = std::max(0.0, modes.eigenvalues_1_s2[r]);
        double       corner = 0;
        for (const double v : corners[r])
          corner += v * v;
        const double d =
          p.mass_damping_1_s + p.stiffness_damping_s * w2 +
          (p.corner_damping_N_s_m - p.stiffness_damping_s * p.corner_stiffness_N_m) * corner;
        for (std::size_t s = 0; s < scene.sensors.size(); ++s)
          {
            const double weight = at[r][s] * at[r][hammer];
            for (std::size_t k = 0; k < frequency_Hz.size(); ++k)
              {
                const double w = 2 * M_PI * frequency_Hz[k];
                response.accelerance[s][k] +=
                  weight * (-w * w) / std::complex<double>(w2 - w * w, w * d);
              }
          }
      }
    for (std::size_t s = 0; s < scene.sensors.size(); ++s)
      for (std::size_t k = 0; k < frequency_Hz.size(); ++k)
        response.accelerance[s][k] -= std::pow(2 * M_PI * frequency_Hz[k], 2) * residual[s];
    return response;
  }

  void
  write_bare_plate_accelerance(const std::string         &path,
                               const Scene               &scene,
                               const std::string         &backend,
                               const std::vector<double> &frequency_Hz)
  {
    const BarePlateResponse bare = bare_plate_response(scene, backend, frequency_Hz);
    if (bare.modes == 0)
      return;
    std::ofstream out(path);
    out.precision(10);
    out << "frequency_Hz";
    for (const Sensor &s : scene.sensors)
      out << ',' << s.name << "_dB";
    out << ",modes\n";
    for (std::size_t k = 0; k < frequency_Hz.size(); ++k)
      {
        out << frequency_Hz[k];
        for (std::size_t s = 0; s < scene.sensors.size(); ++s)
          out << ',' << 20 * std::log10(std::abs(bare.accelerance[s][k]));
        out << ',' << bare.modes << '\n';
      }
  }
} // namespace graindamp
