// The cohesive beam (André et al. 2012; paper eqs. 3-4): coefficients, consistency of forces
// with the energy, objectivity, symmetry in i and j, and the analytical beam solutions (axial,
// cantilever, end rotation, pure bending, torsion) on chains of particles.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem_test_util.hpp"
#include "sfrc/dem/linalg/petsc_gamg.hpp"
#include "sfrc/dem/solvers/linear_static.hpp"

using namespace sfrc;
using namespace sfrc::dem;
using namespace sfrc::dem::test;

namespace {

const BeamLaw kLaw{10e9, 0.5, 0.3};
constexpr double kR = 0.5e-3;

double total_energy(const Model& m) {
  Model& mm = const_cast<Model&>(m);
  std::vector<double> f(3 * m.size()), t(3 * m.size());
  BondEnergy e;
  mm.forces(f.data(), t.data(), &e);
  return e.total();
}

// Small random displacements and rotations of every particle.
void perturb(Model& m, double du, double dtheta, std::uint64_t seed) {
  Rng rng(seed);
  for (std::size_t i = 0; i < m.size(); ++i) {
    for (int d = 0; d < 3; ++d) m.particles.x[3 * i + d] += du * rng.uniform(-1, 1);
    const Q4 r = rotation_quaternion({dtheta * rng.uniform(-1, 1), dtheta * rng.uniform(-1, 1), dtheta * rng.uniform(-1, 1)});
    store4(&m.particles.q[4 * i], normalised(r * load4(&m.particles.q[4 * i])));
  }
}

}  // namespace

TEST(Beam, CoefficientsFollowEqs3And4) {
  const double Ri = 1e-3, Rj = 2e-3, L0 = 2.9e-3;
  const BeamStiffness k = beam_stiffness(kLaw, Ri, Rj, L0);
  const double a = 0.5 * (Ri + Rj) * kLaw.r;  // eq. 3
  EXPECT_DOUBLE_EQ(beam_radius(kLaw, Ri, Rj), a);
  const double A = std::numbers::pi * a * a, I = std::numbers::pi * std::pow(a, 4) / 4;  // eq. 4
  EXPECT_NEAR(I, std::numbers::pi * std::pow(kLaw.r, 4) / 64 * std::pow(Ri + Rj, 4), 1e-12 * I);
  EXPECT_NEAR(k.kn, kLaw.E * A / L0, 1e-12 * k.kn);
  EXPECT_NEAR(k.kb, kLaw.E * I / L0, 1e-12 * k.kb);
  EXPECT_NEAR(k.kt, kLaw.E / (2 * 1.3) * 2 * I / L0, 1e-12 * k.kt);
}

TEST(Beam, ForcesAndMomentsAreTheGradientOfTheEnergy) {
  Model m = lattice(3, 2, 2, kR, kLaw, 0.2, 3, true, 1000, 0.2);
  perturb(m, 2e-3 * kR, 2e-2, 5);  // finite rotations: the exact derivative matters
  const std::size_t n = m.size();
  std::vector<double> f(3 * n), t(3 * n);
  m.forces(f.data(), t.data(), nullptr);
  double fmax = max_abs(f), tmax = max_abs(t);
  ASSERT_GT(fmax, 0);
  const double h = 1e-7 * kR, hr = 1e-6;
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) {
      Model a = lattice(3, 2, 2, kR, kLaw, 0.2, 3, true, 1000, 0.2), b = lattice(3, 2, 2, kR, kLaw, 0.2, 3, true, 1000, 0.2);
      perturb(a, 2e-3 * kR, 2e-2, 5);
      perturb(b, 2e-3 * kR, 2e-2, 5);
      a.particles.x[3 * i + d] += h;
      b.particles.x[3 * i + d] -= h;
      const double fd = -(total_energy(a) - total_energy(b)) / (2 * h);
      EXPECT_NEAR(f[3 * i + d], fd, 1e-6 * fmax) << "force, particle " << i << " dof " << d;
      Model c = lattice(3, 2, 2, kR, kLaw, 0.2, 3, true, 1000, 0.2), e = lattice(3, 2, 2, kR, kLaw, 0.2, 3, true, 1000, 0.2);
      perturb(c, 2e-3 * kR, 2e-2, 5);
      perturb(e, 2e-3 * kR, 2e-2, 5);
      V3 th{0, 0, 0};
      (&th.x)[d] = hr;
      store4(&c.particles.q[4 * i], normalised(rotation_quaternion(th) * load4(&c.particles.q[4 * i])));
      store4(&e.particles.q[4 * i], normalised(rotation_quaternion(-th) * load4(&e.particles.q[4 * i])));
      const double md = -(total_energy(c) - total_energy(e)) / (2 * hr);
      EXPECT_NEAR(t[3 * i + d], md, 1e-6 * tmax) << "moment, particle " << i << " dof " << d;
    }
}

