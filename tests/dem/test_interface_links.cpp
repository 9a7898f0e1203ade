// Interface links as a bond set (interface_links.hpp): the linearised stiffness against finite
// differences of the forces, balance of forces and moments, rigid translation, the energy each
// link dissipates in pure modes through the set (trial damage and commit), contact after break,
// and checkpoints.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>

#include "dem_test_util.hpp"
#include "sfrc/dem/bonds/interface_links.hpp"
#include "sfrc/dem/model/build.hpp"
#include "sfrc/io/h5.hpp"

using namespace sfrc;
using namespace sfrc::dem;
using namespace sfrc::dem::test;

namespace {

constexpr double kR = 50e-6;

InterfaceLaw test_law(bool contact = true, bool normals_follow = true) {
  InterfaceLaw law;
  CohesiveParameters& c = law.cohesive;
  c.area = 4 * kR * kR;
  c.N = 3e8 * c.area;
  c.S = 2e8 * c.area;
  c.GIc = 300;
  c.GIIc = 600;
  law.contact = contact;
  law.normals_follow = normals_follow;
  return law;
}

// Two particles one above the other (j above i along z, slightly offset) and one link.
Model pair_model(bool contact = true, bool normals_follow = true) {
  Model m;
  const double mass = sphere_mass(kR, 2000);
  m.particles.add(0, 0, 0, kR, mass, 0.4 * mass * kR * kR);
  m.particles.add(0.3 * kR, -0.2 * kR, 1.9 * kR, kR, mass, 0.4 * mass * kR * kR);
  const double kn = 1e15 * test_law().cohesive.area;
  m.bonds.push_back(std::make_unique<InterfaceLinks>(std::vector<std::uint32_t>{0, 1}, std::vector<double>{kn},
                                                     std::vector<double>{0.4 * kn}, V3{0, 0, 1},
                                                     test_law(contact, normals_follow)));
  return m;
}

void displace(Model& m, std::size_t i, V3 du, V3 dtheta) {
  add3(&m.particles.x[3 * i], du);
  store4(&m.particles.q[4 * i], normalised(rotation_quaternion(dtheta) * load4(&m.particles.q[4 * i])));
}

std::vector<double> forces(Model& m) {
  std::vector<double> f(3 * m.size()), t(3 * m.size()), r(6 * m.size());
  m.forces(f.data(), t.data(), nullptr);
  for (std::size_t i = 0; i < m.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      r[6 * i + d] = f[3 * i + d];
      r[6 * i + 3 + d] = t[3 * i + d];
    }
  return r;
}

}  // namespace

namespace {

// The element matrix of the model's link against finite differences of its forces, column by
// column, and against the stiffness product; `make` builds the configuration.
void expect_stiffness_is_the_derivative_of_the_forces(const std::function<Model()>& make) {
  Model m = make();
  const std::vector<double> f0 = forces(m);
  const double h_u = 1e-12, h_t = 1e-8;
  std::vector<double> k144;
  m.bonds[0]->for_each_element(m.particles, [&](std::uint32_t, std::uint32_t, const double* k) { k144.assign(k, k + 144); });
  ASSERT_EQ(k144.size(), 144u);
  for (int col = 0; col < 12; ++col) {
    Model mm = make();
    const std::size_t i = col < 6 ? 0 : 1;
    const int d = col % 6;
    const double h = d < 3 ? h_u : h_t;
    V3 du{0, 0, 0}, dt{0, 0, 0};
    (d < 3 ? (&du.x)[d] : (&dt.x)[d - 3]) = h;
    displace(mm, i, du, dt);
    const std::vector<double> f1 = forces(mm);
    std::vector<double> u(6, 0.0), th(6, 0.0), fp(6, 0.0), mp(6, 0.0);
    (d < 3 ? u : th)[3 * i + d % 3] = 1.0;
    mm.bonds[0]->add_stiffness_product(m.particles, u.data(), th.data(), 1.0, fp.data(), mp.data());
    double scale = 0;
    for (int row = 0; row < 12; ++row) scale = std::max(scale, std::fabs(k144[12 * row + col]));
    for (int row = 0; row < 12; ++row) {
      const std::size_t a = (row < 6 ? 0 : 6) + row % 6;
      const double fd = -(f1[a] - f0[a]) / h;  // K = -df/du
      const double prod = -((row % 6) < 3 ? fp[3 * (row / 6) + row % 3] : mp[3 * (row / 6) + row % 3]);
      EXPECT_NEAR(fd, k144[12 * row + col], 2e-3 * scale) << "row " << row << " col " << col;
      EXPECT_NEAR(prod, k144[12 * row + col], 1e-9 * scale) << "row " << row << " col " << col;
    }
  }
  // Symmetric element matrix.
  for (int r = 0; r < 12; ++r)
    for (int c = 0; c < 12; ++c) EXPECT_NEAR(k144[12 * r + c], k144[12 * c + r], 1e-9 * std::fabs(k144[0]) + 1e-30);
}

// The pair turned rigidly by the rotation vector `phi` about particle 0.
void turn_pair(Model& m, V3 phi) {
  const Q4 q = rotation_quaternion(phi);
  const V3 d0 = load3(&m.particles.x[3]) - load3(&m.particles.x[0]);
  store3(&m.particles.x[3], load3(&m.particles.x[0]) + rotate(q, d0));
  for (std::size_t i = 0; i < 2; ++i) store4(&m.particles.q[4 * i], normalised(q * load4(&m.particles.q[4 * i])));
}

}  // namespace

