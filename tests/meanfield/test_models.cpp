#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "sfrc/core/error.hpp"
#include "sfrc/meanfield/eshelby.hpp"
#include "sfrc/meanfield/models.hpp"

using namespace sfrc;
using namespace sfrc::meanfield;

namespace {
const Isotropic kPA6{2.03e9, 0.33};
const Isotropic kGlass{72.5e9, 0.22};

Composite composite(double f, double a) { return {kPA6, kGlass, f, a, 0.0}; }

void expect_close(const Mat6& a, const Mat6& b, double rel, const std::string& what) {
  double scale = 0;
  for (const auto& r : b)
    for (double x : r) scale = std::max(scale, std::abs(x));
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(a[i][j], b[i][j], rel * scale) << what << " C" << i + 1 << j + 1;
}

// a - b positive semi-definite (in the energy sense): min eigenvalue of the difference >= 0.
bool dominates(const Mat6& a, const Mat6& b) {
  const double tol = 1e-9 * std::abs(a[0][0]);
  return min_eigenvalue(add6(a, b, -1.0)) >= -tol;
}

// Classical Hashin-Shtrikman bounds for isotropic two-phase composites (Hashin & Shtrikman 1963),
// written with the reference phase 1.
Isotropic hs_classical(const Isotropic& p1, double f1, const Isotropic& p2) {
  const double K1 = p1.bulk(), G1 = p1.mu(), K2 = p2.bulk(), G2 = p2.mu(), f2 = 1 - f1;
  const double K = K1 + f2 / (1 / (K2 - K1) + 3 * f1 / (3 * K1 + 4 * G1));
  const double G = G1 + f2 / (1 / (G2 - G1) + 6 * f1 * (K1 + 2 * G1) / (5 * G1 * (3 * K1 + 4 * G1)));
  return Isotropic::from_bulk_shear(K, G);
}
}  // namespace

TEST(MeanField, EmptyAndFullFibreFractionGiveThePhases) {
  for (const auto& m : models()) {
    for (double a : {1.0, 18.0}) {
      expect_close(m.estimate(composite(0.0, a)), isotropic_stiffness(kPA6), 1e-10, std::string(m.name) + " f=0");
      expect_close(m.estimate(composite(1.0, a)), isotropic_stiffness(kGlass), 1e-10, std::string(m.name) + " f=1");
    }
  }
}

TEST(MeanField, TandonWengIsTheClosedFormOfMoriTanaka) {
  for (double a : {0.5, 2.0, 18.0, 200.0}) {
    for (double f : {0.05, 0.157, 0.4}) {
      const auto mt = engineering_constants(mori_tanaka(composite(f, a)));
      const auto tw = engineering_constants(tandon_weng(composite(f, a)));
      EXPECT_NEAR(tw.E11, mt.E11, 1e-10 * mt.E11) << a << " " << f;
      EXPECT_NEAR(tw.E22, mt.E22, 1e-10 * mt.E22) << a << " " << f;
      EXPECT_NEAR(tw.nu12, mt.nu12, 1e-10) << a << " " << f;
      EXPECT_NEAR(tw.nu23, mt.nu23, 1e-10) << a << " " << f;
      EXPECT_NEAR(tw.G12, mt.G12, 1e-10 * mt.G12) << a << " " << f;
      EXPECT_NEAR(tw.G23, mt.G23, 1e-10 * mt.G23) << a << " " << f;
    }
  }
}

TEST(MeanField, TandonWengHandlesEqualLame) {
  // lambda1 == lambda0 divides by zero in the paper's form; the scaled form is regular.
  const Isotropic m{2e9, 0.3};
  const Isotropic f = Isotropic::from_bulk_shear(m.lambda() + 2.0 / 3.0 * 5e9, 5e9);  // same lambda, other mu
  ASSERT_NEAR(f.lambda(), m.lambda(), 1e-3);
  const Composite c{m, f, 0.2, 5.0, 0.0};
  const auto mt = engineering_constants(mori_tanaka(c));
  const auto tw = engineering_constants(tandon_weng(c));
  EXPECT_NEAR(tw.E11, mt.E11, 1e-8 * mt.E11);
  EXPECT_NEAR(tw.nu12, mt.nu12, 1e-8);
}

TEST(MeanField, SphereMoriTanakaIsTheHashinShtrikmanLowerBound) {
  for (double f : {0.1, 0.3, 0.6}) {
    const Composite c = composite(f, 1.0);
    const Mat6 hs = isotropic_stiffness(hs_classical(kPA6, 1 - f, kGlass));
    expect_close(mori_tanaka(c), hs, 1e-9, "MT sphere");
    expect_close(hashin_shtrikman_lower(c), hs, 1e-9, "HS- sphere");
    expect_close(hashin_shtrikman_upper(c), isotropic_stiffness(hs_classical(kGlass, f, kPA6)), 1e-9, "HS+ sphere");
  }
}

