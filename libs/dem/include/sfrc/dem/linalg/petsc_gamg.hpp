#pragma once
// PETSc's smoothed-aggregation multigrid (GAMG; Adams et al., PETSc manual "Algebraic
// Multigrid") on an assembled block matrix, as the preconditioner of our conjugate gradients:
// one V-cycle per application, beside our own multigrid (amg.hpp) for comparison
// (docs/benchmarks.md). The matrix goes to PETSc as AIJ with block size 6 (GAMG in PETSc 3.18
// does not aggregate BAIJ) and the six rigid-body modes as its near-null space. Under mpirun
// (several processes, the same model on each) the matrix rows are distributed and the V-cycle
// runs across the processes, its result gathered to each. PETSc options from the environment
// (PETSC_OPTIONS, e.g. "-pc_gamg_threshold 0.01") apply. PETSc stays private to this file's
// source; a build without it (SFRC_PETSC=OFF) refuses with a clear error.
#include <cstddef>
#include <memory>
#include <vector>

#include "sfrc/dem/linalg/sparse.hpp"

namespace sfrc::dem {

// Whether this build has PETSc (cmake -DSFRC_PETSC=ON).
bool petsc_built();

class PetscGamg {
 public:
  // A: symmetric positive definite, both triangles, Dirichlet DOFs as identity rows and
  // columns; modes: [rows][6][6], mode c of DOF r of block i at 36 i + 6 r + c (zero on the
  // Dirichlet DOFs). Throws sfrc::Error when PETSc fails or is not built.
  PetscGamg(const BlockMatrix& A, const std::vector<double>& modes);
  ~PetscGamg();
  PetscGamg(const PetscGamg&) = delete;
  PetscGamg& operator=(const PetscGamg&) = delete;
  // z = M^-1 r, one V-cycle ([rows][6] each).
  void apply(const double* r, double* z) const;
  int levels() const;
  // The matrix copy and hierarchy: the process's resident memory growth over the set-up.
  std::size_t bytes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sfrc::dem
