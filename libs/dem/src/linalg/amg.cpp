#include "sfrc/dem/linalg/amg.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/core/rng.hpp"
#include "sfrc/dem/linalg/cholesky.hpp"

namespace sfrc::dem {
namespace {

constexpr std::size_t kAbsent = std::numeric_limits<std::size_t>::max();

double frobenius(const double* b) {
  double s = 0;
  for (int k = 0; k < 36; ++k) s += b[k] * b[k];
  return std::sqrt(s);
}

// c = a b and c = a^T b for dense 6 x 6 blocks (the set-up's products: no zero test, so the
// compiler vectorises along the rows of b).
inline void dense_multiply(const double* __restrict a, const double* __restrict b, double* __restrict c) {
  for (int r = 0; r < 6; ++r)
    for (int j = 0; j < 6; ++j)
      c[6 * r + j] = a[6 * r] * b[j] + a[6 * r + 1] * b[6 + j] + a[6 * r + 2] * b[12 + j] + a[6 * r + 3] * b[18 + j] +
                     a[6 * r + 4] * b[24 + j] + a[6 * r + 5] * b[30 + j];
}
inline void dense_transpose_multiply(const double* __restrict a, const double* __restrict b, double* __restrict c) {
  for (int r = 0; r < 6; ++r)
    for (int j = 0; j < 6; ++j)
      c[6 * r + j] = a[r] * b[j] + a[6 + r] * b[6 + j] + a[12 + r] * b[12 + j] + a[18 + r] * b[18 + j] +
                     a[24 + r] * b[24 + j] + a[30 + r] * b[30 + j];
}

void widen(const float* a, double* out) {
  for (int k = 0; k < 36; ++k) out[k] = a[k];
}

void add_narrowed(const double* a, float* out) {
  for (int k = 0; k < 36; ++k) out[k] += static_cast<float>(a[k]);
}

void add_narrowed_transpose(const double* a, float* out) {
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) out[6 * r + c] += static_cast<float>(a[6 * c + r]);
}

// out += w D^-1 r, block by block.
void apply_block_diagonal(const std::vector<float>& dinv, std::size_t rows, const double* r, double* out, double w) {
  for (std::size_t i = 0; i < rows; ++i) {
    const float* d = &dinv[36 * i];
    const double* ri = r + 6 * i;
    for (int a = 0; a < 6; ++a)
      out[6 * i + a] += w * (double(d[6 * a]) * ri[0] + double(d[6 * a + 1]) * ri[1] + double(d[6 * a + 2]) * ri[2] +
                             double(d[6 * a + 3]) * ri[3] + double(d[6 * a + 4]) * ri[4] + double(d[6 * a + 5]) * ri[5]);
  }
}

// Spectral radius of D^-1 A by power iteration (deterministic start). It only sets the smoother's
// weight 4 / (3 rho), which stays stable for an estimate above 2/3 of rho: a few iterations do.
constexpr int kPowerIterations = 10;
double jacobi_spectral_radius(const std::function<void(const double*, double*)>& product, std::size_t rows,
                              const std::vector<float>& dinv) {
  const std::size_t n = 6 * rows;
  std::vector<double> x(n), y(n), z(n);
  Rng rng(7);
  for (double& v : x) v = rng.uniform(-1, 1);
  double rho = 1;
  for (int it = 0; it < kPowerIterations; ++it) {
    product(x.data(), y.data());
    std::fill(z.begin(), z.end(), 0.0);
    apply_block_diagonal(dinv, rows, y.data(), z.data(), 1.0);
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

// The connections of a level: every pair with an off-diagonal block, both directions, columns
// sorted, with the block's Frobenius norm (a pair given more than once: the norms add, an upper
// bound of the norm of the sum).
struct Connections {
  std::vector<std::size_t> ptr;
  std::vector<std::uint32_t> col;
  std::vector<float> norm;
  std::vector<double> diagonal_norm;
};

Connections connections(const AmgOperator& a) {
  struct Edge {
    std::uint32_t i, j;
    float norm;
  };
  std::vector<Edge> edges;
  a.for_each_off_diagonal(
      [&](std::uint32_t i, std::uint32_t j, const double* block) { edges.push_back({i, j, float(frobenius(block))}); });
  const std::size_t n = a.rows;
  Connections g;
  std::vector<std::size_t> start(n + 1, 0);
  for (const Edge& e : edges) {
    ++start[e.i + 1];
    ++start[e.j + 1];
  }
  for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  std::vector<std::pair<std::uint32_t, float>> entries(start[n]);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (const Edge& e : edges) {
      entries[fill[e.i]++] = {e.j, e.norm};
      entries[fill[e.j]++] = {e.i, e.norm};
    }
  }
  std::vector<Edge>().swap(edges);
  g.ptr.assign(n + 1, 0);
  g.col.reserve(entries.size());
  g.norm.reserve(entries.size());
  for (std::size_t i = 0; i < n; ++i) {
    const auto b = entries.begin() + static_cast<std::ptrdiff_t>(start[i]);
    const auto e = entries.begin() + static_cast<std::ptrdiff_t>(start[i + 1]);
    std::sort(b, e, [](const auto& x, const auto& y) { return x.first < y.first; });
    for (auto it = b; it != e; ++it) {
      if (g.col.size() > g.ptr[i] && g.col.back() == it->first) {
        g.norm.back() += it->second;
        continue;
      }
      g.col.push_back(it->first);
      g.norm.push_back(it->second);
    }
    g.ptr[i + 1] = g.col.size();
  }
  g.diagonal_norm.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    double d[36];
    widen(&a.diagonal[36 * i], d);
    g.diagonal_norm[i] = frobenius(d);
  }
  return g;
}

// Greedy aggregation (Vanek et al. 1996): root nodes whose strong neighbours are all free take
// them; the rest join a neighbouring aggregate; leftovers form their own.
std::vector<std::int64_t> aggregate(const Connections& g, const std::vector<std::uint8_t>& active, double theta,
                                    std::size_t* count) {
  const std::size_t n = g.diagonal_norm.size();
  auto strong = [&](std::size_t i, std::size_t k) {
    const std::size_t j = g.col[k];
    if (!active[j]) return false;
    if (theta <= 0) return g.norm[k] > 0;
    return g.norm[k] >= theta * std::sqrt(g.diagonal_norm[i] * g.diagonal_norm[j]);
  };
  std::vector<std::int64_t> agg(n, -1);
  std::int64_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!active[i] || agg[i] >= 0) continue;
    bool free = true;
    for (std::size_t k = g.ptr[i]; k < g.ptr[i + 1] && free; ++k)
      if (strong(i, k) && agg[g.col[k]] >= 0) free = false;
    if (!free) continue;
    agg[i] = next;
    for (std::size_t k = g.ptr[i]; k < g.ptr[i + 1]; ++k)
      if (strong(i, k)) agg[g.col[k]] = next;
    ++next;
  }
  const std::vector<std::int64_t> first = agg;
  for (std::size_t i = 0; i < n; ++i) {
    if (!active[i] || agg[i] >= 0) continue;
    float best = -1;
    for (std::size_t k = g.ptr[i]; k < g.ptr[i + 1]; ++k)
      if (strong(i, k) && first[g.col[k]] >= 0 && g.norm[k] > best) {
        best = g.norm[k];
        agg[i] = first[g.col[k]];
      }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!active[i] || agg[i] >= 0) continue;
    agg[i] = next;
    for (std::size_t k = g.ptr[i]; k < g.ptr[i + 1]; ++k)
      if (strong(i, k) && agg[g.col[k]] < 0) agg[g.col[k]] = next;
    ++next;
  }
  *count = static_cast<std::size_t>(next);
  return agg;
}