TEST(Beam, LinearisedBeamIsTheTangentAtRest) {
  // K u by the linear kernel against finite differences of the nonlinear forces.
  Model m = lattice(3, 3, 2, kR, kLaw, 0.3, 9, true);
  const std::size_t n = m.size();
  Rng rng(2);
  std::vector<double> u(3 * n), th(3 * n);
  for (auto& x : u) x = rng.uniform(-1, 1) * kR;
  for (auto& x : th) x = rng.uniform(-1, 1);
  std::vector<double> ku(3 * n, 0.0), kt(3 * n, 0.0);
  m.stiffness_product(u.data(), th.data(), 1.0, ku.data(), kt.data());  // -K u
  const double eps = 1e-7;
  auto forces_at = [&](double s, std::vector<double>& f, std::vector<double>& t) {
    Model a = lattice(3, 3, 2, kR, kLaw, 0.3, 9, true);
    for (std::size_t i = 0; i < n; ++i) {
      for (int d = 0; d < 3; ++d) a.particles.x[3 * i + d] += s * eps * u[3 * i + d];
      store4(&a.particles.q[4 * i], rotation_quaternion((s * eps) * load3(&th[3 * i])));
    }
    f.resize(3 * n);
    t.resize(3 * n);
    a.forces(f.data(), t.data(), nullptr);
  };
  std::vector<double> fp, tp, fm, tm;
  forces_at(1, fp, tp);
  forces_at(-1, fm, tm);
  const double scale = std::max(max_abs(ku), max_abs(kt));
  for (std::size_t k = 0; k < 3 * n; ++k) {
    EXPECT_NEAR(ku[k], (fp[k] - fm[k]) / (2 * eps), 1e-6 * scale);
    EXPECT_NEAR(kt[k], (tp[k] - tm[k]) / (2 * eps), 1e-6 * scale);
  }
}

// The Newton matrices' geometric term (quasi-static displacement control): a slender beam
// (r_mu 0.06, PA6's calibration) stretched by 1 % carries N = kn (L - L0), and moving one end
// sideways turns that force with the chord: N / L, 3.7 times the beam's own lateral stiffness
// 12 E I / L^3 here. With the term the element's lateral column is the finite-difference
// derivative of the forces (the rest is of the order of the strain); without it, it misses N / L.
TEST(Beam, GeometricStiffnessOfAStretchedSlenderBeamIsTheDerivativeOfItsForces) {
  const BeamLaw slender{2e9, 0.06, 0.3};
  Model m = lattice(2, 1, 1, kR, slender);
  const double L0 = 2 * kR, strain = 0.01;
  m.particles.x[3] += strain * L0;  // stretched along x
  auto* beams = m.beams();
  const BeamStiffness k = beams->stiffness(0);
  const double lateral = 12 * k.kb / (L0 * L0), N = k.kn * strain * L0, L = (1 + strain) * L0;
  ASSERT_GT(N / L, 3 * lateral);
  auto lateral_column = [&](bool geometric) {
    beams->set_geometric_stiffness(geometric);
    double kyy = 0;
    beams->for_each_element(m.particles, [&](std::uint32_t, std::uint32_t, const double* ke) { kyy = ke[12 * 7 + 7]; });
    beams->set_geometric_stiffness(false);
    return kyy;  // j's y row and column
  };
  const double h = 1e-9 * kR;
  const double y = m.particles.x[4];
  auto force_y = [&](double dy) {
    m.particles.x[4] = y + dy;
    std::vector<double> f(6), t(6);
    m.forces(f.data(), t.data(), nullptr);
    m.particles.x[4] = y;
    return f[4];
  };
  const double fd = -(force_y(h) - force_y(-h)) / (2 * h);
  EXPECT_NEAR(lateral_column(true), fd, 3 * strain * fd);
  EXPECT_NEAR(lateral_column(false), fd - N / L, 3 * strain * fd);
  // The stiffness product has it while it is on (the iterative solves' operator), and the
  // forces never.
  for (bool geometric : {true, false}) {
    beams->set_geometric_stiffness(geometric);
    std::vector<double> u(6, 0.0), th(6, 0.0), f(6, 0.0), t(6, 0.0);
    u[4] = 1.0;
    beams->add_stiffness_product(m.particles, u.data(), th.data(), 1.0, f.data(), t.data());
    EXPECT_NEAR(-f[4], lateral_column(geometric), 1e-9 * lateral_column(geometric));
    EXPECT_NEAR(force_y(0.0), 0.0, 1e-9 * N);  // stretched along its axis: no lateral force either way
  }
  beams->set_geometric_stiffness(false);
}

