// Soft-sphere packing by overlap-energy minimisation (FIRE) under stepwise radius growth.
// Energy E = sum over overlapping pairs and walls of delta^2 / 2 (unit stiffness, unit mass,
// lengths in units of the mean radius). FIRE: Bitzek et al. 2006, PRL 97:170201, with the
// FIRE 2.0 details of Guenole et al. 2020, Comput. Mater. Sci. 175:109584 (semi-implicit
// Euler, half-step correction on P <= 0, delayed time-step growth).
#include <omp.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/core/progress.hpp"
#include "sfrc/core/rng.hpp"
#include "sfrc/geom/spatial_order.hpp"
#include "sfrc/io/h5.hpp"
#include "space.hpp"

namespace sfrc::pack {

namespace detail {
int thread_count(int requested) { return requested > 0 ? requested : std::max(1, omp_get_max_threads()); }
}  // namespace detail

using detail::kBlock;
using detail::Space;

double Packing::compacity() const {
  double v = 0;
  for (double r : radius) v += r * r * r;
  return box.volume() > 0 ? 4.0 / 3.0 * M_PI * v / box.volume() : 0.0;
}

double Packing::coordination() const { return size() ? 2.0 * static_cast<double>(bonds()) / static_cast<double>(size()) : 0.0; }

namespace {

constexpr double kKeplerLimit = 0.7404804896930610;  // pi / (3 sqrt 2): densest sphere packing

std::array<double, 3> read_vector3(const Config& c, const std::string& key, const std::vector<std::string>& fallback,
                                   const Range& allowed) {
  const auto v = c.has(key) ? c.quantities(key, dim::length, allowed) : [&] {
    c.strings(key, fallback);
    return c.quantities(key, dim::length, allowed);
  }();
  if (v.size() != 3) c.fail(key, "expected three lengths [x, y, z]", "[x, y, z] with units, e.g. [1 mm, 1 mm, 1 mm]");
  return {v[0], v[1], v[2]};
}

}  // namespace

PackSettings read_pack_settings(const Config& c) {
  PackSettings s;
  s.box.size = read_vector3(c, "box_size", {"1 mm", "1 mm", "1 mm"}, Range::positive());
  s.box.origin = read_vector3(c, "box_origin", {"0 m", "0 m", "0 m"}, Range::any());
  if (c.is_sequence("periodic")) {
    const auto flags = c.strings("periodic");
    if (flags.size() != 3) c.fail("periodic", "expected true/false or three of them [x, y, z]", "true, false or [bx, by, bz]");
    for (int k = 0; k < 3; ++k) {
      const std::string& f = flags[static_cast<std::size_t>(k)];
      if (f == "true") s.box.periodic[k] = true;
      else if (f == "false") s.box.periodic[k] = false;
      else c.fail("periodic", "expected booleans", "true, false or [bx, by, bz]");
    }
  } else {
    const bool p = c.boolean("periodic", false);
    s.box.periodic = {p, p, p};
  }
  if (c.has("particles") && c.has("mean_radius")) c.fail("particles", "give only one of particles, mean_radius");
  if (c.has("mean_radius")) {
    s.particles = 0;
    s.mean_radius = c.quantity("mean_radius", dim::length, Range::positive());
  } else {
    s.particles = static_cast<std::size_t>(c.integer("particles", 10000, Range::closed(1, 4.0e9)));
  }
  // The default: 0.64 in a periodic box (random close packing); a wall's looser layer costs a
  // few hundredths, so 0.62 when a face is a wall (10,000 particles in a 1 mm cube with walls jam
  // at 0.629).
  const bool all_periodic = s.box.periodic[0] && s.box.periodic[1] && s.box.periodic[2];
  s.compacity = c.number("compacity", all_periodic ? 0.64 : 0.62, Range{0.0, kKeplerLimit, false, true});
  s.polydispersity = c.number("polydispersity", 0.3, Range::closed(0.0, 1.0));
  s.truncation = c.number("truncation", 3.0, Range{0.0, 10.0, false, true});
  if (c.has("coordination") && c.has("epsilon")) c.fail("coordination", "give only one of coordination, epsilon");
  if (c.has("epsilon")) {
    s.coordination.reset();
    s.epsilon = c.number("epsilon", Range{0.0, 1.0, false, true});
  } else {
    s.coordination = c.number("coordination", 8.2, Range{0.0, 64.0, false, true});
  }
  s.seed = static_cast<std::uint64_t>(c.integer("seed", 1, Range::closed(0, static_cast<double>(io::kLargestSeed))));
  s.overlap_tolerance = c.number("overlap_tolerance", 1e-3, Range::closed(1e-9, 0.5));
  s.start_compacity = c.number("start_compacity", 0.5, Range::open(0.0, kKeplerLimit));
  s.growth_stages = static_cast<int>(c.integer("growth_stages", 0, Range::closed(0, 1000)));
  s.max_iterations = static_cast<int>(c.integer("max_iterations", 20000, Range::closed(1, 2e9)));
  s.threads = static_cast<int>(c.integer("threads", 0, Range::closed(0, 1024)));
  s.parallel_threshold = static_cast<std::size_t>(c.integer("parallel_threshold", 50000, Range::closed(0, 4e9)));
  if (s.mean_radius > 0) {
    const double n = s.compacity * s.box.volume() / (4.0 / 3.0 * M_PI * std::pow(s.mean_radius, 3));
    if (n > 4.0e9) c.fail("mean_radius", "gives " + std::to_string(n) + " particles", "at most 4e9 particles");
  }
  return s;
}

namespace {

// Radii with a mean of one (before scaling): Gaussian truncated to mean (1 +- t CV), >= 0.05.
double unit_radius(Rng& rng, double cv, double t) {
  if (cv <= 0) return 1.0;
  const double lo = std::max(0.05, 1.0 - t * cv), hi = 1.0 + t * cv;
  return rng.truncated_normal(1.0, cv, lo, hi);
}

struct BlockSums {
  double power = 0, force2 = 0, velocity2 = 0, overlap = 0, fmax = 0, disp2 = 0;
};

// Full neighbour lists (each pair in both lists: every particle sums its own force in a fixed
// order, so no write is shared and the result does not depend on the thread count), stored per
// block of particles.
struct BlockList {
  std::vector<std::uint32_t> start;  // per particle of the block, + 1
  std::vector<std::uint32_t> index;
};

class Relaxer {
 public:
  // pos: [n][3] centres in [0, len) along periodic axes; r0: radii at the target compacity.
  Relaxer(const Space& space, const std::vector<double>& pos, const std::vector<double>& r0, int threads)
      : space_(space), r0_(r0), n_(r0.size()), threads_(threads) {
    xr_.resize(4 * n_);
    for (std::size_t i = 0; i < n_; ++i) {
      for (int k = 0; k < 3; ++k) xr_[4 * i + k] = pos[3 * i + k];
      xr_[4 * i + 3] = r0[i];
    }
    vel_.assign(3 * n_, 0.0);
    force_.assign(3 * n_, 0.0);
    ref_.assign(3 * n_, 0.0);
    blocks_.resize(detail::block_count(n_));
    sums_.resize(blocks_.size());
    r_max0_ = n_ ? *std::max_element(r0.begin(), r0.end()) : 0.0;
  }

