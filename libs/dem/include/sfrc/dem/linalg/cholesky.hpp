#pragma once
// Sparse Cholesky factorisation of a symmetric positive definite BSR-6 matrix by CHOLMOD
// (SuiteSparse, supernodal, fill-reducing ordering by AMD/METIS). CHOLMOD stays private to
// libs/dem; this header does not include it.
#include <cstddef>
#include <memory>

#include "sfrc/dem/linalg/sparse.hpp"

namespace sfrc::dem {

class SparseCholesky {
 public:
  // Factorises A (both triangles stored; the upper one is used). Throws sfrc::Error when A is
  // not positive definite (e.g. a structure free to move).
  explicit SparseCholesky(const BlockMatrix& a);
  // `indefinite`: a simplicial LDL' factorisation without pivoting instead (symmetric
  // indefinite matrices with no zero pivot, e.g. a tangent with softening; throws when a pivot
  // vanishes).
  SparseCholesky(const BlockMatrix& a, bool indefinite);
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;
  // x = A^-1 b for `columns` right-hand sides (column-major, one column after the other; x and
  // b may alias). Several columns at once use the factor's supernodes with BLAS-3.
  void solve(const double* b, double* x, std::size_t columns = 1) const;
  std::size_t factor_bytes() const;   // memory of the factor
  double analyse_seconds() const;
  double factor_seconds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sfrc::dem
