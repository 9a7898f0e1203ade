#include "sfrc/dem/model/particles.hpp"

#include <algorithm>
#include <limits>

namespace sfrc::dem {

void Particles::add(double px, double py, double pz, double r, double m, double rotational_inertia, std::uint8_t ph) {
  x.insert(x.end(), {px, py, pz});
  x0.insert(x0.end(), {px, py, pz});
  v.insert(v.end(), {0.0, 0.0, 0.0});
  w.insert(w.end(), {0.0, 0.0, 0.0});
  q.insert(q.end(), {1.0, 0.0, 0.0, 0.0});
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(rotational_inertia);
  phase.push_back(ph);
  id.push_back(static_cast<std::uint32_t>(id.size()));
}

void Particles::resize(std::size_t n) {
  const std::size_t old = size();
  x.resize(3 * n, 0.0);
  x0.resize(3 * n, 0.0);
  v.resize(3 * n, 0.0);
  w.resize(3 * n, 0.0);
  q.resize(4 * n, 0.0);
  for (std::size_t i = old; i < n; ++i) q[4 * i] = 1.0;
  radius.resize(n, 0.0);
  mass.resize(n, 0.0);
  inertia.resize(n, 0.0);
  phase.resize(n, 0);
  id.resize(n, 0);
  for (std::size_t i = old; i < n; ++i) id[i] = static_cast<std::uint32_t>(i);
}

namespace {
template <class T>
void permute_array(std::vector<T>& a, const std::vector<std::uint32_t>& order, std::size_t width) {
  std::vector<T> out(a.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    for (std::size_t c = 0; c < width; ++c) out[width * k + c] = a[width * order[k] + c];
  a.swap(out);
}
}  // namespace

void Particles::permute(const std::vector<std::uint32_t>& order) {
  permute_array(x, order, 3);
  permute_array(x0, order, 3);
  permute_array(v, order, 3);
  permute_array(w, order, 3);
  permute_array(q, order, 4);
  permute_array(radius, order, 1);
  permute_array(mass, order, 1);
  permute_array(inertia, order, 1);
  permute_array(phase, order, 1);
  permute_array(id, order, 1);
}

Extent extent(const Particles& p) {
  Extent e;
  const double inf = std::numeric_limits<double>::infinity();
  e.lo = {inf, inf, inf};
  e.hi = {-inf, -inf, -inf};
  double r = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int a = 0; a < 3; ++a) {
      e.lo[a] = std::min(e.lo[a], p.x0[3 * i + a] - p.radius[i]);
      e.hi[a] = std::max(e.hi[a], p.x0[3 * i + a] + p.radius[i]);
    }
    r += p.radius[i];
  }
  e.mean_radius = p.size() ? r / static_cast<double>(p.size()) : 0.0;
  return e;
}

}  // namespace sfrc::dem