  void set_scale(double s) {
    scale_ = s;
    for (std::size_t i = 0; i < n_; ++i) xr_[4 * i + 3] = s * r0_[i];
  }

  void positions(std::vector<double>& pos) const {
    pos.resize(3 * n_);
    for (std::size_t i = 0; i < n_; ++i)
      for (int k = 0; k < 3; ++k) pos[3 * i + k] = xr_[4 * i + k];
  }

  struct Outcome {
    int iterations = 0;
    double overlap = 0;  // largest relative overlap at the end
    bool converged = false;
  };

  // Minimises the overlap energy until the largest relative overlap is <= tol.
  template <class OnIteration>
  Outcome relax(double tol, int max_iterations, OnIteration&& on_iteration) {
    Outcome out;
    rebuild();
    // FIRE parameters (internal units: stiffness, mass and mean radius 1).
    const double dt_max = 0.4, dt_min = 2e-3, f_inc = 1.1, f_dec = 0.5, alpha0 = 0.25, f_alpha = 0.99;
    const int n_delay = 5;
    double dt = 0.05, alpha = alpha0;
    int n_positive = 0;
    std::fill(vel_.begin(), vel_.end(), 0.0);
    double best = std::numeric_limits<double>::infinity(), window_best = best;
    int best_at = 0, hopeless = 0;
    constexpr int kWindow = 512;  // a multiple of the measuring interval (8)
    for (int it = 0;; ++it) {
      const bool measure = it % 8 == 0 || it >= max_iterations;
      const BlockSums s = forces(measure);
      out.iterations = it;
      if (measure) {
        out.overlap = s.overlap;
        on_iteration(it, s.overlap);
        if (s.overlap <= tol) {
          out.converged = true;
          break;
        }
        if (it >= max_iterations) break;
        // Jammed: forces balanced far below the overlap scale, no progress for long, or the
        // rate of the last two windows would need more iterations than are left.
        if (s.fmax < 1e-6 * s.overlap && it > 100) break;
        if (s.overlap < best) {
          if (s.overlap < 0.99 * best) best_at = it;
          best = s.overlap;
        } else if (it - best_at > stall_) {
          break;
        }
        if (it % kWindow == 0 && it > 0) {
          if (it >= 2 * kWindow) {
            const double rate = std::log(window_best / best) / kWindow;
            const double need = rate > 0 ? std::log(best / tol) / rate : std::numeric_limits<double>::infinity();
            hopeless = it + need > max_iterations ? hopeless + 1 : 0;
            if (hopeless >= 2) break;
          }
          window_best = best;
        }
      }
      bool reset = false;
      if (s.power > 0) {
        if (++n_positive > n_delay) {
          dt = std::min(dt * f_inc, dt_max);
          alpha *= f_alpha;
        }
      } else {
        n_positive = 0;
        dt = std::max(dt * f_dec, dt_min);
        alpha = alpha0;
        reset = true;
      }
      // |v + dt F|^2 from the sums (v = 0 after a reset).
      const double v2 = reset ? dt * dt * s.force2
                              : std::max(0.0, s.velocity2 + 2 * dt * s.power + dt * dt * s.force2);
      const double mix = s.force2 > 0 ? alpha * std::sqrt(v2 / s.force2) : 0.0;
      const double disp2 = update(dt, reset, 1 - alpha, mix);
      if (disp2 > 0.25 * skin_ * skin_) rebuild();
    }
    return out;
  }

