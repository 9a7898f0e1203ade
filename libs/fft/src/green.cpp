#include "sfrc/fft/green.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sfrc::fft {

namespace {
constexpr double kSqrt2 = 1.4142135623730951;
// Two doubles in one SSE2 register (GCC/Clang vector extension; x86-64 baseline).
using v2 = double __attribute__((vector_size(16)));
constexpr double kInvSqrt2 = 0.7071067811865476;

// Signed frequency of index k on an axis of n points.
inline long signed_frequency(std::size_t k, std::size_t n) {
  return k <= n / 2 ? static_cast<long>(k) : static_cast<long>(k) - static_cast<long>(n);
}
}  // namespace

Projector::Projector(const GridShape& shape, const std::array<double, 3>& h, GreenOperator kind,
                     const parallel::Processes& processes)
    : shape_(shape), kind_(kind), processes_(&processes) {
  for (int a = 0; a < 3; ++a) {
    const std::size_t n = shape.n[a];
    const std::size_t count = a == 0 ? shape.complex_x() : n;
    sine_[a].resize(count);
    cosine_[a].resize(count);
    for (std::size_t k = 0; k < count; ++k) {
      const long m = signed_frequency(k, n);
      if (kind == GreenOperator::continuous) {
        const bool nyquist = n % 2 == 0 && k == n / 2;
        sine_[a][k] = nyquist ? 0.0 : static_cast<double>(m) / (static_cast<double>(n) * h[a]);
        cosine_[a][k] = 1.0;
      } else {
        const double t = M_PI * static_cast<double>(m) / static_cast<double>(n);
        sine_[a][k] = 2.0 / h[a] * std::sin(t);
        cosine_[a][k] = std::cos(t);
      }
    }
  }
}

inline bool Projector::direction(std::size_t kx, std::size_t ky, std::size_t kz, double n[3]) const {
  const double sx = sine_[0][kx], sy = sine_[1][ky], sz = sine_[2][kz];
  const double cx = cosine_[0][kx], cy = cosine_[1][ky], cz = cosine_[2][kz];
  n[0] = sx * cy * cz;
  n[1] = cx * sy * cz;
  n[2] = cx * cy * sz;
  const double norm2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  if (!(norm2 > 0)) return false;
  const double inv = 1.0 / std::sqrt(norm2);
  n[0] *= inv;
  n[1] *= inv;
  n[2] *= inv;
  return true;
}

void Projector::combine_run(std::size_t ky, std::size_t kz, std::size_t kx0, std::size_t count, double* const x[6],
                            double sa, double sb) const {
  // P has real coefficients: it acts on the real and the imaginary parts separately, so the
  // spectrum is processed as interleaved doubles (re, im), two real tensors per frequency.
  // Directions of a chunk of frequencies first: the square roots then pipeline (and vectorise)
  // instead of sitting on the critical path of every frequency.
  constexpr std::size_t kChunk = 64;
  double d0[kChunk], d1[kChunk], d2[kChunk];
  const double sy = sine_[1][ky], cy = cosine_[1][ky], sz = sine_[2][kz], cz = cosine_[2][kz];
  for (std::size_t first = 0; first < count; first += kChunk) {
    const std::size_t len = std::min(kChunk, count - first);
    for (std::size_t j = 0; j < len; ++j) {
      const std::size_t kx = kx0 + first + j;
      const double n0 = sine_[0][kx] * cy * cz, n1 = cosine_[0][kx] * sy * cz, n2 = cosine_[0][kx] * cy * sz;
      const double norm2 = n0 * n0 + n1 * n1 + n2 * n2;
      // No direction (Nyquist planes): P = 0 there, and n = 0 gives exactly that.
      const double inv = norm2 > 0 ? 1.0 / std::sqrt(norm2 > 0 ? norm2 : 1.0) : 0.0;
      d0[j] = n0 * inv;
      d1[j] = n1 * inv;
      d2[j] = n2 * inv;
    }
    const std::size_t skip = (kx0 + first == 0 && ky == 0 && kz == 0) ? 1 : 0;  // zero frequency: the caller's
    for (std::size_t j = skip; j < len; ++j) {
      const double n0 = d0[j], n1 = d1[j], n2 = d2[j];
      const std::size_t i = first + j;
      // (re, im) of each component as one SSE2 vector: the same real map on both parts.
      v2 t[6];
      for (int c = 0; c < 6; ++c) __builtin_memcpy(&t[c], x[c] + 2 * i, sizeof(v2));
      const v2 t12 = t[3] * kInvSqrt2, t02 = t[4] * kInvSqrt2, t01 = t[5] * kInvSqrt2;
      const v2 v0 = t[0] * n0 + t01 * n1 + t02 * n2;
      const v2 v1 = t01 * n0 + t[1] * n1 + t12 * n2;
      const v2 v2_ = t02 * n0 + t12 * n1 + t[2] * n2;
      const v2 s = n0 * v0 + n1 * v1 + n2 * v2_;
      v2 y[6];
      y[0] = sa * t[0] + sb * (2.0 * n0 * v0 - n0 * n0 * s);
      y[1] = sa * t[1] + sb * (2.0 * n1 * v1 - n1 * n1 * s);
      y[2] = sa * t[2] + sb * (2.0 * n2 * v2_ - n2 * n2 * s);
      y[3] = sa * t[3] + sb * kSqrt2 * ((n1 * v2_ + n2 * v1) - n1 * n2 * s);
      y[4] = sa * t[4] + sb * kSqrt2 * ((n0 * v2_ + n2 * v0) - n0 * n2 * s);
      y[5] = sa * t[5] + sb * kSqrt2 * ((n0 * v1 + n1 * v0) - n0 * n1 * s);
      for (int c = 0; c < 6; ++c) __builtin_memcpy(x[c] + 2 * i, &y[c], sizeof(v2));
    }
  }
}

