// The volumetric beam term (beam.hpp): forces and moments are the gradient of its energy (also
// after a beam breaks), the linearised term is the tangent of the forces and equals the
// assembled elements plus the strain averaging, a uniform dilation and a rigid motion give no
// extra force, a beam broken at its first loading acts as no beam, and the same bits on 1 and 2
// threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "dem_test_util.hpp"
#include "sfrc/dem/solvers/linear_static.hpp"

using namespace sfrc;
using namespace sfrc::dem;
using namespace sfrc::dem::test;

namespace {

constexpr double kR = 0.5e-3;

BeamLaw law_with(double b, double strength = std::numeric_limits<double>::infinity()) {
  BeamLaw law{10e9, 0.5, 0.3, strength};
  law.volumetric = b;
  return law;
}

// Small random displacements and rotations of every particle.
void deform(Model& m, std::uint64_t seed = 5) {
  Rng rng(seed);
  for (std::size_t i = 0; i < m.size(); ++i) {
    for (int d = 0; d < 3; ++d) m.particles.x[3 * i + d] += 2e-3 * kR * rng.uniform(-1, 1);
    const Q4 r = rotation_quaternion({2e-2 * rng.uniform(-1, 1), 2e-2 * rng.uniform(-1, 1), 2e-2 * rng.uniform(-1, 1)});
    store4(&m.particles.q[4 * i], normalised(r * load4(&m.particles.q[4 * i])));
  }
}

// A jittered lattice with face and edge beams (coordination ~9 inside), deformed.
Model deformed_lattice(double b) {
  Model m = lattice(3, 3, 2, kR, law_with(b), 0.2, 3, true, 1000, 0.2);
  deform(m);
  return m;
}

// The same lattice, its beam `weak` of a kind that breaks at the first loading; without
// `with_weak`, that beam left out.
constexpr std::size_t kWeak = 7;
Model lattice_with_weak_beam(bool with_weak) {
  Model base = lattice(3, 3, 2, kR, law_with(0.0), 0.2, 3, true, 1000, 0.2);
  std::vector<std::uint32_t> pairs = base.bonds[0]->pairs();
  std::vector<std::uint8_t> kind(pairs.size() / 2, 0);
  kind[kWeak] = 1;
  if (!with_weak) {
    pairs.erase(pairs.begin() + 2 * kWeak, pairs.begin() + 2 * kWeak + 2);
    kind.erase(kind.begin() + kWeak);
  }
  Model m;
  m.particles = base.particles;
  m.bonds.push_back(std::make_unique<BeamBonds>(m.particles, pairs, kind,
                                                std::vector<BeamLaw>{law_with(-0.6), law_with(-0.6, 1.0)}));
  deform(m);
  return m;
}

double total_energy(Model& m) {
  std::vector<double> f(3 * m.size()), t(3 * m.size());
  BondEnergy e;
  m.forces(f.data(), t.data(), &e);
  return e.total();
}

struct Forces {
  std::vector<double> f, t;
};
Forces forces_of(Model& m) {
  Forces r{std::vector<double>(3 * m.size(), 0.0), std::vector<double>(3 * m.size(), 0.0)};
  m.forces(r.f.data(), r.t.data(), nullptr);
  return r;
}

// Forces and moments against central differences of the energy, for every DOF of `make()`.
void expect_gradient_of_energy(const std::function<Model()>& make, double tolerance) {
  Model m = make();
  const Forces g = forces_of(m);
  const double fmax = max_abs(g.f), tmax = max_abs(g.t);
  ASSERT_GT(fmax, 0);
  const double h = 1e-7 * kR, hr = 1e-6;
  for (std::size_t i = 0; i < m.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      Model a = make(), b = make();
      a.particles.x[3 * i + d] += h;
      b.particles.x[3 * i + d] -= h;
      EXPECT_NEAR(g.f[3 * i + d], -(total_energy(a) - total_energy(b)) / (2 * h), tolerance * fmax)
          << "force, particle " << i << " dof " << d;
      Model c = make(), e = make();
      V3 th{0, 0, 0};
      (&th.x)[d] = hr;
      store4(&c.particles.q[4 * i], normalised(rotation_quaternion(th) * load4(&c.particles.q[4 * i])));
      store4(&e.particles.q[4 * i], normalised(rotation_quaternion(-th) * load4(&e.particles.q[4 * i])));
      EXPECT_NEAR(g.t[3 * i + d], -(total_energy(c) - total_energy(e)) / (2 * hr), tolerance * tmax)
          << "moment, particle " << i << " dof " << d;
    }
}

}  // namespace

