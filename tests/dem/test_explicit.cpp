// The explicit solver: conservation laws (momentum without boundary forces, energy without
// damping, the energy balance with boundary work and damping), the stability limit with and
// without damping (1 % below runs, 1 % above blows up and is refused), the exact rotation
// update, a weak bond broken at its first loading acting as no bond, determinism, and the
// static limit of a slowly loaded cantilever; the MMB lever, explicit and quasi-static.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem_test_util.hpp"
#include "sfrc/dem/solvers/explicit.hpp"
#include "sfrc/dem/solvers/linear_static.hpp"
#include "sfrc/dem/solvers/quasi_static.hpp"

using namespace sfrc;
using namespace sfrc::dem;
using namespace sfrc::dem::test;

namespace {

const BeamLaw kLaw{10e9, 0.5, 0.3};
constexpr double kR = 0.5e-3;

void random_velocities(Particles& p, double v, double w, std::uint64_t seed) {
  Rng rng(seed);
  for (auto& x : p.v) x = v * rng.uniform(-1, 1);
  for (auto& x : p.w) x = w * rng.uniform(-1, 1);
}

double mechanical_energy(ExplicitSolver& s) {
  const Energies e = s.energies();
  return e.kinetic + e.elastic;
}

}  // namespace

TEST(Explicit, MomentumIsConservedWithoutBoundaryForces) {
  Model m = lattice(4, 3, 3, kR, kLaw, 0.3, 2, true, 1000, 0.2);
  random_velocities(m.particles, 1.0, 1e3, 4);
  const Momentum p0 = momentum(m.particles);
  ExplicitSettings s;
  ExplicitSolver solver(m, Boundary{}, s);
  solver.run(3000);
  const Momentum p1 = momentum(m.particles);
  double pscale = 0, lscale = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    pscale += m.particles.mass[i] * 1.0;
    lscale += m.particles.mass[i] * 1.0 * 4e-3;
  }
  EXPECT_LT(norm(p1.linear - p0.linear), 1e-13 * pscale);
  EXPECT_LT(norm(p1.angular - p0.angular), 1e-13 * lscale);
  // The motion is not trivial: the particles moved and the bonds were loaded.
  EXPECT_GT(solver.energies().elastic, 0.1 * mechanical_energy(solver));
}

// With the plain beams and with the volumetric term (b = -0.5, beam.hpp): its energy is conserved
// as the beams' is, with no larger an error at the same time step.
TEST(Explicit, EnergyIsConservedWithoutDampingToSecondOrder) {
  BeamLaw volumetric = kLaw;
  volumetric.volumetric = -0.5;
  double largest[2] = {0, 0};
  for (const BeamLaw& law : {kLaw, volumetric}) {
    SCOPED_TRACE(law.volumetric);
    double fluctuation[2];
    for (int k = 0; k < 2; ++k) {
      Model m = lattice(4, 3, 3, kR, law, 0.3, 2, true, 1000, 0.2);
      random_velocities(m.particles, 1.0, 1e3, 4);
      ExplicitSettings s;
      s.Ct = k == 0 ? 0.2 : 0.1;
      ExplicitSolver solver(m, Boundary{}, s);
      const double e0 = mechanical_energy(solver);
      const std::uint64_t steps = k == 0 ? 4000 : 8000;  // the same physical time
      double worst = 0, early = 0, late = 0;
      for (std::uint64_t n = 1; n <= steps; ++n) {
        solver.step();
        const double e = mechanical_energy(solver);
        worst = std::max(worst, std::fabs(e - e0) / e0);
        if (n <= steps / 10) early += e;
        if (n > steps - steps / 10) late += e;
      }
      fluctuation[k] = worst;
      EXPECT_LT(worst, 5e-3);
      EXPECT_LT(std::fabs(late - early) / early, 1e-3) << "energy drift";
      const Energies e = solver.energies();
      EXPECT_LT(std::fabs(e.balance_error()), 5e-3 * e0);
    }
    // Velocity-Verlet: half the time step, a quarter of the energy error.
    EXPECT_NEAR(fluctuation[0] / fluctuation[1], 4.0, 1.0);
    largest[law.volumetric != 0] = fluctuation[0];
  }
  EXPECT_LE(largest[1], largest[0]) << "the term's energy error at the same time step";
}

