#include "sfrc/dem/solvers/quasi_static.hpp"

#include <limits>
#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/dem/bonds/beam.hpp"
#include "sfrc/dem/bonds/interface_links.hpp"
#include "sfrc/dem/model/state.hpp"
#include "sfrc/io/h5.hpp"
#include "sfrc/dem/linalg/gmres.hpp"
#include "sfrc/dem/solvers/woodbury_system.hpp"

namespace sfrc::dem {

namespace {

// Newton matrices: broken links keep this fraction of their stiffness (a particle held only by
// them stays regular; the forces do not see it).
constexpr double kMatrixFloor = 1e-9;

// matrix: preconditioned: Krylov vectors GMRES keeps between restarts.
constexpr int kGmresRestart = 40;
// matrix: preconditioned, multigrid: the least strength of connection its aggregation keeps.
// Broken links keep the matrix floor, and aggregates across the crack would tie the rigid-body
// modes of its two faces together: with every connection kept the 5,000-particle DCB's solves
// went from 30 GMRES iterations to 250 as the crack grew, with this threshold they stayed near
// 17 (docs/validation.md).
constexpr double kCrackStrength = 0.01;

// The beams' geometric stiffness in the Newton matrices and in the products of their solves, for
// the scope's life (the forces that the residual evaluates never see it).
struct GeometricScope {
  const std::vector<BeamBonds*>& beams;
  explicit GeometricScope(const std::vector<BeamBonds*>& b) : beams(b) {
    for (auto* set : beams) set->set_geometric_stiffness(true);
  }
  ~GeometricScope() {
    for (auto* set : beams) set->set_geometric_stiffness(false);
  }
  GeometricScope(const GeometricScope&) = delete;
  GeometricScope& operator=(const GeometricScope&) = delete;
};

// The convergence measures of an iterate: the out-of-balance force of the free DOFs (r, with
// the prescribed rows zeroed) over the scale of the reactions and loads, and their balance.
void measure(const std::vector<double>& r, const std::vector<double>& reactions, const std::vector<double>& loads,
             const Particles& p, const Boundary& b, IncrementReport& rep) {
  double rr = 0, scale = 0;
  for (double x : r) rr += x * x;
  for (double x : reactions) scale += x * x;
  for (double x : loads) scale += x * x;
  scale = std::sqrt(scale);
  rep.residual = scale > 0 ? std::sqrt(rr) / scale : std::sqrt(rr);
  rep.balance = reaction_balance(p, b, reactions, loads);
}

// Equilibrium reached: the out-of-balance force and the balance of reactions within tolerance.
bool balanced(const IncrementReport& rep, double tolerance) {
  return rep.residual <= tolerance && rep.balance <= std::max(tolerance, 1e3 * 2.2e-16);
}

// Newton did not converge within max_iterations at `where` ("t = ..." or "lambda = ...").
Error not_converged(const std::string& where, const IncrementReport& rep, const QuasiStaticSettings& s,
                    const std::string& allowed) {
  return Error(ErrorContext{"", "quasi_static.max_iterations", std::to_string(s.max_iterations), allowed},
               fmt::format("Newton did not converge at {}: out-of-balance force {:.3g} of the reactions (tolerance "
                           "{:.3g}), reaction balance {:.3g}",
                           where, rep.residual, s.tolerance, rep.balance));
}

// Whether iteration `it` rebuilds the Newton matrix: always, or (adaptive) when the last
// iteration reduced the out-of-balance force by less than half.
bool refactor_due(QuasiStaticSettings::Stiffness stiffness, int it, double residual, double previous_residual) {
  return stiffness == QuasiStaticSettings::Stiffness::every_iteration ||
         (stiffness == QuasiStaticSettings::Stiffness::adaptive && it > 2 && residual > 0.5 * previous_residual);
}

// The line search of a Newton step from its start (the iterate take(0) would give) along the
// step d: when d is a descent direction of the potential energy (s(0) > 0, s(alpha) = d . r(x +
// alpha d) its slope, the work of the out-of-balance force along the step), alpha brings the
// slope down to 0.8 s(0) by regula falsi (Crisfield 1991, sec. 9.5): it finds the active set of
// contacts and softening links that a full step overshoots. Otherwise, and in a two-cycle, the
// step is halved while it raises the out-of-balance force, and the best fraction kept. Called
// after take(1); returns the fraction taken (the model is left there).
template <class Take, class Evaluate, class Work>
double line_search(int halvings, double s0, bool cycling, double start_residual, IncrementReport& rep, Take&& take,
                   Evaluate&& evaluate, Work&& work_along_step) {
  double alpha = 1;
  double s1 = work_along_step(evaluate());
  if (s0 > 0 && s1 < -0.8 * s0 && !cycling) {
    double lo = 0, s_lo = s0, hi = 1, s_hi = s1;
    for (int h = 1; h <= halvings; ++h) {
      alpha = std::clamp(lo - s_lo * (hi - lo) / (s_hi - s_lo), lo + 0.05 * (hi - lo), hi - 0.05 * (hi - lo));
      take(alpha);
      s1 = work_along_step(evaluate());
      if (std::fabs(s1) <= 0.8 * s0) break;
      if (s1 > 0) lo = alpha, s_lo = s1;
      else hi = alpha, s_hi = s1;
    }
  } else if (s0 <= 0 || cycling) {
    double best = rep.residual, best_alpha = 1, tried = 1;
    for (int h = 1; h <= halvings && rep.residual > start_residual; ++h) {
      tried = std::ldexp(1.0, -h);
      take(tried);
      evaluate();
      if (rep.residual < best) best = rep.residual, best_alpha = tried;
    }
    if (best_alpha != tried) take(best_alpha);
    alpha = best_alpha;
  }
  if (alpha < 1) {
    ++rep.line_searches;
    spdlog::trace("line search keeps {:.3g} of the step (slope {:.3e} from {:.3e})", alpha, s1, s0);
  }
  return alpha;
}

}  // namespace

QuasiStaticSolver::QuasiStaticSolver(Model& model, Boundary boundary, const QuasiStaticSettings& s,
                                     const LinearSettings& linear)
    : model_(model), boundary_(std::move(boundary)), settings_(s), linear_(linear) {
  // The Newton matrices are built with a floor on the softening links' stiffness
  // (LinkMatrixScope) that the bonds' own product does not see: they are assembled.
  linear_.stiffness = LinearSettings::Operator::assembled;
  boundary_.finalise();
  if (boundary_.levers.size() > 1)
    throw Error(ErrorContext{"", "solver", "quasi-static", "a scene with at most one lever, or solver: explicit"},
                "the quasi-static solver takes one lever");
  if (!boundary_.levers.empty()) {
    // The matrices are the bonds'; the lever enters each solve (lever_corrected).
    lever_ = boundary_.levers[0];
    boundary_.levers.clear();
    if (!(lever_->stiffness > 0)) throw Error("the lever has no stiffness");
    lever_g_.assign(6 * model_.size(), 0.0);
    lever_->add_unit_loads(lever_g_);
  }
  applied_.assign(boundary_.constraints.size(), 0.0);
  reaction_.assign(boundary_.constraints.size(), 0.0);
  // Constraints start where the particles are (translations: relative to their base).
  for (std::size_t k = 0; k < boundary_.constraints.size(); ++k) {
    const auto& c = boundary_.constraints[k];
    if (c.dof < 3) applied_[k] = model_.particles.x[3 * c.particle + c.dof] - c.base;
  }
  // The beams' geometric stiffness in advance_to's Newton matrices. A stressed structure's
  // geometric stiffness resists a rigid rotation of its forces, so the reactions of a solve with
  // it do not balance: its iterative solves stop on the residual alone (Newton's out-of-balance
  // force, measured on the forces, is the check of the iterate).
  for (const auto& set : model_.bonds)
    if (auto* beams = dynamic_cast<BeamBonds*>(set.get())) beams_.push_back(beams);
  balance_linear_ = linear_;
  if (!beams_.empty()) balance_linear_.balance_tolerance = std::numeric_limits<double>::infinity();
  if (s.control == QuasiStaticSettings::Control::displacement && s.damage != QuasiStaticSettings::Damage::newton)
    for (const auto& set : model_.bonds)
      if (auto* l = dynamic_cast<InterfaceLinks*>(set.get())) {
        l->set_damage_hold(true);
        held_links_.push_back(l);
      }
  residual(boundary_.load_vector(0.0, model_.size()), &bond_energy_);
  if (s.control != QuasiStaticSettings::Control::displacement) {
    const std::string name = s.control == QuasiStaticSettings::Control::crack_tip ? "crack-tip" : "dissipation";
    for (const auto& set : model_.bonds)
      if (auto* l = dynamic_cast<InterfaceLinks*>(set.get())) links_.push_back(l);
    if (links_.empty())
      throw Error(ErrorContext{"", "quasi_static.control", name, "displacement, or a scene with interface links"},
                  name + " control follows the damage of interface links, and the model has none");
    for (const auto& mo : boundary_.motions)
      if (mo.kind == Motion::Kind::velocity)
        throw Error(ErrorContext{"", "quasi_static.control", name, "displacement, or prescribed displacements"},
                    name + " control scales prescribed displacements, and a motion is an imposed velocity");
    if (s.matrix != QuasiStaticSettings::Matrix::factorised && solves_directly(linear_, model_.size()))
      updated_ = std::make_unique<WoodburySystem>(boundary_, linear_, links_);
    if (s.matrix == QuasiStaticSettings::Matrix::preconditioned) {
      // S = diag(K)^-1/2 of the initial stiffness: the units of the Krylov norms.
      krylov_scale_.assign(6 * model_.size(), 0.0);
      for (const auto& set : model_.bonds)
        set->for_each_element(model_.particles, [&](std::uint32_t i, std::uint32_t j, const double* k) {
          for (int d = 0; d < 6; ++d) {
            krylov_scale_[6 * i + d] += k[13 * d];
            krylov_scale_[6 * j + d] += k[13 * (6 + d)];
          }
        });
      for (double& v : krylov_scale_) v = v > 0 ? 1.0 / std::sqrt(v) : 1.0;
    }
  }
}

QuasiStaticSolver::~QuasiStaticSolver() {
  for (auto* l : held_links_) l->set_damage_hold(false);
}

int QuasiStaticSolver::factorisations() const {
  return factorisations_before_ + (updated_ ? updated_->factorisations() : factorisations_);
}
int QuasiStaticSolver::column_solves() const { return column_solves_before_ + (updated_ ? updated_->column_solves() : 0); }

void QuasiStaticSolver::save(io::Group& g) const {
  save_model_state(g, model_);
  io::Group s = g.create_group("quasi_static");
  s.set_attribute("time", t_);
  s.set_attribute("load_factor", lambda_);
  s.set_attribute("external_work", external_);
  s.set_attribute("released_by_damage_events", released_);
  s.set_attribute("factorisations", static_cast<std::int64_t>(factorisations()));
  s.set_attribute("column_solves", static_cast<std::int64_t>(column_solves()));
  s.write("applied", applied_, {applied_.size()}, "m or rad");
  s.write("reaction", reaction_, {reaction_.size()}, "N or N m");
  if (preconditioner_state_) {
    io::Group k = s.create_group("preconditioner");
    k.copy_group(preconditioner_state_->group("state"), "state");
    k.set_attribute("refresh_due", static_cast<std::int64_t>(refresh_due_));
    k.set_attribute("newton_tangent", static_cast<std::int64_t>(newton_tangent_));
    k.set_attribute("first_krylov_iterations", static_cast<std::int64_t>(first_krylov_iterations_));
    if (updated_) {
      io::Group changed = k.create_group("changed_links");
      updated_->save(changed);
    }
  }
}

void QuasiStaticSolver::load(const io::Group& g) {
  load_model_state(g, model_);
  const io::Group s = g.group("quasi_static");
  t_ = s.attribute_number("time");
  lambda_ = s.attribute_number("load_factor");
  external_ = s.attribute_number("external_work");
  released_ = s.has_attribute("released_by_damage_events") ? s.attribute_number("released_by_damage_events") : 0.0;
  factorisations_before_ = static_cast<int>(s.attribute_integer("factorisations", 0, std::numeric_limits<int>::max()));
  column_solves_before_ = static_cast<int>(s.attribute_integer("column_solves", 0, std::numeric_limits<int>::max()));
  applied_ = s.read<double>("applied", {applied_.size()});
  reaction_ = s.read<double>("reaction", {reaction_.size()});
  if (!krylov_scale_.empty() && s.exists("preconditioner")) restore_preconditioner(g, s.group("preconditioner"));
  residual({}, &bond_energy_);  // the elastic energy (and the links' trial state) of the loaded state
}

double QuasiStaticSolver::lever_force(double u) const {
  return lever_ ? lever_->stiffness * (u - lever_->displacement(model_.particles.x, model_.particles.x0)) : 0.0;
}

void QuasiStaticSolver::add_lever_force(std::vector<double>& loads, double u) const {
  if (!lever_) return;
  const double F = lever_force(u);
  for (auto i : lever_->a) loads[6 * i + lever_->axis] += F * lever_g_[6 * i + lever_->axis];
  for (auto i : lever_->b) loads[6 * i + lever_->axis] += F * lever_g_[6 * i + lever_->axis];
}

LinearSolution QuasiStaticSolver::lever_corrected(LinearSolution s) const {
  if (!lever_) return s;
  double gs = 0, gh = 0;
  for (std::size_t i = 0; i < model_.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      gs += lever_g_[6 * i + d] * s.u[3 * i + d];
      gh += lever_g_[6 * i + d] * lever_h_.u[3 * i + d];
    }
  const double k = lever_->stiffness, alpha = k * gs / (1 + k * gh);
  for (std::size_t j = 0; j < s.u.size(); ++j) {
    s.u[j] -= alpha * lever_h_.u[j];
    s.theta[j] -= alpha * lever_h_.theta[j];
  }
  for (std::size_t j = 0; j < s.reactions.size(); ++j) s.reactions[j] -= alpha * lever_h_.reactions[j];
  return s;
}

std::vector<double> QuasiStaticSolver::residual(const std::vector<double>& loads, BondEnergy* energy) {
  const std::size_t n = model_.size();
  std::vector<double> f(3 * n), m(3 * n);
  if (energy) *energy = BondEnergy{};
  model_.forces(f.data(), m.data(), energy);
  std::vector<double> r = interleave_dofs(f, m);
  for (std::size_t k = 0; k < loads.size(); ++k) r[k] += loads[k];
  return r;
}

void QuasiStaticSolver::balance(double t, const std::vector<double>& prescribed, const std::vector<double>& point_loads,
                                double lever_u, std::vector<double>& load_motion, IncrementReport& rep) {
  // Newton on the secant stiffness of the current configuration, rebuilt at every iteration
  // (the co-rotational frames turn with the structure; a stiffness kept from the start of the
  // increment diverges on slender bodies, where axial forces from the rotation are large).
  std::unique_ptr<LinearSystem> system;
  const std::vector<double> zero(prescribed.size(), 0.0);
  const GeometricScope geometric(beams_);
  // The out-of-balance force with the constraints' reactions taken out (rep's measures updated).
  auto evaluate = [&] {
    std::vector<double> loads = point_loads;
    add_lever_force(loads, lever_u);
    std::vector<double> r = residual(loads, &bond_energy_);
    for (std::size_t k = 0; k < boundary_.constraints.size(); ++k) {
      const auto& c = boundary_.constraints[k];
      reaction_[k] = -r[6 * c.particle + c.dof];
      r[6 * c.particle + c.dof] = 0.0;
    }
    measure(r, reaction_, loads, model_.particles, boundary_, rep);
    return r;
  };
  double previous_residual = 0, residual_two_back = 0;
  bool refactor = true;
  std::vector<double> x_start, q_start;
  for (int it = 1;; ++it) {
    std::vector<double> r = evaluate();
    bool cycling = false;
    if (it > 1) {
      ++rep.iterations;
      spdlog::debug("t = {:.6g}, Newton iteration {}: out-of-balance {:.3e}, reaction balance {:.3e}", t, it - 1,
                    rep.residual, rep.balance);
      if (balanced(rep, settings_.tolerance)) return;
      refactor = refactor_due(settings_.stiffness, it, rep.residual, previous_residual);
      // A two-cycle (the out-of-balance force of two iterations ago again): a broken link's contact
      // switching between two iterates; the step is then halved (below).
      cycling = it > 3 && std::fabs(rep.residual - residual_two_back) <= 1e-3 * rep.residual;
      residual_two_back = previous_residual;
      previous_residual = rep.residual;
      if (it > settings_.max_iterations)
        throw not_converged(fmt::format("t = {:.6g}", t), rep, settings_,
                            "more iterations, smaller increments (quasi_static.increments) or a looser tolerance");
    }
    // Solve K du = r with the prescribed increments (first iteration only).
    if (!system || refactor) {
      system = std::make_unique<LinearSystem>(model_, boundary_, balance_linear_);
      if (lever_) lever_h_ = system->solve(zero, lever_g_);
    }
    refactor = false;
    const LinearSolution s = lever_corrected(system->solve(it == 1 ? prescribed : zero, r));
    rep.linear_iterations += s.report.iterations;
    last_linear_ = s.report;
    double alpha = 1;
    if (cycling && settings_.line_search > 0) {
      // Halve the step while it raises the out-of-balance force, and keep the best fraction.
      const double start_residual = rep.residual;
      x_start = model_.particles.x;
      q_start = model_.particles.q;
      std::vector<double> su(s.u.size()), stheta(s.theta.size());
      auto take = [&](double fraction) {
        model_.particles.x = x_start;
        model_.particles.q = q_start;
        for (std::size_t k = 0; k < su.size(); ++k) su[k] = fraction * s.u[k], stheta[k] = fraction * s.theta[k];
        apply_increment(model_, su, stheta);
      };
      double best = std::numeric_limits<double>::infinity();
      for (int h = 0; h <= settings_.line_search; ++h) {
        const double fraction = std::ldexp(1.0, -h);
        take(fraction);
        evaluate();
        if (rep.residual < best) best = rep.residual, alpha = fraction;
        if (rep.residual < start_residual) break;
      }
      take(alpha);
      ++rep.line_searches;
      spdlog::trace("two-cycle: the line search keeps {:.3g} of the step", alpha);
    } else {
      apply_increment(model_, s.u, s.theta);
    }
    for (std::size_t k = 0; k < boundary_.loads.size(); ++k) {
      const auto& l = boundary_.loads[k];
      load_motion[k] += alpha * (l.dof < 3 ? s.u[3 * l.particle + l.dof] : s.theta[3 * l.particle + l.dof - 3]);
    }
  }
}

IncrementReport QuasiStaticSolver::advance_to(double t) {
  IncrementReport rep;
  rep.time = t;
  const std::size_t n = model_.size();
  const std::vector<double> point_loads = boundary_.load_vector(t, n);
  std::vector<double> load_motion(boundary_.loads.size(), 0.0);
  const double lever_u0 = lever_ ? boundary_.motions[lever_->motion].u(t_) : 0.0;
  const double lever_u = lever_ ? boundary_.motions[lever_->motion].u(t) : 0.0;
  const double lever_F0 = lever_force(lever_u0), lever_d0 = lever_ ? lever_->displacement(model_.particles.x, model_.particles.x0) : 0.0;
  const std::vector<double> previous_reaction = reaction_;
  std::vector<double> delta(boundary_.constraints.size(), 0.0);
  for (std::size_t k = 0; k < delta.size(); ++k) delta[k] = boundary_.motions[boundary_.constraints[k].motion].u(t) - applied_[k];
  balance(t, delta, point_loads, lever_u, load_motion, rep);
  for (std::size_t k = 0; k < applied_.size(); ++k) applied_[k] += delta[k];
  // External work of the supports (trapezoid) and of the loads.
  for (std::size_t k = 0; k < reaction_.size(); ++k) external_ += 0.5 * (previous_reaction[k] + reaction_[k]) * delta[k];
  for (std::size_t k = 0; k < boundary_.loads.size(); ++k)
    external_ += 0.5 * (boundary_.loads[k].at(t_) + boundary_.loads[k].at(t)) * load_motion[k];
  if (lever_)
    external_ += 0.5 * (lever_F0 + lever_force(lever_u)) *
                 (lever_->displacement(model_.particles.x, model_.particles.x0) - lever_d0);
  // Staggered damage: advance the held links' damage to what the balanced state gives them and
  // balance again at the same motions, until none grows. The prescribed motions do not move (no
  // work of the supports); the point loads' and the lever's work along their points' motion is
  // counted.
  const std::vector<double> none(delta.size(), 0.0);
  for (;;) {
    const double energy_before = bond_energy_.total() + model_.dissipated();  // held links have no trial dissipation
    std::size_t grown = 0;
    for (auto* links : held_links_) grown += links->advance_held_damage(model_.particles, settings_.damage_step);
    if (grown == 0) break;
    if (++rep.event_rounds > settings_.max_damage_rounds)
      throw Error(ErrorContext{"", "quasi_static.max_damage_rounds", std::to_string(settings_.max_damage_rounds),
                               "more rounds, smaller increments, or a larger quasi_static.damage_step"},
                  fmt::format("t = {:.6g}: link damage still grows after {} re-balances ({} links in this increment)", t,
                              settings_.max_damage_rounds, rep.damage_events + static_cast<int>(grown)));
    rep.damage_events += static_cast<int>(grown);
    std::vector<double> moved(boundary_.loads.size(), 0.0);
    const double lever_before = lever_ ? lever_->displacement(model_.particles.x, model_.particles.x0) : 0.0;
    balance(t, none, point_loads, lever_u, moved, rep);
    double work = 0;
    for (std::size_t k = 0; k < boundary_.loads.size(); ++k) work += boundary_.loads[k].at(t) * moved[k];
    if (lever_) work += lever_force(lever_u) * (lever_->displacement(model_.particles.x, model_.particles.x0) - lever_before);
    external_ += work;
    released_ += energy_before + work - (bond_energy_.total() + model_.dissipated());
  }
  model_.commit();
  t_ = t;
  return rep;
}

IncrementReport QuasiStaticSolver::follow(double end) {
  const std::size_t n = model_.size();
  if (pattern_.empty() && !boundary_.constraints.empty()) {
    pattern_.resize(boundary_.constraints.size());
    for (std::size_t k = 0; k < pattern_.size(); ++k) {
      const Motion& mo = boundary_.motions[boundary_.constraints[k].motion];
      pattern_[k] = mo.u(end) - mo.u(0.0);
    }
  }
  if (unit_loads_.empty()) {
    unit_loads_ = unit_rhs_ = boundary_.load_vector(end, n);
    if (lever_) {
      const Motion& mo = boundary_.motions[lever_->motion];
      lever_end_ = mo.u(end) - mo.u(0.0);
      for (std::size_t k = 0; k < unit_rhs_.size(); ++k) unit_rhs_[k] += lever_->stiffness * lever_end_ * lever_g_[k];
    }
  }
  // The state to go back to when an increment fails (damage is recomputed from the committed
  // history at the next force evaluation).
  const std::vector<double> x = model_.particles.x, q = model_.particles.q, applied = applied_, reaction = reaction_;
  const double lambda = lambda_;
  auto restore = [&] {
    model_.particles.x = x;
    model_.particles.q = q;
    // The links' trial damage back to the committed state (the retry's first matrix uses it).
    std::vector<double> loads = unit_loads_;
    for (double& f : loads) f *= lambda;
    add_lever_force(loads, lambda * lever_end_);
    residual(loads, &bond_energy_);
    applied_ = applied;
    reaction_ = reaction;
    lambda_ = lambda;
  };
  FollowStep step = FollowStep::normal;
  for (int cut = 0;; ++cut) {
    try {
      IncrementReport rep = follow_once(end, std::ldexp(1.0, -cut), cut > 0 ? FollowStep::retry : step);
      rep.cutbacks = cut;
      return rep;
    } catch (const PastTheEnd&) {
      // The constraint's increment ends past lambda = 1: the last one goes to lambda = 1 by the
      // load factor, or (when that fails: a snap-back at the end) ends past it after all.
      restore();
      spdlog::debug("lambda = {:.6g}: the increment ends past the final displacement; to it by the load factor", lambda);
      try {
        return follow_once(end, 1.0, FollowStep::to_end);
      } catch (const Error& e) {
        spdlog::debug("lambda = {:.6g}: no load-factor step to the end ({})", lambda, e.what());
        restore();
        step = FollowStep::past_the_end;
        --cut;
      }
    } catch (const Error& e) {
      if (cut >= settings_.cutbacks) throw;
      spdlog::debug("lambda = {:.6g}: increment failed ({}); again with step x {}", lambda, e.what(), std::ldexp(1.0, -cut - 1));
      restore();
    }
  }
}

// The Newton matrix of path following: with the softening links' tangent when asked for and
// factorisable (LDL', the tangent may be indefinite; with CG always the secant), else the secant.
std::unique_ptr<LinearSystem> QuasiStaticSolver::newton_matrix(IncrementReport& rep, bool tangent) {
  ++factorisations_;
  if (tangent && solves_directly(linear_, model_.size())) {
    std::unique_ptr<LinearSystem> system;
    LinearSettings ldl = linear_;
    ldl.indefinite = true;  // softening makes the tangent indefinite past a local snap-back
    try {
      const LinkMatrixScope scope(links_, true, kMatrixFloor);
      system = std::make_unique<LinearSystem>(model_, boundary_, ldl);
    } catch (const Error& e) {
      spdlog::debug("lambda = {:.6g}: no tangent factorisation ({}), secant instead", lambda_, e.what());
    }
    if (system) {
      ++rep.tangent_matrices;
      return system;
    }
  }
  ++rep.secant_matrices;
  const LinkMatrixScope scope(links_, false, kMatrixFloor);
  return std::make_unique<LinearSystem>(model_, boundary_, linear_);
}

QuasiStaticSolver::PathConstraint QuasiStaticSolver::choose_constraint(const LinearSolution& unit, double scale) const {
  const Particles& p = model_.particles;
  PathConstraint pc;
  pc.by_dissipation = settings_.control == QuasiStaticSettings::Control::dissipation;
  if (pc.by_dissipation) {
    double energy = 0, count = 0;
    for (const InterfaceLinks* set : links_)
      for (std::size_t b = 0; b < set->size(); ++b) energy += set->link_energy(b), count += 1;
    if (settings_.dissipation_area > 0) {
      // G_c times a crack area: the same step at any resolution (link energies shrink with d^2).
      double toughness = 0;
      for (const InterfaceLinks* set : links_) toughness = std::max(toughness, set->toughness());
      pc.step = scale * settings_.dissipation_area * toughness;
    } else {
      pc.step = scale * settings_.dissipation_step * energy / std::max(count, 1.0);
    }
    pc.slope = constraint_change_along(pc, unit);
    return pc;
  }
  // The crack-tip link: the unbroken link closest to failure (largest Ue / Ume) among those the
  // load factor opens (dUe / dlambda > 0 on the unit solution; one that unloads cannot control).
  for (const InterfaceLinks* set : links_)
    for (std::size_t b = 0; b < set->size(); ++b) {
      if (set->damage(b) >= 1.0) continue;
      const double ratio = set->effective_opening(p, b) / set->failure_opening(p, b);
      if (ratio <= pc.closest) continue;
      const double rate = set->effective_opening_change(p, b, unit.u.data(), unit.theta.data());
      if (rate > 0) pc.closest = ratio, pc.tip = set, pc.tip_link = b, pc.slope = rate;
    }
  if (pc.tip) pc.step = scale * settings_.tip_step * pc.tip->failure_opening(p, pc.tip_link);
  return pc;
}

double QuasiStaticSolver::constraint_value(const PathConstraint& pc) const {
  if (!pc.by_dissipation) return pc.tip->effective_opening(model_.particles, pc.tip_link);
  double g = 0;
  for (const InterfaceLinks* set : links_) g += set->trial_dissipation();
  return g;
}

double QuasiStaticSolver::constraint_change_along(const PathConstraint& pc, const LinearSolution& v) const {
  const Particles& p = model_.particles;
  if (!pc.by_dissipation) return pc.tip->effective_opening_change(p, pc.tip_link, v.u.data(), v.theta.data());
  double dg = 0;
  for (const InterfaceLinks* set : links_) dg += set->dissipation_change(p, v.u.data(), v.theta.data());
  return dg;
}

void QuasiStaticSolver::prepare_newton_matrix(IncrementReport& rep, bool with_tangent, bool fresh,
                                              std::unique_ptr<LinearSystem>& system) {
  const bool preconditioned = !krylov_scale_.empty();
  if (preconditioned) {
    // K0 is only the preconditioner: it is kept until the solves slow down.
    fresh = refresh_due_;
    refresh_due_ = false;
    if (fresh) first_krylov_iterations_ = -1;
  }
  if (!updated_) {
    if (!preconditioned) {
      system = newton_matrix(rep, with_tangent);
      return;
    }
    if (fresh || !preconditioner_) rebuild_preconditioner();
    newton_tangent_ = with_tangent;
    ++(with_tangent ? rep.tangent_matrices : rep.secant_matrices);
    return;
  }
  if (fresh || !updated_->ready()) refactor_updated();
  auto update = [&](bool t) {
    auto status = updated_->update(model_, t, kMatrixFloor, settings_.max_updated_links);
    if (status == WoodburySystem::Status::full) {
      refactor_updated();
      status = updated_->update(model_, t, kMatrixFloor, settings_.max_updated_links);
    }
    return status == WoodburySystem::Status::ok;
  };
  const bool ok = with_tangent && update(true);
  spdlog::trace("lambda = {:.6g}: updated matrix, {} links changed, {} column solves, {} factorisations so far", lambda_,
                updated_->changed(), updated_->column_solves(), updated_->factorisations());
  newton_tangent_ = ok;
  if (ok) {
    ++rep.tangent_matrices;
    return;
  }
  if (!update(false)) throw Error("the updated secant matrix is singular");
  ++rep.secant_matrices;
}

void QuasiStaticSolver::newton_product(const double* x, double* y) {
  const LinkMatrixScope scope(links_, newton_tangent_, kMatrixFloor);
  model_.interleaved_stiffness_product(x, y, product_);
}

void QuasiStaticSolver::precondition(const double* r, double* z) {
  if (!updated_) {
    preconditioner_->precondition(r, z);
    return;
  }
  const std::size_t n = model_.size();
  const std::vector<double> loads(r, r + 6 * n), none(boundary_.constraints.size(), 0.0);
  const LinearSolution m = updated_->solve(none, loads);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) {
      z[6 * i + d] = m.u[3 * i + d];
      z[6 * i + 3 + d] = m.theta[3 * i + d];
    }
}

