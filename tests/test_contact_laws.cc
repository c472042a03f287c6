// Contact laws: the contract every registered part and every composed law passes, on
// ContactBatch data alone (no DEM, no plate), for lead against lead and lead against the
// plate (Table 1). The suites are parameterised over the registries, so a new part is
// checked by registering it:
//
//   NormalForceContract  (every NormalForceRegistry name)
//     the elastic energy the part returns is the potential of f_elastic (central
//     differences, 1e-6), stiffness() is dF/d(delta) (1e-6), the elastic impact at the
//     part's peak_overlap stores the impact's kinetic energy (1e-9), and its integrated
//     duration is contact_time() (1 %);
//   EnergyClosure        (every composed law: normal force x damping x tangential force)
//     over a scripted history of one contact -- loading and unloading, shear with sticking,
//     sliding and reversal, a turning contact plane -- the work done on the contact equals
//     the change of the stored energy it reports plus its dissipation (1e-10 of the work
//     that passed through it; measured 2e-13), and the dissipation of the normal dashpot
//     and of the tangential element is >= 0 at every step (to round-off: 1e-12 of the
//     step's work and stored energy). A Mindlin spring that keeps its displacement while
//     delta changes fails this by 1e-4 of the step's energy, one that holds the whole
//     Coulomb force while sliding by 5e-4 (mindlin_tangential_force.h);
//   Restitution          (every composed law, e = 0.1, 0.5, 0.9)
//     a binary impact of the normal law, integrated by RK4 with 5000 steps a contact time,
//     rebounds at the restitution asked for, at 0.1, 1 and 5 m/s, within 1 % (measured
//     2e-5 at e = 0.1).
// Also here: a registry refuses a name twice; the contact parts' coefficients are read
// from their own subsections, and from the old paths with a note.
#include "src/base/parameters.h"
#include "src/base/registry.h"
#include "src/dem/contact/contact_law.h"
#include "src/dem/contact/mindlin_tangential_force.h"
#include "src/dem/contact/pair_properties.h"
#include "src/dem/contact/tsuji_damping.h"
#include "src/dem/particle_parameters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace graindamp;

namespace
{
  // The pair properties of Table 1 lead against itself or against the plate.
  ContactPairProperties
  lead_pair(const ContactPairType type)
  {
    const ParticleParameters lead;
    const double             E = 4.97e9, nu = 0.388; // the plate's polycarbonate
    return type == ContactPairType::particle_particle ?
             particle_pair_properties(lead) :
             boundary_pair_properties(lead, BoundaryMaterial::isotropic(E, nu));
  }

  std::string
  pair_name(const ContactPairType type)
  {
    return type == ContactPairType::particle_particle ? "ParticleParticle" : "ParticleBoundary";
  }

  // One contact in a batch: normal n, overlap, relative velocity u; the history is kept.
  void
  set_contact(ContactBatch &b, const double n[3], const double overlap, const double u[3])
  {
    b.resize(1);
    b.nx[0] = n[0], b.ny[0] = n[1], b.nz[0] = n[2], b.overlap[0] = overlap;
    b.vx[0] = u[0], b.vy[0] = u[1], b.vz[0] = u[2];
  }

  ContactBatch
  empty_batch()
  {
    ContactBatch b;
    b.resize(1);
    b.hx[0] = b.hy[0] = b.hz[0] = b.he[0] = 0;
    return b;
  }

  // Force and energy of a normal force part at one overlap.
  struct NormalSample
  {
    double force_N, energy_J, root;
  };

  NormalSample
  sample(const NormalForce &part, const double overlap)
  {
    ContactBatch b    = empty_batch();
    const double n[3] = {0, 0, 1}, u[3] = {0, 0, 0};
    set_contact(b, n, overlap, u);
    const double energy = part.compute(b, {0, b.size});
    return {b.f_elastic[0], energy, b.root_overlap[0]};
  }

  std::unique_ptr<NormalForce>
  normal_part(const std::string &name, const ContactPairType type)
  {
    return NormalForceRegistry::instance()
      .find(name, "test")
      .create(ContactKinds::one(ContactModel(), lead_pair(type)));
  }
} // namespace

// ------------------------------------------------------------------- registries

namespace
{
  struct Widget
  {
    virtual ~Widget() = default;
  };
} // namespace