TEST(Explicit, EnergyBalanceClosesWithBoundaryWorkAndDamping) {
  for (int variant = 0; variant < 4; ++variant) {
    Model m = lattice(3, 3, 6, kR, kLaw, 0.2, 3, true, 1000, 0.2);
    ExplicitSettings s;
    s.Ct = 0.3;
    s.beta = variant == 1 ? 4.0 : 0.0;  // stiffness-proportional (eq. 10)
    s.alpha = variant == 2 ? 2e4 : 0.0;  // mass-proportional
    s.local_damping = variant == 3 ? 0.3 : 0.0;  // Cundall's local damping
    Boundary b = pull(m, 1e-3 * 10 * kR, 2e-5, 0.5 * kR);
    ExplicitSolver solver(m, b, s);
    const std::uint64_t steps = static_cast<std::uint64_t>(4e-5 / solver.dt());
    solver.run(steps);
    const Energies e = solver.energies();
    ASSERT_GT(e.external, 0);
    EXPECT_LT(std::fabs(e.balance_error()), 2e-3 * e.external) << "variant " << variant;
    if (variant > 0) {
      EXPECT_GT(e.damped, 1e-3 * e.external) << "variant " << variant;
    } else {
      EXPECT_EQ(e.damped, 0.0);
    }
    EXPECT_GT(e.elastic, 0.1 * e.external);
  }
}

// explicit.hpp: with elastic bonds the damping force beta_K K v_{n+1/2} is taken as beta_K (f_{n+1}
// - f_n) / dt. For a constant K the two are one force; the beams' co-rotation adds the geometric
// stiffness, of the order of the strain (1e-3 here). A pulled block shaken by random velocities,
// run both ways.
TEST(Explicit, StiffnessDampingFromTheForceRateIsTheStiffnessProduct) {
  double damped[2], external[2];
  std::vector<double> x[2];
  for (int way = 0; way < 2; ++way) {
    Model m = lattice(3, 3, 6, kR, kLaw, 0.2, 3, true, 1000, 0.2);
    random_velocities(m.particles, 0.3, 3e2, 7);
    ExplicitSettings s;
    s.beta = 4.0;
    s.stiffness_damping = way == 0 ? StiffnessDamping::product : StiffnessDamping::automatic;
    Boundary b = pull(m, 1e-3 * 10 * kR, 2e-5, 0.5 * kR);
    ExplicitSolver solver(m, b, s);
    EXPECT_EQ(solver.stability().force_rate_damping, way == 1);
    solver.run(static_cast<std::uint64_t>(4e-5 / solver.dt()));
    const Energies e = solver.energies();
    EXPECT_LT(std::fabs(e.balance_error()), 2e-3 * e.external) << way;
    damped[way] = e.damped;
    external[way] = e.external;
    x[way].resize(m.particles.x.size());
    for (std::size_t k = 0; k < x[way].size(); ++k) x[way][k] = m.particles.x[k] - m.particles.x0[k];
  }
  ASSERT_GT(damped[0], 0.05 * external[0]) << "the damping must matter for the comparison to mean something";
  EXPECT_NEAR(damped[1] / damped[0], 1.0, 1e-3);
  EXPECT_NEAR(external[1] / external[0], 1.0, 1e-4);
  double largest = 0, gap = 0;
  for (std::size_t k = 0; k < x[0].size(); ++k) {
    largest = std::max(largest, std::fabs(x[0][k]));
    gap = std::max(gap, std::fabs(x[1][k] - x[0][k]));
  }
  EXPECT_LT(gap, 5e-4 * largest);
}

// The force rate of a law with damage, breaking or contact is not its stiffness product: asked
// for, it is refused; by default the product is used.
TEST(Explicit, ForceRateDampingIsRefusedWhereBondsCanBreak) {
  BeamLaw breakable = kLaw;
  breakable.strength = 1e9;
  Model m = lattice(3, 3, 4, kR, breakable, 0.2, 3, true, 1000, 0.2);
  ExplicitSettings s;
  s.beta = 2.0;
  s.stiffness_damping = StiffnessDamping::force_rate;
  try {
    ExplicitSolver solver(m, Boundary{}, s);
    FAIL() << "took the force rate of breakable beams";
  } catch (const Error& e) {
    EXPECT_EQ(e.context().field, "explicit.stiffness_damping");
    EXPECT_EQ(e.context().value, "rate");
  }
  s.stiffness_damping = StiffnessDamping::automatic;
  ExplicitSolver solver(m, Boundary{}, s);
  EXPECT_FALSE(solver.stability().force_rate_damping);
}

