#include "sfrc/dem/linalg/petsc_gamg.hpp"

#include "sfrc/core/error.hpp"

#if SFRC_HAS_PETSC
#include <petscksp.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "sfrc/core/log.hpp"
#endif

namespace sfrc::dem {

#if SFRC_HAS_PETSC

namespace {

void check(PetscErrorCode code, const char* what) {
  if (code != 0) throw Error(std::string("PETSc failed in ") + what + " (error " + std::to_string(int(code)) + ")");
}

// PETSc for the process's lifetime (it initialises MPI as one process when nothing else did).
void initialise_petsc() {
  static const bool ready = [] {
    PetscBool already = PETSC_FALSE;
    PetscInitialized(&already);
    if (!already) {
      check(PetscInitializeNoArguments(), "PetscInitialize");
      std::atexit([] { PetscFinalize(); });
    }
    return true;
  }();
  (void)ready;
}

}  // namespace

struct PetscGamg::Impl {
  Mat matrix = nullptr;
  KSP ksp = nullptr;
  PC pc = nullptr;
  Vec in = nullptr, out = nullptr;
  std::size_t bytes = 0;
  int levels = 0;
  ~Impl() {
    if (in) VecDestroy(&in);
    if (out) VecDestroy(&out);
    if (ksp) KSPDestroy(&ksp);
    if (matrix) MatDestroy(&matrix);
  }
};

bool petsc_built() { return true; }

PetscGamg::PetscGamg(const BlockMatrix& A, const std::vector<double>& modes) : impl_(std::make_unique<Impl>()) {
  initialise_petsc();
  const double before = log::resident_bytes();
  Impl& m = *impl_;
  constexpr PetscInt kBlock = 6;
  const PetscInt rows = static_cast<PetscInt>(A.rows), dofs = kBlock * rows;
  std::vector<PetscInt> per_row(static_cast<std::size_t>(dofs));
  for (std::size_t i = 0; i < A.rows; ++i)
    for (int r = 0; r < kBlock; ++r) per_row[kBlock * i + r] = static_cast<PetscInt>(kBlock * (A.ptr[i + 1] - A.ptr[i]));
  check(MatCreate(PETSC_COMM_SELF, &m.matrix), "MatCreate");
  check(MatSetSizes(m.matrix, dofs, dofs, dofs, dofs), "MatSetSizes");
  check(MatSetType(m.matrix, MATSEQAIJ), "MatSetType");
  check(MatSetBlockSize(m.matrix, kBlock), "MatSetBlockSize");
  check(MatSeqAIJSetPreallocation(m.matrix, 0, per_row.data()), "MatSeqAIJSetPreallocation");
  for (std::size_t i = 0; i < A.rows; ++i)
    for (std::size_t k = A.ptr[i]; k < A.ptr[i + 1]; ++k) {
      const PetscInt bi = static_cast<PetscInt>(i), bj = static_cast<PetscInt>(A.col[k]);
      check(MatSetValuesBlocked(m.matrix, 1, &bi, 1, &bj, A.block(k), INSERT_VALUES), "MatSetValuesBlocked");
    }
  check(MatAssemblyBegin(m.matrix, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(m.matrix, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  // The near-null space: the six modes, orthonormalised (modified Gram-Schmidt) as PETSc asks.
  std::vector<Vec> basis(kBlock);
  for (int c = 0; c < kBlock; ++c) {
    check(MatCreateVecs(m.matrix, &basis[c], nullptr), "MatCreateVecs");
    PetscScalar* v = nullptr;
    check(VecGetArray(basis[c], &v), "VecGetArray");
    for (PetscInt k = 0; k < dofs; ++k) v[k] = modes[static_cast<std::size_t>(kBlock * k + c)];
    check(VecRestoreArray(basis[c], &v), "VecRestoreArray");
    for (int b = 0; b < c; ++b) {
      PetscScalar dot = 0;
      check(VecDot(basis[c], basis[b], &dot), "VecDot");
      check(VecAXPY(basis[c], -dot, basis[b]), "VecAXPY");
    }
    PetscReal norm = 0;
    check(VecNormalize(basis[c], &norm), "VecNormalize");
  }
  MatNullSpace near_null = nullptr;
  check(MatNullSpaceCreate(PETSC_COMM_SELF, PETSC_FALSE, kBlock, basis.data(), &near_null), "MatNullSpaceCreate");
  check(MatSetNearNullSpace(m.matrix, near_null), "MatSetNearNullSpace");
  MatNullSpaceDestroy(&near_null);
  for (Vec& v : basis) VecDestroy(&v);
  // One V-cycle per application: KSPPREONLY over PCGAMG (smoothed aggregation, its defaults).
  check(KSPCreate(PETSC_COMM_SELF, &m.ksp), "KSPCreate");
  check(KSPSetOperators(m.ksp, m.matrix, m.matrix), "KSPSetOperators");
  check(KSPSetType(m.ksp, KSPPREONLY), "KSPSetType");
  check(KSPGetPC(m.ksp, &m.pc), "KSPGetPC");
  check(PCSetType(m.pc, PCGAMG), "PCSetType");
  check(PCGAMGSetType(m.pc, PCGAMGAGG), "PCGAMGSetType");
  check(KSPSetFromOptions(m.ksp), "KSPSetFromOptions");
  check(KSPSetUp(m.ksp), "KSPSetUp");
  PetscInt levels = 0;
  check(PCMGGetLevels(m.pc, &levels), "PCMGGetLevels");
  m.levels = static_cast<int>(levels);
  check(VecCreateSeqWithArray(PETSC_COMM_SELF, 1, dofs, nullptr, &m.in), "VecCreateSeqWithArray");
  check(VecCreateSeqWithArray(PETSC_COMM_SELF, 1, dofs, nullptr, &m.out), "VecCreateSeqWithArray");
  const double after = log::resident_bytes();
  m.bytes = after > before ? static_cast<std::size_t>(after - before) : 0;
}

PetscGamg::~PetscGamg() = default;

void PetscGamg::apply(const double* r, double* z) const {
  Impl& m = *impl_;
  check(VecPlaceArray(m.in, const_cast<double*>(r)), "VecPlaceArray");  // read only by PCApply
  check(VecPlaceArray(m.out, z), "VecPlaceArray");
  check(PCApply(m.pc, m.in, m.out), "PCApply");
  VecResetArray(m.in);
  VecResetArray(m.out);
}

int PetscGamg::levels() const { return impl_->levels; }
std::size_t PetscGamg::bytes() const { return impl_->bytes; }

#else  // a build without PETSc

struct PetscGamg::Impl {};

bool petsc_built() { return false; }

PetscGamg::PetscGamg(const BlockMatrix&, const std::vector<double>&) {
  throw Error(ErrorContext{"", "linear.solver", "petsc", "auto, direct, amg, jacobi (this build has no PETSc)"},
              "this build has no PETSc: rebuild with -DSFRC_PETSC=ON (Debian's petsc-dev)");
}
PetscGamg::~PetscGamg() = default;
void PetscGamg::apply(const double*, double*) const {}
int PetscGamg::levels() const { return 0; }
std::size_t PetscGamg::bytes() const { return 0; }

#endif

}  // namespace sfrc::dem