LinearSolution QuasiStaticSolver::krylov_solve(const std::vector<double>& prescribed, const std::vector<double>& loads) {
  const std::size_t n = model_.size(), size = 6 * n;
  const std::vector<double>& S = krylov_scale_;
  std::vector<std::uint8_t> held(size, 0);
  std::vector<double> x(size, 0.0), w(size), rhs(size), full(size), forces(size);
  for (std::size_t k = 0; k < boundary_.constraints.size(); ++k) {
    const auto& c = boundary_.constraints[k];
    held[6 * c.particle + c.dof] = 1;
    x[6 * c.particle + c.dof] = prescribed[k];
  }
  // x = x_p + dx: the prescribed values x_p, and K dx = f - K x_p on the free DOFs (dx = 0 on
  // the prescribed ones) by GMRES on S K S.
  newton_product(x.data(), w.data());
  for (std::size_t k = 0; k < size; ++k) rhs[k] = held[k] ? 0.0 : S[k] * ((loads.empty() ? 0.0 : loads[k]) - w[k]);
  auto product = [&](const double* y, double* out) {
    for (std::size_t k = 0; k < size; ++k) full[k] = held[k] ? 0.0 : S[k] * y[k];
    newton_product(full.data(), out);
    for (std::size_t k = 0; k < size; ++k) out[k] = held[k] ? y[k] : S[k] * out[k];
  };
  auto preconditioner = [&](const double* v, double* out) {
    // (S K S)^-1 = S^-1 K^-1 S^-1, with M for K.
    for (std::size_t k = 0; k < size; ++k) forces[k] = held[k] ? 0.0 : v[k] / S[k];
    precondition(forces.data(), out);
    for (std::size_t k = 0; k < size; ++k) out[k] = held[k] ? 0.0 : out[k] / S[k];
  };
  GmresSettings gs;
  gs.tolerance = settings_.forcing;
  gs.max_iterations = updated_ ? std::max(4 * settings_.refresh_iterations, 40) : linear_.max_iterations;
  gs.restart = std::min(gs.max_iterations, kGmresRestart);
  std::vector<double> dy(size, 0.0);
  GmresReport report = gmres(product, preconditioner, size, rhs.data(), dy.data(), gs);
  if (!report.converged) {
    // K0 too far from the Newton matrix: built at the current iterate, and once more.
    spdlog::debug("lambda = {:.6g}: GMRES stalled at {:.3g} after {} iterations; K0 rebuilt", lambda_, report.residual,
                  report.iterations);
    rebuild_preconditioner();
    const int before = report.iterations;
    std::fill(dy.begin(), dy.end(), 0.0);
    report = gmres(product, preconditioner, size, rhs.data(), dy.data(), gs);
    report.iterations += before;
    if (!report.converged)
      throw Error(fmt::format("GMRES on the Newton matrix did not converge in {} iterations (residual {:.3g} of the "
                              "first)",
                              report.iterations, report.residual));
  }
  LinearSolution sol;
  sol.u.resize(3 * n);
  sol.theta.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) {
      sol.u[3 * i + d] = x[6 * i + d] + S[6 * i + d] * dy[6 * i + d];
      sol.theta[3 * i + d] = x[6 * i + 3 + d] + S[6 * i + 3 + d] * dy[6 * i + 3 + d];
    }
  sol.report.method = updated_ ? "gmres-updated-factor" : std::string("gmres-") + method_name(linear_.method);
  sol.report.iterations = report.iterations;
  sol.report.residual = report.residual;
  sol.report.converged = true;
  // K0 is built again at the next Newton matrix once a solve needs more than refresh_iterations,
  // or twice the iterations of the first solve after it was built (multigrid needs tens).
  if (first_krylov_iterations_ < 0) first_krylov_iterations_ = report.iterations;
  if (report.iterations > std::max(settings_.refresh_iterations, 2 * first_krylov_iterations_)) refresh_due_ = true;
  return sol;
}

