#pragma once
// Green operators of an isotropic reference medium C0 = c0 I (lambda0 = 0, 2 mu0 = c0), for
// which c0 Gamma0 is the orthogonal projector P onto compatible strain fields:
//   (P tau)_ij = n_i (tau n)_j + n_j (tau n)_i - n_i n_j (n . tau . n),  n = xi / |xi|
// (the identity on compatible fields sym(n x a), zero on their orthogonal complement).
// Computed on the fly, never stored. Two choices of n:
// - continuous (Moulinec & Suquet 1998): n from the wave vector xi; on even grids the Nyquist
//   component of xi is set to zero (the symbol is not Hermitian there; as DAMASK does);
// - willot (Willot 2015, C. R. Mecanique 343:232, rotated scheme): n from the discrete
//   gradient k_j = (2/h_j) sin(pi m_j/N_j) prod_{l != j} cos(pi m_l/N_l), which is real.
#include <array>
#include <complex>
#include <cstddef>
#include <vector>

#include "sfrc/fft/field.hpp"
#include "sfrc/parallel/processes.hpp"

namespace sfrc::fft {

enum class GreenOperator { continuous, willot };

class Projector {
 public:
  // `shape`: the whole grid, or this process's z slab of it (equilibrium_residual then sums
  // over `processes`).
  Projector(const GridShape& shape, const std::array<double, 3>& spacing, GreenOperator kind,
            const parallel::Processes& processes = parallel::one_process());

  // On every nonzero frequency: x <- scale (a x + b P x). The zero frequency is left alone.
  void combine(TensorField& spectrum, double scale, double a, double b) const;
  // The same on a block of SplitTransforms' line pass (y frequency ky, x frequencies kx0 ..
  // kx0 + count - 1, all z frequencies; block[c][kz count + j]). One process only.
  void combine_block(std::size_t ky, std::size_t kx0, std::size_t count, std::complex<double>* const block[6],
                     double scale, double a, double b) const;

  // Equilibrium residual of a stress spectrum: RMS of sigma_hat n over nonzero frequencies
  // relative to |sigma_hat(0)| (the mean stress); 0 for an equilibrated field.
  double equilibrium_residual(TensorField& spectrum) const;

  GreenOperator kind() const { return kind_; }

 private:
  // Unit vector of frequency (kx, ky, kz); false when the direction vanishes (P = 0 there).
  bool direction(std::size_t kx, std::size_t ky, std::size_t kz, double n[3]) const;
  // x <- sa x + sb P x on the run of x frequencies kx0 .. kx0 + count - 1 at (ky, kz); x[c]
  // points to the run's first value of component c, (re, im) interleaved.
  void combine_run(std::size_t ky, std::size_t kz, std::size_t kx0, std::size_t count, double* const x[6], double sa,
                   double sb) const;
  GridShape shape_;
  GreenOperator kind_;
  const parallel::Processes* processes_;
  std::array<std::vector<double>, 3> sine_, cosine_;  // per axis: xi (continuous) or sin/cos factors
};

}  // namespace sfrc::fft