TEST(InterfaceLinks, StiffnessIsTheDerivativeOfTheForces) {
  expect_stiffness_is_the_derivative_of_the_forces([] {
    Model m = pair_model();
    displace(m, 1, {1e-9, -2e-9, 3e-9}, {1e-5, 2e-5, -1e-5});  // elastic, slightly opened
    return m;
  });
}

// The opening is written with the particles' rotations (u = xj - xi - (Ri + Rj) d0 / 2): a
// finite rigid rotation of the pair opens nothing (the first-order form theta x d0 would open
// it by about |theta|^2 |d0| / 2, here 6e-6 m, three times the failure opening), and the
// stiffness stays the derivative of the forces there, which Newton's convergence needs (the
// first-order form is off by about |theta| / 2 in the rotation columns).
TEST(InterfaceLinks, RigidRotationOpensNothingAndTheStiffnessFollowsIt) {
  const V3 phi{0.2, -0.25, 0.15};  // 0.36 rad
  Model m = pair_model();
  turn_pair(m, phi);
  auto* links = dynamic_cast<InterfaceLinks*>(m.bonds[0].get());
  EXPECT_LT(links->effective_opening(m.particles, 0), 1e-12 * 1.9 * kR);
  EXPECT_LT(max_abs(forces(m)), 1e-12 * 1e15 * test_law().cohesive.area * kR);
  expect_stiffness_is_the_derivative_of_the_forces([&] {
    Model mm = pair_model();
    turn_pair(mm, phi);
    displace(mm, 1, {1e-9, -2e-9, 3e-9}, {1e-5, 2e-5, -1e-5});
    return mm;
  });
}

TEST(InterfaceLinks, ForcesAndMomentsBalanceAndATranslationIsFree) {
  Model m = pair_model();
  for (std::size_t i = 0; i < 2; ++i) displace(m, i, {2e-6, -1e-6, 4e-6}, {0, 0, 0});
  EXPECT_LT(max_abs(forces(m)), 1e-20);
  displace(m, 1, {3e-9, 1e-9, 2e-9}, {2e-4, -1e-4, 3e-4});
  const std::vector<double> r = forces(m);
  ASSERT_GT(max_abs(r), 0);
  V3 F{0, 0, 0}, M{0, 0, 0};
  for (std::size_t i = 0; i < 2; ++i) {
    const V3 f{r[6 * i], r[6 * i + 1], r[6 * i + 2]};
    F += f;
    M += cross(load3(&m.particles.x[3 * i]), f) + V3{r[6 * i + 3], r[6 * i + 4], r[6 * i + 5]};
  }
  EXPECT_LT(norm(F), 1e-12 * max_abs(r));
  EXPECT_LT(norm(M), 1e-12 * max_abs(r) * kR);
}

namespace {
double link_energy(Model& m) {
  std::vector<double> f(3 * m.size()), t(3 * m.size());
  BondEnergy e;
  m.forces(f.data(), t.data(), &e);
  return e.total();
}
}  // namespace