  void set_stall(int iterations) { stall_ = iterations; }

  // Largest s <= 1 such that radii s * rw overlap nothing (pairs and walls).
  double overlap_free_scale() {
    rebuild();
    const std::size_t nb = blocks_.size();
    std::vector<double> block_min(nb, 1.0);
#pragma omp parallel for schedule(static) num_threads(threads_)
    for (long b = 0; b < static_cast<long>(nb); ++b) {
      double m = 1.0;
      const std::size_t b0 = static_cast<std::size_t>(b) * kBlock, b1 = std::min(n_, b0 + kBlock);
      const BlockList& L = blocks_[static_cast<std::size_t>(b)];
      for (std::size_t i = b0; i < b1; ++i) {
        const double* p = &xr_[4 * i];
        for (std::uint32_t k = L.start[i - b0]; k < L.start[i - b0 + 1]; ++k) {
          const double* q = &xr_[4 * static_cast<std::size_t>(L.index[k])];
          const double dx = space_.image(q[0] - p[0], 0), dy = space_.image(q[1] - p[1], 1),
                       dz = space_.image(q[2] - p[2], 2);
          m = std::min(m, std::sqrt(dx * dx + dy * dy + dz * dz) / (p[3] + q[3]));
        }
        for (int a = 0; a < 3; ++a)
          if (!space_.periodic[a]) m = std::min(m, std::min(p[a], space_.len[a] - p[a]) / p[3]);
      }
      block_min[static_cast<std::size_t>(b)] = std::max(0.0, m);
    }
    double m = 1.0;
    for (double v : block_min) m = std::min(m, v);
    return m;
  }

