// The coupler's subcycling (src/coupling/coupler.h): the plate advances once per window of
// m DEM steps, reading its surface extrapolated from the window's start, its loads the
// contacts' impulse over the window by the trapezoidal rule on the DEM's levels. Tested on a
// plate made for this test, a rigid piston on a spring stepped exactly under the step's load
// (any step is stable, its energy and momentum are known in closed form), and on the rigid
// floor:
// - the impulse the particles lose is what the plate gains, to round-off, whatever m;
// - the energy balance closes once the coupling defect (the work the particles saw minus
//   the work the plate received) is counted, and the defect vanishes as m -> 1 for an
//   exact plate;
// - the automatic ratio follows the plate's limit (the band here).
#include "src/base/binary_io.h"
#include "src/base/json_writer.h"
#include "src/coupling/coupled_simulation.h"
#include "src/coupling/coupler.h"
#include "src/coupling/scene.h"
#include "src/dem/contact/pair_properties.h"
#include "src/plate/plate_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace graindamp;

namespace
{
  // The whole plate as one rigid piston of the plate's mass on the four corner springs,
  // w'' M + K w = F, stepped exactly under the step's constant load. Its surface is flat,
  // at h/2 + w, extrapolated over a window as w + v s + a s^2 / 2 with a = (F - K w) / M
  // under the last window's load F.
  class PistonPlate : public PlateModel
  {
  public:
    PistonPlate(const ParameterSection &, const PlateDescription &plate, const ModellingNeeds &)
      : plate_(plate)
      , mass_(plate.mass_kg())
      , stiffness_(4 * plate.corner_stiffness_N_m)
    {}
    static void
    declare_parameters(const ParameterSection &)
    {}

    std::string
    name() const override
    {
      return "piston";
    }
    TimeStepNeeds
    time_step_needs(double) const override
    {
      TimeStepNeeds needs;
      needs.subcycles            = true;
      needs.holds_load_over_step = true;
      return needs;
    }
    void
    prepare(const RunPlan &plan) override
    {
      dt_ = plan.time_step_s;
      w_ = v_ = a_ = 0;
      reset_energy_accounts();
    }
    void
    enter_phase(std::size_t) override
    {}
    double
    time_step() const override
    {
      return dt_;
    }
    void
    locate(const std::vector<SurfacePoint> &points, LocatedPoints &located) const override
    {
      located.reset(0, 0);
      for (const auto &p : points)
        located.append(p, plate_.contains(p.x_m, p.y_m));
    }
    void
    surface(const LocatedPoints &located, double lead, std::vector<SurfaceState> &s) const override
    {
      s.resize(located.size());
      for (std::size_t k = 0; k < located.size(); ++k)
        s[k] = {located.on_plate(k) ?
                  0.5 * plate_.thickness_m + w_ + (v_ + 0.5 * a_ * lead) * lead :
                  -std::numeric_limits<double>::infinity(),
                v_ + a_ * lead,
                0,
                0};
    }
    std::pair<double, double>
    surface_height_range(const SurfaceBox &) const override
    {
      const double top = 0.5 * plate_.thickness_m + w_;
      return {top - std::abs(v_) * dt_, top + std::abs(v_) * dt_};
    }
    void
    advance(const PlateLoads &loads) override
    {
      double force = 0, hammer = 0;
      for (std::size_t k = 0; k < loads.size(); ++k)
        {
          force += loads.force_N(k);
          if (loads.source(k) == LoadSource::hammer)
            hammer += loads.force_N(k);
        }
      // u = w - F/K oscillates at omega; its integral gives the spring's impulse.
      const double omega = std::sqrt(stiffness_ / mass_), c = std::cos(omega * dt_),
                   s    = std::sin(omega * dt_);
      const double rest = force / stiffness_, u = w_ - rest;
      const double w_next = rest + u * c + v_ / omega * s, v_next = -u * omega * s + v_ * c;
      spring_impulse_ -= stiffness_ * (rest * dt_ + u * s / omega + v_ * (1 - c) / (omega * omega));
      work_ += (force - hammer) * (w_next - w_);
      hammer_work_ += hammer * (w_next - w_);
      before_ = {w_, v_, (force - stiffness_ * w_) / mass_};
      w_ = w_next, v_ = v_next;
      a_ = (force - stiffness_ * w_) / mass_;
    }
    void
    response(const LocatedPoints &located, std::vector<ResponseSample> &samples) const override
    {
      samples.assign(located.size(), before_);
    }
    void
    solve_static(const PlateLoads &) override
    {}
    PlateEnergies
    energies() const override
    {
      PlateEnergies e;
      e.kinetic_J      = 0.5 * mass_ * v_ * v_;
      e.strain_J       = 0.5 * stiffness_ * w_ * w_;
      e.contact_work_J = work_;
      e.hammer_work_J  = hammer_work_;
      return e;
    }
    PlateMomentum
    momentum() const override
    {
      return {mass_ * v_, spring_impulse_};
    }
    void
    reset_energy_accounts() override
    {
      work_ = hammer_work_ = spring_impulse_ = 0;
    }
    double
    energy_balance_tolerance() const override
    {
      return 1e-4;
    }
    bool
    state_is_sane() const override
    {
      return std::isfinite(w_ + v_);
    }
    void
    make_state_non_finite() override
    {
      w_ = std::nan("");
    }
    void
    save_state(std::ostream &out) const override
    {
      for (const double x : {w_, v_, a_, work_, hammer_work_, spring_impulse_})
        binary::write(out, x);
    }
    void
    load_state(std::istream &in) override
    {
      for (double *x : {&w_, &v_, &a_, &work_, &hammer_work_, &spring_impulse_})
        *x = binary::read<double>(in);
    }
    void
    describe(JsonWriter &) const override
    {}

