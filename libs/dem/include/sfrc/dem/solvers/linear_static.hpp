#pragma once
// The linear-static solver: the bonded lattice linearised at the model's current configuration
// (6 DOFs per particle, every bond set's element stiffness), Dirichlet conditions from the
// boundary, solved directly (CHOLMOD) or by conjugate gradients preconditioned by
// smoothed-aggregation multigrid with the six rigid-body modes (ours, or PETSc's GAMG), or by
// block Jacobi, for comparison. Iterative solves stop on the residual AND on the balance of reactions: a small
// residual alone can hide large errors in bending (../shared/notes/dem.md).
#include <memory>
#include <string>
#include <vector>

#include "sfrc/core/config.hpp"
#include "sfrc/dem/linalg/amg.hpp"
#include "sfrc/dem/boundary/boundary.hpp"
#include "sfrc/dem/model/model.hpp"
#include "sfrc/dem/linalg/sparse.hpp"

namespace sfrc::dem {

struct LinearSettings {
  // petsc: conjugate gradients preconditioned by PETSc's GAMG (linalg/petsc_gamg.hpp), assembled.
  enum class Method { automatic, direct, amg, jacobi, petsc };
  Method method = Method::automatic;
  // How the solve reads the stiffness: assembled into a block matrix, or matrix-free (the bonds'
  // own product, no fine-level matrix: multigrid only; automatic: matrix-free whenever the
  // method is multigrid). A matrix-free system reads the model at every solve: the model must
  // not change while the system is used.
  enum class Operator { automatic, assembled, matrix_free };
  Operator stiffness = Operator::automatic;
  std::size_t direct_limit = 2000;   // automatic: direct up to this many particles (AMG is faster beyond)
  double tolerance = 1e-8;           // ||r|| / ||b|| (diagonally scaled system)
  double balance_tolerance = 1e-6;   // |sum of reactions and loads| / their scale, forces and moments
  int max_iterations = 1000;
  AmgSettings amg;
  std::string field_prefix = "linear";
  bool indefinite = false;  // direct: LDL' (symmetric indefinite, e.g. a softening tangent) instead of Cholesky
};
const char* method_name(LinearSettings::Method m);
// Whether a system built with these settings for this many particles is matrix-free.
bool solves_matrix_free(const LinearSettings& linear, std::size_t particles);

struct LinearReport {
  std::string method;
  std::string stiffness;  // "assembled" or "matrix-free"
  int iterations = 0;
  double residual = 0;  // final relative residual (direct: of the solution)
  double balance = 0;   // final reaction balance
  bool converged = false;
  double seconds_assemble = 0, seconds_setup = 0, seconds_solve = 0;
  std::size_t matrix_bytes = 0, solver_bytes = 0;
  std::size_t system_bytes = 0;  // the system's own vectors: scaling, masks, product scratch
  AmgBytes amg_bytes;            // the multigrid hierarchy by part (solver_bytes is its total)
  std::vector<AmgLevelInfo> levels;
  std::vector<double> history;
};

struct LinearSolution {
  std::vector<double> u, theta;   // [n][3] displacement and rotation increments
  std::vector<double> reactions;  // per boundary constraint (N or N m)
  LinearReport report;
};

// The assembled stiffness K (BSR-6, both triangles) at the current configuration.
BlockMatrix assemble_stiffness(const Model& model);

// The stiffness of a model at its current configuration with the boundary's Dirichlet DOFs,
// factorised (direct) or with its multigrid hierarchy built (amg), ready for several solves.
class LinearSystem {
 public:
  // Throws sfrc::Error when the structure is free to move (direct) or a DOF has no stiffness.
  LinearSystem(const Model& model, const Boundary& boundary, const LinearSettings& settings);
  ~LinearSystem();
  LinearSystem(const LinearSystem&) = delete;
  LinearSystem& operator=(const LinearSystem&) = delete;
  // Solves K [u; theta] = f with u = prescribed[k] on constraint k (an increment from the
  // configuration the system was built at) and f = loads ([n][6]: forces then moments per
  // particle; empty for none). Throws sfrc::Error when the iterative solver does not converge.
  LinearSolution solve(const std::vector<double>& prescribed, const std::vector<double>& loads) const;
  // K^-1 f for `columns` load vectors at once with the prescribed DOFs held (increments 0):
  // loads and the result are [columns][n][6] (forces then moments per particle; the result's
  // displacements then rotations). With the direct solver one multi-column solve.
  std::vector<double> solve_held(const std::vector<double>& loads, std::size_t columns) const;
  const LinearReport& setup_report() const;
  // z ~= K^-1 r once, as a preconditioner of another solver ([n][6] both, the prescribed DOFs
  // held: zero in z): the factor's solve (direct) or one V-cycle (multigrid); the volumetric
  // term's coupling is left out.
  void precondition(const double* r, double* z) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One solve (LinearSystem built and used once).
LinearSolution solve_linear(const Model& model, const Boundary& boundary, const std::vector<double>& prescribed,
                            const std::vector<double>& loads, const LinearSettings& settings);

// Balance of reactions and loads ([n][6], may be empty): |sum F| / scale and |sum M| /
// (scale x size) with forces and moments about the centre of the particles, scale = half the
// sum of the absolute forces (moments over the size counted as forces). Zero at equilibrium.
double reaction_balance(const Particles& p, const Boundary& b, const std::vector<double>& reactions,
                        const std::vector<double>& loads);

// The lowest angular frequency excited from `start` ([n][6]: a displacement field, e.g. the
// static response to the loading) by inverse iteration K x_k+1 = M x_k with the boundary's
// prescribed DOFs held, rad/s: the Rayleigh quotient once it changes by less than `tolerance`
// (relative) from one step to the next, or after `max_iterations` steps. It approaches omega_1^2
// from above: a step too few gives too short a period.
struct FrequencyEstimate {
  double omega = 0;    // rad/s
  int iterations = 0;
  bool converged = false;
};
FrequencyEstimate fundamental_frequency(const Model& model, const Boundary& boundary, const LinearSettings& settings,
                                        std::vector<double> start, int max_iterations, double tolerance);

// x += u, q = exp(theta) q (exact rotation), for every particle.
void apply_increment(Model& model, const std::vector<double>& u, const std::vector<double>& theta);

// Whether the linear solves of a model of this many particles are direct (CHOLMOD): `direct`,
// or `auto` up to direct_limit particles.
bool solves_directly(const LinearSettings& linear, std::size_t particles);

// Reads the scene's optional `linear` section (docs/file-formats.md); errors name the key.
LinearSettings read_linear_settings(const Config& scene);

}  // namespace sfrc::dem