// Tentative prolongator and coarse modes from the fine modes by a QR factorisation of each
// aggregate's [6 nodes][6] block of modes (modified Gram-Schmidt, twice).
void tentative(const std::vector<std::int64_t>& agg, std::size_t na, const std::vector<double>& modes,
               FloatBlockMatrix& p, std::vector<double>& coarse_modes) {
  const std::size_t n = agg.size();
  std::vector<std::vector<std::uint32_t>> members(na);
  for (std::size_t i = 0; i < n; ++i)
    if (agg[i] >= 0) members[static_cast<std::size_t>(agg[i])].push_back(static_cast<std::uint32_t>(i));
  p.rows = n;
  p.cols = na;
  p.ptr.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) p.ptr[i + 1] = p.ptr[i] + (agg[i] >= 0 ? 1 : 0);
  p.col.resize(p.ptr[n]);
  p.val.assign(36 * p.ptr[n], 0.0f);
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
      float* blk = &p.val[36 * at];
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) blk[6 * r + c] = static_cast<float>(q[c * rows + 6 * k + r]);
    }
  }
}

// P = (I - omega D^-1 A) Pt. Row i of A Pt reaches the aggregates of i and of its neighbours;
// its blocks are accumulated from the operator's stream (in single precision: a few terms each).
FloatBlockMatrix smoothed_prolongator(const AmgOperator& a, const Connections& g, const std::vector<std::int64_t>& agg,
                                      const FloatBlockMatrix& pt, const std::vector<float>& dinv, double omega) {
  const std::size_t n = a.rows;
  FloatBlockMatrix p;
  p.rows = n;
  p.cols = pt.cols;
  p.ptr.assign(n + 1, 0);
  std::vector<std::uint32_t> row;
  for (std::size_t i = 0; i < n; ++i) {
    row.clear();
    if (agg[i] >= 0) {
      row.push_back(static_cast<std::uint32_t>(agg[i]));
      for (std::size_t k = g.ptr[i]; k < g.ptr[i + 1]; ++k)
        if (agg[g.col[k]] >= 0) row.push_back(static_cast<std::uint32_t>(agg[g.col[k]]));
      std::sort(row.begin(), row.end());
      row.erase(std::unique(row.begin(), row.end()), row.end());
    }
    p.col.insert(p.col.end(), row.begin(), row.end());
    p.ptr[i + 1] = p.col.size();
  }
  p.val.assign(36 * p.col.size(), 0.0f);
  double t[36], d[36], tb[36], tb2[36];
  auto tentative_block = [&](std::size_t i, double* out) {
    widen(&pt.val[36 * pt.ptr[i]], out);
    return out;
  };
  for (std::size_t i = 0; i < n; ++i)
    if (agg[i] >= 0) {
      widen(&a.diagonal[36 * i], d);
      dense_multiply(d, tentative_block(i, tb), t);
      add_narrowed(t, &p.val[36 * find_in_row(p.ptr, p.col, i, std::size_t(agg[i]))]);
    }
  a.for_each_off_diagonal([&](std::uint32_t i, std::uint32_t j, const double* block) {
    if (agg[j] >= 0 && agg[i] >= 0) {
      double pj[36], pi[36];
      dense_multiply(block, tentative_block(j, pj), t);
      add_narrowed(t, &p.val[36 * find_in_row(p.ptr, p.col, i, std::size_t(agg[j]))]);
      dense_transpose_multiply(block, tentative_block(i, pi), t);
      add_narrowed(t, &p.val[36 * find_in_row(p.ptr, p.col, j, std::size_t(agg[i]))]);
    }
  });
  double apt[36];
  for (std::size_t i = 0; i < n; ++i) {
    widen(&dinv[36 * i], d);
    for (std::size_t k = p.ptr[i]; k < p.ptr[i + 1]; ++k) {
      widen(&p.val[36 * k], apt);
      dense_multiply(d, apt, t);
      if (p.col[k] == agg[i]) {
        tentative_block(i, tb2);
        for (int e = 0; e < 36; ++e) p.val[36 * k + e] = static_cast<float>(tb2[e] - omega * t[e]);
      } else {
        for (int e = 0; e < 36; ++e) p.val[36 * k + e] = static_cast<float>(-omega * t[e]);
      }
    }
  }
  return p;
}

