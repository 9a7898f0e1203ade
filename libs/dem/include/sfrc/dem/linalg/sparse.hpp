#pragma once
// Block sparse matrices with 6 x 6 blocks (BSR-6): one block row per particle (ux uy uz rx ry rz)
// or per aggregate of a multigrid level (its six rigid-body modes). Blocks are row-major;
// column indices within a row are sorted. Used by the linear-static and quasi-static solvers.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sfrc::dem {

struct BlockMatrix {
  std::size_t rows = 0, cols = 0;    // in blocks
  std::vector<std::size_t> ptr;      // [rows + 1]
  std::vector<std::uint32_t> col;    // [blocks]
  std::vector<double> val;           // [blocks][36]

  std::size_t blocks() const { return col.size(); }
  double* block(std::size_t k) { return &val[36 * k]; }
  const double* block(std::size_t k) const { return &val[36 * k]; }
  // Index of block (i, j) or SIZE_MAX when absent.
  std::size_t find(std::size_t i, std::size_t j) const;
  // y = A x (x has 6 cols entries, y 6 rows entries).
  void multiply(const double* x, double* y) const;
  // y += A x.
  void multiply_add(const double* x, double* y) const;
  std::size_t bytes() const { return ptr.size() * sizeof(std::size_t) + col.size() * 4 + val.size() * 8; }
};

// Index of the block in column j of row i of a block-row pattern (columns sorted within a row),
// or SIZE_MAX when absent.
std::size_t find_in_row(const std::vector<std::size_t>& ptr, const std::vector<std::uint32_t>& col, std::size_t i,
                        std::size_t j);

// The transpose (blocks transposed too).
BlockMatrix transpose(const BlockMatrix& a);
// C = A B.
BlockMatrix multiply(const BlockMatrix& a, const BlockMatrix& b);

// The pattern of a symmetric matrix whose off-diagonal blocks are the given node pairs
// ([m][2], any order, duplicates allowed), values zero.
BlockMatrix symmetric_pattern(std::size_t n, const std::vector<std::uint32_t>& pairs);

// 6 x 6 dense helpers (row-major).
void mat6_multiply(const double* a, const double* b, double* c);            // c = a b
void mat6_multiply_add(const double* a, const double* b, double* c);        // c += a b
void mat6_transpose_multiply_add(const double* a, const double* b, double* c);  // c += a^T b
// Inverse of a symmetric positive semi-definite 6 x 6 block (pseudo-inverse on null pivots).
void mat6_spd_inverse(const double* a, double* inv);

}  // namespace sfrc::dem