TEST(Volumetric, ForcesAndMomentsAreTheGradientOfTheEnergy) {
  for (double b : {-0.6, 0.8}) {
    SCOPED_TRACE(b);
    expect_gradient_of_energy([b] { return deformed_lattice(b); }, 1e-7);
  }
}

TEST(Volumetric, TheTermChangesForcesAndEnergy) {
  // Guards the tests above and below against a term that does nothing.
  Model plain = deformed_lattice(0.0), with = deformed_lattice(-0.6);
  EXPECT_FALSE(plain.beams()->volumetric());
  EXPECT_TRUE(with.beams()->volumetric());
  const Forces a = forces_of(plain), b = forces_of(with);
  double diff = 0;
  for (std::size_t k = 0; k < a.f.size(); ++k) diff = std::max(diff, std::fabs(a.f[k] - b.f[k]));
  EXPECT_GT(diff, 0.05 * max_abs(a.f));
  EXPECT_LT(total_energy(with), total_energy(plain));  // b < 0 takes energy from the deviatoric part
}

TEST(Volumetric, ForcesAreTheGradientAfterABondBreaks) {
  // The weak beam breaks at the first evaluation and leaves the particle means.
  Model probe = lattice_with_weak_beam(true);
  forces_of(probe);
  ASSERT_TRUE(probe.beams()->broken(kWeak));
  ASSERT_EQ(probe.beams()->intact(), probe.beams()->size() - 1);
  expect_gradient_of_energy([] { return lattice_with_weak_beam(true); }, 1e-7);
}

TEST(Volumetric, WeakBeamBrokenAtFirstLoadingActsAsNoBeam) {
  Model weak = lattice_with_weak_beam(true), none = lattice_with_weak_beam(false);
  const Forces a = forces_of(weak), b = forces_of(none);
  ASSERT_TRUE(weak.beams()->broken(kWeak));
  const double scale = max_abs(b.f), tscale = max_abs(b.t);
  for (std::size_t k = 0; k < a.f.size(); ++k) {
    EXPECT_NEAR(a.f[k], b.f[k], 1e-12 * scale);
    EXPECT_NEAR(a.t[k], b.t[k], 1e-12 * tscale);
  }
  EXPECT_NEAR(total_energy(weak), total_energy(none), 1e-12 * total_energy(none));
}

TEST(Volumetric, UniformDilationAndRigidMotionGiveNoExtraForce) {
  Model plain = lattice(3, 3, 2, kR, law_with(0.0), 0.2, 3, true, 1000, 0.2);
  Model with = lattice(3, 3, 2, kR, law_with(-0.6), 0.2, 3, true, 1000, 0.2);
  const double stretch = 1e-3;
  for (Model* m : {&plain, &with})
    for (double& x : m->particles.x) x *= 1 + stretch;
  const Forces a = forces_of(plain), b = forces_of(with);
  ASSERT_GT(max_abs(a.f), 0);
  for (std::size_t k = 0; k < a.f.size(); ++k) EXPECT_NEAR(b.f[k], a.f[k], 1e-10 * max_abs(a.f));
  EXPECT_NEAR(total_energy(with), total_energy(plain), 1e-10 * total_energy(plain));
  // A rigid rotation and translation of the unloaded lattice: no force at all.
  Model moved = lattice(3, 3, 2, kR, law_with(-0.6), 0.2, 3, true, 1000, 0.2);
  Rng rng(4);
  rigid_motion(moved.particles, random_rotation(rng), {kR, kR, kR}, {3 * kR, -kR, 2 * kR});
  const Forces c = forces_of(moved);
  const double kn = moved.beams()->stiffness(0).kn;
  EXPECT_LT(max_abs(c.f), 1e-9 * kn * kR);
  EXPECT_LT(total_energy(moved), 1e-18 * kn * kR * kR);
}

