#pragma once
// Interface links (paper sec. 4): a normal spring K_n and a tangential spring K_s between two
// particles on either side of an interface (a plane, or a fibre's surface: a normal per link), softened by the bilinear mixed-mode cohesive
// law of cohesive_law.hpp (eqs. 11-28). The openings are the relative displacement of the two
// particles at the link's midpoint (particle rotations theta included, small rotations as in the
// beam-theory references), split along the link's normal n and the tangent plane:
//   u = (xj - xi) - (Ri + Rj) d0 / 2,  d0 = xj0 - xi0,  Ri the rotation of particle i,
//   Un = u . n,  Us = |u - Un n|,   i on the negative side of n
// (to first order u = (xj - xj0) - (xi - xi0) - (theta_i + theta_j)/2 x d0; written with the
// rotations themselves, a rigid rotation of the pair opens nothing, and the linearisation
// below is exact for the rotation increments the solvers apply, q <- exp(dtheta) q).
//
// The normal turns with the pair (normals: follow, the default): n = Rm n0, Rm the mean rotation
// qm = (qi + qj) / |qi + qj|. Under a rigid rotation Q of the pair, u -> Q u and n -> Q n, so Un,
// Us, the damage and the mode mix are unchanged (objective), where a normal fixed in space
// (normals: fixed) reads a turned mode I opening as part shear.
// The forces and moments are then the exact gradient of the link's energy E(Un, Us):
//   f_j = -(fn n + ks u_s), f_i = -f_j,  m_i = -hi x f_j - dE/dtheta_i|n,  hi = Ri d0 / 2,
//   dE/dtheta_i|n = (w_i c + v_i x c) / |qi + qj|,  c = n x dE/dn = (fn - ks Un) (n x u),
// (w_i, v_i) = qi qm^* (the derivative of qm for qi <- exp(dtheta_i) qi), and they balance
// exactly because E is invariant under rotations. With fixed normals the moments are
// m_i = m_j = -(d/2) x f_j (d = xj - xi), which balance the couple of the two forces exactly.
// The Newton matrix uses the current n and the levers hi and leaves out the turn of n: a term
// of relative size |u| / |d0| (1e-5 at an onset opening).
//
// Damage is a history variable: forces use the trial damage max(D_committed, D(u)), and
// commit() (after each explicit step or converged increment) makes it permanent and adds the
// energy dissipated. A broken link (D = 1) acts as a contact when the scene asks for contact
// (it still resists closing with K_n, nothing else), and as no link otherwise.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sfrc/dem/bonds/bond_gather.hpp"
#include "sfrc/dem/bonds/bond_set.hpp"
#include "sfrc/dem/bonds/cohesive_law.hpp"
#include "sfrc/dem/linalg/vec.hpp"
#include "sfrc/dem/model/model.hpp"

namespace sfrc::dem {

struct InterfaceLaw {
  CohesiveParameters cohesive;  // Kn, Ks ignored: per link below
  bool contact = true;          // broken links keep their compression (crack faces do not interpenetrate)
  // Broken links' contact: K_n un for un < 0, nothing open: a kink at un = 0 that Newton can
  // cycle on. With w = contact_smoothing x N / K_n > 0 the force is rounded over |un| < w:
  // K_n g(un), g = un below -w, -(un - w)^2 / (4 w) between, 0 above (C1, conservative).
  double contact_smoothing = 0;
  bool normals_follow = true;  // the normal turns with the pair's mean rotation (false: fixed in space)
};

// B (3 x 12) maps small increments [ui ti uj tj] of a link's two particles to the change of its
// relative displacement: B = [-I, [hi]x, I, [hj]x] (the particles' levers hi = Ri d0 / 2,
// hj = Rj d0 / 2; [h]x the cross-product matrix).
void link_kinematics(V3 hi, V3 hj, double B[3][12]);

class InterfaceLinks final : public BondSet {
 public:
  // Links between pairs (i on the negative side of `normal`), each with its own stiffnesses
  // (N/m). `broken` marks links created broken (a pre-crack kept as contact).
  InterfaceLinks(std::vector<std::uint32_t> pairs, std::vector<double> kn, std::vector<double> ks, V3 normal,
                 const InterfaceLaw& law, const std::vector<std::uint8_t>& broken = {});
  // The same with a unit normal per link ([m][3], i on the negative side of each): the local
  // normal of a curved interface (a fibre's surface).
  InterfaceLinks(std::vector<std::uint32_t> pairs, std::vector<double> kn, std::vector<double> ks,
                 std::vector<double> normals, const InterfaceLaw& law, const std::vector<std::uint8_t>& broken = {});