void QuasiStaticSolver::rebuild_preconditioner() {
  first_krylov_iterations_ = -1;
  if (!updated_) {
    preconditioner_ = iterative_k0();
    ++factorisations_;
    remember_preconditioner_state();
    return;
  }
  refactor_updated();
  const auto ok = WoodburySystem::Status::ok;
  if (updated_->update(model_, newton_tangent_, kMatrixFloor, settings_.max_updated_links) != ok &&
      updated_->update(model_, false, kMatrixFloor, settings_.max_updated_links) != ok)
    throw Error("the refactorised Newton matrix takes no update of its links");
}

std::unique_ptr<LinearSystem> QuasiStaticSolver::iterative_k0() {
  LinearSettings settings = linear_;
  settings.amg.strength = std::max(settings.amg.strength, kCrackStrength);
  const LinkMatrixScope scope(links_, false, kMatrixFloor);
  return std::make_unique<LinearSystem>(model_, boundary_, settings);
}

void QuasiStaticSolver::refactor_updated() {
  updated_->refactor(model_, kMatrixFloor);
  remember_preconditioner_state();
}

void QuasiStaticSolver::remember_preconditioner_state() {
  if (krylov_scale_.empty()) return;  // K0 lives within an increment: nothing to checkpoint
  preconditioner_state_ = std::make_unique<io::File>(io::File::in_memory("preconditioner state"));
  io::Group g = preconditioner_state_->create_group("state");
  save_model_state(g, model_);
}

