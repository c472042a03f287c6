#include "validation/ritz/ritz_response.h"

#include <algorithm>
#include <cmath>

namespace graindamp::ritz
{
  std::vector<std::complex<double>>
  point_accelerance(const RectangularPlate                &plate,
                    const std::vector<AttachedOscillator> &oscillators,
                    const PlateLosses                     &losses,
                    const double                           sensor_x,
                    const double                           sensor_y,
                    const double                           hammer_x,
                    const double                           hammer_y,
                    const std::vector<double>             &frequencies_Hz,
                    const ResponseSettings                &settings,
                    std::vector<double>                   *natural_Hz)
  {
    const int           n1 = settings.terms_coarse, n2 = settings.terms_fine;
    const RitzModes     coarse = solve_free_plate_on_corner_springs(plate, n1, oscillators);
    const RitzModes     fine   = solve_free_plate_on_corner_springs(plate, n2, oscillators);
    const double        a = plate.length_x_m, b = plate.length_y_m;
    const double        corners[4][2] = {{0, 0}, {a, 0}, {0, b}, {a, b}};
    std::vector<double> omega, damping, at_sensor, at_hammer;
    for (int j = 0; j < coarse.mode_count(); ++j)
      {
        const double f  = fine.frequencies_Hz[j] < settings.extrapolate_below_Hz ?
                            (double(n2) * n2 * fine.frequencies_Hz[j] -
                            double(n1) * n1 * coarse.frequencies_Hz[j]) /
                             (double(n2) * n2 - double(n1) * n1) :
                            fine.frequencies_Hz[j];
        const double w2 = std::pow(2 * M_PI * f, 2);
        // The energy shares of the mode (fine basis): what the oscillators carry (their mass,
        // their springs and the weight's terms) and the corners.
        const double kinetic_oscillators = fine.quadratic_form(fine.attachment_mass, j);
        const double strain_oscillators  = fine.quadratic_form(fine.attachment_stiffness, j);
        double       corner              = 0;
        for (const auto &c : corners)
          corner += std::pow(fine.evaluate(j, c[0], c[1]).displacement, 2);
        omega.push_back(2 * M_PI * f);
        damping.push_back(
          losses.mass_damping_1_s * (1 - kinetic_oscillators) +
          losses.stiffness_damping_s *
            std::max(0.0, w2 - strain_oscillators - plate.corner_stiffness_N_m * corner) +
          losses.corner_damping_N_s_m * corner);
        at_sensor.push_back(fine.evaluate(j, sensor_x, sensor_y).displacement);
        at_hammer.push_back(fine.evaluate(j, hammer_x, hammer_y).displacement);
      }
    if (natural_Hz)
      {
        natural_Hz->clear();
        for (const double w : omega)
          natural_Hz->push_back(w / (2 * M_PI));
      }
    std::vector<std::complex<double>> h;
    for (const double f : frequencies_Hz)
      {
        const double         x   = 2 * M_PI * f;
        std::complex<double> sum = 0;
        for (std::size_t j = 0; j < omega.size(); ++j)
          sum += at_sensor[j] * at_hammer[j] /
                 std::complex<double>(omega[j] * omega[j] - x * x, x * damping[j]);
        h.push_back(-x * x * sum);
      }
    return h;
  }
} // namespace graindamp::ritz
