#pragma once
// Small bonded models for the libs/dem tests: chains, cubic lattices, random rigid motions, and
// the pulled block the linear solvers are compared on.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "sfrc/core/rng.hpp"
#include "sfrc/dem/bonds/beam.hpp"
#include "sfrc/dem/boundary/boundary.hpp"
#include "sfrc/dem/model/model.hpp"
#include "sfrc/dem/solvers/linear_static.hpp"

namespace sfrc::dem::test {

inline double sphere_mass(double R, double rho) { return rho * 4.0 / 3.0 * std::numbers::pi * R * R * R; }

// N particles of radius R on the x axis, touching, with a beam between neighbours.
inline Model chain(std::size_t n, double R, const BeamLaw& law, double rho = 1000.0) {
  Model m;
  for (std::size_t k = 0; k < n; ++k) {
    const double mass = sphere_mass(R, rho);
    m.particles.add(2 * R * static_cast<double>(k), 0, 0, R, mass, 0.4 * mass * R * R);
  }
  std::vector<std::uint32_t> pairs;
  for (std::uint32_t k = 0; k + 1 < n; ++k) pairs.insert(pairs.end(), {k, k + 1});
  m.bonds.push_back(std::make_unique<BeamBonds>(m.particles, pairs, std::vector<std::uint8_t>{}, std::vector<BeamLaw>{law}));
  return m;
}

// The chain's first particle clamped: its six DOFs held at zero (finalised).
inline Boundary clamped_first_particle() {
  Boundary b;
  const auto fixed = b.add_motion({});
  for (int d = 0; d < 6; ++d) b.constrain(0, d, fixed, 0.0);
  b.finalise();
  return b;
}

// nx x ny x nz particles on a cubic lattice of spacing 2R (positions jittered by `jitter` R,
// radii by `radius_jitter`), beams to the 6 face neighbours and, with `diagonals`, to the 12
// edge neighbours within 1.5 spacings.
inline Model lattice(int nx, int ny, int nz, double R, const BeamLaw& law, double jitter = 0.0, std::uint64_t seed = 1,
                     bool diagonals = false, double rho = 1000.0, double radius_jitter = 0.0) {
  Model m;
  Rng rng(seed);
  auto idx = [&](int i, int j, int k) { return static_cast<std::uint32_t>((k * ny + j) * nx + i); };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double r = R * (1.0 + radius_jitter * rng.uniform(-1, 1));
        const double mass = sphere_mass(r, rho);
        m.particles.add(2 * R * i + jitter * R * rng.uniform(-1, 1), 2 * R * j + jitter * R * rng.uniform(-1, 1),
                        2 * R * k + jitter * R * rng.uniform(-1, 1), r, mass, 0.4 * mass * r * r);
      }
  std::vector<std::uint32_t> pairs;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (int dk = 0; dk <= 1; ++dk)
          for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
              const int s = std::abs(di) + std::abs(dj) + std::abs(dk);
              if (s == 0 || (s > 1 && !diagonals) || s > 2) continue;
              if (dk == 0 && (dj < 0 || (dj == 0 && di < 0))) continue;  // each pair once
              const int a = i + di, b = j + dj, c = k + dk;
              if (a < 0 || a >= nx || b < 0 || b >= ny || c >= nz) continue;
              pairs.insert(pairs.end(), {idx(i, j, k), idx(a, b, c)});
            }
  m.bonds.push_back(std::make_unique<BeamBonds>(m.particles, pairs, std::vector<std::uint8_t>{}, std::vector<BeamLaw>{law}));
  return m;
}

inline Q4 random_rotation(Rng& rng) {
  return normalised({rng.normal(), rng.normal(), rng.normal(), rng.normal()});
}

// Moves every particle rigidly: x -> c + R (x - c) + t, q -> r q.
inline void rigid_motion(Particles& p, Q4 r, V3 centre, V3 t) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    store3(&p.x[3 * i], centre + rotate(r, load3(&p.x[3 * i]) - centre) + t);
    store4(&p.q[4 * i], normalised(r * load4(&p.q[4 * i])));
  }
}

inline double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t k = 0; k < a.size(); ++k) m = std::max(m, std::fabs(a[k] - b[k]));
  return m;
}

inline double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

// The particles within `layer` of the bottom (z = 0) clamped, those within `layer` of the top
// pulled along z by `u` over `duration` (smooth profile).
inline Boundary pull(const Model& m, double u, double duration, double layer) {
  Boundary b;
  const auto fixed = b.add_motion({});
  Motion mo;
  mo.kind = Motion::Kind::displacement;
  mo.value = u;
  mo.duration = duration;
  mo.profile = Motion::Profile::smooth;
  const auto up = b.add_motion(mo);
  double zmax = 0;
  for (std::size_t i = 0; i < m.size(); ++i) zmax = std::max(zmax, m.particles.x[3 * i + 2]);
  for (std::size_t i = 0; i < m.size(); ++i) {
    const double z = m.particles.x[3 * i + 2];
    if (z < layer)
      for (int d = 0; d < 6; ++d) b.constrain(static_cast<std::uint32_t>(i), d, fixed, m.particles.x[3 * i + d % 3]);
    if (z > zmax - layer) b.constrain(static_cast<std::uint32_t>(i), uz, up, z);
  }
  return b;
}

// The 10 x 8 x 6 block of particles of radius R (480, with diagonals) in a configuration away
// from the reference one (chords turned): the linear solvers' common test model.
inline Model turned_block(double R, const BeamLaw& law) {
  Model m = lattice(10, 8, 6, R, law, 0.2, 3, true, 1000, 0.2);
  Rng rng(5);
  for (double& x : m.particles.x) x += 2e-3 * R * rng.uniform(-1, 1);
  return m;
}

// A block pulled along z at its top (its bottom clamped), with a point force and a moment inside,
// solved to a residual of 1e-12 and a reaction balance of 1e-9.
inline LinearSolution solve_pulled_block(const Model& m, double R, LinearSettings::Method method,
                                         LinearSettings::Operator stiffness = LinearSettings::Operator::automatic,
                                         bool implicit_prolongator = false) {
  Boundary b = pull(m, 1e-6, 1.0, 0.6 * R);
  b.finalise();
  std::vector<double> loads(6 * m.size(), 0.0);
  loads[6 * (m.size() / 2) + ux] = 1e-2;
  loads[6 * (m.size() / 3) + ry] = 1e-6;
  LinearSettings s;
  s.method = method;
  s.stiffness = stiffness;
  s.tolerance = 1e-12;
  s.balance_tolerance = 1e-9;
  s.max_iterations = 20000;
  s.amg.coarse_size = 20;  // three levels on 480 particles
  s.amg.implicit_prolongator = implicit_prolongator;
  return solve_linear(m, b, b.displacements(1.0), loads, s);
}

}  // namespace sfrc::dem::test