  int rebuilds() const { return rebuilds_; }
  std::size_t list_entries() const {
    std::size_t e = 0;
    for (const auto& L : blocks_) e += L.index.size();
    return e;
  }
  std::size_t bytes() const {
    std::size_t b = (xr_.capacity() + vel_.capacity() + force_.capacity() + ref_.capacity()) * sizeof(double) +
                    grid_.bytes() + sums_.capacity() * sizeof(BlockSums);
    for (const auto& L : blocks_) b += (L.start.capacity() + L.index.capacity()) * sizeof(std::uint32_t);
    return b;
  }

 private:
  void rebuild() {
    ++rebuilds_;
    const double r_max = scale_ * r_max0_;
    grid_.build(xr_.data(), n_, space_, 2 * r_max + skin_, 4);
    const std::size_t nb = blocks_.size();
#pragma omp parallel for schedule(dynamic, 4) num_threads(threads_)
    for (long b = 0; b < static_cast<long>(nb); ++b) {
      const std::size_t b0 = static_cast<std::size_t>(b) * kBlock, b1 = std::min(n_, b0 + kBlock);
      BlockList& L = blocks_[static_cast<std::size_t>(b)];
      L.start.assign(b1 - b0 + 1, 0);
      L.index.clear();
      for (std::size_t i = b0; i < b1; ++i) {
        const double* p = &xr_[4 * i];
        const double ri = p[3] + skin_;
        grid_.for_near(p, 1, [&](std::uint32_t j) {
          if (j == i) return;
          const double* q = &xr_[4 * static_cast<std::size_t>(j)];
          const double dx = space_.image(q[0] - p[0], 0), dy = space_.image(q[1] - p[1], 1),
                       dz = space_.image(q[2] - p[2], 2);
          const double cut = ri + q[3];
          if (dx * dx + dy * dy + dz * dz < cut * cut) L.index.push_back(j);
        });
        L.start[i - b0 + 1] = static_cast<std::uint32_t>(L.index.size());
      }
      for (std::size_t i = b0; i < b1; ++i)
        for (int k = 0; k < 3; ++k) ref_[3 * i + k] = xr_[4 * i + k];
    }
  }

  // Forces of the overlap energy; with measure, also the largest relative overlap (a division
  // per pair: done every few iterations only).
  BlockSums forces(bool measure) {
    const int mask = (space_.periodic[0] ? 1 : 0) | (space_.periodic[1] ? 2 : 0) | (space_.periodic[2] ? 4 : 0) |
                     (measure ? 8 : 0);
    switch (mask) {
      case 0: return forces_for<false, false, false, false>();
      case 1: return forces_for<true, false, false, false>();
      case 2: return forces_for<false, true, false, false>();
      case 3: return forces_for<true, true, false, false>();
      case 4: return forces_for<false, false, true, false>();
      case 5: return forces_for<true, false, true, false>();
      case 6: return forces_for<false, true, true, false>();
      case 7: return forces_for<true, true, true, false>();
      case 8: return forces_for<false, false, false, true>();
      case 9: return forces_for<true, false, false, true>();
      case 10: return forces_for<false, true, false, true>();
      case 11: return forces_for<true, true, false, true>();
      case 12: return forces_for<false, false, true, true>();
      case 13: return forces_for<true, false, true, true>();
      case 14: return forces_for<false, true, true, true>();
      default: return forces_for<true, true, true, true>();
    }
  }