// K0 as the interrupted run had it: built at its saved model state (the links' trial state
// evaluated there, as when it was built), the changed links' columns solved again in their
// batches; then the checkpoint's own state back. The counters stay those of the interrupted run.
void QuasiStaticSolver::restore_preconditioner(const io::Group& checkpoint, const io::Group& saved) {
  const int factorisations_then = factorisations(), column_solves_then = column_solves();
  refresh_due_ = saved.attribute_integer("refresh_due", 0, 1) != 0;
  newton_tangent_ = saved.attribute_integer("newton_tangent", 0, 1) != 0;
  first_krylov_iterations_ =
      static_cast<int>(saved.attribute_integer("first_krylov_iterations", -1, std::numeric_limits<int>::max()));
  const io::Group state = saved.group("state");
  load_model_state(state, model_);
  residual({}, nullptr);
  if (updated_) {
    updated_->refactor(model_, kMatrixFloor);
    updated_->restore(saved.group("changed_links"));
  } else {
    preconditioner_ = iterative_k0();
  }
  preconditioner_state_ = std::make_unique<io::File>(io::File::in_memory("preconditioner state"));
  preconditioner_state_->copy_group(state, "state");
  load_model_state(checkpoint, model_);
  factorisations_before_ += factorisations_then - factorisations();
  column_solves_before_ += column_solves_then - column_solves();
}