// With the normal turning with the pair, the link's energy E(Un, Us) is a function of the
// configuration alone: its forces and moments must be minus its gradient (central differences)
// also far from the reference, where the particles have turned by 0.5 rad and 0.6 rad (particle
// 1 placed so that the opening u stays elastic), and the normal's turn contributes moments of
// ~1e-3 of the levers' (c = (fn - ks Un) n x u), which the tolerance resolves. The forces and
// moments balance exactly (E is rotation invariant).
TEST(InterfaceLinks, ForcesAndMomentsAreTheGradientOfTheEnergyAfterTheParticlesTurned) {
  auto make = [] {
    Model m = pair_model();
    const Q4 qi = rotation_quaternion({0.3, -0.35, 0.2}), qj = rotation_quaternion({0.36, -0.42, 0.26});
    store4(&m.particles.q[0], qi);
    store4(&m.particles.q[4], qj);
    const V3 d0 = load3(&m.particles.x0[3]) - load3(&m.particles.x0[0]);
    const V3 u{1.2e-7, -0.8e-7, 1.5e-7};  // elastic: below the onset
    store3(&m.particles.x[3], load3(&m.particles.x[0]) + 0.5 * (rotate(qi, d0) + rotate(qj, d0)) + u);
    return m;
  };
  Model m = make();
  const std::vector<double> r = forces(m);
  EXPECT_EQ(static_cast<const InterfaceLinks&>(*m.bonds[0]).damage(0), 0.0);
  const double h_u = 1e-10, h_t = 1e-7;
  double largest_force = 0, largest_moment = 0;
  for (std::size_t i = 0; i < 2; ++i)
    for (int d = 0; d < 3; ++d) {
      largest_force = std::max(largest_force, std::fabs(r[6 * i + d]));
      largest_moment = std::max(largest_moment, std::fabs(r[6 * i + 3 + d]));
    }
  ASSERT_GT(largest_force, 0.1);
  for (std::size_t i = 0; i < 2; ++i)
    for (int d = 0; d < 6; ++d) {
      const double h = d < 3 ? h_u : h_t;
      double e[2];
      for (int side = 0; side < 2; ++side) {
        Model mm = make();
        V3 du{0, 0, 0}, dt{0, 0, 0};
        (d < 3 ? (&du.x)[d] : (&dt.x)[d - 3]) = side ? h : -h;
        displace(mm, i, du, dt);
        e[side] = link_energy(mm);
      }
      const double gradient = -(e[1] - e[0]) / (2 * h);
      EXPECT_NEAR(r[6 * i + d], gradient, 1e-7 * (d < 3 ? largest_force : largest_moment))
          << "particle " << i << " dof " << d;
    }
  V3 F{0, 0, 0}, M{0, 0, 0};
  for (std::size_t i = 0; i < 2; ++i) {
    const V3 f{r[6 * i], r[6 * i + 1], r[6 * i + 2]};
    F += f;
    M += cross(load3(&m.particles.x[3 * i]), f) + V3{r[6 * i + 3], r[6 * i + 4], r[6 * i + 5]};
  }
  EXPECT_LT(norm(F), 1e-12 * largest_force);
  EXPECT_LT(norm(M), 1e-11 * largest_moment);
}

// Objectivity: a link opened in mode I (with a little shear), then turned rigidly by 0.6 rad
// about an axis in its plane, keeps its openings, energy and damage, and its forces and moments
// turn with it. With the normal fixed in space the same opening reads as mostly shear
// (Un falls by cos 0.6 and Us grows by about sin 0.6 of the opening): the option the scenes
// with large rotations (bending) must not use.
TEST(InterfaceLinks, RigidRotationKeepsTheOpeningsOfAnOpenedLinkWhenItsNormalFollows) {
  const V3 phi{0.6, 0, 0};
  const Q4 q = rotation_quaternion(phi);
  for (bool follow : {true, false}) {
    Model m = pair_model(true, follow);
    displace(m, 1, {0.2e-7, 0, 2.5e-7}, {0, 0, 0});  // Un 2.5e-7 (onset 3e-7), Us 2e-8
    const auto& links = static_cast<const InterfaceLinks&>(*m.bonds[0]);
    const std::vector<double> r0 = forces(m);
    const double e0 = link_energy(m);
    const auto before = links.outputs(m.particles);
    turn_pair(m, phi);
    const std::vector<double> r1 = forces(m);
    const auto after = links.outputs(m.particles);
    ASSERT_EQ(before[1].name, "normal_opening");
    ASSERT_EQ(before[2].name, "shear_opening");
    const double un0 = before[1].values[0], us0 = before[2].values[0];
    const double un1 = after[1].values[0], us1 = after[2].values[0];
    if (follow) {
      EXPECT_NEAR(un1, un0, 1e-10 * un0);
      EXPECT_NEAR(us1, us0, 1e-8 * un0);
      EXPECT_NEAR(link_energy(m), e0, 1e-9 * e0);
      EXPECT_EQ(links.damage(0), 0.0);
      const double scale = max_abs(r0);
      for (std::size_t i = 0; i < 2; ++i)
        for (int part = 0; part < 2; ++part) {
          const V3 turned = rotate(q, V3{r0[6 * i + 3 * part], r0[6 * i + 3 * part + 1], r0[6 * i + 3 * part + 2]});
          const V3 got{r1[6 * i + 3 * part], r1[6 * i + 3 * part + 1], r1[6 * i + 3 * part + 2]};
          EXPECT_LT(norm(got - turned), 1e-9 * scale) << "particle " << i << (part ? " moment" : " force");
        }
    } else {
      EXPECT_LT(un1, 0.9 * un0);
      EXPECT_GT(us1, 0.4 * un0);
    }
  }
}