TEST(Beam, ElementMatrixIsTheTextbookEulerBernoulliBeam) {
  // A beam along x: the 12 x 12 matrix has EA/L, 12EI/L^3, 6EI/L^2, 4EI/L, 2EI/L, GJ/L.
  Model m = chain(2, kR, kLaw);
  const BlockMatrix K = assemble_stiffness(m);
  const BeamStiffness& k = m.beams()->stiffness(0);
  const double L = 2 * kR, EA = k.kn * L, EI = k.kb * L, GJ = k.kt * L;
  auto at = [&](int r, int c) { return K.block(K.find(r / 6, c / 6))[6 * (r % 6) + (c % 6)]; };
  const double tol = 1e-9;
  EXPECT_NEAR(at(0, 0), EA / L, tol * EA / L);
  EXPECT_NEAR(at(0, 6), -EA / L, tol * EA / L);
  EXPECT_NEAR(at(1, 1), 12 * EI / (L * L * L), tol * EI / (L * L * L));
  EXPECT_NEAR(at(1, 7), -12 * EI / (L * L * L), tol * EI / (L * L * L));
  EXPECT_NEAR(at(1, 5), 6 * EI / (L * L), tol * EI / (L * L));
  EXPECT_NEAR(at(1, 11), 6 * EI / (L * L), tol * EI / (L * L));
  EXPECT_NEAR(at(2, 4), -6 * EI / (L * L), tol * EI / (L * L));
  EXPECT_NEAR(at(5, 5), 4 * EI / L, tol * EI / L);
  EXPECT_NEAR(at(5, 11), 2 * EI / L, tol * EI / L);
  EXPECT_NEAR(at(4, 4), 4 * EI / L, tol * EI / L);
  EXPECT_NEAR(at(3, 3), GJ / L, tol * GJ / L);
  EXPECT_NEAR(at(3, 9), -GJ / L, tol * GJ / L);
  // Symmetric.
  for (int r = 0; r < 12; ++r)
    for (int c = 0; c < 12; ++c) EXPECT_NEAR(at(r, c), at(c, r), 1e-9 * EA / L);
  // The six rigid-body modes are in its null space: three translations, and three small
  // rotations w about the midpoint c (u_i = w x (x_i - c), theta_i = w at both nodes).
  // Catches a wrong sign or factor in an entry not pinned above (e.g. the 6EI/L^2 of K(2,10) or K(5,7)).
  const V3 x0 = load3(&m.particles.x[0]), x1 = load3(&m.particles.x[3]), c = 0.5 * (x0 + x1);
  for (int mode = 0; mode < 6; ++mode) {
    double v[12] = {};
    if (mode < 3) {
      v[mode] = v[6 + mode] = 1;
    } else {
      const V3 w{mode == 3 ? 1.0 : 0.0, mode == 4 ? 1.0 : 0.0, mode == 5 ? 1.0 : 0.0};
      const V3 u0 = cross(w, x0 - c), u1 = cross(w, x1 - c);
      const double node[2][6] = {{u0.x, u0.y, u0.z, w.x, w.y, w.z}, {u1.x, u1.y, u1.z, w.x, w.y, w.z}};
      for (int d = 0; d < 6; ++d) v[d] = node[0][d], v[6 + d] = node[1][d];
    }
    // Each row of K v against the size of the terms that cancel in it (rows mix N and N m).
    for (int r = 0; r < 12; ++r) {
      double kv = 0, size = 0;
      for (int col = 0; col < 12; ++col) kv += at(r, col) * v[col], size += std::abs(at(r, col) * v[col]);
      EXPECT_LE(std::abs(kv), 1e-12 * size) << "mode " << mode << " row " << r;
    }
  }
}

