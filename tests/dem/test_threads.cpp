// Parallel bond passes: the forces gathered per particle in bond order have the bits of a
// serial scatter loop, and an explicit run (damping, energies, a bond breaking) gives the same
// bits on one thread and on two. Models are large enough for the parallel regions to start
// (more bonds than kParallelBonds, more particles than the solver's threshold).
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "dem_test_util.hpp"
#include "sfrc/dem/bonds/bond_gather.hpp"
#include "sfrc/dem/bonds/interface_links.hpp"
#include "sfrc/dem/solvers/explicit.hpp"

using namespace sfrc;
using namespace sfrc::dem;
using namespace sfrc::dem::test;

namespace {

const BeamLaw kLaw{10e9, 0.5, 0.3};
constexpr double kR = 0.5e-3;

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// A jittered 16 x 16 x 12 lattice with diagonals (3,072 particles, ~26,000 beams), moved off its
// rest state by random displacements and rotations.
Model deformed_lattice() {
  Model m = lattice(16, 16, 12, kR, kLaw, 0.3, 5, true, 1000, 0.2);
  Rng rng(17);
  for (auto& x : m.particles.x) x += 1e-3 * kR * rng.uniform(-1, 1);
  for (std::size_t i = 0; i < m.size(); ++i) {
    const Q4 r = rotation_quaternion({1e-3 * rng.uniform(-1, 1), 1e-3 * rng.uniform(-1, 1), 1e-3 * rng.uniform(-1, 1)});
    store4(&m.particles.q[4 * i], normalised(r * load4(&m.particles.q[4 * i])));
  }
  return m;
}

// The pass before the gather: each beam scattered onto its particles, in bond order.
void serial_beam_scatter(const Model& m, std::vector<double>& f, std::vector<double>& mo) {
  const BeamBonds& beams = *m.beams();
  const Particles& p = m.particles;
  const auto& ij = beams.pairs();
  f.assign(3 * m.size(), 0.0);
  mo.assign(3 * m.size(), 0.0);
  for (std::size_t b = 0; b < beams.size(); ++b) {
    const std::uint32_t i = ij[2 * b], j = ij[2 * b + 1];
    const BeamResult r = beam_evaluate(load3(&p.x[3 * i]), load3(&p.x[3 * j]), load4(&p.q[4 * i]), load4(&p.q[4 * j]),
                                       beams.reference_direction(b, 0), beams.reference_direction(b, 1),
                                       beams.reference_rotation(b), beams.rest_length(b), beams.stiffness(b));
    sub3(&f[3 * i], r.fj);
    add3(&f[3 * j], r.fj);
    add3(&mo[3 * i], r.mi);
    add3(&mo[3 * j], r.mj);
  }
}

}  // namespace

TEST(Threads, TheModelIsLargeEnoughForTheParallelPasses) {
  const Model m = deformed_lattice();
  EXPECT_GT(m.beams()->size(), 2 * kParallelBonds);
  EXPECT_GT(m.size(), 2048u);
}

TEST(Threads, GatheredBeamForcesHaveTheBitsOfASerialScatter) {
  Model m = deformed_lattice();
  std::vector<double> f_ref, m_ref;
  serial_beam_scatter(m, f_ref, m_ref);
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    std::vector<double> f(3 * m.size()), mo(3 * m.size());
    BondEnergy e;
    m.forces(f.data(), mo.data(), &e);
    EXPECT_TRUE(same_bits(f, f_ref)) << threads << " threads";
    EXPECT_TRUE(same_bits(mo, m_ref)) << threads << " threads";
    EXPECT_GT(e.total(), 0.0);
  }
}

TEST(Threads, StiffnessProductHasTheSameBitsOnOneAndTwoThreads) {
  const Model m = deformed_lattice();
  Rng rng(3);
  std::vector<double> u(3 * m.size()), theta(3 * m.size());
  for (auto& x : u) x = rng.uniform(-1, 1);
  for (auto& x : theta) x = rng.uniform(-1, 1);
  std::vector<double> f[2], mo[2];
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    f[threads - 1].assign(3 * m.size(), 1.0);  // adds to what is there
    mo[threads - 1].assign(3 * m.size(), -1.0);
    m.stiffness_product(u.data(), theta.data(), 0.5, f[threads - 1].data(), mo[threads - 1].data());
  }
  EXPECT_TRUE(same_bits(f[0], f[1]));
  EXPECT_TRUE(same_bits(mo[0], mo[1]));
  // A rigid translation is in the kernel of K.
  std::vector<double> shift(3 * m.size()), none(3 * m.size(), 0.0), fr(3 * m.size(), 0.0), mr(3 * m.size(), 0.0);
  for (std::size_t i = 0; i < m.size(); ++i) shift[3 * i] = 1e-6;
  m.stiffness_product(shift.data(), none.data(), 1.0, fr.data(), mr.data());
  double worst = 0, scale = 0;
  for (std::size_t k = 0; k < fr.size(); ++k) worst = std::max(worst, std::fabs(fr[k]));
  for (std::size_t b = 0; b < m.beams()->size(); ++b) scale = std::max(scale, m.beams()->stiffness(b).kn * 1e-6);
  EXPECT_LT(worst, 1e-9 * scale);
}

