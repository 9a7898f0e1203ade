#include "sfrc/dem/bonds/beam.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "sfrc/core/error.hpp"
#include "sfrc/io/h5.hpp"

namespace sfrc::dem {

double beam_radius(const BeamLaw& law, double Ri, double Rj) { return law.r * 0.5 * (Ri + Rj); }  // eq. 3

BeamStiffness beam_stiffness(const BeamLaw& law, double Ri, double Rj, double L0) {
  const double a = beam_radius(law, Ri, Rj);
  const double A = std::numbers::pi * a * a;
  const double I = std::numbers::pi * a * a * a * a / 4.0;  // eq. 4
  const double J = 2.0 * I;
  const double G = law.E / (2.0 * (1.0 + law.nu));
  return {law.E * A / L0, law.E * I / L0, G * J / L0};
}

BeamBonds::BeamBonds(const Particles& p, std::vector<std::uint32_t> pairs, std::vector<std::uint8_t> kind,
                     const std::vector<BeamLaw>& law_of_kind)
    : ij_(std::move(pairs)), kind_(std::move(kind)) {
  const std::size_t m = ij_.size() / 2;
  if (kind_.empty()) kind_.assign(m, 0);
  if (kind_.size() != m) throw Error("BeamBonds: one kind per bond expected");
  L0_.resize(m);
  dir_.resize(6 * m);
  c_.resize(4 * m);
  k_.resize(m);
  strength_.resize(m);
  stress_scale_.resize(2 * m);
  alive_.assign(m, 1);
  intact_ = m;
  for (std::size_t b = 0; b < m; ++b) {
    const std::uint32_t i = ij_[2 * b], j = ij_[2 * b + 1];
    if (i >= p.size() || j >= p.size() || i == j)
      throw Error(ErrorContext{"", "bonds", std::to_string(i) + "-" + std::to_string(j),
                               "two different particles among " + std::to_string(p.size())},
                  "bond refers to a missing particle");
    if (kind_[b] >= law_of_kind.size())
      throw Error(ErrorContext{"", "bonds.kind", std::to_string(kind_[b]),
                               "0 to " + std::to_string(law_of_kind.size() - 1)},
                  "no beam parameters for this bond kind");
    const BeamLaw& law = law_of_kind[kind_[b]];
    const V3 d = load3(&p.x[3 * j]) - load3(&p.x[3 * i]);
    const double L = norm(d);
    if (!(L > 0))
      throw Error(ErrorContext{"", "bonds", std::to_string(i) + "-" + std::to_string(j), "distinct centres"},
                  "bonded particles at the same position");
    const V3 n0 = (1.0 / L) * d;
    const Q4 qi = load4(&p.q[4 * i]), qj = load4(&p.q[4 * j]);
    store3(&dir_[6 * b], rotate(conj(qi), n0));
    store3(&dir_[6 * b + 3], rotate(conj(qj), n0));
    store4(&c_[4 * b], conj(qj) * qi);
    L0_[b] = L;
    k_[b] = beam_stiffness(law, p.radius[i], p.radius[j], L);
    const double a = beam_radius(law, p.radius[i], p.radius[j]);
    stress_scale_[2 * b] = 1.0 / (std::numbers::pi * a * a);
    stress_scale_[2 * b + 1] = a / (std::numbers::pi * a * a * a * a / 4.0);
    strength_[b] = law.strength;
    if (std::isfinite(law.strength)) breakable_ = true;
  }
  bool negative = false, positive = false;
  for (const BeamLaw& law : law_of_kind) {
    negative = negative || law.volumetric < 0;
    positive = positive || law.volumetric > 0;
  }
  if (negative && positive)
    throw Error(ErrorContext{"", "volumetric", "b of both signs", "one sign for every bond kind (or 0)"},
                "the volumetric term averages over a particle's bonds with weights proportional to b");
  if (negative || positive) {
    volumetric_.resize(m);
    for (std::size_t b = 0; b < m; ++b) volumetric_[b] = law_of_kind[kind_[b]].volumetric * k_[b].kn;  // kv / L0 = b kn
  }
  gather_ = BondGather(ij_, p.size());
  if (volumetric()) refresh_weights(p.size());
}

void BeamBonds::refresh_weights(std::size_t particles) const {
  std::vector<double> weight(particles, 0.0);
  for (std::size_t b = 0; b < L0_.size(); ++b) {
    if (!alive_[b]) continue;
    const double c = 0.5 * kv(b) * L0_[b];  // c_b = kv L0 / 2
    weight[ij_[2 * b]] += c;
    weight[ij_[2 * b + 1]] += c;
  }
  inverse_weight_.assign(particles, 0.0);
  for (std::size_t k = 0; k < particles; ++k)
    if (weight[k] != 0.0) inverse_weight_[k] = 1.0 / weight[k];
}

std::size_t BeamBonds::intact() const { return intact_; }

// What one kernel call reads and writes: the beams' arrays, the particles', and where the
// contributions go (kContributionStride doubles per beam each; energies 3 per beam).
struct BeamPass {
  const std::uint32_t* ij;
  const double *x, *q, *dir, *c, *L0;
  const BeamStiffness* k;
  const std::uint8_t* alive;
  const double* volumetric = nullptr;  // [m] kv / L0 = b kn (the volumetric term)
  const double* mean = nullptr;        // [n][mean_width] ebar, then d ebar of the product's field
  std::size_t mean_width = 1;
  const double *u = nullptr, *theta = nullptr;  // the field K is applied to
  double scale = 0;                             // the product is -scale K [u; theta]
  double *force = nullptr, *product = nullptr;
};

namespace {

// Beams per tile of the vector kernel: its inputs and outputs, structure of arrays, stay in the
// first-level cache (62 doubles per beam: 16 kB).
constexpr std::size_t kTile = 32;

struct BeamTile {
  double xi[3][kTile], xj[3][kTile], qi[4][kTile], qj[4][kTile], di[3][kTile], dj[3][kTile], c[4][kTile];
  double ui[3][kTile], uj[3][kTile], ti[3][kTile], tj[3][kTile];
  double L0[kTile], kn[kTile], kb[kTile], kt[kTile], live[kTile];
  double kvl[kTile], kv[kTile], mean_i[kTile], mean_j[kTile], dmean_i[kTile], dmean_j[kTile];
  double force[kContributionStride][kTile], product[kContributionStride][kTile], energy[3][kTile];
};

// Lane l of a tile's contributions; zeros where the beam is broken. Written out component by
// component: a loop here would nest inside the vectorised loop and stop it.
[[gnu::always_inline]] inline void store_contribution(double (&out)[kContributionStride][kTile], std::size_t l, bool live,
                                                      V3 fj, V3 mi, V3 mj) {
  out[0][l] = live ? fj.x : 0.0;
  out[1][l] = live ? fj.y : 0.0;
  out[2][l] = live ? fj.z : 0.0;
  out[3][l] = live ? mi.x : 0.0;
  out[4][l] = live ? mi.y : 0.0;
  out[5][l] = live ? mi.z : 0.0;
  out[6][l] = live ? mj.x : 0.0;
  out[7][l] = live ? mj.y : 0.0;
  out[8][l] = live ? mj.z : 0.0;
}

// Beams [begin, end) of a pass: with Forces, each beam's force and moments (beam_evaluate) and
// energies; with Product, -scale K [u; theta] of the linearised beam at the current chord
// (beam_linear; the paper's stiffness-proportional damping of eq. 10 applies it to the
// velocities). Both at once share the gathered positions and the chord. Each tile is copied into
// structure of arrays, evaluated by a loop without branches that vectorises across beams, and
// copied out; a broken beam contributes exact zeros.
// The volumetric term's energy of one bond: c_b / 2 [(eps - ebar_i)^2 + (eps - ebar_j)^2], c_b
// = kv L0 / 2 (its share of both particles' sums, beam.hpp).
[[gnu::always_inline]] inline double volumetric_energy(double L, double L0, double kv, double mean_i, double mean_j) {
  const double eps = (L - L0) / L0;
  const double gap_i = eps - mean_i, gap_j = eps - mean_j;
  return 0.25 * kv * L0 * (gap_i * gap_i + gap_j * gap_j);
}

// With Volumetric, the axial force gains the volumetric term of the particles' mean strains
// (beam.hpp) and e_axial its energy, c_b / 2 [(eps - ebar_i)^2 + (eps - ebar_j)^2]. With Energy,
// energy_sum[0..2] gains the axial, bending and torsion energies beam after beam in bond order
// (the same bits as summing a per-beam array); without it no energy is evaluated.
template <bool Forces, bool Product, bool Volumetric, bool Energy>
[[gnu::always_inline]] inline void beam_tiles(const BeamPass& a, std::size_t begin, std::size_t end,
                                              double* energy_sum) {
  BeamTile t;
  const double scale = a.scale;
  double sums[3] = {0, 0, 0};  // in registers: energy_sum may alias the outputs
  for (std::size_t first = begin; first < end; first += kTile) {
    const std::size_t count = std::min(kTile, end - first);
    for (std::size_t l = 0; l < count; ++l) {
      const std::size_t b = first + l;
      const std::uint32_t i = a.ij[2 * b], j = a.ij[2 * b + 1];
      for (int d = 0; d < 3; ++d) {
        t.xi[d][l] = a.x[3 * i + d];
        t.xj[d][l] = a.x[3 * j + d];
      }
      if constexpr (Forces) {
        for (int d = 0; d < 3; ++d) {
          t.di[d][l] = a.dir[6 * b + d];
          t.dj[d][l] = a.dir[6 * b + 3 + d];
        }
        for (int d = 0; d < 4; ++d) {
          t.qi[d][l] = a.q[4 * i + d];
          t.qj[d][l] = a.q[4 * j + d];
          t.c[d][l] = a.c[4 * b + d];
        }
        t.L0[l] = a.L0[b];
      }
      if constexpr (Product)
        for (int d = 0; d < 3; ++d) {
          t.ui[d][l] = a.u[3 * i + d];
          t.uj[d][l] = a.u[3 * j + d];
          t.ti[d][l] = a.theta[3 * i + d];
          t.tj[d][l] = a.theta[3 * j + d];
        }
      t.kn[l] = a.k[b].kn;
      t.kb[l] = a.k[b].kb;
      t.kt[l] = a.k[b].kt;
      t.live[l] = a.alive[b] ? 1.0 : 0.0;
      if constexpr (Volumetric) {
        const std::size_t w = a.mean_width;
        t.kvl[l] = a.volumetric[b];
        t.kv[l] = a.volumetric[b] * a.L0[b];
        t.mean_i[l] = a.mean[w * i];
        t.mean_j[l] = a.mean[w * j];
        if constexpr (Product) {
          t.dmean_i[l] = a.mean[w * i + w - 1];
          t.dmean_j[l] = a.mean[w * j + w - 1];
        }
      }
    }
    for (std::size_t l = 0; l < count; ++l) {
      const bool live = t.live[l] != 0.0;
      const V3 xi{t.xi[0][l], t.xi[1][l], t.xi[2][l]}, xj{t.xj[0][l], t.xj[1][l], t.xj[2][l]};
      const BeamStiffness k{t.kn[l], t.kb[l], t.kt[l]};
      if constexpr (Forces) {
        const BeamResult r = beam_evaluate<Volumetric>(
            xi, xj, {t.qi[0][l], t.qi[1][l], t.qi[2][l], t.qi[3][l]}, {t.qj[0][l], t.qj[1][l], t.qj[2][l], t.qj[3][l]},
            {t.di[0][l], t.di[1][l], t.di[2][l]}, {t.dj[0][l], t.dj[1][l], t.dj[2][l]},
            {t.c[0][l], t.c[1][l], t.c[2][l], t.c[3][l]}, t.L0[l], k, t.kvl[l], 0.5 * t.kv[l] * (t.mean_i[l] + t.mean_j[l]));
        store_contribution(t.force, l, live, r.fj, r.mi, r.mj);
        if constexpr (Energy) {
          double e_axial = r.e_axial;
          if constexpr (Volumetric) e_axial += volumetric_energy(r.length, t.L0[l], t.kv[l], t.mean_i[l], t.mean_j[l]);
          t.energy[0][l] = live ? e_axial : 0.0;
          t.energy[1][l] = live ? r.e_bending : 0.0;
          t.energy[2][l] = live ? r.e_torsion : 0.0;
        }
      }
      if constexpr (Product) {
        const V3 d = xj - xi;
        const double L = norm(d);
        const BeamLinear r = beam_linear<Volumetric>(
            (1.0 / L) * d, L, {t.ui[0][l], t.ui[1][l], t.ui[2][l]}, {t.uj[0][l], t.uj[1][l], t.uj[2][l]},
            {t.ti[0][l], t.ti[1][l], t.ti[2][l]}, {t.tj[0][l], t.tj[1][l], t.tj[2][l]}, k, t.kvl[l],
            0.5 * t.kv[l] * (t.dmean_i[l] + t.dmean_j[l]));
        store_contribution(t.product, l, live, scale * r.fj, scale * r.mi, scale * r.mj);  // r holds -K u
      }
    }
    for (std::size_t l = 0; l < count; ++l) {
      const std::size_t b = first + l;
      if constexpr (Forces)
        for (std::size_t d = 0; d < kContributionStride; ++d) a.force[kContributionStride * b + d] = t.force[d][l];
      if constexpr (Energy)
        for (int d = 0; d < 3; ++d) sums[d] += t.energy[d][l];
      if constexpr (Product)
        for (std::size_t d = 0; d < kContributionStride; ++d) a.product[kContributionStride * b + d] = t.product[d][l];
    }
  }
  if constexpr (Energy)
    for (int d = 0; d < 3; ++d) energy_sum[d] += sums[d];
}

// One clone per vector width, picked by the CPU at start-up. The library is built with
// -ffp-contract=off, so each lane does the scalar operations in the scalar order: every clone
// gives the bits of the scalar loop.
#define SFRC_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
// One kernel per (pass, volumetric term, energies) of beam_tiles.
#define SFRC_BEAM_KERNEL(name, forces, product, volumetric, energy)                                   \
  SFRC_VECTOR_CLONES void name(const BeamPass& a, std::size_t begin, std::size_t end, double* energy_sum) { \
    beam_tiles<forces, product, volumetric, energy>(a, begin, end, energy_sum);                        \
  }
SFRC_BEAM_KERNEL(beam_forces, true, false, false, false)
SFRC_BEAM_KERNEL(beam_forces_energy, true, false, false, true)
SFRC_BEAM_KERNEL(beam_forces_and_product, true, true, false, false)
SFRC_BEAM_KERNEL(beam_forces_energy_and_product, true, true, false, true)
SFRC_BEAM_KERNEL(beam_product, false, true, false, false)
SFRC_BEAM_KERNEL(volumetric_beam_forces, true, false, true, false)
SFRC_BEAM_KERNEL(volumetric_beam_forces_energy, true, false, true, true)
SFRC_BEAM_KERNEL(volumetric_beam_forces_and_product, true, true, true, false)
SFRC_BEAM_KERNEL(volumetric_beam_forces_energy_and_product, true, true, true, true)
SFRC_BEAM_KERNEL(volumetric_beam_product, false, true, true, false)
#undef SFRC_BEAM_KERNEL
#undef SFRC_VECTOR_CLONES

// The volumetric term's first pass over beams [begin, end): c_b eps_b and, with Width 2, c_b d eps_b
// of the field (broken beams: 0).
template <std::size_t Width>
[[gnu::always_inline]] inline void bond_strains(const std::uint32_t* ij, const double* x, const double* field,
                                                const double* L0, const double* volumetric, const std::uint8_t* alive,
                                                double* out, std::size_t begin, std::size_t end) {
  for (std::size_t b = begin; b < end; ++b) {
    const std::uint32_t i = ij[2 * b], j = ij[2 * b + 1];
    const double half_kv = alive[b] ? 0.5 * (volumetric[b] * L0[b]) : 0.0;
    const V3 d = load3(x + 3 * j) - load3(x + 3 * i);
    const double L = norm(d);
    out[Width * b] = half_kv * (L - L0[b]);
    if constexpr (Width == 2) out[Width * b + 1] = half_kv * dot((1.0 / L) * d, load3(field + 3 * j) - load3(field + 3 * i));
  }
}
#define SFRC_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
SFRC_VECTOR_CLONES void configuration_strains(const std::uint32_t* ij, const double* x, const double* L0,
                                              const double* volumetric, const std::uint8_t* alive, double* out,
                                              std::size_t begin, std::size_t end) {
  bond_strains<1>(ij, x, nullptr, L0, volumetric, alive, out, begin, end);
}
SFRC_VECTOR_CLONES void configuration_and_field_strains(const std::uint32_t* ij, const double* x, const double* field,
                                                        const double* L0, const double* volumetric,
                                                        const std::uint8_t* alive, double* out, std::size_t begin,
                                                        std::size_t end) {
  bond_strains<2>(ij, x, field, L0, volumetric, alive, out, begin, end);
}
#undef SFRC_VECTOR_CLONES

// energy_sum: null for no energies, else the three sums of the beams [begin, end) are added to it.
void forces_kernel(const BeamPass& a, std::size_t begin, std::size_t end, double* energy_sum) {
  if (a.volumetric) (energy_sum ? volumetric_beam_forces_energy : volumetric_beam_forces)(a, begin, end, energy_sum);
  else (energy_sum ? beam_forces_energy : beam_forces)(a, begin, end, energy_sum);
}
void forces_and_product_kernel(const BeamPass& a, std::size_t begin, std::size_t end, double* energy_sum) {
  if (a.volumetric)
    (energy_sum ? volumetric_beam_forces_energy_and_product : volumetric_beam_forces_and_product)(a, begin, end, energy_sum);
  else (energy_sum ? beam_forces_energy_and_product : beam_forces_and_product)(a, begin, end, energy_sum);
}
void product_kernel(const BeamPass& a, std::size_t begin, std::size_t end) {
  if (a.volumetric) volumetric_beam_product(a, begin, end, nullptr);
  else beam_product(a, begin, end, nullptr);
}

}  // namespace

void BeamBonds::mean_strains(const Particles& p, const double* field, std::size_t width) const {
  const std::size_t nb = L0_.size();
  const std::size_t blocks = (nb + kSumBlock - 1) / kSumBlock;
#pragma omp for schedule(static)
  for (std::size_t block = 0; block < blocks; ++block) {
    const std::size_t begin = block * kSumBlock, end = std::min(nb, (block + 1) * kSumBlock);
    if (width == 2)
      configuration_and_field_strains(ij_.data(), p.x.data(), field, L0_.data(), volumetric_.data(), alive_.data(),
                                      bond_strain_.data(), begin, end);
    else
      configuration_strains(ij_.data(), p.x.data(), L0_.data(), volumetric_.data(), alive_.data(), bond_strain_.data(),
                            begin, end);
  }
  gather_.weighted_sum(bond_strain_.data(), width, inverse_weight_.data(), mean_strain_.data(), p.size());
}

BeamPass BeamBonds::pass(const Particles& p, std::size_t mean_width) const {
  BeamPass a;
  a.ij = ij_.data();
  a.x = p.x.data();
  a.q = p.q.data();
  a.dir = dir_.data();
  a.c = c_.data();
  a.L0 = L0_.data();
  a.k = k_.data();
  a.alive = alive_.data();
  if (volumetric()) {
    if (inverse_weight_.size() != p.size()) refresh_weights(p.size());
    bond_strain_.resize(mean_width * L0_.size());
    mean_strain_.resize(mean_width * p.size());
    a.volumetric = volumetric_.data();
    a.mean = mean_strain_.data();
    a.mean_width = mean_width;
  }
  return a;
}

// The hot loop: each beam's forces (and, with `damping`, its stiffness product) into its slot,
// parallel over bonds, then the gather onto the particles in bond order (bond_gather.hpp): the
// same bits on any number of threads. With the volumetric term, the particles' mean strains
// first (and those of the damping's velocities).
template <bool Energy>
void BeamBonds::forces_loop(const Particles& p, double* f, double* m, BondEnergy* energy, const Damping* damping) {
  const std::size_t nb = L0_.size();
  const std::size_t blocks = (nb + kSumBlock - 1) / kSumBlock;
  contributions_.resize(kContributionStride * nb);
  if (damping) product_.resize(kContributionStride * nb);
  if constexpr (Energy) block_energy_.assign(3 * blocks, 0.0);
  BeamPass a = pass(p, damping ? 2 : 1);
  a.force = contributions_.data();
  if (damping) {
    a.u = damping->v;
    a.theta = damping->w;
    a.scale = damping->scale;
    a.product = product_.data();
  }
#pragma omp parallel if (nb > kParallelBonds)
  {
    if (a.volumetric) mean_strains(p, damping ? damping->v : nullptr, a.mean_width);
#pragma omp for schedule(static)
    for (std::size_t block = 0; block < blocks; ++block) {
      const std::size_t begin = block * kSumBlock, end = std::min(nb, (block + 1) * kSumBlock);
      double* energy_sum = Energy ? &block_energy_[3 * block] : nullptr;
      if (damping) forces_and_product_kernel(a, begin, end, energy_sum);
      else forces_kernel(a, begin, end, energy_sum);
    }
    if (damping) gather_.add(a.force, f, m, a.product, damping->f, damping->m);
    else gather_.add(a.force, f, m);
  }
  if constexpr (Energy) add_block_energies(blocks, energy);
}

// Breakable beams: a scalar loop that breaks a bond before it contributes (and never with the
// product: a beam that breaks must leave both). With the volumetric term a broken beam leaves
// the means, which changes its neighbours' forces: the pass is repeated until no beam breaks,
// so a beam broken at its first loading acts as no beam.
template <bool Energy>
void BeamBonds::breakable_loop(const Particles& p, double* f, double* m, BondEnergy* energy) {
  const std::size_t nb = L0_.size();
  const std::size_t blocks = (nb + kSumBlock - 1) / kSumBlock;
  contributions_.resize(kContributionStride * nb);
  if constexpr (Energy) block_energy_.assign(3 * blocks, 0.0);
  BeamPass a = pass(p, 1);
  a.force = contributions_.data();
  std::size_t broken_total = 0;
  for (;;) {
    std::size_t broken = 0;
#pragma omp parallel if (nb > kParallelBonds) reduction(+ : broken)
    {
      if (a.volumetric) mean_strains(p, nullptr, 1);
#pragma omp for schedule(static)
      for (std::size_t block = 0; block < blocks; ++block) {
        double ea = 0, eb = 0, et = 0;
        const std::size_t begin = block * kSumBlock, end = std::min(nb, (block + 1) * kSumBlock);
        for (std::size_t b = begin; b < end; ++b) {
          double* out = a.force + kContributionStride * b;
          if (!alive_[b]) {
            std::fill(out, out + kContributionStride, 0.0);
            continue;
          }
          const std::uint32_t i = a.ij[2 * b], j = a.ij[2 * b + 1];
          const V3 xi = load3(a.x + 3 * i), xj = load3(a.x + 3 * j);
          const Q4 qi = load4(a.q + 4 * i), qj = load4(a.q + 4 * j);
          const V3 di = load3(&dir_[6 * b]), dj = load3(&dir_[6 * b + 3]);
          const Q4 c = load4(&c_[4 * b]);
          BeamResult r;
          if (a.volumetric) {
            r = beam_evaluate<true>(xi, xj, qi, qj, di, dj, c, L0_[b], k_[b], volumetric_[b], 0.5 * kv(b) * (a.mean[i] + a.mean[j]));
            r.e_axial += volumetric_energy(r.length, L0_[b], kv(b), a.mean[i], a.mean[j]);
          } else {
            r = beam_evaluate(xi, xj, qi, qj, di, dj, c, L0_[b], k_[b]);
          }
          const double sigma = r.axial_force * stress_scale_[2 * b] + r.bending_moment * stress_scale_[2 * b + 1];
          if (sigma > strength_[b]) {  // André et al. 2012: largest normal stress in the section
            alive_[b] = 0;
            ++broken;
            std::fill(out, out + kContributionStride, 0.0);
            continue;
          }
          store3(out, r.fj);
          store3(out + 3, r.mi);
          store3(out + 6, r.mj);
          if constexpr (Energy) {
            ea += r.e_axial;
            eb += r.e_bending;
            et += r.e_torsion;
          }
        }
        if constexpr (Energy) {
          block_energy_[3 * block] = ea;
          block_energy_[3 * block + 1] = eb;
          block_energy_[3 * block + 2] = et;
        }
      }
    }
    broken_total += broken;
    if (broken == 0 || !a.volumetric) break;
    refresh_weights(p.size());
  }
  intact_ -= broken_total;
#pragma omp parallel if (nb > kParallelBonds)
  gather_.add(a.force, f, m);
  if constexpr (Energy) add_block_energies(blocks, energy);
}

void BeamBonds::add_block_energies(std::size_t blocks, BondEnergy* energy) const {
  double ea = 0, eb = 0, et = 0;
  for (std::size_t block = 0; block < blocks; ++block) {
    ea += block_energy_[3 * block];
    eb += block_energy_[3 * block + 1];
    et += block_energy_[3 * block + 2];
  }
  energy->axial += ea;
  energy->bending += eb;
  energy->torsion += et;
}

void BeamBonds::add_forces(const Particles& p, double* f, double* m, BondEnergy* energy) {
  if (energy) {
    if (breakable_) breakable_loop<true>(p, f, m, energy);
    else forces_loop<true>(p, f, m, energy, nullptr);
  } else {
    if (breakable_) breakable_loop<false>(p, f, m, nullptr);
    else forces_loop<false>(p, f, m, nullptr, nullptr);
  }
}

void BeamBonds::add_forces_and_damping(const Particles& p, double* f, double* m, BondEnergy* energy,
                                       const Damping& damping) {
  if (breakable_) {  // a beam that breaks in the force pass leaves the product too
    BondSet::add_forces_and_damping(p, f, m, energy, damping);
    return;
  }
  if (energy) forces_loop<true>(p, f, m, energy, &damping);
  else forces_loop<false>(p, f, m, nullptr, &damping);
}

void BeamBonds::add_stiffness_product(const Particles& p, const double* u, const double* theta, double scale,
                                      double* f, double* m) const {
  const std::size_t nb = L0_.size();
  product_.resize(kContributionStride * nb);
  BeamPass a = pass(p, 2);
  a.u = u;
  a.theta = theta;
  a.scale = scale;
  a.product = product_.data();
  const std::size_t blocks = (nb + kSumBlock - 1) / kSumBlock;
#pragma omp parallel if (nb > kParallelBonds)
  {
    if (a.volumetric) mean_strains(p, u, 2);
#pragma omp for schedule(static)
    for (std::size_t block = 0; block < blocks; ++block) {
      product_kernel(a, block * kSumBlock, std::min(nb, (block + 1) * kSumBlock));
      if (geometric_) add_geometric_product(p, u, scale, block * kSumBlock, std::min(nb, (block + 1) * kSumBlock));
    }
    gather_.add(a.product, f, m);
  }
}

double BeamBonds::geometric_stiffness(std::size_t b, double L) const {
  const BeamStiffness& k = k_[b];
  return std::fmax(k.kn * (L - L0_[b]) / L, -6.0 * k.kb / (L * L));  // N / L, floored; k.kb = E I / L
}

void BeamBonds::add_geometric_product(const Particles& p, const double* u, double scale, std::size_t begin,
                                      std::size_t end) const {
  for (std::size_t b = begin; b < end; ++b) {
    if (!alive_[b]) continue;
    const std::uint32_t i = ij_[2 * b], j = ij_[2 * b + 1];
    const V3 d = load3(&p.x[3 * j]) - load3(&p.x[3 * i]);
    const double L = norm(d);
    const V3 n = (1.0 / L) * d;
    const V3 du = load3(&u[3 * j]) - load3(&u[3 * i]);
    add3(&product_[kContributionStride * b], (-scale * geometric_stiffness(b, L)) * (du - dot(n, du) * n));
  }
}

void BeamBonds::add_frequency_bounds(const Particles& p, double* lt, double* lr) const {
  // Block norms of the beam matrix in its own frame: translation-translation max(kn, 12EI/L^3),
  // translation-rotation 6EI/L^2, rotation-rotation max(GJ/L, 4EI/L) (same end) and
  // max(GJ/L, 2EI/L) (other end); each divided by sqrt(M_a M_b).
  const std::size_t nb = L0_.size();
  for (std::size_t b = 0; b < nb; ++b) {
    if (!alive_[b]) continue;
    const std::uint32_t i = ij_[2 * b], j = ij_[2 * b + 1];
    const BeamStiffness& k = k_[b];
    const double L = L0_[b];
    // The volumetric term: its stiffness lies between the element's with kn (1 + b) (b > 0) and
    // none (b < 0), since a weighted mean minimises the weighted squares (beam.hpp).
    const double kn = volumetric() ? k.kn + std::fmax(volumetric_[b], 0.0) : k.kn;
    const double ktt = std::fmax(kn, 12.0 * k.kb / (L * L));
    const double ktr = 6.0 * k.kb / L;
    const double krr_same = std::fmax(k.kt, 4.0 * k.kb), krr_other = std::fmax(k.kt, 2.0 * k.kb);
    const double mi = p.mass[i], mj = p.mass[j], Ii = p.inertia[i], Ij = p.inertia[j];
    const double smm = 1.0 / std::sqrt(mi * mj), sII = 1.0 / std::sqrt(Ii * Ij);
    lt[i] += ktt / mi + ktt * smm + ktr / std::sqrt(mi * Ii) + ktr / std::sqrt(mi * Ij);
    lt[j] += ktt / mj + ktt * smm + ktr / std::sqrt(mj * Ij) + ktr / std::sqrt(mj * Ii);
    lr[i] += krr_same / Ii + krr_other * sII + ktr / std::sqrt(Ii * mi) + ktr / std::sqrt(Ii * mj);
    lr[j] += krr_same / Ij + krr_other * sII + ktr / std::sqrt(Ij * mj) + ktr / std::sqrt(Ij * mi);
  }
}

void BeamBonds::for_each_element(const Particles& p, const ElementSink& sink) const {
  const std::size_t nb = L0_.size();
  double k[144];
  for (std::size_t b = 0; b < nb; ++b) {
    if (!alive_[b]) continue;
    const std::uint32_t i = ij_[2 * b], j = ij_[2 * b + 1];
    const V3 d = load3(&p.x[3 * j]) - load3(&p.x[3 * i]);
    const double L = norm(d);
    const V3 n = (1.0 / L) * d;
    BeamStiffness kb = k_[b];
    if (volumetric()) kb.kn += volumetric_[b];  // kn (1 + b); the coupling is strain_averaging()
    for (int col = 0; col < 12; ++col) {
      double e[12] = {0};
      e[col] = 1.0;
      const BeamLinear r = beam_linear(n, L, load3(e), load3(e + 6), load3(e + 3), load3(e + 9), kb);
      const V3 fi = -r.fj;
      const double out[12] = {fi.x, fi.y, fi.z, r.mi.x, r.mi.y, r.mi.z, r.fj.x, r.fj.y, r.fj.z, r.mj.x, r.mj.y, r.mj.z};
      for (int row = 0; row < 12; ++row) k[12 * row + col] = -out[row];
    }
    if (geometric_) {
      const double g = geometric_stiffness(b, L);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          const double kg = g * ((r == c ? 1.0 : 0.0) - (&n.x)[r] * (&n.x)[c]);
          k[12 * r + c] += kg;
          k[12 * (6 + r) + 6 + c] += kg;
          k[12 * r + 6 + c] -= kg;
          k[12 * (6 + r) + c] -= kg;
        }
    }
    sink(i, j, k);
  }
}

