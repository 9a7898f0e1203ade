// A small DCB run end to end (interface links, explicit solver, delamination scene): the onset
// force against beam theory with the DEM's own elastic compliance, the energy spent per unit of
// crack area against G_Ic, the energy balance with dissipation, the crack growing from a0, and
// the run file's delamination record. The pipelines (pipelines/dcb.yaml ...) run the paper's
// specimens; this one is small enough for the test suite.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dem_run_util.hpp"
#include "sfrc/io/h5.hpp"

using namespace sfrc;
using namespace sfrc::dem;
using namespace sfrc::dem::test;

namespace {

constexpr double kLength = 16e-3, kWidth = 3e-3, kThickness = 2e-3, kCrack = 5e-3, kGIc = 300;

std::string dcb_specimen() {
  const std::string path = temp_path("dcb_specimen.h5");
  if (std::filesystem::exists(path)) return path;
  pack::PackSettings s;
  s.box.size = {kLength, kWidth, kThickness};
  s.particles = 1500;
  s.compacity = 0.57;
  s.seed = 3;
  pack::write_packing(path, pack::pack(s), {"test", "", ""});
  return path;
}

const char* kDcb = R"(
scene: delamination
solver: explicit
physics: [beams, interface_links]
material: {E_mu: 50 GPa, r_mu: 0.5, density: 1500 kg/m^3}
interface_links:
  normal_strength: 60 MPa
  shear_strength: 60 MPa
  G_Ic: 300 J/m^2
  G_IIc: 300 J/m^2
  precrack: {length: 5 mm}
  contact: false
delamination: {test: DCB, displacement: 1.0 mm, E: 20 GPa}
explicit: {Ct: 0.9}
loading: {periods: 2.5, damping_ratio: 1, profile: linear}
output: {frames: 0, series: 200}
)";

}  // namespace

TEST(Delamination, SmallDcbFollowsBeamTheoryAndSpendsGIcPerCrackArea) {
  const std::string out = temp_path("dcb_run.h5");
  const Json j = run(kDcb, {dcb_specimen()}, out);
  const io::File f = io::File::open_read(out);
  const auto d = f.group("series").read<double>("displacement");
  const auto F = f.group("series").read<double>("force");
  const auto a = f.group("series").read<double>("crack_length");
  const auto diss = f.group("series").read<double>("dissipated");
  const auto work = f.group("series").read<double>("external_work");
  const auto balance = f.group("series").read<double>("energy_balance_error");
  ASSERT_GT(d.size(), 50u);
  const io::Group g = f.group("delamination");
  EXPECT_EQ(g.attribute_string("test"), "DCB");
  const double w = g.attribute_number("width"), h = 0.5 * g.attribute_number("thickness");
  const double a0 = g.attribute_number("crack_length");
  EXPECT_NEAR(a0, kCrack, 1e-12);

  // Elastic compliance of one arm from the first points (beam theory: Delta = 4 P a^3 / (E w h^3)),
  // then the onset force of beam theory with that modulus: P_c = (w / a0) sqrt(G_Ic E h^3 / 12).
  std::size_t k = 1;
  while (k + 1 < d.size() && d[k] < 0.05 * d.back()) ++k;
  const double E_eff = 4 * a0 * a0 * a0 * F[k] / (d[k] * w * h * h * h);
  const double P_c = (w / a0) * std::sqrt(kGIc * E_eff * h * h * h / 12);
  const double peak = *std::max_element(F.begin(), F.end());
  EXPECT_NEAR(peak, P_c, 0.3 * P_c) << "E_eff " << E_eff;

  // The crack grows from a0; the energy spent per unit crack area is G_Ic.
  ASSERT_GT(a.back(), a0 + 3e-3);
  const double spent = diss.back() / (w * (a.back() - a[0]));
  EXPECT_NEAR(spent, kGIc, 0.25 * kGIc);
  // The energy balance (work = elastic + kinetic + damped + dissipated) closes.
  EXPECT_LT(std::fabs(balance.back()), 0.02 * work.back());
  EXPECT_GT(diss.back(), 0.0);
  const Json* links = j.find("interface_links");
  ASSERT_TRUE(links && links->find("brittle_mode_I"));
  EXPECT_EQ(links->find("brittle_mode_I")->number(), 0.0);
}
