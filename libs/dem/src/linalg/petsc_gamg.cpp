#include "sfrc/dem/linalg/petsc_gamg.hpp"

#include "sfrc/core/error.hpp"

#if SFRC_HAS_PETSC
#include <petscksp.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "sfrc/core/log.hpp"
#include "sfrc/parallel/processes.hpp"
#endif

namespace sfrc::dem {

#if SFRC_HAS_PETSC

namespace {

void check(PetscErrorCode code, const char* what) {
  if (code != 0) throw Error(std::string("PETSc failed in ") + what + " (error " + std::to_string(int(code)) + ")");
}

void finalise_petsc() { PetscFinalize(); }

// PETSc for the process's lifetime: on the MPI of the tool's session (finalised before it), or
// initialising MPI itself as one process when nothing else did (finalised at exit).
void initialise_petsc() {
  static const bool ready = [] {
    PetscBool already = PETSC_FALSE;
    PetscInitialized(&already);
    if (!already) {
      check(PetscInitializeNoArguments(), "PetscInitialize");
      if (!parallel::run_before_mpi_finalize(finalise_petsc)) std::atexit(finalise_petsc);
    }
    return true;
  }();
  (void)ready;
}

}  // namespace

// On several processes each owns the rows of a contiguous range of particles (the model is in
// Hilbert order, so a range is a compact region of space); the vectors outside stay whole and
// identical on every process, which run the same conjugate gradients: only the V-cycle is
// distributed, and its result is gathered to every process.
struct PetscGamg::Impl {
  Mat matrix = nullptr;
  KSP ksp = nullptr;
  PC pc = nullptr;
  Vec in = nullptr, out = nullptr;  // this process's rows
  Vec whole = nullptr;              // several processes: the gathered result
  VecScatter to_all = nullptr;
  PetscInt first_dof = 0, local_dofs = 0;
  std::size_t bytes = 0;
  int levels = 0;
  ~Impl() {
    if (to_all) VecScatterDestroy(&to_all);
    if (whole) VecDestroy(&whole);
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
  const MPI_Comm comm = PETSC_COMM_WORLD;
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  const PetscInt rows = static_cast<PetscInt>(A.rows), dofs = kBlock * rows;
  // This process's block rows [first, last).
  const std::size_t first = A.rows * static_cast<std::size_t>(rank) / static_cast<std::size_t>(ranks);
  const std::size_t last = A.rows * static_cast<std::size_t>(rank + 1) / static_cast<std::size_t>(ranks);
  m.first_dof = static_cast<PetscInt>(kBlock * first);
  m.local_dofs = static_cast<PetscInt>(kBlock * (last - first));
  std::vector<PetscInt> in_range(static_cast<std::size_t>(m.local_dofs)), off_range(static_cast<std::size_t>(m.local_dofs));
  for (std::size_t i = first; i < last; ++i) {
    PetscInt inside = 0, outside = 0;
    for (std::size_t k = A.ptr[i]; k < A.ptr[i + 1]; ++k) (A.col[k] >= first && A.col[k] < last ? inside : outside) += kBlock;
    for (int r = 0; r < kBlock; ++r) {
      in_range[kBlock * (i - first) + r] = inside;
      off_range[kBlock * (i - first) + r] = outside;
    }
  }
  check(MatCreate(comm, &m.matrix), "MatCreate");
  check(MatSetSizes(m.matrix, m.local_dofs, m.local_dofs, dofs, dofs), "MatSetSizes");
  check(MatSetType(m.matrix, ranks > 1 ? MATMPIAIJ : MATSEQAIJ), "MatSetType");
  check(MatSetBlockSize(m.matrix, kBlock), "MatSetBlockSize");
  if (ranks > 1)
    check(MatMPIAIJSetPreallocation(m.matrix, 0, in_range.data(), 0, off_range.data()), "MatMPIAIJSetPreallocation");
  else
    check(MatSeqAIJSetPreallocation(m.matrix, 0, in_range.data()), "MatSeqAIJSetPreallocation");
  for (std::size_t i = first; i < last; ++i)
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
    for (PetscInt k = 0; k < m.local_dofs; ++k) v[k] = modes[static_cast<std::size_t>(kBlock * (m.first_dof + k) + c)];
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
  check(MatNullSpaceCreate(comm, PETSC_FALSE, kBlock, basis.data(), &near_null), "MatNullSpaceCreate");
  check(MatSetNearNullSpace(m.matrix, near_null), "MatSetNearNullSpace");
  MatNullSpaceDestroy(&near_null);
  for (Vec& v : basis) VecDestroy(&v);
  // One V-cycle per application: KSPPREONLY over PCGAMG (smoothed aggregation, its defaults).
  check(KSPCreate(comm, &m.ksp), "KSPCreate");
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
  if (ranks > 1) {
    check(VecCreateMPIWithArray(comm, 1, m.local_dofs, dofs, nullptr, &m.in), "VecCreateMPIWithArray");
    check(MatCreateVecs(m.matrix, &m.out, nullptr), "MatCreateVecs");
    check(VecScatterCreateToAll(m.out, &m.to_all, &m.whole), "VecScatterCreateToAll");
  } else {
    check(VecCreateSeqWithArray(PETSC_COMM_SELF, 1, dofs, nullptr, &m.in), "VecCreateSeqWithArray");
    check(VecCreateSeqWithArray(PETSC_COMM_SELF, 1, dofs, nullptr, &m.out), "VecCreateSeqWithArray");
  }
  const double after = log::resident_bytes();
  m.bytes = after > before ? static_cast<std::size_t>(after - before) : 0;
}

PetscGamg::~PetscGamg() = default;

void PetscGamg::apply(const double* r, double* z) const {
  Impl& m = *impl_;
  // This process's rows of r (read only by PCApply).
  check(VecPlaceArray(m.in, const_cast<double*>(r) + m.first_dof), "VecPlaceArray");
  if (!m.to_all) {
    check(VecPlaceArray(m.out, z), "VecPlaceArray");
    check(PCApply(m.pc, m.in, m.out), "PCApply");
    VecResetArray(m.out);
  } else {
    check(PCApply(m.pc, m.in, m.out), "PCApply");
    check(VecPlaceArray(m.whole, z), "VecPlaceArray");
    check(VecScatterBegin(m.to_all, m.out, m.whole, INSERT_VALUES, SCATTER_FORWARD), "VecScatterBegin");
    check(VecScatterEnd(m.to_all, m.out, m.whole, INSERT_VALUES, SCATTER_FORWARD), "VecScatterEnd");
    VecResetArray(m.whole);
  }
  VecResetArray(m.in);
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