// Drives particle 1 along `dir` from the reference in many steps, committing each, and returns
// the dissipated energy.
double drive(Model& m, V3 dir, double distance, int steps) {
  for (int k = 0; k < steps; ++k) {
    displace(m, 1, (distance / steps) * dir, {0, 0, 0});
    forces(m);
    m.commit();
  }
  return m.dissipated();
}

TEST(InterfaceLinks, PureModesDissipateAGcThroughTheSet) {
  const CohesiveParameters c = test_law().cohesive;
  {
    Model m = pair_model();
    const double e = drive(m, {0, 0, 1}, 1.2 * 2 * c.area * c.GIc / c.N, 20000);
    EXPECT_NEAR(e, c.area * c.GIc, 1e-3 * c.area * c.GIc);
    EXPECT_EQ(m.bonds[0]->intact(), 0u);
  }
  {
    Model m = pair_model();
    const double e = drive(m, {1, 0, 0}, 1.2 * 2 * c.area * c.GIIc / c.S, 20000);
    EXPECT_NEAR(e, c.area * c.GIIc, 1e-3 * c.area * c.GIIc);
  }
}

TEST(InterfaceLinks, BrokenLinkIsAContactOnlyWhereAsked) {
  for (bool contact : {true, false}) {
    Model m = pair_model(contact);
    const CohesiveParameters c = test_law().cohesive;
    drive(m, {0, 0, 1}, 1.5 * 2 * c.area * c.GIc / c.N, 100);
    ASSERT_EQ(static_cast<const InterfaceLinks&>(*m.bonds[0]).damage(0), 1.0);
    // Opened: nothing. Pushed below the reference: a repulsion along +z on the upper particle
    // with contact, nothing without.
    EXPECT_EQ(max_abs(forces(m)), 0.0);
    displace(m, 1, {0, 0, -1.5 * 2 * c.area * c.GIc / c.N - 1e-8}, {0, 0, 0});
    const std::vector<double> r = forces(m);
    if (contact) {
      EXPECT_GT(r[6 + 2], 0.0);
      EXPECT_NEAR(r[6 + 0], 0.0, 1e-12 * r[8]);  // no friction
    } else {
      EXPECT_EQ(max_abs(r), 0.0);
    }
  }
}

TEST(InterfaceLinks, CheckpointRestoresDamageAndDissipation) {
  Model m = pair_model();
  const CohesiveParameters c = test_law().cohesive;
  drive(m, {0, 0, 1}, 0.5 * 2 * c.area * c.GIc / c.N, 200);
  const auto& links = static_cast<const InterfaceLinks&>(*m.bonds[0]);
  ASSERT_GT(links.damage(0), 0.0);
  ASSERT_LT(links.damage(0), 1.0);
  const std::string path = ::testing::TempDir() + "links.h5";
  {
    io::File f = io::File::create(path);
    io::Group g = f.create_group("links");
    m.bonds[0]->save(g);
  }
  Model fresh = pair_model();
  {
    const io::File f = io::File::open_read(path);
    fresh.bonds[0]->load(f.group("links"));
  }
  EXPECT_EQ(static_cast<const InterfaceLinks&>(*fresh.bonds[0]).damage(0), links.damage(0));
  EXPECT_EQ(fresh.dissipated(), m.dissipated());
}