  std::size_t size() const override { return kn_.size(); }
  std::size_t intact() const override;
  const std::vector<std::uint32_t>& pairs() const override { return ij_; }
  std::uint8_t kind(std::size_t) const override { return BondKind::interface_link; }

  void add_forces(const Particles& p, double* f, double* m, BondEnergy* energy) override;
  void add_stiffness_product(const Particles& p, const double* u, const double* theta, double scale, double* f,
                             double* m) const override;
  void add_frequency_bounds(const Particles& p, double* lt, double* lr) const override;
  void for_each_element(const Particles& p, const ElementSink& sink) const override;
  void commit(const Particles& p) override;
  double dissipated() const override { return dissipated_total_; }
  std::vector<BondArray> outputs(const Particles& p) const override;
  void release_scratch() override { std::vector<double>().swap(contributions_); }
  void save(io::Group& g) const override;
  void load(const io::Group& g) override;
  std::size_t bytes() const override;

  double damage(std::size_t b) const { return damage_[b]; }
  // The mode II share of link b's stored energy, K_s U_s^2 / (K_n <U_n>^2 + K_s U_s^2), at the
  // step its damage began (NaN while it is undamaged): the mode mix its fracture energy was spent at.
  double onset_mode_ii_share(std::size_t b) const { return onset_mode_ii_[b]; }
  double area() const { return law_.cohesive.area; }  // of each link, m^2 (eqs. 12, 16)
  V3 normal(std::size_t b) const { return load3(&normals_[3 * b]); }  // in the reference configuration

  // Path following by the crack tip (quasi_static.control: crack-tip): the effective opening
  // Ue = sqrt(<Un>^2 + Us^2) of link b (eq. 21) and its failure opening Ume at the current mode
  // mix (eq. 27), and the linearised change of Ue for small increments u, theta ([n][3]) from
  // the current configuration: dUe = (<Un> n + u_s) . du / Ue, du the change of eq.'s u above.
  double effective_opening(const Particles& p, std::size_t b) const;
  double failure_opening(const Particles& p, std::size_t b) const;
  // Of an intact elastic state given as small displacements u and rotations theta ([n][3]) from
  // the reference: the factor by which they must be scaled for link b to reach its damage onset
  // (eq. 24; the linearised openings du = uj - ui - (theta_i + theta_j) x d0 / 2 scale with the
  // load and keep their mode mix); +inf for a link they do not open.
  double onset_load_factor(const Particles& p, std::size_t b, const double* u, const double* theta) const;
  double effective_opening_change(const Particles& p, std::size_t b, const double* u, const double* theta) const;
  // Path following by the dissipated energy (quasi_static.control: dissipation; Gutierrez 2004,
  // Verhoosel et al. 2009): the energy the state of the last force evaluation would dissipate
  // beyond the committed one (J), and its linearised change for small increments u, theta: the
  // links on their damage surface (softening under further opening) dissipate w dUe with
  // w = (1/2) k_eff Ume Uce / (Ume - Uce) (eq. 28 and the dissipation of cohesive_update; over
  // the whole softening branch w (Ume - Uce) = A G_c). Brittle links (Ume = Uce) are left out.
  double trial_dissipation() const;
  double dissipation_change(const Particles& p, const double* u, const double* theta) const;
  double link_energy(std::size_t b) const { return link(b).area * toughness(); }
  double toughness() const { return std::min(law_.cohesive.GIc, law_.cohesive.GIIc); }  // the lesser G_c, J/m^2
  // Element stiffness of the links whose damage grows at the last force evaluation: the
  // secant (1 - D) K (default), or the tangent (1 - D) K - sym(K0 u (dD/du)^T), dD/dUe =
  // Ume Uce / (Ue^2 (Ume - Uce)) from eq. 28 at a fixed mode mix (negative in softening: the
  // matrix may then be indefinite, so a solver that factorises it must be ready to fall back).
  void set_tangent(bool tangent) { tangent_ = tangent; }
  // Newton matrices only: a broken (or fully softened) link keeps this fraction of its initial
  // stiffness, so that a particle held only by broken links leaves the matrix regular; the
  // forces are unchanged, so the converged state is too.
  void set_matrix_floor(double fraction) { floor_ = fraction; }
  // Damage advanced between balances (quasi_static.damage: staggered). While held, every link
  // keeps its committed damage in the forces, past its onset too, so that Newton balances a
  // smooth (elastic) law: a brittle link (failure opening of eq. 27 not above its onset opening,
  // eq. 24) jumps from K to 0, which Newton's iterates cycle on, as they do on a steep softening.
  // advance_held_damage() then commits the damage the current (balanced) state gives each link
  // whose damage would grow by more than min_growth (a brittle link breaks), with the energy the
  // law dissipates, and returns how many: the solver balances again at the same load and repeats.
  void set_damage_hold(bool hold) { hold_ = hold; }
  std::size_t advance_held_damage(const Particles& p, double min_growth);
  // The 3 x 3 stiffness k (row-major) link b puts in the Newton matrix (secant or tangent as
  // set above, with the floor) and the levers of its particles: K_e = B^T k B with B of
  // link_kinematics(hi, hj). False when the link has no stiffness (k = 0).
  bool link_matrix(const Particles& p, std::size_t b, double* k, V3& hi, V3& hj) const;