TEST(Explicit, PointLoadWorkEntersTheBalance) {
  Model m = chain(8, kR, kLaw);
  Boundary b;
  const auto fixed = b.add_motion({});
  for (int d = 0; d < 6; ++d) b.constrain(0, d, fixed, m.particles.x[d % 3]);
  b.load(7, uy, 1e-2, 1e-5);
  b.load(7, rx, 1e-5, 1e-5);
  ExplicitSettings s;
  s.beta = 2;
  ExplicitSolver solver(m, b, s);
  solver.run(static_cast<std::uint64_t>(3e-5 / solver.dt()));
  const Energies e = solver.energies();
  ASSERT_GT(e.external, 0);
  EXPECT_LT(std::fabs(e.balance_error()), 2e-3 * e.external);
}

namespace {
// Runs `steps` steps at dt = factor * limit and reports whether it blew up.
bool blows_up(double factor, double beta, double alpha, std::uint64_t steps) {
  Model m = lattice(3, 2, 2, kR, kLaw, 0.3, 5, true, 1000, 0.2);
  random_velocities(m.particles, 1e-3, 1.0, 9);
  ExplicitSettings probe;
  probe.beta = beta;
  probe.alpha = alpha;
  probe.allow_unstable = true;
  const double limit = ExplicitSolver(m, Boundary{}, probe).stability().dt_limit;
  ExplicitSettings s = probe;
  s.time_step = factor * limit;
  s.check_interval = 10;
  ExplicitSolver solver(m, Boundary{}, s);
  try {
    solver.run(steps);
  } catch (const BlowUp&) {
    return true;
  }
  return false;
}
}  // namespace

TEST(Explicit, OnePercentBelowTheLimitIsStableAndOnePercentAboveBlowsUp) {
  for (const auto& [beta, alpha] : {std::pair{0.0, 0.0}, std::pair{3.0, 0.0}, std::pair{15.0, 0.0}, std::pair{0.0, 3e4}}) {
    EXPECT_FALSE(blows_up(0.99, beta, alpha, 20000)) << "beta " << beta << " alpha " << alpha;
    EXPECT_TRUE(blows_up(1.01, beta, alpha, 20000)) << "beta " << beta << " alpha " << alpha;
  }
}

TEST(Explicit, TimeStepAboveTheLimitIsRefused) {
  Model m = lattice(3, 2, 2, kR, kLaw, 0.3, 5, true);
  ExplicitSettings probe;
  const double limit = ExplicitSolver(m, Boundary{}, probe).stability().dt_limit;
  ExplicitSettings s;
  s.time_step = 1.01 * limit;
  try {
    ExplicitSolver solver(m, Boundary{}, s);
    FAIL() << "accepted a time step above the limit";
  } catch (const Error& e) {
    EXPECT_EQ(e.context().field, "explicit.time_step");
    EXPECT_NE(std::string(e.what()).find("stability limit"), std::string::npos) << e.what();
    EXPECT_NE(e.context().allowed.find("(0, "), std::string::npos);
  }
  s.time_step = 0.99 * limit;
  EXPECT_NO_THROW(ExplicitSolver(m, Boundary{}, s));
  // Ct too large for eq. 9: refused naming Ct.
  ExplicitSettings c;
  c.Ct = 5.0;
  try {
    ExplicitSolver solver(m, Boundary{}, c);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.context().field, "explicit.Ct");
  }
}