std::vector<BondArray> BeamBonds::outputs(const Particles& p) const {
  const std::size_t nb = size();
  BondArray normal{"normal_force", "N", std::vector<double>(nb, 0.0), 1};
  BondArray moment{"bending_moment", "N m", std::vector<double>(nb, 0.0), 1};
  BondArray strain{"axial_strain", "1", std::vector<double>(nb, 0.0), 1};
  BondArray state{"broken", "1", std::vector<double>(nb, 0.0), 1};
  if (volumetric()) {
    pass(p, 1);  // sizes the scratch
    mean_strains(p, nullptr, 1);
  }
  for (std::size_t b = 0; b < nb; ++b) {
    state.values[b] = alive_[b] ? 0.0 : 1.0;
    if (!alive_[b]) continue;
    const std::uint32_t i = ij_[2 * b], j = ij_[2 * b + 1];
    const V3 xi = load3(&p.x[3 * i]), xj = load3(&p.x[3 * j]);
    const Q4 qi = load4(&p.q[4 * i]), qj = load4(&p.q[4 * j]);
    const V3 di = load3(&dir_[6 * b]), dj = load3(&dir_[6 * b + 3]);
    const BeamResult r = beam_evaluate(xi, xj, qi, qj, di, dj, load4(&c_[4 * b]), L0_[b], k_[b]);
    normal.values[b] = r.axial_force;
    moment.values[b] = r.bending_moment;
    strain.values[b] = r.axial_force / (k_[b].kn * L0_[b]);
    if (volumetric())
      normal.values[b] = beam_evaluate<true>(xi, xj, qi, qj, di, dj, load4(&c_[4 * b]), L0_[b], k_[b], volumetric_[b],
                                             0.5 * kv(b) * (mean_strain_[i] + mean_strain_[j]))
                             .axial_force;
  }
  return {normal, moment, strain, state};
}

