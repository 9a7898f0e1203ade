// A build without MPI (SFRC_MPI=OFF): one process; a launch under mpirun is refused.
#include <cstdlib>

#include "sfrc/core/error.hpp"
#include "sfrc/parallel/processes.hpp"

namespace sfrc::parallel {

bool run_before_mpi_finalize(void (*)()) { return false; }

MpiSession::MpiSession(int&, char**&) {
  if (launched_as_several_processes())
    throw Error(ErrorContext{"(command line)", "mpirun", "several processes", "a build with cmake -DSFRC_MPI=ON"},
                "this build has no MPI: rebuild with -DSFRC_MPI=ON, or run one process");
}
MpiSession::~MpiSession() = default;
void MpiSession::abort(int code) const { std::exit(code); }
const Processes& MpiSession::processes() const { return one_process(); }

}  // namespace sfrc::parallel
