#include "sfrc/dem/linalg/amg.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "sfrc/core/error.hpp"
#include "sfrc/core/rng.hpp"
#include "sfrc/dem/linalg/cholesky.hpp"

namespace sfrc::dem {
namespace {

double frobenius(const double* b) {
  double s = 0;
  for (int k = 0; k < 36; ++k) s += b[k] * b[k];
  return std::sqrt(s);
}

std::vector<double> block_diagonal_inverse(const BlockMatrix& a) {
  std::vector<double> inv(36 * a.rows, 0.0);
  for (std::size_t i = 0; i < a.rows; ++i) {
    const std::size_t k = a.find(i, i);
    if (k == std::numeric_limits<std::size_t>::max()) continue;
    mat6_spd_inverse(a.block(k), &inv[36 * i]);
  }
  return inv;
}

void apply_block_diagonal(const std::vector<double>& dinv, std::size_t rows, const double* r, double* out, double w) {
  for (std::size_t i = 0; i < rows; ++i) {
    const double* d = &dinv[36 * i];
    const double* ri = r + 6 * i;
    for (int a = 0; a < 6; ++a)
      out[6 * i + a] += w * (d[6 * a] * ri[0] + d[6 * a + 1] * ri[1] + d[6 * a + 2] * ri[2] + d[6 * a + 3] * ri[3] +
                             d[6 * a + 4] * ri[4] + d[6 * a + 5] * ri[5]);
  }
}

// Spectral radius of D^-1 A by power iteration (deterministic start).
double jacobi_spectral_radius(const BlockMatrix& a, const std::vector<double>& dinv) {
  const std::size_t n = 6 * a.rows;
  std::vector<double> x(n), y(n), z(n);
  Rng rng(7);
  for (double& v : x) v = rng.uniform(-1, 1);
  double rho = 1;
  for (int it = 0; it < 20; ++it) {
    a.multiply(x.data(), y.data());
    std::fill(z.begin(), z.end(), 0.0);
    apply_block_diagonal(dinv, a.rows, y.data(), z.data(), 1.0);
    double nz = 0, nx = 0;
    for (std::size_t k = 0; k < n; ++k) {
      nz += z[k] * z[k];
      nx += x[k] * x[k];
    }
    rho = std::sqrt(nz / nx);
    const double s = 1.0 / std::sqrt(nz);
    for (std::size_t k = 0; k < n; ++k) x[k] = z[k] * s;
  }
  return rho;
}

// Greedy aggregation (Vanek et al. 1996): root nodes whose strong neighbours are all free take
// them; the rest join a neighbouring aggregate; leftovers form their own.
std::vector<std::int64_t> aggregate(const BlockMatrix& a, const std::vector<std::uint8_t>& active, double theta,
                                    std::size_t* count) {
  const std::size_t n = a.rows;
  std::vector<double> diag(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = a.find(i, i);
    if (k != std::numeric_limits<std::size_t>::max()) diag[i] = frobenius(a.block(k));
  }
  auto strong = [&](std::size_t i, std::size_t k) {
    const std::size_t j = a.col[k];
    if (j == i || !active[j]) return false;
    if (theta <= 0) return frobenius(a.block(k)) > 0;
    return frobenius(a.block(k)) >= theta * std::sqrt(diag[i] * diag[j]);
  };
  std::vector<std::int64_t> agg(n, -1);
  std::int64_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!active[i] || agg[i] >= 0) continue;
    bool free = true;
    for (std::size_t k = a.ptr[i]; k < a.ptr[i + 1] && free; ++k)
      if (strong(i, k) && agg[a.col[k]] >= 0) free = false;
    if (!free) continue;
    agg[i] = next;
    for (std::size_t k = a.ptr[i]; k < a.ptr[i + 1]; ++k)
      if (strong(i, k)) agg[a.col[k]] = next;
    ++next;
  }
  const std::vector<std::int64_t> first = agg;
  for (std::size_t i = 0; i < n; ++i) {
    if (!active[i] || agg[i] >= 0) continue;
    double best = -1;
    for (std::size_t k = a.ptr[i]; k < a.ptr[i + 1]; ++k)
      if (strong(i, k) && first[a.col[k]] >= 0) {
        const double s = frobenius(a.block(k));
        if (s > best) {
          best = s;
          agg[i] = first[a.col[k]];
        }
      }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!active[i] || agg[i] >= 0) continue;
    agg[i] = next;
    for (std::size_t k = a.ptr[i]; k < a.ptr[i + 1]; ++k)
      if (strong(i, k) && agg[a.col[k]] < 0) agg[a.col[k]] = next;
    ++next;
  }
  *count = static_cast<std::size_t>(next);
  return agg;
}

