#pragma once
// The quasi-static solver: the prescribed motions and loads applied in increments, each brought
// to equilibrium of the full co-rotational (nonlinear) bond forces by Newton iterations on the
// secant stiffness of the bond sets (for beams, the material stiffness at the current
// configuration; damage laws give (1 - D) K), solved with the linear-static solvers
// (CHOLMOD or multigrid-preconditioned CG). Each increment stops on the out-of-balance force AND
// on the balance of reactions. Displacement control (advance_to), or path following by the
// crack-tip opening or the dissipated energy (follow, quasi_static.control: crack-tip,
// dissipation) for softening interfaces, each Newton step through a line search; bond sets
// commit their history after each converged increment. An MMB lever (Boundary::levers) is a
// rank-one correction of every solve. save() / load() checkpoint between increments.
#include <memory>
#include <optional>
#include <vector>

#include "sfrc/dem/boundary/boundary.hpp"
#include "sfrc/dem/solvers/explicit.hpp"
#include "sfrc/dem/solvers/linear_static.hpp"
#include "sfrc/dem/model/model.hpp"
#include "sfrc/dem/scenes/scene.hpp"

namespace sfrc::dem {

struct IncrementReport {
  double time = 0;
  int iterations = 0;      // Newton iterations
  int linear_iterations = 0;
  double residual = 0;     // out-of-balance force / reaction scale
  double balance = 0;
  // follow(): the load factor reached, whether the crack-tip opening drove the increment (else a
  // load-factor step), the tip link's effective opening at the end (m), halvings of the step.
  double load_factor = 0;
  bool tip_control = false;          // the path-following constraint drove the increment
  bool dissipation_control = false;  // ... and it was the dissipated energy
  double tip_opening = 0;
  int cutbacks = 0;
  int tangent_matrices = 0, secant_matrices = 0;  // follow(): Newton matrices with the links' tangent / secant
  int line_searches = 0;                          // follow(): Newton steps the line search shortened
};

class InterfaceLinks;
class UpdatedSystem;

class QuasiStaticSolver {
 public:
  QuasiStaticSolver(Model& model, Boundary boundary, const QuasiStaticSettings& settings, const LinearSettings& linear);
  ~QuasiStaticSolver();
  // Brings the model to equilibrium with the motions and loads of time t (throws sfrc::Error
  // when Newton does not converge).
  IncrementReport advance_to(double t);
  // Path following (indirect displacement control, de Borst 1987): one increment with the
  // prescribed motions and loads scaled by the load factor lambda, u = u0 + lambda (u(end) -
  // u(0)), f = lambda f(end) (proportional loading: the rate-independent solve does not see the
  // profile). The increment is the smaller of a load-factor step 1/increments and the step
  // whose crack-tip link (the unbroken interface link with the largest Ue / Ume) opens by
  // tip_step x Ume; under the latter lambda is an unknown of Newton's iterations (it may
  // decrease: snap-back). A failed increment is retried with half the step (`cutbacks` times),
  // under crack-tip control.
  // Not to be mixed with advance_to() on one solver.
  IncrementReport follow(double end);
  double load_factor() const { return lambda_; }
  const std::vector<double>& reactions() const { return reaction_; }
  const Boundary& boundary() const { return boundary_; }
  Energies energies();  // external work (trapezoid over increments) and elastic energy
  const LinearReport& last_linear() const { return last_linear_; }
  // follow(): the Newton matrices factorised so far, and the solves for the low-rank updates'
  // columns (matrix: updated).
  int factorisations() const;
  int column_solves() const;
  // Checkpoints between increments: the model state and the solver's (load factor, prescribed
  // values reached, reactions, external work, counters); load() continues to the same bits
  // (every increment starts from a fresh Newton matrix).
  void save(io::Group& g) const;
  void load(const io::Group& g);

 private:
  std::vector<double> residual(const std::vector<double>& loads, BondEnergy* energy);  // [n][6] f_ext + bond forces
  // The MMB lever (boundary.levers, at most one): its force F = k (u - delta) on the loads, where
  // u is the lever's motion and delta = g . (x - x0) its load-point displacement; its stiffness
  // k g g^T enters every solve as a rank-one (Sherman-Morrison) correction of the bonds' matrix:
  // x = s - alpha h, h = K^-1 g, alpha = k g . s / (1 + k g . h).
  double lever_force(double u) const;
  void add_lever_force(std::vector<double>& loads, double u) const;
  LinearSolution lever_corrected(LinearSolution s) const;
  // One increment of follow(): normal, a retry after a failure (always under the constraint),
  // the load-factor step to lambda = 1, or one allowed to end past it (no load-factor step got
  // there). An increment under the constraint that ends past lambda = 1 throws PastTheEnd.
  enum class FollowStep { normal, retry, to_end, past_the_end };
  struct PastTheEnd {};
  IncrementReport follow_once(double end, double scale, FollowStep kind);
  std::unique_ptr<LinearSystem> newton_matrix(IncrementReport& rep, bool tangent);
  Model& model_;
  Boundary boundary_;
  QuasiStaticSettings settings_;
  LinearSettings linear_;
  std::vector<double> applied_;   // prescribed value reached per constraint
  std::vector<double> reaction_;  // per constraint
  double t_ = 0, external_ = 0;
  BondEnergy bond_energy_;
  LinearReport last_linear_;
  // Path following: the interface link sets, the prescribed increment and loads per unit lambda.
  std::vector<InterfaceLinks*> links_;
  std::vector<double> pattern_, unit_loads_;
  double lambda_ = 0;
  std::unique_ptr<UpdatedSystem> updated_;  // crack-tip with a direct solver and matrix_updates
  int factorisations_ = 0;
  int factorisations_before_ = 0, column_solves_before_ = 0;  // counted before a resume
  std::optional<Lever> lever_;
  std::vector<double> lever_g_;   // [n][6]: wa / |a| on a, -wb / |b| on b, along the lever's axis
  LinearSolution lever_h_;        // K^-1 g with the current Newton matrix
  double lever_end_ = 0;          // follow(): the lever's motion per unit load factor
  std::vector<double> unit_rhs_;  // follow(): d(loads)/dlambda at fixed x, the lever's k lever_end g included
};

}  // namespace sfrc::dem