TEST(Beam, RigidMotionGivesNoForce) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Model m = lattice(4, 3, 3, kR, kLaw, 0.3, seed, true, 1000, 0.3);
    Rng rng(seed + 10);
    // Large rotations about an arbitrary centre, and a translation.
    rigid_motion(m.particles, random_rotation(rng), {0.3e-3, -1e-3, 2e-3}, {5e-3, -2e-3, 1e-2});
    rigid_motion(m.particles, random_rotation(rng), {0, 0, 0}, {0, 0, 0});
    std::vector<double> f(3 * m.size()), t(3 * m.size());
    BondEnergy e;
    m.forces(f.data(), t.data(), &e);
    const double scale = m.beams()->stiffness(0).kn * kR;  // the force of a strain of 1
    EXPECT_LT(max_abs(f), 1e-12 * scale);
    EXPECT_LT(max_abs(t), 1e-12 * scale * kR);
    EXPECT_LT(e.total(), 1e-24 * scale * kR);
  }
}

TEST(Beam, ForcesRotateWithARigidRotationOfADeformedSet) {
  Model a = lattice(3, 3, 2, kR, kLaw, 0.3, 4, true);
  perturb(a, 1e-2 * kR, 1e-2, 8);
  Model b = lattice(3, 3, 2, kR, kLaw, 0.3, 4, true);
  perturb(b, 1e-2 * kR, 1e-2, 8);
  Rng rng(77);
  const Q4 r = random_rotation(rng);
  rigid_motion(b.particles, r, {1e-3, 1e-3, 0}, {3e-3, 0, -1e-3});
  const std::size_t n = a.size();
  std::vector<double> fa(3 * n), ta(3 * n), fb(3 * n), tb(3 * n);
  BondEnergy ea, eb;
  a.forces(fa.data(), ta.data(), &ea);
  b.forces(fb.data(), tb.data(), &eb);
  EXPECT_NEAR(ea.total(), eb.total(), 1e-10 * ea.total());
  const double fs = max_abs(fa), ts = max_abs(ta);
  for (std::size_t i = 0; i < n; ++i) {
    const V3 f = rotate(r, load3(&fa[3 * i])), t = rotate(r, load3(&ta[3 * i]));
    EXPECT_NEAR(f.x, fb[3 * i], 1e-9 * fs);
    EXPECT_NEAR(f.y, fb[3 * i + 1], 1e-9 * fs);
    EXPECT_NEAR(f.z, fb[3 * i + 2], 1e-9 * fs);
    EXPECT_NEAR(t.x, tb[3 * i], 1e-9 * ts);
    EXPECT_NEAR(t.y, tb[3 * i + 1], 1e-9 * ts);
    EXPECT_NEAR(t.z, tb[3 * i + 2], 1e-9 * ts);
  }
}