// The tangent for path following (quasi_static link_stiffness: tangent): in mode I softening the
// element stiffness is the derivative of the forces, the bilinear law's softening slope
// -K_n Ucn / (Ume - Ucn) (negative), where the secant is (1 - D) K_n.
TEST(InterfaceLinks, TangentInSofteningIsTheDerivativeOfTheForces) {
  Model m = pair_model();
  auto* links = dynamic_cast<InterfaceLinks*>(m.bonds[0].get());
  const double kn = 1e15 * test_law().cohesive.area, ucn = 3e-7, ume = 2e-6;  // N / Kn, 2 A GIc / N
  displace(m, 1, {0, 0, 7e-7}, {0, 0, 0});
  forces(m);
  m.commit();
  displace(m, 1, {0, 0, 1e-7}, {0, 0, 0});  // loading on: the trial damage grows
  const std::vector<double> f0 = forces(m);
  auto kzz = [&](bool tangent) {
    links->set_tangent(tangent);
    double v = 0;
    links->for_each_element(m.particles, [&](std::uint32_t, std::uint32_t, const double* k) { v = k[12 * 8 + 8]; });
    links->set_tangent(false);
    return v;
  };
  const double tangent = kzz(true), secant = kzz(false);
  Model mm = pair_model();
  displace(mm, 1, {0, 0, 7e-7}, {0, 0, 0});
  forces(mm);
  mm.commit();
  const double h = 1e-12;
  displace(mm, 1, {0, 0, 1e-7 + h}, {0, 0, 0});
  const std::vector<double> f1 = forces(mm);
  const double fd = -(f1[8] - f0[8]) / h;
  EXPECT_NEAR(tangent, fd, 1e-3 * kn);
  EXPECT_NEAR(tangent, -kn * ucn / (ume - ucn), 1e-3 * kn);
  EXPECT_GT(secant, 0.0);
  EXPECT_LT(tangent, 0.0);
  // Effective opening and its linearisation (the crack-tip control's constraint).
  EXPECT_NEAR(links->effective_opening(m.particles, 0), 8e-7, 1e-12);
  EXPECT_NEAR(links->failure_opening(m.particles, 0), ume, 1e-12);
  std::vector<double> u(6, 0.0), th(6, 0.0);
  u[5] = 1e-9;
  EXPECT_NEAR(links->effective_opening_change(m.particles, 0, u.data(), th.data()), 1e-9, 1e-15);
}

// The Newton matrix of the quasi-static solver (LinkMatrixScope: the tangent of a softening link,
// the floor of a broken one) is applied by the stiffness product as the element matrix has it,
// so that GMRES on the product solves with the matrix K0 preconditions; outside the scope both
// are the secant again.
TEST(InterfaceLinks, NewtonMatrixProductIsTheElementMatrixInAndOutOfItsScope) {
  auto element = [](const Model& m) {
    std::vector<double> k144(144, 0.0);
    m.bonds[0]->for_each_element(m.particles, [&](std::uint32_t, std::uint32_t, const double* k) { k144.assign(k, k + 144); });
    return k144;
  };
  auto expect_product_is = [](const Model& m, const std::vector<double>& k144) {
    double scale = 0;
    for (double v : k144) scale = std::max(scale, std::fabs(v));
    ASSERT_GT(scale, 0.0);
    for (int col = 0; col < 12; ++col) {
      std::vector<double> u(6, 0.0), th(6, 0.0), f(6, 0.0), mo(6, 0.0);
      const std::size_t i = col < 6 ? 0 : 1;
      (col % 6 < 3 ? u : th)[3 * i + col % 3] = 1.0;
      m.bonds[0]->add_stiffness_product(m.particles, u.data(), th.data(), -1.0, f.data(), mo.data());  // += K x
      for (int row = 0; row < 12; ++row) {
        const double prod = (row % 6) < 3 ? f[3 * (row / 6) + row % 3] : mo[3 * (row / 6) + row % 3];
        EXPECT_NEAR(prod, k144[12 * row + col], 1e-12 * scale) << "row " << row << " col " << col;
      }
    }
  };
  Model m = pair_model(false);
  auto* links = dynamic_cast<InterfaceLinks*>(m.bonds[0].get());
  std::vector<InterfaceLinks*> sets{links};
  displace(m, 1, {0, 0, 7e-7}, {1e-4, 0, 0});
  forces(m);
  m.commit();
  displace(m, 1, {2e-8, 0, 1e-7}, {0, 0, 0});  // softening on: the tangent differs from the secant
  forces(m);
  const std::vector<double> secant = element(m);
  {
    const LinkMatrixScope scope(sets, true, 1e-9);
    const std::vector<double> tangent = element(m);
    EXPECT_LT(tangent[12 * 8 + 8], 0.0);  // the softening tangent
    expect_product_is(m, tangent);
  }
  expect_product_is(m, secant);
  displace(m, 1, {0, 0, 3e-6}, {0, 0, 0});  // past failure: no stiffness but the matrix floor
  forces(m);
  m.commit();
  forces(m);
  EXPECT_EQ(links->damage(0), 1.0);
  const LinkMatrixScope scope(sets, false, 1e-9);
  const std::vector<double> floor = element(m);
  EXPECT_NEAR(floor[12 * 8 + 8], 1e-9 * 1e15 * test_law().cohesive.area, 1e-12 * 1e15 * test_law().cohesive.area);
  expect_product_is(m, floor);
}

