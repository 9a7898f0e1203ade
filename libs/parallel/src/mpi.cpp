// MPI_COMM_WORLD behind the Processes interface, and the session of a tool under mpirun.
#include <mpi.h>

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <string>
#include <vector>

#include "sfrc/core/error.hpp"
#include "sfrc/parallel/processes.hpp"

namespace sfrc::parallel {

namespace {

class WorldProcesses final : public Processes {
 public:
  int rank() const override {
    int r = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
  }
  int count() const override {
    int n = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &n);
    return n;
  }
  void sum(double* values, std::size_t count) const override {
    for (std::size_t first = 0; first < count; first += INT_MAX) {
      const int chunk = static_cast<int>(std::min<std::size_t>(INT_MAX, count - first));
      MPI_Allreduce(MPI_IN_PLACE, values + first, chunk, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    }
  }
  void gather(const std::vector<float>& local, std::vector<float>& all) const override {
    const int ranks = count(), me = rank();
    // Counts in floats fit an int per rank up to 2^31 floats (a 700^3 grid's six components
    // over two ranks); larger slabs need more ranks.
    if (local.size() > static_cast<std::size_t>(INT_MAX))
      throw Error("gathering the local fields: a slab of more than 2^31 values; run on more processes");
    const int mine = static_cast<int>(local.size());
    std::vector<int> counts(ranks), offsets(ranks, 0);
    MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::size_t total = 0;
    if (me == 0) {
      for (int r = 0; r < ranks; ++r) {
        if (total > static_cast<std::size_t>(INT_MAX))
          throw Error("gathering the local fields: more than 2^31 values; write fields on a smaller grid");
        offsets[r] = static_cast<int>(total);
        total += static_cast<std::size_t>(counts[r]);
      }
      all.assign(total, 0.0f);
    } else {
      all.clear();
    }
    MPI_Gatherv(local.data(), mine, MPI_FLOAT, me == 0 ? all.data() : nullptr, counts.data(), offsets.data(), MPI_FLOAT,
                0, MPI_COMM_WORLD);
  }
};

struct Finalisers {
  bool session_active = false;
  std::vector<void (*)()> functions;
};
Finalisers& finalisers() {
  static Finalisers f;
  return f;
}

}  // namespace

bool mpi_built() { return true; }

bool mpi_initialised() {
  int flag = 0;
  MPI_Initialized(&flag);
  return flag != 0;
}

bool run_before_mpi_finalize(void (*finalise)()) {
  if (!finalisers().session_active) return false;
  finalisers().functions.push_back(finalise);
  return true;
}

MpiSession::MpiSession(int& argc, char**& argv) {
  if (!launched_as_several_processes()) return;
  int provided = 0;
  // Only the main thread calls MPI; OpenMP and FFTW's threads work inside each process.
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm machine;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &machine);
  MPI_Comm_size(machine, &size_here_);
  MPI_Comm_free(&machine);
  world_ = std::make_unique<WorldProcesses>();
  finalisers().session_active = true;
}

MpiSession::~MpiSession() {
  if (!active_) return;
  auto& f = finalisers();
  for (auto it = f.functions.rbegin(); it != f.functions.rend(); ++it) (*it)();
  f.functions.clear();
  f.session_active = false;
  MPI_Finalize();
}

void MpiSession::abort(int code) const {
  if (active_) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

const Processes& MpiSession::processes() const { return active_ ? *world_ : one_process(); }

}  // namespace sfrc::parallel