TEST(Beam, SwappingTheEndsChangesNothing) {
  Model m = lattice(2, 2, 2, kR, kLaw, 0.3, 6, true);
  const auto& pairs = m.beams()->pairs();
  std::vector<std::uint32_t> swapped(pairs.size());
  for (std::size_t b = 0; b < pairs.size() / 2; ++b) {
    swapped[2 * b] = pairs[2 * b + 1];
    swapped[2 * b + 1] = pairs[2 * b];
  }
  Model s;
  s.particles = m.particles;
  s.bonds.push_back(std::make_unique<BeamBonds>(s.particles, swapped, std::vector<std::uint8_t>{}, std::vector<BeamLaw>{kLaw}));
  perturb(m, 1e-2 * kR, 3e-2, 12);
  perturb(s, 1e-2 * kR, 3e-2, 12);
  const std::size_t n = m.size();
  std::vector<double> f1(3 * n), t1(3 * n), f2(3 * n), t2(3 * n);
  BondEnergy e1, e2;
  m.forces(f1.data(), t1.data(), &e1);
  s.forces(f2.data(), t2.data(), &e2);
  EXPECT_NEAR(e1.total(), e2.total(), 1e-12 * e1.total());
  for (std::size_t k = 0; k < 3 * n; ++k) {
    EXPECT_NEAR(f1[k], f2[k], 1e-10 * max_abs(f1));
    EXPECT_NEAR(t1[k], t2[k], 1e-10 * max_abs(t1));
  }
}

// --- analytical solutions on a chain clamped at particle 0, loaded at the tip ---------------
namespace {
struct ChainCase {
  LinearSettings::Method method;
  const char* name;
  LinearSettings::Operator stiffness = LinearSettings::Operator::automatic;
};

LinearSolution clamped_chain(const Model& m, int dof, double value, LinearSettings::Method method,
                             LinearSettings::Operator stiffness = LinearSettings::Operator::automatic) {
  const Boundary bc = clamped_first_particle();
  std::vector<double> loads(6 * m.size(), 0.0);
  loads[6 * (m.size() - 1) + dof] = value;
  LinearSettings s;
  s.method = method;
  s.stiffness = stiffness;
  s.tolerance = 1e-12;
  s.balance_tolerance = 1e-9;
  s.amg.coarse_size = 4;  // several levels even on a chain
  return solve_linear(m, bc, std::vector<double>(bc.constraints.size(), 0.0), loads, s);
}
}  // namespace

class BeamChain : public testing::TestWithParam<ChainCase> {};

TEST_P(BeamChain, MatchesEulerBernoulli) {
  if (GetParam().method == LinearSettings::Method::petsc && !petsc_built()) GTEST_SKIP() << "a build without PETSc";
  const std::size_t n = 21;
  const Model m = chain(n, kR, kLaw);
  const double L = 2 * kR * static_cast<double>(n - 1);
  const double a = kLaw.r * kR, A = std::numbers::pi * a * a, I = std::numbers::pi * std::pow(a, 4) / 4, J = 2 * I;
  const double E = kLaw.E, G = E / (2 * (1 + kLaw.nu));
  const std::size_t tip = n - 1;
  const double P = 1e-3, M = 1e-6;
  auto check = [](double got, double want, const char* what) { EXPECT_NEAR(got, want, 1e-7 * std::fabs(want)) << what; };
  {  // axial: F L / (E A)
    const auto s = clamped_chain(m, ux, P, GetParam().method, GetParam().stiffness);
    check(s.u[3 * tip], P * L / (E * A), "axial");
    check(s.reactions[0], -P, "axial reaction");
  }
  {  // cantilever: tip deflection P L^3 / (3 E I), end rotation P L^2 / (2 E I)
    const auto s = clamped_chain(m, uy, P, GetParam().method, GetParam().stiffness);
    check(s.u[3 * tip + 1], P * L * L * L / (3 * E * I), "tip deflection");
    check(s.theta[3 * tip + 2], P * L * L / (2 * E * I), "end rotation");
    // Halfway: P x^2 (3 L - x) / (6 E I).
    const double x = L / 2;
    check(s.u[3 * (n / 2) + 1], P * x * x * (3 * L - x) / (6 * E * I), "mid-span deflection");
    check(s.reactions[5], -P * L, "clamping moment");
  }
  {  // pure bending: end rotation M L / (E I), deflection M L^2 / (2 E I), uniform curvature
    const auto s = clamped_chain(m, rz, M, GetParam().method, GetParam().stiffness);
    check(s.theta[3 * tip + 2], M * L / (E * I), "end rotation");
    check(s.u[3 * tip + 1], M * L * L / (2 * E * I), "deflection");
    check(s.theta[3 * (n / 2) + 2], M * L / 2 / (E * I), "mid rotation");
  }
  {  // torsion: M L / (G J)
    const auto s = clamped_chain(m, rx, M, GetParam().method, GetParam().stiffness);
    check(s.theta[3 * tip], M * L / (G * J), "twist");
  }
}