  // Branch-free minimum image along a periodic axis.
  template <bool P>
  static double image(double d, double len, double half) {
    if constexpr (P) {
      d -= (d > half) ? len : 0.0;
      d += (d < -half) ? len : 0.0;
    }
    return d;
  }

  static double positive_part(double x) {
#if defined(__SSE2__)
    return _mm_cvtsd_f64(_mm_max_sd(_mm_set_sd(x), _mm_setzero_pd()));
#else
    return x > 0 ? x : 0.0;
#endif
  }

  template <bool PX, bool PY, bool PZ, bool Measure>
  BlockSums forces_for() {
    const std::size_t nb = blocks_.size();
    const double lx = space_.len[0], ly = space_.len[1], lz = space_.len[2];
    const double hx = space_.half[0], hy = space_.half[1], hz = space_.half[2];
    const double* xr = xr_.data();
#pragma omp parallel for schedule(static) num_threads(threads_)
    for (long b = 0; b < static_cast<long>(nb); ++b) {
      BlockSums s;
      const std::size_t b0 = static_cast<std::size_t>(b) * kBlock, b1 = std::min(n_, b0 + kBlock);
      const BlockList& L = blocks_[static_cast<std::size_t>(b)];
      for (std::size_t i = b0; i < b1; ++i) {
        const double px = xr[4 * i], py = xr[4 * i + 1], pz = xr[4 * i + 2], ri = xr[4 * i + 3];
        double fx = 0, fy = 0, fz = 0, ov_max = 0;
        const std::uint32_t k0 = L.start[i - b0], k1 = L.start[i - b0 + 1];
        for (std::uint32_t k = k0; k < k1; ++k) {
          const std::uint32_t j = L.index[k];
          const double* q = xr + 4 * static_cast<std::size_t>(j);
          const double dx = image<PX>(q[0] - px, lx, hx), dy = image<PY>(q[1] - py, ly, hy),
                       dz = image<PZ>(q[2] - pz, lz, hz);
          const double rj = q[3], cut = ri + rj, r2 = dx * dx + dy * dy + dz * dz;
          if (r2 == 0) {  // coincident centres: apart along x
            fx += i < j ? -cut : cut;
            ov_max = std::max(ov_max, cut / std::min(ri, rj));
            continue;
          }
          // c = overlap / distance, 0 without contact; branch-free (contacts are unpredictable).
          const double c = positive_part(cut / std::sqrt(r2) - 1.0);
          fx -= c * dx;
          fy -= c * dy;
          fz -= c * dz;
          if constexpr (Measure) ov_max = std::max(ov_max, c * std::sqrt(r2) / std::min(ri, rj));
        }
        double f[3] = {fx, fy, fz};
        const double p[3] = {px, py, pz};
        for (int a = 0; a < 3; ++a) {
          if (space_.periodic[a]) continue;
          const double lo = ri - p[a], hi = p[a] + ri - space_.len[a];
          if (lo > 0) {
            f[a] += lo;
            ov_max = std::max(ov_max, lo / ri);
          }
          if (hi > 0) {
            f[a] -= hi;
            ov_max = std::max(ov_max, hi / ri);
          }
        }
        const double* v = &vel_[3 * i];
        force_[3 * i] = f[0];
        force_[3 * i + 1] = f[1];
        force_[3 * i + 2] = f[2];
        const double f2 = f[0] * f[0] + f[1] * f[1] + f[2] * f[2];
        s.power += f[0] * v[0] + f[1] * v[1] + f[2] * v[2];
        s.force2 += f2;
        s.velocity2 += v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        s.overlap = std::max(s.overlap, ov_max);
        s.fmax = std::max(s.fmax, f2);
      }
      sums_[static_cast<std::size_t>(b)] = s;
    }
    BlockSums t;
    for (const auto& s : sums_) {  // in block order: the same bits for any thread count
      t.power += s.power;
      t.force2 += s.force2;
      t.velocity2 += s.velocity2;
      t.overlap = std::max(t.overlap, s.overlap);
      t.fmax = std::max(t.fmax, s.fmax);
    }
    t.fmax = std::sqrt(t.fmax);
    return t;
  }

