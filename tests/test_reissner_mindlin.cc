// The `fem` backend's Reissner–Mindlin plate (fem/reissner_mindlin_mitc.h) against
// three-dimensional elasticity and the Kirchhoff plate, and its invariants:
//   Heave            the unit vertical translation strains nothing and carries the mass;
//   ThreeDimensional the paper's plate's bending modes within 0.1 % of the converged 3D
//                    model of ../shared/REFERENCES.md (CalculiX, C3D20R), where Kirchhoff's
//                    are 0.8 % to 1.7 % above it;
//   Locking          at h/L = 0.02 and 0.002 (D and rho h fixed) the eigenvalues converge in
//                    the cell size with no growth of the error as h/L falls, while theta in
//                    the shear term in place of Pi theta locks; the gap to the Kirchhoff
//                    plate falls like h (the thin limit).
#include "fem/fem_plate.h"
#include "fem/reissner_mindlin_mitc.h"
#include "modal/plate_modes.h"

#include "src/plate/accuracy_models.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

using namespace graindamp;

namespace
{
  // The paper's plate (0.5 x 0.5 x 0.01 m acrylic on 500 N/m corner springs).
  PlateDescription
  paper_plate()
  {
    PlateDescription p;
    p.corner_stiffness_N_m = 500;
    return p;
  }

  // The plate of the same D and rho h at thickness h.
  PlateDescription
  at_thickness(PlateDescription p, const double h)
  {
    const double ratio = p.thickness_m / h;
    p.youngs_modulus_Pa *= ratio * ratio * ratio;
    p.density_kg_m3 *= ratio;
    p.thickness_m = h;
    return p;
  }

  C0ipResolution
  mesh(const PlateTheory theory, const int cells, const bool mitc = true, const int degree = 3)
  {
    C0ipResolution r;
    r.degree  = degree;
    r.cells_x = r.cells_y = cells;
    r.theory              = theory;
    r.mitc_shear          = mitc;
    return r;
  }

  // The frequencies (Hz) of the lowest `count` modes, the three rigid ones included.
  std::vector<double>
  frequencies_Hz(const PlateDescription &p, const C0ipResolution &r, const int count)
  {
    const FemPlate      plate(p, r);
    EigenPairs          solve;
    std::vector<double> f;
    for (const double w2 : compute_plate_modes(plate, p, count, "mumps", solve).eigenvalues_1_s2)
      f.push_back(std::sqrt(std::max(0.0, w2)) / (2 * M_PI));
    return f;
  }
} // namespace

TEST(ReissnerMindlin, HeaveStrainsNothingAndCarriesTheMass)
{
  const PlateDescription    p = paper_plate();
  const ReissnerMindlinMitc plate(p, mesh(PlateTheory::mindlin, 6));
  const Eigen::VectorXd    &heave = plate.heave();
  const double              mass  = p.mass_per_area_kg_m2() * p.length_x_m * p.length_y_m;
  EXPECT_NEAR(heave.dot(plate.mass() * heave), mass, 1e-12 * mass);
  EXPECT_NEAR(heave.sum(), (6 * 3 + 1) * (6 * 3 + 1), 0) << "one w dof per node of Q3";
  // K_b 1 against the scale of K_b's entries (its largest diagonal) times |1|.
  const Eigen::VectorXd strain = plate.bending_stiffness() * heave;
  const double          scale =
    Eigen::VectorXd(plate.bending_stiffness().diagonal()).maxCoeff() * heave.norm();
  EXPECT_LT(strain.norm(), 1e-12 * scale);
}

TEST(ReissnerMindlin, PaperPlateMatchesThreeDimensionalElasticity)
{
  // ../shared/REFERENCES.md: the converged 3D plate lies below the Kirchhoff plate by
  // 0.84 % at its 53.65 Hz mode (the 4th, the first elastic), 1.41 % at 253.7 Hz (11th) and
  // 1.70 % at 422.8 Hz (14th, a pair).
  const PlateDescription p = paper_plate();
  const struct
  {
    int    mode;
    double kirchhoff_Hz, gap;
  } reference[] = {{3, 53.65, 0.0084}, {10, 253.7, 0.0141}, {13, 422.8, 0.0170}};
  // Cells of 2 h resolve the free edges' boundary layer (of width ~h).
  const auto mindlin   = frequencies_Hz(p, mesh(PlateTheory::mindlin, 25), 16);
  const auto kirchhoff = frequencies_Hz(p, mesh(PlateTheory::kirchhoff, 14), 16);
  for (const auto &[mode, kirchhoff_Hz, gap] : reference)
    {
      const double three_d_Hz = kirchhoff_Hz * (1 - gap);
      std::printf("mode %d: 3D %.3f Hz, kirchhoff %.3f (%+.2f %%), mindlin %.3f (%+.3f %%)\n",
                  mode + 1,
                  three_d_Hz,
                  kirchhoff[mode],
                  100 * (kirchhoff[mode] / three_d_Hz - 1),
                  mindlin[mode],
                  100 * (mindlin[mode] / three_d_Hz - 1));
      EXPECT_NEAR(kirchhoff[mode], kirchhoff_Hz, 5e-4 * kirchhoff_Hz) << "the reference's plate";
      EXPECT_NEAR(mindlin[mode], three_d_Hz, 1e-3 * three_d_Hz) << "mode " << mode + 1;
    }
}