TEST(Registry, RefusesANameRegisteredTwice)
{
  PluginRegistry<Widget, int> registry; // a local registry, not a family's
  registry.add({"plain", "", "the first", nullptr, nullptr});
  registry.add({"other", "", "another", nullptr, nullptr});
  try
    {
      registry.add({"plain", "", "the second", nullptr, nullptr});
      FAIL() << "a second 'plain' was accepted";
    }
  catch (const std::logic_error &e)
    {
      const std::string message = e.what();
      EXPECT_NE(message.find("Widget"), std::string::npos) << message;  // the family
      EXPECT_NE(message.find("'plain'"), std::string::npos) << message; // the name
      EXPECT_NE(message.find("registered twice"), std::string::npos) << message;
    }
  EXPECT_EQ(registry.entries().at("plain").description, "the first");
  EXPECT_EQ(registry.names(), (std::vector<std::string>{"other", "plain"}));
}

TEST(Registry, TheContactPartFamiliesRefuseTheirNamesAgain)
{
  auto &forces = NormalForceRegistry::instance();
  EXPECT_THROW(forces.add({"hertz", "", "again", nullptr, nullptr, nullptr, nullptr}),
               std::logic_error);
  EXPECT_THROW(TangentialForceRegistry::instance().add(
                 {"mindlin", "", "again", nullptr, nullptr, nullptr, nullptr}),
               std::logic_error);
  EXPECT_EQ(forces.entries().at("hertz").description.find("again"), std::string::npos);
}

// ------------------------------------------------------- the parts' parameters

namespace
{
  struct Particles
  {
    ParameterSet set;
    Particles()
    {
      ParticleParameters::declare_parameters(set.section("Particles"));
    }
    ParticleParameters
    parse() const
    {
      return ParticleParameters::parse_parameters(set.section("Particles"));
    }
  };

  void
  read_prm(ParameterSet &set, const std::string &text)
  {
    std::istringstream in(text);
    set.read_prm(in, "scene.prm");
  }
} // namespace

TEST(ContactParameters, DefaultsAreTheTableOneValues)
{
  Particles                p;
  const ParticleParameters species = p.parse();
  const auto              &tsuji   = species.contact.coefficients<TsujiDamping>();
  EXPECT_EQ(species.contact.normal_force, "hertz");
  EXPECT_EQ(species.contact.normal_damping, "tsuji");
  EXPECT_EQ(species.contact.tangential_force, "mindlin");
  EXPECT_EQ(tsuji.damping_pp, 0.912);
  EXPECT_EQ(tsuji.damping_boundary, 0.799);
  EXPECT_EQ(tsuji.restitution_pp, 0);
  EXPECT_EQ(tsuji.restitution_boundary, 0);
  EXPECT_EQ(species.contact.coefficients<MindlinTangentialForce>().friction, 0.3);
  // The law of each pair type takes the alpha of its pair type.
  const ContactLaw pp(species.contact, lead_pair(ContactPairType::particle_particle));
  const ContactLaw pb(species.contact, lead_pair(ContactPairType::particle_boundary));
  EXPECT_EQ(pp.damping_coefficient(), 0.912);
  EXPECT_EQ(pb.damping_coefficient(), 0.799);
}

TEST(ContactParameters, EachPartReadsItsOwnSubsection)
{
  Particles p;
  read_prm(p.set,
           "subsection Particles\n"
           "  subsection Tsuji\n"
           "    set Damping coefficient = 0.5\n"
           "    set Plate restitution   = 0.4\n"
           "  end\n"
           "  subsection Mindlin\n"
           "    set Friction coefficient = 0.2\n"
           "  end\n"
           "end\n");
  const ParticleParameters species = p.parse();
  const auto              &tsuji   = species.contact.coefficients<TsujiDamping>();
  EXPECT_EQ(tsuji.damping_pp, 0.5);
  EXPECT_EQ(tsuji.damping_boundary, 0.799);
  EXPECT_EQ(tsuji.restitution_boundary, 0.4);
  EXPECT_EQ(species.contact.coefficients<MindlinTangentialForce>().friction, 0.2);
  const ContactLaw pb(species.contact, lead_pair(ContactPairType::particle_boundary));
  EXPECT_NEAR(pb.restitution(), 0.4, 1e-15);
}

