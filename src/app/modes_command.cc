#include "src/app/modes_command.h"

#include "modal/plate_modes.h"

#include "src/app/cli.h"
#include "src/app/results_writer.h"
#include "src/base/errors.h"
#include "src/base/json_writer.h"
#include "src/coupling/scene.h"
#include "src/io/vtu_writer.h"
#include "src/plate/accuracy_models.h"
#include "src/plate/discrete_plate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace graindamp
{
  namespace
  {
    // Points per side of the sampling grid of mode_shapes.csv and modes.vtu.
    constexpr int samples_per_side = 81;
    // Two modes this close in eigenvalue (relative) are one pair of one frequency.
    constexpr double paired_mode_gap = 1e-6;

    // Weyl's law for a plate: N(omega) ~ A omega / (4 pi kappa), kappa = sqrt(D / rho h),
    // plus the three rigid modes and a margin, so that one solve holds the band.
    int
    modes_to_request(const Scene &scene, const int asked)
    {
      if (asked > 0)
        return asked;
      const PlateDescription &p = scene.plate;
      const double kappa        = std::sqrt(p.flexural_rigidity_N_m() / p.mass_per_area_kg_m2());
      const double omega        = 2 * M_PI * scene.simulation.frequency_band_Hz;
      const double weyl         = p.length_x_m * p.length_y_m * omega / (4 * M_PI * kappa);
      return std::max(20, static_cast<int>(1.3 * weyl) + 13);
    }

    struct SampledShapes
    {
      std::vector<double>              x, y;
      std::vector<std::vector<double>> values; // [mode][point], scaled to max |w| = 1
      std::vector<double>              peak;   // max |phi| over the samples (M-normalised)
    };

    // The grid of mode_shapes.csv: samples_per_side points per side, row by row in y (the
    // rows of SampledShapes' x and y).
    std::vector<SurfacePoint>
    sampling_grid(const PlateDescription &p)
    {
      std::vector<SurfacePoint> points;
      for (int j = 0; j < samples_per_side; ++j)
        for (int i = 0; i < samples_per_side; ++i)
          points.push_back(
            {p.length_x_m * i / (samples_per_side - 1), p.length_y_m * j / (samples_per_side - 1)});
      return points;
    }

    // On a square plate a mode pair of one frequency (the (m, n) and (n, m) modes) may come
    // out of a solver as any rotation of the pair, which differs between discretisations.
    // Each such pair is turned to the shapes symmetric and antisymmetric about the diagonal
    // x = y (in that order): the eigenvectors of the reflection's 2 x 2 matrix on the pair,
    // R_ab = sum over the grid of phi_a(x, y) phi_b(y, x). A rotation keeps the pair
    // M-orthonormal and the same modes; their shapes and modal masses are then the same on
    // every backend.
    void
    orient_square_pairs(const LocatedPoints    &grid,
                        const DiscretePlate    &discrete,
                        ModeSet                &modes,
                        const PlateDescription &p)
    {
      if (std::abs(p.length_x_m - p.length_y_m) > 1e-12 * p.length_x_m)
        return;
      const auto sampled = [&](const int m) {
        std::vector<double> value, sx, sy;
        discrete.read_field(grid, modes.shapes.col(m).data(), value, sx, sy);
        return value;
      };
      const auto reflected = [](const std::vector<double> &a, const std::vector<double> &b) {
        double sum = 0;
        for (int j = 0; j < samples_per_side; ++j)
          for (int i = 0; i < samples_per_side; ++i)
            sum += a[i + samples_per_side * j] * b[j + samples_per_side * i];
        return sum;
      };
      for (int m = 0; m + 1 < modes.count(); ++m)
        {
          const double a = modes.eigenvalues_1_s2[m], b = modes.eigenvalues_1_s2[m + 1];
          if (!(a > 0) || std::abs(b - a) > paired_mode_gap * a)
            continue;
          const std::vector<double> u = sampled(m), v = sampled(m + 1);
          const double r11 = reflected(u, u), r22 = reflected(v, v), r12 = reflected(u, v);
          // The eigenvector of [[r11, r12], [r12, r22]] of the larger eigenvalue: (c, s).
          const double          angle = 0.5 * std::atan2(2 * r12, r11 - r22);
          const double          c = std::cos(angle), s = std::sin(angle);
          const Eigen::VectorXd first  = c * modes.shapes.col(m) + s * modes.shapes.col(m + 1);
          const Eigen::VectorXd second = -s * modes.shapes.col(m) + c * modes.shapes.col(m + 1);
          modes.shapes.col(m)          = first;
          modes.shapes.col(m + 1)      = second;
          ++m; // the pair is done
        }
    }

    SampledShapes
    sample(const PlateModel                 &plate,
           const DiscretePlate              &discrete,
           const ModeSet                    &modes,
           const PlateDescription           &p,
           const LocatedPoints              &grid,
           const std::vector<SurfacePoint>  &extra,
           std::vector<std::vector<double>> &at_extra)
    {
      SampledShapes s;
      for (int k = 0; k < samples_per_side; ++k)
        {
          s.x.push_back(p.length_x_m * k / (samples_per_side - 1));
          s.y.push_back(p.length_y_m * k / (samples_per_side - 1));
        }
      LocatedPoints sensors;
      plate.locate(extra, sensors);
      std::vector<double> value, sx, sy;
      for (int m = 0; m < modes.count(); ++m)
        {
          discrete.read_field(grid, modes.shapes.col(m).data(), value, sx, sy);
          // Scaled to a largest |w| of 1, the largest sample positive.
          const double largest =
            *std::max_element(value.begin(), value.end(), [](double a, double b) {
              return std::abs(a) < std::abs(b);
            });
          const double peak  = std::abs(largest);
          const double scale = peak > 0 ? 1 / largest : 0;
          for (double &v : value)
            v *= scale;
          s.values.push_back(value);
          s.peak.push_back(peak);
          discrete.read_field(sensors, modes.shapes.col(m).data(), value, sx, sy);
          for (double &v : value)
            v *= scale;
          at_extra.push_back(value);
        }
      return s;
    }

    // model_error: how far the plate theory's bending frequency may lie from
    // three-dimensional elasticity's (accuracy::plate_model_error); 0 for a rigid mode, which
    // the springs carry.
    void
    write_modes_csv(const std::string      &file,
                    const ModeSet          &modes,
                    const EigenPairs       &solve,
                    const SampledShapes    &shapes,
                    const PlateDescription &plate,
                    const bool              thin_plate_model)
    {
      std::ofstream out(file);
      out << "mode,frequency_Hz,kind,modal_mass_kg,residual,model_error\n";
      for (int m = 0; m < modes.count(); ++m)
        {
          // phi.M phi for the shape scaled to a largest |w| of 1: 1 / peak^2.
          const double modal_mass = 1 / (shapes.peak[m] * shapes.peak[m]);
          const double model_error =
            modes.kinds[m] == "elastic" ?
              accuracy::plate_model_error(plate, modes.frequency_Hz(m), thin_plate_model) :
              0;
          char line[220];
          std::snprintf(line,
                        sizeof line,
                        "%d,%.9g,%s,%.9g,%.3e,%.3e\n",
                        m + 1,
                        modes.frequency_Hz(m),
                        modes.kinds[m].c_str(),
                        modal_mass,
                        solve.residuals[m],
                        model_error);
          out << line;
        }
    }

    void
    write_shapes(const std::string &folder, const ModeSet &modes, const SampledShapes &s)
    {
      std::ofstream out(folder + "/mode_shapes.csv");
      out << "x_m,y_m";
      std::vector<std::pair<std::string, std::vector<double>>> fields;
      for (int m = 0; m < modes.count(); ++m)
        {
          char name[64];
          std::snprintf(name, sizeof name, "mode_%02d_%.6gHz", m + 1, modes.frequency_Hz(m));
          out << "," << name;
          fields.emplace_back(name, s.values[m]);
        }
      out << "\n";
      out.precision(7);
      for (std::size_t j = 0; j < s.y.size(); ++j)
        for (std::size_t i = 0; i < s.x.size(); ++i)
          {
            out << s.x[i] << "," << s.y[j];
            for (int m = 0; m < modes.count(); ++m)
              out << "," << s.values[m][i + s.x.size() * j];
            out << "\n";
          }
      write_vtu_grid(folder + "/modes.vtu", s.x, s.y, fields);
    }

    void
    write_at_sensors(const std::string                      &file,
                     const Scene                            &scene,
                     const ModeSet                          &modes,
                     const std::vector<std::vector<double>> &at)
    {
      std::ofstream out(file);
      out << "mode,frequency_Hz";
      for (const Sensor &sensor : scene.sensors)
        out << "," << sensor.name;
      out << ",hammer\n";
      for (int m = 0; m < modes.count(); ++m)
        {
          out << m + 1 << "," << modes.frequency_Hz(m);
          for (const double v : at[m])
            out << "," << v;
          out << "\n";
        }
    }

    void
    write_summary(const std::string &file,
                  const std::string &backend,
                  const ModeSet     &modes,
                  const EigenPairs  &solve,
                  const double       assembly_s,
                  const double       wall_s,
                  const int          below_band,
                  const Scene       &scene,
                  const PlateModel  &plate)
    {
      std::ofstream out(file);
      JsonWriter    json(out);
      json.begin_object();
      json.field("scene_name", scene.name);
      json.field("backend", backend);
      json.field("discretisation", modes.discretisation);
      json.field("mode_set_key", modes.key);
      json.field("dofs", static_cast<long>(modes.shapes.rows()));
      json.field("solver", solve.solver);
      json.field("shift_1_s2", mode_shift_1_s2(scene.plate));
      json.field("requested", solve.requested);
      json.field("converged", solve.converged);
      json.field("modes_below_band", below_band);
      json.field("frequency_band_Hz", scene.simulation.frequency_band_Hz);
      json.field("largest_residual",
                 *std::max_element(solve.residuals.begin(), solve.residuals.end()));
      json.field("orthonormality_error", solve.orthonormality_error);
      json.field("restarts", solve.iterations);
      json.key("wall_time_s").begin_object();
      json.field("assembly", assembly_s); // reading the scene, building the plate
      json.field("setup", solve.setup_s);
      json.field("factorisation", solve.factorisation_s);
      json.field("iterations", solve.iteration_s);
      json.field("verification", solve.verification_s);
      json.field("total", wall_s);
      json.end_object();
      json.key("plate").begin_object(); // the backend's own facts (its assembly time among them)
      plate.describe(json);
      json.end_object();
      json.end_object();
      out << "\n";
    }
  } // namespace

  int
  run_modes_command(const ModesOptions &o)
  {
    const auto start = std::chrono::steady_clock::now();
    if (o.scene.empty())
      throw InputError("SCENE", "", "a scene file (.prm or .json) after 'modes'");
    std::vector<std::string> overrides = o.overrides;
    if (!o.backend.empty())
      overrides.push_back("Backend/Type=" + o.backend);
    if (o.solver != "mumps" && o.solver != "cholmod" && o.solver != "petsc")
      throw InputError("--solver", o.solver, "mumps, cholmod or petsc");
    const Scene       scene   = Scene::load(o.scene, overrides);
    const std::string backend = scene.parameters->get("Backend/Type");
    if (backend == "auto")
      throw InputError(o.backend.empty() ? "Backend/Type" : "--backend",
                       backend,
                       "fem or fdtd (a backend with a discretised plate; auto chooses for runs "
                       "only)");
    const auto  plate    = scene.make_plate();
    const auto *discrete = dynamic_cast<const DiscretePlate *>(plate.get());
    if (!discrete)
      throw InputError(o.backend.empty() ? "Backend/Type" : "--backend",
                       backend,
                       "fem or fdtd (a backend with a discretised plate)");
    const double assembly_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string folder = !o.output.empty() ? o.output : "results/" + scene.name + "-modes";
    create_output_folder(folder);

    EigenPairs solve;
    ModeSet    modes = compute_plate_modes(
      *discrete, scene.plate, modes_to_request(scene, o.count), o.solver, solve);
    int below_band = 0;
    while (below_band < modes.count() &&
           modes.frequency_Hz(below_band) <= scene.simulation.frequency_band_Hz)
      ++below_band;
    if (o.count == 0 && below_band == modes.count())
      std::cerr << "graindamp: note: all " << modes.count()
                << " modes found lie in the band; ask for more with --count\n";

    std::vector<SurfacePoint> extra;
    for (const Sensor &sensor : scene.sensors)
      extra.push_back(sensor.position);
    extra.push_back(scene.excitation.position());
    std::vector<std::vector<double>> at_extra;
    LocatedPoints                    grid; // of mode_shapes.csv
    plate->locate(sampling_grid(scene.plate), grid);
    orient_square_pairs(grid, *discrete, modes, scene.plate);
    const SampledShapes shapes =
      sample(*plate, *discrete, modes, scene.plate, grid, extra, at_extra);

    write_modes_csv(
      folder + "/modes.csv", modes, solve, shapes, scene.plate, plate->traits().thin_plate_model);
    write_shapes(folder, modes, shapes);
    if (o.sensors)
      write_at_sensors(folder + "/modes_at_sensors.csv", scene, modes, at_extra);
    save_mode_set(modes, folder + "/modes.bin");
    const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_summary(folder + "/summary.json",
                  backend,
                  modes,
                  solve,
                  assembly_s,
                  wall_s,
                  below_band,
                  scene,
                  *plate);
    if (scene.output.plots)
      run_plot_script("plot_modes.py", folder, scene.name + " on " + backend);
    std::cerr << "graindamp: " << solve.converged << " modes of " << modes.discretisation << " ("
              << modes.shapes.rows() << " dofs), " << below_band << " below "
              << scene.simulation.frequency_band_Hz << " Hz, in " << wall_s
              << " s; largest residual "
              << *std::max_element(solve.residuals.begin(), solve.residuals.end())
              << "; results in " << folder << "\n";
    return solve.converged < solve.requested ? 1 : 0;
  }
} // namespace graindamp