void QuasiStaticSolver::add_external_work(const std::vector<double>& previous_reaction, const std::vector<double>& moved,
                                          const std::vector<double>& load_motion, double lambda0, double end, double lever_F0,
                                          double lever_d0) {
  const Particles& p = model_.particles;
  const std::size_t nc = boundary_.constraints.size();
  for (std::size_t k = 0; k < nc; ++k) applied_[k] += moved[k];
  // External work (trapezoid): supports, and the loads lambda f(end).
  for (std::size_t k = 0; k < nc; ++k) external_ += 0.5 * (previous_reaction[k] + reaction_[k]) * moved[k];
  for (std::size_t k = 0; k < boundary_.loads.size(); ++k) {
    const auto& l = boundary_.loads[k];
    external_ += 0.5 * (lambda0 + lambda_) * l.at(end) * load_motion[k];
  }
  if (lever_)
    external_ += 0.5 * (lever_F0 + lever_force(lambda_ * lever_end_)) * (lever_->displacement(p.x, p.x0) - lever_d0);
}

IncrementReport QuasiStaticSolver::follow_once(double end, double scale, FollowStep kind) {
  const bool retry = kind == FollowStep::retry, to_end = kind == FollowStep::to_end;
  IncrementReport rep;
  const Particles& p = model_.particles;
  const std::size_t n = model_.size(), nc = boundary_.constraints.size();
  // The tangent gives quadratic convergence on smooth parts of the path; a link that switches
  // between loading and unloading, or breaks, can make Newton cycle: once the out-of-balance
  // force has risen `tangent_rises` times, the rest of the increment iterates on the secant.
  bool tangent = settings_.tangent;
  int rises = 0;
  // The Newton matrix: rebuilt and factorised at every iteration (system), or (matrix: updated)
  // K0 factorised at the configuration the increment starts from, with the links' changes since
  // as a low-rank update at every iteration (updated_; K0 again when more than
  // max_updated_links links change: contact switching, a cascade).
  std::unique_ptr<LinearSystem> system;
  auto build = [&](bool with_tangent, bool fresh) { prepare_newton_matrix(rep, with_tangent, fresh, system); };
  const std::vector<double> zero(nc, 0.0);
  auto solve_bonds = [&](const std::vector<double>& prescribed, const std::vector<double>& f) {
    if (!krylov_scale_.empty()) return krylov_solve(prescribed, f);
    return updated_ ? updated_->solve(prescribed, f) : system->solve(prescribed, f);
  };
  auto solve = [&](const std::vector<double>& prescribed, const std::vector<double>& f) {
    return lever_corrected(solve_bonds(prescribed, f));
  };
  auto rebuild = [&](bool with_tangent, bool fresh) {
    build(with_tangent, fresh);
    if (lever_) lever_h_ = solve_bonds(zero, lever_g_);
  };
  rebuild(tangent, true);  // K0 at the configuration the increment starts from
  // The unit solution (K b = f(end), prescribed increments = pattern) gives the tip opening per
  // unit load factor; the increment is the smaller of the load-factor step and the tip step.
  LinearSolution unit = solve(pattern_, unit_rhs_);
  const PathConstraint pc = choose_constraint(unit, scale);
  const bool by_dissipation = pc.by_dissipation;
  const InterfaceLinks* tip = pc.tip;
  const std::size_t tb = pc.tip_link;
  const double slope = pc.slope;
  double step = pc.step;
  auto constraint = [&] { return constraint_value(pc); };
  auto constraint_change = [&](const LinearSolution& v) { return constraint_change_along(pc, v); };
  const double step_lambda = to_end ? 1.0 - lambda_ : scale * std::min(1.0 / settings_.increments, 1.0 - lambda_);
  // The increment is the smaller of the load-factor step and the constraint's step, taken under
  // the constraint whenever the load factor changes it noticeably (then lambda is solved for and
  // may decrease: a linearised load step would fail at a local snap-back); a retry after a failed
  // increment always keeps to the constraint.
  rep.constrained = !to_end && slope > 0 && (retry || slope * step_lambda > 1e-3 * step);
  if (rep.constrained) step = std::min(step, slope * step_lambda);
  const double target = rep.constrained ? constraint() + step : 0.0;
  const char* driver = !rep.constrained ? "load-factor" : by_dissipation ? "dissipation" : "crack-tip";
  if (by_dissipation)
    spdlog::debug("lambda = {:.6g}: dissipation rate {:.3e} J per unit load factor, step {:.3e} J -> {} control", lambda_,
                  slope, step, driver);
  else if (tip)
    spdlog::debug("lambda = {:.6g}: crack-tip link {} (D = {:.3f}, Ue / Ume = {:.3f}), dUe/dlambda {:.3e} m, tip step {:.3e} m "
                  "-> {} control",
                  lambda_, tb, tip->damage(tb), pc.closest, slope, step, driver);
  const double lambda0 = lambda_;
  const std::vector<double> previous_reaction = reaction_;
  std::vector<double> moved(nc, 0.0), load_motion(boundary_.loads.size(), 0.0), loads(6 * n);
  const double lever_F0 = lever_force(lambda0 * lever_end_),
               lever_d0 = lever_ ? lever_->displacement(p.x, p.x0) : 0.0;
  std::vector<double> u(3 * n), theta(3 * n);
  double previous_residual = 0, residual_two_back = -1;
  bool refactor = false, fresh = false, cycling = false;
  int last_fresh = 1;
  // The out-of-balance force at the current iterate (prescribed rows zeroed, their reactions
  // kept) and its measures in rep.
  auto evaluate = [&] {
    for (std::size_t k = 0; k < loads.size(); ++k) loads[k] = lambda_ * unit_loads_[k];
    add_lever_force(loads, lambda_ * lever_end_);
    std::vector<double> r = residual(loads, &bond_energy_);
    for (std::size_t k = 0; k < nc; ++k) {
      const auto& c = boundary_.constraints[k];
      reaction_[k] = -r[6 * c.particle + c.dof];
      r[6 * c.particle + c.dof] = 0.0;
    }
    measure(r, reaction_, loads, p, boundary_, rep);
    return r;
  };
  // The iterate a Newton step starts from, for the line search.
  std::vector<double> x_start, q_start, su(3 * n), stheta(3 * n);
  for (int it = 1;; ++it) {
    std::vector<double> r = evaluate();
    if (it > 1) {
      rep.iterations = it - 1;
      const double miss = rep.constrained ? std::fabs(constraint() - target) / step : 0.0;
      spdlog::debug("lambda = {:.6g}, Newton iteration {}: out-of-balance {:.3e}, reaction balance {:.3e}, tip {:.2e}",
                    lambda_, it - 1, rep.residual, rep.balance, miss);
      // Diverging (an out-of-balance force ten times the reactions past the first iterations, or
      // still above them after fifteen; a contact zone being found takes several at about 1):
      // give up at once, follow() retries with half the step.
      if (!std::isfinite(rep.residual) || !std::isfinite(lambda_) || (it > 3 && rep.residual > 10.0) ||
          (it > 15 && rep.residual > 1.0))
        throw Error(fmt::format("Newton diverged at lambda = {:.6g} (out-of-balance {:.3g})", lambda_, rep.residual));
      if (balanced(rep, settings_.tolerance) && miss <= 1e-4) break;
      // An updated matrix costs little: every iteration has the links' current stiffness; K0 is
      // factorised again at the current configuration when Newton slows down (the out-of-balance
      // force reduced by less than half; at most every third iteration): the beams have turned
      // since the increment started (large rotations: the ELS arms, the MMB's lifted arm).
      refactor = updated_ || !krylov_scale_.empty() || refactor_due(settings_.stiffness, it, rep.residual, previous_residual);
      fresh = updated_ && it > 2 && rep.residual > 0.5 * previous_residual && it - last_fresh >= 3;
      if (fresh) last_fresh = it;
      if (tangent && it > 2 && rep.residual > previous_residual && ++rises >= settings_.tangent_rises) {
        tangent = false;
        refactor = true;
      }
      // A two-cycle: the out-of-balance force of two iterations ago again (links switching between
      // loading and unloading, and back); the line search then halves the step.
      cycling = it > 3 && std::fabs(rep.residual - residual_two_back) <= 1e-3 * rep.residual;
      residual_two_back = previous_residual;
      previous_residual = rep.residual;
      if (it > settings_.max_iterations)
        throw not_converged(fmt::format("lambda = {:.6g}", lambda_), rep, settings_,
                            fmt::format("more iterations, a smaller quasi_static.{}, or a looser tolerance",
                                        by_dissipation ? "dissipation_step" : "tip_step"));
    }
    if (refactor) {
      rebuild(tangent, fresh);
      unit = solve(pattern_, unit_rhs_);
    }
    // K a = r (prescribed DOFs held), then the load-factor correction: a fixed step at the first
    // iteration (load-factor control), or the one that brings the linearised tip opening to its
    // target, Ue + dUe(a) + dlambda dUe(b) = target (indirect displacement control).
    const LinearSolution a = solve(zero, r);
    rep.linear_iterations += a.report.iterations + unit.report.iterations;
    last_linear_ = a.report;
    double dl = it == 1 ? step_lambda : 0.0;
    if (rep.constrained) {
      const double ga = constraint_change(a), gb = constraint_change(unit);
      if (std::fabs(gb) > 0) {
        dl = (target - constraint() - ga) / gb;
      } else if (by_dissipation) {
        // No link on its damage surface any more (the bottom of a snap-back: the model reloads
        // elastically): the rest of the increment is the load-factor step.
        spdlog::debug("lambda = {:.6g}: nothing dissipates; the increment goes on by the load factor", lambda_);
        rep.constrained = false;
        dl = lambda0 + step_lambda - lambda_;
      } else {
        throw Error("the path-following constraint does not change with the load factor");
      }
    }
    for (std::size_t k = 0; k < 3 * n; ++k) {
      u[k] = a.u[k] + dl * unit.u[k];
      theta[k] = a.theta[k] + dl * unit.theta[k];
    }
    // The step, or from the second iteration the fraction of it that the line search keeps.
    const double lambda_start = lambda_, start_residual = rep.residual;
    x_start = p.x;
    q_start = p.q;
    auto take = [&](double alpha) {
      model_.particles.x = x_start;
      model_.particles.q = q_start;
      for (std::size_t k = 0; k < 3 * n; ++k) su[k] = alpha * u[k], stheta[k] = alpha * theta[k];
      apply_increment(model_, su, stheta);
      lambda_ = lambda_start + alpha * dl;
    };
    auto work_along_step = [&](const std::vector<double>& f) {
      double w = 0;
      for (std::size_t i = 0; i < n; ++i)
        for (int d = 0; d < 3; ++d) w += u[3 * i + d] * f[6 * i + d] + theta[3 * i + d] * f[6 * i + 3 + d];
      return w;
    };
    const double s0 = work_along_step(r);
    take(1.0);
    const double alpha = it > 1 && settings_.line_search > 0
                             ? line_search(settings_.line_search, s0, cycling, start_residual, rep, take, evaluate, work_along_step)
                             : 1.0;
    for (std::size_t k = 0; k < nc; ++k) moved[k] += alpha * dl * pattern_[k];
    for (std::size_t k = 0; k < boundary_.loads.size(); ++k) {
      const auto& l = boundary_.loads[k];
      load_motion[k] += alpha * (l.dof < 3 ? u[3 * l.particle + l.dof] : theta[3 * l.particle + l.dof - 3]);
    }
  }
  if (rep.constrained && kind != FollowStep::past_the_end && lambda_ > 1.0 + 1e-12) throw PastTheEnd{};
  add_external_work(previous_reaction, moved, load_motion, lambda0, end, lever_F0, lever_d0);
  rep.load_factor = lambda_;
  rep.tip_opening = tip ? tip->effective_opening(p, tb) : 0.0;
  rep.dissipation_control = by_dissipation && rep.constrained;
  model_.commit();
  t_ = lambda_ * end;
  rep.time = t_;
  return rep;
}