TEST(ContactParameters, OldPathsAreReadWithANote)
{
  Particles p;
  ::testing::internal::CaptureStderr();
  read_prm(p.set,
           "subsection Particles\n"
           "  set Damping coefficient = 0.5\n"
           "  set Plate damping coefficient = 0.6\n"
           "  set Restitution = 0.7\n"
           "end\n");
  p.set.apply_override("Particles/Friction coefficient=0.1");
  std::istringstream json(R"({"Particles": {"Plate restitution": {"value": "0.3"}}})");
  p.set.read_json(json, "scene.json");
  const std::string notes = ::testing::internal::GetCapturedStderr();

  const ParticleParameters species = p.parse();
  const auto              &tsuji   = species.contact.coefficients<TsujiDamping>();
  EXPECT_EQ(tsuji.damping_pp, 0.5);
  EXPECT_EQ(tsuji.damping_boundary, 0.6);
  EXPECT_EQ(tsuji.restitution_pp, 0.7);
  EXPECT_EQ(tsuji.restitution_boundary, 0.3);
  EXPECT_EQ(species.contact.coefficients<MindlinTangentialForce>().friction, 0.1);
  EXPECT_TRUE(p.set.was_set("Particles/Tsuji/Damping coefficient"));
  // One line per use, naming the old and the new path and where.
  EXPECT_EQ(std::count(notes.begin(), notes.end(), '\n'), 5) << notes;
  EXPECT_NE(notes.find("scene.prm:2: 'Particles/Damping coefficient' is now "
                       "'Particles/Tsuji/Damping coefficient'"),
            std::string::npos)
    << notes;
  EXPECT_NE(notes.find("--set: 'Particles/Friction coefficient' is now "
                       "'Particles/Mindlin/Friction coefficient'"),
            std::string::npos)
    << notes;
  std::printf("%s", notes.c_str());
}

TEST(ContactParameters, TheTemplateShowsOnlyTheNewPaths)
{
  Particles p;
  for (const bool json : {false, true})
    {
      std::stringstream text;
      p.set.print_template(text, json);
      // Read back: no old path in it, so no note.
      Particles copy;
      ::testing::internal::CaptureStderr();
      if (json)
        copy.set.read_json(text, "template.json");
      else
        copy.set.read_prm(text, "template.prm");
      EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
    }
  for (const auto &[path, value] : p.set.values())
    EXPECT_FALSE(p.set.is_alias(path)) << path;
  EXPECT_TRUE(p.set.is_declared("Particles/Tsuji/Restitution"));
  EXPECT_TRUE(p.set.is_declared("Particles/Mindlin/Friction coefficient"));
  EXPECT_FALSE(p.set.is_declared("Particles/Friction coefficient"));
}

TEST(ContactParameters, ValuesOutOfRangeAreRefusedUnderEitherPath)
{
  Particles p;
  EXPECT_THROW(p.set.apply_override("Particles/Tsuji/Restitution=1.5"), InputError);
  ::testing::internal::CaptureStderr();
  try
    {
      p.set.apply_override("Particles/Restitution=-1");
      ADD_FAILURE() << "accepted";
    }
  catch (const InputError &e)
    {
      // The message names the parameter by its new path.
      EXPECT_NE(std::string(e.what()).find("Particles/Tsuji/Restitution"), std::string::npos)
        << e.what();
    }
  ::testing::internal::GetCapturedStderr();
}

// ---------------------------------------------------- (a) normal force contract

namespace
{
  // gtest names: letters, digits and '_' only.
  std::string
  test_name(std::string s)
  {
    for (char &c : s)
      if (!std::isalnum(static_cast<unsigned char>(c)))
        c = '_';
    return s;
  }

  // Duration of an elastic impact at speed v: m* delta'' = -F(delta), RK4 with h.
  double
  integrated_contact_time(const NormalForce &part,
                          const double       mass,
                          const double       v,
                          const double       h)
  {
    auto acceleration = [&](const double d) {
      return d > 0 ? -sample(part, d).force_N / mass : 0.0;
    };
    double d = 0, w = v, t = 0;
    while (t == 0 || d > 0)
      {
        const double k1d = w, k1w = acceleration(d);
        const double k2d = w + 0.5 * h * k1w, k2w = acceleration(d + 0.5 * h * k1d);
        const double k3d = w + 0.5 * h * k2w, k3w = acceleration(d + 0.5 * h * k2d);
        const double k4d = w + h * k3w, k4w = acceleration(d + h * k3d);
        const double before = d;
        d += h / 6 * (k1d + 2 * k2d + 2 * k3d + k4d);
        w += h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
        t += d > 0 ? h : h * before / (before - d); // the last step only to the crossing
      }
    return t;
  }
} // namespace

