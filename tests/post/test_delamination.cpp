// Beam-theory (LEFM) references of the DCB, ELS and MMB tests (libs/post/delamination): textbook
// formulas, compliance and energy release rate against an independent quadrature of the beams'
// energy, the energy balance along every curve, limits of the MMB, snap-back under displacement
// control, dimensional scaling, and the values the paper states (data/reference/paper-delamination.yaml).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "sfrc/core/error.hpp"
#include "paper_delamination.hpp"
#include "sfrc/post/delamination.hpp"
#include "sfrc/post/reference.hpp"

using namespace sfrc;
using namespace sfrc::post;
using namespace sfrc::post::paper;

namespace {

// Simpson's rule (exact for the quadratic bending-moment squares integrated here).
double simpson(const std::function<double(double)>& f, double a, double b, int n = 200) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4 : 2) * f(a + i * h);
  return s * h / 3;
}

// Independent beam energies (Euler-Bernoulli, integral of M^2 / (2 E I) [+ V^2 / (2 k G A)]).
double dcb_energy(const DcbSpec& s, double a, double P) {
  const double h = s.thickness / 2, I = s.width * h * h * h / 12;
  return 2 * simpson([&](double x) { return P * x * P * x / (2 * s.E * I); }, 0, a);  // two arms, M = P x
}
double els_energy(const ElsSpec& s, double a, double P) {
  const double h = s.thickness / 2, I = s.width * h * h * h / 12;
  double U = simpson([&](double x) { return P * x * P * x / (2 * s.E * 2 * I); }, 0, a)  // two arms
             + simpson([&](double x) { return P * x * P * x / (2 * s.E * 8 * I); }, a, s.free_length);
  if (s.shear_modulus > 0)
    U += P * P * s.free_length / (2 * s.shear_coefficient * s.shear_modulus * s.width * s.thickness);
  return U;
}
// MMB loaded by F1 (pulling the upper arm up at the hinge) and F2 (mid-span, down); the lower arm's
// hinge reaction and the far support follow from statics. No superposition is used here.
double mmb_energy(const MmbSpec& s, double a, double F1, double F2) {
  const double h = s.thickness / 2, I = s.width * h * h * h / 12, L = s.half_span;
  const double R2 = F2 / 2, R0 = F2 - F1 - R2;  // vertical balance and moments about the hinge
  auto beam = [&](double M, double EI) { return M * M / (2 * EI); };
  return simpson([&](double x) { return beam(F1 * x, s.E * I) + beam(R0 * x, s.E * I); }, 0, a)  // free arms
         + simpson([&](double x) { return beam((F1 + R0) * x, s.E * 8 * I); }, a, L)
         + simpson([&](double x) { return beam(R2 * (2 * L - x), s.E * 8 * I); }, L, 2 * L);
}

// External work up to each point: work_factor * trapezoidal area under force(displacement).
std::vector<double> work_along(const DelaminationCurve& c) {
  std::vector<double> W(c.points.size(), 0.0);
  for (std::size_t i = 1; i < c.points.size(); ++i) {
    const auto &p = c.points[i - 1], &q = c.points[i];
    W[i] = W[i - 1] + c.work_factor * 0.5 * (p.force + q.force) * (q.displacement - p.displacement);
  }
  return W;
}

// Asserts W = U + Gc_eff w (a - a0) + excess at every point, with Gc_eff given (not taken from the
// curve's dissipated energy), relative to the largest work along the curve.
void expect_energy_balance(const DelaminationCurve& c, double Gc_eff, double width, double a0, double rel,
                           const std::string& what) {
  const auto W = work_along(c);
  double scale = 0;
  for (double w : W) scale = std::max(scale, w);
  ASSERT_GT(scale, 0) << what;
  for (std::size_t i = 0; i < W.size(); ++i) {
    const auto& p = c.points[i];
    const double fracture = Gc_eff * width * (p.crack_length - a0);
    EXPECT_NEAR(W[i], p.stored_energy + fracture + p.excess_energy, rel * scale)
        << what << " point " << i << " (" << branch_name(p.branch) << ", a = " << p.crack_length << ")";
    EXPECT_NEAR(p.dissipated_energy, fracture, 1e-9 * scale) << what << " point " << i;
  }
}

CurveOptions fine() {
  CurveOptions o;
  o.propagation_points = 2000;
  o.jump_points = 200;
  return o;
}

