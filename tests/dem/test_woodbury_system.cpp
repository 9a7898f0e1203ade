// The factorised Newton matrix with low-rank link updates (updated_system.hpp): its solves equal
// those of the matrix factorised afresh, for the secant and the softening tangent of the links,
// with prescribed displacements and loads; a set grown past its limit asks for refactorisation.
#include <gtest/gtest.h>

#include <cmath>

#include "dem_test_util.hpp"
#include "sfrc/dem/bonds/interface_links.hpp"
#include "sfrc/dem/solvers/woodbury_system.hpp"

using namespace sfrc;
using namespace sfrc::dem;
using namespace sfrc::dem::test;

namespace {

constexpr double kR = 1e-4;
constexpr int kNx = 6, kNy = 3, kNz = 4;

std::uint32_t index(int i, int j, int k) { return static_cast<std::uint32_t>((k * kNy + j) * kNx + i); }

// A 6 x 3 x 4 beam lattice with interface links between layers 1 and 2 (normal z), the bottom
// layer clamped and the top layer's z prescribed (an opening pattern), loads on layer 3.
struct Specimen {
  Model model = lattice(kNx, kNy, kNz, kR, BeamLaw{5e9, 0.5, 0.3});
  InterfaceLinks* links = nullptr;
  Boundary boundary;

  Specimen() {
    std::vector<std::uint32_t> pairs;
    for (int j = 0; j < kNy; ++j)
      for (int i = 0; i < kNx; ++i) pairs.insert(pairs.end(), {index(i, j, 1), index(i, j, 2)});
    const std::size_t m = pairs.size() / 2;
    InterfaceLaw law;
    law.cohesive.area = 4 * kR * kR;
    law.cohesive.N = 2e7 * law.cohesive.area;
    law.cohesive.S = 2e7 * law.cohesive.area;
    law.cohesive.GIc = law.cohesive.GIIc = 50;
    law.contact = true;
    const double kn = 1e6;  // onset opening N / Kn = 8e-7 m, failure 2 G A / N = 5e-6 m
    auto set = std::make_unique<InterfaceLinks>(pairs, std::vector<double>(m, kn), std::vector<double>(m, 0.5 * kn),
                                                V3{0, 0, 1}, law);
    links = set.get();
    model.bonds.push_back(std::move(set));
    const auto fixed = boundary.add_motion({});
    Motion up;
    up.kind = Motion::Kind::displacement;
    up.value = 1e-6;
    up.duration = 1;
    const auto lift = boundary.add_motion(up);
    for (int j = 0; j < kNy; ++j)
      for (int i = 0; i < kNx; ++i) {
        for (int d = 0; d < 6; ++d) boundary.constrain(index(i, j, 0), d, fixed, 0.0);
        boundary.constrain(index(i, j, kNz - 1), 2, lift, model.particles.x0[3 * index(i, j, kNz - 1) + 2]);
      }
    boundary.finalise();
  }

  // Opens the upper half at the end x = 0 (layers 2 and 3 of columns i < 3 up by `dz`, more at
  // i = 0): the links there soften; no force evaluation (the links keep their last state).
  void open_end(double dz) {
    for (int k = 2; k < kNz; ++k)
      for (int j = 0; j < kNy; ++j)
        for (int i = 0; i < 3; ++i) model.particles.x[3 * index(i, j, k) + 2] += dz * (3 - i) / 3.0;
  }

  void evaluate_forces() {
    std::vector<double> f(3 * model.size()), m(3 * model.size());
    model.forces(f.data(), m.data(), nullptr);
  }

