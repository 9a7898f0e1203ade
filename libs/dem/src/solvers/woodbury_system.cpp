#include "sfrc/dem/solvers/woodbury_system.hpp"

#include <algorithm>
#include <cmath>

#include "sfrc/core/error.hpp"
#include "sfrc/dem/bonds/interface_links.hpp"
#include "sfrc/io/h5.hpp"

namespace sfrc::dem {

namespace {

// LU factorisation with partial pivoting of the dense n x n row-major a (in place); false when
// a pivot is negligible against the largest entry (a singular matrix).
bool lu_factorise(std::vector<double>& a, std::vector<int>& piv, std::size_t n) {
  piv.resize(n);
  double largest = 0;
  for (double x : a) largest = std::max(largest, std::fabs(x));
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t p = k;
    for (std::size_t r = k + 1; r < n; ++r)
      if (std::fabs(a[r * n + k]) > std::fabs(a[p * n + k])) p = r;
    if (!(std::fabs(a[p * n + k]) > 1e-14 * largest)) return false;
    piv[k] = static_cast<int>(p);
    if (p != k)
      for (std::size_t c = 0; c < n; ++c) std::swap(a[k * n + c], a[p * n + c]);
    const double inv = 1.0 / a[k * n + k];
    for (std::size_t r = k + 1; r < n; ++r) {
      const double l = a[r * n + k] *= inv;
      if (l == 0.0) continue;
      for (std::size_t c = k + 1; c < n; ++c) a[r * n + c] -= l * a[k * n + c];
    }
  }
  return true;
}

void lu_solve(const std::vector<double>& a, const std::vector<int>& piv, std::size_t n, double* x) {
  for (std::size_t k = 0; k < n; ++k) std::swap(x[k], x[piv[k]]);
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t c = 0; c < r; ++c) x[r] -= a[r * n + c] * x[c];
  for (std::size_t r = n; r-- > 0;) {
    for (std::size_t c = r + 1; c < n; ++c) x[r] -= a[r * n + c] * x[c];
    x[r] /= a[r * n + r];
  }
}

}  // namespace

WoodburySystem::WoodburySystem(const Boundary& boundary, const LinearSettings& settings, std::vector<InterfaceLinks*> links)
    : boundary_(boundary), settings_(settings), links_(std::move(links)) {
  settings_.indefinite = false;
}

void WoodburySystem::refactor(const Model& model, double floor) {
  k0_.reset();
  members_.clear();
  batch_ends_.clear();
  z_.clear();
  w_.clear();
  c_.clear();
  n_ = model.size();
  const LinkMatrixScope scope(links_, false, floor);
  k0_ = std::make_unique<LinearSystem>(model, boundary_, settings_);
  ++factorisations_;
  k0_links_.assign(links_.size(), {});
  joined_.assign(links_.size(), {});
  for (std::size_t s = 0; s < links_.size(); ++s) {
    const InterfaceLinks& set = *links_[s];
    k0_links_[s].assign(9 * set.size(), 0.0);
    joined_[s].assign(set.size(), 0);
    V3 hi, hj;
    for (std::size_t b = 0; b < set.size(); ++b) set.link_matrix(model.particles, b, &k0_links_[s][9 * b], hi, hj);
  }
}

// New columns of Z = K0^-1 U (three solves per new link, one multi-column solve), then W = U^T Z
// grown to 3m x 3m.
void WoodburySystem::solve_new_columns(std::size_t before) {
  const std::size_t m = members_.size(), r = 3 * m, n6 = 6 * n_;
  const std::size_t fresh = 3 * (m - before);
  std::vector<double> columns(fresh * n6, 0.0);
  for (std::size_t a = before; a < m; ++a) {
    const Member& mb = members_[a];
    for (int row = 0; row < 3; ++row) {
      double* column = &columns[(3 * (a - before) + row) * n6];
      for (int d = 0; d < 6; ++d) {
        column[6 * mb.i + d] = mb.B[row][d];
        column[6 * mb.j + d] = mb.B[row][6 + d];
      }
    }
  }
  const std::vector<double> z = k0_->solve_held(columns, fresh);
  column_solves_ += static_cast<int>(fresh);
  z_.insert(z_.end(), z.begin(), z.end());
  std::vector<double> w(r * r, 0.0);
  const std::size_t r0 = 3 * before;
  for (std::size_t x = 0; x < r0; ++x)
    for (std::size_t y = 0; y < r0; ++y) w[x * r + y] = w_[x * r0 + y];
  for (std::size_t x = 0; x < r; ++x) {
    const Member& mx = members_[x / 3];
    const double* bx = mx.B[x % 3];
    for (std::size_t y = (x < r0 ? r0 : 0); y < r; ++y) {
      const double* z = &z_[y * n6];
      double v = 0;
      for (int d = 0; d < 6; ++d) v += bx[d] * z[6 * mx.i + d] + bx[6 + d] * z[6 * mx.j + d];
      w[x * r + y] = v;
    }
  }
  w_ = std::move(w);
  batch_ends_.push_back(m);
}

