// The multigrid hierarchy's storage and the matrix-free linear system: the half-precision
// blocks apply as the matrices they store, and a matrix-free solve is the assembled one's and
// the factor's. GMRES on indefinite and unsymmetric systems.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "dem_test_util.hpp"
#include "sfrc/core/rng.hpp"
#include "sfrc/dem/linalg/float_blocks.hpp"
#include "sfrc/dem/linalg/gmres.hpp"
#include "sfrc/dem/linalg/petsc_gamg.hpp"
#include "sfrc/dem/solvers/linear_static.hpp"

using namespace sfrc;
using namespace sfrc::dem;
using namespace sfrc::dem::test;

namespace {

constexpr double kR = 0.5e-3;

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

std::vector<double> random_vector(std::size_t size, Rng& rng) {
  std::vector<double> v(size);
  for (double& x : v) x = rng.uniform(-1, 1);
  return v;
}

void fill_random(std::vector<float>& v, Rng& rng) {
  for (float& x : v) x = static_cast<float>(rng.uniform(-1, 1));
}

}  // namespace

TEST(SymmetricBlockMatrix, ProductIsTheProductOfBothTriangles) {
  Rng rng(11);
  SymmetricBlockMatrix s;
  s.rows = 5;
  s.diagonal.resize(36 * s.rows);
  fill_random(s.diagonal, rng);
  for (std::size_t i = 0; i < s.rows; ++i)  // symmetric diagonal blocks
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < r; ++c) s.diagonal[36 * i + 6 * r + c] = s.diagonal[36 * i + 6 * c + r];
  s.ptr = {0, 2, 3, 4, 4, 4};
  s.col = {1, 4, 3, 4};  // (0,1) (0,4) (1,3) (2,4)
  s.val.resize(36 * s.col.size());
  fill_random(s.val, rng);
  const BlockMatrix full = s.full();
  for (std::size_t i = 0; i < s.rows; ++i)
    for (std::size_t k = full.ptr[i]; k < full.ptr[i + 1]; ++k) {
      const std::size_t j = full.col[k], t = full.find(j, i);
      ASSERT_NE(t, std::numeric_limits<std::size_t>::max());
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) EXPECT_EQ(full.block(k)[6 * r + c], full.block(t)[6 * c + r]);
    }
  const std::vector<double> x = random_vector(6 * s.rows, rng);
  std::vector<double> y(6 * s.rows), want(6 * s.rows);
  s.multiply(x.data(), y.data());
  full.multiply(x.data(), want.data());
  EXPECT_LT(max_difference(y, want), 1e-13);
  EXPECT_EQ(full.blocks(), s.rows + 2 * s.blocks());
}

TEST(FloatBlockMatrix, RestrictionIsTheTransposeOfTheProlongation) {
  Rng rng(12);
  FloatBlockMatrix p;
  p.rows = 7;
  p.cols = 3;
  p.ptr = {0, 1, 3, 4, 4, 6, 7, 9};
  p.col = {0, 0, 2, 1, 1, 2, 0, 0, 1};
  p.val.resize(36 * p.col.size());
  fill_random(p.val, rng);
  const std::vector<double> coarse = random_vector(6 * p.cols, rng), fine = random_vector(6 * p.rows, rng);
  std::vector<double> prolonged(6 * p.rows, 0.0), restricted(6 * p.cols);
  p.multiply_add(coarse.data(), prolonged.data());
  p.transpose_multiply(fine.data(), restricted.data());
  EXPECT_NEAR(dot(fine, prolonged), dot(restricted, coarse), 1e-13 * std::sqrt(dot(fine, fine) * dot(coarse, coarse)));
}

namespace {

struct SolveCase {
  double volumetric;  // b of the volumetric term (0: off)
  const char* name;
};

}  // namespace