TEST(Volumetric, LinearisedTermIsTheTangentOfTheForces) {
  Model m = deformed_lattice(-0.6);
  const std::size_t n = m.size();
  Rng rng(2);
  std::vector<double> u(3 * n), th(3 * n);
  for (auto& x : u) x = rng.uniform(-1, 1) * kR;
  for (auto& x : th) x = rng.uniform(-1, 1);
  // At rest the material stiffness is the whole tangent.
  Model rest = lattice(3, 3, 2, kR, law_with(-0.6), 0.2, 3, true, 1000, 0.2);
  std::vector<double> ku(3 * n, 0.0), kt(3 * n, 0.0);
  rest.stiffness_product(u.data(), th.data(), 1.0, ku.data(), kt.data());  // -K u
  const double eps = 1e-7;
  auto forces_at = [&](double s) {
    Model a = lattice(3, 3, 2, kR, law_with(-0.6), 0.2, 3, true, 1000, 0.2);
    for (std::size_t i = 0; i < n; ++i) {
      for (int d = 0; d < 3; ++d) a.particles.x[3 * i + d] += s * eps * u[3 * i + d];
      store4(&a.particles.q[4 * i], rotation_quaternion((s * eps) * load3(&th[3 * i])));
    }
    return forces_of(a);
  };
  const Forces p = forces_at(1), q = forces_at(-1);
  const double scale = std::max(max_abs(ku), max_abs(kt));
  for (std::size_t k = 0; k < 3 * n; ++k) {
    EXPECT_NEAR(ku[k], (p.f[k] - q.f[k]) / (2 * eps), 1e-6 * scale);
    EXPECT_NEAR(kt[k], (p.t[k] - q.t[k]) / (2 * eps), 1e-6 * scale);
  }
}

TEST(Volumetric, ElementsPlusStrainAveragingAreTheStiffnessProduct) {
  // The linear solvers' operator (assembled 12 x 12 elements, the coupling as a product) is the
  // explicit solver's stiffness product, at a deformed configuration too.
  Model m = deformed_lattice(-0.6);
  const std::size_t n = m.size();
  ASSERT_TRUE(m.beams()->has_strain_averaging());
  Rng rng(8);
  std::vector<double> x(6 * n), u(3 * n), th(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) {
      u[3 * i + d] = x[6 * i + d] = rng.uniform(-1, 1) * kR;
      th[3 * i + d] = x[6 * i + 3 + d] = rng.uniform(-1, 1);
    }
  const BlockMatrix K = assemble_stiffness(m);
  std::vector<double> y(6 * n, 0.0);
  K.multiply(x.data(), y.data());
  m.beams()->strain_averaging(m.particles).add_product(x.data(), y.data());
  std::vector<double> f(3 * n, 0.0), t(3 * n, 0.0);
  m.stiffness_product(u.data(), th.data(), 1.0, f.data(), t.data());  // -K x
  double scale = 0;
  for (double v : y) scale = std::max(scale, std::fabs(v));
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) {
      EXPECT_NEAR(y[6 * i + d], -f[3 * i + d], 1e-10 * scale);
      EXPECT_NEAR(y[6 * i + 3 + d], -t[3 * i + d], 1e-10 * scale);
    }
  // The coupling is symmetric: x' K_avg z = z' K_avg x.
  std::vector<double> z(6 * n), kx(6 * n, 0.0), kz(6 * n, 0.0);
  for (double& v : z) v = rng.uniform(-1, 1) * kR;
  const StrainAveraging avg = m.beams()->strain_averaging(m.particles);
  avg.add_product(x.data(), kx.data());
  avg.add_product(z.data(), kz.data());
  double zkx = 0, xkz = 0;
  for (std::size_t k = 0; k < 6 * n; ++k) {
    zkx += z[k] * kx[k];
    xkz += x[k] * kz[k];
  }
  EXPECT_NEAR(zkx, xkz, 1e-10 * std::fabs(zkx));
}

