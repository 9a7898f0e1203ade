#include "sfrc/dem/boundary/boundary.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sfrc/core/error.hpp"

namespace sfrc::dem {

const char* dof_name(int dof) {
  static const char* names[6] = {"x", "y", "z", "rx", "ry", "rz"};
  return dof >= 0 && dof < 6 ? names[dof] : "?";
}
int dof_index(const std::string& name) {
  for (int d = 0; d < 6; ++d)
    if (name == dof_name(d)) return d;
  return -1;
}

double Motion::u(double t) const {
  switch (kind) {
    case Kind::fixed:
      return 0.0;
    case Kind::velocity:
      if (duration > 0 && t < duration) return value * t * t / (2 * duration);
      return duration > 0 ? value * (t - 0.5 * duration) : value * t;
    case Kind::displacement:
      if (duration <= 0 || t >= duration) return value;
      if (profile == Profile::linear) return value * t / duration;
      {
        const double s = t / duration;
        return value * (s - std::sin(2 * std::numbers::pi * s) / (2 * std::numbers::pi));
      }
  }
  return 0.0;
}

double Motion::du(double t) const {
  switch (kind) {
    case Kind::fixed:
      return 0.0;
    case Kind::velocity:
      return duration > 0 && t < duration ? value * t / duration : value;
    case Kind::displacement:
      // At t = duration (to rounding of the accumulated time) the linear profile still moves:
      // the end of the loading is the left limit.
      if (duration <= 0 || t > duration * (1 + 1e-9)) return 0.0;
      if (profile == Profile::linear) return value / duration;
      return value / duration * (1 - std::cos(2 * std::numbers::pi * t / duration));
  }
  return 0.0;
}

double PointLoad::at(double t) const { return duration > 0 && t < duration ? value * t / duration : value; }

std::uint16_t Boundary::add_motion(const Motion& m) {
  if (motions.size() >= 65535) throw Error("too many distinct boundary motions (65535 at most)");
  motions.push_back(m);
  return static_cast<std::uint16_t>(motions.size() - 1);
}

void Boundary::constrain(std::uint32_t particle, int dof, std::uint16_t motion, double base) {
  constraints.push_back({particle, static_cast<std::uint8_t>(dof), motion, base});
}

void Boundary::load(std::uint32_t particle, int dof, double value, double duration) {
  loads.push_back({particle, static_cast<std::uint8_t>(dof), value, duration});
}

void Boundary::finalise() {
  std::stable_sort(constraints.begin(), constraints.end(), [](const Constraint& a, const Constraint& b) {
    return a.particle != b.particle ? a.particle < b.particle : a.dof < b.dof;
  });
  // A DOF prescribed twice keeps its last motion.
  std::vector<Constraint> unique;
  unique.reserve(constraints.size());
  for (const auto& c : constraints) {
    if (!unique.empty() && unique.back().particle == c.particle && unique.back().dof == c.dof) unique.back() = c;
    else unique.push_back(c);
  }
  constraints.swap(unique);
  std::stable_sort(loads.begin(), loads.end(), [](const PointLoad& a, const PointLoad& b) {
    return a.particle != b.particle ? a.particle < b.particle : a.dof < b.dof;
  });
}

std::vector<std::uint8_t> Boundary::masks(std::size_t n) const {
  std::vector<std::uint8_t> m(n, 0);
  for (const auto& c : constraints)
    if (c.particle < n) m[c.particle] |= static_cast<std::uint8_t>(1u << c.dof);
  return m;
}

std::vector<double> Boundary::displacements(double t) const {
  std::vector<double> u(constraints.size());
  for (std::size_t k = 0; k < constraints.size(); ++k) u[k] = motions[constraints[k].motion].u(t);
  return u;
}

std::vector<double> Boundary::load_vector(double t, std::size_t n) const {
  std::vector<double> f(6 * n, 0.0);
  for (const auto& l : loads) f[6 * l.particle + l.dof] += l.at(t);
  return f;
}

double mean_displacement(const std::vector<double>& x, const std::vector<double>& x0,
                         const std::vector<std::uint32_t>& group, int axis) {
  double s = 0;
  for (auto i : group) s += x[3 * i + axis] - x0[3 * i + axis];
  return group.empty() ? 0.0 : s / static_cast<double>(group.size());
}

double Lever::displacement(const std::vector<double>& x, const std::vector<double>& x0) const {
  return wa * mean_displacement(x, x0, a, axis) - wb * mean_displacement(x, x0, b, axis);
}

void Lever::add_unit_loads(std::vector<double>& loads) const {
  for (auto i : a) loads[6 * i + axis] += wa / static_cast<double>(a.size());
  for (auto i : b) loads[6 * i + axis] -= wb / static_cast<double>(b.size());
}

double Lever::force(double t, const std::vector<Motion>& motions, const std::vector<double>& x,
                    const std::vector<double>& x0) const {
  return stiffness * (motions[motion].u(t) - displacement(x, x0));
}

}  // namespace sfrc::dem
