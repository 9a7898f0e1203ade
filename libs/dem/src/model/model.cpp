#include "sfrc/dem/model/model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sfrc::dem {

void Model::forces(double* f, double* m, BondEnergy* energy) {
  const std::size_t n = 3 * particles.size();
  std::fill(f, f + n, 0.0);
  std::fill(m, m + n, 0.0);
  for (auto& set : bonds) set->add_forces(particles, f, m, energy);
}

void Model::forces_and_damping(double* f, double* m, BondEnergy* energy, const Damping& damping) {
  const std::size_t n = 3 * particles.size();
  std::fill(f, f + n, 0.0);
  std::fill(m, m + n, 0.0);
  for (auto& set : bonds) set->add_forces_and_damping(particles, f, m, energy, damping);
}

bool Model::elastic() const {
  return std::all_of(bonds.begin(), bonds.end(), [](const auto& set) { return set->elastic(); });
}

void Model::stiffness_product(const double* u, const double* theta, double scale, double* f, double* m) const {
  for (const auto& set : bonds) set->add_stiffness_product(particles, u, theta, scale, f, m);
}

void Model::split_stiffness_product(SplitVectors& split) const {
  const std::size_t n = particles.size();
  split.f.assign(3 * n, 0.0);
  split.m.assign(3 * n, 0.0);
  stiffness_product(split.u.data(), split.theta.data(), -1.0, split.f.data(), split.m.data());  // f += K [u; theta]
}

void Model::interleaved_stiffness_product(const double* x, double* y, SplitVectors& split) const {
  const std::size_t n = particles.size();
  split.u.resize(3 * n);
  split.theta.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) {
      split.u[3 * i + d] = x[6 * i + d];
      split.theta[3 * i + d] = x[6 * i + 3 + d];
    }
  split_stiffness_product(split);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) {
      y[6 * i + d] = split.f[3 * i + d];
      y[6 * i + 3 + d] = split.m[3 * i + d];
    }
}

std::vector<double> Model::critical_time_steps() const {
  const std::size_t n = particles.size();
  std::vector<double> lt(n, 0.0), lr(n, 0.0), dt(n);
  for (const auto& set : bonds) set->add_frequency_bounds(particles, lt.data(), lr.data());
  for (std::size_t i = 0; i < n; ++i) {
    const double w2 = std::max(lt[i], lr[i]);
    dt[i] = w2 > 0 ? 2.0 / std::sqrt(w2) : std::numeric_limits<double>::infinity();
  }
  return dt;
}

double Model::critical_time_step() const {
  const auto dt = critical_time_steps();
  double m = std::numeric_limits<double>::infinity();
  for (double x : dt) m = std::min(m, x);
  return m;
}

BeamBonds* Model::beams() {
  for (auto& s : bonds)
    if (auto* b = dynamic_cast<BeamBonds*>(s.get())) return b;
  return nullptr;
}
const BeamBonds* Model::beams() const {
  for (const auto& s : bonds)
    if (const auto* b = dynamic_cast<const BeamBonds*>(s.get())) return b;
  return nullptr;
}

std::size_t Model::bond_count() const {
  std::size_t c = 0;
  for (const auto& s : bonds) c += s->size();
  return c;
}
void Model::commit() {
  for (auto& s : bonds) s->commit(particles);
}

double Model::dissipated() const {
  double e = 0;
  for (const auto& s : bonds) e += s->dissipated();
  return e;
}

Momentum momentum(const Particles& p) {
  Momentum r;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const V3 x = load3(&p.x[3 * i]), v = load3(&p.v[3 * i]), w = load3(&p.w[3 * i]);
    const V3 pl = p.mass[i] * v;
    r.linear += pl;
    r.angular += cross(x, pl) + p.inertia[i] * w;
  }
  return r;
}

double kinetic_energy(const Particles& p) {
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const V3 v = load3(&p.v[3 * i]), w = load3(&p.w[3 * i]);
    e += 0.5 * (p.mass[i] * dot(v, v) + p.inertia[i] * dot(w, w));
  }
  return e;
}

}  // namespace sfrc::dem