class NormalForceContract : public ::testing::TestWithParam<std::string>
{};

TEST_P(NormalForceContract, ForceIsTheDerivativeOfTheEnergyAndStiffnessOfTheForce)
{
  for (const auto type : {ContactPairType::particle_particle, ContactPairType::particle_boundary})
    {
      const auto part  = normal_part(GetParam(), type);
      double     worst = 0;
      for (const double delta : {1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4})
        {
          const double       h  = 1e-4 * delta;
          const NormalSample at = sample(*part, delta), up = sample(*part, delta + h),
                             down   = sample(*part, delta - h);
          const double energy_slope = (up.energy_J - down.energy_J) / (2 * h);
          const double force_slope  = (up.force_N - down.force_N) / (2 * h);
          EXPECT_NEAR(energy_slope / at.force_N, 1.0, 1e-6)
            << pair_name(type) << " delta " << delta;
          EXPECT_NEAR(force_slope / part->stiffness(delta, 0), 1.0, 1e-6)
            << pair_name(type) << " delta " << delta;
          EXPECT_NEAR(at.root, std::sqrt(delta), 1e-15 * std::sqrt(delta));
          EXPECT_GT(at.energy_J, 0);
          worst = std::max({worst,
                            std::abs(energy_slope / at.force_N - 1),
                            std::abs(force_slope / part->stiffness(delta, 0) - 1)});
        }
      std::printf("%s %s: largest relative error of dE/d(delta) and dF/d(delta) %.2g\n",
                  GetParam().c_str(),
                  pair_name(type).c_str(),
                  worst);
    }
}

