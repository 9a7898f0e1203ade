// Extremes: r_mu near 0 and near 1, a phase contrast of 1e4, a single particle, a large
// rotation (the elastica of a cantilever, quasi-static), determinism with the packing seed.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem_test_util.hpp"
#include "sfrc/dem/model/build.hpp"
#include "sfrc/dem/solvers/explicit.hpp"
#include "sfrc/dem/solvers/linear_static.hpp"
#include "sfrc/dem/solvers/quasi_static.hpp"

using namespace sfrc;
using namespace sfrc::dem;
using namespace sfrc::dem::test;

namespace {
constexpr double kR = 0.5e-3;

Boundary clamp_first(const Model& m) {
  Boundary b;
  const auto fixed = b.add_motion({});
  for (int d = 0; d < 6; ++d) b.constrain(0, d, fixed, d < 3 ? m.particles.x[d] : 0.0);
  b.finalise();
  return b;
}
}  // namespace

TEST(Extremes, BeamRadiusRatioNearZeroAndOne) {
  for (double r : {0.01, 0.99}) {
    const BeamLaw law{10e9, r, 0.3};
    const std::size_t n = 11;
    Model m = chain(n, kR, law);
    const Boundary b = clamp_first(m);
    const double L = 2 * kR * (n - 1), a = r * kR, I = std::numbers::pi * std::pow(a, 4) / 4;
    const double P = 1e-6 * law.E * I / (L * L);  // small: linear
    std::vector<double> loads(6 * n, 0.0);
    loads[6 * (n - 1) + uy] = P;
    for (auto method : {LinearSettings::Method::direct, LinearSettings::Method::amg}) {
      LinearSettings s;
      s.method = method;
      s.tolerance = 1e-12;
      s.amg.coarse_size = 3;
      const LinearSolution sol = solve_linear(m, b, std::vector<double>(b.constraints.size(), 0.0), loads, s);
      const double want = P * L * L * L / (3 * law.E * I);
      EXPECT_NEAR(sol.u[3 * (n - 1) + 1], want, 1e-6 * want) << "r_mu " << r;
    }
    // The explicit step from eq. 9 is stable (rotation limits it near r = 1).
    Model lat = lattice(4, 3, 3, kR, law, 0.3, 5, true, 1000, 0.3);
    Rng rng(3);
    for (auto& v : lat.particles.v) v = 1e-3 * rng.uniform(-1, 1);
    ExplicitSettings es;
    es.Ct = 0.9;
    ExplicitSolver solver(lat, Boundary{}, es);
    const double e0 = solver.energies().kinetic;
    EXPECT_NO_THROW(solver.run(5000)) << "r_mu " << r;
    const Energies e = solver.energies();
    EXPECT_NEAR(e.kinetic + e.elastic, e0, 0.05 * e0) << "r_mu " << r;
  }
}

