// The single process, and what tells an MPI launch apart from a plain one.
#include "sfrc/parallel/processes.hpp"

#include <cstdlib>
#include <string>

namespace sfrc::parallel {

namespace {
class OneProcess final : public Processes {
 public:
  int rank() const override { return 0; }
  int count() const override { return 1; }
  void sum(double*, std::size_t) const override {}
  void gather(const std::vector<float>& local, std::vector<float>& all) const override { all = local; }
};
}  // namespace

const Processes& one_process() {
  static const OneProcess one;
  return one;
}

bool launched_as_several_processes() {
  // Open MPI's mpirun, and the PMI launchers (MPICH's Hydra, srun --mpi=pmi2).
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name); v && std::atoi(v) > 1) return true;
  return false;
}

}  // namespace sfrc::parallel
