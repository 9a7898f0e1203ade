// MPI_COMM_WORLD behind the Processes interface, and the session of a tool under mpirun.
#include <mpi.h>
#include <unistd.h>

#include <csignal>
#include <cstring>

#include <algorithm>
#include <climits>
#include <cstdio>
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

constexpr useconds_t kAbortGraceMicroseconds = 300000;

// What a process says when the launcher ends it because another process failed: Open MPI's
// launcher sends SIGTERM to the others when one calls MPI_Abort. Written by the signal handler
// with write(2), so prepared beforehand.
char g_ended_line[256] = {0};
std::size_t g_ended_length = 0;
volatile std::sig_atomic_t g_aborting = 0;  // this process called abort(): it failed itself

extern "C" void on_ended_by_launcher(int signal_number) {
  if (!g_aborting) {
    const ssize_t written = write(STDERR_FILENO, g_ended_line, g_ended_length);
    (void)written;
  }
  _exit(128 + signal_number);
}

struct Finalisers {
  bool session_active = false;
  std::vector<void (*)()> functions;
};
Finalisers& finalisers() {
  static Finalisers f;
  return f;
}

}  // namespace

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
  const char* tool = argc > 0 ? std::strrchr(argv[0], '/') : nullptr;
  tool = tool ? tool + 1 : (argc > 0 ? argv[0] : "sfrc");
  const int length = std::snprintf(g_ended_line, sizeof g_ended_line,
                                   "%s (rank %d of %d): ended: another process of the job failed (its error is above); "
                                   "nothing was written\n",
                                   tool, rank_, size_);
  g_ended_length = length > 0 ? std::min<std::size_t>(static_cast<std::size_t>(length), sizeof g_ended_line - 1) : 0;
  std::signal(SIGTERM, on_ended_by_launcher);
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
  g_aborting = 1;
  // A moment for the other processes that failed the same way (a configuration error) to say so
  // before the launcher ends them.
  if (active_) usleep(kAbortGraceMicroseconds);
  if (active_) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

const Processes& MpiSession::processes() const { return active_ ? *world_ : one_process(); }

}  // namespace sfrc::parallel
