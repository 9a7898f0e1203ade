#pragma once
// The processes of a run (MPI under mpirun; one process otherwise) and the collective operations
// the tools need. MPI stays behind this interface, in src/mpi.cpp; a build without MPI
// (SFRC_MPI=OFF) compiles src/no_mpi.cpp instead, which has only the single process.
#include <cstddef>
#include <memory>
#include <vector>

namespace sfrc::parallel {

class Processes {
 public:
  virtual ~Processes() = default;
  virtual int rank() const = 0;
  virtual int count() const = 0;
  // Elementwise sum over the processes, in place, on every process. Callers that sum arrays of
  // per-part values with one nonzero contribution per element get the bits of the
  // single-process sum whatever the number of processes.
  virtual void sum(double* values, std::size_t count) const = 0;
  // On process 0: every process's `local` concatenated in rank order. Elsewhere `all` is left
  // empty.
  virtual void gather(const std::vector<float>& local, std::vector<float>& all) const = 0;
};

// The single process (sum and gather copy).
const Processes& one_process();

// Whether the environment says an MPI launcher started this process, with more than one process.
bool launched_as_several_processes();

// Registers `finalise` (a library's own finalisation, e.g. PETSc's) to run before the
// session's MPI_Finalize, in the reverse order of registration. False when no session is
// active: the caller then finalises at exit itself.
bool run_before_mpi_finalize(void (*finalise)());

// MPI for a tool's lifetime. MPI is initialised only when the process was started by an MPI
// launcher (mpirun, mpiexec, srun: their environment variables say so), so that a plain run
// stays the serial path and needs no MPI runtime. Under a launcher in a build without MPI, the
// constructor throws. A process ended by the launcher because another one failed (SIGTERM after
// an MPI_Abort) says so on its standard error, naming the tool and its rank.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool active() const { return active_; }
  // The processes of the job on this machine (sharing its memory).
  int size_on_this_machine() const { return size_here_; }
  // Ends every process of the job (MPI_Abort) with `code`; a plain exit without MPI.
  [[noreturn]] void abort(int code) const;
  // The processes of MPI_COMM_WORLD (one_process() when not active).
  const Processes& processes() const;

 private:
  bool active_ = false;
  int rank_ = 0, size_ = 1, size_here_ = 1;
  std::unique_ptr<Processes> world_;
};

}  // namespace sfrc::parallel
