// The exact modal step (modal/exact_modal_step.h), one mode q'' + c q' + k q = p:
// - free decay against the analytic damped oscillation (in long double) after 1e4 steps,
//   at omega dt from 1e-6 to 1: within 1e-12 of the amplitude (round-off grows as N eps);
// - under a constant load the static deflection p / k is a fixed point, and the damped
//   response settles onto it;
// - a rigid mode (k = 0, c = 0) moves as a free mass: q0 + v0 t + p t^2 / 2;
// and the bank of modes with implicit point dashpots (modal/modal_oscillators.h):
// - the dashpots never add energy, at any c and dt, and the step's energy change is the
//   loads' work minus their dissipation, to round-off;
// - one mode under one dashpot converges at order 2 in dt to the mode with that damping;
// - the step's integrals (int q dt, int v^2 dt) against Simpson's rule on 1e4 exact
//   sub-steps, and the energy identity Delta E = p Delta q - c int v^2 dt they give, for a
//   bank with modal damping and dashpots of either sign.
#include "modal/exact_modal_step.h"
#include "modal/modal_oscillators.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace graindamp;

namespace
{
  // The analytic free decay of an underdamped mode, in long double.
  long double
  free_decay(const long double omega,
             const long double zeta,
             const long double q0,
             const long double v0,
             const long double t)
  {
    const long double wd = omega * std::sqrt(1 - zeta * zeta);
    return std::exp(-zeta * omega * t) *
           (q0 * std::cos(wd * t) + (v0 + zeta * omega * q0) / wd * std::sin(wd * t));
  }
} // namespace

TEST(ExactModalStep, FreeDecayMatchesTheAnalyticOscillation)
{
  const double omega = 2 * M_PI * 100;
  for (const double omega_dt : {1e-6, 1e-4, 1e-2, 0.3, 1.0})
    for (const double zeta : {0.0, 0.01, 0.3})
      {
        const double   dt = omega_dt / omega;
        ExactModalStep step(omega * omega, 2 * zeta * omega, dt);
        double         q = 1e-3, v = 0.2;
        const double   amplitude = std::hypot(1e-3, 0.2 / omega);
        double         worst     = 0;
        for (int n = 1; n <= 10000; ++n)
          {
            step.advance(q, v, 0);
            if (n % 100 == 0)
              worst =
                std::max(worst,
                         static_cast<double>(std::abs(
                           q -
                           free_decay(omega, zeta, 1e-3, 0.2, n * static_cast<long double>(dt)))) /
                           amplitude);
          }
        EXPECT_LT(worst, 1e-12) << "omega dt " << omega_dt << ", zeta " << zeta;
        std::printf(
          "omega dt %.0e, zeta %.2f: largest error over 1e4 steps %.1e of the amplitude\n",
          omega_dt,
          zeta,
          worst);
      }
}

TEST(ExactModalStep, ConstantLoadGivesTheStaticDeflection)
{
  const double omega = 2 * M_PI * 40, p = 3.0, k = omega * omega;
  for (const double omega_dt : {1e-6, 1e-3, 1.0})
    {
      const double   dt = omega_dt / omega;
      ExactModalStep undamped(k, 0, dt), damped(k, 0.5 * omega, dt);
      double         q = p / k, v = 0;
      for (int n = 0; n < 10000; ++n)
        undamped.advance(q, v, p);
      EXPECT_NEAR(q / (p / k), 1, 1e-13) << "a fixed point, omega dt " << omega_dt;
      EXPECT_LT(std::abs(v) / (omega * p / k), 1e-13);
      // Damped (zeta = 0.25), from rest: settled after 60 decay times.
      double     r = 0, u = 0;
      const long steps = static_cast<long>(std::ceil(60 / (0.25 * omega) / dt));
      if (steps > 2e7)
        continue;
      for (long n = 0; n < steps; ++n)
        damped.advance(r, u, p);
      EXPECT_NEAR(r / (p / k), 1, 1e-12) << "omega dt " << omega_dt;
    }
}

TEST(ExactModalStep, RigidModeMovesAsAFreeMass)
{
  const double   dt = 1e-6, p = 2.5;
  ExactModalStep step(0, 0, dt);
  double         q = 0.01, v = -0.3;
  const int      n = 10000;
  for (int k = 0; k < n; ++k)
    step.advance(q, v, p);
  // Round-off only, growing as N eps (each step's addition rounds the same way).
  const double t = n * dt, q_exact = 0.01 - 0.3 * t + 0.5 * p * t * t, v_exact = -0.3 + p * t;
  EXPECT_NEAR(q, q_exact, n * 1e-16 * std::abs(q_exact));
  EXPECT_NEAR(v, v_exact, n * 1e-16 * std::abs(v_exact));
  std::printf("rigid mode after %d steps: q off by %.1e, v by %.1e (relative)\n",
              n,
              std::abs(q / q_exact - 1),
              std::abs(v / v_exact - 1));
}

