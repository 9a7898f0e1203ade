#include "sfrc/dem/bonds/interface_links.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sfrc/core/error.hpp"
#include "sfrc/io/h5.hpp"

namespace sfrc::dem {

namespace {
std::vector<double> repeated(V3 normal, std::size_t m) {
  const V3 n = (1.0 / norm(normal)) * normal;
  std::vector<double> out(3 * m);
  for (std::size_t b = 0; b < m; ++b) store3(&out[3 * b], n);
  return out;
}
}  // namespace

InterfaceLinks::InterfaceLinks(std::vector<std::uint32_t> pairs, std::vector<double> kn, std::vector<double> ks, V3 normal,
                               const InterfaceLaw& law, const std::vector<std::uint8_t>& broken)
    : InterfaceLinks(std::move(pairs), kn, std::move(ks), repeated(normal, kn.size()), law, broken) {}

InterfaceLinks::InterfaceLinks(std::vector<std::uint32_t> pairs, std::vector<double> kn, std::vector<double> ks,
                               std::vector<double> normals, const InterfaceLaw& law, const std::vector<std::uint8_t>& broken)
    : ij_(std::move(pairs)), kn_(std::move(kn)), ks_(std::move(ks)), normals_(std::move(normals)), law_(law) {
  const std::size_t m = kn_.size();
  if (ij_.size() != 2 * m || ks_.size() != m || normals_.size() != 3 * m || (!broken.empty() && broken.size() != m))
    throw Error("InterfaceLinks: pairs, stiffnesses, normals and states of different lengths");
  damage_.assign(m, 0.0);
  for (std::size_t b = 0; b < broken.size(); ++b)
    if (broken[b]) damage_[b] = 1.0;
  trial_ = damage_;
  trial_dissipation_.assign(m, 0.0);
  onset_mode_ii_.assign(m, std::numeric_limits<double>::quiet_NaN());
  gather_ = BondGather(ij_);
}

std::size_t InterfaceLinks::intact() const {
  return static_cast<std::size_t>(std::count_if(damage_.begin(), damage_.end(), [](double d) { return d < 1.0; }));
}

InterfaceLinks::Openings InterfaceLinks::openings(const Particles& p, std::size_t b) const {
  const std::uint32_t i = ij_[2 * b], j = ij_[2 * b + 1];
  Openings o;
  const V3 d0 = load3(&p.x0[3 * j]) - load3(&p.x0[3 * i]);
  o.u = (load3(&p.x[3 * j]) - load3(&p.x[3 * i])) - (lever(p, i, d0) + lever(p, j, d0));
  if (law_.normals_follow) {
    o.turn = pair_rotation(p, i, j);
    o.n = rotate(o.turn.mean, normal(b));
  } else {
    o.n = normal(b);
  }
  o.un = dot(o.u, o.n);
  o.us = o.u - o.un * o.n;
  o.s = norm(o.us);
  return o;
}

InterfaceLinks::PairRotation InterfaceLinks::pair_rotation(const Particles& p, std::uint32_t i, std::uint32_t j) {
  PairRotation r;
  r.qi = load4(&p.q[4 * i]);
  r.qj = load4(&p.q[4 * j]);
  if (r.qi.w * r.qj.w + r.qi.x * r.qj.x + r.qi.y * r.qj.y + r.qi.z * r.qj.z < 0)
    r.qj = {-r.qj.w, -r.qj.x, -r.qj.y, -r.qj.z};
  const Q4 sum{r.qi.w + r.qj.w, r.qi.x + r.qj.x, r.qi.y + r.qj.y, r.qi.z + r.qj.z};
  r.sum_norm = std::sqrt(sum.w * sum.w + sum.x * sum.x + sum.y * sum.y + sum.z * sum.z);
  const double inv = 1.0 / r.sum_norm;
  r.mean = {inv * sum.w, inv * sum.x, inv * sum.y, inv * sum.z};
  return r;
}

namespace {
// dE/dtheta of a particle with quaternion q for E depending on the normal n = Rm n0 alone:
// (w c + v x c) / |qi + qj| with (w, v) = q qm^*, c = n x dE/dn.
V3 normal_turn_gradient(Q4 q, Q4 mean, double sum_norm, V3 c) {
  const Q4 rel = q * conj(mean);
  const V3 v{rel.x, rel.y, rel.z};
  return (1.0 / sum_norm) * (rel.w * c + cross(v, c));
}
}  // namespace

void InterfaceLinks::normal_turn_moments(const Openings& o, double fn, double ks, V3& mi, V3& mj) {
  const PairRotation& r = o.turn;
  const V3 c = (fn - ks * o.un) * cross(o.n, o.u);  // n x dE/dn, dE/dn = (fn - ks Un) u
  mi = -normal_turn_gradient(r.qi, r.mean, r.sum_norm, c);
  mj = -normal_turn_gradient(r.qj, r.mean, r.sum_norm, c);
}

double InterfaceLinks::mode_ii_share(std::size_t b, const Openings& o) const {
  const double unp = std::max(o.un, 0.0), mode_i = kn_[b] * unp * unp, mode_ii = ks_[b] * o.s * o.s;
  return mode_i + mode_ii > 0 ? mode_ii / (mode_i + mode_ii) : 0.0;
}

double InterfaceLinks::effective_opening(const Particles& p, std::size_t b) const {
  return openings(p, b).effective();
}

double InterfaceLinks::failure_opening(const Particles& p, std::size_t b) const {
  const Openings o = openings(p, b);
  return cohesive_openings(link(b), o.un, o.s).failure;
}

double InterfaceLinks::onset_load_factor(const Particles& p, std::size_t b, const double* u, const double* theta) const {
  const std::uint32_t i = ij_[2 * b], j = ij_[2 * b + 1];
  const V3 d0 = load3(&p.x0[3 * j]) - load3(&p.x0[3 * i]);
  const V3 du = load3(&u[3 * j]) - load3(&u[3 * i]) - cross(0.5 * (load3(&theta[3 * i]) + load3(&theta[3 * j])), d0);
  const V3 n = normal(b);
  const double un = dot(du, n), us = norm(du - un * n);
  const double ue = std::hypot(std::max(un, 0.0), us);
  if (!(ue > 0)) return std::numeric_limits<double>::infinity();
  return cohesive_openings(link(b), un, us).onset / ue;
}

double InterfaceLinks::effective_opening_change(const Particles& p, std::size_t b, const double* u,
                                                const double* theta) const {
  const Openings o = openings(p, b);
  const double ue = o.effective();
  if (!(ue > 0)) return 0.0;
  const std::uint32_t i = ij_[2 * b], j = ij_[2 * b + 1];
  const V3 d0 = load3(&p.x0[3 * j]) - load3(&p.x0[3 * i]);
  const V3 du = (load3(&u[3 * j]) - load3(&u[3 * i])) + cross(lever(p, i, d0), load3(&theta[3 * i])) +
                cross(lever(p, j, d0), load3(&theta[3 * j]));
  const V3 dir = std::max(o.un, 0.0) * o.n + o.us;  // gradient of Ue in u, times Ue
  return dot(dir, du) / ue;
}

double InterfaceLinks::trial_dissipation() const {
  double total = 0;
  for (std::size_t b = 0; b < size(); ++b)
    if (trial_[b] > damage_[b]) total += trial_dissipation_[b];
  return total;
}

double InterfaceLinks::dissipation_change(const Particles& p, const double* u, const double* theta) const {
  double total = 0;
  for (std::size_t b = 0; b < size(); ++b) {
    if (trial_[b] >= 1.0) continue;
    const Openings o = openings(p, b);
    const double ue = o.effective();
    const CohesiveOpenings c = cohesive_openings(link(b), o.un, o.s);
    if (!(ue > c.onset) || !(c.failure > c.onset * (1 + 1e-12))) continue;
    const double d = c.failure * (ue - c.onset) / (ue * (c.failure - c.onset));  // eq. 28 at Ue
    if (d < trial_[b] * (1 - 1e-9)) continue;  // inside the damage surface: unloads elastically
    const double unp = std::max(o.un, 0.0);
    const double k_eff = (kn_[b] * unp * unp + ks_[b] * o.s * o.s) / (ue * ue);
    const double w = 0.5 * k_eff * c.failure * c.onset / (c.failure - c.onset);
    total += w * effective_opening_change(p, b, u, theta);  // signed: a linear functional of (u, theta)
  }
  return total;
}

CohesiveParameters InterfaceLinks::link(std::size_t b) const {
  CohesiveParameters c = law_.cohesive;
  c.Kn = kn_[b];
  c.Ks = ks_[b];
  return c;
}

bool InterfaceLinks::smoothed_contact(std::size_t b, double un, double& fn, double& energy) const {
  if (!(law_.contact && law_.contact_smoothing > 0 && trial_[b] >= 1.0)) return false;
  const double w = law_.contact_smoothing * law_.cohesive.N / kn_[b], k = kn_[b];
  if (un <= -w) {
    fn = k * un;
    energy = k * (0.5 * un * un + w * w / 6);
  } else if (un < w) {
    fn = -k * (un - w) * (un - w) / (4 * w);
    energy = k * (w - un) * (w - un) * (w - un) / (12 * w);
  } else {
    fn = energy = 0;
  }
  return true;
}

void InterfaceLinks::secant(std::size_t b, double un, double& kn, double& ks) const {
  const double d = trial_[b];
  if (d >= 1.0 && !law_.contact) {
    kn = ks = 0;
    return;
  }
  if (d >= 1.0 && law_.contact_smoothing > 0) {  // the tangent K_n g'(un) of the smoothed contact
    const double w = law_.contact_smoothing * law_.cohesive.N / kn_[b];
    kn = un <= -w ? kn_[b] : un < w ? kn_[b] * (w - un) / (2 * w) : 0.0;
    ks = 0;
    return;
  }
  kn = un > 0 ? (1 - d) * kn_[b] : kn_[b];  // compression: contact, never damaged
  ks = (1 - d) * ks_[b];
}

// Each link's force into its slot (parallel over links), then the gather in link order
// (bond_gather.hpp): the serial loop's bits on any number of threads.
void InterfaceLinks::add_forces(const Particles& p, double* f, double* m, BondEnergy* energy) {
  const std::size_t nl = size();
  const std::size_t blocks = (nl + kSumBlock - 1) / kSumBlock;
  contributions_.resize(kContributionStride * nl);
  block_energy_.assign(2 * blocks, 0.0);
  double* out_all = contributions_.data();
#pragma omp parallel if (nl > kParallelBonds)
  {
#pragma omp for schedule(static)
    for (std::size_t block = 0; block < blocks; ++block) {
      // The first block starts from the energy passed in, so that a single block adds in the
      // order of a serial loop.
      double normal_energy = block == 0 && energy ? energy->axial : 0.0;
      double shear_energy = block == 0 && energy ? energy->shear : 0.0;
      const std::size_t end = std::min(nl, (block + 1) * kSumBlock);
      for (std::size_t b = block * kSumBlock; b < end; ++b) {
        double* out = out_all + kContributionStride * b;
        std::fill(out, out + kContributionStride, 0.0);
        const Openings o = openings(p, b);
        if (damage_[b] >= 1.0) {
          trial_[b] = 1.0;
          trial_dissipation_[b] = 0;
        } else {
          const CohesiveResponse r = cohesive_update(link(b), o.un, o.s, damage_[b]);
          trial_[b] = hold_ ? damage_[b] : r.damage;
          trial_dissipation_[b] = hold_ ? 0.0 : r.dissipated;
        }
        double kn = 0, ks = 0, fn = 0, contact_energy = 0;
        const bool smoothed = smoothed_contact(b, o.un, fn, contact_energy);
        if (!smoothed) {
          secant(b, o.un, kn, ks);
          if (kn == 0 && ks == 0) continue;
          fn = kn * o.un;
        } else if (fn == 0) {
          continue;
        }
        const V3 fj = -(fn * o.n + ks * o.us);
        const std::uint32_t i = ij_[2 * b], j = ij_[2 * b + 1];
        store3(out, fj);
        if (law_.normals_follow) {
          V3 mi, mj;
          normal_turn_moments(o, fn, ks, mi, mj);
          const V3 d0 = load3(&p.x0[3 * j]) - load3(&p.x0[3 * i]);
          store3(out + 3, mi - cross(lever(p, i, d0), fj));
          store3(out + 6, mj - cross(lever(p, j, d0), fj));
        } else {
          const V3 mm = cross(-0.5 * (load3(&p.x[3 * j]) - load3(&p.x[3 * i])), fj);
          store3(out + 3, mm);
          store3(out + 6, mm);
        }
        normal_energy += smoothed ? contact_energy : 0.5 * kn * o.un * o.un;
        shear_energy += 0.5 * ks * o.s * o.s;
      }
      block_energy_[2 * block] = normal_energy;
      block_energy_[2 * block + 1] = shear_energy;
    }
    gather_.add(out_all, f, m);
  }
  if (energy && blocks > 0) {
    double normal_energy = block_energy_[0], shear_energy = block_energy_[1];
    for (std::size_t block = 1; block < blocks; ++block) {
      normal_energy += block_energy_[2 * block];
      shear_energy += block_energy_[2 * block + 1];
    }
    energy->axial = normal_energy;
    energy->shear = shear_energy;
  }
}

// The linearised link: du = B [dui dti duj dtj] with B = [-I, [hi]x, I, [hj]x] (link_kinematics),
// K_e = B^T k B, k = kn n n^T + ks (I - n n^T) (secant).
void InterfaceLinks::add_stiffness_product(const Particles& p, const double* u, const double* theta, double scale, double* f,
                                           double* m) const {
  const std::size_t nl = size();
  contributions_.resize(kContributionStride * nl);
  double* out_all = contributions_.data();
  const bool newton_matrix = tangent_ || floor_ > 0;
#pragma omp parallel if (nl > kParallelBonds)
  {
#pragma omp for schedule(static)
    for (std::size_t b = 0; b < nl; ++b) {
      double* out = out_all + kContributionStride * b;
      std::fill(out, out + kContributionStride, 0.0);
      const std::uint32_t i = ij_[2 * b], j = ij_[2 * b + 1];
      V3 fj;
      if (newton_matrix) {
        // The Newton matrix's link (tangent, floor): k of link_matrix, the matrix for_each_element gives.
        double kl[9];
        V3 hi, hj;
        if (!link_matrix(p, b, kl, hi, hj)) continue;
        const V3 du = load3(&u[3 * j]) - load3(&u[3 * i]) + cross(hi, load3(&theta[3 * i])) + cross(hj, load3(&theta[3 * j]));
        fj = (-scale) * V3{kl[0] * du.x + kl[1] * du.y + kl[2] * du.z, kl[3] * du.x + kl[4] * du.y + kl[5] * du.z,
                           kl[6] * du.x + kl[7] * du.y + kl[8] * du.z};
        store3(out, fj);
        store3(out + 3, cross(-1.0 * hi, fj));
        store3(out + 6, cross(-1.0 * hj, fj));
        continue;
      }
      double kn = 0, ks = 0;
      const Openings o = openings(p, b);
      secant(b, o.un, kn, ks);
      if (kn == 0 && ks == 0) continue;
      const V3 d0 = load3(&p.x0[3 * j]) - load3(&p.x0[3 * i]);
      const V3 hi = lever(p, i, d0), hj = lever(p, j, d0);
      const V3 du = load3(&u[3 * j]) - load3(&u[3 * i]) + cross(hi, load3(&theta[3 * i])) + cross(hj, load3(&theta[3 * j]));
      const V3 n = o.n;
      const double dn = dot(du, n);
      fj = (-scale) * ((kn * dn) * n + ks * (du - dn * n));
      store3(out, fj);
      store3(out + 3, cross(-1.0 * hi, fj));
      store3(out + 6, cross(-1.0 * hj, fj));
    }
    gather_.add(out_all, f, m);
  }
}

void InterfaceLinks::add_frequency_bounds(const Particles& p, double* lt, double* lr) const {
  // Block norms of B^T k B with |k| <= max(kn, ks) (undamaged) and |[d/2]x| = |d|/2.
  const std::size_t m = size();
  for (std::size_t b = 0; b < m; ++b) {
    if (damage_[b] >= 1.0 && !law_.contact) continue;
    const std::uint32_t i = ij_[2 * b], j = ij_[2 * b + 1];
    const double k = std::max(kn_[b], ks_[b]);
    const double h = 0.5 * norm(load3(&p.x[3 * j]) - load3(&p.x[3 * i]));
    const double ktr = k * h, krr = k * h * h;
    const double mi = p.mass[i], mj = p.mass[j], Ii = p.inertia[i], Ij = p.inertia[j];
    const double smm = 1.0 / std::sqrt(mi * mj), sII = 1.0 / std::sqrt(Ii * Ij);
    lt[i] += k / mi + k * smm + ktr / std::sqrt(mi * Ii) + ktr / std::sqrt(mi * Ij);
    lt[j] += k / mj + k * smm + ktr / std::sqrt(mj * Ij) + ktr / std::sqrt(mj * Ii);
    lr[i] += krr / Ii + krr * sII + ktr / std::sqrt(Ii * mi) + ktr / std::sqrt(Ii * mj);
    lr[j] += krr / Ij + krr * sII + ktr / std::sqrt(Ij * mj) + ktr / std::sqrt(Ij * mi);
  }
}

bool InterfaceLinks::link_matrix(const Particles& p, std::size_t b, double* kl, V3& hi, V3& hj) const {
  double kn = 0, ks = 0;
  const Openings o = openings(p, b);
  secant(b, o.un, kn, ks);
  kn = std::max(kn, floor_ * kn_[b]);
  ks = std::max(ks, floor_ * ks_[b]);
  const std::uint32_t i = ij_[2 * b], j = ij_[2 * b + 1];
  const V3 d0 = load3(&p.x0[3 * j]) - load3(&p.x0[3 * i]);
  hi = lever(p, i, d0);
  hj = lever(p, j, d0);
  const double n[3] = {o.n.x, o.n.y, o.n.z};
  for (int r = 0; r < 3; ++r)
    for (int q = 0; q < 3; ++q) kl[3 * r + q] = (kn - ks) * n[r] * n[q] + (r == q ? ks : 0.0);
  if (kn == 0 && ks == 0) return false;
  // The tangent: minus the damage growth term sym(K0 u (dD/du)^T).
  if (tangent_ && trial_[b] > damage_[b] && trial_[b] < 1.0) {
    const double ue = o.effective();
    const CohesiveOpenings c = cohesive_openings(link(b), o.un, o.s);
    if (ue > c.onset && c.failure > c.onset) {
      const double dD = c.failure * c.onset / (ue * ue * (c.failure - c.onset));  // dD/dUe (eq. 28)
      const V3 a = (kn_[b] * std::max(o.un, 0.0)) * o.n + ks_[b] * o.us;             // K0 u (tension)
      const V3 g = (dD / ue) * (std::max(o.un, 0.0) * o.n + o.us);                  // dD/du
      const double av[3] = {a.x, a.y, a.z}, gv[3] = {g.x, g.y, g.z};
      for (int r = 0; r < 3; ++r)
        for (int q = 0; q < 3; ++q) kl[3 * r + q] -= 0.5 * (av[r] * gv[q] + gv[r] * av[q]);
    }
  }
  return true;
}

void InterfaceLinks::for_each_element(const Particles& p, const ElementSink& sink) const {
  const std::size_t m = size();
  double k[144], kl[9];
  for (std::size_t b = 0; b < m; ++b) {
    V3 hi, hj;
    if (!link_matrix(p, b, kl, hi, hj)) continue;
    double B[3][12];
    link_kinematics(hi, hj, B);  // K_e = B^T k B
    double kB[3][12];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 12; ++c) {
        double s = 0;
        for (int q = 0; q < 3; ++q) s += kl[3 * r + q] * B[q][c];
        kB[r][c] = s;
      }
    for (int r = 0; r < 12; ++r)
      for (int c = 0; c < 12; ++c) k[12 * r + c] = B[0][r] * kB[0][c] + B[1][r] * kB[1][c] + B[2][r] * kB[2][c];
    sink(ij_[2 * b], ij_[2 * b + 1], k);
  }
}