// The Galerkin operator P^T A P, upper triangle, accumulated from the diagonal blocks and the
// stream of off-diagonal ones: for a block A_ij the coarse blocks P_iI^T A_ij P_jJ and their
// transposes (pattern first: coarse row I reaches the columns of P on the rows next to the
// fine rows of column I).
SymmetricBlockMatrix galerkin(const AmgOperator& a, const Connections& g, const FloatBlockMatrix& p) {
  const std::size_t n = a.rows, nc = p.cols;
  SymmetricBlockMatrix c;
  c.rows = nc;
  {
    std::vector<std::size_t> tptr(nc + 1, 0);
    for (auto col : p.col) ++tptr[col + 1];
    for (std::size_t k = 0; k < nc; ++k) tptr[k + 1] += tptr[k];
    std::vector<std::uint32_t> fine_rows(p.col.size());
    std::vector<std::size_t> fill(tptr.begin(), tptr.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = p.ptr[i]; k < p.ptr[i + 1]; ++k) fine_rows[fill[p.col[k]]++] = static_cast<std::uint32_t>(i);
    std::vector<std::size_t> seen(nc, kAbsent);
    std::vector<std::uint32_t> row;
    c.ptr.assign(nc + 1, 0);
    for (std::size_t I = 0; I < nc; ++I) {
      row.clear();
      auto reach = [&](std::size_t m) {
        for (std::size_t l = p.ptr[m]; l < p.ptr[m + 1]; ++l) {
          const std::uint32_t J = p.col[l];
          if (J > I && seen[J] != I) {
            seen[J] = I;
            row.push_back(J);
          }
        }
      };
      for (std::size_t t = tptr[I]; t < tptr[I + 1]; ++t) {
        const std::size_t i = fine_rows[t];
        reach(i);
        for (std::size_t k = g.ptr[i]; k < g.ptr[i + 1]; ++k) reach(g.col[k]);
      }
      std::sort(row.begin(), row.end());
      c.col.insert(c.col.end(), row.begin(), row.end());
      c.ptr[I + 1] = c.col.size();
    }
  }
  c.diagonal.assign(36 * nc, 0.0f);
  c.val.assign(36 * c.col.size(), 0.0f);
  std::vector<double> pi, pj, tj;  // a row of P widened, and A_ij P_j
  auto widen_row = [&](std::size_t i, std::vector<double>& out) {
    const std::size_t count = p.ptr[i + 1] - p.ptr[i];
    out.resize(36 * count);
    for (std::size_t k = 0; k < count; ++k) widen(&p.val[36 * (p.ptr[i] + k)], &out[36 * k]);
    return count;
  };
  double block[36];
  // Adds P_i^T X (X = [c_j blocks] = A_ij P_j) to the upper triangle; `both`: also its transpose
  // (an off-diagonal block stands for A_ij and A_ji); else the coarse pairs I > J are skipped
  // (a diagonal block's contribution is symmetric).
  auto scatter = [&](std::size_t i, std::size_t j, std::size_t ci, std::size_t cj, bool both) {
    for (std::size_t k = 0; k < ci; ++k) {
      const std::size_t I = p.col[p.ptr[i] + k];
      for (std::size_t l = 0; l < cj; ++l) {
        const std::size_t J = p.col[p.ptr[j] + l];
        if (!both && I > J) continue;
        dense_transpose_multiply(&pi[36 * k], &tj[36 * l], block);
        if (I == J) {
          add_narrowed(block, &c.diagonal[36 * I]);
          if (both) add_narrowed_transpose(block, &c.diagonal[36 * I]);
        } else if (I < J) {
          add_narrowed(block, &c.val[36 * c.find(I, J)]);
        } else {
          add_narrowed_transpose(block, &c.val[36 * c.find(J, I)]);
        }
      }
    }
  };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t ci = widen_row(i, pi);
    if (ci == 0) continue;
    tj.resize(36 * ci);
    double d[36];
    widen(&a.diagonal[36 * i], d);
    for (std::size_t l = 0; l < ci; ++l) dense_multiply(d, &pi[36 * l], &tj[36 * l]);
    scatter(i, i, ci, ci, false);
  }
  a.for_each_off_diagonal([&](std::uint32_t i, std::uint32_t j, const double* aij) {
    const std::size_t ci = widen_row(i, pi);
    const std::size_t cj = widen_row(j, pj);
    if (ci == 0 || cj == 0) return;
    tj.resize(36 * cj);
    for (std::size_t l = 0; l < cj; ++l) dense_multiply(aij, &pj[36 * l], &tj[36 * l]);
    scatter(i, j, ci, cj, true);
  });
  // Modes dropped from an aggregate leave zero rows: make them identity.
  for (std::size_t I = 0; I < nc; ++I) {
    float* d = &c.diagonal[36 * I];
    float scale = 0;
    for (int r = 0; r < 6; ++r) scale = std::max(scale, std::fabs(d[7 * r]));
    for (int r = 0; r < 6; ++r)
      if (std::fabs(d[7 * r]) <= 1e-14f * scale || scale == 0) d[7 * r] = scale > 0 ? scale : 1.0f;
  }
  return c;
}