TEST(ModalOscillators, DashpotsAreDissipativeAtAnyStepAndTheEnergyCloses)
{
  // 30 modes from rigid (omega = 0) to 5 kHz, random shapes at four corners, no modal
  // damping; a random start, a random load for 100 steps, then free.
  const int       modes = 30;
  Eigen::VectorXd omega2(modes), none = Eigen::VectorXd::Zero(modes);
  for (int r = 0; r < modes; ++r)
    omega2[r] = std::pow(2 * M_PI * 5000.0 * r / (modes - 1), 2);
  std::srand(7);
  const Eigen::MatrixXd shapes = Eigen::MatrixXd::Random(4, modes);
  const Eigen::VectorXd start  = Eigen::VectorXd::Random(modes),
                        load   = Eigen::VectorXd::Random(modes);
  for (const double c : {1.0, 1e4, 1e8})
    for (const double dt : {1e-7, 1e-5, 1e-3})
      {
        ModalOscillators bank(omega2, none, shapes, c, dt);
        bank.velocity()   = start;
        double worst_gain = 0, worst_identity = 0;
        for (int n = 0; n < 2000; ++n)
          {
            const Eigen::VectorXd p  = n < 100 ? load : Eigen::VectorXd::Zero(modes);
            const Eigen::VectorXd q0 = bank.displacement();
            const double          e0 = bank.energy_J();
            bank.advance(p);
            const double change = bank.energy_J() - e0;
            const double work   = p.dot(bank.displacement() - q0);
            EXPECT_GE(bank.dashpot_dissipation_J(), 0);
            worst_identity = std::max(worst_identity,
                                      std::abs(change - (work - bank.dashpot_dissipation_J())) /
                                        std::max(e0, 1e-300));
            if (n >= 100)
              worst_gain = std::max(worst_gain, change / e0);
          }
        EXPECT_LT(worst_gain, 1e-12) << "c " << c << ", dt " << dt;
        EXPECT_LT(worst_identity, 1e-10) << "c " << c << ", dt " << dt;
        std::printf("c %.0e N s/m, dt %.0e s: largest free energy gain %.1e, energy identity "
                    "%.1e (relative), energy left %.3e of %.3e J\n",
                    c,
                    dt,
                    worst_gain,
                    worst_identity,
                    bank.energy_J(),
                    0.5 * start.squaredNorm());
      }
}

TEST(ModalOscillators, OneDashpotOnOneModeConvergesAtOrderTwo)
{
  // A dashpot c where the mode's shape is 1 is the modal damping c: the exact step with
  // damping c is the reference.
  const double omega = 2 * M_PI * 200, c = 300, end = 0.02;
  double       previous = 0, order = 0;
  for (const int n : {2000, 4000, 8000})
    {
      const double     dt = end / n;
      ModalOscillators bank(Eigen::VectorXd::Constant(1, omega * omega),
                            Eigen::VectorXd::Zero(1),
                            Eigen::MatrixXd::Ones(1, 1),
                            c,
                            dt);
      ExactModalStep   exact(omega * omega, c, dt);
      bank.displacement()[0] = 1e-3;
      double q = 1e-3, v = 0, worst = 0;
      for (int k = 0; k < n; ++k)
        {
          bank.advance(Eigen::VectorXd::Zero(1));
          exact.advance(q, v, 0);
          worst = std::max(worst, std::abs(bank.displacement()[0] - q) / 1e-3);
        }
      if (previous > 0)
        order = std::log2(previous / worst);
      std::printf("dt %.2e s: largest difference %.3e of the amplitude%s\n",
                  dt,
                  worst,
                  previous > 0 ? (", order " + std::to_string(order)).c_str() : "");
      previous = worst;
    }
  EXPECT_NEAR(order, 2, 0.1);
}