void link_kinematics(V3 hi, V3 hj, double B[3][12]) {
  const double Hi[3][3] = {{0, -hi.z, hi.y}, {hi.z, 0, -hi.x}, {-hi.y, hi.x, 0}};
  const double Hj[3][3] = {{0, -hj.z, hj.y}, {hj.z, 0, -hj.x}, {-hj.y, hj.x, 0}};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 12; ++c) B[r][c] = 0.0;
  for (int r = 0; r < 3; ++r) {
    B[r][r] = -1;
    B[r][6 + r] = 1;
    for (int c = 0; c < 3; ++c) {
      B[r][3 + c] = Hi[r][c];
      B[r][9 + c] = Hj[r][c];
    }
  }
}

void InterfaceLinks::commit(const Particles& p) {
  const std::size_t m = size();
  for (std::size_t b = 0; b < m; ++b) {
    if (trial_[b] > damage_[b] && damage_[b] == 0.0) {
      onset_mode_ii_[b] = mode_ii_share(b, openings(p, b));
    }
    if (trial_[b] > damage_[b]) {
      dissipated_total_ += trial_dissipation_[b];
      damage_[b] = trial_[b];
    }
    trial_dissipation_[b] = 0;
  }
}

std::size_t InterfaceLinks::advance_held_damage(const Particles& p, double min_growth) {
  std::size_t grown = 0;
  if (!hold_) return grown;
  for (std::size_t b = 0; b < size(); ++b) {
    if (damage_[b] >= 1.0) continue;
    const Openings o = openings(p, b);
    const CohesiveResponse r = cohesive_update(link(b), o.un, o.s, damage_[b]);
    const bool breaks = r.damage >= 1.0;
    if (!breaks && !(r.damage - damage_[b] > min_growth)) continue;
    if (damage_[b] == 0.0) onset_mode_ii_[b] = mode_ii_share(b, o);
    dissipated_total_ += r.dissipated;
    damage_[b] = trial_[b] = r.damage;
    trial_dissipation_[b] = 0;
    ++grown;
  }
  return grown;
}

