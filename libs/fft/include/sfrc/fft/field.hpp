#pragma once
// A symmetric-tensor field on an nx x ny x nz periodic grid: 6 Mandel components, each a
// contiguous 3-d array [nz][ny][2 (nx/2 + 1)] (x fastest, padded for in-place real-to-complex
// FFTs). The same memory seen in Fourier space holds [nz][ny][nx/2 + 1] complex numbers.
// Distributed over MPI processes (FFTW-MPI slabs), a process holds the z planes
// [z_begin, z_begin + local_nz()) of the grid, in the same layout; its spectrum is transposed
// (FFTW_MPI_TRANSPOSED_OUT, two transposes fewer per transform pair): the y frequencies
// [ky_begin, ky_begin + ky_count) of every z frequency, [ky][nz][nx/2 + 1].
#include <array>
#include <complex>
#include <cstddef>
#include <memory>

namespace sfrc::fft {

struct GridShape {
  static constexpr std::size_t kAllPlanes = static_cast<std::size_t>(-1);
  std::array<std::size_t, 3> n{1, 1, 1};  // nx, ny, nz (of the whole grid)
  std::size_t z_begin = 0;                // this process's first z plane
  std::size_t z_count = kAllPlanes;       // and its number of planes (all of them: one process)
  std::size_t min_component_doubles = 0;  // FFTW-MPI's local allocation (its transposes need more)
  bool spectrum_transposed = false;       // distributed: [ky][kz][kx], ky in [ky_begin, + ky_count)
  std::size_t ky_begin = 0, ky_count = 0;
  std::size_t voxels() const { return n[0] * n[1] * n[2]; }  // of the whole grid
  std::size_t local_nz() const { return z_count < n[2] ? z_count : n[2]; }
  bool holds_zero_frequency() const {
    return spectrum_transposed ? ky_begin == 0 && ky_count > 0 : z_begin == 0 && local_nz() > 0;
  }
  // The spectrum as runs of x frequencies: `spectral_rows()` rows of `spectral_columns()` runs
  // (z planes of ny runs; transposed, y frequencies of nz runs); run (row, column) starts at
  // complex index (row spectral_columns() + column) complex_x() and has frequencies (ky, kz):
  std::size_t spectral_rows() const { return spectrum_transposed ? ky_count : local_nz(); }
  std::size_t spectral_columns() const { return spectrum_transposed ? n[2] : n[1]; }
  std::size_t run_ky(std::size_t row, std::size_t column) const { return spectrum_transposed ? ky_begin + row : column; }
  std::size_t run_kz(std::size_t row, std::size_t column) const { return spectrum_transposed ? column : z_begin + row; }
  // The global index of a spectral row (a z plane, or transposed a y frequency) and their count.
  std::size_t global_row(std::size_t row) const { return row + (spectrum_transposed ? ky_begin : z_begin); }
  std::size_t global_rows() const { return spectrum_transposed ? n[1] : n[2]; }
  std::size_t padded_x() const { return 2 * (n[0] / 2 + 1); }
  std::size_t complex_x() const { return n[0] / 2 + 1; }
  std::size_t padded_size() const { return padded_x() * n[1] * local_nz(); }  // doubles per component
  // Distance between components: padded_size rounded up to 64 bytes, so that every component is
  // aligned like the first (FFTW's new-array execute needs the plan's alignment).
  std::size_t component_stride() const {
    const std::size_t doubles = padded_size() > min_component_doubles ? padded_size() : min_component_doubles;
    return (doubles + 7) / 8 * 8;
  }
  std::size_t complex_size() const { return complex_x() * spectral_columns() * spectral_rows(); }
};

class TensorField {
 public:
  static constexpr int kComponents = 6;
  explicit TensorField(const GridShape& shape);
  ~TensorField();
  TensorField(const TensorField&) = delete;
  TensorField& operator=(const TensorField&) = delete;
  TensorField(TensorField&& other) noexcept;
  TensorField& operator=(TensorField&& other) noexcept;

  const GridShape& shape() const { return shape_; }
  double* data() { return data_; }  // all components, component-major
  double* component(int c) { return data_ + static_cast<std::size_t>(c) * shape_.component_stride(); }
  const double* component(int c) const { return data_ + static_cast<std::size_t>(c) * shape_.component_stride(); }
  std::complex<double>* spectrum(int c) { return reinterpret_cast<std::complex<double>*>(component(c)); }
  std::size_t bytes() const { return sizeof(double) * kComponents * shape_.component_stride(); }
  std::size_t doubles() const { return kComponents * shape_.component_stride(); }  // all, padding included
  void fill(const std::array<double, 6>& value);  // uniform (padding zeroed)

 private:
  GridShape shape_;
  double* data_ = nullptr;
};

}  // namespace sfrc::fft