  // Semi-implicit Euler step with FIRE mixing; returns the largest squared displacement since
  // the last neighbour-list build.
  double update(double dt, bool reset, double keep, double mix) {
    const std::size_t nb = blocks_.size();
    const double max_step = 0.05;  // per iteration, in mean radii
#pragma omp parallel for schedule(static) num_threads(threads_)
    for (long b = 0; b < static_cast<long>(nb); ++b) {
      const std::size_t b0 = static_cast<std::size_t>(b) * kBlock, b1 = std::min(n_, b0 + kBlock);
      double disp2 = 0;
      for (std::size_t i = b0; i < b1; ++i) {
        double* v = &vel_[3 * i];
        double* x = &xr_[4 * i];
        const double* f = &force_[3 * i];
        double d[3];
        for (int a = 0; a < 3; ++a) {
          if (reset) {
            x[a] -= 0.5 * dt * v[a];
            v[a] = 0;
          }
          v[a] = keep * (v[a] + dt * f[a]) + mix * f[a];
          d[a] = dt * v[a];
        }
        const double step2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        if (step2 > max_step * max_step) {
          const double c = max_step / std::sqrt(step2);
          for (int a = 0; a < 3; ++a) {
            d[a] *= c;
            v[a] *= c;
          }
        }
        double m2 = 0;
        for (int a = 0; a < 3; ++a) {
          x[a] = space_.wrap(x[a] + d[a], a);
          const double e = space_.image(x[a] - ref_[3 * i + a], a);
          m2 += e * e;
        }
        disp2 = std::max(disp2, m2);
      }
      sums_[static_cast<std::size_t>(b)].disp2 = disp2;
    }
    double m = 0;
    for (const auto& s : sums_) m = std::max(m, s.disp2);
    return m;
  }

