#pragma once
// The explicit solver: Velocity-Verlet (kick-drift-kick) in translation and rotation, with the
// exact quaternion of w dt for the rotation (renormalised), Rayleigh damping C = alpha M +
// beta_K K with the damping force taken at the half-step velocity (the lagged scheme whose
// stability Belytschko et al. analyse), and the time step of eqs. 9-10 of the paper:
//   dt = Ct min_i dt_crit,i   (eq. 9; dt_crit,i from the summed stiffness of particle i's bonds)
//   dt' = dt / beta for beta > 1 (eq. 10).
// The paper's beta is dimensionless; it is read here as twice the damping ratio of the highest
// frequency the eq. 9 bound allows: beta_K = beta dt_crit / 2, so xi(omega) = beta_K omega / 2
// and xi(2 / dt_crit) = beta / 2. With that reading eq. 10 is the large-beta limit of
// Belytschko's bound dt <= (2 / omega_max)(sqrt(1 + xi^2) - xi) (docs/validation.md).
//
// With elastic bonds (Model::elastic) the stiffness-proportional force beta_K K v_{n+1/2} is
// taken from the rate of the bond forces, beta_K (f(x_{n+1}) - f(x_n)) / dt: the drift makes
// x_{n+1} - x_n = dt v_{n+1/2} exactly, so for a constant K both are the same force, and for the
// co-rotational beams they differ by the geometric stiffness (of the order of the strain). It
// costs a pass over the particles instead of a product over the bonds.
//
// A time step above the stability limit (omega_max by Lanczos iteration on M^-1/2 K M^-1/2,
// damping included) is refused; a run whose energy grows past what the loads supplied is stopped
// with a diagnosis (BlowUp), before anything is written.
#include <cstdint>
#include <string>
#include <vector>

#include "sfrc/core/config.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/dem/boundary/boundary.hpp"
#include "sfrc/dem/model/model.hpp"

namespace sfrc::io {
class Group;
}

namespace sfrc::dem {

// How the stiffness-proportional damping force beta_K K v is computed: from the rate of the
// bond forces where every bond set is elastic, else by the product (automatic), or always one way.
enum class StiffnessDamping { automatic, force_rate, product };

struct ExplicitSettings {
  double Ct = 0.3;          // safety factor of eq. 9 (the paper's DCB value)
  double time_step = 0;     // s; 0: Ct min dt_crit, then eq. 10
  double beta = 0;          // the paper's damping coefficient (eq. 10), dimensionless
  double alpha = 0;         // mass-proportional damping, 1/s
  StiffnessDamping stiffness_damping = StiffnessDamping::automatic;
  // Local (non-viscous) damping, Cundall 1987: a force -lambda |f| sign(v) per component, which
  // opposes acceleration, not motion: it does not drag a body moved at a steady speed (mass-
  // proportional damping adds alpha M v to the reaction of a large-deflection test). 0 to 1.
  double local_damping = 0;
  // Mass-proportional damping acts on v - rate(t) shape instead of v when `reference_shape`
  // ([n][6]: translations then rotations per particle) is given: shape is the static response to
  // the prescribed motions, rate(t) = reference_rate.du(t) / reference_rate.value, so that the
  // quasi-static deformation of a large-deflection test is not dragged (alpha M v would add to its
  // reaction) while the vibrations about it are damped.
  std::vector<double> reference_shape;
  Motion reference_rate;
  // Selective mass scaling: the mass and inertia of every particle whose critical time step is
  // below this quantile of all particles' are raised until it reaches it (0: off). Small
  // particles of a polydisperse packing limit the step; a few per cent of them carry a tiny
  // fraction of the mass (reported as added_mass).
  double mass_scaling = 0;
  bool track_energy = true; // external work, elastic, kinetic, damped at every step
  int lanczos_iterations = 300;
  int check_interval = 100;        // steps between blow-up checks
  double energy_growth_limit = 1e3;  // stop when KE + U > limit x (initial energy + external work)
  bool allow_unstable = false;     // tests only: run a time step above the stability limit
  std::string field_prefix = "explicit";  // configuration section named in errors
};

struct Stability {
  double dt_critical = 0;   // min_i dt_crit,i (eq. 9 without Ct), s
  double omega_bound = 0;   // 2 / dt_critical: the block-Gershgorin bound on omega_max, rad/s
  double omega_max = 0;     // Lanczos estimate of the highest frequency (prescribed DOFs removed)
  int lanczos_iterations = 0;
  double beta_K = 0;        // stiffness-proportional damping coefficient, s
  double xi_max = 0;        // damping ratio at omega_max
  bool force_rate_damping = false;  // beta_K K v from the rate of the bond forces
  double dt_limit = 0;      // Belytschko's bound at omega_max with xi_max, s
  double dt = 0;            // the time step used, s
  double added_mass = 0;    // selective mass scaling: added mass / total mass
  std::size_t scaled_particles = 0;
};

// Belytschko's stability bound of the central-difference scheme with damping ratio xi.
double damped_stability_limit(double omega, double xi);

// Energies since the start (J): external work = elastic + kinetic + damped when the balance closes.
struct Energies {
  double external = 0;
  double elastic = 0;
  double kinetic = 0;
  double damped = 0;
  double dissipated = 0;  // by damage of the bonds (interface links)
  BondEnergy bonds;
  double initial = 0;  // elastic + kinetic at t = 0
  double balance_error() const { return external + initial - (elastic + kinetic + damped + dissipated); }
};

// Thrown when the energy grows without a cause (an unstable time step, a bad configuration).
class BlowUp : public Error {
 public:
  using Error::Error;
};

class ExplicitSolver {
 public:
  // The boundary is finalised here. Throws sfrc::Error when the time step is above the limit.
  ExplicitSolver(Model& model, Boundary boundary, const ExplicitSettings& settings);