void BeamBonds::save(io::Group& g) const {
  const std::size_t m = size();
  g.set_attribute("law", "beam");
  g.write("pairs", ij_, {m, 2}, "1");
  g.write("rest_length", L0_, {m}, "m");
  g.write("reference_directions", dir_, {m, 6}, "1");
  g.write("reference_relative_orientation", c_, {m, 4}, "1");
  std::vector<double> k(3 * m);
  for (std::size_t b = 0; b < m; ++b) {
    k[3 * b] = k_[b].kn;
    k[3 * b + 1] = k_[b].kb;
    k[3 * b + 2] = k_[b].kt;
  }
  g.write("stiffness", k, {m, 3}, "N/m, N m, N m");
  g.write("stress_scale", stress_scale_, {m, 2}, "1/m^2, 1/m^3");
  g.write("strength", strength_, {m}, "Pa");
  g.write("kind", kind_, {m}, "1");
  g.write("intact", alive_, {m}, "1");
  if (volumetric()) g.write("volumetric", volumetric_, {m}, "N/m");
}

void BeamBonds::load(const io::Group& g) {
  ij_ = g.read<std::uint32_t>("pairs", {0, 2}, "1");
  const std::size_t m = ij_.size() / 2;
  L0_ = g.read<double>("rest_length", {m}, "m");
  dir_ = g.read<double>("reference_directions", {m, 6}, "1");
  c_ = g.read<double>("reference_relative_orientation", {m, 4}, "1");
  const auto k = g.read<double>("stiffness", {m, 3});
  k_.resize(m);
  for (std::size_t b = 0; b < m; ++b) k_[b] = {k[3 * b], k[3 * b + 1], k[3 * b + 2]};
  stress_scale_ = g.read<double>("stress_scale", {m, 2});
  strength_ = g.read<double>("strength", {m}, "Pa");
  kind_ = g.read<std::uint8_t>("kind", {m}, "1");
  alive_ = g.read<std::uint8_t>("intact", {m}, "1");
  intact_ = 0;
  breakable_ = false;
  for (std::size_t b = 0; b < m; ++b) {
    intact_ += alive_[b];
    if (std::isfinite(strength_[b])) breakable_ = true;
  }
  volumetric_.clear();
  inverse_weight_.clear();
  if (g.exists("volumetric")) volumetric_ = g.read<double>("volumetric", {m}, "N/m");
  gather_ = BondGather(ij_);
}