// Tentative prolongator and coarse modes from the fine modes by a QR factorisation of each
// aggregate's [6 nodes][6] block of modes (modified Gram-Schmidt, twice).
void tentative(const std::vector<std::int64_t>& agg, std::size_t na, const std::vector<double>& modes,
               BlockMatrix& p, std::vector<double>& coarse_modes) {
  const std::size_t n = agg.size();
  std::vector<std::vector<std::uint32_t>> members(na);
  for (std::size_t i = 0; i < n; ++i)
    if (agg[i] >= 0) members[static_cast<std::size_t>(agg[i])].push_back(static_cast<std::uint32_t>(i));
  p.rows = n;
  p.cols = na;
  p.ptr.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) p.ptr[i + 1] = p.ptr[i] + (agg[i] >= 0 ? 1 : 0);
  p.col.resize(p.ptr[n]);
  p.val.assign(36 * p.ptr[n], 0.0);
  coarse_modes.assign(36 * na, 0.0);
  std::vector<double> q;
  for (std::size_t a = 0; a < na; ++a) {
    const auto& mem = members[a];
    const std::size_t rows = 6 * mem.size();
    q.assign(rows * 6, 0.0);  // column-major: q[c * rows + r]
    for (std::size_t k = 0; k < mem.size(); ++k)
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) q[c * rows + 6 * k + r] = modes[36 * mem[k] + 6 * r + c];
    double R[36] = {0};
    for (int c = 0; c < 6; ++c) {
      double* v = &q[c * rows];
      double n0 = 0;
      for (std::size_t r = 0; r < rows; ++r) n0 += v[r] * v[r];
      n0 = std::sqrt(n0);
      for (int pass = 0; pass < 2; ++pass)
        for (int k = 0; k < c; ++k) {
          const double* u = &q[k * rows];
          double s = 0;
          for (std::size_t r = 0; r < rows; ++r) s += u[r] * v[r];
          for (std::size_t r = 0; r < rows; ++r) v[r] -= s * u[r];
          R[6 * k + c] += s;
        }
      double nv = 0;
      for (std::size_t r = 0; r < rows; ++r) nv += v[r] * v[r];
      nv = std::sqrt(nv);
      if (nv > 1e-10 * n0 && nv > 0) {
        for (std::size_t r = 0; r < rows; ++r) v[r] /= nv;
        R[6 * c + c] = nv;
      } else {  // dependent mode: no coarse DOF for it
        for (std::size_t r = 0; r < rows; ++r) v[r] = 0;
        for (int k = 0; k < 6; ++k) R[6 * k + c] = 0;
      }
    }
    for (int k = 0; k < 36; ++k) coarse_modes[36 * a + k] = R[k];
    for (std::size_t k = 0; k < mem.size(); ++k) {
      const std::size_t at = p.ptr[mem[k]];
      p.col[at] = static_cast<std::uint32_t>(a);
      double* blk = p.block(at);
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) blk[6 * r + c] = q[c * rows + 6 * k + r];
    }
  }
}

}  // namespace

