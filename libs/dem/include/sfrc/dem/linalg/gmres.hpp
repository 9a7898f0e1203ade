#pragma once
// Restarted GMRES with right preconditioning (Saad, Iterative Methods for Sparse Linear Systems,
// 2nd ed., Algorithm 9.5): for systems that may be indefinite or unsymmetric in their
// preconditioned form, where conjugate gradients do not apply (a softening tangent, a
// preconditioner that is not the operator's own factor). Arnoldi by modified Gram-Schmidt,
// the least-squares problem by Givens rotations; every sum in a fixed order, so the iterates
// do not depend on the thread count.
#include <cstddef>
#include <functional>
#include <vector>

namespace sfrc::dem {

struct GmresSettings {
  double tolerance = 1e-8;  // ||b - A x|| / ||b||
  int restart = 30;         // Krylov vectors kept between restarts
  int max_iterations = 200;
};

struct GmresReport {
  int iterations = 0;
  double residual = 0;  // ||b - A x|| / ||b|| (the true residual at the end)
  bool converged = false;
};

// Solves A x = b from the given x; `product` is y = A x, `preconditioner` y = M^-1 x, both on
// `size` unknowns.
GmresReport gmres(const std::function<void(const double*, double*)>& product,
                  const std::function<void(const double*, double*)>& preconditioner, std::size_t size, const double* b,
                  double* x, const GmresSettings& settings);

}  // namespace sfrc::dem
