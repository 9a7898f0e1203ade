#pragma once
// Cohesive Euler-Bernoulli beams between particles (André, Iordanoff, Charles, Néauport 2012,
// CMAME 213-216:113; paper sec. 3.2, eqs. 3-4): radius a = r_mu (Ri + Rj) / 2, A = pi a^2,
// I = pi a^4 / 4, J = 2 I, G = E / (2 (1 + nu_mu)), free length L0 = the initial centre distance.
//
// Co-rotational form: the chord n = (xj - xi) / |xj - xi| is the beam axis. Each end keeps the
// bond direction in its particle's body frame (di, dj); its current image e = q d q^-1 measures
// the end's bending rotation against the chord, phi = n x e. Twist is the axial part of the
// relative rotation dq = qj c qi^-1 (c = qj0^-1 qi0), tau = 2 vec(dq) . n. The stored energy
//   U = 1/2 (EA/L0) (L - L0)^2 + (EI/L0) (2 phi_i^2 + 2 phi_i.phi_j + 2 phi_j^2) + 1/2 (GJ/L0) tau^2
// is that of the textbook 12 x 12 beam (EA/L, GJ/L, 12EI/L^3, 6EI/L^2, 4EI/L, 2EI/L) for small
// end rotations; forces and moments are its exact derivatives, so linear and angular momentum
// and energy are conserved and a rigid motion gives exactly zero force. Swapping i and j gives
// the same forces.
//
// Volumetric term (option per bond kind, b = BeamLaw::volumetric; bonded spheres alone cannot
// pass nu ~0.29): with eps_b = (L - L0) / L0 and c_b = (1/2) b E A L0 = kv L0 / 2 (kv = b kn
// L0), each particle's mean strain over its intact bonds ebar_i = sum_b c_b eps_b / C_i, C_i =
// sum_b c_b, and the energy U_vol = sum_i (1/2) sum_b c_b (eps_b - ebar_i)^2. Its exact
// gradient is an axial force along each chord, F_b = kv [eps_b - (ebar_i + ebar_j) / 2] (the
// terms from d ebar / d eps vanish: sum_b c_b (eps_b - ebar_i) = 0), zero under a uniform
// dilation and a rigid motion. b < 0 softens the deviatoric response more than the volumetric
// one and raises the Poisson ratio (docs/validation.md, "Volumetric term"). Its stiffness is the
// element's axial kn (1 + b) plus StrainAveraging (bond_set.hpp), s_i = -1 / C_i.
#include <cstdint>
#include <limits>
#include <vector>

#include "sfrc/dem/bonds/bond_gather.hpp"
#include "sfrc/dem/bonds/bond_set.hpp"
#include "sfrc/dem/linalg/vec.hpp"