// Both triangles in double, from an operator's diagonal and its stream.
BlockMatrix assemble(const AmgOperator& a) {
  std::vector<std::uint32_t> pairs;
  a.for_each_off_diagonal([&](std::uint32_t i, std::uint32_t j, const double*) { pairs.insert(pairs.end(), {i, j}); });
  BlockMatrix m = symmetric_pattern(a.rows, pairs);
  for (std::size_t i = 0; i < a.rows; ++i) widen(&a.diagonal[36 * i], m.block(m.find(i, i)));
  a.for_each_off_diagonal([&](std::uint32_t i, std::uint32_t j, const double* block) {
    double* upper = m.block(m.find(i, j));
    double* lower = m.block(m.find(j, i));
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) {
        upper[6 * r + c] += block[6 * r + c];
        lower[6 * c + r] += block[6 * r + c];
      }
  });
  return m;
}

// A stored symmetric level as an operator (refers to `s`).
AmgOperator symmetric_operator(const SymmetricBlockMatrix& s) {
  AmgOperator op;
  op.rows = s.rows;
  op.diagonal = s.diagonal;
  op.for_each_off_diagonal = [&s](const BlockSink& sink) {
    double block[36];
    for (std::size_t i = 0; i < s.rows; ++i)
      for (std::size_t k = s.ptr[i]; k < s.ptr[i + 1]; ++k) {
        widen(&s.val[36 * k], block);
        sink(static_cast<std::uint32_t>(i), s.col[k], block);
      }
  };
  op.product = [&s](const double* x, double* y) { s.multiply(x, y); };
  return op;
}

}  // namespace

