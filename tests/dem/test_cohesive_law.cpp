// The bilinear mixed-mode cohesive law of one interface link (paper eqs. 11-28): energy
// dissipated per mode against A Gc, the mixed-mode criterion along proportional paths (power law
// alpha = 1, 2 and Benzeggagh-Kenane), irreversibility under unloading and mode-mix changes, no
// damage in compression, and the extremes (Gc -> 0, very high strength, Kn >> Ks).
#include <gtest/gtest.h>

#include <cmath>

#include "sfrc/dem/bonds/cohesive_law.hpp"

using namespace sfrc::dem;

namespace {

// A link of the DCB scene's size: A = pi (0.5 r_mu R)^2 with R = 35 um, sigma_max = 3e3 MPa,
// and a penalty stiffness of 1e17 N/m^3 per unit area (the law is brittle below
// sigma^2 / (2 GIc) = 8e15 N/m^3, see BrittleLimit).
CohesiveParameters dcb_link() {
  CohesiveParameters p;
  p.area = M_PI * 17.5e-6 * 17.5e-6;
  p.Kn = 1e17 * p.area;
  p.Ks = p.Kn / (2 * 1.24);
  p.N = 3e9 * p.area;
  p.S = 2e9 * p.area;
  p.GIc = 560;
  p.GIIc = 1500;
  return p;
}

struct PathResult {
  double dissipated = 0;        // sum of the law's increments
  double work = 0;              // work of the link forces (trapezoid), must equal dissipated at the end
  double mode_I = 0, mode_II = 0;  // dissipation split in the ratio Kn un^2 : Ks us^2 (the springs' shares)
  double work_n = 0, work_s = 0;   // work on the normal and on the shear spring (trapezoid)
  double stored_n = 0, stored_s = 0;  // what each spring still stores at the end, 1/2 f u (secant)
  double damage = 0;
};

// Drives the link along (un, us) = s (cn, cs) for s from 0 to s_max in `steps` equal steps.
PathResult proportional(const CohesiveParameters& p, double cn, double cs, double s_max, int steps) {
  PathResult r;
  double d = 0, fn_prev = 0, fs_prev = 0, un_prev = 0, us_prev = 0;
  for (int k = 1; k <= steps; ++k) {
    const double s = s_max * k / steps;
    const double un = s * cn, us = s * cs;
    const CohesiveResponse c = cohesive_update(p, un, us, d);
    const double unp = std::max(un, 0.0);
    const double eI = p.Kn * unp * unp, eII = p.Ks * us * us;
    if (c.dissipated > 0) {
      r.mode_I += c.dissipated * eI / (eI + eII);
      r.mode_II += c.dissipated * eII / (eI + eII);
    }
    r.dissipated += c.dissipated;
    const double fs = c.ks * us;
    r.work_n += 0.5 * (c.fn + fn_prev) * (un - un_prev);
    r.work_s += 0.5 * (fs + fs_prev) * (us - us_prev);
    r.stored_n = 0.5 * c.fn * un;
    r.stored_s = 0.5 * fs * us;
    fn_prev = c.fn;
    fs_prev = fs;
    un_prev = un;
    us_prev = us;
    d = c.damage;
  }
  r.work = r.work_n + r.work_s;
  r.damage = d;
  return r;
}

double failure_scale(const CohesiveParameters& p, double cn, double cs) {
  const CohesiveOpenings o = cohesive_openings(p, cn, cs);
  return 1.05 * o.failure / std::sqrt(std::max(cn, 0.0) * std::max(cn, 0.0) + cs * cs);
}

}  // namespace

TEST(CohesiveLaw, PureModeIDissipatesAGIc) {
  const CohesiveParameters p = dcb_link();
  const CohesiveOpenings o = cohesive_openings(p, 1, 0);
  EXPECT_NEAR(o.onset, p.N / p.Kn, 1e-12 * o.onset);                // eq. 11
  EXPECT_NEAR(o.failure, 2 * p.area * p.GIc / p.N, 1e-12 * o.failure);  // eq. 12
  const PathResult r = proportional(p, 1, 0, failure_scale(p, 1, 0), 20000);
  EXPECT_EQ(r.damage, 1.0);
  EXPECT_NEAR(r.dissipated, p.area * p.GIc, 1e-3 * p.area * p.GIc);
  EXPECT_NEAR(r.work, r.dissipated, 1e-3 * r.dissipated);  // nothing stored once broken
  EXPECT_EQ(r.mode_II, 0.0);
}

