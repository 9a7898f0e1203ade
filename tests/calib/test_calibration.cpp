// Calibration (paper sec. 3.3, eqs. 5-6): the laws it rests on (E_M linear in E_mu, nu_M
// independent of E_mu, nu_M falling and E_M / E_mu rising with r_mu), the fits, the inversion
// (a grid point is recovered; a target outside the reachable range gets the nearest value and
// a note), and the calibration file read back by sfrc-dem's material mapping.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "sfrc/calib/calibration.hpp"
#include "sfrc/dem/model/build.hpp"
#include "sfrc/pack/packing.hpp"

using namespace sfrc;
using namespace sfrc::calib;

namespace {

const dem::Specimen& small_specimen() {
  static const dem::Specimen sp = [] {
    pack::PackSettings s;
    s.particles = 800;
    s.compacity = 0.56;
    s.seed = 4;
    const pack::Packing p = pack::pack(s);
    dem::Specimen out;
    out.box.size = p.box.size;
    out.box.compacity = p.compacity();
    out.position = p.position;
    out.radius = p.radius;
    out.phase.assign(p.size(), 0);
    out.pairs = p.pairs;
    out.kind.assign(p.bonds(), 0);
    out.source = "test packing";
    return out;
  }();
  return sp;
}

CalibrationSettings few_points() {
  CalibrationSettings s;
  s.r_mu = {0.1, 0.2, 0.35, 0.5, 0.7, 0.9};
  s.axes = {0, 1};
  s.degree_P = 3;
  s.degree_S = 2;
  return s;
}

}  // namespace

TEST(Calibration, PolynomialFitIsExactOnAPolynomial) {
  std::vector<double> x, y;
  for (int k = 0; k < 7; ++k) {
    x.push_back(0.1 * k);
    y.push_back(1 - 2 * x.back() + 0.5 * std::pow(x.back(), 3));
  }
  const auto c = fit_polynomial(x, y, 3);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_NEAR(c[0], 1, 1e-10);
  EXPECT_NEAR(c[1], -2, 1e-10);
  EXPECT_NEAR(c[2], 0, 1e-9);
  EXPECT_NEAR(c[3], 0.5, 1e-9);
}

TEST(Calibration, MacroscopicModulusIsLinearInTheBeamModulus) {
  const CalibrationSettings s = few_points();
  const TensileValues a = tensile_values(small_specimen(), {1e9, 0.4, 0.3}, 0, s);
  const TensileValues b = tensile_values(small_specimen(), {7e11, 0.4, 0.3}, 0, s);
  EXPECT_NEAR(a.E_over_E_mu, b.E_over_E_mu, 1e-7 * a.E_over_E_mu);
  EXPECT_NEAR(a.nu, b.nu, 1e-7);
}

TEST(Calibration, FitsInversionAndReachableRange) {
  const CalibrationSettings base = few_points();
  CalibrationSettings s = base;
  s.check = true;
  // A target exactly at a grid point, and PA6's Poisson ratio (out of reach with plain beams).
  const CalibrationResult probe = calibrate(small_specimen(), [&] {
    CalibrationSettings p = base;
    p.check = false;
    return p;
  }());
  const auto& g = probe.points[2];  // r = 0.35
  s.targets = {{"grid", 3e9 * g.E_mean, g.nu_mean}, {"pa6", 2.03e9, 0.33}};
  const CalibrationResult r = calibrate(small_specimen(), s);
  const dem::CalibrationTable& t = r.table;
  // nu falls and E_M / E_mu rises with r_mu (../shared/notes/dem.md).
  for (std::size_t k = 1; k < t.r_mu.size(); ++k) {
    EXPECT_LT(t.nu_M[k], t.nu_M[k - 1]) << k;
    EXPECT_GT(t.E_M_over_E_mu[k], t.E_M_over_E_mu[k - 1]) << k;
  }
  EXPECT_GT(t.nu_max, 0.2);
  EXPECT_LT(t.nu_max, 0.3);  // the paper: about 0.28 at coordination 8.2
  EXPECT_LT(t.fit_error_r, 0.05);
  EXPECT_LT(t.fit_error_E, 0.02);
  // The grid target comes back to its r_mu and its E_mu = 3 GPa (within the fit errors), and the
  // tensile test at those parameters reproduces the target.
  const TargetResult& grid = r.targets[0];
  EXPECT_TRUE(grid.note.empty());
  EXPECT_NEAR(grid.r_mu, 0.35, t.fit_error_r + 1e-3);
  EXPECT_NEAR(grid.E_mu, 3e9, 0.05 * 3e9);
  EXPECT_NEAR(grid.E_check, grid.target.E, 0.03 * grid.target.E);
  EXPECT_NEAR(grid.nu_check, grid.target.nu, 0.01);
  // PA6: nu 0.33 is out of reach; the nearest reachable value is used and said.
  const TargetResult& pa6 = r.targets[1];
  EXPECT_DOUBLE_EQ(pa6.nu_used, t.nu_max);
  EXPECT_NE(pa6.note.find("out of the reachable range"), std::string::npos) << pa6.note;
  EXPECT_NEAR(pa6.E_check, 2.03e9, 0.05 * 2.03e9);
  EXPECT_LT(pa6.nu_check, 0.3);

  // The file round trip and sfrc-dem's mapping of (E, nu) through it.
  const std::string path = (std::filesystem::path(testing::TempDir()) / "sfrc_calibration_test.h5").string();
  write_calibration(path, r, "test", "", "", "test packing");
  const dem::CalibrationTable back = dem::read_calibration(path);
  EXPECT_EQ(back.r_mu, t.r_mu);
  EXPECT_EQ(back.P, t.P);
  EXPECT_EQ(back.S, t.S);
  EXPECT_EQ(back.nu_max, t.nu_max);
  dem::PhaseSpec spec;
  spec.E = grid.target.E;
  spec.nu = grid.target.nu;
  const dem::ResolvedPhase phase = dem::resolve_phase(spec, &back, "");
  EXPECT_DOUBLE_EQ(phase.law.r, grid.r_mu);
  EXPECT_DOUBLE_EQ(phase.law.E, grid.E_mu);
}
