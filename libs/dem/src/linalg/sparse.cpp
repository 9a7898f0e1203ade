#include "sfrc/dem/linalg/sparse.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace sfrc::dem {

std::size_t find_in_row(const std::vector<std::size_t>& ptr, const std::vector<std::uint32_t>& col, std::size_t i,
                        std::size_t j) {
  const auto b = col.begin() + static_cast<std::ptrdiff_t>(ptr[i]);
  const auto e = col.begin() + static_cast<std::ptrdiff_t>(ptr[i + 1]);
  const auto it = std::lower_bound(b, e, static_cast<std::uint32_t>(j));
  if (it == e || *it != j) return std::numeric_limits<std::size_t>::max();
  return static_cast<std::size_t>(it - col.begin());
}

std::size_t BlockMatrix::find(std::size_t i, std::size_t j) const { return find_in_row(ptr, col, i, j); }

void BlockMatrix::multiply(const double* x, double* y) const {
  std::fill(y, y + 6 * rows, 0.0);
  multiply_add(x, y);
}

void BlockMatrix::multiply_add(const double* x, double* y) const {
  for (std::size_t i = 0; i < rows; ++i) {
    double s[6] = {0, 0, 0, 0, 0, 0};
    for (std::size_t k = ptr[i]; k < ptr[i + 1]; ++k) {
      const double* a = &val[36 * k];
      const double* xj = x + 6 * static_cast<std::size_t>(col[k]);
      for (int r = 0; r < 6; ++r)
        s[r] += a[6 * r] * xj[0] + a[6 * r + 1] * xj[1] + a[6 * r + 2] * xj[2] + a[6 * r + 3] * xj[3] +
                a[6 * r + 4] * xj[4] + a[6 * r + 5] * xj[5];
    }
    for (int r = 0; r < 6; ++r) y[6 * i + r] += s[r];
  }
}

BlockMatrix transpose(const BlockMatrix& a) {
  BlockMatrix t;
  t.rows = a.cols;
  t.cols = a.rows;
  t.ptr.assign(t.rows + 1, 0);
  for (auto c : a.col) ++t.ptr[c + 1];
  for (std::size_t i = 0; i < t.rows; ++i) t.ptr[i + 1] += t.ptr[i];
  t.col.resize(a.blocks());
  t.val.resize(a.val.size());
  std::vector<std::size_t> next(t.ptr.begin(), t.ptr.end() - 1);
  for (std::size_t i = 0; i < a.rows; ++i)
    for (std::size_t k = a.ptr[i]; k < a.ptr[i + 1]; ++k) {
      const std::size_t dst = next[a.col[k]]++;
      t.col[dst] = static_cast<std::uint32_t>(i);
      const double* s = a.block(k);
      double* d = t.block(dst);
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) d[6 * c + r] = s[6 * r + c];
    }
  return t;  // rows visited in order: columns sorted
}

BlockMatrix multiply(const BlockMatrix& a, const BlockMatrix& b) {
  // Symbolic pass (sorted column pattern of each row, exact sizes), then the numeric pass into
  // place: no reallocation of the large value array.
  BlockMatrix c;
  c.rows = a.rows;
  c.cols = b.cols;
  c.ptr.assign(a.rows + 1, 0);
  constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> where(b.cols, none);
  std::vector<std::uint32_t> row_cols;
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < a.rows; ++i) {
      row_cols.clear();
      for (std::size_t k = a.ptr[i]; k < a.ptr[i + 1]; ++k) {
        const std::size_t m = a.col[k];
        for (std::size_t l = b.ptr[m]; l < b.ptr[m + 1]; ++l) {
          const std::uint32_t j = b.col[l];
          if (where[j] == none) {
            where[j] = 0;
            row_cols.push_back(j);
          }
        }
      }
      if (pass == 0) {
        c.ptr[i + 1] = c.ptr[i] + row_cols.size();
        for (auto j : row_cols) where[j] = none;
        continue;
      }
      std::sort(row_cols.begin(), row_cols.end());
      const std::size_t start = c.ptr[i];
      for (std::size_t k = 0; k < row_cols.size(); ++k) {
        c.col[start + k] = row_cols[k];
        where[row_cols[k]] = start + k;
      }
      for (std::size_t k = a.ptr[i]; k < a.ptr[i + 1]; ++k) {
        const std::size_t m = a.col[k];
        for (std::size_t l = b.ptr[m]; l < b.ptr[m + 1]; ++l) mat6_multiply_add(a.block(k), b.block(l), c.block(where[b.col[l]]));
      }
      for (auto j : row_cols) where[j] = none;
    }
    if (pass == 0) {
      c.col.resize(c.ptr[a.rows]);
      c.val.assign(36 * c.ptr[a.rows], 0.0);
    }
  }
  return c;
}