  private:
    PlateDescription plate_;
    double mass_, stiffness_, dt_ = 0, w_ = 0, v_ = 0, a_ = 0, work_ = 0, hammer_work_ = 0,
                              spring_impulse_ = 0;
    ResponseSample before_{0, 0, 0};
  };

  GRAINDAMP_REGISTER_PLATE(PistonPlate,
                           "piston",
                           "",
                           "a rigid piston on springs, for the subcycling test")

  const std::string paper = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/paper.prm";

  // Ten spheres dropped at 1 m/s on the piston without gravity; m DEM steps per piston step.
  struct Drop
  {
    double particle_gain_N_s, plate_gain_N_s, balance_error, defect_J, dissipated_J;
  };

  Drop
  drop(const int substeps)
  {
    const Scene       s = Scene::load(paper,
                                {"Backend/Type=piston",
                                       "Particles/Count=10",
                                       "Simulation/Gravity=0",
                                       "Plate/Corner spring stiffness=2e4",
                                       "Container/Height=0",
                                       "Particles/Tsuji/Damping coefficient=0.3"});
    std::vector<Vec3> positions;
    for (int k = 0; k < 10; ++k)
      positions.push_back({0.1 + 0.03 * k, 0.2 + 0.01 * k, 0.009 + 1e-4 * (k + 1)});
    DemModel dem(s.particles,
                 BoundaryMaterial::isotropic(s.plate.youngs_modulus_Pa, s.plate.poissons_ratio),
                 s.container,
                 0.0,
                 positions);
    for (auto &v : dem.particles().vz)
      v = -1.0;
    auto         plate = s.make_plate();
    const double dt    = choose_time_step(s, &dem, *plate).time_step_s;
    plate->prepare({substeps * dt, {{"run", 0.0, 0, 0.0}}});
    Coupler coupler(*plate, &dem, nullptr, dt, substeps);
    double  before = 0;
    for (const double v : dem.particles().vz)
      before += dem.mass() * v;
    const double stored_before =
      dem.energies().stored_J() + 0.5 * dem.mass() * 10; // moving at 1 m/s
    const long windows = static_cast<long>(0.003 / (substeps * dt));
    for (long n = 0; n < windows; ++n)
      coupler.advance(n * substeps * dt);
    double after = 0;
    for (const double v : dem.particles().vz)
      after += dem.mass() * v;
    const PlateMomentum m = plate->momentum();
    EnergyBalance       energy;
    energy.stored_start_J         = stored_before;
    energy.stored_end_J           = dem.energies().stored_J() + plate->energies().stored_J();
    energy.dissipated_particles_J = dem.energies().dissipated_J;
    energy.coupling_defect_J      = coupler.coupling_defect_J();
    energy.kinetic_start_J        = 0.5 * dem.mass() * 10;
    return {after - before,
            m.momentum_N_s - m.support_impulse_N_s,
            energy.balance_error(),
            energy.coupling_defect_J,
            energy.dissipated_particles_J};
  }
} // namespace