AmgOperator assembled_operator(const BlockMatrix& a) {
  AmgOperator op;
  op.rows = a.rows;
  op.diagonal.assign(36 * a.rows, 0.0f);
  for (std::size_t i = 0; i < a.rows; ++i)
    if (const std::size_t k = a.find(i, i); k != kAbsent)
      for (int e = 0; e < 36; ++e) op.diagonal[36 * i + e] = static_cast<float>(a.block(k)[e]);
  op.for_each_off_diagonal = [&a](const BlockSink& sink) {
    for (std::size_t i = 0; i < a.rows; ++i)
      for (std::size_t k = a.ptr[i]; k < a.ptr[i + 1]; ++k)
        if (a.col[k] > i) sink(static_cast<std::uint32_t>(i), a.col[k], a.block(k));
  };
  op.product = [&a](const double* x, double* y) { a.multiply(x, y); };
  return op;
}

Amg::Amg(const BlockMatrix& a, const std::vector<double>& modes, const std::vector<std::uint8_t>& active,
         const AmgSettings& settings)
    : Amg(assembled_operator(a), std::vector<double>(modes), active, settings) {}

Amg::Amg(AmgOperator fine, std::vector<double> modes, const std::vector<std::uint8_t>& active,
         const AmgSettings& s) {
  const auto t0 = std::chrono::steady_clock::now();
  pre_ = s.pre_smooth;
  post_ = s.post_smooth;
  fine_product_ = fine.product;
  // Each coarse operator refers to its level's matrix: no reallocation of the levels.
  levels_.reserve(static_cast<std::size_t>(std::max(1, s.max_levels)) + 1);
  levels_.emplace_back();
  AmgOperator op = std::move(fine);
  std::vector<double> B = std::move(modes);
  std::vector<std::uint8_t> act = active;
  for (int l = 0;; ++l) {
    Level& lev = levels_.back();
    const std::size_t n = op.rows;
    lev.rows = n;
    lev.dinv.resize(36 * n);
    for (std::size_t i = 0; i < n; ++i) {
      double d[36], inv[36];
      widen(&op.diagonal[36 * i], d);
      mat6_spd_inverse(d, inv);
      for (int e = 0; e < 36; ++e) lev.dinv[36 * i + e] = static_cast<float>(inv[e]);
    }
    const double rho = jacobi_spectral_radius(op.product, n, lev.dinv);
    lev.omega = 4.0 / (3.0 * rho);
    if (op.release_scratch) op.release_scratch();
    log::memory("multigrid: level smoother");
    if (l > 0) {  // the finest level cycles on the caller's vectors
      lev.x.assign(6 * n, 0.0);
      lev.b.assign(6 * n, 0.0);
    }
    lev.r.assign(6 * n, 0.0);
    info_.push_back({n, 0, 0, lev.omega});
    bool last = n <= s.coarse_size || l + 1 >= s.max_levels;
    std::size_t na = 0;
    std::vector<std::int64_t> agg;
    Connections g;
    if (!last) {
      g = connections(op);
      info_.back().blocks = n + g.col.size();
      agg = aggregate(g, act, s.strength, &na);
      if (na == 0 || na * 10 > n * 9) last = true;  // coarsening stalled
      log::memory("multigrid: aggregates");
    }
    if (last) {
      const BlockMatrix full = l == 0 ? assemble(op) : lev.A.full();
      info_.back().blocks = full.blocks();
      // The coarsest operator only preconditions: a relative shift of its diagonal keeps it
      // definite where aggregates with nearly dependent modes make it singular to rounding.
      for (double shift : {0.0, 1e-10, 1e-7, 1e-4}) {
        BlockMatrix Ac = full;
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
      break;
    }
    FloatBlockMatrix pt;
    std::vector<double> coarse_modes;
    tentative(agg, na, B, pt, coarse_modes);
    std::vector<double>().swap(B);
    log::memory("multigrid: tentative prolongator");
    lev.P = smoothed_prolongator(op, g, agg, pt, lev.dinv, lev.omega);
    log::memory("multigrid: smoothed prolongator");
    info_.back().prolongator_blocks = lev.P.blocks();
    const bool implicit = s.implicit_prolongator && l == 0;
    if (!implicit) pt = FloatBlockMatrix();
    SymmetricBlockMatrix coarse = galerkin(op, g, lev.P);
    if (implicit) {
      lev.P = std::move(pt);
      lev.implicit = true;
      lev.t.assign(6 * n, 0.0);
      info_.back().prolongator_blocks = lev.P.blocks();
    }
    levels_.emplace_back();
    levels_.back().A = std::move(coarse);
    log::memory("multigrid: coarse operator");
    op = symmetric_operator(levels_.back().A);
    B = std::move(coarse_modes);
    act.assign(na, 1);
  }
  setup_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Amg::~Amg() = default;

void Amg::product(std::size_t l, const double* x, double* y) const {
  if (l == 0) fine_product_(x, y);
  else levels_[l].A.multiply(x, y);
}

void Amg::cycle(std::size_t l, const double* b, double* x) const {
  const Level& L = levels_[l];
  const std::size_t n = 6 * L.rows;
  if (l + 1 == levels_.size()) {
    coarse_->solve(b, x);
    return;
  }
  std::fill(x, x + n, 0.0);
  double* r = L.r.data();
  auto smooth = [&](int sweeps, bool from_zero) {
    for (int s = 0; s < sweeps; ++s) {
      if (from_zero && s == 0) {
        apply_block_diagonal(L.dinv, L.rows, b, x, L.omega);
        continue;
      }
      product(l, x, r);
      for (std::size_t k = 0; k < n; ++k) r[k] = b[k] - r[k];
      apply_block_diagonal(L.dinv, L.rows, r, x, L.omega);
    }
  };
  smooth(pre_, true);
  product(l, x, r);
  for (std::size_t k = 0; k < n; ++k) r[k] = b[k] - r[k];
  const Level& C = levels_[l + 1];
  restrict_residual(l, r, C.b.data());
  cycle(l + 1, C.b.data(), C.x.data());
  prolong_add(l, C.x.data(), x);
  smooth(post_, false);
}

// coarse_b = P^T r; implicit: Pt^T (r - omega A D^-1 r) (A and D symmetric), r overwritten.
void Amg::restrict_residual(std::size_t l, double* r, double* coarse_b) const {
  const Level& L = levels_[l];
  L.P.transpose_multiply(r, coarse_b);
  if (!L.implicit) return;
  std::fill(L.t.begin(), L.t.end(), 0.0);
  apply_block_diagonal(L.dinv, L.rows, r, L.t.data(), 1.0);
  product(l, L.t.data(), r);
  std::vector<double>& coarse_scratch = levels_[l + 1].x;  // free until the coarse cycle runs
  L.P.transpose_multiply(r, coarse_scratch.data());
  for (std::size_t k = 0; k < coarse_scratch.size(); ++k) coarse_b[k] -= L.omega * coarse_scratch[k];
}

// x += P coarse_x; implicit: t = Pt coarse_x, x += t - omega D^-1 A t (L.r overwritten).
void Amg::prolong_add(std::size_t l, const double* coarse_x, double* x) const {
  const Level& L = levels_[l];
  if (!L.implicit) {
    L.P.multiply_add(coarse_x, x);
    return;
  }
  std::fill(L.t.begin(), L.t.end(), 0.0);
  L.P.multiply_add(coarse_x, L.t.data());
  product(l, L.t.data(), L.r.data());
  for (std::size_t k = 0; k < L.t.size(); ++k) x[k] += L.t[k];
  apply_block_diagonal(L.dinv, L.rows, L.r.data(), x, -L.omega);
}

void Amg::apply(const double* r, double* z) const { cycle(0, r, z); }

AmgBytes Amg::bytes_by_part() const {
  AmgBytes b;
  b.coarsest_factor = coarse_ ? coarse_->factor_bytes() : 0;
  for (const auto& L : levels_) {
    b.prolongators += L.P.bytes();
    b.coarse_operators += L.A.bytes();
    b.smoothers += L.dinv.size() * 4;
    b.vectors += (L.x.size() + L.b.size() + L.r.size() + L.t.size()) * 8;
  }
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
                             double balance_tolerance, int check_every,
                             const std::function<void(int, double)>& on_iteration) {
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
    if (on_iteration) on_iteration(it, rep.residual);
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