  // The Newton matrix factorised afresh at the current state (tangent: LDL').
  std::unique_ptr<LinearSystem> factorised(bool tangent) {
    const std::vector<InterfaceLinks*> sets{links};
    const LinkMatrixScope scope(sets, tangent, 1e-9);
    LinearSettings s;
    s.method = LinearSettings::Method::direct;
    s.indefinite = tangent;
    return std::make_unique<LinearSystem>(model, boundary, s);
  }
};

LinearSettings direct() {
  LinearSettings s;
  s.method = LinearSettings::Method::direct;
  return s;
}

// Solutions of the two systems for the prescribed pattern and for random loads.
void expect_same_solutions(const WoodburySystem& updated, const LinearSystem& fresh, const Specimen& sp) {
  Rng rng(7);
  const std::size_t n = sp.model.size();
  std::vector<double> loads(6 * n);
  for (std::size_t k = 0; k < 6 * n; ++k) loads[k] = (k % 6 < 3 ? 1e-3 : 1e-7) * rng.uniform(-1, 1);
  std::vector<double> pattern(sp.boundary.constraints.size());
  for (std::size_t k = 0; k < pattern.size(); ++k) pattern[k] = sp.boundary.constraints[k].dof == 2 ? 1e-6 : 0.0;
  for (int c = 0; c < 2; ++c) {
    const std::vector<double> p = c == 0 ? pattern : std::vector<double>(pattern.size(), 0.0);
    const std::vector<double> f = c == 0 ? std::vector<double>{} : loads;
    const LinearSolution a = updated.solve(p, f), b = fresh.solve(p, f);
    const double scale_u = max_abs(b.u), scale_t = std::max(max_abs(b.theta), scale_u / kR);  // rotations of order u / R
    ASSERT_GT(scale_u, 0);
    for (std::size_t k = 0; k < 3 * n; ++k) {
      EXPECT_NEAR(a.u[k], b.u[k], 1e-8 * scale_u) << "case " << c << " entry " << k;
      EXPECT_NEAR(a.theta[k], b.theta[k], 1e-8 * scale_t) << "case " << c << " entry " << k;
    }
  }
}

}  // namespace

TEST(WoodburySystem, SolvesAsTheMatrixFactorisedAfreshForSecantAndTangent) {
  for (bool tangent : {false, true}) {
    Specimen sp;
    sp.evaluate_forces();
    sp.open_end(1.5e-6);  // beyond the onset opening at i = 0 and 1
    WoodburySystem updated(sp.boundary, direct(), {sp.links});
    updated.refactor(sp.model, 1e-9);  // K0: the links as they were (undamaged)
    EXPECT_EQ(updated.factorisations(), 1);
    sp.evaluate_forces();  // the links at the end soften
    int softening = 0;
    for (std::size_t b = 0; b < sp.links->size(); ++b) softening += sp.links->effective_opening(sp.model.particles, b) > 8e-7;
    ASSERT_GT(softening, 0);
    ASSERT_EQ(updated.update(sp.model, tangent, 1e-9, 1000), WoodburySystem::Status::ok);
    // Only the links whose stiffness changed joined, three solves each, no factorisation.
    EXPECT_EQ(updated.changed(), static_cast<std::size_t>(softening));
    EXPECT_EQ(updated.column_solves(), 3 * static_cast<int>(updated.changed()));
    EXPECT_EQ(updated.factorisations(), 1);
    expect_same_solutions(updated, *sp.factorised(tangent), sp);
  }
}

// Damage grown by opening the end by `dz`, committed, and the end closed again: the links are
// softer at the same configuration, so K0's beams stay exact.
void damage_by(Specimen& sp, double dz) {
  sp.open_end(dz);
  sp.evaluate_forces();
  sp.model.commit();
  sp.open_end(-dz);
  sp.evaluate_forces();
}

TEST(WoodburySystem, GrowsWithTheChangesAndAsksForRefactorisationPastItsLimit) {
  Specimen sp;
  sp.evaluate_forces();
  WoodburySystem updated(sp.boundary, direct(), {sp.links});
  updated.refactor(sp.model, 1e-9);
  damage_by(sp, 1.0e-6);  // the links at i = 0 (opened past the onset 8e-7 m)
  ASSERT_EQ(updated.update(sp.model, false, 1e-9, 1000), WoodburySystem::Status::ok);
  const std::size_t first = updated.changed();
  ASSERT_GT(first, 0u);
  expect_same_solutions(updated, *sp.factorised(false), sp);
  damage_by(sp, 2.0e-6);  // i = 0 further, i = 1 now: the set grows, its members are updated
  ASSERT_EQ(updated.update(sp.model, false, 1e-9, 1000), WoodburySystem::Status::ok);
  EXPECT_GT(updated.changed(), first);
  EXPECT_EQ(updated.column_solves(), 3 * static_cast<int>(updated.changed()));
  expect_same_solutions(updated, *sp.factorised(false), sp);
  // A limit at the set's size: nothing joins, refactorisation is asked for; after it the set is
  // empty and the solves are again those of the fresh matrix.
  damage_by(sp, 3.0e-6);  // i = 2 now
  const std::size_t before = updated.changed();
  ASSERT_EQ(updated.update(sp.model, false, 1e-9, before), WoodburySystem::Status::full);
  EXPECT_EQ(updated.changed(), before);
  updated.refactor(sp.model, 1e-9);
  EXPECT_EQ(updated.update(sp.model, false, 1e-9, before), WoodburySystem::Status::ok);
  EXPECT_EQ(updated.changed(), 0u);
  expect_same_solutions(updated, *sp.factorised(false), sp);
}