BlockMatrix symmetric_pattern(std::size_t n, const std::vector<std::uint32_t>& pairs) {
  BlockMatrix a;
  a.rows = a.cols = n;
  std::vector<std::size_t> count(n + 1, 1);  // the diagonal
  const std::size_t m = pairs.size() / 2;
  for (std::size_t b = 0; b < m; ++b) {
    ++count[pairs[2 * b]];
    ++count[pairs[2 * b + 1]];
  }
  std::vector<std::size_t> start(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) start[i + 1] = start[i] + count[i];
  std::vector<std::uint32_t> cols(start[n]);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) cols[fill[i]++] = static_cast<std::uint32_t>(i);
  for (std::size_t b = 0; b < m; ++b) {
    const std::uint32_t i = pairs[2 * b], j = pairs[2 * b + 1];
    cols[fill[i]++] = j;
    cols[fill[j]++] = i;
  }
  a.ptr.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    auto b = cols.begin() + static_cast<std::ptrdiff_t>(start[i]);
    auto e = cols.begin() + static_cast<std::ptrdiff_t>(start[i + 1]);
    std::sort(b, e);
    e = std::unique(b, e);
    a.col.insert(a.col.end(), b, e);
    a.ptr[i + 1] = a.col.size();
  }
  a.val.assign(36 * a.col.size(), 0.0);
  return a;
}

void mat6_multiply(const double* a, const double* b, double* c) {
  std::fill(c, c + 36, 0.0);
  mat6_multiply_add(a, b, c);
}

void mat6_multiply_add(const double* a, const double* b, double* c) {
  for (int r = 0; r < 6; ++r)
    for (int k = 0; k < 6; ++k) {
      const double x = a[6 * r + k];
      if (x == 0.0) continue;
      for (int j = 0; j < 6; ++j) c[6 * r + j] += x * b[6 * k + j];
    }
}

void mat6_transpose_multiply_add(const double* a, const double* b, double* c) {
  for (int k = 0; k < 6; ++k)
    for (int r = 0; r < 6; ++r) {
      const double x = a[6 * k + r];
      if (x == 0.0) continue;
      for (int j = 0; j < 6; ++j) c[6 * r + j] += x * b[6 * k + j];
    }
}

void mat6_spd_inverse(const double* a, double* inv) {
  // Symmetric eigen-free approach: LDL^T with pivots below a relative threshold dropped.
  double l[36] = {0}, d[6] = {0};
  double scale = 0;
  for (int i = 0; i < 6; ++i) scale = std::max(scale, std::fabs(a[7 * i]));
  const double tiny = 1e-14 * (scale > 0 ? scale : 1.0);
  for (int j = 0; j < 6; ++j) {
    double s = a[6 * j + j];
    for (int k = 0; k < j; ++k) s -= l[6 * j + k] * l[6 * j + k] * d[k];
    d[j] = s;
    l[6 * j + j] = 1.0;
    for (int i = j + 1; i < 6; ++i) {
      double t = a[6 * i + j];
      for (int k = 0; k < j; ++k) t -= l[6 * i + k] * l[6 * j + k] * d[k];
      l[6 * i + j] = s > tiny ? t / s : 0.0;
    }
  }
  // inv = L^-T D^-1 L^-1, column by column.
  for (int c = 0; c < 6; ++c) {
    double y[6];
    for (int i = 0; i < 6; ++i) {
      double t = i == c ? 1.0 : 0.0;
      for (int k = 0; k < i; ++k) t -= l[6 * i + k] * y[k];
      y[i] = t;
    }
    for (int i = 0; i < 6; ++i) y[i] = d[i] > tiny ? y[i] / d[i] : 0.0;
    for (int i = 5; i >= 0; --i) {
      double t = y[i];
      for (int k = i + 1; k < 6; ++k) t -= l[6 * k + i] * y[k];
      y[i] = t;
    }
    for (int i = 0; i < 6; ++i) inv[6 * i + c] = y[i];
  }
}

}  // namespace sfrc::dem
