#pragma once
// The local stiffness of every voxel, and the pointwise linear maps the schemes apply:
// M = f(C) for a scalar function f of the stiffness eigenvalues (Y = (C - c0)/(C + c0) for
// Eyre-Milton, C - c0 for the basic scheme, C itself for conjugate gradients).
// Pure voxels of an isotropic phase need two numbers (f(3K), f(2 mu)); composite voxels
// (0 < fibre fraction < 1) get a mixed stiffness: the rank-1 laminate of the two phases
// with the interface normal -grad(fraction) (Kabel, Merkert & Schneider 2015), or Voigt or
// Reuss mixing; their maps are stored per composite voxel (21 or 2 numbers).
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "sfrc/core/elasticity.hpp"
#include "sfrc/fft/field.hpp"
#include "sfrc/parallel/processes.hpp"

namespace sfrc::fft {

enum class CompositeRule { laminate, voigt, reuss };

struct MaterialGrid {
  GridShape shape;
  std::array<double, 3> spacing{1, 1, 1};
  std::vector<std::uint8_t> phase;       // [planes][ny][nx] (unpadded), index into `phases`
  std::vector<float> fibre_fraction;     // optional: phase-1 fraction per voxel
  std::vector<Isotropic> phases;         // 0 matrix, 1 fibre, ...
  CompositeRule rule = CompositeRule::laminate;
  // The z planes held: stored plane p is the grid's plane (z_first + p) mod nz. All of them, or
  // on several processes a process's slab with a halo plane on each side (the composite
  // voxels' normals read their neighbours).
  std::size_t z_first = 0;
  std::size_t planes() const { return phase.size() / (shape.n[0] * shape.n[1]); }
  // Where grid plane k is held (planes() or more: not held).
  std::size_t stored_plane(std::size_t k) const { return (k + shape.n[2] - z_first) % shape.n[2]; }
};

// Effective stiffness (Mandel) of a rank-1 laminate of two isotropic phases with normal n
// (unit) and fraction `phi` of phase b: C = <C> - phi (1 - phi) dC A M^-1 A^T dC, with
// A b = sym(n x b), M = (1 - phi) n.Cb.n + phi n.Ca.n (the acoustic tensors).
Mat6 laminate_stiffness(const Isotropic& a, const Isotropic& b, double phi, const std::array<double, 3>& n);

// Extreme eigenvalues (Mandel) over all voxels' stiffnesses: 3K and 2 mu of the phases; the
// smallest positive one when a phase has zero stiffness (pores). The phases present are those
// of every process's planes.
std::array<double, 2> stiffness_eigenvalue_range(const MaterialGrid& grid,
                                                 const parallel::Processes& processes = parallel::one_process());

class PointwiseMap {
 public:
  PointwiseMap(const MaterialGrid& grid, const std::function<double(double)>& f);
  // On the z slab `slab` of the grid (mpi_slab), its means summed over `processes`.
  PointwiseMap(const MaterialGrid& grid, const std::function<double(double)>& f, const GridShape& slab,
               const parallel::Processes& processes);

  // out = M in, voxel by voxel (in and out may be the same field). Adds the means of in and
  // out (6 components each) to the given arrays when not null.
  void apply(const TensorField& in, TensorField& out, std::array<double, 6>* mean_in,
             std::array<double, 6>* mean_out) const;

  // The same, and before overwriting `out` also sums |in - out_old|^2 and |in|^2 over voxels
  // (the change between two iterates, for free: `out` is read for writing anyway).
  void apply_and_compare(const TensorField& in, TensorField& out, std::array<double, 6>* mean_in,
                         std::array<double, 6>* mean_out, double& change2, double& norm2) const;

  // One z plane k of the whole grid (for SplitTransforms' plane pass): y = M x on rows of padded_x doubles
  // (x[c], y[c]: plane k of component c; y may be x). Adds to `sums` the sums over the plane of
  // x (0-5) and M x (6-11) per component and, with prev (the previous iterate's plane), of
  // |x - prev|^2 (12) and |x|^2 (13). `scratch`: 9 nx doubles, the caller's (per thread).
  using PlaneSums = std::array<double, 14>;
  // The sums of all planes, added in plane order (the same bits on any thread count).
  static PlaneSums total(const std::vector<PlaneSums>& planes);
  void apply_plane(std::size_t k, const double* const x[6], double* const y[6], const double* const prev[6],
                   PlaneSums& sums, double* scratch) const;
  std::size_t scratch_doubles() const { return 9 * shape_.n[0]; }

  std::size_t composite_voxels() const { return composite_index_.size(); }
  std::size_t bytes() const;

 private:
  template <bool Compare, bool Means>
  void plane(std::size_t k, const double* const x[6], double* const y[6], const double* const prev[6], PlaneSums& sums,
             double* scratch) const;
  template <bool Compare>
  void pass(const TensorField& in, TensorField& out, std::array<double, 6>* mean_in, std::array<double, 6>* mean_out,
            double* change2, double* norm2) const;
  GridShape shape_;  // this process's slab
  const parallel::Processes* processes_;
  const std::uint8_t* phase_;
  std::size_t phase_offset_ = 0;  // the global voxel index of phase_[0]
  std::vector<std::array<double, 2>> phase_map_;   // (f(3K), f(2 mu)) per phase
  std::vector<std::uint64_t> composite_index_;     // sorted voxel indices (unpadded)
  std::vector<std::array<double, 2>> composite_iso_;   // Voigt / Reuss
  std::vector<std::array<double, 21>> composite_full_; // laminate: upper triangle of M
  bool full_ = false;
};

}  // namespace sfrc::fft