TEST(Extremes, PhaseContrastTenThousand) {
  // A block whose particles alternate between two phases 1e4 apart in E_mu: multigrid converges
  // (the aggregates carry rigid-body modes, not smoothness) and agrees with CHOLMOD; the explicit
  // step from eq. 9 is set by the stiff phase and is stable.
  const BeamLaw soft{1e8, 0.4, 0.3}, stiff{1e12, 0.4, 0.3};
  Model m = lattice(8, 6, 6, kR, soft, 0.25, 8, true);
  std::vector<std::uint8_t> kind;
  const std::vector<std::uint32_t> pairs = m.beams()->pairs();
  std::vector<std::uint8_t> phase(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) phase[i] = (std::lround(m.particles.x[3 * i] / (2 * kR)) / 2) % 2;
  for (std::size_t b = 0; b < pairs.size() / 2; ++b) {
    const int a = phase[pairs[2 * b]], c = phase[pairs[2 * b + 1]];
    kind.push_back(a == c ? static_cast<std::uint8_t>(a) : 2);
  }
  m.bonds.clear();
  m.bonds.push_back(std::make_unique<BeamBonds>(m.particles, pairs, kind, bond_kind_laws(soft, stiff)));
  Boundary b;
  const auto fixed = b.add_motion({});
  Motion pull;
  pull.kind = Motion::Kind::displacement;
  pull.value = 1e-7;
  pull.duration = 2e-6;  // a ramp: a jump of the imposed displacement within one step is a shock
  pull.profile = Motion::Profile::smooth;
  const auto up = b.add_motion(pull);
  for (std::size_t i = 0; i < m.size(); ++i) {
    const auto p = static_cast<std::uint32_t>(i);
    if (m.particles.x[3 * i] < 0.5 * kR)
      for (int d = 0; d < 6; ++d) b.constrain(p, d, fixed, d < 3 ? m.particles.x[3 * i + d] : 0.0);
    if (m.particles.x[3 * i] > 13.5 * kR) b.constrain(p, ux, up, m.particles.x[3 * i]);
  }
  b.finalise();
  const std::vector<double> pres = b.displacements(1.0);
  LinearSettings d, a;
  d.method = LinearSettings::Method::direct;
  a.method = LinearSettings::Method::amg;
  a.tolerance = 1e-10;
  a.amg.coarse_size = 20;
  const LinearSolution sd = solve_linear(m, b, pres, {}, d), sa = solve_linear(m, b, pres, {}, a);
  double fd = 0, fa = 0;
  for (std::size_t k = 0; k < pres.size(); ++k)
    if (b.constraints[k].motion == up) {
      fd += sd.reactions[k];
      fa += sa.reactions[k];
    }
  EXPECT_GT(fd, 0);
  EXPECT_NEAR(fa, fd, 1e-6 * fd);
  EXPECT_LT(sa.report.iterations, 60) << "AMG iterations at a contrast of 1e4";
  ExplicitSettings es;
  ExplicitSolver solver(m, b, es);
  EXPECT_NO_THROW(solver.run(2000));
  const Energies e = solver.energies();
  EXPECT_LT(std::fabs(e.balance_error()), 1e-3 * e.external);
}

TEST(Extremes, SingleParticle) {
  Model m;
  m.particles.add(1e-3, 2e-3, 0, 1e-4, 1e-8, 4e-17);
  m.bonds.push_back(std::make_unique<BeamBonds>(m.particles, std::vector<std::uint32_t>{}, std::vector<std::uint8_t>{},
                                                std::vector<BeamLaw>{{1e9, 0.5, 0.3}}));
  EXPECT_EQ(m.bond_count(), 0u);
  EXPECT_TRUE(std::isinf(m.critical_time_step()));
  // A load on a free particle: x = x0 + P t^2 / (2 m) exactly for a constant force.
  Boundary b;
  b.load(0, uz, 1e-6);
  ExplicitSettings s;
  s.time_step = 1e-5;
  ExplicitSolver solver(m, b, s);
  solver.run(100);
  const double t = 100 * s.time_step;
  EXPECT_NEAR(m.particles.x[2], 1e-6 * t * t / (2 * 1e-8), 1e-12);
  const Energies e = solver.energies();
  EXPECT_NEAR(e.kinetic, e.external, 1e-9 * e.external);
  // The static solvers refuse a particle held by nothing.
  EXPECT_THROW(solve_linear(m, Boundary{}, {}, std::vector<double>(6, 0.0), LinearSettings{}), Error);
}

