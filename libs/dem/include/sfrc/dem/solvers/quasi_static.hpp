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
#include "sfrc/core/config.hpp"

namespace sfrc::io {
class File;
}

namespace sfrc::dem {

struct QuasiStaticSettings {
  int increments = 5;
  double tolerance = 1e-8;          // out-of-balance force / reaction scale
  int max_iterations = 20;          // Newton iterations per increment
  // When to rebuild (and factorise) the secant stiffness: every Newton iteration, once per
  // increment, or adaptively (once per increment, again whenever an iteration reduces the
  // out-of-balance force by less than half: damage has softened the model since).
  enum class Stiffness { every_iteration, every_increment, adaptive } stiffness = Stiffness::every_iteration;
  // Path following (indirect displacement control, de Borst 1987): `displacement` brings each
  // increment to the prescribed motions of its time; `crack-tip` scales the motions and loads
  // by an unknown load factor (u = lambda u(end), f = lambda f(end)) whenever that gives the
  // smaller step, with the constraint that the effective opening of the crack-tip link (the
  // unbroken interface link closest to failure, Ue / Ume largest) grows by tip_step x its failure
  // opening Ume per increment; the load point may then move back (snap-back). It stops when
  // lambda reaches 1 (the scene's final displacement); `increments` sets the largest step 1/increments.
  // `dissipation` (Gutierrez 2004, Verhoosel et al. 2009): the constraint is the energy the
  // increment dissipates, dissipation_step x the mean link's A G_c, whichever links soften.
  enum class Control { displacement, crack_tip, dissipation } control = Control::displacement;
  double tip_step = 0.25;        // crack-tip: growth of the tip link's Ue per increment / its Ume
  double dissipation_step = 4;   // dissipation: energy per increment / the mean link's A G_c (docs/validation.md)
  // dissipation: the energy per increment as G_c times this crack area (m^2) instead, so that the
  // number of increments does not grow with the resolution (0: dissipation_step).
  double dissipation_area = 0;
  int max_increments = 100000;   // crack-tip: increments before giving up
  int cutbacks = 6;              // crack-tip: halvings of the step after a failed increment
  // crack-tip (link_stiffness): the interface links' part of the Newton matrix, the tangent of
  // the softening links (LDL', indefinite past a local snap-back; direct solver only) or the
  // secant (1 - D) K, used anyway when the tangent cannot be factorised or Newton cycles on it.
  bool tangent = true;
  int tangent_rises = 2;  // rises of the out-of-balance force after which an increment goes on with the secant
  // Path following, direct solver: how a Newton iteration solves with its matrix.
  // `factorised`: the matrix factorised afresh. `updated`: one factorised secant matrix K0 per
  // increment and the links whose stiffness changed since as a low-rank (Woodbury) update, so
  // that an iteration costs a solve (the beams stay as K0 had them: a modified Newton); K0 is
  // refactorised past max_updated_links changed links and when Newton slows. `preconditioned`:
  // the same updated K0 as the preconditioner of GMRES on the exact Newton matrix (the bonds'
  // product at the current configuration), so that K0 may be kept across increments; it is
  // refactorised past max_updated_links, and when a solve needs more than refresh_iterations.
  enum class Matrix { factorised, updated, preconditioned } matrix = Matrix::updated;
  std::size_t max_updated_links = 100;
  int refresh_iterations = 8;  // preconditioned: GMRES iterations of a solve after which K0 is refactorised
  // preconditioned: GMRES stops at this fraction of the residual it starts from. Path following
  // needs the steps nearly exact: its constraint's linearisation reads the solutions at the few
  // softening links, and at 1e-3 (an inexact Newton step, Eisenstat & Walker 1996) the first
  // softening increment of a DCB diverged (docs/validation.md).
  double forcing = 1e-8;
  // Path following: backtracking line search. A Newton step that raises the out-of-balance force
  // is halved (from the iterate it started at) up to line_search times and the best fraction is
  // kept: it breaks the two-cycles of a piecewise-linear law (a link or a contact switching state
  // between two iterates). 0: full steps.
  int line_search = 4;
  // Displacement control: how the interface links' damage grows within an increment.
  // `staggered` (default): Newton balances the increment with the links' damage held at its
  // committed value (interface_links.hpp, advance_held_damage); then every link whose damage the
  // balanced state would raise by more than damage_step takes that damage (a brittle link, whose
  // failure opening is not above its onset, breaks), and the increment is balanced again at the
  // same motions, until none grows (at most max_damage_rounds): a staggered fixed point, and a
  // cascade of breaks at fixed displacement where the structure cannot hold its load. Growth
  // below damage_step waits for a later increment. The elastic energy a cascade releases beyond
  // the links' dissipation is what a dynamic run would shed through its kinetic energy: it is
  // reported as damped. `newton`: the law's damage inside Newton's iterations, which cycle on a
  // brittle or steep softening law (they stop at the first break). Path following always uses
  // `newton`.
  enum class Damage { staggered, newton } damage = Damage::staggered;
  double damage_step = 1e-3;
  int max_damage_rounds = 1000;
};

// Reads the scene's optional `quasi_static` section (docs/file-formats.md); errors name the key.
QuasiStaticSettings read_quasi_static_settings(const Config& scene);


struct IncrementReport {
  double time = 0;
  int iterations = 0;      // Newton iterations
  int linear_iterations = 0;
  double residual = 0;     // out-of-balance force / reaction scale
  double balance = 0;
  // follow(): the load factor reached, whether the path-following constraint (the crack-tip
  // opening or the dissipated energy) drove the increment (else a load-factor step) and which,
  // the tip link's effective opening at the end (m), halvings of the step.
  double load_factor = 0;
  bool constrained = false;
  bool dissipation_control = false;
  double tip_opening = 0;
  int cutbacks = 0;
  int tangent_matrices = 0, secant_matrices = 0;  // follow(): Newton matrices with the links' tangent / secant
  int line_searches = 0;                          // follow(): Newton steps the line search shortened
  int damage_events = 0, event_rounds = 0;        // advance_to(): links damaged as events, re-balances
};

class BeamBonds;
class InterfaceLinks;
class WoodburySystem;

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
  // values reached, reactions, external work, counters); load() continues to the same bits.
  // Under matrix: preconditioned K0 outlives increments: the checkpoint also holds the model
  // state K0 was built at (and the changed set of the updated factor), from which load() builds
  // the same K0.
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
  // The path-following constraint of an increment and its linearised change along (u, theta):
  // the effective opening Ue of the crack-tip link (crack-tip control), or the energy the
  // increment dissipates (dissipation control); `step` its target change, `slope` its change per
  // unit load factor on the unit solution.
  struct PathConstraint {
    bool by_dissipation = false;
    const InterfaceLinks* tip = nullptr;  // crack-tip control: the link's set and index
    std::size_t tip_link = 0;
    double closest = -1;                  // its Ue / Ume
    double slope = 0, step = 0;
  };
  PathConstraint choose_constraint(const LinearSolution& unit, double scale) const;
  // The Newton matrix of an iteration: rebuilt and factorised (system), or K0 with the links'
  // changes as a low-rank update (updated_); the tangent when it can be had, else the secant.
  void prepare_newton_matrix(IncrementReport& rep, bool with_tangent, bool fresh, std::unique_ptr<LinearSystem>& system);
  // The increment's external work (trapezoid): the supports' reactions along the prescribed
  // motions, the loads lambda f(end) along their displacements, the lever's force along its own.
  void add_external_work(const std::vector<double>& previous_reaction, const std::vector<double>& moved,
                         const std::vector<double>& load_motion, double lambda0, double end, double lever_F0,
                         double lever_d0);
  double constraint_value(const PathConstraint& pc) const;
  double constraint_change_along(const PathConstraint& pc, const LinearSolution& v) const;
  std::unique_ptr<LinearSystem> newton_matrix(IncrementReport& rep, bool tangent);
  // advance_to(): Newton to the balance of the motions and loads of time t, the constraints
  // moved by `prescribed` in its first iteration; throws when it does not converge.
  void balance(double t, const std::vector<double>& prescribed, const std::vector<double>& point_loads, double lever_u,
               std::vector<double>& load_motion, IncrementReport& rep);
  Model& model_;
  Boundary boundary_;
  QuasiStaticSettings settings_;
  LinearSettings linear_;
  LinearSettings balance_linear_;  // linear_ for advance_to's solves (with the geometric stiffness)
  std::vector<double> applied_;   // prescribed value reached per constraint
  std::vector<double> reaction_;  // per constraint
  double t_ = 0, external_ = 0;
  BondEnergy bond_energy_;
  LinearReport last_linear_;
  // Path following: the interface link sets, the prescribed increment and loads per unit lambda.
  std::vector<InterfaceLinks*> links_;
  std::vector<BeamBonds*> beams_;             // their geometric stiffness enters advance_to's Newton matrices
  std::vector<InterfaceLinks*> held_links_;  // damage: events or staggered, the link sets it holds
  double released_ = 0;  // elastic energy the damage events released beyond the links' dissipation, J
  std::vector<double> pattern_, unit_loads_;
  double lambda_ = 0;
  std::unique_ptr<WoodburySystem> updated_;  // path following with a direct solver, matrix: updated or preconditioned
  // matrix: preconditioned. K [u; theta] = f by GMRES on the bonds' product (the Newton
  // matrix of the current iterate: its links' tangent or secant and floor), preconditioned by
  // updated_, diagonally scaled by the initial stiffness (krylov_scale_, [n][6]) so that
  // forces and moments weigh alike; refresh_due_ once a solve took more than refresh_iterations.
  LinearSolution krylov_solve(const std::vector<double>& prescribed, const std::vector<double>& loads);
  void newton_product(const double* x, double* y);  // y = K x, [n][6] both
  void precondition(const double* r, double* z);    // z ~= K^-1 r by K0, [n][6] both
  void rebuild_preconditioner();                    // K0 at the current iterate
  void refactor_updated();                          // updated_'s K0 at the current iterate
  std::unique_ptr<LinearSystem> iterative_k0();     // K0 for preconditioner_, at the current iterate
  // matrix: preconditioned: the model state each K0 is built at, kept (in memory) for checkpoints.
  void remember_preconditioner_state();
  void restore_preconditioner(const io::Group& checkpoint, const io::Group& saved);
  std::unique_ptr<io::File> preconditioner_state_;
  std::unique_ptr<LinearSystem> preconditioner_;    // K0 when the solver is not direct (multigrid)
  int first_krylov_iterations_ = -1;                // of the first solve with the current K0
  std::vector<double> krylov_scale_;
  Model::SplitVectors product_;  // scratch of newton_product
  bool newton_tangent_ = false;  // the Newton matrix has the links' tangent (else their secant)
  bool refresh_due_ = false;
  int factorisations_ = 0;
  int factorisations_before_ = 0, column_solves_before_ = 0;  // counted before a resume
  std::optional<Lever> lever_;
  std::vector<double> lever_g_;   // [n][6]: wa / |a| on a, -wb / |b| on b, along the lever's axis
  LinearSolution lever_h_;        // K^-1 g with the current Newton matrix
  double lever_end_ = 0;          // follow(): the lever's motion per unit load factor
  std::vector<double> unit_rhs_;  // follow(): d(loads)/dlambda at fixed x, the lever's k lever_end g included
};

}  // namespace sfrc::dem