TEST(CohesiveLaw, PureModeIIDissipatesAGIIcInEitherSlidingDirectionAndUnderCompression) {
  const CohesiveParameters p = dcb_link();
  const CohesiveOpenings o = cohesive_openings(p, 0, 1);
  EXPECT_NEAR(o.onset, p.S / p.Ks, 1e-12 * o.onset);                   // eq. 15
  EXPECT_NEAR(o.failure, 2 * p.area * p.GIIc / p.S, 1e-12 * o.failure);  // eq. 16
  for (double cn : {0.0, -0.3}) {  // a compressed link shears like an open one with un = 0
    const PathResult r = proportional(p, cn, 1, failure_scale(p, 0, 1), 20000);
    EXPECT_EQ(r.damage, 1.0);
    EXPECT_NEAR(r.dissipated, p.area * p.GIIc, 1e-3 * p.area * p.GIIc) << "cn " << cn;
    EXPECT_EQ(r.mode_I, 0.0);
  }
}

// Along a proportional path to failure the energy each spring dissipates (its work less what it
// still stores) satisfies the power law (eq. 26) with the law's GIc, GIIc and alpha, for Kn != Ks
// too, and splits as eq. 25 says.
class MixedMode : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(MixedMode, PowerLawHoldsAlongProportionalPaths) {
  const auto [alpha, eta] = GetParam();
  CohesiveParameters p = dcb_link();
  p.alpha = alpha;
  const double cn = 1, cs = eta;
  const PathResult r = proportional(p, cn, cs, failure_scale(p, cn, cs), 40000);
  ASSERT_EQ(r.damage, 1.0);
  EXPECT_EQ(r.stored_n, 0.0);  // broken: both springs fully softened
  EXPECT_EQ(r.stored_s, 0.0);
  const double GI = (r.work_n - r.stored_n) / p.area, GII = (r.work_s - r.stored_s) / p.area;
  // Catches a failure opening (eq. 27) from the wrong mode's toughness, or springs softened unequally.
  const double criterion = std::pow(GI / p.GIc, alpha) + std::pow(GII / p.GIIc, alpha);
  EXPECT_NEAR(criterion, 1.0, 1e-6) << "alpha " << alpha << " eta " << eta;
  // eq. 25: G_II / G_I = eta^2 Ks / Kn.
  EXPECT_NEAR(GII / GI, eta * eta * p.Ks / p.Kn, 1e-6 * (GII / GI));
  // The law's own accounting of the dissipation agrees with the work.
  EXPECT_NEAR(p.area * (GI + GII), r.dissipated, 1e-6 * r.dissipated);
}

INSTANTIATE_TEST_SUITE_P(AlphaEta, MixedMode,
                         ::testing::Combine(::testing::Values(1.0, 2.0), ::testing::Values(0.2, 1.0, 3.0)));

TEST(CohesiveLaw, BenzeggaghKenaneCriterionAlongProportionalPaths) {
  CohesiveParameters p = dcb_link();
  p.benzeggagh_kenane = true;
  for (double eta : {0.0, 0.5, 1.0, 4.0}) {
    const PathResult r = proportional(p, 1, eta, failure_scale(p, 1, eta), 40000);
    ASSERT_EQ(r.damage, 1.0);
    const double G = r.dissipated / p.area;
    const double B = r.mode_II / r.dissipated;
    const double Gc = p.GIc + (p.GIIc - p.GIc) * std::pow(B, p.eta_bk);
    EXPECT_NEAR(G, Gc, 2e-3 * Gc) << "eta " << eta;
  }
}

TEST(CohesiveLaw, UnloadingAndReloadingFollowTheSecantAndDamageNeverDecreases) {
  const CohesiveParameters p = dcb_link();
  const CohesiveOpenings o = cohesive_openings(p, 1, 0);
  const double u1 = 0.5 * (o.onset + o.failure);
  const CohesiveResponse a = cohesive_update(p, u1, 0, 0);
  ASSERT_GT(a.damage, 0);
  ASSERT_LT(a.damage, 1);
  // Unload to half: secant stiffness, same damage, nothing dissipated.
  const CohesiveResponse b = cohesive_update(p, 0.5 * u1, 0, a.damage);
  EXPECT_EQ(b.damage, a.damage);
  EXPECT_EQ(b.dissipated, 0.0);
  EXPECT_NEAR(b.fn, (1 - a.damage) * p.Kn * 0.5 * u1, 1e-12 * std::abs(b.fn));
  // Reload back to u1: still the same damage (no new dissipation below the previous maximum).
  const CohesiveResponse c = cohesive_update(p, u1, 0, b.damage);
  EXPECT_EQ(c.damage, a.damage);
  EXPECT_EQ(c.dissipated, 0.0);
  // Change the mode mix during softening: pure shear at an opening whose own law gives less
  // damage keeps the damage already reached.
  const double us_small = 1.01 * cohesive_openings(p, 0, 1).onset;
  const CohesiveResponse d = cohesive_update(p, 0, us_small, a.damage);
  EXPECT_GE(d.damage, a.damage);
  EXPECT_NEAR(d.ks, (1 - d.damage) * p.Ks, 1e-12 * p.Ks);
}