// Dissipation control's constraint (quasi_static.control: dissipation): the energy a trial
// opening would dissipate, and its linearisation, against finite differences on one softening
// link in mode I and in mixed mode; none while the link unloads or has not reached its onset.
TEST(InterfaceLinks, DissipationChangeIsTheDerivativeOfTheTrialDissipation) {
  for (const V3 dir : {V3{0, 0, 1}, V3{0.6, 0, 0.8}}) {
    Model m = pair_model();
    auto* links = dynamic_cast<InterfaceLinks*>(m.bonds[0].get());
    displace(m, 1, 7e-7 * dir, {0, 0, 0});  // softening (mode I onset 3e-7 m, failure 2e-6 m)
    forces(m);
    m.commit();
    EXPECT_EQ(links->trial_dissipation(), 0.0);  // at the committed state
    std::vector<double> u(6, 0.0), th(6, 0.0);
    for (int d = 0; d < 3; ++d) u[3 + d] = (&dir.x)[d];  // opening further along dir, per metre
    const double rate = links->dissipation_change(m.particles, u.data(), th.data());
    ASSERT_GT(rate, 0.0);
    const double h = 1e-10;
    displace(m, 1, h * dir, {0, 0, 0});
    forces(m);
    EXPECT_NEAR(links->trial_dissipation() / h, rate, 1e-3 * rate);
    // Closing instead: elastic unloading, no dissipation, and no rate once inside the surface.
    displace(m, 1, -2 * h * dir, {0, 0, 0});
    forces(m);
    EXPECT_EQ(links->trial_dissipation(), 0.0);
    EXPECT_EQ(links->dissipation_change(m.particles, u.data(), th.data()), 0.0);
  }
  // Below onset: no rate.
  Model m = pair_model();
  auto* links = dynamic_cast<InterfaceLinks*>(m.bonds[0].get());
  displace(m, 1, {0, 0, 1e-7}, {0, 0, 0});
  forces(m);
  std::vector<double> u(6, 0.0), th(6, 0.0);
  u[5] = 1.0;
  EXPECT_EQ(links->dissipation_change(m.particles, u.data(), th.data()), 0.0);
}