TEST(MeanField, OrderingReussBoundsEstimatesVoigt) {
  for (double a : {1.0, 5.0, 18.0}) {
    for (double f : {0.05, 0.157, 0.3}) {
      const Composite c = composite(f, a);
      const Mat6 V = voigt(c), R = reuss(c);
      const Mat6 lower = hashin_shtrikman_lower(c), upper = hashin_shtrikman_upper(c);
      for (const auto& m : models()) {
        const Mat6 C = m.estimate(c);
        if (std::string(m.name) == "halpin-tsai") {
          // Semi-empirical: its moduli lie within the bounds, but the tensor assembled from them
          // need not (nu23 = E22/(2 G23) - 1 reaches 0.73 for spheres at f = 0.3, a transverse
          // bulk stiffness above Voigt's). See docs/validation.md.
          const auto e = engineering_constants(C), ev = engineering_constants(V), er = engineering_constants(R);
          for (auto [x, lo, hi] : {std::tuple{e.E11, er.E11, ev.E11}, std::tuple{e.E22, er.E22, ev.E22},
                                   std::tuple{e.G12, er.G12, ev.G12}, std::tuple{e.G23, er.G23, ev.G23}}) {
            EXPECT_GE(x, lo) << "a=" << a << " f=" << f;
            EXPECT_LE(x, hi) << "a=" << a << " f=" << f;
          }
          continue;
        }
        EXPECT_TRUE(dominates(V, C)) << m.name << " a=" << a << " f=" << f;
        EXPECT_TRUE(dominates(C, R)) << m.name << " a=" << a << " f=" << f;
      }
      EXPECT_TRUE(dominates(upper, mori_tanaka(c))) << a << " " << f;
      EXPECT_TRUE(dominates(mori_tanaka(c), lower)) << a << " " << f;
      EXPECT_TRUE(dominates(upper, lower));
    }
  }
}

TEST(MeanField, MoriTanakaIsSymmetricAndTransverselyIsotropic) {
  const Mat6 C = mori_tanaka(composite(0.157, 18.0));
  EXPECT_LT(asymmetry(C), 1e-12);
  EXPECT_GT(min_eigenvalue(C), 0);
  EXPECT_NEAR(C[1][1], C[2][2], 1e-9 * C[1][1]);
  EXPECT_NEAR(C[0][1], C[0][2], 1e-9 * C[1][1]);
  EXPECT_NEAR(C[3][3], 0.5 * (C[1][1] - C[1][2]), 1e-9 * C[1][1]);
  EXPECT_NEAR(C[4][4], C[5][5], 1e-9 * C[1][1]);
}

// Continuous aligned fibres: the longitudinal shear of Mori-Tanaka and of Halpin-Tsai (zeta = 1)
// is Hashin & Rosen's (1964) composite-cylinder value, and E11 is close to the rule of mixtures.
TEST(MeanField, ContinuousFibresMatchCompositeCylinders) {
  const double f = 0.4, gm = kPA6.mu(), gf = kGlass.mu();
  const double g12 = gm * (gf * (1 + f) + gm * (1 - f)) / (gf * (1 - f) + gm * (1 + f));
  const Composite c = composite(f, kInfiniteAspectRatio);
  EXPECT_NEAR(engineering_constants(mori_tanaka(c)).G12, g12, 1e-9 * g12);
  EXPECT_NEAR(engineering_constants(halpin_tsai(c)).G12, g12, 1e-9 * g12);
  const double rom = (1 - f) * kPA6.E + f * kGlass.E;
  const double e11 = engineering_constants(mori_tanaka(c)).E11;
  EXPECT_GE(e11, rom);  // Hill (1964): E11 exceeds the rule of mixtures by a Poisson term
  EXPECT_LT(e11, 1.005 * rom);
}


// Halpin & Kardos (1976) by hand for PA6/GF30 (f 0.157, L/D 18): P/Pm = (1 + zeta eta f)/(1 - eta f),
// eta = (Pf/Pm - 1)/(Pf/Pm + zeta). E11: Ef/Em 35.7143, zeta = 2 L/D = 36, eta 0.484064;
// E22: zeta 2, eta 0.920455; G12: Gf/Gm 38.9344, zeta 1, eta 0.949918; G23: zeta 1/(3 - 4 nu_m),
// eta 0.959645; nu12 = 0.843 x 0.33 + 0.157 x 0.22. Catches a wrong zeta (zeta = L/D gives
// E11 = 6.385 GPa) or a swapped phase in eta.
TEST(MeanField, HalpinTsaiMatchesTheHandComputedModuli) {
  const auto e = engineering_constants(halpin_tsai(composite(0.157, 18.0)));
  EXPECT_NEAR(e.E11, 8.20770e9, 1e-5 * 8.2077e9);
  EXPECT_NEAR(e.E22, 3.05874e9, 1e-5 * 3.0587e9);
  EXPECT_NEAR(e.G12, 1.03069e9, 1e-5 * 1.0307e9);
  EXPECT_NEAR(e.G23, 0.979117e9, 1e-5 * 0.9791e9);
  EXPECT_NEAR(e.nu12, 0.31273, 1e-9);
  EXPECT_NEAR(e.nu23, 3.05874 / (2 * 0.979117) - 1, 1e-5);
}
// Longer fibres stiffen along their axis (monotone in the aspect ratio).
TEST(MeanField, LongitudinalModulusGrowsWithAspectRatio) {
  double previous = 0;
  for (double a : {1.0, 2.0, 5.0, 10.0, 18.0, 50.0, 1000.0}) {
    const double e11 = engineering_constants(mori_tanaka(composite(0.157, a))).E11;
    EXPECT_GT(e11, previous) << a;
    previous = e11;
  }
}

TEST(MeanField, ValidationNamesTheField) {
  auto message = [](Composite c) {
    try {
      validate(c, "in.yaml");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  Composite c = composite(0.157, 18);
  c.matrix.E = -1;
  EXPECT_NE(message(c).find("matrix.E"), std::string::npos);
  c = composite(0.157, 18);
  c.fibre.nu = 0.5;
  EXPECT_NE(message(c).find("fibre.nu"), std::string::npos);
  c = composite(1.5, 18);
  EXPECT_NE(message(c).find("volume_fraction"), std::string::npos);
  c = composite(0.1, 0);
  EXPECT_NE(message(c).find("shape_factor"), std::string::npos);
  EXPECT_THROW(model("mori-tanka"), Error);
}