TEST(Explicit, Equation9BoundIsBelowTheTrueLimitAndEquation10WithinBelytschko) {
  for (double r : {0.05, 0.3, 0.6, 1.0}) {
    Model m = lattice(4, 4, 3, kR, BeamLaw{10e9, r, 0.3}, 0.3, 2, true, 1000, 0.3);
    ExplicitSettings s;
    ExplicitSolver solver(m, Boundary{}, s);
    const Stability& st = solver.stability();
    // The block-Gershgorin sums bound omega_max: dt_crit (eq. 9) <= 2 / omega_max.
    EXPECT_LE(st.dt_critical, 2.0 / st.omega_max * (1 + 1e-9)) << "r_mu " << r;
    EXPECT_GT(st.dt_critical, 0.2 * 2.0 / st.omega_max) << "r_mu " << r << ": a useless bound";
  }
  // eq. 10 against Belytschko with xi = beta / 2 at 2 / dt_crit: dt/beta exceeds the bound by
  // less than 1 % at beta = 15, and the paper's Ct = 0.3 keeps every beta below it.
  for (double beta : {1.0, 1.5, 2.0, 5.0, 15.0, 100.0}) {
    const double bound = damped_stability_limit(2.0, beta / 2);  // in units of dt_crit
    EXPECT_LT(0.3 / std::max(beta, 1.0), bound) << beta;
    if (beta >= 15) {
      EXPECT_LT(1.0 / beta / bound, 1.01);
    }
  }
  EXPECT_GT(1.0 / 2.0 / damped_stability_limit(2.0, 1.0), 1.2);  // beta = 2: eq. 10 alone is unsafe
}

TEST(Explicit, FreeParticleRotatesExactly) {
  Model m;
  m.particles.add(0, 0, 0, 1e-3, 1e-6, 4e-13);
  const V3 v{1.0, -2.0, 0.5}, w{3e4, -1e4, 2e4};
  store3(&m.particles.v[0], v);
  store3(&m.particles.w[0], w);
  ExplicitSettings s;
  s.time_step = 1e-5;  // |w| dt = 0.37 rad per step: a first-order update would be far off
  ExplicitSolver solver(m, Boundary{}, s);
  const int steps = 1000;
  solver.run(steps);
  const double t = steps * s.time_step;
  const Q4 want = rotation_quaternion(t * w);
  const Q4 got = load4(&m.particles.q[0]);
  const double sign = got.w * want.w + dot(got.vec(), want.vec()) < 0 ? -1 : 1;
  EXPECT_NEAR(sign * got.w, want.w, 1e-11);
  EXPECT_NEAR(sign * got.x, want.x, 1e-11);
  EXPECT_NEAR(sign * got.y, want.y, 1e-11);
  EXPECT_NEAR(sign * got.z, want.z, 1e-11);
  EXPECT_NEAR(m.particles.x[0], v.x * t, 1e-14);
  EXPECT_NEAR(m.particles.x[1], v.y * t, 1e-14);
  // Without bonds there is no critical time step: it must be given.
  ExplicitSettings none;
  EXPECT_THROW(ExplicitSolver(m, Boundary{}, none), Error);
}

TEST(Explicit, WeakBondBrokenAtFirstLoadingActsAsNoBond) {
  auto make = [](bool weak_bond) {
    Model m = lattice(3, 3, 4, kR, kLaw, 0.2, 7, false);
    // A weak diagonal bond from the pulled top layer (particle 31) to the layer below (18).
    std::vector<std::uint32_t> pairs = m.beams()->pairs();
    std::vector<std::uint8_t> kind(pairs.size() / 2, 0);
    if (weak_bond) {
      pairs.insert(pairs.end(), {18, 31});
      kind.push_back(1);
    }
    BeamLaw weak = kLaw;
    weak.strength = 1e-3;  // Pa: breaks as soon as it carries anything
    m.bonds.clear();
    m.bonds.push_back(std::make_unique<BeamBonds>(m.particles, pairs, kind, std::vector<BeamLaw>{kLaw, weak}));
    return m;
  };
  Model a = make(true), b = make(false);
  ExplicitSettings s;
  s.time_step = 0.2 * b.critical_time_step();
  ExplicitSolver sa(a, pull(a, 1e-6, 1e-5, 0.5 * kR), s), sb(b, pull(b, 1e-6, 1e-5, 0.5 * kR), s);
  EXPECT_EQ(a.beams()->intact(), b.beams()->intact() + 1);
  sa.step();
  sb.step();
  EXPECT_EQ(a.beams()->intact(), b.beams()->intact()) << "the weak bond broke at step 1";
  EXPECT_TRUE(a.beams()->broken(a.beams()->size() - 1));
  sa.run(300);
  sb.run(300);
  EXPECT_EQ(a.particles.x, b.particles.x);  // bit for bit
  EXPECT_EQ(a.particles.q, b.particles.q);
  EXPECT_EQ(sa.reactions(), sb.reactions());
}