// PETSc's GAMG under our conjugate gradients: the factor's solution of the pulled block (a
// configuration away from the reference one), the same bits twice, and multigrid's iteration
// count, far below block Jacobi's.
TEST(PetscGamg, SolvesThePulledLatticeAsTheFactorDeterministically) {
  if (!petsc_built()) GTEST_SKIP() << "a build without PETSc";
  const Model m = turned_block(kR, BeamLaw{10e9, 0.5, 0.3});
  using Method = LinearSettings::Method;
  using Operator = LinearSettings::Operator;
  const LinearSolution direct = solve_pulled_block(m, kR, Method::direct, Operator::assembled);
  const LinearSolution gamg = solve_pulled_block(m, kR, Method::petsc, Operator::automatic);
  const LinearSolution again = solve_pulled_block(m, kR, Method::petsc, Operator::automatic);
  const LinearSolution jacobi = solve_pulled_block(m, kR, Method::jacobi, Operator::assembled);
  EXPECT_EQ(gamg.report.method, "petsc");
  EXPECT_EQ(gamg.report.stiffness, "assembled");
  EXPECT_LT(max_difference(gamg.u, direct.u), 1e-6 * max_abs(direct.u));
  EXPECT_LT(max_difference(gamg.theta, direct.theta), 1e-6 * max_abs(direct.theta));
  EXPECT_LT(max_difference(gamg.reactions, direct.reactions), 1e-6 * max_abs(direct.reactions));
  EXPECT_EQ(gamg.u, again.u);
  EXPECT_EQ(gamg.report.iterations, again.report.iterations);
  EXPECT_LT(2 * gamg.report.iterations, jacobi.report.iterations);
}

class MatrixFreeSystem : public testing::TestWithParam<SolveCase> {};

TEST_P(MatrixFreeSystem, SolvesAsTheAssembledSystemAndTheFactor) {
  BeamLaw law{10e9, 0.5, 0.3};
  law.volumetric = GetParam().volumetric;
  const Model m = turned_block(kR, law);
  using Method = LinearSettings::Method;
  using Operator = LinearSettings::Operator;
  const LinearSolution direct = solve_pulled_block(m, kR, Method::direct, Operator::assembled);
  const LinearSolution assembled = solve_pulled_block(m, kR, Method::amg, Operator::assembled);
  const LinearSolution free = solve_pulled_block(m, kR, Method::amg, Operator::matrix_free);
  const LinearSolution jacobi = solve_pulled_block(m, kR, Method::jacobi, Operator::matrix_free);
  const LinearSolution implicit = solve_pulled_block(m, kR, Method::amg, Operator::matrix_free, true);
  EXPECT_EQ(free.report.stiffness, "matrix-free");
  EXPECT_EQ(assembled.report.stiffness, "assembled");
  EXPECT_GE(free.report.levels.size(), 3u);
  const double u = max_abs(direct.u), theta = max_abs(direct.theta), reaction = max_abs(direct.reactions);
  for (const LinearSolution* s : {&assembled, &free, &jacobi, &implicit}) {
    EXPECT_LT(max_difference(s->u, direct.u), 1e-6 * u) << s->report.method << " " << s->report.stiffness;
    EXPECT_LT(max_difference(s->theta, direct.theta), 1e-6 * theta) << s->report.method << " " << s->report.stiffness;
    EXPECT_LT(max_difference(s->reactions, direct.reactions), 1e-6 * reaction) << s->report.method;
  }
  // The same hierarchy, from the stream of elements instead of the matrix (with the term, the
  // bonds' product is the whole operator: no more iterations than the assembled elements plus
  // the averaging product).
  if (GetParam().volumetric == 0.0) EXPECT_NEAR(free.report.iterations, assembled.report.iterations, 1);
  else EXPECT_LE(free.report.iterations, assembled.report.iterations);
  // The implicit prolongator is the stored one up to its single-precision rounding: no more
  // than a couple of iterations apart.
  EXPECT_LE(implicit.report.iterations, free.report.iterations + 2);
  EXPECT_LT(implicit.report.amg_bytes.prolongators, free.report.amg_bytes.prolongators / 2);
  EXPECT_EQ(free.report.matrix_bytes, 0u);
  EXPECT_LT(free.report.solver_bytes, assembled.report.matrix_bytes);
}

INSTANTIATE_TEST_SUITE_P(Beams, MatrixFreeSystem,
                         testing::Values(SolveCase{0.0, "plain"}, SolveCase{-0.6, "volumetric_term"}),
                         [](const testing::TestParamInfo<SolveCase>& i) { return std::string(i.param.name); });

namespace {

// A = Q diag(eigenvalues) Q with the Householder reflection Q = I - 2 v v^T / |v|^2 (orthogonal
// and symmetric), dense row-major.
std::vector<double> reflected_diagonal(const std::vector<double>& eigenvalues, const std::vector<double>& v) {
  const std::size_t n = eigenvalues.size();
  const double vv = dot(v, v);
  std::vector<double> q(n * n), a(n * n, 0.0);
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t c = 0; c < n; ++c) q[r * n + c] = (r == c ? 1.0 : 0.0) - 2 * v[r] * v[c] / vv;
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t c = 0; c < n; ++c)
      for (std::size_t k = 0; k < n; ++k) a[r * n + c] += q[r * n + k] * eigenvalues[k] * q[c * n + k];
  return a;
}