WoodburySystem::Status WoodburySystem::update(const Model& model, bool tangent, double floor, std::size_t max_changed) {
  if (!k0_) throw Error("WoodburySystem::update before refactor");
  const Particles& p = model.particles;
  const LinkMatrixScope scope(links_, tangent, floor);
  // The links' stiffness now; those that differ from K0's join the changed set.
  std::vector<double> k_now;
  k_now.reserve(9 * members_.size());
  for (const Member& m : members_) {
    V3 hi, hj;
    double k[9];
    links_[m.set]->link_matrix(p, m.link, k, hi, hj);
    k_now.insert(k_now.end(), k, k + 9);
  }
  const std::size_t before = members_.size();
  for (std::size_t s = 0; s < links_.size(); ++s) {
    const InterfaceLinks& set = *links_[s];
    for (std::size_t b = 0; b < set.size(); ++b) {
      if (joined_[s][b]) continue;
      double k[9];
      V3 hi, hj;
      set.link_matrix(p, b, k, hi, hj);
      const double* k0 = &k0_links_[s][9 * b];
      double scale = 0, diff = 0;
      for (int e = 0; e < 9; ++e) {
        scale = std::max({scale, std::fabs(k0[e]), std::fabs(k[e])});
        diff = std::max(diff, std::fabs(k[e] - k0[e]));
      }
      if (!(diff > 1e-12 * scale)) continue;
      if (members_.size() >= max_changed) {  // more changes than pay as an update: undo, refactorise
        for (std::size_t a = before; a < members_.size(); ++a) joined_[members_[a].set][members_[a].link] = 0;
        members_.resize(before);
        return Status::full;
      }
      joined_[s][b] = 1;
      Member m{s, b, set.pairs()[2 * b], set.pairs()[2 * b + 1], {}, {}};
      link_kinematics(hi, hj, m.B);
      std::copy(k0, k0 + 9, m.k0);
      members_.push_back(m);
      k_now.insert(k_now.end(), k, k + 9);
    }
  }
  if (members_.size() > before) solve_new_columns(before);
  const std::size_t m = members_.size(), r = 3 * m;
  // C = diag(k - k0) and M = I + C W.
  c_.assign(9 * m, 0.0);
  for (std::size_t a = 0; a < m; ++a)
    for (int e = 0; e < 9; ++e) c_[9 * a + e] = k_now[9 * a + e] - members_[a].k0[e];
  lu_.assign(r * r, 0.0);
  for (std::size_t a = 0; a < m; ++a)
    for (int row = 0; row < 3; ++row) {
      double* out = &lu_[(3 * a + row) * r];
      for (int q = 0; q < 3; ++q) {
        const double c = c_[9 * a + 3 * row + q];
        if (c == 0.0) continue;
        const double* w = &w_[(3 * a + q) * r];
        for (std::size_t y = 0; y < r; ++y) out[y] += c * w[y];
      }
      out[3 * a + row] += 1.0;
    }
  return lu_factorise(lu_, piv_, r) ? Status::ok : Status::singular;
}

