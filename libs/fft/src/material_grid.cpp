#include "sfrc/fft/material_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sfrc/core/error.hpp"

namespace sfrc::fft {

namespace {
constexpr double kInvSqrt2 = 0.7071067811865476;

using Mat63 = std::array<std::array<double, 3>, 6>;
using Mat3 = std::array<std::array<double, 3>, 3>;

// A b = sym(n x b) in Mandel form.
Mat63 rank_one_map(const std::array<double, 3>& n) {
  Mat63 A{};
  A[0] = {n[0], 0, 0};
  A[1] = {0, n[1], 0};
  A[2] = {0, 0, n[2]};
  A[3] = {0, n[2] * kInvSqrt2, n[1] * kInvSqrt2};
  A[4] = {n[2] * kInvSqrt2, 0, n[0] * kInvSqrt2};
  A[5] = {n[1] * kInvSqrt2, n[0] * kInvSqrt2, 0};
  return A;
}

Mat3 inverse3(const Mat3& m) {
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  if (!(std::abs(det) > 0)) throw Error("laminate: singular acoustic tensor (a phase without stiffness?)");
  Mat3 r{};
  r[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / det;
  r[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
  r[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
  r[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / det;
  r[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
  r[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
  r[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / det;
  r[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
  r[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
  return r;
}

Mat6 mandel_iso(const Isotropic& m) { return voigt_to_mandel(isotropic_stiffness(m)); }

Mat6 spectral_map(const Mat6& c, const std::function<double(double)>& f) {
  std::array<double, 6> values{};
  Mat6 v{};
  symmetric_eigen(c, values, v);
  Mat6 out{};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      double s = 0;
      for (int k = 0; k < 6; ++k) s += v[i][k] * f(values[k]) * v[j][k];
      out[i][j] = s;
    }
  return out;
}
}  // namespace

Mat6 laminate_stiffness(const Isotropic& a, const Isotropic& b, double phi, const std::array<double, 3>& n) {
  const Mat6 Ca = mandel_iso(a), Cb = mandel_iso(b);
  const Mat63 A = rank_one_map(n);
  Mat6 dC{}, mean{};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      dC[i][j] = Cb[i][j] - Ca[i][j];
      mean[i][j] = (1 - phi) * Ca[i][j] + phi * Cb[i][j];
    }
  // M = A^T ((1 - phi) Cb + phi Ca) A
  Mat3 M{};
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) {
      double s = 0;
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) s += A[i][p] * ((1 - phi) * Cb[i][j] + phi * Ca[i][j]) * A[j][q];
      M[p][q] = s;
    }
  const Mat3 Mi = inverse3(M);
  // B = dC A (6x3); C = mean - phi (1 - phi) B Mi B^T
  Mat63 B{};
  for (int i = 0; i < 6; ++i)
    for (int q = 0; q < 3; ++q) {
      double s = 0;
      for (int j = 0; j < 6; ++j) s += dC[i][j] * A[j][q];
      B[i][q] = s;
    }
  Mat6 C = mean;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      double s = 0;
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) s += B[i][p] * Mi[p][q] * B[j][q];
      C[i][j] -= phi * (1 - phi) * s;
    }
  return C;
}

std::array<double, 2> stiffness_eigenvalue_range(const MaterialGrid& g, const parallel::Processes& processes) {
  std::vector<double> present(g.phases.size(), 0.0);  // summed over the processes
  for (auto p : g.phase) {
    if (p >= g.phases.size()) throw Error("material grid: phase index without a material");
    present[p] = 1.0;
  }
  if (!g.fibre_fraction.empty())
    for (std::size_t i = 0; i < g.phases.size() && i < 2; ++i) present[i] = 1.0;
  processes.sum(present.data(), present.size());
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (std::size_t p = 0; p < g.phases.size(); ++p) {
    if (present[p] == 0.0) continue;
    for (double e : {3 * g.phases[p].bulk(), 2 * g.phases[p].mu()}) {
      if (e > 0) lo = std::min(lo, e);  // pores (zero stiffness) do not set the scale
      hi = std::max(hi, e);
    }
  }
  return {lo, hi};
}

PointwiseMap::PointwiseMap(const MaterialGrid& g, const std::function<double(double)>& f)
    : PointwiseMap(g, f, g.shape, parallel::one_process()) {}

PointwiseMap::PointwiseMap(const MaterialGrid& g, const std::function<double(double)>& f, const GridShape& slab,
                           const parallel::Processes& processes)
    : shape_(slab), processes_(&processes), phase_(g.phase.data()), full_(g.rule == CompositeRule::laminate) {
  if (slab.local_nz() > 0 && g.stored_plane(slab.z_begin) + slab.local_nz() > g.planes())
    throw Error("material grid: the slab's planes from " + std::to_string(slab.z_begin) + " are not all held (" +
                std::to_string(g.planes()) + " planes from " + std::to_string(g.z_first) + ")");
  const std::size_t plane_voxels = g.shape.n[0] * g.shape.n[1];
  if (slab.local_nz() > 0) {
    phase_ += g.stored_plane(slab.z_begin) * plane_voxels;
    phase_offset_ = slab.z_begin * plane_voxels;
  }
  for (const auto& m : g.phases) phase_map_.push_back({f(3 * m.bulk()), f(2 * m.mu())});
  if (g.fibre_fraction.empty()) return;
  if (g.phases.size() < 2) throw Error("composite voxels need two phases (matrix and fibre)");
  const Isotropic& ma = g.phases[0];
  const Isotropic& fb = g.phases[1];
  const std::size_t nx = g.shape.n[0], ny = g.shape.n[1], nz = g.shape.n[2];
  auto at = [&](long i, long j, long k) {
    auto wrap = [](long v, std::size_t n) { return static_cast<std::size_t>(((v % long(n)) + long(n)) % long(n)); };
    const std::size_t plane = g.stored_plane(wrap(k, nz));
    if (plane >= g.planes()) throw Error("material grid: a composite voxel's neighbour plane is not held");
    return g.fibre_fraction[(plane * ny + wrap(j, ny)) * nx + wrap(i, nx)];
  };
  for (std::size_t k = slab.z_begin; k < slab.z_begin + slab.local_nz(); ++k)  // this slab's composite voxels
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        const std::size_t v = (k * ny + j) * nx + i;
        const double phi = at(long(i), long(j), long(k));
        if (!(phi > 1e-6 && phi < 1 - 1e-6)) continue;
        composite_index_.push_back(v);
        const double Kv = (1 - phi) * ma.bulk() + phi * fb.bulk(), Gv = (1 - phi) * ma.mu() + phi * fb.mu();
        if (g.rule == CompositeRule::reuss) {
          const double K = 1 / ((1 - phi) / ma.bulk() + phi / fb.bulk()), G = 1 / ((1 - phi) / ma.mu() + phi / fb.mu());
          composite_iso_.push_back({f(3 * K), f(2 * G)});
          continue;
        }
        if (g.rule == CompositeRule::voigt) {
          composite_iso_.push_back({f(3 * Kv), f(2 * Gv)});
          continue;
        }
        const long ii = long(i), jj = long(j), kk = long(k);
        std::array<double, 3> grad{(at(ii + 1, jj, kk) - at(ii - 1, jj, kk)) / (2 * g.spacing[0]),
                                   (at(ii, jj + 1, kk) - at(ii, jj - 1, kk)) / (2 * g.spacing[1]),
                                   (at(ii, jj, kk + 1) - at(ii, jj, kk - 1)) / (2 * g.spacing[2])};
        const double norm = std::sqrt(grad[0] * grad[0] + grad[1] * grad[1] + grad[2] * grad[2]);
        Mat6 C;
        if (norm * std::min({g.spacing[0], g.spacing[1], g.spacing[2]}) > 1e-6) {
          for (auto& x : grad) x /= norm;
          C = laminate_stiffness(ma, fb, phi, grad);
        } else {
          C = mandel_iso(Isotropic::from_bulk_shear(Kv, Gv));  // no direction: Voigt
        }
        const Mat6 M = spectral_map(C, f);
        std::array<double, 21> packed{};
        int t = 0;
        for (int r = 0; r < 6; ++r)
          for (int c = r; c < 6; ++c) packed[t++] = M[r][c];
        composite_full_.push_back(packed);
      }
}

std::size_t PointwiseMap::bytes() const {
  return composite_index_.size() * sizeof(std::uint64_t) + composite_iso_.size() * sizeof(composite_iso_[0]) +
         composite_full_.size() * sizeof(composite_full_[0]);
}

void PointwiseMap::apply(const TensorField& in, TensorField& out, std::array<double, 6>* mean_in,
                         std::array<double, 6>* mean_out) const {
  pass<false>(in, out, mean_in, mean_out, nullptr, nullptr);
}

void PointwiseMap::apply_and_compare(const TensorField& in, TensorField& out, std::array<double, 6>* mean_in,
                                     std::array<double, 6>* mean_out, double& change2, double& norm2) const {
  pass<true>(in, out, mean_in, mean_out, &change2, &norm2);
}

void PointwiseMap::apply_plane(std::size_t k, const double* const x[6], double* const y[6], const double* const prev[6],
                               PlaneSums& sums, double* scratch) const {
  if (prev)
    plane<true, true>(k, x, y, prev, sums, scratch);
  else
    plane<false, true>(k, x, y, nullptr, sums, scratch);
}

template <bool Compare, bool Means>
void PointwiseMap::plane(std::size_t k, const double* const x_plane[6], double* const y_plane[6],
                         const double* const prev_plane[6], PlaneSums& sums, double* scratch) const {
  // Row by row: each component's row is read and written as one contiguous run (a pass over
  // 19 interleaved streams thrashed the prefetchers on large grids), pure voxels in
  // vectorisable loops, composite voxels patched afterwards.
  const std::size_t nx = shape_.n[0], ny = shape_.n[1], px = shape_.padded_x();
  double* fs = scratch;
  double* fd = scratch + nx;
  double* mean = scratch + 2 * nx;
  double* b = scratch + 3 * nx;  // 6 rows
  auto next = std::lower_bound(composite_index_.begin(), composite_index_.end(), k * ny * nx);
  for (std::size_t j = 0; j < ny; ++j) {
    const std::size_t row = (k * ny + j) * nx, prow = j * px;
    const std::uint8_t* ph = phase_ + (row - phase_offset_);
    const double* x[6];
    for (int c = 0; c < 6; ++c) x[c] = x_plane[c] + prow;
    for (std::size_t i = 0; i < nx; ++i) {
      fs[i] = phase_map_[ph[i]][0];
      fd[i] = phase_map_[ph[i]][1];
      mean[i] = (x[0][i] + x[1][i] + x[2][i]) * (1.0 / 3.0);
    }
    for (int c = 0; c < 6; ++c) {
      const double* xc = x[c];
      double* bc = b + c * nx;
      if (c < 3)
        for (std::size_t i = 0; i < nx; ++i) bc[i] = fd[i] * xc[i] + (fs[i] - fd[i]) * mean[i];
      else
        for (std::size_t i = 0; i < nx; ++i) bc[i] = fd[i] * xc[i];
    }
    // Composite voxels of this row.
    for (; next != composite_index_.end() && *next < row + nx; ++next) {
      const std::size_t m = static_cast<std::size_t>(next - composite_index_.begin());
      const std::size_t i = *next - row;
      double a[6];
      for (int c = 0; c < 6; ++c) a[c] = x[c][i];
      if (full_) {
        const auto& M = composite_full_[m];
        int t = 0;
        double sym[6][6];
        for (int r = 0; r < 6; ++r)
          for (int c = r; c < 6; ++c) sym[r][c] = sym[c][r] = M[t++];
        for (int r = 0; r < 6; ++r) {
          double acc = 0;
          for (int c = 0; c < 6; ++c) acc += sym[r][c] * a[c];
          b[r * nx + i] = acc;
        }
      } else {
        const auto& f = composite_iso_[m];
        const double mm = (a[0] + a[1] + a[2]) / 3.0, ds = (f[0] - f[1]) * mm;
        for (int c = 0; c < 3; ++c) b[c * nx + i] = f[1] * a[c] + ds;
        for (int c = 3; c < 6; ++c) b[c * nx + i] = f[1] * a[c];
      }
    }
    for (int c = 0; c < 6; ++c) {
      const double* xc = x[c];
      double* yc = y_plane[c] + prow;
      const double* bc = b + c * nx;
      if constexpr (Compare) {
        const double* pc = prev_plane[c] + prow;
        double d2 = 0, n2 = 0;
        for (std::size_t i = 0; i < nx; ++i) {
          const double d = xc[i] - pc[i];
          d2 += d * d;
          n2 += xc[i] * xc[i];
        }
        sums[12] += d2;
        sums[13] += n2;
      }
      if constexpr (Means) {
        double sx = 0, sb = 0;
        for (std::size_t i = 0; i < nx; ++i) {
          sx += xc[i];
          sb += bc[i];
        }
        sums[c] += sx;
        sums[6 + c] += sb;
      }
      std::copy(bc, bc + nx, yc);
    }
  }
}

template <bool Compare>
void PointwiseMap::pass(const TensorField& in, TensorField& out, std::array<double, 6>* mean_in,
                        std::array<double, 6>* mean_out, double* change2, double* norm2) const {
  const std::size_t ny = shape_.n[1], local_nz = shape_.local_nz(), z0 = shape_.z_begin, px = shape_.padded_x();
  const bool want_means = mean_in || mean_out || Compare;
  // Sums per plane of the whole grid, each filled by the process that holds the plane.
  std::vector<PlaneSums> plane_sums(shape_.n[2], PlaneSums{});
#pragma omp parallel
  {
    std::vector<double> scratch(scratch_doubles());
#pragma omp for schedule(static)
    for (std::size_t k = 0; k < local_nz; ++k) {
      const double* x[6];
      double* y[6];
      for (int c = 0; c < 6; ++c) {
        x[c] = in.component(c) + k * ny * px;
        y[c] = out.component(c) + k * ny * px;
      }
      // Compare: the previous iterate is `out` itself, read before it is overwritten row by row.
      if (want_means)
        plane<Compare, true>(z0 + k, x, y, y, plane_sums[z0 + k], scratch.data());
      else
        plane<false, false>(z0 + k, x, y, nullptr, plane_sums[z0 + k], scratch.data());
    }
  }
  if (!want_means) return;
  processes_->sum(plane_sums.front().data(), plane_sums.size() * plane_sums.front().size());
  const PlaneSums sum = total(plane_sums);
  if constexpr (Compare) {
    *change2 = sum[12];
    *norm2 = sum[13];
  }
  const double inv = 1.0 / static_cast<double>(shape_.voxels());
  for (int c = 0; c < 6; ++c) {
    if (mean_in) (*mean_in)[c] += sum[c] * inv;
    if (mean_out) (*mean_out)[c] += sum[6 + c] * inv;
  }
}

PointwiseMap::PlaneSums PointwiseMap::total(const std::vector<PlaneSums>& planes) {
  PlaneSums sum{};
  for (const auto& p : planes)
    for (int c = 0; c < 14; ++c) sum[c] += p[c];
  return sum;
}

}  // namespace sfrc::fft
