#include "sfrc/dem/linalg/cholesky.hpp"

#include <cholmod.h>
#include <dlfcn.h>

#include <chrono>
#include <cstring>
#include <string>

#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"

namespace sfrc::dem {

namespace {

// OpenBLAS's threads spin (sched_yield) between the many small dense calls of a supernodal
// factorisation and, worse, of each solve: on the quasi-static ELS more than half of the CPU
// time went there (perf), and the solver's jobs run side by side anyway. One BLAS
// thread, set once, when the BLAS behind CHOLMOD is OpenBLAS (looked up at run time).
void single_threaded_blas() {
  static const bool once = [] {
    using SetThreads = void (*)(int);
    if (auto* set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(1);
    return true;
  }();
  (void)once;
}

}  // namespace

struct SparseCholesky::Impl {
  cholmod_common common;
  cholmod_factor* factor = nullptr;
  std::size_t n = 0;
  double t_analyse = 0, t_factor = 0;
  Impl() {
    single_threaded_blas();
    cholmod_l_start(&common);
  }
  ~Impl() {
    if (factor) cholmod_l_free_factor(&factor, &common);
    cholmod_l_finish(&common);
  }
};

SparseCholesky::SparseCholesky(const BlockMatrix& a) : SparseCholesky(a, false) {}

SparseCholesky::SparseCholesky(const BlockMatrix& a, bool indefinite) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.common.print = 0;
  m.common.supernodal = indefinite ? CHOLMOD_SIMPLICIAL : CHOLMOD_SUPERNODAL;
  m.common.final_ll = indefinite ? 0 : 1;
  // One ordering (CHOLMOD's default tries several): nested dissection by METIS, the best of
  // them on 3D lattices here.
  m.common.nmethods = 1;
  m.common.method[0].ordering = CHOLMOD_METIS;
  m.common.postorder = 1;
  const std::size_t n = 6 * a.rows;
  m.n = n;
  // Upper triangle in compressed columns: column c holds rows r <= c. Scalar column c of block
  // column J gets, from every block (I, J) with I <= J, the entries of that block's column.
  // A symmetric matrix: the upper part of block column J equals the transpose of block row J's
  // lower part, so walk block rows: row r of block row I, columns c >= r.
  std::size_t nnz = 0;
  for (std::size_t i = 0; i < a.rows; ++i)
    for (std::size_t k = a.ptr[i]; k < a.ptr[i + 1]; ++k) {
      if (a.col[k] > i) nnz += 36;
      else if (a.col[k] == i) nnz += 21;
    }
  // Build the transpose view: upper triangle of column c = lower triangle of row c (symmetry).
  cholmod_sparse* s = cholmod_l_allocate_sparse(n, n, nnz, 1, 1, 1, CHOLMOD_REAL, &m.common);
  auto* cp = static_cast<SuiteSparse_long*>(s->p);
  auto* ri = static_cast<SuiteSparse_long*>(s->i);
  auto* vx = static_cast<double*>(s->x);
  std::size_t pos = 0;
  for (std::size_t I = 0; I < a.rows; ++I) {
    // Column c = 6 I + cc of the upper triangle: entries (r, c), r <= c, are A(c, r) for r <= c,
    // i.e. block row I, blocks with column J <= I, scalar column of those blocks.
    for (int cc = 0; cc < 6; ++cc) {
      cp[6 * I + cc] = static_cast<SuiteSparse_long>(pos);
      for (std::size_t k = a.ptr[I]; k < a.ptr[I + 1]; ++k) {
        const std::size_t J = a.col[k];
        if (J > I) break;
        const double* b = a.block(k);
        const int last = J == I ? cc : 5;
        for (int rr = 0; rr <= last; ++rr) {
          ri[pos] = static_cast<SuiteSparse_long>(6 * J + rr);
          vx[pos] = b[6 * cc + rr];  // A(6I+cc, 6J+rr) = A(6J+rr, 6I+cc)
          ++pos;
        }
      }
    }
  }
  cp[n] = static_cast<SuiteSparse_long>(pos);
  s->nzmax = pos;
  const auto t0 = std::chrono::steady_clock::now();
  m.factor = cholmod_l_analyze(s, &m.common);
  const auto t1 = std::chrono::steady_clock::now();
  const int ok = m.factor ? cholmod_l_factorize(s, m.factor, &m.common) : 0;
  const auto t2 = std::chrono::steady_clock::now();
  m.t_analyse = std::chrono::duration<double>(t1 - t0).count();
  m.t_factor = std::chrono::duration<double>(t2 - t1).count();
  spdlog::debug("CHOLMOD: {} rows, analyse {:.3f} s, factorise {:.3f} s", n, m.t_analyse, m.t_factor);
  cholmod_l_free_sparse(&s, &m.common);
  if (indefinite && m.factor && ok && m.common.status == CHOLMOD_OK) {
    // LDL': no pivot may vanish (CHOLMOD reports only what it cannot factorise).
    const double r = cholmod_l_rcond(m.factor, &m.common);
    if (!(r > 1e-14))
      throw Error("the tangent stiffness matrix is singular (LDL' reciprocal condition " + std::to_string(r) + ")");
    return;
  }
  if (!m.factor || !ok || m.common.status == CHOLMOD_NOT_POSDEF || m.common.status < 0)
    throw Error(ErrorContext{"", "boundary", "",
                             "enough prescribed degrees of freedom to hold the structure (no rigid-body motion)"},
                "the stiffness matrix is not positive definite (CHOLMOD status " + std::to_string(m.common.status) +
                    "): part of the structure is free to move");
}

SparseCholesky::~SparseCholesky() = default;

void SparseCholesky::solve(const double* b, double* x, std::size_t columns) const {
  Impl& m = *impl_;
  cholmod_dense* rhs = cholmod_l_allocate_dense(m.n, columns, m.n, CHOLMOD_REAL, &m.common);
  std::memcpy(rhs->x, b, m.n * columns * sizeof(double));
  cholmod_dense* sol = cholmod_l_solve(CHOLMOD_A, m.factor, rhs, &m.common);
  std::memcpy(x, sol->x, m.n * columns * sizeof(double));
  cholmod_l_free_dense(&sol, &m.common);
  cholmod_l_free_dense(&rhs, &m.common);
}

std::size_t SparseCholesky::factor_bytes() const {
  const cholmod_factor* f = impl_->factor;
  return f ? static_cast<std::size_t>(f->xsize) * sizeof(double) + static_cast<std::size_t>(f->ssize) * sizeof(SuiteSparse_long)
           : 0;
}
double SparseCholesky::analyse_seconds() const { return impl_->t_analyse; }
double SparseCholesky::factor_seconds() const { return impl_->t_factor; }

}  // namespace sfrc::dem