TEST(Volumetric, SameBitsOnOneAndTwoThreads) {
  // Above the parallel threshold (kParallelBonds), with the fused damping pass.
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    Model m = lattice(20, 20, 20, kR, law_with(-0.5), 0.2, 3, true, 1000, 0.2);
    EXPECT_GT(m.bonds[0]->size(), kParallelBonds);
    Rng rng(3);
    for (double& x : m.particles.x) x += 1e-3 * kR * rng.uniform(-1, 1);
    std::vector<double> v(3 * m.size()), w(3 * m.size());
    for (double& x : v) x = rng.uniform(-1, 1);
    for (double& x : w) x = rng.uniform(-1, 1);
    std::vector<double> f(3 * m.size(), 0.0), t(3 * m.size(), 0.0), fd(3 * m.size(), 0.0), td(3 * m.size(), 0.0);
    BondEnergy e;
    m.bonds[0]->add_forces_and_damping(m.particles, f.data(), t.data(), &e, Damping{v.data(), w.data(), 1e-7, fd.data(), td.data()});
    f.insert(f.end(), t.begin(), t.end());
    f.insert(f.end(), fd.begin(), fd.end());
    f.insert(f.end(), td.begin(), td.end());
    f.push_back(e.total());
    return f;
  };
  const int before = omp_get_max_threads();
  const std::vector<double> one = run(1), two = run(2);
  omp_set_num_threads(before);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t k = 0; k < one.size(); ++k) ASSERT_EQ(one[k], two[k]) << k;
}

namespace {
// The largest squared angular frequency of the free lattice, max eig of M^-1/2 K M^-1/2, by
// power iteration on the stiffness product.
double largest_omega2(Model& m) {
  const std::size_t n = m.size();
  Rng rng(6);
  std::vector<double> u(3 * n), th(3 * n);
  for (double& x : u) x = rng.uniform(-1, 1);
  for (double& x : th) x = rng.uniform(-1, 1);
  double lambda = 0;
  for (int it = 0; it < 400; ++it) {
    std::vector<double> su(3 * n), st(3 * n), f(3 * n, 0.0), t(3 * n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) {
        su[3 * i + d] = u[3 * i + d] / std::sqrt(m.particles.mass[i]);
        st[3 * i + d] = th[3 * i + d] / std::sqrt(m.particles.inertia[i]);
      }
    m.stiffness_product(su.data(), st.data(), 1.0, f.data(), t.data());  // -K M^-1/2 x
    double norm2 = 0, dot_x = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) {
        const double a = -f[3 * i + d] / std::sqrt(m.particles.mass[i]), b = -t[3 * i + d] / std::sqrt(m.particles.inertia[i]);
        dot_x += a * u[3 * i + d] + b * th[3 * i + d];
        u[3 * i + d] = a;
        th[3 * i + d] = b;
        norm2 += a * a + b * b;
      }
    lambda = dot_x;  // Rayleigh quotient of the previous (unit) iterate
    const double scale = 1.0 / std::sqrt(norm2);
    for (double& x : u) x *= scale;
    for (double& x : th) x *= scale;
  }
  return lambda;
}
}  // namespace

TEST(Volumetric, HighestFrequencyStaysBelowTheTimeStepBound) {
  // b < 0 lowers the stiffness (K <= K of the beams): the critical step is not below today's; b
  // > 0 raises it, and the bound (beams with kn (1 + b)) still covers it.
  auto make = [](double b) {
    Model m = lattice(4, 4, 3, kR, law_with(b), 0.2, 3, true, 1000, 0.2);
    return m;
  };
  Model plain = make(0.0), soft = make(-0.6), stiff = make(0.8);
  const double w_plain = largest_omega2(plain), w_soft = largest_omega2(soft), w_stiff = largest_omega2(stiff);
  EXPECT_LE(w_soft, w_plain * (1 + 1e-9));
  EXPECT_GT(w_stiff, w_plain);
  auto bound = [](Model& m) {
    std::vector<double> lt(m.size(), 0.0), lr(m.size(), 0.0);
    m.bonds[0]->add_frequency_bounds(m.particles, lt.data(), lr.data());
    double b = 0;
    for (std::size_t i = 0; i < m.size(); ++i) b = std::max({b, lt[i], lr[i]});
    return b;
  };
  EXPECT_LE(w_stiff, bound(stiff));
  EXPECT_EQ(bound(soft), bound(plain));
}
