#include "sfrc/dem/linalg/float_blocks.hpp"

#include <algorithm>

namespace sfrc::dem {
namespace {

// y += A x for one 6 x 6 float block.
inline void block_multiply_add(const float* a, const double* x, double* y) {
  for (int r = 0; r < 6; ++r) {
    const float* ar = a + 6 * r;
    y[r] += double(ar[0]) * x[0] + double(ar[1]) * x[1] + double(ar[2]) * x[2] + double(ar[3]) * x[3] +
            double(ar[4]) * x[4] + double(ar[5]) * x[5];
  }
}

// y += A^T x for one 6 x 6 float block.
inline void block_transpose_multiply_add(const float* a, const double* x, double* y) {
  for (int r = 0; r < 6; ++r) {
    const double xr = x[r];
    const float* ar = a + 6 * r;
    for (int c = 0; c < 6; ++c) y[c] += double(ar[c]) * xr;
  }
}

}  // namespace

void FloatBlockMatrix::multiply_add(const double* x, double* y) const {
  for (std::size_t i = 0; i < rows; ++i) {
    double s[6] = {0, 0, 0, 0, 0, 0};
    for (std::size_t k = ptr[i]; k < ptr[i + 1]; ++k) block_multiply_add(&val[36 * k], x + 6 * std::size_t(col[k]), s);
    for (int r = 0; r < 6; ++r) y[6 * i + r] += s[r];
  }
}

void FloatBlockMatrix::transpose_multiply(const double* x, double* y) const {
  std::fill(y, y + 6 * cols, 0.0);
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t k = ptr[i]; k < ptr[i + 1]; ++k)
      block_transpose_multiply_add(&val[36 * k], x + 6 * i, y + 6 * std::size_t(col[k]));
}

std::size_t SymmetricBlockMatrix::find(std::size_t i, std::size_t j) const { return find_in_row(ptr, col, i, j); }

void SymmetricBlockMatrix::multiply(const double* x, double* y) const {
  std::fill(y, y + 6 * rows, 0.0);
  for (std::size_t i = 0; i < rows; ++i) {
    double s[6] = {0, 0, 0, 0, 0, 0};
    block_multiply_add(&diagonal[36 * i], x + 6 * i, s);
    for (std::size_t k = ptr[i]; k < ptr[i + 1]; ++k) {
      const std::size_t j = col[k];
      block_multiply_add(&val[36 * k], x + 6 * j, s);
      block_transpose_multiply_add(&val[36 * k], x + 6 * i, y + 6 * j);
    }
    for (int r = 0; r < 6; ++r) y[6 * i + r] += s[r];
  }
}

BlockMatrix SymmetricBlockMatrix::full() const {
  std::vector<std::uint32_t> pairs;
  pairs.reserve(2 * blocks());
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t k = ptr[i]; k < ptr[i + 1]; ++k) pairs.insert(pairs.end(), {std::uint32_t(i), col[k]});
  BlockMatrix a = symmetric_pattern(rows, pairs);
  for (std::size_t i = 0; i < rows; ++i) {
    std::copy(&diagonal[36 * i], &diagonal[36 * i] + 36, a.block(a.find(i, i)));
    for (std::size_t k = ptr[i]; k < ptr[i + 1]; ++k) {
      const std::size_t j = col[k];
      double* upper = a.block(a.find(i, j));
      double* lower = a.block(a.find(j, i));
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) {
          upper[6 * r + c] = val[36 * k + 6 * r + c];
          lower[6 * c + r] = val[36 * k + 6 * r + c];
        }
    }
  }
  return a;
}

}  // namespace sfrc::dem