// A generic test specimen (not the paper's), mm-scale, in SI.
DcbSpec some_dcb() {
  DcbSpec s;
  s.length = 0.1;
  s.width = 0.02;
  s.thickness = 0.004;
  s.crack_length = 0.03;
  s.E = 120e9;
  s.G_Ic = 300;
  return s;
}
ElsSpec some_els() {
  ElsSpec s;
  s.free_length = 0.1;
  s.width = 0.02;
  s.thickness = 0.004;
  s.crack_length = 0.06;
  s.E = 120e9;
  s.G_IIc = 1000;
  return s;
}
MmbSpec some_mmb() {
  MmbSpec s;
  s.half_span = 0.05;
  s.lever_arm = 0.07;
  s.width = 0.02;
  s.thickness = 0.004;
  s.crack_length = 0.03;
  s.E = 120e9;
  s.G_Ic = 300;
  s.G_IIc = 900;
  return s;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Formulas.

TEST(Delamination, DcbIsTwoCantilevers) {
  const DcbSpec s = some_dcb();
  const auto m = dcb_model(s);
  const double h = s.thickness / 2, w = s.width, E = s.E;
  for (double a : {0.01, 0.03, 0.07}) {
    const double P = 100;
    EXPECT_NEAR(m.compliance(a), 8 * a * a * a / (E * w * h * h * h), 1e-12 * m.compliance(a));  // opening / P
    EXPECT_NEAR(m.energy_release(a, P).G_I, 12 * P * P * a * a / (E * w * w * h * h * h), 1e-9);
    EXPECT_EQ(m.energy_release(a, P).G_II, 0);
    // Onset load: G = G_Ic gives P = (w/a) sqrt(G_Ic E h^3 / 12).
    EXPECT_NEAR(m.critical_force(a), w / a * std::sqrt(s.G_Ic * E * h * h * h / 12), 1e-9);
  }
  // The corrected beam theory is the simple one at a + chi h.
  DcbSpec corrected = s;
  corrected.crack_length_correction = 0.7;
  const auto mc = dcb_model(corrected);
  EXPECT_NEAR(mc.compliance(0.03), m.compliance(0.03 + 0.7 * h), 1e-12 * m.compliance(0.03));
  EXPECT_NEAR(mc.energy_release(0.03, 50).G_I, m.energy_release(0.03 + 0.7 * h, 50).G_I, 1e-9);
}

TEST(Delamination, ElsIsACantileverWithTwoStiffnesses) {
  const ElsSpec s = some_els();
  const auto m = els_model(s);
  const double h = s.thickness / 2, w = s.width, E = s.E, L = s.free_length;
  for (double a : {0.02, 0.06, 0.09}) {
    const double P = 300;
    EXPECT_NEAR(m.compliance(a), (3 * a * a * a + L * L * L) / (2 * E * w * h * h * h), 1e-12 * m.compliance(a));
    EXPECT_NEAR(m.energy_release(a, P).G_II, 9 * P * P * a * a / (4 * E * w * w * h * h * h), 1e-9);
    EXPECT_EQ(m.energy_release(a, P).G_I, 0);
  }
}

TEST(Delamination, ComplianceAndEnergyReleaseMatchBeamEnergyQuadrature) {
  // C = 2 U / P^2 and G = (1/w) dU/da at constant load, with U integrated over the beams.
  const double da = 1e-6;
  {
    const DcbSpec s = some_dcb();
    const auto m = dcb_model(s);
    for (double a : {0.015, 0.04}) {
      const double P = 80;
      EXPECT_NEAR(m.compliance(a), 2 * dcb_energy(s, a, P) / (P * P), 1e-10 * m.compliance(a)) << "DCB a=" << a;
      const double G = (dcb_energy(s, a + da, P) - dcb_energy(s, a - da, P)) / (2 * da) / s.width;
      EXPECT_NEAR(m.energy_release(a, P).total(), G, 1e-6 * G) << "DCB a=" << a;
    }
  }
  for (double shear : {0.0, 6e9}) {
    ElsSpec s = some_els();
    s.shear_modulus = shear;
    const auto m = els_model(s);
    for (double a : {0.03, 0.08}) {
      const double P = 200;
      EXPECT_NEAR(m.compliance(a), 2 * els_energy(s, a, P) / (P * P), 1e-10 * m.compliance(a)) << "ELS a=" << a;
      const double G = (els_energy(s, a + da, P) - els_energy(s, a - da, P)) / (2 * da) / s.width;
      EXPECT_NEAR(m.energy_release(a, P).total(), G, 1e-6 * G) << "ELS a=" << a;
    }
  }
  for (double c : {0.05 / 3, 0.04, 0.05, 0.2}) {
    MmbSpec s = some_mmb();
    s.lever_arm = c;
    const auto m = mmb_model(s);
    const double L = s.half_span;
    for (double a : {0.02, 0.045}) {
      const double F = 150, F1 = F * c / L, F2 = F * (c + L) / L;  // eqs. 19-20
      const double U = mmb_energy(s, a, F1, F2);
      EXPECT_NEAR(m.compliance(a), 2 * U / (F * F), 1e-10 * m.compliance(a)) << "MMB c=" << c << " a=" << a;
      const double G = (mmb_energy(s, a + da, F1, F2) - mmb_energy(s, a - da, F1, F2)) / (2 * da) / s.width;
      EXPECT_NEAR(m.energy_release(a, F).total(), G, 1e-6 * G) << "MMB c=" << c << " a=" << a;
      // Castigliano on the quadrature energy gives the displacements under F1 and F2.
      const double dF = 1e-3;
      const MmbLeverState st = mmb_lever_state(s, a, F);
      const double d1 = (mmb_energy(s, a, F1 + dF, F2) - mmb_energy(s, a, F1 - dF, F2)) / (2 * dF);
      const double d2 = (mmb_energy(s, a, F1, F2 + dF) - mmb_energy(s, a, F1, F2 - dF)) / (2 * dF);
      EXPECT_NEAR(st.opening, d1, 1e-6 * std::abs(d2) + 1e-12) << "MMB c=" << c;
      EXPECT_NEAR(st.midspan_deflection, d2, 1e-6 * std::abs(d2)) << "MMB c=" << c;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Energy balance: W = U + Gc w (a - a0) at every point of every curve.

TEST(Delamination, EnergyBalanceAlongTheDcbCurve) {
  for (auto disp : {DcbDisplacement::arm, DcbDisplacement::opening}) {
    for (double chi : {0.0, 0.65}) {
      DcbSpec s = paper_dcb();
      s.displacement = disp;
      s.crack_length_correction = chi;
      const auto c = dcb_curve(s, fine());
      EXPECT_EQ(c.work_factor, disp == DcbDisplacement::arm ? 2.0 : 1.0);
      expect_energy_balance(c, s.G_Ic, s.width, s.crack_length, 1e-6, "DCB chi=" + std::to_string(chi));
      EXPECT_NEAR(c.points.back().crack_length, s.length, 1e-15);
    }
  }
}

TEST(Delamination, EnergyBalanceAlongTheElsCurve) {
  for (double shear : {0.0, 6e9}) {
    ElsSpec s = paper_els();
    s.shear_modulus = shear;
    const auto c = els_curve(s, fine());
    EXPECT_FALSE(c.snap_back);
    expect_energy_balance(c, s.G_IIc, s.width, s.crack_length, 1e-6, "ELS shear=" + std::to_string(shear));
  }
}

TEST(Delamination, EnergyBalanceAlongTheMmbCurve) {
  const MmbSpec s0 = paper_mmb();
  // Mixity of the paper's lever (c = L): G_II/G = 3 (c+L)^2 / (4 (3c-L)^2 + 3 (c+L)^2) = 3/7.
  const double psi = 3.0 / 7.0;
  for (double alpha : {1.0, 2.0}) {
    MmbSpec s = s0;
    s.power = alpha;
    const auto c = mmb_curve(s, fine());
    // Toughness at this mixity: ((1-psi) G / G_Ic)^alpha + (psi G / G_IIc)^alpha = 1.
    const double Gc =
        std::pow(std::pow((1 - psi) / s.G_Ic, alpha) + std::pow(psi / s.G_IIc, alpha), -1 / alpha);
    expect_energy_balance(c, Gc, s.width, s.crack_length, 1e-6, "MMB alpha=" + std::to_string(alpha));
    EXPECT_NEAR(c.onset.G_II / (c.onset.G_I + c.onset.G_II), psi, 1e-12);
  }
  // With the ASTM D6671 correction the mixity drifts with a; the balance must still hold with the
  // dissipated energy integrated along the path.
  MmbSpec s = some_mmb();
  s.crack_length_correction = 1.5;
  s.power = 2;
  const auto c = mmb_curve(s, fine());
  const auto W = work_along(c);
  EXPECT_GT(std::abs(c.points.back().G_II / (c.points.back().G_I + c.points.back().G_II) -
                     c.onset.G_II / (c.onset.G_I + c.onset.G_II)),
            1e-3);
  for (std::size_t i = 0; i < W.size(); ++i)
    EXPECT_NEAR(W[i], c.points[i].stored_energy + c.points[i].dissipated_energy, 1e-6 * W.back()) << i;
}

TEST(Delamination, PropagationPointsSitOnTheCriterion) {
  const auto check = [](const DelaminationModel& m, const std::string& what) {
    const auto c = equilibrium_curve(m);
    for (const auto& p : c.points) {
      const double index = m.failure_index(p.crack_length, p.force);
      if (p.branch == Branch::elastic)
        EXPECT_LE(index, 1 + 1e-12) << what;
      else
        EXPECT_NEAR(index, 1, 1e-12) << what << " a = " << p.crack_length;
    }
    EXPECT_NEAR(m.failure_index(c.onset.crack_length, c.onset.force), 1, 1e-12) << what;
    // Force drops as the crack grows: the onset is the peak.
    EXPECT_EQ(c.peak.force, c.onset.force) << what;
  };
  check(dcb_model(some_dcb()), "DCB");
  check(els_model(some_els()), "ELS");
  MmbSpec s = some_mmb();
  check(mmb_model(s), "MMB alpha=1");
  s.power = 2;
  check(mmb_model(s), "MMB alpha=2");
}

// The Benzeggagh-Kenane criterion G = G_Ic + (G_IIc - G_Ic) psi^eta: with equal toughnesses it
// is the power law with alpha = 1 (both read G = G_c, whatever eta); with G_IIc = 3 G_Ic the
// propagation path sits on it and the energy balance holds with G_c(psi) at the lever's mixity.
TEST(Delamination, BenzeggaghKenaneMmb) {
  MmbSpec power = paper_mmb();
  power.power = 1;
  MmbSpec bk = power;
  bk.benzeggagh_kenane = true;
  bk.eta = 2.3;
  const auto cp = mmb_curve(power, fine()), cb = mmb_curve(bk, fine());
  ASSERT_EQ(cp.points.size(), cb.points.size());
  for (std::size_t i = 0; i < cp.points.size(); ++i) {
    EXPECT_NEAR(cb.points[i].force, cp.points[i].force, 1e-9 * cp.peak.force) << i;
    EXPECT_NEAR(cb.points[i].displacement, cp.points[i].displacement, 1e-9 * cp.points.back().displacement) << i;
  }
  bk.G_IIc = 3 * bk.G_Ic;
  const double psi = 3.0 / 7.0;  // the paper's lever, c = L (EnergyBalanceAlongTheMmbCurve)
  const double Gc = bk.G_Ic + (bk.G_IIc - bk.G_Ic) * std::pow(psi, bk.eta);
  const auto c = mmb_curve(bk, fine());
  expect_energy_balance(c, Gc, bk.width, bk.crack_length, 1e-6, "MMB B-K");
  const DelaminationModel m = mmb_model(bk);
  for (const auto& p : c.points) {
    if (p.branch == Branch::elastic) continue;
    EXPECT_NEAR(p.G_I + p.G_II, Gc, 1e-9 * Gc) << p.crack_length;
  }
  // Tougher in mode II: the onset force lies above the pure mode I toughness's.
  MmbSpec mode_I = bk;
  mode_I.G_IIc = mode_I.G_Ic;
  EXPECT_GT(m.critical_force(bk.crack_length), mmb_model(mode_I).critical_force(bk.crack_length));
}

// ---------------------------------------------------------------------------------------------
// MMB limits and lever.

TEST(Delamination, MmbReducesToEnfAndDcb) {
  MmbSpec s = some_mmb();
  const double L = s.half_span, h = s.thickness / 2, w = s.width, E = s.E;
  // c = L/3: the lever gives no mode I load; G_II is the ENF formula 9 P^2 a^2 / (16 E w^2 h^3)
  // with P = F2 the mid-span load, and the mid-span compliance (3 a^3 + 2 L^3) / (8 E w h^3).
  s.lever_arm = L / 3;
  const auto enf = mmb_model(s);
  const double a = 0.03, F = 120, P = F * (s.lever_arm + L) / L;
  EXPECT_NEAR(enf.energy_release(a, F).G_I, 0, 1e-12);
  EXPECT_NEAR(enf.energy_release(a, F).G_II, 9 * P * P * a * a / (16 * E * w * w * h * h * h), 1e-9);
  EXPECT_NEAR(mmb_lever_state(s, a, F).midspan_deflection,
              P * (3 * a * a * a + 2 * L * L * L) / (8 * E * w * h * h * h), 1e-12);
  // The mode II half of the MMB is an ELS of free length L loaded by P_II / 2 at each end.
  ElsSpec els = some_els();
  els.free_length = L;
  els.crack_length = 0.5 * L;  // (the model's a0; G is evaluated at a)
  els.width = w;
  els.thickness = s.thickness;
  els.E = E;
  EXPECT_NEAR(enf.energy_release(a, F).G_II, els_model(els).energy_release(a, P / 2).G_II, 1e-9);
  // The mode I half is a DCB loaded by P_I on each arm.
  s.lever_arm = 0.08;
  const auto mmb = mmb_model(s);
  const double PI = F * (3 * s.lever_arm - L) / (4 * L);
  DcbSpec dcb = some_dcb();
  dcb.width = w;
  dcb.thickness = s.thickness;
  dcb.E = E;
  EXPECT_NEAR(mmb.energy_release(a, F).G_I, dcb_model(dcb).energy_release(a, PI).G_I, 1e-9);
  EXPECT_NEAR(mmb_lever_state(s, a, F).opening, dcb_model(dcb).compliance(a) * PI, 1e-15);
  // c -> infinity: G_I / G_II -> (4/3) 3^2 = 12, mixity 1/13 (not pure mode I).
  s.lever_arm = 1e6 * L;
  EXPECT_NEAR(mmb_model(s).energy_release(a, 1.0).mixity(), 1.0 / 13.0, 1e-6);
  // Reeder & Crews: G_I / G_II = (4/3) ((3c - L) / (c + L))^2 for every c.
  for (double c : {L / 3, 0.6 * L, L, 3 * L}) {
    s.lever_arm = c;
    const EnergyRelease g = mmb_model(s).energy_release(a, 1.0);
    EXPECT_NEAR(g.G_I / g.G_II, 4.0 / 3.0 * std::pow((3 * c - L) / (c + L), 2), 1e-12) << c;
  }
}

TEST(Delamination, CorrectedMmbIsAstmD6671) {
  // G_I = 12 P_I^2 (a + chi h)^2 / (E w^2 h^3), G_II = 9 P_II^2 (a + 0.42 chi h)^2 / (16 E w^2 h^3).
  MmbSpec s = some_mmb();
  s.crack_length_correction = 1.2;
  const double L = s.half_span, c = s.lever_arm, h = s.thickness / 2, chi = 1.2;
  const double Ew2h3 = s.E * s.width * s.width * h * h * h;
  const double a = 0.035, F = 90, PI = F * (3 * c - L) / (4 * L), PII = F * (c + L) / L;
  const EnergyRelease g = mmb_model(s).energy_release(a, F);
  EXPECT_NEAR(g.G_I, 12 * PI * PI * std::pow(a + chi * h, 2) / Ew2h3, 1e-9 * g.G_I);
  EXPECT_NEAR(g.G_II, 9 * PII * PII * std::pow(a + 0.42 * chi * h, 2) / (16 * Ew2h3), 1e-9 * g.G_II);
}

TEST(Delamination, MmbLeverIsInEquilibriumAndDoesTheWork) {
  const MmbSpec s = paper_mmb();
  const auto m = mmb_model(s);
  for (double a : {0.03, 0.04, 0.05}) {
    const double F = 200;
    const MmbLeverState st = mmb_lever_state(s, a, F);
    EXPECT_NEAR(st.F2 - st.F1, F, 1e-12);                                // lever: F2 = F1 + F
    EXPECT_NEAR(st.F1 + st.hinge_reaction + st.end_reaction, st.F2, 1e-12);  // specimen
    EXPECT_NEAR(st.F1, st.P_I + st.P_II / 4, 1e-12);
    EXPECT_NEAR(st.hinge_reaction, -st.P_I + st.P_II / 4, 1e-12);
    // Virtual work: F delta = F1 delta_1 + F2 delta_2 = 2 U.
    EXPECT_NEAR(F * st.load_point_displacement, st.F1 * st.opening + st.F2 * st.midspan_deflection,
                1e-12 * F * st.load_point_displacement);
    EXPECT_NEAR(st.load_point_displacement, m.compliance(a) * F, 1e-12 * st.load_point_displacement);
  }
  // The paper imposes V2/V1 = 0.027 (sec. 4.3). A rigid lever with c = L gives
  // delta_2/delta_1 = -1/4 + 4 (3 a^3 + 2 L^3) / (64 a^3) = 0.516 at a0 = 30 mm, falling to
  // 0.0625 at a = L: no crack length gives 0.027 (docs/validation.md).
  const double a0 = s.crack_length, L = s.half_span;
  const double lever_ratio = -0.25 + 4 * (3 * a0 * a0 * a0 + 2 * L * L * L) / (64 * a0 * a0 * a0);
  EXPECT_NEAR(mmb_lever_state(s, a0, 1.0).velocity_ratio, lever_ratio, 1e-12);
  EXPECT_NEAR(mmb_lever_state(s, L, 1.0).velocity_ratio, 0.0625, 1e-12);
  EXPECT_GT(mmb_lever_state(s, L, 1.0).velocity_ratio, 2 * ref("mmb", "velocity_ratio"));
}

// ---------------------------------------------------------------------------------------------
// Stability.

TEST(Delamination, DcbIsStable) {
  DcbSpec s = some_dcb();
  s.crack_length = 0.005;
  const auto c = dcb_curve(s);
  EXPECT_FALSE(c.snap_back);
  for (std::size_t i = 1; i < c.points.size(); ++i) EXPECT_GT(c.points[i].displacement, c.points[i - 1].displacement);
  EXPECT_EQ(displacement_controlled(dcb_model(s)).points.size(), c.points.size());
}

TEST(Delamination, ShortCrackElsSnapsBackAndJumpsUnderDisplacementControl) {
  // delta(a) ~ 3 a^2 + L^3 / a on the propagation path: it decreases for a < L / 6^(1/3) = 0.55 L.
  ElsSpec s = some_els();
  const double L = s.free_length;
  s.crack_length = 0.3 * L;
  const auto m = els_model(s);
  const auto eq = equilibrium_curve(m, fine());
  ASSERT_TRUE(eq.snap_back);
  EXPECT_NEAR(eq.snap_back_end, L / std::cbrt(6.0), 1e-9 * L);
  std::size_t n_back = 0;
  for (std::size_t i = 1; i < eq.points.size(); ++i) {
    if (eq.points[i].branch != Branch::snap_back) continue;
    ++n_back;
    EXPECT_LT(eq.points[i].displacement, eq.points[i - 1].displacement) << i;
    EXPECT_LT(eq.points[i].crack_length, eq.snap_back_end) << i;
  }
  EXPECT_GT(n_back, 100u);
  // The equilibrium path (snap-back included) still balances energy.
  expect_energy_balance(eq, s.G_IIc, s.width, s.crack_length, 1e-6, "ELS equilibrium");

  const auto dc = displacement_controlled(m, fine());
  const double held = dc.onset.displacement;
  std::size_t n_jump = 0;
  for (std::size_t i = 1; i < dc.points.size(); ++i) {
    EXPECT_GE(dc.points[i].displacement, dc.points[i - 1].displacement - 1e-15) << i;  // never goes back
    if (dc.points[i].branch == Branch::jump) {
      ++n_jump;
      EXPECT_NEAR(dc.points[i].displacement, held, 1e-12 * held);
      EXPECT_GT(dc.points[i].excess_energy, 0) << i;
      EXPECT_GT(m.failure_index(dc.points[i].crack_length, dc.points[i].force), 1 - 1e-9) << i;  // G >= Gc
    }
  }
  ASSERT_EQ(n_jump, 199u);
  // The jump lands on the stable branch at the same displacement: G = G_IIc there.
  const auto landing = std::find_if(dc.points.rbegin(), dc.points.rend(),
                                    [](const auto& p) { return p.branch == Branch::jump; });
  EXPECT_GT(landing->crack_length, eq.snap_back_end);
  EXPECT_NEAR(m.failure_index(landing->crack_length, landing->force), 1, 1e-9);
  // Landing crack length from 3 a^2 + L^3 / a = 3 a0^2 + L^3 / a0 (the larger root).
  const double a0 = s.crack_length, k = 3 * a0 * a0 + L * L * L / a0;
  double lo = eq.snap_back_end, hi = L;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (3 * mid * mid + L * L * L / mid < k ? lo : hi) = mid;
  }
  EXPECT_NEAR(landing->crack_length, lo, 1e-9 * L);
  // Energy: the work stays that of onset during the jump; what fracture did not take is excess,
  // carried on unchanged after landing.
  expect_energy_balance(dc, s.G_IIc, s.width, s.crack_length, 1e-6, "ELS displacement control");
  EXPECT_NEAR(dc.points.back().excess_energy, landing->excess_energy, 1e-15);
  EXPECT_GT(landing->excess_energy, 0.01 * dc.onset.stored_energy);
}

TEST(Delamination, SnapBackAfterStableGrowthStartsAtTheDisplacementMaximum) {
  // A hand-made single-mode model with C = a^3 + s a + c0 (a shear-like linear term): on the
  // propagation path d(delta)/da has the sign of p(a) = 6 a^4 + 3 s a^2 - 3 c0 a + s^2, positive
  // for short cracks, negative between its two roots, positive beyond: stable growth, a local
  // maximum of the displacement, a jump, stable growth again.
  DelaminationModel m;
  m.test = "custom";
  m.width = 1;
  m.G_IIc = 1;
  m.k_II = 1;
  m.C_II = {1, 0, 0.1, 1};
  m.initial_crack_length = 0.001;
  m.final_crack_length = 2;
  auto p = [](double a) { return 6 * a * a * a * a + 0.3 * a * a - 3 * a + 0.01; };
  auto root = [&](double lo, double hi) {
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      ((p(mid) > 0) == (p(lo) > 0) ? lo : hi) = mid;
    }
    return lo;
  };
  const double r1 = root(0.001, 0.1), r2 = root(0.1, 2);
  const auto eq = equilibrium_curve(m, fine());
  ASSERT_TRUE(eq.snap_back);
  EXPECT_NEAR(eq.snap_back_end, r2, 1e-9);
  const auto dc = displacement_controlled(m, fine());
  const auto first_jump =
      std::find_if(dc.points.begin(), dc.points.end(), [](const auto& q) { return q.branch == Branch::jump; });
  ASSERT_NE(first_jump, dc.points.end());
  const auto start = first_jump - 1;  // the last equilibrium point before the jump
  EXPECT_EQ(start->branch, Branch::propagation);
  EXPECT_NEAR(start->crack_length, r1, 1e-9);
  EXPECT_GT(start->crack_length, m.initial_crack_length);
  for (std::size_t i = 1; i < dc.points.size(); ++i)
    EXPECT_GE(dc.points[i].displacement, dc.points[i - 1].displacement - 1e-12) << i;
  expect_energy_balance(dc, 1.0, 1.0, m.initial_crack_length, 1e-6, "custom");
  EXPECT_GT(dc.points.back().excess_energy, 0);
}

TEST(Delamination, EnfLikeMmbIsUnstableBelow0p69HalfSpan) {
  // c = L/3 (pure mode II, ENF): delta ~ (2/3) a^2 + (4/9) L^3 / a, minimum at a = L / 3^(1/3).
  MmbSpec s = some_mmb();
  s.lever_arm = s.half_span / 3;
  s.crack_length = 0.4 * s.half_span;
  const auto c = mmb_curve(s);
  ASSERT_TRUE(c.snap_back);
  EXPECT_NEAR(c.snap_back_end, s.half_span / std::cbrt(3.0), 1e-9 * s.half_span);
  s.crack_length = 0.72 * s.half_span;
  EXPECT_FALSE(mmb_curve(s).snap_back);
}

// ---------------------------------------------------------------------------------------------
// Dimensions.

TEST(Delamination, CurvesScaleAsLefmDimensionsRequire) {
  // Lengths x lambda, E x mu, Gc x gamma: F x lambda^(3/2) sqrt(mu gamma),
  // displacement x lambda^(1/2) sqrt(gamma / mu), energy x lambda^2 gamma, a x lambda.
  const double lambda = 7.0, mu = 3.0, gamma = 5.0;
  const double fF = std::pow(lambda, 1.5) * std::sqrt(mu * gamma), fd = std::sqrt(lambda * gamma / mu),
               fU = lambda * lambda * gamma;
  auto compare = [&](const DelaminationCurve& a, const DelaminationCurve& b, const std::string& what) {
    ASSERT_EQ(a.points.size(), b.points.size()) << what;
    for (std::size_t i = 0; i < a.points.size(); i += 37) {
      const auto &p = a.points[i], &q = b.points[i];
      EXPECT_NEAR(q.force, fF * p.force, 1e-10 * q.force + 1e-300) << what << i;
      EXPECT_NEAR(q.displacement, fd * p.displacement, 1e-10 * q.displacement + 1e-300) << what << i;
      EXPECT_NEAR(q.crack_length, lambda * p.crack_length, 1e-12 * q.crack_length) << what << i;
      EXPECT_NEAR(q.stored_energy, fU * p.stored_energy, 1e-10 * q.stored_energy + 1e-300) << what << i;
      EXPECT_NEAR(q.dissipated_energy, fU * p.dissipated_energy, 1e-10 * q.dissipated_energy + 1e-300) << what << i;
      EXPECT_NEAR(q.G_I + q.G_II, gamma * (p.G_I + p.G_II), 1e-10 * gamma * (p.G_I + p.G_II) + 1e-300) << what << i;
    }
  };
  DcbSpec d = some_dcb(), D = d;
  D.length *= lambda, D.width *= lambda, D.thickness *= lambda, D.crack_length *= lambda, D.E *= mu, D.G_Ic *= gamma;
  d.crack_length_correction = D.crack_length_correction = 0.65;
  compare(dcb_curve(d), dcb_curve(D), "DCB ");
  ElsSpec e = some_els(), El = e;
  e.shear_modulus = 5e9;
  El = e;
  El.free_length *= lambda, El.width *= lambda, El.thickness *= lambda, El.crack_length *= lambda;
  El.E *= mu, El.shear_modulus *= mu, El.G_IIc *= gamma;
  compare(els_curve(e), els_curve(El), "ELS ");
  MmbSpec m = some_mmb(), M = m;
  m.power = M.power = 2;
  M.half_span *= lambda, M.lever_arm *= lambda, M.width *= lambda, M.thickness *= lambda, M.crack_length *= lambda;
  M.E *= mu, M.G_Ic *= gamma, M.G_IIc *= gamma;
  compare(mmb_curve(m), mmb_curve(M), "MMB ");
}

// ---------------------------------------------------------------------------------------------
// Crack-length correction.

TEST(Delamination, WilliamsCorrectionForAnIsotropicArmIsNearKanninen) {
  // Williams (1989) with E22 = E11, G13 = E/(2(1+nu)): 0.653 at nu = 0.24; Kanninen's (1973)
  // Winkler foundation of stiffness 2 E w / h gives 6^(-1/4) = 0.639 (no shear). They are two
  // models of the same root rotation: agreement within 3 %, and shear makes Williams' larger.
  const double chi = isotropic_crack_length_correction(0.24);
  const double kanninen = std::pow(6.0, -0.25);
  EXPECT_NEAR(chi, kanninen, 0.03 * kanninen);
  EXPECT_GT(chi, kanninen);
  // A soft transverse shear modulus lengthens the effective arm (orthotropic CFRP-like values).
  EXPECT_GT(williams_crack_length_correction(135e9, 9e9, 5e9), 2 * chi);
}

// ---------------------------------------------------------------------------------------------
// The paper's values (data/reference/paper-delamination.yaml).

TEST(Delamination, PaperDcbOnsetIsSimpleBeamTheory) {
  // Sec. 4.1: "the displacement linearly evolves without any damage until Delta = 0.23 mm", Delta
  // being the displacement of each arm. Simple beam theory: 0.2333 mm. Tolerance: half the last
  // printed digit (0.005 mm).
  const DcbSpec s = paper_dcb();
  const auto c = dcb_curve(s);
  EXPECT_NEAR(c.onset.displacement, ref("dcb", "onset_displacement"), 0.005e-3);
  EXPECT_NEAR(c.onset.displacement, 0.2333e-3, 0.00005e-3);
  // P_c = (w / a0) sqrt(G_Ic E h^3 / 12), h the arm (64.81 N): catches a wrong G_I or arm thickness.
  const double h = s.thickness / 2;
  EXPECT_NEAR(c.onset.force, s.width / s.crack_length * std::sqrt(s.G_Ic * s.E * h * h * h / 12), 1e-9 * c.onset.force);
  // The corrected beam theory (isotropic Williams chi) gives 0.268 mm: not the paper's reference.
  DcbSpec corrected = s;
  corrected.crack_length_correction = isotropic_crack_length_correction(ref("dcb", "nu"));
  EXPECT_GT(dcb_curve(corrected).onset.displacement - ref("dcb", "onset_displacement"), 0.03e-3);
  // The opening is twice the arm displacement.
  DcbSpec opening = s;
  opening.displacement = DcbDisplacement::opening;
  EXPECT_NEAR(dcb_curve(opening).onset.displacement, 2 * c.onset.displacement, 1e-15);
  // Fig. 13 shows the crack propagating at Delta = 0.5 and 1.04 mm: beyond onset, before the split.
  for (const char* q : {"snapshot_displacement_a", "snapshot_displacement_b"}) {
    EXPECT_GT(ref("dcb", q), c.onset.displacement) << q;
    EXPECT_LT(ref("dcb", q), c.points.back().displacement) << q;
  }
}

TEST(Delamination, PaperElsPeakNeedsTheFreeLengthReading) {
  // Sec. 4.2: the peak "corresponds to Delta = 13.2mm". With l = 105 mm as the free length,
  // Euler-Bernoulli gives 13.135 mm (0.5 % low, outside the printed digit), the Timoshenko shear
  // deflection with the paper's G12 = 6 GPa 13.21 mm (inside it).
  ElsSpec s = paper_els();
  const double paper_peak = ref("els", "peak_displacement");
  const auto c = els_curve(s);
  EXPECT_NEAR(c.peak.displacement, paper_peak, 0.01 * paper_peak);
  EXPECT_GT(std::abs(c.peak.displacement - paper_peak), 0.05e-3);
  // Stable from onset, so the peak is the onset P_c = (2 w / (3 a0)) sqrt(G_IIc E h^3) (254.56 N):
  // catches a wrong G_II (the 9/4 factor) or a peak taken elsewhere on the curve.
  const double h = s.thickness / 2;
  EXPECT_NEAR(c.peak.force, 2 * s.width / (3 * s.crack_length) * std::sqrt(s.G_IIc * s.E * h * h * h), 1e-9 * c.peak.force);
  s.shear_modulus = ref("els", "G12");
  const auto t = els_curve(s);
  EXPECT_NEAR(t.peak.displacement, paper_peak, 0.05e-3);
  EXPECT_NEAR(t.peak.force, c.peak.force, 1e-9);  // shear does not change G_II
  // a0 = 60 mm lies above 0.55 L = 57.8 mm: stable from onset.
  EXPECT_FALSE(c.snap_back);
  // Fig. 16: propagating at Delta = 13.5 and 17 mm.
  for (const char* q : {"snapshot_displacement_a", "snapshot_displacement_b"}) {
    EXPECT_GT(ref("els", q), c.onset.displacement) << q;
    EXPECT_LT(ref("els", q), c.points.back().displacement) << q;
  }
}

TEST(Delamination, PaperMmbOnset) {
  // F at onset from the power law with G_I = 12 P_I^2 a^2 / (E w^2 h^3),
  // G_II = 9 P_II^2 a^2 / (16 E w^2 h^3), P_I = F/2, P_II = 2F for c = L.
  MmbSpec s = paper_mmb();
  const double a = s.crack_length, h = s.thickness / 2, Ew2h3 = s.E * s.width * s.width * h * h * h;
  const double gI = 12 * 0.25 * a * a / Ew2h3, gII = 9 * 4 * a * a / (16 * Ew2h3);
  const auto c1 = mmb_curve(s);
  EXPECT_NEAR(c1.onset.force, 1 / std::sqrt(gI / s.G_Ic + gII / s.G_IIc), 1e-9);
  s.power = 2;
  const auto c2 = mmb_curve(s);
  EXPECT_NEAR(c2.onset.force, std::pow(std::pow(gI / s.G_Ic, 2) + std::pow(gII / s.G_IIc, 2), -0.25), 1e-9);
  EXPECT_FALSE(c1.snap_back);  // a0 = 30 mm above the c = L limit 0.52 L = 26.1 mm
  EXPECT_NEAR(c1.onset.displacement, mmb_lever_state(s, a, c1.onset.force).load_point_displacement, 1e-15);
}

// ---------------------------------------------------------------------------------------------
// Errors and output.

TEST(Delamination, ErrorsNameFieldValueAndRange) {
  auto message = [](const std::function<void()>& f) -> std::string {
    try {
      f();
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  DcbSpec d = paper_dcb();
  d.crack_length = 0.05;
  std::string m = message([&] { dcb_model(d); });
  EXPECT_NE(m.find("dcb.crack_length"), std::string::npos) << m;
  EXPECT_NE(m.find("0.05 m"), std::string::npos) << m;
  EXPECT_NE(m.find("(0, 0.045) m"), std::string::npos) << m;
  MmbSpec s = paper_mmb();
  s.lever_arm = 0.01;
  m = message([&] { mmb_model(s); });
  EXPECT_NE(m.find("mmb.lever_arm"), std::string::npos) << m;
  EXPECT_NE(m.find("[0.0166667, inf) m"), std::string::npos) << m;
  ElsSpec e = paper_els();
  e.E = -1;
  m = message([&] { els_model(e); });
  EXPECT_NE(m.find("els.E"), std::string::npos) << m;
  EXPECT_NE(m.find("(0, inf) Pa"), std::string::npos) << m;
  CurveOptions o;
  o.final_crack_length = 0.2;
  m = message([&] { dcb_curve(paper_dcb(), o); });
  EXPECT_NE(m.find("options.final_crack_length"), std::string::npos) << m;
  EXPECT_NE(m.find("(0.0135, 0.045] m"), std::string::npos) << m;
  o = CurveOptions{};
  o.propagation_points = 1;
  EXPECT_THROW(dcb_curve(paper_dcb(), o), Error);
}

TEST(Delamination, TableHasOneRowPerPoint) {
  const auto c = els_curve(paper_els());
  const Table t = delamination_table(c);
  ASSERT_EQ(t.rows().size(), c.points.size());
  EXPECT_EQ(t.rows().front().back(), "elastic");
  EXPECT_EQ(t.rows().back().back(), "propagation");
  EXPECT_EQ(std::stod(t.rows().back()[2]), c.points.back().crack_length);
  EXPECT_NE(t.csv().find("displacement_m,force_N,crack_length_m"), std::string::npos);
}
