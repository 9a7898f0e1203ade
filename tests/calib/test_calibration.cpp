// Calibration (paper sec. 3.3, eqs. 5-6): the laws it rests on (E_M linear in E_mu, nu_M
// independent of E_mu, nu_M falling and E_M / E_mu rising with r_mu), the fits, the inversion
// (a grid point is recovered; a target outside the reachable range gets the nearest value and
// a note), and the calibration file read back by sfrc-dem's material mapping.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "sfrc/calib/calibration.hpp"
#include "sfrc/core/error.hpp"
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

// The calibration over (r_mu, b) with the volumetric beam term: targets from nu 0.20 (the
// beams alone) to 0.40 (past the bonded-sphere limit of ~0.26 on this packing) are reached
// within 0.01 and E within 2 % (mean over the axes); the grid and its fits survive the file.
TEST(Calibration, VolumetricTermReachesPoissonRatiosPastTheBeamsLimit) {
  CalibrationSettings s;
  s.r_mu = {0.05, 0.1, 0.2, 0.35, 0.5, 0.7, 0.9};
  s.volumetric = {-0.8, -0.6, -0.4, -0.2, 0.0};
  s.degree_S = 2;
  s.check = true;
  const double E = 3e9;
  for (double nu : {0.20, 0.25, 0.30, 0.33, 0.358, 0.40}) s.targets.push_back({fmt::format("nu{}", nu), E, nu});
  const CalibrationResult r = calibrate(small_specimen(), s);
  const dem::CalibrationTable& t = r.table;
  ASSERT_TRUE(t.volumetric.has_value());
  EXPECT_LT(t.nu_max, 0.3);                    // the beams alone stop short of PA6
  EXPECT_EQ(t.r_mu.size(), s.r_mu.size());     // the b = 0 column is the paper's table
  EXPECT_LT(t.volumetric->fit_error_nu, 2e-3);
  EXPECT_LT(t.volumetric->fit_error_E, 0.01);
  // nu rises as b falls at every r_mu (the term softens the deviatoric response most).
  const std::size_t nb = s.volumetric.size();
  for (std::size_t i = 0; i < s.r_mu.size(); ++i)
    for (std::size_t q = 1; q < nb; ++q)
      EXPECT_LT(t.volumetric->nu_M[i * nb + q], t.volumetric->nu_M[i * nb + q - 1]) << "r " << s.r_mu[i] << " b " << s.volumetric[q];
  for (const TargetResult& target : r.targets) {
    SCOPED_TRACE(target.target.name);
    EXPECT_TRUE(target.note.empty()) << target.note;
    EXPECT_NEAR(target.nu_check, target.target.nu, 0.01);
    EXPECT_NEAR(target.E_check, E, 0.02 * E);
    // The spread over x, y, z is the packing's: 0.018 at b = 0 (nu 0.20) on these 800 particles
    // in a walled box, growing to 0.048 at nu 0.40 (docs/validation.md gives it on 20,000).
    const auto [lo, hi] = std::minmax_element(target.nu_check_axes.begin(), target.nu_check_axes.end());
    EXPECT_LE(*hi - *lo, 0.06);
    // The beams alone where they reach the target, the term only past them.
    if (target.target.nu <= t.nu_max) EXPECT_EQ(target.volumetric, 0.0);
    else EXPECT_LT(target.volumetric, 0.0);
  }

  // The file round trip and sfrc-dem's mapping of (E, nu) and of (E, nu, r_mu) through it.
  const std::string path = (std::filesystem::path(testing::TempDir()) / "sfrc_calibration_volumetric.h5").string();
  write_calibration(path, r, "test", "", "", "test packing");
  const dem::CalibrationTable back = dem::read_calibration(path);
  ASSERT_TRUE(back.volumetric.has_value());
  EXPECT_EQ(back.volumetric->b, t.volumetric->b);
  EXPECT_EQ(back.volumetric->N, t.volumetric->N);
  EXPECT_EQ(back.volumetric->T, t.volumetric->T);
  EXPECT_EQ(back.volumetric->nu_max, t.volumetric->nu_max);
  EXPECT_GT(t.volumetric->nu_max, 0.4);  // the region reaches past the targets
  EXPECT_LT(t.volumetric->nu_min, 0.2);
  dem::PhaseSpec spec;
  spec.E = E;
  spec.nu = 0.33;
  spec.field = "matrix";
  const dem::ResolvedPhase pa6 = dem::resolve_phase(spec, &back, "scene.yaml");
  EXPECT_DOUBLE_EQ(pa6.law.volumetric, r.targets[3].volumetric);
  EXPECT_DOUBLE_EQ(pa6.law.r, r.targets[3].r_mu);
  spec.r_mu = 0.35;  // b chosen at the phase's own r_mu: a stronger term at a thicker beam
  const dem::ResolvedPhase thick = dem::resolve_phase(spec, &back, "scene.yaml");
  EXPECT_DOUBLE_EQ(thick.law.r, 0.35);
  EXPECT_LT(thick.law.volumetric, pa6.law.volumetric);
  EXPECT_NEAR(back.volumetric->nu_at(0.35, thick.law.volumetric), 0.33, 1e-9);
  // Outside the calibrated region: an error naming the key, the value and the range.
  spec.r_mu.reset();
  spec.nu = 0.47;
  try {
    dem::resolve_phase(spec, &back, "scene.yaml");
    ADD_FAILURE() << "nu 0.47 accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.context().field, "matrix.nu");
    EXPECT_EQ(e.context().value, "0.47");
    EXPECT_NE(e.context().allowed.find("at r_mu = 0.05"), std::string::npos) << e.context().allowed;
  }
}