TEST(ExactModalStep, StepIntegralsMatchAFineQuadratureAndCloseTheEnergy)
{
  const double omega = 2 * M_PI * 150;
  // (zeta = 500 at omega dt = 1 is c dt = 1000, a pseudo-mode on stiff corner springs: the
  // block exponential over the whole step overflowed there, so the integrals are taken over
  // sub-steps of c h <= 1 and doubled.)
  for (const double omega_dt : {1e-6, 1e-3, 0.3, 1.0, 3.0})
    for (const double zeta : {0.0, 0.05, 2.0, 500.0})
      {
        const double   dt = omega_dt / omega, k = omega * omega, c = 2 * zeta * omega;
        const double   q0 = 2e-4, v0 = -0.07, p = 40.0;
        ExactModalStep step(k, c, dt);
        // Simpson on 1e4 sub-steps of the same exact map (their values are exact), more
        // where the damping's transient is short (at most c h = 1e-3).
        const int      parts = 2 * static_cast<int>(std::ceil(std::max(5000.0, 500 * c * dt)));
        ExactModalStep fine(k, c, dt / parts);
        double         q = q0, v = v0, int_q = 0, int_v2 = 0;
        for (int j = 0; j <= parts; ++j)
          {
            const double weight = (j == 0 || j == parts) ? 1 : (j % 2 ? 4 : 2);
            int_q += weight * q, int_v2 += weight * v * v;
            if (j < parts)
              fine.advance(q, v, p);
          }
        int_q *= dt / parts / 3, int_v2 *= dt / parts / 3;
        const double iq = step.displacement_integral(q0, v0, p);
        const double iv = step.velocity_square_integral(q0, v0, p);
        EXPECT_NEAR(iq / int_q, 1, 1e-10) << "omega dt " << omega_dt << ", zeta " << zeta;
        EXPECT_NEAR(iv / int_v2, 1, 1e-10) << "omega dt " << omega_dt << ", zeta " << zeta;
        double qe = q0, ve = v0;
        step.advance(qe, ve, p);
        const double e0 = 0.5 * (v0 * v0 + k * q0 * q0), e1 = 0.5 * (ve * ve + k * qe * qe);
        const double identity = e1 - e0 - (p * (qe - q0) - c * iv);
        EXPECT_LT(std::abs(identity), 1e-12 * (e0 + std::abs(p * (qe - q0))))
          << "omega dt " << omega_dt << ", zeta " << zeta;
        std::printf("omega dt %.0e, zeta %.2f: int q dt off by %.1e, int v^2 dt by %.1e, "
                    "energy identity %.1e\n",
                    omega_dt,
                    zeta,
                    std::abs(iq / int_q - 1),
                    std::abs(iv / int_v2 - 1),
                    std::abs(identity) / (e0 + std::abs(p * (qe - q0))));
      }
}

TEST(ModalOscillators, TheEnergyClosesWithModalDampingAndDashpotsOfEitherSign)
{
  // 20 modes with c_r = mu + xi omega_r^2 (the paper's mu and xi), dashpots at four points
  // with c = 50 and with the small negative c = c_d - xi k of a stiff spring; a load for
  // 200 steps, then free: energy change = work - modal dissipation - dashpot dissipation.
  const int       modes = 20;
  Eigen::VectorXd omega2(modes), damping(modes);
  for (int r = 0; r < modes; ++r)
    {
      omega2[r]  = std::pow(2 * M_PI * 3000.0 * r / (modes - 1), 2);
      damping[r] = 20 + 5e-7 * omega2[r];
    }
  std::srand(11);
  const Eigen::MatrixXd shapes = Eigen::MatrixXd::Random(4, modes);
  const Eigen::VectorXd load   = Eigen::VectorXd::Random(modes);
  for (const double c : {50.0, -0.05})
    {
      ModalOscillators bank(omega2, damping, shapes, c, 1e-5);
      double           worst = 0, dissipated = 0;
      for (int n = 0; n < 3000; ++n)
        {
          const Eigen::VectorXd p  = n < 200 ? load : Eigen::VectorXd::Zero(modes);
          const Eigen::VectorXd q0 = bank.displacement();
          const double          e0 = bank.energy_J();
          bank.advance(p);
          const double loss = bank.modal_dissipation_J() + bank.dashpot_dissipation_J();
          const double work = p.dot(bank.displacement() - q0);
          EXPECT_GE(bank.modal_dissipation_J(), 0);
          worst =
            std::max(worst,
                     std::abs(bank.energy_J() - e0 - (work - loss)) / std::max(e0, std::abs(work)));
          dissipated += loss;
        }
      EXPECT_LT(worst, 1e-11) << "c " << c;
      EXPECT_GT(dissipated, 0);
      std::printf("dashpots c %.2f N s/m: energy identity within %.1e per step, dissipated "
                  "%.4e J, left %.3e J\n",
                  c,
                  worst,
                  dissipated,
                  bank.energy_J());
    }
}
