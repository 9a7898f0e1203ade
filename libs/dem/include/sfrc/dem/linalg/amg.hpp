#pragma once
// Smoothed-aggregation algebraic multigrid for the 6-DOF bonded lattice (Vanek, Mandel, Brezina
// 1996): aggregates of strongly connected particles, a tentative prolongator from the six
// rigid-body modes of each aggregate (orthonormalised; the coarse level inherits six modes per
// aggregate, so every level is again BSR-6), smoothed by one damped block-Jacobi step; damped
// block-Jacobi smoothing, V-cycles, and a CHOLMOD factorisation on the coarsest level. Used as
// the preconditioner of conjugate gradients: the iteration count stays about constant with the
// size and slenderness of the specimen (docs/benchmarks.md).
//
// Memory: the finest operator is read, never stored: its diagonal blocks, a stream of its
// off-diagonal blocks (the bonds' elements, or an assembled matrix's) for the set-up, and its
// product for the cycles (matrix-free from the bonds). The hierarchy below is single precision
// (float_blocks.hpp): the prolongators (no restriction is stored: R = P^T is applied as such)
// and the coarse operators, symmetric, upper triangle only. The Galerkin product P^T A P is
// accumulated block by block from the stream, so no fine-level product A P is formed.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "sfrc/dem/linalg/float_blocks.hpp"
#include "sfrc/dem/linalg/sparse.hpp"

namespace sfrc::dem {

class SparseCholesky;

struct AmgSettings {
  double strength = 0.0;        // drop connections with |A_ij| < strength sqrt(|A_ii| |A_jj|) (Frobenius)
  int pre_smooth = 2, post_smooth = 2;
  std::size_t coarse_size = 1500;  // direct solve below this many block rows
  int max_levels = 12;
  // The finest level's smoothed prolongator applied as (I - omega D^-1 A) Pt, one more product
  // of the fine operator per transfer, instead of stored: the largest part of the hierarchy
  // (about 4 blocks per fine row) traded for two products per cycle.
  bool implicit_prolongator = false;
};

struct AmgLevelInfo {
  std::size_t rows = 0, blocks = 0;    // blocks: of both triangles, the diagonal included
  std::size_t prolongator_blocks = 0;  // P's blocks from this level to the next (0 on the coarsest)
  double smoother_weight = 0;
};

// Bytes of the hierarchy by part.
struct AmgBytes {
  std::size_t prolongators = 0, coarse_operators = 0, smoothers = 0, vectors = 0, coarsest_factor = 0;
  std::size_t total() const { return prolongators + coarse_operators + smoothers + vectors + coarsest_factor; }
};

// Receives one off-diagonal block A_ij (6 x 6, row-major) of a symmetric operator.
using BlockSink = std::function<void(std::uint32_t i, std::uint32_t j, const double* block)>;

// A symmetric positive definite operator as the multigrid set-up reads it (Dirichlet DOFs as
// identity rows and columns).
struct AmgOperator {
  std::size_t rows = 0;         // block rows
  std::vector<float> diagonal;  // [rows][36] the diagonal blocks (single precision, as the hierarchy)
  // Calls the sink with every off-diagonal block A_ij (i != j) once, A_ji = A_ij^T implied;
  // blocks given more than once for a pair add. Called a few times during the set-up.
  std::function<void(const BlockSink&)> for_each_off_diagonal;
  std::function<void(const double*, double*)> product;  // y = A x
  // Called when the set-up has made its last product with this operator (optional): the
  // product's scratch can go before the hierarchy is built.
  std::function<void()> release_scratch;
};

// An assembled matrix (both triangles) as an operator; `a` must outlive the operator.
AmgOperator assembled_operator(const BlockMatrix& a);

class Amg {
 public:
  // modes: the near-null space, [6 rows][6] (six vectors interleaved per scalar row);
  // active[i] = 0 for a block row whose six DOFs are all prescribed (kept out of the aggregates).
  // The finest level's product is kept (and whatever it refers to must outlive the Amg).
  Amg(AmgOperator fine, std::vector<double> modes, const std::vector<std::uint8_t>& active,
      const AmgSettings& settings);
  // The same for an assembled matrix, which must outlive the Amg.
  Amg(const BlockMatrix& a, const std::vector<double>& modes, const std::vector<std::uint8_t>& active,
      const AmgSettings& settings);
  ~Amg();
  // z = M^-1 r: one V-cycle from a zero initial guess.
  void apply(const double* r, double* z) const;
  const std::vector<AmgLevelInfo>& levels() const { return info_; }
  AmgBytes bytes_by_part() const;
  std::size_t bytes() const { return bytes_by_part().total(); }
  double setup_seconds() const { return setup_seconds_; }

 private:
  struct Level {
    std::size_t rows = 0;
    SymmetricBlockMatrix A;   // levels below the finest (the finest's product is fine_product_)
    FloatBlockMatrix P;       // to the next level (empty on the coarsest); the tentative one when implicit
    bool implicit = false;    // P = (I - omega D^-1 A) Pt applied, not stored
    std::vector<float> dinv;  // [rows][36] block-diagonal inverse
    double omega = 0;
    mutable std::vector<double> x, b, r;  // x and b: the caller's on the finest level
    mutable std::vector<double> t;        // scratch of the implicit transfers
  };
  void restrict_residual(std::size_t l, double* r, double* coarse_b) const;
  void prolong_add(std::size_t l, const double* coarse_x, double* x) const;
  void product(std::size_t l, const double* x, double* y) const;
  void cycle(std::size_t l, const double* b, double* x) const;
  std::function<void(const double*, double*)> fine_product_;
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
// The same with the operator as a product y = A x on `size` unknowns; `on_iteration` (optional)
// hears each iteration's number and relative residual (progress of long solves).
CgReport conjugate_gradients(const std::function<void(const double*, double*)>& product, std::size_t size,
                             const double* b, double* x,
                             const std::function<void(const double*, double*)>& preconditioner, double tolerance,
                             int max_iterations, const std::function<double(const double*)>& balance = {},
                             double balance_tolerance = 0, int check_every = 1,
                             const std::function<void(int, double)>& on_iteration = {});
CgReport conjugate_gradients(const BlockMatrix& a, const double* b, double* x,
                             const std::function<void(const double*, double*)>& preconditioner, double tolerance,
                             int max_iterations, const std::function<double(const double*)>& balance = {},
                             double balance_tolerance = 0, int check_every = 1);

}  // namespace sfrc::dem