namespace
{
  double
  first_elastic_Hz(const PlateDescription &p, const C0ipResolution &r)
  {
    return frequencies_Hz(p, r, 4)[3];
  }
} // namespace

TEST(ReissnerMindlin, TheShearDoesNotLockAsThePlateThins)
{
  // The first elastic mode of the paper's plate at h/L = 0.02 and 0.002 (D and rho h
  // fixed) on 8 x 8 cells of Q2 and Q3, against the 48-cell Q3 solution of each: with MITC
  // the error does not grow as h/L falls; with theta in the shear term (unreduced) it does,
  // as the constraint grad w = theta stiffens the plate (Q2: locking; Q3 locks less).
  const PlateDescription thick = paper_plate(), thin = at_thickness(thick, 0.001);
  double                 error[2][2][2]; // [degree 2, 3][mitc, unreduced][thick, thin]
  for (const int t : {0, 1})
    {
      const PlateDescription &p         = t == 0 ? thick : thin;
      const double            converged = first_elastic_Hz(p, mesh(PlateTheory::mindlin, 48));
      for (const int d : {0, 1})
        for (const int reduced : {0, 1})
          {
            const C0ipResolution r = mesh(PlateTheory::mindlin, 8, reduced == 0, d + 2);
            error[d][reduced][t]   = first_elastic_Hz(p, r) / converged - 1;
          }
    }
  for (const int d : {0, 1})
    {
      std::printf("Q%d, 8 x 8 cells: MITC %.2e at h/L = 0.02, %.2e at 0.002; unreduced "
                  "%.2e, %.2e\n",
                  d + 2,
                  error[d][0][0],
                  error[d][0][1],
                  error[d][1][0],
                  error[d][1][1]);
      EXPECT_LT(std::abs(error[d][0][1]), 2 * std::abs(error[d][0][0]) + 1e-4) << "Q" << d + 2;
    }
  EXPECT_GT(error[0][1][1], 3 * std::abs(error[0][0][1])) << "unreduced Q2 locks: the test sees it";
}

TEST(ReissnerMindlin, TheThinLimitIsTheKirchhoffPlate)
{
  // The gap of the first elastic mode to the Kirchhoff plate (C0IP, converged) at h/L =
  // 0.02 and 0.002, D and rho h fixed: it vanishes as h/L -> 0, between like h (the free
  // edges' boundary layer) and like h^2 (the interior shear and rotary inertia): a tenth
  // to a hundredth at a tenth of the thickness.
  const PlateDescription thick = paper_plate(), thin = at_thickness(thick, 0.001);
  const auto             gap = [](const PlateDescription &p) {
    return first_elastic_Hz(p, mesh(PlateTheory::kirchhoff, 24)) /
             first_elastic_Hz(p, mesh(PlateTheory::mindlin, 48)) -
           1;
  };
  const double gap_thick = gap(thick), gap_thin = gap(thin);
  std::printf("kirchhoff / mindlin - 1: %.3e at h/L = 0.02, %.3e at 0.002\n", gap_thick, gap_thin);
  EXPECT_GT(gap_thin, 0);
  EXPECT_LT(gap_thin, 5e-4);
  EXPECT_GT(gap_thin / gap_thick, 0.01);
  EXPECT_LT(gap_thin / gap_thick, 0.11);
}

TEST(ReissnerMindlin, KirchhoffsStatedModelErrorBoundsTheThreeDimensionalGap)
{
  // accuracy::kirchhoff_model_error against the paper's plate's gaps to the 3D model
  // (../shared/REFERENCES.md): at least each gap, and within 30 % of it (an estimate
  // that bounds, not a loose one).
  const PlateDescription p = paper_plate();
  for (const auto &[frequency_Hz, gap] :
       std::vector<std::pair<double, double>>{{53.65, 0.0084}, {253.7, 0.0141}, {422.8, 0.0170}})
    {
      const double stated = accuracy::kirchhoff_model_error(p, frequency_Hz);
      EXPECT_GE(stated, gap) << frequency_Hz << " Hz";
      EXPECT_LT(stated, 1.3 * gap) << frequency_Hz << " Hz";
    }
}