Energies QuasiStaticSolver::energies() {
  Energies e;
  e.external = external_;
  e.elastic = bond_energy_.total();
  e.bonds = bond_energy_;
  e.dissipated = model_.dissipated();
  e.damped = released_;
  return e;
}

QuasiStaticSettings read_quasi_static_settings(const Config& scene) {
  QuasiStaticSettings s;
  if (const auto q = scene.optional_section("quasi_static")) {
    s.increments = static_cast<int>(q->integer("increments", 5, Range::closed(1, 1e7)));
    s.tolerance = q->number("tolerance", 1e-8, Range::open(0.0, 1.0));
    s.max_iterations = static_cast<int>(q->integer("max_iterations", 20, Range::closed(1, 10000)));
    const std::string k = q->choice("stiffness", "every-iteration", {"every-iteration", "every-increment", "adaptive"});
    s.stiffness = k == "every-iteration"   ? QuasiStaticSettings::Stiffness::every_iteration
                               : k == "every-increment" ? QuasiStaticSettings::Stiffness::every_increment
                                                        : QuasiStaticSettings::Stiffness::adaptive;
    const std::string ctl = q->choice("control", "displacement", {"displacement", "crack-tip", "dissipation"});
    s.control = ctl == "crack-tip"     ? QuasiStaticSettings::Control::crack_tip
                             : ctl == "dissipation" ? QuasiStaticSettings::Control::dissipation
                                                : QuasiStaticSettings::Control::displacement;
    s.tip_step = q->number("tip_step", 0.25, Range::closed(1e-6, 10.0));
    s.dissipation_step = q->number("dissipation_step", 4.0, Range::closed(1e-6, 1e4));
    s.dissipation_area = q->optional_quantity("dissipation_area", dim::area, Range::closed(1e-14, 1.0)).value_or(0.0);
    s.max_increments = static_cast<int>(q->integer("max_increments", 100000, Range::closed(1, 1e8)));
    s.cutbacks = static_cast<int>(q->integer("cutbacks", 6, Range::closed(0, 30)));
    s.tangent = q->choice("link_stiffness", "tangent", {"tangent", "secant"}) == "tangent";
    s.tangent_rises = static_cast<int>(q->integer("tangent_rises", 2, Range::closed(1, 10000)));
    const std::string matrix = q->choice("matrix", "updated", {"updated", "factorised", "preconditioned"});
    s.matrix = matrix == "updated"      ? QuasiStaticSettings::Matrix::updated
               : matrix == "factorised" ? QuasiStaticSettings::Matrix::factorised
                                        : QuasiStaticSettings::Matrix::preconditioned;
    s.max_updated_links =
        static_cast<std::size_t>(q->integer("max_updated_links", 100, Range::closed(1, 100000)));
    s.line_search = static_cast<int>(q->integer("line_search", 4, Range::closed(0, 30)));
    s.refresh_iterations = static_cast<int>(q->integer("refresh_iterations", 8, Range::closed(1, 1000)));
    s.forcing = q->number("forcing", 1e-8, Range::closed(1e-14, 0.5));
    s.damage = q->choice("damage", "staggered", {"staggered", "newton"}) == "staggered" ? QuasiStaticSettings::Damage::staggered
                                                                                     : QuasiStaticSettings::Damage::newton;
    s.damage_step = q->number("damage_step", 1e-3, Range::closed(1e-9, 1.0));
    s.max_damage_rounds = static_cast<int>(q->integer("max_damage_rounds", 1000, Range::closed(1, 1e7)));
  }
  return s;
}

}  // namespace sfrc::dem