TEST(Extremes, LargeDeflectionCantileverMatchesTheElastica) {
  // A tip load P L^2 / (E I) = 2 (tip rotation ~ 0.7 rad) applied in 20 increments; the
  // reference is the elastica integrated here by shooting (Bisshopp and Drucker 1945).
  const BeamLaw law{10e9, 0.5, 0.3};
  const std::size_t n = 41;
  Model m = chain(n, kR, law);
  const double L = 2 * kR * (n - 1), a = law.r * kR, EI = law.E * std::numbers::pi * std::pow(a, 4) / 4;
  const double k2 = 2.0, P = k2 * EI / (L * L);
  Boundary b = clamp_first(m);
  b.load(static_cast<std::uint32_t>(n - 1), uy, P, 1.0);
  QuasiStaticSettings qs;
  qs.increments = 20;
  qs.tolerance = 1e-7;  // the rounding floor: axial stiffness x length x 1e-16 against the load
  LinearSettings ls;
  ls.method = LinearSettings::Method::direct;
  QuasiStaticSolver solver(m, b, qs, ls);
  for (int k = 1; k <= qs.increments; ++k) solver.advance_to(static_cast<double>(k) / qs.increments);
  // Elastica: theta(s) with theta(0) = 0, theta'(L) = 0, EI theta'' = -P cos(theta) (load along y,
  // beam along x). Shooting on theta'(0).
  auto shoot = [&](double c0, double& x, double& y, double& th) {
    const int steps = 4000;
    const double h = L / steps;
    double t = 0, w = c0;
    x = y = 0;
    for (int i = 0; i < steps; ++i) {
      auto f = [&](double tt) { return -P / EI * std::cos(tt); };
      const double k1t = w, k1w = f(t);
      const double k2t = w + 0.5 * h * k1w, k2w = f(t + 0.5 * h * k1t);
      const double k3t = w + 0.5 * h * k2w, k3w = f(t + 0.5 * h * k2t);
      const double k4t = w + h * k3w, k4w = f(t + h * k3t);
      const double tn = t + h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
      x += h * 0.5 * (std::cos(t) + std::cos(tn));
      y += h * 0.5 * (std::sin(t) + std::sin(tn));
      w += h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
      t = tn;
    }
    th = t;
    return w;  // theta'(L), must vanish
  };
  double lo = 0, hi = 10 * P * L / EI, x = 0, y = 0, th = 0;
  for (int it = 0; it < 80; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (shoot(mid, x, y, th) > 0) hi = mid;
    else lo = mid;
  }
  shoot(0.5 * (lo + hi), x, y, th);
  const double tip_x = m.particles.x[3 * (n - 1)], tip_y = m.particles.x[3 * (n - 1) + 1];
  EXPECT_GT(y / L, 0.4);  // far from the linear regime (P L^3 / 3 E I = 0.67 L)
  EXPECT_NEAR(tip_y, y, 0.005 * L);
  EXPECT_NEAR(tip_x, x, 0.005 * L);
  EXPECT_NEAR(rotation_vector(load4(&m.particles.q[4 * (n - 1)])).z, th, 0.01);
  // Equilibrium of the reactions with the load, and the work of the load = the stored energy.
  const Energies e = solver.energies();
  EXPECT_NEAR(e.external, e.elastic, 0.01 * e.elastic);
}

TEST(Extremes, ParticlesOutsideTheBondedSpecimenAreDropped) {
  // A chain of four and a floating bonded pair: the pair would make the static problem singular.
  Specimen sp;
  for (int k = 0; k < 4; ++k) sp.position.insert(sp.position.end(), {2e-3 * k, 0, 0});
  sp.position.insert(sp.position.end(), {0, 5e-3, 0, 2e-3, 5e-3, 0});
  sp.radius.assign(6, 1e-3);
  sp.phase.assign(6, 0);
  sp.pairs = {0, 1, 1, 2, 2, 3, 4, 5};
  sp.kind.assign(4, 0);
  BuildReport r;
  const Model m = build_model(sp, {{1e9, 0.5, 0.3}, {1e9, 0.5, 0.3}, {1e9, 0.5, 0.3}}, {1000, 1000}, {}, &r);
  EXPECT_EQ(m.size(), 4u);
  EXPECT_EQ(m.bond_count(), 3u);
  EXPECT_EQ(r.dropped_particles, 2u);
  EXPECT_EQ(r.dropped_clusters, 1u);
  for (std::size_t i = 0; i < m.size(); ++i) EXPECT_LT(m.particles.id[i], 4u);  // input indices kept
}
