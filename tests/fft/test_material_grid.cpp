#include <gtest/gtest.h>

#include <cmath>

#include "fft_test_grids.hpp"
#include "sfrc/fft/material_grid.hpp"

using namespace sfrc;
using namespace sfrc::fft;
using namespace sfrc::fft::testing;

// Rank-1 laminate of isotropic layers with normal e1, against its closed forms:
// C_1111 = <1/(l + 2m)>^-1, C_1212 = <1/m>^-1, and the in-plane C_2222 (e.g. Milton 2002, ch. 9).
TEST(Laminate, ClosedForms) {
  const double phi = 0.3;
  const Isotropic a = kMatrix, b = kFibre;
  const Mat6 C = mandel_to_voigt(laminate_stiffness(a, b, phi, {1, 0, 0}));
  auto avg = [&](double xa, double xb) { return (1 - phi) * xa + phi * xb; };
  const double Ma = a.lambda() + 2 * a.mu(), Mb = b.lambda() + 2 * b.mu();
  EXPECT_NEAR(C[0][0], 1 / avg(1 / Ma, 1 / Mb), 1e-6 * C[0][0]);
  EXPECT_NEAR(C[5][5], 1 / avg(1 / a.mu(), 1 / b.mu()), 1e-6 * C[5][5]);
  EXPECT_NEAR(C[4][4], C[5][5], 1e-6 * C[5][5]);
  const double in_plane = avg(Ma - a.lambda() * a.lambda() / Ma, Mb - b.lambda() * b.lambda() / Mb) +
                          std::pow(avg(a.lambda() / Ma, b.lambda() / Mb), 2) / avg(1 / Ma, 1 / Mb);
  EXPECT_NEAR(C[1][1], in_plane, 1e-6 * C[1][1]);
  EXPECT_NEAR(C[3][3], avg(a.mu(), b.mu()), 1e-6 * C[3][3]);  // shear within the layers: Voigt
  // Limits and symmetry.
  const Mat6 pure = mandel_to_voigt(laminate_stiffness(a, b, 0.0, {0.6, 0.8, 0}));
  EXPECT_NEAR(pure[0][0], isotropic_stiffness(a)[0][0], 1e-3);
  EXPECT_LT(asymmetry(laminate_stiffness(a, b, 0.4, {0.48, 0.6, 0.64})), 1e-12);
}

TEST(PointwiseMap, AppliesIsotropicScalars) {
  MaterialGrid g = uniform_grid(4, 1);
  const PointwiseMap identity(g, [](double c) { return c; });
  TensorField in(g.shape), out(g.shape);
  const std::array<double, 6> e{1e-3, 0, 0, 0, 0, 2e-3};
  in.fill(e);
  std::array<double, 6> mean_in{}, mean_out{};
  identity.apply(in, out, &mean_in, &mean_out);
  const Mat6 C = voigt_to_mandel(isotropic_stiffness(kFibre));
  for (int i = 0; i < 6; ++i) {
    double expect = 0;
    for (int j = 0; j < 6; ++j) expect += C[i][j] * e[j];
    EXPECT_NEAR(mean_out[i], expect, 1e-6 * std::abs(C[0][0]) * 1e-3);
    EXPECT_NEAR(mean_in[i], e[i], 1e-18);
  }
}