TEST(CohesiveLaw, CompressionIsNeitherDamagedNorSoftened) {
  const CohesiveParameters p = dcb_link();
  const double u = -10 * cohesive_openings(p, 1, 0).failure;
  const CohesiveResponse r = cohesive_update(p, u, 0, 0);
  EXPECT_EQ(r.damage, 0.0);
  EXPECT_EQ(r.kn, p.Kn);
  // A damaged link still resists closing with its initial stiffness.
  const CohesiveResponse s = cohesive_update(p, u, 0, 0.9);
  EXPECT_EQ(s.kn, p.Kn);
  EXPECT_NEAR(s.fn, p.Kn * u, 1e-12 * std::abs(s.fn));
}

TEST(CohesiveLaw, BrittleLimitBreaksAtOnsetAndDissipatesTheOnsetEnergy) {
  CohesiveParameters p = dcb_link();
  p.GIc = 1e-9;  // Gc -> 0: Ume < Ucn
  const CohesiveOpenings o = cohesive_openings(p, 1, 0);
  EXPECT_EQ(o.failure, o.onset);
  const PathResult r = proportional(p, 1, 0, 2 * o.onset, 2000);
  EXPECT_EQ(r.damage, 1.0);
  const double onset_energy = 0.5 * p.N * o.onset;
  // The break happens at the first step past onset: stored energy there, within one step.
  EXPECT_NEAR(r.dissipated, onset_energy, 2e-3 * onset_energy + 1e-30);
  EXPECT_GT(r.dissipated, p.area * p.GIc);
}

TEST(CohesiveLaw, VeryHighStrengthStaysElastic) {
  CohesiveParameters p = dcb_link();
  p.N *= 1e6;
  p.S *= 1e6;
  const double u = 1e-3 * 70e-6;  // a strain of 1e-3 on a 70 um link
  const CohesiveResponse r = cohesive_update(p, u, u, 0);
  EXPECT_EQ(r.damage, 0.0);
  EXPECT_EQ(r.dissipated, 0.0);
  EXPECT_EQ(r.kn, p.Kn);
  EXPECT_EQ(r.ks, p.Ks);
}

TEST(CohesiveLaw, StiffNormalSpringStillDissipatesTheRightEnergyPerMode) {
  CohesiveParameters p = dcb_link();
  p.Kn = 1e4 * p.Ks;  // Kn >> Ks
  for (double eta : {0.0, 1e-2, 1.0, 1e2}) {
    const PathResult r = proportional(p, 1, eta, failure_scale(p, 1, eta), 40000);
    ASSERT_EQ(r.damage, 1.0) << eta;
    const double crit = r.mode_I / (p.area * p.GIc) + r.mode_II / (p.area * p.GIIc);
    EXPECT_NEAR(crit, 1.0, 2e-3) << "eta " << eta;
  }
}

TEST(CohesiveLaw, LargeStepsDissipateTheSameEnergyAsSmallOnes) {
  // The dissipation is the integral along the softening path: one step past failure, or a few
  // uneven ones, give A Gc exactly (an implicit increment may jump over the whole softening).
  const CohesiveParameters p = dcb_link();
  const CohesiveOpenings o = cohesive_openings(p, 1, 0);
  const CohesiveResponse one = cohesive_update(p, 3 * o.failure, 0, 0);
  EXPECT_EQ(one.damage, 1.0);
  EXPECT_NEAR(one.dissipated, p.area * p.GIc, 1e-9 * p.area * p.GIc);
  double d = 0, e = 0;
  for (double u : {1.5 * o.onset, 0.4 * o.failure, 0.9 * o.failure, 2 * o.failure}) {
    const CohesiveResponse r = cohesive_update(p, u, 0, d);
    e += r.dissipated;
    d = r.damage;
  }
  EXPECT_NEAR(e, p.area * p.GIc, 1e-9 * p.area * p.GIc);
}

TEST(CohesiveLaw, BrittleLinkSlidingUnderCompressionHoldsUntilItsShearOnset) {
  // Brittle in mode II (2 A G_IIc / S < S / K_s): under compression the link must still carry
  // shear up to its onset S / K_s, not break once the sliding passes the failure opening of eq.
  // 16 (a link closed by bending broke at 2 % of its strength).
  CohesiveParameters p;
  p.Kn = 5e6;
  p.Ks = 3e5;
  p.N = 8.0;
  p.S = 30.0;
  p.GIc = p.GIIc = 500;
  p.area = 1.4e-9;
  const double onset = p.S / p.Ks, failure = 2 * p.area * p.GIIc / p.S;
  ASSERT_LT(failure, onset);
  const CohesiveOpenings o = cohesive_openings(p, -1e-8, 0.5 * onset);
  EXPECT_EQ(o.onset, onset);
  EXPECT_GE(o.failure, o.onset);
  EXPECT_EQ(cohesive_update(p, -1e-8, 0.5 * onset, 0.0).damage, 0.0);
  EXPECT_EQ(cohesive_update(p, -1e-8, 1.01 * onset, 0.0).damage, 1.0);
}
