#pragma once
// A discrete element model: particles and the bond sets acting on them (one set per bond law).
// The solvers see bonds only through BondSet, one call per set and operation.
#include <memory>
#include <vector>

#include "sfrc/dem/bonds/beam.hpp"
#include "sfrc/dem/bonds/bond_set.hpp"
#include "sfrc/dem/model/particles.hpp"

namespace sfrc::dem {

struct Model {
  Particles particles;
  std::vector<std::unique_ptr<BondSet>> bonds;

  Model() = default;
  Model(Model&&) = default;
  Model& operator=(Model&&) = default;

  std::size_t size() const { return particles.size(); }
  // f, m ([n][3]) = the bond forces and moments at the current configuration; adds the stored
  // energy to `energy` when given.
  void forces(double* f, double* m, BondEnergy* energy);
  // forces, and damping.f, damping.m += -damping.scale K [damping.v; damping.w]: one pass per
  // bond set, the bits of forces() then stiffness_product().
  void forces_and_damping(double* f, double* m, BondEnergy* energy, const Damping& damping);
  // f, m += -scale K [u; theta] (linearised stiffness of all bond sets).
  void stiffness_product(const double* u, const double* theta, double scale, double* f, double* m) const;
  // The vectors of a split product ([n][3] each), kept by the caller across products.
  struct SplitVectors {
    std::vector<double> u, theta, f, m;
  };
  // [split.f; split.m] = K [split.u; split.theta] (split.u and split.theta given).
  void split_stiffness_product(SplitVectors& split) const;
  // y = K x for interleaved vectors ([n][6]: displacements then rotations of each particle in,
  // forces then moments out), through split.
  void interleaved_stiffness_product(const double* x, double* y, SplitVectors& split) const;
  // Every bond set elastic (BondSet::elastic).
  bool elastic() const;
  // Per-particle critical time step from the summed stiffness of its bonds (eq. 9 of the paper,
  // in the block-Gershgorin form: 2 / sqrt(sum over the particle's bonds of the mass-scaled
  // stiffness)); infinite for a particle without bonds.
  std::vector<double> critical_time_steps() const;
  // min over particles of critical_time_steps() (infinite without bonds).
  double critical_time_step() const;
  // The cohesive beams (the first set of law "beam"), or null.
  BeamBonds* beams();
  const BeamBonds* beams() const;
  std::size_t bond_count() const;
  // Every bond set's commit() (damage history) after an accepted step or increment.
  void commit();
  // Energy dissipated by all bond sets, J.
  double dissipated() const;
};

// A rigid-body check used by tests and diagnostics: the total linear and angular momentum.
struct Momentum {
  V3 linear{0, 0, 0};
  V3 angular{0, 0, 0};  // about the origin, orbital plus spin
};
Momentum momentum(const Particles& p);
// Kinetic energy of translation plus rotation.
double kinetic_energy(const Particles& p);

}  // namespace sfrc::dem
