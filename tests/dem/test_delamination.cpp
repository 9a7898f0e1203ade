// A small DCB run end to end (interface links, explicit solver, delamination scene): the onset
// force against beam theory with the DEM's own elastic compliance, the energy spent per unit of
// crack area against G_Ic, the energy balance with dissipation, the crack growing from a0, and
// the run file's delamination record. The pipelines (pipelines/dcb.yaml ...) run the paper's
// specimens; this one is small enough for the test suite.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "delamination_util.hpp"
#include "dem_run_util.hpp"
#include "sfrc/dem/linalg/petsc_gamg.hpp"
#include "sfrc/io/h5.hpp"
#include "sfrc/io/schema.hpp"

using namespace sfrc;
using namespace sfrc::dem;
using namespace sfrc::dem::test;

namespace {

constexpr double kCrack = 5e-3, kGIc = 300;

const char* kExplicit = "solver: explicit\nexplicit: {Ct: 0.9}\nloading: {periods: 2.5, damping_ratio: 1, profile: linear}";

std::string dcb_specimen() { return packed_box("dcb_specimen", {16e-3, 3e-3, 2e-3}, 1500, 0.57, 3); }

}  // namespace

TEST(Delamination, SmallDcbFollowsBeamTheoryAndSpendsGIcPerCrackArea) {
  const std::string out = temp_path("dcb_run.h5");
  const Json j = run(dcb_scene("5 mm", "1.0 mm", kExplicit), {dcb_specimen()}, out);
  const DcbRun r = read_dcb(out);
  const auto& [d, F, a, diss, work, balance, w, h, a0, test] = r;
  ASSERT_GT(d.size(), 50u);
  EXPECT_EQ(test, "DCB");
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

// Path following (quasi_static.control: crack-tip, the updated Newton matrix, the line search)
// on a smaller DCB than the explicit test's (12 x 2 x 2 mm, 600 particles, a0 = 4 mm; same
// material): the quasi-static solver follows the crack through propagation by the opening of the
// crack-tip link, where displacement control in the same increments does not converge (or needs
// several times the Newton iterations). Dissipation control runs in the resume and MMB tests.
namespace {

std::string qs_scene(const std::string& solver) { return dcb_scene("4 mm", "0.4 mm", solver); }

}  // namespace

TEST(Delamination, CrackTipControlAndStaggeredDamageFollowPropagationWhereNewtonDamageStalls) {
  const std::string out = temp_path("dcb_qs_tip.h5");
  const Json j = run(qs_scene(quasi_static("{control: crack-tip, increments: 10, max_iterations: 60}")),
                     {qs_specimen()}, out);
  const Json* report = j.find("solver_report");
  ASSERT_TRUE(report);
  const double tip_iterations = report->find("newton_iterations")->number();
  EXPECT_GT(report->find("constrained_increments")->number(), 0.0);

  const DcbRun r = read_dcb(out);
  const auto& [d, F, a, diss, work, balance, w, h, a0, test] = r;
  // The run reaches the final displacement, and the crack grows by several links (the mean
  // particle diameter here is about 0.45 mm).
  EXPECT_NEAR(d.back(), 0.4e-3, 1e-9);
  ASSERT_GT(a.back(), a0 + 1.5e-3);
  // Conservation: external work = elastic energy + dissipated energy (trapezoid rule over the
  // increments; a static solve has no kinetic or damped energy), within 3 % of the work.
  EXPECT_LT(std::fabs(balance.back()), 0.03 * work.back());
  // The energy spent per unit crack area is G_Ic (as the explicit test: 25 %).
  EXPECT_NEAR(diss.back() / (w * (a.back() - a[0])), 300.0, 75.0);
  // Beam theory with the DEM's own elastic compliance (first points): in propagation
  // P = sqrt(G_Ic E w^2 h^3 / 12) / a at the DEM's crack length a (from the broken links, which
  // lag the cohesive tip: 30 %). (The onset peak is above LEFM at 2.5 diameters of cohesive zone.)
  std::size_t k = 1;
  while (k + 1 < d.size() && d[k] < 0.05 * d.back()) ++k;
  const double E_eff = 4 * a0 * a0 * a0 * F[k] / (d[k] * w * h * h * h);
  const double P_end = (w / a.back()) * std::sqrt(300.0 * E_eff * h * h * h / 12);
  EXPECT_NEAR(F.back(), P_end, 0.3 * P_end) << "E_eff " << E_eff;

  // The explicit solver on the same specimen (2.5 periods, critical damping): the same crack
  // length at the end within one mean diameter (0.45 mm), force within 25 % (the explicit
  // curve oscillates), dissipated energy within 10 %.
  const std::string out_x = temp_path("dcb_qs_explicit.h5");
  run(qs_scene(kExplicit), {qs_specimen()}, out_x);
  const DcbRun x = read_dcb(out_x);
  EXPECT_NEAR(a.back(), x.a.back(), 0.45e-3);
  EXPECT_NEAR(F.back(), x.F.back(), 0.25 * x.F.back());
  EXPECT_NEAR(diss.back(), x.diss.back(), 0.1 * x.diss.back());

  // Displacement control in the same increments and iteration limit, the links' damage inside
  // Newton (damage: newton): no convergence through the propagation, or several times the
  // iterations.
  try {
    const Json jd = run(qs_scene(quasi_static("{control: displacement, increments: 10, max_iterations: 60, damage: newton}")),
                        {qs_specimen()}, temp_path("dcb_qs_displacement.h5"));
    EXPECT_GT(jd.find("solver_report")->find("newton_iterations")->number(), 3 * tip_iterations);
  } catch (const Error& e) {
    // Newton's non-convergence and no other error (a typo in the scene would throw here too).
    EXPECT_EQ(e.context().field, "quasi_static.max_iterations") << e.what();
    EXPECT_NE(e.problem().find("Newton did not converge"), std::string::npos) << e.what();
  }
  // With the damage advanced between balances (damage: staggered, the default) displacement
  // control goes through: the DCB's propagation is stable under displacement control. The same
  // crack within one mean diameter and the same dissipation as the crack-tip path (10 %), and the
  // energy balance as above.
  const std::string out_s = temp_path("dcb_qs_staggered.h5");
  run(qs_scene(quasi_static("{control: displacement, increments: 10, max_iterations: 60}")), {qs_specimen()}, out_s);
  const DcbRun st = read_dcb(out_s);
  EXPECT_NEAR(st.d.back(), 0.4e-3, 1e-9);
  EXPECT_NEAR(st.a.back(), a.back(), 0.45e-3);
  EXPECT_NEAR(st.diss.back(), diss.back(), 0.1 * diss.back());
  EXPECT_LT(std::fabs(st.balance.back()), 0.03 * st.work.back());
}

// A quasi-static run interrupted between increments (twice) and resumed gives the same bits as
// the uninterrupted run: the series, the links' damage, the final state and the counters.
namespace {

void expect_resume_gives_the_same_bits(const std::string& solver, const std::string& name) {
  const std::string yaml = dcb_scene("4 mm", "0.25 mm", solver);
  const std::string full = temp_path(name + "_full.h5"), part = temp_path(name + "_part.h5");
  const Json jf = run(yaml, {qs_specimen()}, full);
  std::filesystem::remove(part);
  for (const std::uint64_t after : {4u, 3u}) {
    try {
      run(yaml, {qs_specimen()}, part, after == 3u, after);
      FAIL() << "not interrupted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("--resume"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(part));
    EXPECT_TRUE(std::filesystem::exists(work_folder(part) + "/checkpoint.h5"));
  }
  const Json jp = run(yaml, {qs_specimen()}, part, true);
  EXPECT_FALSE(std::filesystem::exists(work_folder(part)));
  const io::File a = io::open_kind(full, "run"), b = io::open_kind(part, "run");
  for (const char* name : {"series/displacement", "series/force", "series/crack_length", "series/dissipated",
                           "series/external_work", "state/particles/position", "state/particles/orientation",
                           "state/bond_sets/1/damage"})
    EXPECT_EQ(a.read<double>(name), b.read<double>(name)) << name;
  const std::size_t increments = jf.find("solver_report")->find("increments")->items().size();
  EXPECT_GT(increments, 7u);  // interrupted twice before the end
  EXPECT_EQ(jp.find("solver_report")->find("increments")->items().size(), increments);
  EXPECT_EQ(number(jp, "solver_report", "resumed_after_increment"), 7.0);
  EXPECT_EQ(number(jf, "solver_report", "resumed_after_increment"), 0.0);
  EXPECT_EQ(number(jp, "solver_report", "newton_iterations"), number(jf, "solver_report", "newton_iterations"));
  EXPECT_EQ(number(jp, "solver_report", "factorisations"), number(jf, "solver_report", "factorisations"));
}

}  // namespace

TEST(Delamination, QuasiStaticResumeGivesTheSameBitsAsAnUninterruptedRun) {
  expect_resume_gives_the_same_bits(quasi_static("{control: dissipation, increments: 10, max_iterations: 60}"),
                                    "dcb_qs_resume");
}

// matrix: preconditioned keeps K0 across increments (and checkpoints): the resumed run builds it
// again from the model state it was built at, with the updated factor's changed links in the
// batches they joined in (direct), or the multigrid hierarchy (amg).
TEST(Delamination, PreconditionedQuasiStaticResumeGivesTheSameBitsWithTheFactor) {
  expect_resume_gives_the_same_bits(
      quasi_static("{control: dissipation, increments: 10, max_iterations: 60, matrix: preconditioned}"),
      "dcb_qs_pre_resume");
}

TEST(Delamination, PreconditionedQuasiStaticResumeGivesTheSameBitsWithMultigrid) {
  expect_resume_gives_the_same_bits("solver: quasi-static\nlinear: {solver: amg}\nquasi_static: {control: dissipation, "
                                    "increments: 10, max_iterations: 60, matrix: preconditioned}",
                                    "dcb_qs_pre_resume_amg");
}

// dissipation_area sizes the dissipation step as G_c times a crack area: with the area of four
// links (every link of a set has the set's tributary area) it is the step of dissipation_step: 4
// and follows the same path.
TEST(Delamination, DissipationStepAsACrackAreaIsTheStepOfAsManyLinkEnergies) {
  const std::string settings = "{control: dissipation, increments: 10, max_iterations: 60, ";
  const std::string by_links = temp_path("dcb_qs_step_links.h5"), by_area = temp_path("dcb_qs_step_area.h5");
  const Json j = run(short_scene(quasi_static(settings + "dissipation_step: 4}")), {qs_specimen()}, by_links);
  const double link_area = j.find("interface_links")->find("area")->number();
  const Json ja = run(short_scene(quasi_static(settings + fmt::format("dissipation_area: {:.17g}}}", 4 * link_area))),
                      {qs_specimen()}, by_area);
  EXPECT_EQ(ja.find("solver_report")->find("increments")->items().size(),
            j.find("solver_report")->find("increments")->items().size());
  const DcbRun a = read_dcb(by_links), b = read_dcb(by_area);
  ASSERT_EQ(a.F.size(), b.F.size());
  ASSERT_GT(a.a.back(), a.a0 + 0.5e-3);
  for (std::size_t k = 0; k < a.F.size(); ++k) {
    EXPECT_NEAR(b.F[k], a.F[k], 1e-6 * std::fabs(a.F[k]) + 1e-9) << k;
    EXPECT_EQ(b.a[k], a.a[k]) << k;
  }
}

// matrix: preconditioned solves each Newton step with the exact Newton matrix (GMRES on the
// bonds' product) preconditioned by a K0 kept across increments: the direct solver's factor with
// the links' low-rank update, or the multigrid hierarchy. Both follow the path of the updated
// matrix (the same equilibria at the tolerance: force, crack length and dissipated energy at
// the end), with fewer factorisations than it; so does PETSc's GAMG in place of our multigrid.
TEST(Delamination, PreconditionedNewtonMatrixFollowsTheUpdatedMatrixPathWithFewerFactorisations) {
  const std::string settings = "{control: dissipation, increments: 10, max_iterations: 60, matrix: ";
  auto follow = [&](const std::string& matrix, const std::string& linear, const std::string& name) {
    const std::string out = temp_path(name);
    const Json j = run(short_scene("solver: quasi-static\nlinear: {solver: " + linear + "}\nquasi_static: " + settings + matrix + "}"),
                       {qs_specimen()}, out);
    return std::make_pair(read_dcb(out), number(j, "solver_report", "factorisations"));
  };
  const auto [updated, updated_factorisations] = follow("updated", "direct", "dcb_qs_updated.h5");
  const auto [direct, direct_factorisations] = follow("preconditioned", "direct", "dcb_qs_preconditioned.h5");
  const auto [multigrid, hierarchies] = follow("preconditioned", "amg", "dcb_qs_preconditioned_amg.h5");
  // PETSc's GAMG as the kept preconditioner (where the build has PETSc; else the updated path again).
  const bool petsc = petsc_built();
  const auto [gamg, gamg_hierarchies] =
      petsc ? follow("preconditioned", "petsc", "dcb_qs_preconditioned_petsc.h5") : std::make_pair(updated, 0.0);
  ASSERT_GT(updated.a.back(), updated.a0 + 0.5e-3);  // the crack has grown by a link or two
  for (const DcbRun* r : {&direct, &multigrid, &gamg}) {
    EXPECT_NEAR(r->d.back(), updated.d.back(), 1e-12);
    EXPECT_NEAR(r->F.back(), updated.F.back(), 1e-3 * updated.F.back());
    EXPECT_NEAR(r->a.back(), updated.a.back(), 1e-9);
    EXPECT_NEAR(r->diss.back(), updated.diss.back(), 1e-3 * updated.diss.back());
  }
  EXPECT_LT(direct_factorisations, updated_factorisations);
  EXPECT_LT(hierarchies, updated_factorisations);
  if (petsc) {
    EXPECT_LT(gamg_hierarchies, updated_factorisations);
  }
}

// The MMB with its lever, quasi-static: the lever a rank-one correction of each solve, contact in
// the pre-crack, the energy line search finding the contact zone. A 1,000-particle specimen (21 x
// 2 x 2 mm, half-span L = 10 mm, lever arm c = 10 mm, a0 = 6 mm) followed to the lever's final
// displacement: the last increment lands on it, the crack grows, and the work of the lever's loads
// equals the elastic plus the dissipated energy (a static solve has no kinetic energy: the lever's
// work and the contact forces both enter this balance).
TEST(Delamination, QuasiStaticMmbWithTheLeverReachesTheEndAndBalancesItsEnergy) {
  const std::string spec = packed_box("mmb_qs_specimen", {21e-3, 2e-3, 2e-3}, 1000, 0.55, 7);
  const std::string yaml =
      delamination_scene("G_Ic: 300 J/m^2, G_IIc: 300 J/m^2, precrack: {length: 6 mm}, contact: true",
                         "{test: MMB, displacement: 1.5 mm, half_span: 10 mm, lever_arm: 10 mm, E: 20 GPa}",
                         quasi_static("{control: dissipation, increments: 10, max_iterations: 60}"));
  const std::string out = temp_path("mmb_qs.h5");
  const Json j = run(yaml, {spec}, out);
  const DcbRun r = read_dcb(out);
  EXPECT_EQ(r.test, "MMB");
  const io::File f = io::File::open_read(out);
  const auto t = f.read<double>("series/time");
  EXPECT_DOUBLE_EQ(t.back(), 1.0);  // the final lever displacement, not past it
  EXPECT_GT(number(j, "solver_report", "constrained_increments"), 10.0);
  ASSERT_GT(r.a.back(), r.a0 + 0.5e-3);
  EXPECT_GT(r.diss.back(), 0.0);
  EXPECT_LT(std::fabs(r.balance.back()), 0.005 * r.work.back());  // trapezoid rule over the increments
  // The force rises on the elastic branch: positive and growing over the first records.
  EXPECT_GT(r.F[3], r.F[1]);
  EXPECT_GT(r.F[1], 0.0);
}

// The ELS (mode II with contact in the pre-crack), quasi-static with the settings that took the
// pipeline's ELS to the end (dissipation control, 4 link energies per increment, increments 5;
// tolerance 1e-5): a 1,000-particle cantilever (23 x 2 x 2 mm, free length L = 21 mm, a0 = 12 mm,
// 2 mm clamped) with G_Ic = 150 and G_IIc = 300 J/m^2, so that the energy per crack area tells the
// mode. Beam theory with the DEM's own elastic compliance C0 = (3 a0^3 + L^3) / (2 E w h^3):
// in propagation P = (2 w / 3 a) sqrt(G_IIc E h^3) at the DEM's crack length.
TEST(Delamination, QuasiStaticElsReachesTheEndAndSpendsGIIcPerCrackArea) {
  const std::string spec = packed_box("els_qs_specimen", {23e-3, 2e-3, 2e-3}, 1000, 0.55, 11);
  const std::string yaml =
      delamination_scene("G_Ic: 150 J/m^2, G_IIc: 300 J/m^2, precrack: {length: 12 mm}, contact: true",
                         "{test: ELS, displacement: 3 mm, free_length: 21 mm, E: 20 GPa}",
                         quasi_static("{control: dissipation, tolerance: 1e-5, max_iterations: 60}"));
  const std::string out = temp_path("els_qs.h5");
  run(yaml, {spec}, out);
  const DcbRun r = read_dcb(out);
  const auto& [d, F, a, diss, work, balance, w, h, a0, test] = r;
  EXPECT_EQ(test, "ELS");
  const io::File f = io::File::open_read(out);
  EXPECT_DOUBLE_EQ(f.read<double>("series/time").back(), 1.0);  // the final deflection reached
  ASSERT_GT(a.back(), a0 + 1.5e-3);                                // the crack grows by several links
  EXPECT_LT(std::fabs(balance.back()), 0.01 * work.back());        // work = U + D (trapezoid rule)
  // Mode II: the energy per crack area is G_IIc (25 %, as the DCB's G_Ic), far from G_Ic.
  const double spent = diss.back() / (w * (a.back() - a[0]));
  EXPECT_NEAR(spent, 300.0, 75.0);
  EXPECT_GT(spent, 1.4 * 150.0);
  // The propagation force against beam theory with the DEM's compliance (30 %, as the DCB).
  std::size_t k = 1;
  while (k + 1 < d.size() && d[k] < 0.05 * d.back()) ++k;
  const double L = 21e-3, E_eff = (3 * a0 * a0 * a0 + L * L * L) * F[k] / (2 * d[k] * w * h * h * h);
  const double P_end = (2 * w / (3 * a.back())) * std::sqrt(300.0 * E_eff * h * h * h);
  EXPECT_NEAR(F.back(), P_end, 0.3 * P_end) << "E_eff " << E_eff;
}
