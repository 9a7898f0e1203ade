#include <gtest/gtest.h>

#include <cmath>

#include "sfrc/core/error.hpp"
#include "sfrc/meanfield/eshelby.hpp"

using namespace sfrc;
using namespace sfrc::meanfield;

namespace {
double S(const Mat6& s, int i, int j, int k, int l) { return tensor_component(s, i, j, k, l); }
}  // namespace

// Sphere (Eshelby 1957; Mura 1987 eq. 11.21).
TEST(Eshelby, SphereKnownValues) {
  for (double nu : {0.0, 0.22, 0.33, 0.45}) {
    const Mat6 s = eshelby_spheroid(1.0, nu);
    EXPECT_NEAR(S(s, 0, 0, 0, 0), (7 - 5 * nu) / (15 * (1 - nu)), 1e-10) << nu;
    EXPECT_NEAR(S(s, 1, 1, 1, 1), (7 - 5 * nu) / (15 * (1 - nu)), 1e-10) << nu;
    EXPECT_NEAR(S(s, 0, 0, 1, 1), (5 * nu - 1) / (15 * (1 - nu)), 1e-10) << nu;
    EXPECT_NEAR(S(s, 1, 1, 0, 0), (5 * nu - 1) / (15 * (1 - nu)), 1e-10) << nu;
    EXPECT_NEAR(S(s, 0, 1, 0, 1), (4 - 5 * nu) / (15 * (1 - nu)), 1e-10) << nu;
    EXPECT_NEAR(S(s, 1, 2, 1, 2), (4 - 5 * nu) / (15 * (1 - nu)), 1e-10) << nu;
  }
}

// Infinite circular cylinder (Mura 1987 eq. 11.23), and the prolate closed form tends to it.
TEST(Eshelby, InfiniteCylinderLimit) {
  const double nu = 0.33;
  const Mat6 s = eshelby_spheroid(kInfiniteAspectRatio, nu);
  EXPECT_DOUBLE_EQ(S(s, 0, 0, 0, 0), 0.0);
  EXPECT_NEAR(S(s, 1, 1, 1, 1), (5 - 4 * nu) / (8 * (1 - nu)), 1e-14);
  EXPECT_NEAR(S(s, 1, 1, 2, 2), (4 * nu - 1) / (8 * (1 - nu)), 1e-14);
  EXPECT_NEAR(S(s, 1, 1, 0, 0), nu / (2 * (1 - nu)), 1e-14);
  EXPECT_NEAR(S(s, 1, 2, 1, 2), (3 - 4 * nu) / (8 * (1 - nu)), 1e-14);
  EXPECT_NEAR(S(s, 0, 1, 0, 1), 0.25, 1e-14);
  const Mat6 long_fibre = eshelby_spheroid(1e5, nu);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(long_fibre[i][j], s[i][j], 1e-5) << i << j;
}

// The closed form against an independent quadrature of the Green operator.
TEST(Eshelby, ClosedFormMatchesQuadrature) {
  for (double a : {0.05, 0.3, 0.9, 1.5, 5.0, 18.0, 100.0}) {
    for (double nu : {0.22, 0.33}) {
      const Mat6 closed = eshelby_spheroid(a, nu);
      const Mat6 quad = eshelby_by_quadrature(a, nu);
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) EXPECT_NEAR(closed[i][j], quad[i][j], 1e-9) << "a=" << a << " " << i << j;
    }
  }
}

// The closed form is used for |a - 1| >= 0.01 and the quadrature inside: at each switch point the
// two branches, probed 1e-9 either side, differ by no more than S changes over those 2e-9
// (|dS/da| = 0.32 here: 6.5e-10; the branches agree to 5e-12). Catches a jump at the switch
// (a branch of another shape or Poisson ratio, a sign or a factor in either form).
TEST(Eshelby, ContinuousAtBothSwitchPoints) {
  const double nu = 0.3, d = 1e-9;
  for (double a : {0.99, 1.01}) {
    const Mat6 below = eshelby_spheroid(a - d, nu), above = eshelby_spheroid(a + d, nu);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) EXPECT_NEAR(below[i][j], above[i][j], 0.5 * 2 * d) << "a=" << a << " " << i << j;
  }
}

// Identity valid for every ellipsoid in an isotropic medium: S_iikk = (1 + nu) / (1 - nu).
TEST(Eshelby, DilatationIdentity) {
  for (double a : {0.1, 1.0, 2.0, 18.0, kInfiniteAspectRatio}) {
    const double nu = 0.27;
    const Mat6 s = eshelby_spheroid(a, nu);
    double sum = 0;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) sum += S(s, i, i, k, k);
    EXPECT_NEAR(sum, (1 + nu) / (1 - nu), 1e-10) << a;
  }
}

// The Hill tensor P = S : C^-1 has major symmetry although S has not.
TEST(Eshelby, HillTensorIsSymmetric) {
  const Mat6 p = hill_tensor(18.0, {2.03e9, 0.33});
  EXPECT_LT(asymmetry(p), 1e-12);
  EXPECT_GT(min_eigenvalue(mandel_to_voigt(p)), -1e-30);
  const Mat6 s = eshelby_spheroid(18.0, 0.33);
  EXPECT_GT(std::abs(S(s, 0, 0, 1, 1) - S(s, 1, 1, 0, 0)), 1e-3);
}

TEST(Eshelby, RejectsBadInput) {
  EXPECT_THROW(eshelby_spheroid(0.0, 0.3), Error);
  EXPECT_THROW(eshelby_spheroid(-1.0, 0.3), Error);
  EXPECT_THROW(eshelby_spheroid(2.0, 0.5), Error);
}