Amg::Amg(const BlockMatrix& a, const std::vector<double>& modes, const std::vector<std::uint8_t>& active,
         const AmgSettings& s) {
  const auto t0 = std::chrono::steady_clock::now();
  pre_ = s.pre_smooth;
  post_ = s.post_smooth;
  BlockMatrix A = a;
  std::vector<double> B = modes;
  std::vector<std::uint8_t> act = active;
  for (int l = 0;; ++l) {
    Level lev;
    lev.dinv = block_diagonal_inverse(A);
    const double rho = jacobi_spectral_radius(A, lev.dinv);
    lev.omega = 4.0 / (3.0 * rho);
    const std::size_t n = A.rows;
    lev.x.assign(6 * n, 0.0);
    lev.b.assign(6 * n, 0.0);
    lev.r.assign(6 * n, 0.0);
    info_.push_back({n, A.blocks(), lev.omega});
    bool last = n <= s.coarse_size || l + 1 >= s.max_levels;
    std::size_t na = 0;
    std::vector<std::int64_t> agg;
    if (!last) {
      agg = aggregate(A, act, s.strength, &na);
      if (na == 0 || na * 10 > n * 9) last = true;  // coarsening stalled
    }
    if (last) {
      // The coarsest operator only preconditions: a relative shift of its diagonal keeps it
      // definite where aggregates with nearly dependent modes make it singular to rounding.
      for (double shift : {0.0, 1e-10, 1e-7, 1e-4}) {
        BlockMatrix Ac = A;
        if (shift > 0)
          for (std::size_t i = 0; i < Ac.rows; ++i) {
            double* d = Ac.block(Ac.find(i, i));
            for (int r = 0; r < 6; ++r) d[7 * r] *= 1.0 + shift;
          }
        try {
          coarse_ = std::make_unique<SparseCholesky>(Ac);
          break;
        } catch (const Error&) {
          if (shift == 1e-4) throw;
        }
      }
      lev.A = std::move(A);
      levels_.push_back(std::move(lev));
      break;
    }
    BlockMatrix Pt;
    std::vector<double> Bc;
    tentative(agg, na, B, Pt, Bc);
    // P = (I - omega D^-1 A) Pt.
    BlockMatrix P = multiply(A, Pt);
    for (std::size_t i = 0; i < n; ++i) {
      const double* d = &lev.dinv[36 * i];
      for (std::size_t k = P.ptr[i]; k < P.ptr[i + 1]; ++k) {
        double t[36];
        mat6_multiply(d, P.block(k), t);
        double* blk = P.block(k);
        for (int e = 0; e < 36; ++e) blk[e] = -lev.omega * t[e];
      }
      for (std::size_t k = Pt.ptr[i]; k < Pt.ptr[i + 1]; ++k) {
        const std::size_t at = P.find(i, Pt.col[k]);
        double* blk = P.block(at);
        const double* src = Pt.block(k);
        for (int e = 0; e < 36; ++e) blk[e] += src[e];
      }
    }
    BlockMatrix R = transpose(P);
    BlockMatrix Ac = multiply(R, multiply(A, P));
    // Modes dropped from an aggregate leave zero rows: make them identity.
    for (std::size_t i = 0; i < Ac.rows; ++i) {
      double* d = Ac.block(Ac.find(i, i));
      double scale = 0;
      for (int r = 0; r < 6; ++r) scale = std::max(scale, std::fabs(d[7 * r]));
      for (int r = 0; r < 6; ++r)
        if (std::fabs(d[7 * r]) <= 1e-14 * scale || scale == 0) d[7 * r] = scale > 0 ? scale : 1.0;
    }
    lev.A = std::move(A);
    lev.P = std::move(P);
    lev.R = std::move(R);
    levels_.push_back(std::move(lev));
    A = std::move(Ac);
    B = std::move(Bc);
    act.assign(A.rows, 1);
  }
  setup_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Amg::~Amg() = default;

void Amg::cycle(std::size_t l) const {
  const Level& L = levels_[l];
  const std::size_t n = 6 * L.A.rows;
  if (l + 1 == levels_.size()) {
    coarse_->solve(L.b.data(), L.x.data());
    return;
  }
  std::fill(L.x.begin(), L.x.end(), 0.0);
  auto smooth = [&](int sweeps, bool from_zero) {
    for (int s = 0; s < sweeps; ++s) {
      if (from_zero && s == 0) {
        apply_block_diagonal(L.dinv, L.A.rows, L.b.data(), L.x.data(), L.omega);
        continue;
      }
      L.A.multiply(L.x.data(), L.r.data());
      for (std::size_t k = 0; k < n; ++k) L.r[k] = L.b[k] - L.r[k];
      apply_block_diagonal(L.dinv, L.A.rows, L.r.data(), L.x.data(), L.omega);
    }
  };
  smooth(pre_, true);
  L.A.multiply(L.x.data(), L.r.data());
  for (std::size_t k = 0; k < n; ++k) L.r[k] = L.b[k] - L.r[k];
  const Level& C = levels_[l + 1];
  L.R.multiply(L.r.data(), C.b.data());
  cycle(l + 1);
  L.P.multiply_add(C.x.data(), L.x.data());
  smooth(post_, false);
}

void Amg::apply(const double* r, double* z) const {
  const Level& L = levels_[0];
  std::copy(r, r + 6 * L.A.rows, L.b.begin());
  cycle(0);
  std::copy(L.x.begin(), L.x.end(), z);
}

std::size_t Amg::bytes() const {
  std::size_t b = coarse_ ? coarse_->factor_bytes() : 0;
  for (const auto& L : levels_)
    b += L.A.bytes() + L.P.bytes() + L.R.bytes() + (L.dinv.size() + L.x.size() + L.b.size() + L.r.size()) * 8;
  return b;
}

CgReport conjugate_gradients(const BlockMatrix& a, const double* b, double* x,
                             const std::function<void(const double*, double*)>& preconditioner, double tolerance,
                             int max_iterations, const std::function<double(const double*)>& balance,
                             double balance_tolerance, int check_every) {
  return conjugate_gradients([&a](const double* in, double* out) { a.multiply(in, out); }, 6 * a.rows, b, x,
                             preconditioner, tolerance, max_iterations, balance, balance_tolerance, check_every);
}

CgReport conjugate_gradients(const std::function<void(const double*, double*)>& product, std::size_t n,
                             const double* b, double* x,
                             const std::function<void(const double*, double*)>& preconditioner, double tolerance,
                             int max_iterations, const std::function<double(const double*)>& balance,
                             double balance_tolerance, int check_every) {
  CgReport rep;
  std::vector<double> r(n), z(n), p(n), q(n);
  double nb = 0;
  for (std::size_t k = 0; k < n; ++k) nb += b[k] * b[k];
  nb = std::sqrt(nb);
  if (nb == 0) {
    std::fill(x, x + n, 0.0);
    rep.converged = true;
    return rep;
  }
  product(x, r.data());
  for (std::size_t k = 0; k < n; ++k) r[k] = b[k] - r[k];
  preconditioner(r.data(), z.data());
  p = z;
  double rz = 0;
  for (std::size_t k = 0; k < n; ++k) rz += r[k] * z[k];
  for (int it = 1; it <= max_iterations; ++it) {
    product(p.data(), q.data());
    double pq = 0;
    for (std::size_t k = 0; k < n; ++k) pq += p[k] * q[k];
    if (!(pq > 0) || !(rz > 0)) break;  // breakdown: the residual is at rounding level
    const double alpha = rz / pq;
    double rr = 0;
    for (std::size_t k = 0; k < n; ++k) {
      x[k] += alpha * p[k];
      r[k] -= alpha * q[k];
      rr += r[k] * r[k];
    }
    rep.iterations = it;
    rep.residual = std::sqrt(rr) / nb;
    rep.history.push_back(rep.residual);
    if (rep.residual <= tolerance && (it % check_every == 0 || it == max_iterations)) {
      if (!balance) {
        rep.converged = true;
        break;
      }
      rep.balance = balance(x);
      if (rep.balance <= balance_tolerance) {
        rep.converged = true;
        break;
      }
    }
    preconditioner(r.data(), z.data());
    double rz_new = 0;
    for (std::size_t k = 0; k < n; ++k) rz_new += r[k] * z[k];
    const double beta = rz_new / rz;
    rz = rz_new;
    for (std::size_t k = 0; k < n; ++k) p[k] = z[k] + beta * p[k];
  }
  if (balance && !rep.converged) rep.balance = balance(x);
  return rep;
}

}  // namespace sfrc::dem