namespace sfrc::dem {

// The range of the volumetric term's b where bonded packings stay positive definite
// (docs/validation.md, "Volumetric term": measured on packings of coordination 8.2).
constexpr double kVolumetricMin = -0.9;
constexpr double kVolumetricMax = 4.0;

// Microscopic parameters of one bond kind.
struct BeamLaw {
  double E = 0.0;         // E_mu, Pa
  double r = 0.0;         // r_mu, beam radius over the mean particle radius (eq. 3)
  double nu = 0.3;        // nu_mu, for G = E / (2 (1 + nu)) (André et al. 2012 use 0.3)
  double strength = std::numeric_limits<double>::infinity();  // largest normal stress in the section, Pa
  double volumetric = 0.0;  // b of the volumetric term (0: off)
};

// The stiffness coefficients of one beam.
struct BeamStiffness {
  double kn = 0;  // E A / L0, N/m
  double kb = 0;  // E I / L0, N m
  double kt = 0;  // G J / L0, N m
};
BeamStiffness beam_stiffness(const BeamLaw& law, double Ri, double Rj, double L0);
double beam_radius(const BeamLaw& law, double Ri, double Rj);  // eq. 3

// Everything one beam evaluation returns.
struct BeamResult {
  V3 fj;      // force on j (the force on i is -fj)
  V3 mi, mj;  // moments on i and j
  double axial_force = 0;                  // N = kn (L - L0), positive in tension
  double bending_moment = 0;               // largest end bending moment, N m
  double e_axial = 0, e_bending = 0, e_torsion = 0;
  double length = 0;                       // L
};

// One beam at the configuration (xi, qi), (xj, qj) (see the header comment for the symbols).
// Volumetric: the axial force gains kv [eps - mean] = kv_over_L0 (L - L0) - kv_mean (kv_mean =
// kv (ebar_i + ebar_j) / 2); e_axial stays the beam's own, the term's energy is the caller's.
template <bool Volumetric = false>
[[gnu::always_inline]] inline BeamResult beam_evaluate(V3 xi, V3 xj, Q4 qi, Q4 qj, V3 di, V3 dj, Q4 c, double L0, BeamStiffness k,
                                                       double kv_over_L0 = 0, double kv_mean = 0) {
  BeamResult r;
  const V3 d = xj - xi;
  const double L = std::sqrt(dot(d, d));
  const double inv_L = 1.0 / L;
  const V3 n = inv_L * d;
  const V3 ei = rotate(qi, di), ej = rotate(qj, dj);
  const V3 phi_i = cross(n, ei), phi_j = cross(n, ej);
  const V3 gi = k.kb * (4.0 * phi_i + 2.0 * phi_j);  // dU/dphi_i
  const V3 gj = k.kb * (2.0 * phi_i + 4.0 * phi_j);
  Q4 dq = qj * c * conj(qi);
  const double hemisphere = dq.w < 0 ? -1.0 : 1.0;  // q and -q are one rotation: take w >= 0 (a select, no branch)
  dq = {hemisphere * dq.w, hemisphere * dq.x, hemisphere * dq.y, hemisphere * dq.z};
  const V3 dv = dq.vec();
  const double tau = 2.0 * dot(dv, n);
  const double kt_tau = k.kt * tau;
  const double N_beam = k.kn * (L - L0);
  double N = N_beam;
  if constexpr (Volumetric) N = N_beam + (kv_over_L0 * (L - L0) - kv_mean);
  // dU/dd: the axial part along n, the bending and twist parts perpendicular to it.
  V3 s = cross(ei, gi) + cross(ej, gj) + (2.0 * kt_tau) * dv;
  s = s - dot(s, n) * n;
  r.fj = -(N * n + inv_L * s);
  const V3 tw = kt_tau * (dq.w * n);
  const V3 tx = kt_tau * cross(n, dv);
  r.mi = tw + tx - cross(ei, cross(gi, n));
  r.mj = tx - tw - cross(ej, cross(gj, n));
  r.axial_force = N;
  r.bending_moment = std::sqrt(std::fmax(dot(gi, gi), dot(gj, gj)));
  r.e_axial = 0.5 * N_beam * (L - L0);
  r.length = L;
  r.e_bending = k.kb * (2.0 * dot(phi_i, phi_i) + 2.0 * dot(phi_i, phi_j) + 2.0 * dot(phi_j, phi_j));
  r.e_torsion = 0.5 * kt_tau * tau;
  return r;
}

// The linearised beam (material stiffness at the chord n, length L) applied to small
// displacements ui, uj and rotations ti, tj: the textbook 12 x 12 matrix in the chord frame.
// Volumetric: the axial force gains kv_over_L0 e - kv_dmean (kv_dmean = kv (d ebar_i + d ebar_j)
// / 2 of the field).
struct BeamLinear {
  V3 fj, mi, mj;  // f_i = -f_j
};
template <bool Volumetric = false>
inline BeamLinear beam_linear(V3 n, double L, V3 ui, V3 uj, V3 ti, V3 tj, BeamStiffness k, double kv_over_L0 = 0,
                              double kv_dmean = 0) {
  const V3 du = uj - ui;
  const V3 chord = (1.0 / L) * cross(du, n);  // rotation of the chord, perpendicular to n
  const V3 pi = ti - dot(ti, n) * n, pj = tj - dot(tj, n) * n;
  const V3 phi_i = pi + chord, phi_j = pj + chord;
  const V3 gi = k.kb * (4.0 * phi_i + 2.0 * phi_j), gj = k.kb * (2.0 * phi_i + 4.0 * phi_j);
  const double e = dot(du, n);
  const double t = k.kt * dot(tj - ti, n);
  BeamLinear r;
  double axial = k.kn * e;
  if constexpr (Volumetric) axial = axial + (kv_over_L0 * e - kv_dmean);
  r.fj = (-axial) * n + (1.0 / L) * cross(gi + gj, n);
  r.mi = t * n - gi;
  r.mj = -t * n - gj;
  return r;
}

struct BeamPass;  // the arrays one kernel call reads and writes (beam.cpp)

// All cohesive beams of a model, structure of arrays.
class BeamBonds final : public BondSet {
 public:
  // Beams between the given pairs at the particles' current configuration (the stress-free
  // state). law_of_kind[kind[b]] gives each bond's parameters.
  BeamBonds(const Particles& p, std::vector<std::uint32_t> pairs, std::vector<std::uint8_t> kind,
            const std::vector<BeamLaw>& law_of_kind);

  std::size_t size() const override { return L0_.size(); }
  std::size_t intact() const override;
  const std::vector<std::uint32_t>& pairs() const override { return ij_; }
  bool elastic() const override { return !breakable_; }