  Space space_;
  const std::vector<double>& r0_;
  std::size_t n_;
  int threads_;
  double scale_ = 1.0, r_max0_ = 0.0;
  const double skin_ = 0.5;  // neighbour-list skin, mean radii (0.3-0.7 cost the same)
  int stall_ = 5000;
  std::vector<double> xr_;  // [n][4]: centre and working radius (one cache line per gather)
  std::vector<double> vel_, force_, ref_;
  std::vector<BlockList> blocks_;
  std::vector<BlockSums> sums_;
  detail::CellGrid grid_;
  int rebuilds_ = 0;
};

std::string fmt_g(double x, int digits = 4) {
  std::ostringstream s;
  s.precision(digits);
  s << x;
  return s.str();
}

}  // namespace

Packing pack(const PackSettings& s, PackReport* report) {
  const auto t0 = std::chrono::steady_clock::now();
  const double V = s.box.volume();
  for (int k = 0; k < 3; ++k)
    if (!(s.box.size[k] > 0))
      throw Error(ErrorContext{"", "box_size", std::to_string(s.box.size[k]), "(0, inf) m"}, "box edge not positive");
  if (!(s.compacity > 0 && s.compacity <= kKeplerLimit))
    throw Error(ErrorContext{"", "compacity", fmt_g(s.compacity), "(0, 0.7405]"},
                "compacity above the densest sphere packing (pi / (3 sqrt 2))");

  // 1. Radii: Gaussian, truncated, scaled to the target compacity exactly.
  Rng radius_rng(s.seed, 0);
  std::vector<double> r;
  double unit = 0;  // the length unit: radii are r * unit
  if (s.particles > 0) {
    r.resize(s.particles);
    double v = 0;
    for (auto& x : r) {
      x = unit_radius(radius_rng, s.polydispersity, s.truncation);
      v += x * x * x;
    }
    unit = std::cbrt(s.compacity * V / (4.0 / 3.0 * M_PI * v));
  } else {
    const double target = s.compacity * V / (4.0 / 3.0 * M_PI * std::pow(s.mean_radius, 3));
    double v = 0;
    while (v < target) {
      const double x = unit_radius(radius_rng, s.polydispersity, s.truncation);
      r.push_back(x);
      v += x * x * x;
      if (r.size() > 4000000000ull)
        throw Error(ErrorContext{"", "mean_radius", fmt_g(s.mean_radius), "at most 4e9 particles"}, "too many particles");
    }
    unit = s.mean_radius * std::cbrt(target / v);
  }
  const std::size_t n = r.size();
  const int threads = n < s.parallel_threshold ? 1 : detail::thread_count(s.threads);
  const double r_max = *std::max_element(r.begin(), r.end());
  std::array<double, 3> len{};
  for (int k = 0; k < 3; ++k) len[k] = s.box.size[k] / unit;
  for (int k = 0; k < 3; ++k) {
    const char* axis = k == 0 ? "x" : k == 1 ? "y" : "z";
    if (s.box.periodic[k] && len[k] <= 2 * (2 * r_max + 0.5))
      throw Error(ErrorContext{"", "box_size", fmt_g(s.box.size[k]) + " m along " + axis,
                               "> " + fmt_g(2 * (2 * r_max + 0.5) * unit) + " m with these particles"},
                  "a periodic box edge must exceed twice the interaction range (4 largest radii and a skin): "
                  "use more particles or walls");
  }
  // The largest sphere must fit between the walls: at most the compacity at which it does.
  double fit = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
    if (!s.box.periodic[k]) fit = std::min(fit, len[k] / (2 * r_max));
  if (fit < 1) {
    const double bound = s.compacity * fit * fit * fit;
    throw CompacityOutOfReach(
        ErrorContext{"", "compacity", fmt_g(s.compacity, 5), "(0, " + fmt_g(bound, 5) + "] for this box and count"},
        "the largest sphere would not fit between the walls: the compacity can be at most " + fmt_g(bound, 5) +
            "; use more particles or a lower compacity",
        bound);
  }

  // 2. Random centres (inside the walls), ordered along a Hilbert curve for locality.
  std::vector<double> pos(3 * n);
  {
    Rng rng(s.seed, 1);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        const double margin = s.box.periodic[k] ? 0.0 : std::min(r[i], 0.5 * len[k]);
        pos[3 * i + k] = rng.uniform(margin, len[k] - margin);
      }
    const auto order = geom::hilbert_order(pos.data(), n);
    std::vector<double> sorted(3 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) sorted[3 * i + k] = pos[3 * order[i] + k];
    pos.swap(sorted);
  }

