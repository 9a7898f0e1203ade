#pragma once
// Smoothed-aggregation algebraic multigrid for the 6-DOF bonded lattice (Vanek, Mandel, Brezina
// 1996): aggregates of strongly connected particles, a tentative prolongator from the six
// rigid-body modes of each aggregate (orthonormalised; the coarse level inherits six modes per
// aggregate, so every level is again BSR-6), smoothed by one damped block-Jacobi step; damped
// block-Jacobi smoothing, V-cycles, and a CHOLMOD factorisation on the coarsest level. Used as
// the preconditioner of conjugate gradients: the iteration count stays about constant with the
// size and slenderness of the specimen (docs/benchmarks.md).
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "sfrc/dem/linalg/sparse.hpp"

namespace sfrc::dem {

class SparseCholesky;

struct AmgSettings {
  double strength = 0.0;        // drop connections with |A_ij| < strength sqrt(|A_ii| |A_jj|) (Frobenius)
  int pre_smooth = 2, post_smooth = 2;
  std::size_t coarse_size = 1500;  // direct solve below this many block rows
  int max_levels = 12;
};

struct AmgLevelInfo {
  std::size_t rows = 0, blocks = 0;
  double smoother_weight = 0;
};

class Amg {
 public:
  // a: symmetric positive definite (Dirichlet DOFs as identity rows and columns); modes: the
  // near-null space, [6 rows][6] (six vectors interleaved per scalar row); active[i] = 0 for a
  // block row whose six DOFs are all prescribed (kept out of the aggregates).
  Amg(const BlockMatrix& a, const std::vector<double>& modes, const std::vector<std::uint8_t>& active,
      const AmgSettings& settings);
  ~Amg();
  // z = M^-1 r: one V-cycle from a zero initial guess.
  void apply(const double* r, double* z) const;
  const std::vector<AmgLevelInfo>& levels() const { return info_; }
  std::size_t bytes() const;
  double setup_seconds() const { return setup_seconds_; }

 private:
  struct Level {
    BlockMatrix A, P, R;
    std::vector<double> dinv;  // [rows][36] block-diagonal inverse
    double omega = 0;
    mutable std::vector<double> x, b, r;
  };
  void cycle(std::size_t l) const;
  std::vector<Level> levels_;
  std::unique_ptr<SparseCholesky> coarse_;
  std::vector<AmgLevelInfo> info_;
  double setup_seconds_ = 0;
  int pre_ = 2, post_ = 2;
};

// Preconditioned conjugate gradients on A x = b from the given x. Stops when ||b - A x|| <=
// tolerance ||b|| and, when `balance` is given, balance(x) <= balance_tolerance too (both
// checked every `check_every` iterations once the residual criterion holds).
struct CgReport {
  int iterations = 0;
  double residual = 0;  // ||b - A x|| / ||b||
  double balance = 0;   // last value of balance(x)
  bool converged = false;
  std::vector<double> history;  // relative residual per iteration
};
// The same with the operator as a product y = A x on `size` unknowns.
CgReport conjugate_gradients(const std::function<void(const double*, double*)>& product, std::size_t size,
                             const double* b, double* x,
                             const std::function<void(const double*, double*)>& preconditioner, double tolerance,
                             int max_iterations, const std::function<double(const double*)>& balance = {},
                             double balance_tolerance = 0, int check_every = 1);
CgReport conjugate_gradients(const BlockMatrix& a, const double* b, double* x,
                             const std::function<void(const double*, double*)>& preconditioner, double tolerance,
                             int max_iterations, const std::function<double(const double*)>& balance = {},
                             double balance_tolerance = 0, int check_every = 1);

}  // namespace sfrc::dem