StrainAveraging BeamBonds::strain_averaging(const Particles& p) const {
  StrainAveraging s;
  if (!volumetric()) return s;
  if (inverse_weight_.size() != p.size()) refresh_weights(p.size());
  const std::size_t nb = L0_.size();
  s.pairs = ij_;
  s.weighted_chord.assign(3 * nb, 0.0);
  for (std::size_t b = 0; b < nb; ++b) {
    if (!alive_[b]) continue;
    const V3 d = load3(&p.x[3 * ij_[2 * b + 1]]) - load3(&p.x[3 * ij_[2 * b]]);
    // t_i = sum c_b d eps_b, d eps_b = n . (u_j - u_i) / L0: w_b = c_b / L0 = kv / 2
    store3(&s.weighted_chord[3 * b], (0.5 * kv(b) / norm(d)) * d);
  }
  s.particle_scale.resize(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) s.particle_scale[k] = -inverse_weight_[k];
  return s;
}

void BeamBonds::release_scratch() {
  for (std::vector<double>* v : {&contributions_, &product_, &block_energy_, &bond_strain_, &mean_strain_})
    std::vector<double>().swap(*v);
}

std::size_t BeamBonds::bytes() const {
  return ij_.size() * 4 + (L0_.size() + dir_.size() + c_.size() + stress_scale_.size() + strength_.size()) * 8 +
         k_.size() * sizeof(BeamStiffness) + kind_.size() + alive_.size() + gather_.bytes() +
         (volumetric_.size() + inverse_weight_.size() + bond_strain_.size() + mean_strain_.size()) * 8 +
         kContributionStride * L0_.size() * sizeof(double);  // force scratch
}

}  // namespace sfrc::dem
