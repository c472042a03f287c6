// The H1 average of an ensemble (src/io/ensemble_average.h) against its closed forms:
//   - members of one linear system, A_m = H F_m, whatever their forces: H1 = H and the
//     coherence is 1;
//   - two members of other systems: H1 = (|F_a|^2 H_a + |F_b|^2 H_b) / (|F_a|^2 + |F_b|^2),
//     the force-weighted mean, and the coherence
//     |sum |F|^2 H|^2 / (sum |F|^2 sum |F|^2 |H|^2) < 1;
//   - noise in the acceleration, uncorrelated with the force: H1 tends to H as 1/sqrt(N),
//     and the coherence to |H|^2 P_F / (|H|^2 P_F + P_noise);
//   - percentiles as numpy's default (linear between order statistics).
#include "src/io/ensemble_average.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>

using graindamp::average_members;
using graindamp::MemberSpectra;
using graindamp::percentile;
using complex = std::complex<double>;

namespace
{
  MemberSpectra
  member(const std::vector<complex> &force, const std::vector<complex> &acceleration)
  {
    MemberSpectra m;
    for (std::size_t k = 0; k < force.size(); ++k)
      m.frequency_Hz.push_back(10.0 * k);
    m.force_N_s        = force;
    m.acceleration_m_s = {acceleration};
    return m;
  }
} // namespace

TEST(EnsembleAverage, MembersOfOneLinearSystemGiveItsAccelerance)
{
  std::mt19937_64                  random(7);
  std::normal_distribution<double> n(0, 1);
  const std::vector<complex>       h = {{2, -1}, {0.1, 3}, {-5, 0.5}, {1e-3, 0}};
  std::vector<MemberSpectra>       members;
  for (int m = 0; m < 5; ++m)
    {
      std::vector<complex> f, a;
      for (const complex hk : h)
        {
          f.push_back({n(random), n(random)});
          a.push_back(hk * f.back());
        }
      members.push_back(member(f, a));
    }
  std::vector<const MemberSpectra *> pointers;
  for (const auto &m : members)
    pointers.push_back(&m);
  const auto e = average_members(pointers);
  for (std::size_t k = 0; k < h.size(); ++k)
    {
      EXPECT_LT(std::abs(e.h1[0][k] - h[k]), 1e-14 * std::abs(h[k])) << k;
      EXPECT_NEAR(e.coherence[0][k], 1.0, 1e-14) << k;
      // Every member has the same A/F: every percentile is its level.
      for (std::size_t p = 0; p < 3; ++p)
        EXPECT_NEAR(e.spread_dB[0][p][k], 20 * std::log10(std::abs(h[k])), 1e-12);
    }
}

TEST(EnsembleAverage, TwoSystemsGiveTheForceWeightedMean)
{
  const complex fa{3, 1}, fb{-0.5, 0.2}, ha{1, 2}, hb{-4, 0.5};
  const auto    a = member({fa}, {ha * fa}), b = member({fb}, {hb * fb});
  const auto    e  = average_members({&a, &b});
  const double  wa = std::norm(fa), wb = std::norm(fb);
  const complex expected = (wa * ha + wb * hb) / (wa + wb);
  EXPECT_LT(std::abs(e.h1[0][0] - expected), 1e-14 * std::abs(expected));
  const double coherence =
    std::norm(wa * ha + wb * hb) / ((wa + wb) * (wa * std::norm(ha) + wb * std::norm(hb)));
  EXPECT_NEAR(e.coherence[0][0], coherence, 1e-14);
  EXPECT_LT(e.coherence[0][0], 0.99);
  EXPECT_NEAR(e.force_rms_N_s[0], std::sqrt((wa + wb) / 2), 1e-14);
}

TEST(EnsembleAverage, OutputNoiseAveragesOutAndLowersTheCoherence)
{
  // A = H F + noise, |F| and the noise of unit power: H1's error falls as 1/sqrt(N), and
  // the coherence tends to |H|^2 / (|H|^2 + 1).
  const complex                    h{0.6, -0.8}; // |H| = 1: coherence 1/2
  std::mt19937_64                  random(11);
  std::normal_distribution<double> n(0, std::sqrt(0.5));
  std::vector<double>              errors;
  double                           coherence = 0;
  for (const int count : {100, 10000})
    {
      std::vector<MemberSpectra> members;
      for (int m = 0; m < count; ++m)
        {
          const complex f{n(random), n(random)}, noise{n(random), n(random)};
          members.push_back(member({f}, {h * f + noise}));
        }
      std::vector<const MemberSpectra *> pointers;
      for (const auto &m : members)
        pointers.push_back(&m);
      const auto e = average_members(pointers);
      errors.push_back(std::abs(e.h1[0][0] - h));
      coherence = e.coherence[0][0];
    }
  // The standard error of H1 is sqrt(P_noise / (N P_F)): 0.1 and 0.01.
  EXPECT_LT(errors[0], 0.3);
  EXPECT_LT(errors[1], 0.03);
  EXPECT_NEAR(coherence, 0.5, 0.02);
}

TEST(EnsembleAverage, PercentilesInterpolateBetweenOrderStatistics)
{
  // numpy.percentile([4, 1, 3, 2], [0, 10, 50, 90, 100]) = [1, 1.3, 2.5, 3.7, 4]
  const std::vector<double> v = {4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(percentile(v, 0), 1);
  EXPECT_DOUBLE_EQ(percentile(v, 10), 1.3);
  EXPECT_DOUBLE_EQ(percentile(v, 50), 2.5);
  EXPECT_DOUBLE_EQ(percentile(v, 90), 3.7);
  EXPECT_DOUBLE_EQ(percentile(v, 100), 4);
  EXPECT_DOUBLE_EQ(percentile({5}, 90), 5);
}

TEST(EnsembleAverage, RefusesMembersOnOtherBins)
{
  const auto a = member({{1, 0}, {1, 0}}, {{1, 0}, {1, 0}}), b = member({{1, 0}}, {{1, 0}});
  EXPECT_THROW(average_members({&a, &b}), std::invalid_argument);
  EXPECT_THROW(average_members({}), std::invalid_argument);
}
