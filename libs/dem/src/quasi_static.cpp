#include "sfrc/dem/quasi_static.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"

namespace sfrc::dem {

QuasiStaticSolver::QuasiStaticSolver(Model& model, Boundary boundary, const QuasiStaticSettings& s,
                                     const LinearSettings& linear)
    : model_(model), boundary_(std::move(boundary)), settings_(s), linear_(linear) {
  boundary_.finalise();
  applied_.assign(boundary_.constraints.size(), 0.0);
  reaction_.assign(boundary_.constraints.size(), 0.0);
  // Constraints start where the particles are (translations: relative to their base).
  for (std::size_t k = 0; k < boundary_.constraints.size(); ++k) {
    const auto& c = boundary_.constraints[k];
    if (c.dof < 3) applied_[k] = model_.particles.x[3 * c.particle + c.dof] - c.base;
  }
  residual(0.0, &bond_energy_);
}

std::vector<double> QuasiStaticSolver::residual(double t, BondEnergy* energy) {
  const std::size_t n = model_.size();
  std::vector<double> f(3 * n), m(3 * n), r(6 * n, 0.0);
  if (energy) *energy = BondEnergy{};
  model_.forces(f.data(), m.data(), energy);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) {
      r[6 * i + d] = f[3 * i + d];
      r[6 * i + 3 + d] = m[3 * i + d];
    }
  for (const auto& l : boundary_.loads) r[6 * l.particle + l.dof] += l.at(t);
  return r;
}

IncrementReport QuasiStaticSolver::advance_to(double t) {
  IncrementReport rep;
  rep.time = t;
  const std::size_t n = model_.size();
  const std::vector<double> loads = boundary_.load_vector(t, n);
  std::vector<double> load_motion(boundary_.loads.size(), 0.0);
  // Newton on the secant stiffness of the current configuration, rebuilt at every iteration
  // (the co-rotational frames turn with the structure; a stiffness kept from the start of the
  // increment diverges on slender bodies, where axial forces from the rotation are large).
  std::unique_ptr<LinearSystem> system;
  std::vector<double> previous_reaction = reaction_;
  std::vector<double> delta(boundary_.constraints.size(), 0.0), moved(boundary_.constraints.size(), 0.0);
  for (std::size_t k = 0; k < delta.size(); ++k) delta[k] = boundary_.motions[boundary_.constraints[k].motion].u(t) - applied_[k];
  double reaction_scale = 0, previous_residual = 0;
  bool refactor = true;
  for (int it = 1;; ++it) {
    std::vector<double> r = residual(t, &bond_energy_);
    for (std::size_t k = 0; k < boundary_.constraints.size(); ++k) {
      const auto& c = boundary_.constraints[k];
      reaction_[k] = -r[6 * c.particle + c.dof];
      r[6 * c.particle + c.dof] = 0.0;
    }
    if (it > 1) {
      double rr = 0, scale = 0;
      for (double x : r) rr += x * x;
      for (double x : reaction_) scale += x * x;
      for (double x : loads) scale += x * x;
      reaction_scale = std::sqrt(scale);
      rep.residual = reaction_scale > 0 ? std::sqrt(rr) / reaction_scale : std::sqrt(rr);
      rep.balance = reaction_balance(model_.particles, boundary_, reaction_, loads);
      rep.iterations = it - 1;
      spdlog::debug("t = {:.6g}, Newton iteration {}: out-of-balance {:.3e}, reaction balance {:.3e}", t, it - 1,
                    rep.residual, rep.balance);
      if (rep.residual <= settings_.tolerance && rep.balance <= std::max(settings_.tolerance, 1e3 * 2.2e-16)) break;
      refactor = settings_.stiffness == QuasiStaticSettings::Stiffness::every_iteration ||
                 (settings_.stiffness == QuasiStaticSettings::Stiffness::adaptive && it > 2 &&
                  rep.residual > 0.5 * previous_residual);
      previous_residual = rep.residual;
      if (it > settings_.max_iterations)
        throw Error(ErrorContext{"", "quasi_static.max_iterations", std::to_string(settings_.max_iterations),
                                 "more iterations, smaller increments (quasi_static.increments) or a looser tolerance"},
                    fmt::format("Newton did not converge at t = {:.6g}: out-of-balance force {:.3g} of the reactions "
                                "(tolerance {:.3g}), reaction balance {:.3g}",
                                t, rep.residual, settings_.tolerance, rep.balance));
    }
    // Solve K du = r with the prescribed increments (first iteration only).
    const std::vector<double> prescribed = it == 1 ? delta : std::vector<double>(delta.size(), 0.0);
    if (!system || refactor) system = std::make_unique<LinearSystem>(model_, boundary_, linear_);
    refactor = false;
    const LinearSolution s = system->solve(prescribed, r);
    rep.linear_iterations += s.report.iterations;
    last_linear_ = s.report;
    apply_increment(model_, s.u, s.theta);
    for (std::size_t k = 0; k < boundary_.loads.size(); ++k) {
      const auto& l = boundary_.loads[k];
      load_motion[k] += l.dof < 3 ? s.u[3 * l.particle + l.dof] : s.theta[3 * l.particle + l.dof - 3];
    }
    if (it == 1)
      for (std::size_t k = 0; k < delta.size(); ++k) moved[k] = delta[k];
  }
  for (std::size_t k = 0; k < applied_.size(); ++k) applied_[k] += moved[k];
  // External work of the supports (trapezoid) and of the loads.
  for (std::size_t k = 0; k < reaction_.size(); ++k) external_ += 0.5 * (previous_reaction[k] + reaction_[k]) * moved[k];
  for (std::size_t k = 0; k < boundary_.loads.size(); ++k)
    external_ += 0.5 * (boundary_.loads[k].at(t_) + boundary_.loads[k].at(t)) * load_motion[k];
  model_.commit();
  t_ = t;
  return rep;
}

Energies QuasiStaticSolver::energies() {
  Energies e;
  e.external = external_;
  e.elastic = bond_energy_.total();
  e.bonds = bond_energy_;
  e.dissipated = model_.dissipated();
  return e;
}

}  // namespace sfrc::dem