  void add_forces(const Particles& p, double* f, double* m, BondEnergy* energy) override;
  void add_forces_and_damping(const Particles& p, double* f, double* m, BondEnergy* energy,
                              const Damping& damping) override;
  void add_stiffness_product(const Particles& p, const double* u, const double* theta, double scale, double* f,
                             double* m) const override;
  void add_frequency_bounds(const Particles& p, double* lt, double* lr) const override;
  void for_each_element(const Particles& p, const ElementSink& sink) const override;
  std::vector<BondArray> outputs(const Particles& p) const override;
  void release_scratch() override;
  void save(io::Group& g) const override;
  void load(const io::Group& g) override;
  std::size_t bytes() const override;

  // Newton matrices (quasi-static displacement control): while on, the element matrices and the
  // stiffness product add to each beam the geometric stiffness of its axial force
  // N = kn (L - L0) turning with the chord, (N / L) (I - n n^T) on the relative translation,
  // which slender beams (small r_mu: lateral stiffness 12 E I / L^3 small against E A / L) need
  // for Newton to converge in bending; compression is floored at -6 E I / L^3 (half the lateral
  // stiffness) to keep the matrix positive. The forces never see it. It resists a rigid rotation
  // of the stressed beams (their forces turn), so the reactions of a solve with it balance only to
  // first order.
  void set_geometric_stiffness(bool on) { geometric_ = on; }

  // Per-bond access (tests, outputs).
  const BeamStiffness& stiffness(std::size_t b) const { return k_[b]; }
  double rest_length(std::size_t b) const { return L0_[b]; }
  V3 reference_direction(std::size_t b, int end) const { return load3(&dir_[6 * b + 3 * end]); }  // end 0: i, 1: j
  Q4 reference_rotation(std::size_t b) const { return load4(&c_[4 * b]); }
  bool broken(std::size_t b) const { return alive_[b] == 0; }
  bool volumetric() const { return !volumetric_.empty(); }
  bool has_strain_averaging() const override { return volumetric(); }
  StrainAveraging strain_averaging(const Particles& p) const override;
  std::uint8_t kind(std::size_t b) const override { return kind_[b]; }

 private:
  template <bool Energy>
  void forces_loop(const Particles& p, double* f, double* m, BondEnergy* energy, const Damping* damping);
  template <bool Energy>
  void breakable_loop(const Particles& p, double* f, double* m, BondEnergy* energy);
  void add_block_energies(std::size_t blocks, BondEnergy* energy) const;
  double geometric_stiffness(std::size_t b, double L) const;  // N / L at length L, floored
  void add_geometric_product(const Particles& p, const double* u, double scale, std::size_t begin, std::size_t end) const;
  // The arrays of a pass; mean_width: the volumetric means per particle it needs (1: of the
  // configuration, 2: and of a field).
  BeamPass pass(const Particles& p, std::size_t mean_width = 1) const;
  // The volumetric term's particle means: mean_strain_[k][0] = ebar_k at the configuration and,
  // with `field`, [k][1] = its change under the small displacements `field`. A work-sharing
  // pass (call inside a parallel region or serially).
  void mean_strains(const Particles& p, const double* field, std::size_t width) const;
  void refresh_weights(std::size_t particles) const;  // inverse_weight_ from the intact bonds
  double kv(std::size_t b) const { return volumetric_[b] * L0_[b]; }  // b kn L0, N

  std::vector<std::uint32_t> ij_;     // [m][2]
  std::vector<double> L0_;            // [m]
  std::vector<double> dir_;           // [m][6]: di then dj, body frames
  std::vector<double> c_;             // [m][4]: qj0^-1 qi0
  std::vector<BeamStiffness> k_;      // [m]
  std::vector<double> stress_scale_;  // [m][2]: 1/A and a/I (breakable kinds only)
  std::vector<double> strength_;      // [m] Pa (infinite: unbreakable)
  std::vector<std::uint8_t> kind_;    // [m]
  std::vector<std::uint8_t> alive_;   // [m] 1 intact, 0 broken
  std::vector<double> volumetric_;  // [m] kv / L0 = b kn (N/m; kv = b kn L0); empty: term off
  mutable std::vector<double> inverse_weight_;  // [n] 1 / C_i over the intact bonds (0: none takes part)
  mutable std::vector<double> bond_strain_;     // [m][width] scratch: c_b eps_b (and c_b d eps_b)
  mutable std::vector<double> mean_strain_;     // [n][width] scratch: ebar_i (and d ebar_i)
  bool breakable_ = false;
  bool geometric_ = false;
  std::size_t intact_ = 0;
  BondGather gather_;
  std::vector<double> contributions_;          // [m][kContributionStride], scratch of the force pass
  mutable std::vector<double> product_;        // [m][kContributionStride], scratch of the stiffness product
  std::vector<double> block_energy_;           // [blocks][3]
};

}  // namespace sfrc::dem