INSTANTIATE_TEST_SUITE_P(Solvers, BeamChain,
                         testing::Values(ChainCase{LinearSettings::Method::direct, "direct"},
                                         ChainCase{LinearSettings::Method::amg, "amg"},
                                         ChainCase{LinearSettings::Method::amg, "amg_assembled",
                                                   LinearSettings::Operator::assembled},
                                         ChainCase{LinearSettings::Method::jacobi, "jacobi"},
                                         ChainCase{LinearSettings::Method::petsc, "petsc_gamg"},
                                         ChainCase{LinearSettings::Method::jacobi, "jacobi_matrix_free",
                                                   LinearSettings::Operator::matrix_free}),
                         [](const testing::TestParamInfo<ChainCase>& i) { return std::string(i.param.name); });

// The fundamental frequency by inverse iteration (the explicit loading's period) from a poor
// start, one particle pushed aside: converged, it is the clamped chain's first bending mode,
// omega_1 = 1.8751^2 sqrt(E I / (mu L^4)), mu the mass per length (40 lumped masses: within 3 %);
// any fewer steps approach it from above (the Rayleigh quotient bounds omega_1^2).
TEST(BeamChain, FundamentalFrequencyByInverseIterationConvergesToTheCantileverMode) {
  const std::size_t n = 41;
  const Model m = chain(n, kR, kLaw);
  const Boundary bc = clamped_first_particle();
  LinearSettings s;
  s.method = LinearSettings::Method::direct;
  std::vector<double> start(6 * n, 0.0);
  start[6 * (n / 4) + 1] = 1.0;
  const FrequencyEstimate converged = fundamental_frequency(m, bc, s, start, 200, 1e-10);
  ASSERT_TRUE(converged.converged);
  const double a = kLaw.r * kR, I = std::numbers::pi * a * a * a * a / 4, L = 2 * kR * static_cast<double>(n - 1);
  const double mu = m.particles.mass[1] / (2 * kR);
  const double beam_theory = 1.8751 * 1.8751 * std::sqrt(kLaw.E * I / (mu * L * L * L * L));
  EXPECT_NEAR(converged.omega, beam_theory, 0.03 * beam_theory);
  for (int steps : {1, 2, 4}) {
    const FrequencyEstimate early = fundamental_frequency(m, bc, s, start, steps, 0.0);
    EXPECT_EQ(early.iterations, steps);
    EXPECT_FALSE(early.converged);
    EXPECT_GE(early.omega, converged.omega * (1 - 1e-12)) << steps;
  }
}

TEST(BeamChain, LinearSolutionIsInEquilibriumInTheNonlinearModel) {
  // Small loads: the co-rotational forces at the linear solution balance the load to O(strain).
  const std::size_t n = 11;
  Model m = chain(n, kR, kLaw);
  const double P = 1e-4;
  const auto s = clamped_chain(m, uy, P, LinearSettings::Method::direct);
  apply_increment(m, s.u, s.theta);
  std::vector<double> f(3 * n), t(3 * n);
  m.forces(f.data(), t.data(), nullptr);
  const double tip_rotation = s.theta[3 * (n - 1) + 2];
  EXPECT_GT(tip_rotation, 1e-6);
  EXPECT_LT(tip_rotation, 1e-3);
  // Out-of-balance force at the tip relative to the load: of the order of the rotation.
  EXPECT_NEAR(f[3 * (n - 1) + 1], -P, 10 * tip_rotation * P);
  for (std::size_t i = 1; i + 1 < n; ++i) EXPECT_LT(std::fabs(f[3 * i + 1]), 10 * tip_rotation * P);
}