// A broken link's contact rounded over |un| < w (interface law contact_smoothing): the normal
// force is K_n un below -w and nothing above w, continuous with its derivative (the Newton
// matrix's stiffness, checked by finite differences), and the stored energy's derivative.
TEST(InterfaceLinks, SmoothedContactIsContinuousAndConservative) {
  InterfaceLaw law = test_law(true);
  law.contact_smoothing = 0.5;
  const double kn = 1e15 * law.cohesive.area, w = 0.5 * law.cohesive.N / kn;
  Model m;
  const double mass = sphere_mass(kR, 2000);
  m.particles.add(0, 0, 0, kR, mass, 0.4 * mass * kR * kR);
  m.particles.add(0, 0, 2 * kR, kR, mass, 0.4 * mass * kR * kR);
  m.bonds.push_back(std::make_unique<InterfaceLinks>(std::vector<std::uint32_t>{0, 1}, std::vector<double>{kn},
                                                     std::vector<double>{0.4 * kn}, V3{0, 0, 1}, law,
                                                     std::vector<std::uint8_t>{1}));
  auto* links = dynamic_cast<InterfaceLinks*>(m.bonds[0].get());
  const double z0 = m.particles.x[5];
  auto at = [&](double un) {  // normal force on particle 1 along z, stiffness kzz, energy
    m.particles.x[5] = z0 + un;
    std::vector<double> f(6), t(6);
    BondEnergy e;
    m.forces(f.data(), t.data(), &e);
    double k = 0;
    links->for_each_element(m.particles, [&](std::uint32_t, std::uint32_t, const double* k144) { k = k144[12 * 8 + 8]; });
    return std::array<double, 3>{f[5], k, e.total()};
  };
  EXPECT_NEAR(at(-2 * w)[0], 2 * w * kn, 1e-9 * w * kn);  // K_n |un| pushing apart below -w
  EXPECT_EQ(at(2 * w)[0], 0.0);                          // nothing open beyond w
  for (const double un : {-1.5 * w, -w, -0.3 * w, 0.0, 0.4 * w, w}) {
    const double h = 1e-6 * w;
    const auto lo = at(un - h), mid = at(un), hi = at(un + h);
    EXPECT_NEAR(-(hi[0] - lo[0]) / (2 * h), mid[1], 1e-5 * kn) << "un / w = " << un / w;       // K = -df/du
    EXPECT_NEAR(-(hi[2] - lo[2]) / (2 * h), mid[0], 1e-5 * kn * w) << "un / w = " << un / w;  // f = -dE/du
  }
}

TEST(InterfaceLinks, FibreSurfaceSplitLeavesBeamsToAParticleBondedOnlyAcrossIt) {
  // A row of four touching particles, glass - glass - matrix - matrix, and a lone glass particle
  // bonded only to the last matrix one: the fibre/matrix bond of the row becomes a link; the lone
  // particle's bond stays a beam (held by one link it would turn freely about the link's axis).
  Specimen s;
  const double r = 1e-4;
  s.position = {0, 0, 0, 2 * r, 0, 0, 4 * r, 0, 0, 6 * r, 0, 0, 6 * r, 2 * r, 0};
  s.radius.assign(5, r);
  s.phase = {1, 1, 0, 0, 1};
  s.pairs = {0, 1, 1, 2, 2, 3, 3, 4};
  s.kind = {1, 2, 0, 2};
  s.has_phases = true;
  s.box.size = {8 * r, 3 * r, r};
  BuildOptions o;
  o.sort = false;
  o.split_kind = 2;
  BuildReport report;
  const std::vector<BeamLaw> laws(3, BeamLaw{1e9, 0.5});
  const Model m = build_model(s, laws, {1000, 2000}, o, &report);
  ASSERT_EQ(report.split_source.size(), 1u);
  EXPECT_EQ(report.split_source[0], 1u);
  EXPECT_EQ(report.split_pairs, (std::vector<std::uint32_t>{1, 2}));
  EXPECT_EQ(report.bonds, 3u);  // fibre beam, matrix beam, the lone particle's interface beam
  EXPECT_EQ(m.particles.size(), 5u);
}

TEST(InterfaceLinks, OnsetModeMixIsTheModeIIShareOfTheStoredEnergyWhenDamageBegins) {
  // Opened along n past onset: mode II share 0; slid in the plane: 1; a mixed path at
  // un = us: K_s / (K_n + K_s) = 0.4 / 1.4. Undamaged links report none (NaN), and a later step
  // in another mode does not change a recorded onset.
  const CohesiveParameters c = test_law().cohesive;
  const double kn = 1e15 * c.area, ucn = c.N / kn, ucs = c.S / (0.4 * kn);
  auto onset_share = [&](V3 du) {
    Model m = pair_model();
    auto& links = dynamic_cast<InterfaceLinks&>(*m.bonds[0]);
    EXPECT_TRUE(std::isnan(links.onset_mode_ii_share(0)));
    displace(m, 1, du, {0, 0, 0});
    forces(m);
    m.commit();
    const double share = links.onset_mode_ii_share(0);
    displace(m, 1, {0, 0, 3 * ucn}, {0, 0, 0});
    forces(m);
    m.commit();
    EXPECT_EQ(links.onset_mode_ii_share(0), share);
    return share;
  };
  EXPECT_NEAR(onset_share({0, 0, 1.5 * ucn}), 0.0, 1e-12);
  EXPECT_NEAR(onset_share({1.5 * ucs, 0, 0}), 1.0, 1e-12);
  EXPECT_NEAR(onset_share({1.5 * ucn, 0, 1.5 * ucn}), 0.4 / 1.4, 1e-9);
}