TEST(Explicit, SameInputSameBits) {
  auto run = [] {
    Model m = lattice(4, 3, 5, kR, kLaw, 0.3, 11, true);
    ExplicitSettings s;
    s.beta = 3;
    s.alpha = 1e3;
    ExplicitSolver solver(m, pull(m, 1e-6, 1e-5, 0.5 * kR), s);
    solver.run(500);
    return std::make_pair(m.particles.x, solver.reactions());
  };
  EXPECT_EQ(run(), run());
}

TEST(Explicit, SlowlyLoadedCantileverReachesTheStaticDeflection) {
  const std::size_t n = 11;
  Model m = chain(n, kR, kLaw);
  Boundary b;
  const auto fixed = b.add_motion({});
  for (int d = 0; d < 6; ++d) b.constrain(0, d, fixed, m.particles.x[d % 3]);
  const double P = 1e-3;
  const double L = 2 * kR * (n - 1), a = kLaw.r * kR, I = std::numbers::pi * std::pow(a, 4) / 4;
  const double want = P * L * L * L / (3 * kLaw.E * I);
  // Fundamental period of the cantilever (first bending mode, lumped mass of the chain).
  const double mass = m.particles.mass[0] * static_cast<double>(n), rho_A = mass / L;
  const double T1 = 2 * std::numbers::pi / (1.875 * 1.875 * std::sqrt(kLaw.E * I / (rho_A * L * L * L * L)));
  b.load(static_cast<std::uint32_t>(n - 1), uy, P, 5 * T1);
  ExplicitSettings s;
  s.alpha = 2 * 0.7 * (2 * std::numbers::pi / T1);  // 70 % of critical damping of the first mode
  ExplicitSolver solver(m, b, s);
  solver.run(static_cast<std::uint64_t>(15 * T1 / solver.dt()));
  EXPECT_NEAR(m.particles.x[3 * (n - 1) + 1], want, 0.01 * want);
}

TEST(Explicit, LocalDampingDoesNotDragASteadyMotionButDampsVibration) {
  // A free block translating at a steady speed: no force, so local damping does nothing (mass
  // damping would slow it down); a vibrating block loses energy.
  for (double lambda : {0.0, 0.5}) {
    Model m = lattice(3, 3, 3, kR, kLaw, 0.0, 3, true, 1000, 0.0);
    for (std::size_t i = 0; i < m.size(); ++i) m.particles.v[3 * i] = 0.7;
    ExplicitSettings s;
    s.local_damping = lambda;
    ExplicitSolver solver(m, Boundary{}, s);
    solver.run(500);
    for (std::size_t i = 0; i < m.size(); ++i) EXPECT_NEAR(m.particles.v[3 * i], 0.7, 1e-9) << lambda;
  }
  Model m = lattice(3, 3, 3, kR, kLaw, 0.2, 3, true, 1000, 0.2);
  random_velocities(m.particles, 1e-3, 0.0, 5);
  ExplicitSettings s;
  s.local_damping = 0.5;
  ExplicitSolver solver(m, Boundary{}, s);
  const double e0 = mechanical_energy(solver);
  solver.run(2000);
  const Energies e = solver.energies();
  EXPECT_LT(mechanical_energy(solver), 0.2 * e0);
  EXPECT_NEAR(e.damped, e0 - mechanical_energy(solver), 1e-3 * e0);
}