TEST(Subcycling, PistonKeepsTheImpulseAndClosesTheBalanceWithTheDefect)
{
  double defect_at_one = 0;
  for (const int m : {1, 4, 16, 64})
    {
      const Drop d = drop(m);
      EXPECT_GT(d.particle_gain_N_s, 0);
      EXPECT_NEAR(d.plate_gain_N_s / -d.particle_gain_N_s, 1.0, 1e-12) << "m = " << m;
      // The drop's own integration error is 7.6e-5 at m = 1 (measured); the window adds
      // little up to m = 16 and 1.5e-4 at m = 64, where the extrapolated surface is 64 DEM
      // steps old at the window's end.
      EXPECT_LT(d.balance_error, m <= 16 ? 1e-4 : 5e-4) << "m = " << m;
      if (m == 1)
        defect_at_one = std::abs(d.defect_J);
      else
        EXPECT_GT(std::abs(d.defect_J), defect_at_one) << "the defect grows with the window";
      std::printf("m = %2d: impulse particles %.12g, piston %.12g N s; dissipated %.4e J, coupling "
                  "defect %.3e J, balance error %.2e\n",
                  m,
                  d.particle_gain_N_s,
                  d.plate_gain_N_s,
                  d.dissipated_J,
                  d.defect_J,
                  d.balance_error);
    }
}

TEST(Subcycling, RigidFloorRatioFollowsTheBandAndTheBalanceCloses)
{
  // The shaken bed, 200 particles, the floor's step set by the band (10 steps a period).
  const std::string bed = std::string(GRAINDAMP_SOURCE_DIR) + "/validation/scenes/shaken_bed.prm";
  for (const double band : {5000.0, 100000.0})
    {
      const Scene       s = Scene::load(bed,
                                  {"Particles/Count=200",
                                         "Simulation/Settling time=0.1",
                                         "Simulation/End time=0.02",
                                         "Simulation/Frequency band=" + std::to_string(band)});
      CoupledSimulation simulation(s);
      const int         expected =
        std::max(1, static_cast<int>(std::floor(1 / (10 * band) / 1e-6 * (1 + 1e-12))));
      EXPECT_EQ(simulation.time_step().substeps, expected);
      const RunResult r = simulation.simulate();
      ASSERT_EQ(r.status, "ok");
      EXPECT_GT(r.energy.supplied_J, 0);
      EXPECT_LT(r.energy.balance_error(), 1e-3) << "band " << band;
      std::printf("band %.0f Hz: %d DEM steps per floor step; supplied %.4e J, dissipated %.4e J, "
                  "coupling defect %.3e J, balance error %.2e\n",
                  band,
                  simulation.time_step().substeps,
                  r.energy.supplied_J,
                  r.energy.dissipated_J(),
                  r.energy.coupling_defect_J,
                  r.energy.balance_error());
    }
}

TEST(Subcycling, BarePlateOnAnUnconditionallyStablePlateGetsAFiniteStep)
{
  // No particles, a plate with no stability limit: the band sets the step, and says so.
  const Scene       s = Scene::load(paper,
                              {"Backend/Type=piston",
                                     "Particles/Count=0",
                                     "Plate/Corner spring stiffness=1e4",
                                     "Simulation/Frequency band=1000"});
  CoupledSimulation simulation(s);
  EXPECT_NEAR(simulation.time_step().plate_step_s, 1e-4, 1e-15);
  EXPECT_EQ(simulation.time_step().plate_limited_by, "band");
  const RunResult r = simulation.simulate();
  EXPECT_EQ(r.status, "ok");
}