void Projector::combine(TensorField& f, double scale, double a, double b) const {
  const std::size_t nx = shape_.complex_x(), rows = shape_.spectral_rows(), columns = shape_.spectral_columns();
#pragma omp parallel for schedule(static)
  for (std::size_t row = 0; row < rows; ++row)
    for (std::size_t column = 0; column < columns; ++column) {
      double* x[6];
      for (int c = 0; c < 6; ++c) x[c] = f.component(c) + 2 * (row * columns + column) * nx;
      combine_run(shape_.run_ky(row, column), shape_.run_kz(row, column), 0, nx, x, scale * a, scale * b);
    }
}

void Projector::combine_block(std::size_t ky, std::size_t kx0, std::size_t count, std::complex<double>* const block[6],
                              double scale, double a, double b) const {
  for (std::size_t kz = 0; kz < shape_.n[2]; ++kz) {
    double* x[6];
    for (int c = 0; c < 6; ++c) x[c] = reinterpret_cast<double*>(block[c] + kz * count);
    combine_run(ky, kz, kx0, count, x, scale * a, scale * b);
  }
}

double Projector::equilibrium_residual(TensorField& f) const {
  const std::size_t nx = shape_.complex_x(), nxr = shape_.n[0];
  const std::size_t rows = shape_.spectral_rows(), columns = shape_.spectral_columns(), all = shape_.global_rows();
  std::complex<double>* x[6];
  for (int c = 0; c < 6; ++c) x[c] = f.spectrum(c);
  // Sums per spectral row of the whole grid (the total depends neither on threads nor on
  // processes), then |sigma_hat(0)|^2 from the process that holds it.
  std::vector<double> plane(all + 1, 0.0);
#pragma omp parallel for schedule(static)
  for (std::size_t row = 0; row < rows; ++row) {
    double sum = 0;
    for (std::size_t column = 0; column < columns; ++column)
      for (std::size_t kx = 0; kx < nx; ++kx) {
        const std::size_t ky = shape_.run_ky(row, column), kz = shape_.run_kz(row, column);
        const std::size_t i = (row * columns + column) * nx + kx;
        double n[3];
        if ((kz == 0 && ky == 0 && kx == 0) || !direction(kx, ky, kz, n)) continue;
        const std::complex<double> t00 = x[0][i], t11 = x[1][i], t22 = x[2][i];
        const std::complex<double> t12 = x[3][i] * kInvSqrt2, t02 = x[4][i] * kInvSqrt2, t01 = x[5][i] * kInvSqrt2;
        const std::complex<double> v0 = t00 * n[0] + t01 * n[1] + t02 * n[2];
        const std::complex<double> v1 = t01 * n[0] + t11 * n[1] + t12 * n[2];
        const std::complex<double> v2 = t02 * n[0] + t12 * n[1] + t22 * n[2];
        // Hermitian symmetry: interior x frequencies stand for two.
        const double w = (kx == 0 || (nxr % 2 == 0 && kx == nxr / 2)) ? 1.0 : 2.0;
        sum += w * (std::norm(v0) + std::norm(v1) + std::norm(v2));
      }
    plane[shape_.global_row(row)] = sum;
  }
  if (shape_.holds_zero_frequency())
    for (int c = 0; c < 6; ++c) plane[all] += std::norm(x[c][0]);
  processes_->sum(plane.data(), plane.size());
  double total = 0;
  for (std::size_t r = 0; r < all; ++r) total += plane[r];
  const double mean2 = plane[all];
  if (!(mean2 > 0)) return total > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  return std::sqrt(total / mean2);
}

}  // namespace sfrc::fft
