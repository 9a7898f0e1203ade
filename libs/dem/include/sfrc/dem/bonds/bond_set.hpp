#pragma once
// The interface between the solvers and a family of bonds (one bond law). A bond law keeps its
// bonds in its own structure of arrays and implements each operation as one loop over all of
// them: the solvers make one virtual call per bond set and per operation, never one per bond.
// Cohesive beams (beam.hpp) are one such set; interface links with damage (interface_links.hpp)
// are another. A bond physics (physics.hpp) adds its set to the model.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sfrc/dem/model/particles.hpp"

namespace sfrc::io {
class Group;
}

namespace sfrc::dem {

// Bond kinds in files: the phases' beams (sfrc-phases' codes 0-2), then the other bond laws.
enum BondKind : std::uint8_t { matrix_beam = 0, fibre_beam = 1, interface_beam = 2, interface_link = 3 };

// Elastic energy stored in bonds, by mode (J).
struct BondEnergy {
  double axial = 0, bending = 0, torsion = 0, shear = 0;
  double total() const { return axial + bending + torsion + shear; }
  BondEnergy scaled(double factor) const { return {factor * axial, factor * bending, factor * torsion, factor * shear}; }
  BondEnergy& operator+=(const BondEnergy& o) {
    axial += o.axial;
    bending += o.bending;
    torsion += o.torsion;
    shear += o.shear;
    return *this;
  }
};

// A 12 x 12 element stiffness (row-major) coupling the 6 DOFs (ux uy uz rx ry rz) of particle
// i then those of particle j, in global axes.
using ElementSink = std::function<void(std::uint32_t i, std::uint32_t j, const double* k144)>;

// A named per-bond array for outputs (frames) and checkpoints.
struct BondArray {
  std::string name;
  std::string units;
  std::vector<double> values;  // [m] or [m][components]
  int components = 1;
};

// The stiffness-proportional damping force of the explicit solver (paper eq. 10): f, m += -scale
// K [v; w], with K the bonds' linearised stiffness at the current configuration.
struct Damping {
  const double* v;  // [n][3] velocities
  const double* w;  // [n][3] angular velocities
  double scale;     // beta_K, s
  double* f;        // [n][3] damping forces
  double* m;        // [n][3] damping moments
};

// The part of a bond set's linearised stiffness that couples a particle's bonds with one another
// (beyond the 12 x 12 element of each bond): with t_i = sum over the bonds b of particle i of
// w_b n_b . (u_j - u_i) (n_b the chord),
//   K_avg = sum_i s_i grad(t_i) grad(t_i)^T,
// the stiffness of the volumetric beam term (beam.hpp; s_i = -1 / C_i). Its pattern reaches the
// neighbours of neighbours, so linear solvers apply it as a product beside the assembled
// elements instead of storing it.
struct StrainAveraging {
  std::vector<std::uint32_t> pairs;         // [m][2]
  std::vector<double> weighted_chord;       // [m][3] w_b n_b (0 for a bond that does not take part)
  std::vector<double> particle_scale;       // [n] s_i
  mutable std::vector<double> particle_sum;  // [n] scratch of add_product: t_i
  // y ([n][6]: forces then moments per particle) += K_avg x (x [n][6], translations used).
  void add_product(const double* x, double* y) const;
};

class BondSet {
 public:
  virtual ~BondSet() = default;
  virtual std::size_t size() const = 0;          // bonds, broken ones included
  virtual std::size_t intact() const = 0;        // bonds still carrying load
  virtual const std::vector<std::uint32_t>& pairs() const = 0;  // [m][2] particle indices
  // The kind of bond b as the run file's /model/bonds/kind records it (BondKind).
  virtual std::uint8_t kind(std::size_t b) const = 0;

  // f, m ([n][3]) += the bond forces and moments at the current configuration. Adds the stored
  // elastic energy to `energy` when it is not null. A bond law with a strength may break bonds
  // here (before they contribute), so a bond broken at its first loading acts as no bond.
  virtual void add_forces(const Particles& p, double* f, double* m, BondEnergy* energy) = 0;
  // f, m += -scale K [u; theta]: the linearised (secant) stiffness at the current configuration
  // applied to a field of small displacements u and rotations theta ([n][3] each).
  virtual void add_stiffness_product(const Particles& p, const double* u, const double* theta, double scale,
                                     double* f, double* m) const = 0;
  // add_forces, then add_stiffness_product of the damping's velocities: a law may do both in one
  // pass over its bonds (they share the chord), with the same bits as the two calls.
  virtual void add_forces_and_damping(const Particles& p, double* f, double* m, BondEnergy* energy, const Damping& d) {
    add_forces(p, f, m, energy);
    add_stiffness_product(p, d.v, d.w, d.scale, d.f, d.m);
  }
  // True when the forces are a fixed function of the configuration (no damage, breaking or
  // contact): their rate along a motion is then -K v, and the explicit solver takes the
  // stiffness-proportional damping from it instead of a product (explicit.hpp).
  virtual bool elastic() const { return false; }
  // lt, lr ([n]) += the bonds' contribution to a bound on the squared angular frequencies of
  // the particle's translational and rotational rows: the block-Gershgorin sums of the
  // mass-scaled stiffness M^-1/2 K M^-1/2 (the time step of eq. 9 sums over all bonds of a
  // particle; max over particles of max(lt, lr) >= omega_max^2).
  virtual void add_frequency_bounds(const Particles& p, double* lt, double* lr) const = 0;
  // The element stiffness of every intact bond (same matrix as add_stiffness_product).
  virtual void for_each_element(const Particles& p, const ElementSink& sink) const = 0;
  // The part of the stiffness that for_each_element leaves out (StrainAveraging), at the current
  // configuration; none for most laws.
  virtual bool has_strain_averaging() const { return false; }
  virtual StrainAveraging strain_averaging(const Particles&) const { return {}; }
  // Frees the scratch the force and product passes keep between calls (the next pass sizes it
  // again): a linear solve that holds a multigrid hierarchy beside the model calls it.
  virtual void release_scratch() {}
  // Called after an accepted step or increment (damage laws update their history here).
  virtual void commit(const Particles&) {}
  // Energy dissipated by damage so far (J; committed steps only).
  virtual double dissipated() const { return 0.0; }

  // Per-bond state for frames (force, state) and the full state for checkpoints.
  virtual std::vector<BondArray> outputs(const Particles& p) const = 0;
  virtual void save(io::Group& g) const = 0;
  virtual void load(const io::Group& g) = 0;
  virtual std::size_t bytes() const = 0;
};

}  // namespace sfrc::dem