  void step();
  // Replaces the time step by a smaller one (e.g. to land exactly on the end of a loading);
  // throws sfrc::Error above the stability limit. Only before the first step.
  void set_time_step(double dt);
  // Runs n steps (stops early and throws BlowUp on energy growth).
  void run(std::uint64_t n);

  double time() const { return t_; }
  std::uint64_t steps() const { return step_; }
  double dt() const { return stability_.dt; }
  const Stability& stability() const { return stability_; }
  const Boundary& boundary() const { return boundary_; }
  Model& model() { return model_; }
  const Model& model() const { return model_; }
  // Energies at the current step (elastic and kinetic are computed on demand when not tracked).
  Energies energies();
  // Generalised reaction (N or N m) of each constraint of boundary().constraints at the
  // current step: what the support applies to the particle.
  const std::vector<double>& reactions() const { return reaction_; }
  // Elastic forces and moments of the bonds at the current step, [n][3].
  const std::vector<double>& forces() const { return f_; }
  const std::vector<double>& moments() const { return m_; }

  // Checkpoint: the whole state needed to continue bit for bit.
  void save(io::Group& g) const;
  void load(const io::Group& g);

 private:
  // f_, m_ (and with `damping` its stiffness-proportional forces into fd_, md_) at the current
  // configuration; the bond energies when `energy`.
  void compute_forces(bool energy, const Damping* damping = nullptr);
  // fd_, md_ = the damping forces and moments at velocities v, w (Rayleigh and local damping).
  void damping_forces(const double* v, const double* w, double t);
  void mass_and_local_damping(const double* v, const double* w, double t);  // damping_forces without K
  // damping_forces with K v taken from the force rate: fd_, md_ = mass and local damping at v, w
  // + beta_K (f_ - f_previous_) / dt (see the header comment).
  void force_rate_damping(const double* v, const double* w, double t);
  void prescribe(double t_from, double t_to, bool full_step);
  void check_growth();

  Model& model_;
  Boundary boundary_;
  ExplicitSettings settings_;
  Stability stability_;
  std::vector<double> inv_m_, inv_i_;
  void kick(double t_force, bool damping_work);
  std::vector<double> f_, m_, fd_, md_;
  std::vector<double> f_previous_, m_previous_;  // the bond forces of the step before (force-rate damping)
  std::vector<double> reaction_;
  std::vector<double> block_work_;  // per-block sums of the damping work (kick)
  double t_ = 0;
  std::uint64_t step_ = 0;
  double external_ = 0, damped_ = 0, initial_ = 0;
  BondEnergy bond_energy_;
  bool energy_current_ = false;
  bool damping_ = false;
};

// Reads the scene's optional `explicit` section (docs/file-formats.md); errors name the key.
ExplicitSettings read_explicit_settings(const Config& scene);

}  // namespace sfrc::dem