// Damage advanced between balances (quasi_static.damage: staggered). At G_c = 10 J/m^2 the
// pair's link is brittle (2 A G_Ic / N = 6.7e-8 m below the onset opening N / K_n = 3e-7 m).
// Held, it carries K_n u past its onset and keeps no trial damage; advance_held_damage() then
// breaks it once, dissipating its onset energy N^2 / (2 K_n) as the law does when it is not
// held. A softening link (G_c = 300 J/m^2) held past onset takes the law's damage and
// dissipation when its growth exceeds the step asked for, and not below it.
TEST(InterfaceLinks, HeldDamageWaitsForTheBalanceAndThenFollowsTheLaw) {
  auto link_pair = [](double G_c) {
    Model m = pair_model();
    InterfaceLaw law = test_law();
    law.cohesive.GIc = law.cohesive.GIIc = G_c;
    const double kn = 1e15 * law.cohesive.area;
    m.bonds[0] = std::make_unique<InterfaceLinks>(std::vector<std::uint32_t>{0, 1}, std::vector<double>{kn},
                                                  std::vector<double>{0.4 * kn}, V3{0, 0, 1}, law);
    return m;
  };
  const CohesiveParameters c = test_law().cohesive;
  const double kn = 1e15 * c.area, ucn = c.N / kn;
  {
    Model m = link_pair(10.0);
    auto& links = dynamic_cast<InterfaceLinks&>(*m.bonds[0]);
    links.set_damage_hold(true);
    displace(m, 1, {0, 0, 0.99 * ucn}, {0, 0, 0});
    forces(m);
    EXPECT_EQ(links.advance_held_damage(m.particles, 0.0), 0u);  // below onset
    displace(m, 1, {0, 0, 0.03 * ucn}, {0, 0, 0});
    const std::vector<double> r = forces(m);
    EXPECT_NEAR(r[6 + 2], -kn * 1.02 * ucn, 1e-9 * kn * ucn);  // elastic past onset, held
    EXPECT_EQ(links.damage(0), 0.0);
    EXPECT_EQ(links.trial_dissipation(), 0.0);
    EXPECT_EQ(links.advance_held_damage(m.particles, 0.5), 1u);  // a break passes any step
    EXPECT_EQ(links.damage(0), 1.0);
    EXPECT_NEAR(m.dissipated(), c.N * c.N / (2 * kn), 1e-12 * c.N * c.N / kn);
    EXPECT_EQ(links.onset_mode_ii_share(0), 0.0);
    EXPECT_EQ(links.advance_held_damage(m.particles, 0.0), 0u);  // broken once
    // Not held: the same opening breaks it in the trial step, with the same dissipation.
    Model free = link_pair(10.0);
    displace(free, 1, {0, 0, 1.02 * ucn}, {0, 0, 0});
    forces(free);
    free.commit();
    EXPECT_EQ(dynamic_cast<InterfaceLinks&>(*free.bonds[0]).damage(0), 1.0);
    EXPECT_NEAR(free.dissipated(), m.dissipated(), 1e-12 * m.dissipated());
  }
  {
    Model m = link_pair(300.0);  // softening: failure opening 2e-6 m, past the onset
    auto& links = dynamic_cast<InterfaceLinks&>(*m.bonds[0]);
    links.set_damage_hold(true);
    displace(m, 1, {0, 0, 1.5 * ucn}, {0, 0, 0});
    forces(m);
    EXPECT_EQ(links.trial_dissipation(), 0.0);
    Model free = link_pair(300.0);
    displace(free, 1, {0, 0, 1.5 * ucn}, {0, 0, 0});
    forces(free);
    const auto& free_links = dynamic_cast<InterfaceLinks&>(*free.bonds[0]);
    const double law_dissipation = free_links.trial_dissipation();
    ASSERT_GT(law_dissipation, 0.0);
    EXPECT_EQ(links.advance_held_damage(m.particles, 0.99), 0u);  // grows by less than that
    EXPECT_EQ(links.advance_held_damage(m.particles, 1e-3), 1u);
    free.commit();
    EXPECT_EQ(links.damage(0), free_links.damage(0));
    EXPECT_GT(links.damage(0), 0.0);
    EXPECT_LT(links.damage(0), 1.0);
    EXPECT_NEAR(m.dissipated(), law_dissipation, 1e-12 * law_dissipation);
  }
}