std::function<void(const double*, double*)> dense_product(const std::vector<double>& a, std::size_t n) {
  return [&a, n](const double* x, double* y) {
    for (std::size_t r = 0; r < n; ++r) {
      double s = 0;
      for (std::size_t c = 0; c < n; ++c) s += a[r * n + c] * x[c];
      y[r] = s;
    }
  };
}

}  // namespace

// Without restarts GMRES ends in at most n iterations on any regular system (the Krylov space
// is then the whole space), here a symmetric indefinite one (the softening tangent's kind), and
// a preconditioner that is the inverse ends it in one.
TEST(Gmres, SolvesAnIndefiniteSystemInAtMostItsSizeAndInOneWithTheInverse) {
  Rng rng(7);
  const std::size_t n = 12;
  std::vector<double> eigenvalues(n);
  for (std::size_t k = 0; k < n; ++k) eigenvalues[k] = (k % 3 == 0 ? -1.0 : 1.0) * (1.0 + static_cast<double>(k));
  const std::vector<double> v = random_vector(n, rng), exact = random_vector(n, rng);
  const std::vector<double> a = reflected_diagonal(eigenvalues, v);
  std::vector<double> inverse_eigenvalues(n);
  for (std::size_t k = 0; k < n; ++k) inverse_eigenvalues[k] = 1.0 / eigenvalues[k];
  const std::vector<double> a_inverse = reflected_diagonal(inverse_eigenvalues, v);
  std::vector<double> b(n);
  dense_product(a, n)(exact.data(), b.data());
  GmresSettings settings;
  settings.tolerance = 1e-12;
  settings.restart = static_cast<int>(n);
  settings.max_iterations = static_cast<int>(n);
  std::vector<double> x(n, 0.0);
  const auto identity = [n](const double* in, double* out) { std::copy(in, in + n, out); };
  const GmresReport plain = gmres(dense_product(a, n), identity, n, b.data(), x.data(), settings);
  EXPECT_TRUE(plain.converged);
  EXPECT_LE(plain.iterations, static_cast<int>(n));
  EXPECT_LT(max_difference(x, exact), 1e-10);
  std::fill(x.begin(), x.end(), 0.0);
  const GmresReport preconditioned = gmres(dense_product(a, n), dense_product(a_inverse, n), n, b.data(), x.data(), settings);
  EXPECT_TRUE(preconditioned.converged);
  EXPECT_EQ(preconditioned.iterations, 1);
  EXPECT_LT(max_difference(x, exact), 1e-10);
}

// Restarted, on an unsymmetric diagonally dominant system with the Jacobi preconditioner: the
// residual it reports is the true one, below the tolerance, and a start at the solution takes
// no iteration.
TEST(Gmres, RestartedSolveReportsItsTrueResidualAndStopsAtOnceOnTheSolution) {
  Rng rng(11);
  const std::size_t n = 40;
  std::vector<double> a(n * n);
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t c = 0; c < n; ++c) a[r * n + c] = r == c ? 4.0 + static_cast<double>(r % 5) : rng.uniform(-0.1, 0.1);
  const std::vector<double> b = random_vector(n, rng);
  GmresSettings settings;
  settings.tolerance = 1e-9;
  settings.restart = 5;
  settings.max_iterations = 200;
  const auto jacobi = [&a, n](const double* in, double* out) {
    for (std::size_t k = 0; k < n; ++k) out[k] = in[k] / a[k * n + k];
  };
  std::vector<double> x(n, 0.0), ax(n);
  const GmresReport report = gmres(dense_product(a, n), jacobi, n, b.data(), x.data(), settings);
  ASSERT_TRUE(report.converged);
  EXPECT_GT(report.iterations, settings.restart);  // it restarted
  dense_product(a, n)(x.data(), ax.data());
  double rr = 0;
  for (std::size_t k = 0; k < n; ++k) rr += (b[k] - ax[k]) * (b[k] - ax[k]);
  EXPECT_NEAR(report.residual, std::sqrt(rr / dot(b, b)), 1e-15);
  EXPECT_LE(report.residual, settings.tolerance);
  const GmresReport again = gmres(dense_product(a, n), jacobi, n, b.data(), x.data(), settings);
  EXPECT_TRUE(again.converged);
  EXPECT_EQ(again.iterations, 0);
}
