// A build without MPI (SFRC_MPI=OFF): one process; a launch under mpirun is refused.
#include <cstdlib>

#include "sfrc/core/error.hpp"
#include "sfrc/fft/processes.hpp"

namespace sfrc::fft {

namespace {
[[noreturn]] void refuse() {
  throw Error(ErrorContext{"(command line)", "mpirun", "several processes", "a build with cmake -DSFRC_MPI=ON"},
              "this build has no MPI: rebuild with -DSFRC_MPI=ON, or run one process");
}
}  // namespace

bool mpi_built() { return false; }

MpiSession::MpiSession(int&, char**&) {
  if (launched_as_several_processes()) refuse();
}
MpiSession::~MpiSession() = default;
void MpiSession::abort(int code) const { std::exit(code); }
const Processes& MpiSession::processes() const { return one_process(); }

GridShape mpi_slab(const GridShape&) { refuse(); }
std::unique_ptr<FftEngine> make_fftw_mpi_engine(const GridShape&, TensorField&, Planning, int, const std::string&) {
  refuse();
}

}  // namespace sfrc::fft