void WoodburySystem::save(io::Group& g) const {
  const std::size_t m = members_.size();
  std::vector<std::uint64_t> set(m), link(m), ends(batch_ends_.begin(), batch_ends_.end());
  std::vector<std::uint32_t> pair(2 * m);
  std::vector<double> lever(36 * m), k0(9 * m);
  for (std::size_t a = 0; a < m; ++a) {
    const Member& mb = members_[a];
    set[a] = mb.set;
    link[a] = mb.link;
    pair[2 * a] = mb.i;
    pair[2 * a + 1] = mb.j;
    std::copy(&mb.B[0][0], &mb.B[0][0] + 36, &lever[36 * a]);
    std::copy(mb.k0, mb.k0 + 9, &k0[9 * a]);
  }
  g.write("set", set, {m}, "1");
  g.write("link", link, {m}, "1");
  g.write("pair", pair, {m, 2}, "1");
  g.write("lever", lever, {m, 3, 12}, "1 or m");
  g.write("k0", k0, {m, 9}, "N/m");
  g.write("batch_end", ends, {ends.size()}, "1");
}

void WoodburySystem::restore(const io::Group& g) {
  if (!k0_ || !members_.empty()) throw Error("WoodburySystem::restore without a fresh refactor");
  const auto set = g.read<std::uint64_t>("set", {0}, "1");
  const std::size_t m = set.size();
  const auto link = g.read<std::uint64_t>("link", {m}, "1");
  const auto pair = g.read<std::uint32_t>("pair", {m, 2}, "1");
  const auto lever = g.read<double>("lever", {m, 3, 12}, "1 or m");
  const auto k0 = g.read<double>("k0", {m, 9}, "N/m");
  const auto ends = g.read<std::uint64_t>("batch_end", {0}, "1");
  std::size_t start = 0;
  for (const std::uint64_t end : ends) {
    if (end <= start || end > m)
      throw Error(ErrorContext{g.file_name(), g.path() + "/batch_end", std::to_string(end),
                               "increasing, up to " + std::to_string(m)},
                  "the changed links' batches are not in order");
    for (std::size_t a = start; a < end; ++a) {
      if (set[a] >= links_.size() || link[a] >= links_[set[a]]->size())
        throw Error(ErrorContext{g.file_name(), g.path() + "/link", std::to_string(link[a]), "a link of the model"},
                    "the checkpoint's changed link is not in this model");
      Member mb{set[a], link[a], pair[2 * a], pair[2 * a + 1], {}, {}};
      std::copy(&lever[36 * a], &lever[36 * a] + 36, &mb.B[0][0]);
      std::copy(&k0[9 * a], &k0[9 * a] + 9, mb.k0);
      joined_[mb.set][mb.link] = 1;
      members_.push_back(mb);
    }
    solve_new_columns(start);
    start = end;
  }
}

LinearSolution WoodburySystem::solve(const std::vector<double>& prescribed, const std::vector<double>& loads) const {
  LinearSolution x = k0_->solve(prescribed, loads);
  x.reactions.clear();
  const std::size_t m = members_.size(), r = 3 * m, n6 = 6 * n_;
  if (m == 0) return x;
  // x = x0 - Z M^-1 C U^T x0 (the correction of K0's solution x0, prescribed DOFs included).
  std::vector<double> s(r), t(r);
  for (std::size_t a = 0; a < m; ++a) {
    const Member& mb = members_[a];
    for (int row = 0; row < 3; ++row) {
      const double* b = mb.B[row];
      double v = 0;
      for (int d = 0; d < 3; ++d)
        v += b[d] * x.u[3 * mb.i + d] + b[3 + d] * x.theta[3 * mb.i + d] + b[6 + d] * x.u[3 * mb.j + d] +
             b[9 + d] * x.theta[3 * mb.j + d];
      s[3 * a + row] = v;
    }
  }
  for (std::size_t a = 0; a < m; ++a)
    for (int row = 0; row < 3; ++row) {
      double v = 0;
      for (int q = 0; q < 3; ++q) v += c_[9 * a + 3 * row + q] * s[3 * a + q];
      t[3 * a + row] = v;
    }
  lu_solve(lu_, piv_, r, t.data());
  for (std::size_t y = 0; y < r; ++y) {
    if (t[y] == 0.0) continue;
    const double* z = &z_[y * n6];
    for (std::size_t i = 0; i < n_; ++i)
      for (int d = 0; d < 3; ++d) {
        x.u[3 * i + d] -= t[y] * z[6 * i + d];
        x.theta[3 * i + d] -= t[y] * z[6 * i + 3 + d];
      }
  }
  return x;
}

}  // namespace sfrc::dem
