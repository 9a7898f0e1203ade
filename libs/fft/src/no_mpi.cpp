// A build without MPI (SFRC_MPI=OFF): no FFTW-MPI engine (the Homogeniser asks for one only
// with several processes, which such a build never has).
#include "sfrc/core/error.hpp"
#include "sfrc/fft/engine.hpp"

namespace sfrc::fft {

namespace {
[[noreturn]] void refuse() { throw Error("this build has no MPI: rebuild with -DSFRC_MPI=ON for distributed FFTs"); }
}  // namespace

GridShape mpi_slab(const GridShape&) { refuse(); }
std::unique_ptr<FftEngine> make_fftw_mpi_engine(const GridShape&, TensorField&, Planning, int, const std::string&) {
  refuse();
}

}  // namespace sfrc::fft
