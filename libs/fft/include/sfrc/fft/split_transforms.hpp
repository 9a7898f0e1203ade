#pragma once
// The 3-d transform of a TensorField split into its two stages, so that an iteration's other
// work runs while the data is in cache (one sweep of memory per stage instead of the 3-d
// transforms' own sweeps plus a pointwise pass and a Fourier-space pass):
//   F_3d = F_z o F_xy: 2-d real-to-complex transforms of the x-y planes, then 1-d transforms
//   along z of every (kx, ky) line; the inverse in the reverse order. Unnormalised, as FFTW.
// A field between the stages holds x-y spectra (the same [nz][ny][nx/2 + 1] complex layout).
// Plane pass: per z plane, inverse F_xy, a pointwise kernel, forward F_xy. Line pass: per
// block of z lines, forward F_z, a Fourier-space kernel, inverse F_z. One iteration of a
// polarisation scheme is one of each.
#include <complex>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "sfrc/fft/engine.hpp"
#include "sfrc/fft/field.hpp"

namespace sfrc::fft {

class SplitTransforms {
 public:
  // lines_per_block: z lines per block of the line pass (0: the default, >= 32).
  SplitTransforms(const GridShape& shape, Planning planning, int threads, const std::string& wisdom_file,
                  std::size_t lines_per_block = 0);
  ~SplitTransforms();
  SplitTransforms(const SplitTransforms&) = delete;
  SplitTransforms& operator=(const SplitTransforms&) = delete;

  // Rows of plane k of the 6 components: row j of component c starts at rows[c] + j padded_x.
  // `thread` indexes per-thread scratch of the caller (0 <= thread < threads()).
  using PlaneKernel = std::function<void(std::size_t k, int thread, const double* const in[6], double* const out[6])>;
  enum class Input {
    real,                // `in` is in real space
    spectral,            // `in` holds x-y spectra (left as they are when in != out)
    spectral_keep_real,  // x-y spectra, replaced by the real field (for a second look later)
  };
  // For each z plane: kernel(in's plane in real space, out rows), then out's plane <- F_xy of
  // the kernel's output. `out` may be `in`. With out == nullptr only the input stage is done.
  void plane_pass(TensorField& in, Input input, TensorField* out, const PlaneKernel& kernel);
  // x-y spectra -> real field times `scale`, in place (1 / (nx ny) after plane_pass: the
  // transforms are unnormalised).
  void inverse_planes(TensorField& field, double scale);

  // Spectrum block of y frequency ky, x frequencies kx0 .. kx0 + count - 1, all z frequencies:
  // block[c][kz count + j] is component c at (kx0 + j, ky, kz).
  using LineKernel =
      std::function<void(std::size_t ky, std::size_t kx0, std::size_t count, std::complex<double>* const block[6])>;
  // For each block: F_z of the field's x-y spectra, kernel, inverse F_z (the field keeps x-y spectra).
  void line_pass(TensorField& field, const LineKernel& kernel);

  int threads() const;
  std::size_t bytes() const;  // scratch buffers

 private:
  void run_planes(TensorField& in, Input input, TensorField* out, const PlaneKernel& kernel, double scale);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sfrc::fft
