#pragma once
// Single-precision BSR-6 storage for the multigrid hierarchy (amg.hpp). The hierarchy only
// preconditions conjugate gradients run in double precision, so its matrices are kept in float
// (half the bytes; AMGCL's mixed-precision results, Demidov 2019) and applied in double: each
// block is widened as it is read. A symmetric level keeps its diagonal blocks and the strict
// upper triangle only (half again).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sfrc/dem/linalg/sparse.hpp"

namespace sfrc::dem {

// A rectangular block matrix with float blocks: the prolongator P (fine rows, coarse columns).
struct FloatBlockMatrix {
  std::size_t rows = 0, cols = 0;  // in blocks
  std::vector<std::size_t> ptr;    // [rows + 1]
  std::vector<std::uint32_t> col;  // [blocks], sorted within a row
  std::vector<float> val;          // [blocks][36], row-major

  std::size_t blocks() const { return col.size(); }
  // y += A x (x has 6 cols entries, y 6 rows entries): the prolongation.
  void multiply_add(const double* x, double* y) const;
  // y = A^T x (x has 6 rows entries, y 6 cols entries): the restriction, without storing A^T.
  void transpose_multiply(const double* x, double* y) const;
  std::size_t bytes() const { return ptr.size() * sizeof(std::size_t) + col.size() * 4 + val.size() * 4; }
};

// A symmetric block matrix: its diagonal blocks and the strict upper triangle (row i, columns
// j > i); the lower triangle is the transpose.
struct SymmetricBlockMatrix {
  std::size_t rows = 0;            // in blocks
  std::vector<float> diagonal;     // [rows][36]
  std::vector<std::size_t> ptr;    // [rows + 1]
  std::vector<std::uint32_t> col;  // [blocks], each > its row, sorted
  std::vector<float> val;          // [blocks][36], row-major

  std::size_t blocks() const { return col.size(); }
  // Index of the upper block (i, j), i < j, or SIZE_MAX when absent.
  std::size_t find(std::size_t i, std::size_t j) const;
  // y = A x, both triangles.
  void multiply(const double* x, double* y) const;
  // Both triangles in double (the coarsest level's factorisation).
  BlockMatrix full() const;
  std::size_t bytes() const {
    return diagonal.size() * 4 + ptr.size() * sizeof(std::size_t) + col.size() * 4 + val.size() * 4;
  }
};

}  // namespace sfrc::dem