 private:
  // The pair's quaternions on one hemisphere (q and -q are the same rotation), so that their sum
  // is the direction of their mean rotation qm.
  struct PairRotation {
    Q4 qi, qj, mean;
    double sum_norm = 1;  // |qi + qj|
  };
  static PairRotation pair_rotation(const Particles& p, std::uint32_t i, std::uint32_t j);
  struct Openings {
    V3 n;           // the link's normal: turned by turn.mean (normals: follow), or the reference one
    V3 u, us;       // relative displacement, its in-plane part
    double un, s;   // normal opening, |us|
    PairRotation turn;  // normals: follow
    double effective() const { return std::hypot(std::max(un, 0.0), s); }  // Ue, eq. 21
  };
  Openings openings(const Particles& p, std::size_t b) const;
  // The moments of the turn of the normal, -dE/dtheta_i|n and -dE/dtheta_j|n (header), for the
  // normal force fn and secant shear stiffness ks at openings o (normals: follow).
  static void normal_turn_moments(const Openings& o, double fn, double ks, V3& mi, V3& mj);
  // The mode II share of the link's stored energy at openings o, K_s Us^2 / (K_n <Un>^2 + K_s Us^2).
  double mode_ii_share(std::size_t b, const Openings& o) const;
  // Ri d0 / 2: the half link vector d0 turned with particle i.
  static V3 lever(const Particles& p, std::uint32_t i, V3 d0) { return 0.5 * rotate(load4(&p.q[4 * i]), d0); }
  CohesiveParameters link(std::size_t b) const;
  // Secant normal and tangential stiffness of link b at normal opening un, trial damage (a
  // broken link with smoothed contact: the tangent K_n g'(un)).
  void secant(std::size_t b, double un, double& kn, double& ks) const;
  // Smoothed contact of broken link b: true when it applies, with the normal force K_n g(un)
  // (the force along n is minus it) and the stored energy.
  bool smoothed_contact(std::size_t b, double un, double& fn, double& energy) const;

  std::vector<std::uint32_t> ij_;  // [m][2]
  std::vector<double> kn_, ks_;    // [m] initial stiffnesses, N/m
  std::vector<double> damage_;     // [m] committed D
  std::vector<double> trial_;      // [m] D at the last force evaluation
  std::vector<double> trial_dissipation_;  // [m] energy the trial step would dissipate, J
  std::vector<double> onset_mode_ii_;      // [m] mode II share at damage onset (NaN: undamaged)
  std::vector<double> normals_;    // [m][3] unit normals
  InterfaceLaw law_;
  double dissipated_total_ = 0;
  bool tangent_ = false;
  double floor_ = 0;
  bool hold_ = false;
  BondGather gather_;
  mutable std::vector<double> contributions_;  // [m][kContributionStride], scratch of the force passes
  std::vector<double> block_energy_;           // [blocks][2]: normal, shear
};

// The interface links of a model (its first set of them), or null.
const InterfaceLinks* interface_links(const Model& model);

// The Newton-matrix settings of link sets (set_tangent, set_matrix_floor) for the duration of a
// scope, back to the secant without floor after (the forces never see them).
class LinkMatrixScope {
 public:
  LinkMatrixScope(const std::vector<InterfaceLinks*>& links, bool tangent, double floor) : links_(links) {
    for (auto* l : links_) {
      l->set_tangent(tangent);
      l->set_matrix_floor(floor);
    }
  }
  ~LinkMatrixScope() {
    for (auto* l : links_) {
      l->set_tangent(false);
      l->set_matrix_floor(0.0);
    }
  }
  LinkMatrixScope(const LinkMatrixScope&) = delete;
  LinkMatrixScope& operator=(const LinkMatrixScope&) = delete;

 private:
  const std::vector<InterfaceLinks*>& links_;
};

}  // namespace sfrc::dem