TEST_P(NormalForceContract, ElasticImpactStoresItsEnergyAndLastsTheContactTime)
{
  for (const auto type : {ContactPairType::particle_particle, ContactPairType::particle_boundary})
    {
      const auto   part = normal_part(GetParam(), type);
      const double mass = lead_pair(type).effective_mass_kg;
      for (const double v : {0.1, 1.0, 5.0})
        {
          const double peak = part->peak_overlap(v, 0);
          EXPECT_NEAR(sample(*part, peak).energy_J / (0.5 * mass * v * v), 1.0, 1e-9);
          const double t_c      = part->contact_time(v, 0);
          const double measured = integrated_contact_time(*part, mass, v, t_c / 5000);
          EXPECT_NEAR(measured / t_c, 1.0, 0.01) << pair_name(type) << " at " << v << " m/s";
          std::printf("%s %s at %.1f m/s: contact time %.5g s, integrated %.5g s\n",
                      GetParam().c_str(),
                      pair_name(type).c_str(),
                      v,
                      t_c,
                      measured);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Registered,
                         NormalForceContract,
                         ::testing::ValuesIn(NormalForceRegistry::instance().names()),
                         [](const auto &param) { return test_name(param.param); });

// ------------------------------------------------------------- composed laws

namespace
{
  struct LawCase
  {
    ContactModel    model; // the names; default coefficients
    ContactPairType type;
  };

  std::string
  law_name(const ContactModel &m)
  {
    return test_name(m.normal_force + "_" + m.normal_damping + "_" + m.tangential_force);
  }

  // Every combination of registered parts that makes a law (a damping may require a
  // normal force), for both pair types.
  std::vector<LawCase>
  every_law()
  {
    std::vector<LawCase> cases;
    for (const auto &normal : NormalForceRegistry::instance().names())
      for (const auto &damping : NormalDampingRegistry::instance().names())
        for (const auto &tangential : TangentialForceRegistry::instance().names())
          for (const auto type :
               {ContactPairType::particle_particle, ContactPairType::particle_boundary})
            {
              ContactModel m;
              m.normal_force = normal, m.normal_damping = damping, m.tangential_force = tangential;
              try
                {
                  ContactLaw(m, lead_pair(type));
                  cases.push_back({m, type});
                }
              catch (const InputError &)
                {} // not a law: an incompatible pair of parts
            }
    return cases;
  }

  // For gtest's messages.
  void
  PrintTo(const LawCase &c, std::ostream *out)
  {
    *out << law_name(c.model) << " " << pair_name(c.type);
  }

  std::string
  case_name(const ::testing::TestParamInfo<LawCase> &info)
  {
    return law_name(info.param.model) + "_" + pair_name(info.param.type);
  }
} // namespace

// ------------------------------------------------------ (b) energy closure

namespace
{
  // The prescribed relative motion of the scripted history, in [0, T]: overlap, tangential
  // displacement in the contact plane (two components), and the turn of the normal about x.
  // A window sin^2(pi t/T) starts and ends everything at rest at delta_ref, unsheared.
  struct ScriptedHistory
  {
    double T_s, delta_ref_m, shear_m;

    double
    window(const double t) const
    {
      return std::pow(std::sin(M_PI * t / T_s), 2);
    }
    double
    overlap(const double t) const
    {
      return delta_ref_m * (1 + 0.6 * window(t) * std::sin(2 * M_PI * 1300 * t));
    }
    double
    shear_1(const double t) const
    {
      return shear_m * window(t) * std::sin(2 * M_PI * 700 * t);
    }
    double
    shear_2(const double t) const
    {
      return 0.5 * shear_m * window(t) * std::sin(2 * M_PI * 1100 * t + 1);
    }
    double
    turn_rad(const double t) const
    {
      return 0.3 * window(t) * std::sin(2 * M_PI * 400 * t);
    }
  };

  struct StepLedger
  {
    double work_J, dashpot_J, tangential_J; // dissipations
  };

  // The normal, the overlap and the centred relative velocity at t (the motion over
  // [t - dt/2, t + dt/2], so the work of the step is F . u dt to second order).
  void
  prescribe(const ScriptedHistory &s,
            const double           t,
            const double           dt,
            double                 n[3],
            double                &overlap,
            double                 u[3])
  {
    const double a = s.turn_rad(t);
    n[0] = 0, n[1] = std::sin(a), n[2] = std::cos(a);
    const double e2[3] = {0, std::cos(a), -std::sin(a)}; // e1 = x
    const double t0 = t - 0.5 * dt, t1 = t + 0.5 * dt;
    const double vn = -(s.overlap(t1) - s.overlap(t0)) / dt;
    const double w1 = (s.shear_1(t1) - s.shear_1(t0)) / dt,
                 w2 = (s.shear_2(t1) - s.shear_2(t0)) / dt;
    overlap         = s.overlap(t);
    for (int k = 0; k < 3; ++k)
      u[k] = vn * n[k] + w2 * e2[k];
    u[0] += w1;
  }

  // One step of the law on the contact; the work done on it and its dissipations.
  StepLedger
  law_step(const ContactLaw &law,
           ContactBatch     &b,
           const double      n[3],
           const double      overlap,
           const double      u[3],
           const double      dt)
  {
    set_contact(b, n, overlap, u);
    law.compute(b, dt);
    const double f[3]       = {b.fx[0], b.fy[0], b.fz[0]};
    const double fn         = f[0] * n[0] + f[1] * n[1] + f[2] * n[2];
    const double un         = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
    const double work       = -(f[0] * u[0] + f[1] * u[1] + f[2] * u[2]) * dt;
    const double dashpot    = -(fn - b.f_elastic[0]) * un * dt;
    const double tangential = work + fn * un * dt - (b.he[0] - b.he_before[0]);
    return {work, dashpot, tangential};
  }

  struct HistorySummary
  {
    double work_J = 0, throughput_J = 0, dissipated_J = 0, stored_start_J = 0, stored_end_J = 0;
    double worst_step          = 0; // most negative step dissipation / the step's energy scale
    double negative_J          = 0; // the sum of the negative step dissipations
    long   first_negative_step = -1;
    long   steps = 0, sliding_steps = 0; // at the largest ratio |F_t| / F_n of the history
  };

  // Runs the scripted history of one contact through `law` and sums its ledger.
  HistorySummary
  run_history(const ContactLaw      &law,
              const ScriptedHistory &history,
              const double           initial_energy_J,
              const long             steps)
  {
    HistorySummary r;
    r.steps                = steps;
    r.stored_start_J       = initial_energy_J;
    const double        dt = history.T_s / steps;
    ContactBatch        b  = empty_batch();
    std::vector<double> ratio(steps, 0.0);
    for (long k = 1; k < steps; ++k)
      {
        double n[3], overlap, u[3];
        prescribe(history, k * dt, dt, n, overlap, u);
        const StepLedger step = law_step(law, b, n, overlap, u, dt);
        // Round-off of the terms that make the step's ledger.
        const double scale = std::abs(step.work_J) + b.he[0] + b.he_before[0] + 1e-300;
        const double least = std::min(step.dashpot_J, step.tangential_J) / scale;
        if (least < -1e-12 && r.first_negative_step < 0)
          r.first_negative_step = k;
        r.worst_step = std::min(r.worst_step, least);
        r.negative_J += std::min(0.0, step.dashpot_J) + std::min(0.0, step.tangential_J);
        r.work_J += step.work_J, r.throughput_J += std::abs(step.work_J);
        r.dissipated_J += step.dashpot_J + step.tangential_J;
        const double f2 = b.fx[0] * b.fx[0] + b.fy[0] * b.fy[0] + b.fz[0] * b.fz[0];
        ratio[k]        = std::sqrt(std::max(0.0, f2 / (b.f_normal[0] * b.f_normal[0]) - 1));
      }
    r.stored_end_J   = b.elastic_energy_J;
    const double top = *std::max_element(ratio.begin(), ratio.end());
    r.sliding_steps  = std::count_if(ratio.begin(), ratio.end(), [&](const double q) {
      return q > top * (1 - 1e-9);
    });
    return r;
  }
} // namespace

class EnergyClosure : public ::testing::TestWithParam<LawCase>
{};

TEST_P(EnergyClosure, WorkIsStoredOrDissipatedAndDissipationIsNeverNegative)
{
  const LawCase              &c          = GetParam();
  const ContactPairProperties pair       = lead_pair(c.type);
  const auto                  normal     = normal_part(c.model.normal_force, c.type);
  const auto                  tangential = TangentialForceRegistry::instance()
                            .find(c.model.tangential_force, "test")
                            .create(ContactKinds::one(c.model, pair));
  // About 1 um of overlap; shear to twice the displacement at which the tangential spring
  // holds 0.3 of the normal force, so that the contact sticks, slides and reverses.
  const double          delta = 1e-6, k_t = tangential->stiffness(delta, 0);
  const double          slip = k_t > 0 ? 0.3 * sample(*normal, delta).force_N / k_t : delta;
  const ScriptedHistory history{0.01, delta, 2 * slip};
  const HistorySummary  r = run_history(ContactLaw(c.model, pair),
                                       history,
                                       sample(*normal, history.overlap(0)).energy_J,
                                       100000);

  const double residual = r.work_J - (r.stored_end_J - r.stored_start_J) - r.dissipated_J;
  EXPECT_LT(std::abs(residual) / r.throughput_J, 1e-10);
  EXPECT_GE(r.worst_step, -1e-12) << "negative dissipation, first at step "
                                  << r.first_negative_step;
  EXPECT_GT(r.dissipated_J, 0);
  if (k_t > 0)
    {
      EXPECT_GT(r.sliding_steps, r.steps / 100) << "the history slid";
    }
  std::printf("%s %s: work %.6g J (throughput %.6g J), dissipated %.6g J, stored %.6g -> %.6g J; "
              "closure %.2g of the throughput; most negative step dissipation %.2g of the step's "
              "energy scale, negative steps sum to %.2g of the dissipation; %ld of %ld steps "
              "sliding\n",
              law_name(c.model).c_str(),
              pair_name(c.type).c_str(),
              r.work_J,
              r.throughput_J,
              r.dissipated_J,
              r.stored_start_J,
              r.stored_end_J,
              residual / r.throughput_J,
              r.worst_step,
              r.negative_J / r.dissipated_J,
              r.sliding_steps,
              r.steps);
}

INSTANTIATE_TEST_SUITE_P(Registered, EnergyClosure, ::testing::ValuesIn(every_law()), case_name);

// ---------------------------------------------------------- (c) restitution

namespace
{
  // How to ask each damping part for a restitution e (of both pair types). A damping part
  // that is registered without a line here fails the suite: add its line.
  const std::map<std::string, std::function<void(ContactModel &, double)>> &
  restitution_recipes()
  {
    static const std::map<std::string, std::function<void(ContactModel &, double)>> recipes = {
      {"tsuji", [](ContactModel &m, const double e) {
         auto &tsuji          = m.coefficients<TsujiDamping>();
         tsuji.restitution_pp = tsuji.restitution_boundary = e;
       }}};
    return recipes;
  }

  // A binary impact at closing speed v under the law's normal force: m* delta'' = -F_n,
  // RK4 with h; returns the separation speed over v.
  double
  integrated_restitution(const ContactLaw &law, const double mass, const double v, const double h)
  {
    ContactBatch b            = empty_batch();
    auto         acceleration = [&](const double d, const double w) {
      if (d <= 0)
        return 0.0;
      const double n[3] = {0, 0, 1}, u[3] = {0, 0, -w}; // closing: the first body moves against n
      set_contact(b, n, d, u);
      b.hx[0] = b.hy[0] = b.hz[0] = b.he[0] = 0;
      law.compute(b, h);
      return -b.f_normal[0] / mass;
    };
    double d = 0, w = v;
    for (long step = 0; step < 100000000 && (d > 0 || w > 0); ++step)
      {
        const double k1d = w, k1w = acceleration(d, w);
        const double k2d = w + 0.5 * h * k1w, k2w = acceleration(d + 0.5 * h * k1d, k2d);
        const double k3d = w + 0.5 * h * k2w, k3w = acceleration(d + 0.5 * h * k2d, k3d);
        const double k4d = w + h * k3w, k4w = acceleration(d + h * k3d, k4d);
        d += h / 6 * (k1d + 2 * k2d + 2 * k3d + k4d);
        w += h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
      }
    return -w / v;
  }

  struct RestitutionCase
  {
    LawCase law;
    double  restitution;
  };

  void
  PrintTo(const RestitutionCase &c, std::ostream *out)
  {
    PrintTo(c.law, out);
    *out << " e = " << c.restitution;
  }

  std::vector<RestitutionCase>
  every_restitution_case()
  {
    std::vector<RestitutionCase> cases;
    for (const LawCase &law : every_law())
      for (const double e : {0.1, 0.5, 0.9})
        cases.push_back({law, e});
    return cases;
  }
} // namespace

class Restitution : public ::testing::TestWithParam<RestitutionCase>
{};

TEST_P(Restitution, BinaryImpactReboundsAtTheRequestedRestitution)
{
  const RestitutionCase &c      = GetParam();
  const auto             recipe = restitution_recipes().find(c.law.model.normal_damping);
  ASSERT_NE(recipe, restitution_recipes().end())
    << "tell this suite how to ask '" << c.law.model.normal_damping << "' for a restitution";
  ContactModel model = c.law.model;
  recipe->second(model, c.restitution);
  const ContactPairProperties pair = lead_pair(c.law.type);
  const ContactLaw            law(model, pair);
  EXPECT_NEAR(law.restitution() / c.restitution, 1.0, 1e-12) << "the law reports what was asked";
  double worst = 0;
  for (const double v : {0.1, 1.0, 5.0})
    {
      const double e =
        integrated_restitution(law, pair.effective_mass_kg, v, law.contact_time(v) / 5000);
      EXPECT_NEAR(e / c.restitution, 1.0, 0.01) << "at " << v << " m/s: e = " << e;
      worst = std::max(worst, std::abs(e / c.restitution - 1));
    }
  std::printf("%s %s e = %.1f: largest relative error at 0.1-5 m/s %.2g\n",
              law_name(c.law.model).c_str(),
              pair_name(c.law.type).c_str(),
              c.restitution,
              worst);
}

INSTANTIATE_TEST_SUITE_P(Registered,
                         Restitution,
                         ::testing::ValuesIn(every_restitution_case()),
                         [](const auto &param) {
                           return case_name({param.param.law, param.index}) + "_e" +
                                  std::to_string(
                                    static_cast<int>(std::lround(10 * param.param.restitution)));
                         });