std::vector<BondArray> InterfaceLinks::outputs(const Particles& p) const {
  const std::size_t m = size();
  BondArray damage{"damage", "1", damage_, 1};
  BondArray normal{"normal_opening", "m", std::vector<double>(m), 1};
  BondArray shear{"shear_opening", "m", std::vector<double>(m), 1};
  for (std::size_t b = 0; b < m; ++b) {
    const Openings o = openings(p, b);
    normal.values[b] = o.un;
    shear.values[b] = o.s;
  }
  BondArray mix{"onset_mode_ii_share", "1", onset_mode_ii_, 1};
  return {damage, normal, shear, mix};
}

void InterfaceLinks::save(io::Group& g) const {
  const std::size_t m = size();
  g.set_attribute("law", "interface");
  g.set_attribute("dissipated", dissipated_total_);
  g.write("pairs", ij_, {m, 2}, "1");
  g.write("normal_stiffness", kn_, {m}, "N/m");
  g.write("shear_stiffness", ks_, {m}, "N/m");
  g.write("damage", damage_, {m}, "1");
  g.write("onset_mode_ii_share", onset_mode_ii_, {m}, "1");
}

void InterfaceLinks::load(const io::Group& g) {
  ij_ = g.read<std::uint32_t>("pairs", {0, 2}, "1");
  const std::size_t m = ij_.size() / 2;
  if (3 * m != normals_.size()) throw Error("InterfaceLinks: the saved links are not the links of this model");
  kn_ = g.read<double>("normal_stiffness", {m}, "N/m");
  ks_ = g.read<double>("shear_stiffness", {m}, "N/m");
  damage_ = g.read<double>("damage", {m}, "1");
  onset_mode_ii_ = g.exists("onset_mode_ii_share") ? g.read<double>("onset_mode_ii_share", {m}, "1")
                                                   : std::vector<double>(m, std::numeric_limits<double>::quiet_NaN());
  trial_ = damage_;
  trial_dissipation_.assign(m, 0.0);
  dissipated_total_ = g.attribute_number("dissipated");
  gather_ = BondGather(ij_);
}

std::size_t InterfaceLinks::bytes() const { return ij_.size() * 4 + size() * 9 * 8; }

const InterfaceLinks* interface_links(const Model& model) {
  for (const auto& set : model.bonds)
    if (const auto* links = dynamic_cast<const InterfaceLinks*>(set.get())) return links;
  return nullptr;
}

}  // namespace sfrc::dem