namespace {

// A block clamped at the bottom, its top layer (a) pulled up and a side particle (b) pushed
// through a lever (wa = 1, wb = 2, stiffness 1e6 N/m) whose load point moves by 5e-7 m.
struct LeverBlock {
  Model m = lattice(3, 3, 6, kR, kLaw, 0.2, 3, true, 1000, 0.2);
  Boundary c;
  Lever l;
  LeverBlock() {
    const Boundary b = pull(m, 0.0, 1e-5, 0.5 * kR);  // bottom clamped, top held only along z at 0 motion
    c.motions = b.motions;
    double zmax = 0;
    for (std::size_t i = 0; i < m.size(); ++i) zmax = std::max(zmax, m.particles.x[3 * i + 2]);
    l.axis = 2;
    l.wa = 1;
    l.wb = 2;
    for (const auto& k : b.constraints)
      if (m.particles.x[3 * k.particle + 2] < 0.5 * kR) c.constraints.push_back(k);  // the clamp only
    for (std::size_t i = 0; i < m.size(); ++i) {
      const double z = m.particles.x[3 * i + 2];
      if (z > zmax - 0.5 * kR) l.a.push_back(static_cast<std::uint32_t>(i));
      else if (z > 3 * kR && z < 5 * kR && l.b.empty()) l.b.push_back(static_cast<std::uint32_t>(i));
    }
    Motion mo;
    mo.kind = Motion::Kind::displacement;
    mo.value = 1e-4 * 10 * kR;
    mo.duration = 4e-5;
    mo.profile = Motion::Profile::smooth;
    l.motion = c.add_motion(mo);
    l.stiffness = 1e6;
    c.levers.push_back(l);
  }
  // The clamp's vertical reaction.
  double clamp_reaction(const std::vector<double>& reactions) const {
    double Rz = 0;
    for (std::size_t k = 0; k < reactions.size(); ++k)
      if (c.constraints[k].dof == 2) Rz += reactions[k];
    return Rz;
  }
};

}  // namespace

TEST(Explicit, LeverLoadsDoTheirWorkAndBalanceTheSpecimen) {
  // The lever's work enters the energy balance, and once the motion has settled
  // F = stiffness (u - delta) balances the block's reactions.
  LeverBlock t;
  ExplicitSettings s;
  s.alpha = 2e4;
  ASSERT_EQ(t.l.b.size(), 1u);
  ExplicitSolver solver(t.m, t.c, s);
  solver.run(static_cast<std::uint64_t>(1.2e-4 / solver.dt()));
  const Energies e = solver.energies();
  ASSERT_GT(e.external, 0);
  EXPECT_LT(std::fabs(e.balance_error()), 2e-3 * e.external);
  const double F = t.l.force(solver.time(), t.c.motions, t.m.particles.x, t.m.particles.x0);
  ASSERT_GT(F, 0);
  // The clamp carries the lever's net load: F wa up on a, F wb down on b.
  EXPECT_NEAR(t.clamp_reaction(solver.reactions()), -(F * t.l.wa - F * t.l.wb), 0.02 * F);
}

TEST(QuasiStatic, LeverLoadFollowsItsComplianceAndDoesItsWork) {
  // The same block and lever, quasi-static in four increments (the lever's stiffness a rank-one
  // correction of each solve): the lever's load is k u / (1 + k C), C the block's load-point
  // compliance under the lever's unit loads (one linear solve); the clamp carries its net load;
  // its work is the stored energy.
  LeverBlock t;
  Boundary held = t.c;
  held.levers.clear();
  std::vector<double> unit(6 * t.m.size(), 0.0);
  for (auto i : t.l.a) unit[6 * i + 2] += t.l.wa / static_cast<double>(t.l.a.size());
  for (auto i : t.l.b) unit[6 * i + 2] -= t.l.wb / static_cast<double>(t.l.b.size());
  LinearSettings ls;
  ls.method = LinearSettings::Method::direct;
  held.finalise();
  const LinearSolution st = solve_linear(t.m, held, std::vector<double>(held.constraints.size(), 0.0), unit, ls);
  std::vector<double> x = t.m.particles.x0;
  for (std::size_t k = 0; k < x.size(); ++k) x[k] += st.u[k];
  const double C = t.l.displacement(x, t.m.particles.x0), k = t.l.stiffness, u = t.c.motions[t.l.motion].value;
  ASSERT_GT(C, 0);
  ASSERT_GT(k * C, 0.05);  // the lever's compliance matters
  QuasiStaticSettings qs;
  qs.increments = 4;
  qs.tolerance = 1e-9;
  QuasiStaticSolver solver(t.m, t.c, qs, ls);
  for (int i = 1; i <= qs.increments; ++i) solver.advance_to(4e-5 * i / qs.increments);
  const double F = t.l.force(4e-5, t.c.motions, t.m.particles.x, t.m.particles.x0);
  EXPECT_NEAR(F, k * u / (1 + k * C), 1e-4 * F);
  EXPECT_NEAR(t.clamp_reaction(solver.reactions()), -(F * t.l.wa - F * t.l.wb), 1e-6 * F);
  const Energies e = solver.energies();
  EXPECT_NEAR(e.external, e.elastic, 1e-4 * e.elastic);
}