TEST(Threads, ExplicitRunGivesTheSameBitsOnOneAndTwoThreads) {
  struct Result {
    std::vector<double> x, q, v, w, reactions;
    Energies energies;
    std::size_t intact = 0;
  };
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    Model m = deformed_lattice();
    ExplicitSettings s;
    s.alpha = 1e3;
    s.beta = 2;
    s.lanczos_iterations = 30;
    // The top layer pulled along z, the bottom one held: stretch, damping and their energies.
    ExplicitSolver solver(m, pull(m, 1e-3 * kR, 1e-5, 0.5 * kR), s);
    solver.run(200);
    return Result{m.particles.x, m.particles.q, m.particles.v, m.particles.w, solver.reactions(), solver.energies(),
                  m.beams()->intact()};
  };
  const Result one = run(1), two = run(2);
  EXPECT_TRUE(same_bits(one.x, two.x));
  EXPECT_TRUE(same_bits(one.q, two.q));
  EXPECT_TRUE(same_bits(one.v, two.v));
  EXPECT_TRUE(same_bits(one.w, two.w));
  EXPECT_TRUE(same_bits(one.reactions, two.reactions));
  EXPECT_EQ(one.energies.elastic, two.energies.elastic);
  EXPECT_EQ(one.energies.damped, two.energies.damped);
  EXPECT_EQ(one.energies.external, two.energies.external);
  EXPECT_GT(one.energies.external, 0.0);
  EXPECT_GT(one.energies.damped, 0.0);
  // The run is physical: the released initial energy is damped out and the balance holds to the
  // lagged damping's first-order error (0.3 % here, over 200 steps from a strained state).
  EXPECT_GT(one.energies.damped, 0.5 * one.energies.initial);
  EXPECT_LT(std::fabs(one.energies.balance_error()), 1e-2 * (one.energies.initial + one.energies.external));
}

TEST(Threads, InterfaceLinksDamageTheSameOnOneAndTwoThreads) {
  // Links on every lattice pair beside the beams (~26,000: more than kParallelBonds), weak enough
  // to damage as the strained lattice relaxes.
  struct Result {
    std::vector<double> x, damage;
    Energies energies;
  };
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    Model m = deformed_lattice();
    const auto pairs = m.beams()->pairs();
    const std::size_t links = pairs.size() / 2;
    InterfaceLaw law;
    law.cohesive.area = 4 * kR * kR;
    law.cohesive.N = 0.05;
    law.cohesive.S = 0.05;
    law.cohesive.GIc = 2;
    law.cohesive.GIIc = 4;
    m.bonds.push_back(std::make_unique<InterfaceLinks>(pairs, std::vector<double>(links, 1e6),
                                                       std::vector<double>(links, 4e5), V3{0, 0, 1}, law));
    ExplicitSettings s;
    s.alpha = 1e3;
    s.lanczos_iterations = 30;
    ExplicitSolver solver(m, Boundary{}, s);
    solver.run(100);
    const auto outputs = m.bonds[1]->outputs(m.particles);
    return Result{m.particles.x, outputs[0].values, solver.energies()};
  };
  const Result one = run(1), two = run(2);
  EXPECT_TRUE(same_bits(one.x, two.x));
  EXPECT_TRUE(same_bits(one.damage, two.damage));
  EXPECT_EQ(one.energies.elastic, two.energies.elastic);
  EXPECT_EQ(one.energies.dissipated, two.energies.dissipated);
  const auto damaged = std::count_if(one.damage.begin(), one.damage.end(), [](double d) { return d > 0; });
  EXPECT_GT(damaged, 100) << "the links must damage for the test to test the damage";
  EXPECT_GT(one.energies.dissipated, 0.0);
}