  // 3. Relaxation: FIRE on the overlap energy at compacities from start_compacity up to the
  //    target (growth_stages > 0: slow compression), the last one to overlap_tolerance.
  PackReport rep;
  rep.threads = threads;
  {
    const Space space(len, s.box.periodic);
    Relaxer relaxer(space, pos, r, threads);
    const int stages = s.compacity > s.start_compacity ? std::max(0, s.growth_stages) : 0;
    Progress progress("packing " + std::to_string(n) + " spheres", 1.0);
    int used = 0;
    Relaxer::Outcome last;
    for (int k = 0; k <= stages; ++k) {
      const double phi = stages ? s.start_compacity * std::pow(s.compacity / s.start_compacity, double(k) / stages)
                                : s.compacity;
      relaxer.set_scale(std::cbrt(phi / s.compacity));
      const bool final_stage = k == stages;
      const double tol = final_stage ? s.overlap_tolerance : std::max(s.overlap_tolerance, 0.02);
      double first = -1;
      last = relaxer.relax(tol, s.max_iterations - used, [&](int, double ov) {
        if (first < 0) first = std::max(ov, tol * 1.0001);
        // Progress on a log scale of the largest overlap; earlier stages share the first half.
        const double within = std::clamp(std::log(first / std::max(ov, tol)) / std::log(first / tol), 0.0, 1.0);
        const double done = !stages ? within : final_stage ? 0.5 + 0.5 * within : 0.5 * (k + within) / stages;
        progress.update(done, "compacity " + fmt_g(phi) + ", largest overlap " + fmt_g(ov, 3));
      });
      used += last.iterations;
      spdlog::debug("stage {}/{}: compacity {:.4f}, {} iterations, largest overlap {:.3g}", k, stages, phi,
                    last.iterations, last.overlap);
      if (!last.converged) break;
    }
    rep.iterations = used;
    rep.neighbour_rebuilds = relaxer.rebuilds();
    rep.state_bytes = relaxer.bytes() + (pos.capacity() + r.capacity()) * sizeof(double);
    if (!last.converged) {
      // Out of reach: bisect between the overlap-free compacity of the jammed state (its radii
      // shrunk until nothing overlaps: reachable) and the target, with short relaxations.
      const double sc = relaxer.overlap_free_scale();
      double lo = s.compacity * sc * sc * sc, hi = s.compacity;
      relaxer.set_stall(500);
      for (int step = 0; step < 5 && hi - lo > 1e-4; ++step) {
        const double mid = 0.5 * (lo + hi);
        relaxer.set_scale(std::cbrt(mid / s.compacity));
        const auto o = relaxer.relax(s.overlap_tolerance, 2048, [](int, double) {});
        (o.converged ? lo : hi) = mid;
      }
      const bool walls = !(s.box.periodic[0] && s.box.periodic[1] && s.box.periodic[2]);
      std::ostringstream m;
      m << "cannot reach the compacity: the packing jammed with overlaps up to " << fmt_g(last.overlap, 3)
        << " of a radius (overlap_tolerance " << fmt_g(s.overlap_tolerance, 3) << ") after " << used
        << " iterations; the highest compacity reached is " << fmt_g(lo, 5) << "; lower compacity, raise "
        << (walls ? "particles (the layer along a wall is looser: walls cost more compacity in a small box), use "
                    "periodic faces, raise "
                  : "")
        << "polydispersity or overlap_tolerance";
      throw CompacityOutOfReach(
          ErrorContext{"", "compacity", fmt_g(s.compacity, 5), "(0, " + fmt_g(lo, 5) + "] with these settings"}, m.str(),
          lo);
    }
    progress.finish("largest overlap " + fmt_g(last.overlap, 3));
    relaxer.positions(pos);
    spdlog::debug("{} iterations, {} neighbour-list builds, {:.1f} list entries per particle", used,
                  relaxer.rebuilds(), double(relaxer.list_entries()) / double(std::max<std::size_t>(1, n)));
  }
  const auto t1 = std::chrono::steady_clock::now();
  rep.seconds_relax = std::chrono::duration<double>(t1 - t0).count();

  // 4. SI units, the final Hilbert order, bonds.
  Packing p;
  p.box = s.box;
  p.seed = s.seed;
  {
    const auto order = geom::hilbert_order(pos.data(), n);
    p.position.resize(3 * n);
    p.radius.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t o = order[i];
      for (int k = 0; k < 3; ++k) p.position[3 * i + k] = s.box.origin[k] + unit * pos[3 * o + k];
      p.radius[i] = unit * r[o];
    }
  }
  std::vector<double>().swap(pos);
  bond(p, s.coordination, s.epsilon, threads, &rep.rattlers_moved);
  const auto t2 = std::chrono::steady_clock::now();
  rep.seconds_bonds = std::chrono::duration<double>(t2 - t1).count();
  rep.quality = measure_quality(p, threads);
  rep.seconds_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (report) *report = rep;
  return p;
}

CostEstimate pack_cost(const Config& config, const InputSizes&) {
  const double n = cost_number(config, "particles", 10000);
  return {2e-4 * n, 290.0 * n};
}

}  // namespace sfrc::pack
