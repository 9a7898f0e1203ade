#pragma once
// The FFT engine behind a small interface: the serial/threaded FFTW one, or FFTW-MPI's on
// z slabs. Transforms are in place and unnormalised.
#include <memory>
#include <string>

#include "sfrc/fft/field.hpp"

namespace sfrc::fft {

class FftEngine {
 public:
  virtual ~FftEngine() = default;
  virtual void forward(TensorField& field) = 0;   // real -> complex, all 6 components
  virtual void backward(TensorField& field) = 0;  // complex -> real (times the voxel count)
  virtual std::string name() const = 0;
};

enum class Planning { estimate, measure };

// FFTW: one plan, executed on each component. `threads` > 1 uses fftw3_omp. With
// Planning::measure, wisdom is read from and saved to `wisdom_file` (if not empty), so the
// planning cost is paid once per grid size. Plans are made on `scratch` (overwritten).
std::unique_ptr<FftEngine> make_fftw_engine(const GridShape& shape, TensorField& scratch, Planning planning,
                                            int threads, const std::string& wisdom_file);

// FFTW-MPI's z slab of this process for the whole grid `shape` (z_begin, z_count and the local
// allocation filled in), over MPI_COMM_WORLD (MPI initialised: parallel::MpiSession).
GridShape mpi_slab(const GridShape& shape);

// FFTW-MPI 3-d transforms of the slab `slab` (from mpi_slab) over MPI_COMM_WORLD; plans made on
// `scratch` (overwritten). Wisdom is read on process 0 and broadcast.
std::unique_ptr<FftEngine> make_fftw_mpi_engine(const GridShape& slab, TensorField& scratch, Planning planning,
                                                int threads, const std::string& wisdom_file);

// Default wisdom location: $SFRC_FFTW_WISDOM, else $XDG_CACHE_HOME/sfrc/fftw-wisdom, else
// ~/.cache/sfrc/fftw-wisdom.
std::string default_wisdom_file();

}  // namespace sfrc::fft
