#pragma once
// The processes a grid is distributed over (FFTW-MPI z slabs under mpirun; one process
// otherwise) and the collective operations the schemes need. MPI stays behind this interface,
// in src/mpi_engine.cpp; a build without MPI (SFRC_MPI=OFF) has only the single process.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "sfrc/fft/engine.hpp"
#include "sfrc/fft/field.hpp"

namespace sfrc::fft {

class Processes {
 public:
  virtual ~Processes() = default;
  virtual int rank() const = 0;
  virtual int count() const = 0;
  // Elementwise sum over the processes, in place, on every process. The schemes sum arrays of
  // per-plane values with one nonzero contribution per element, so the result has the bits of
  // the single-process sum whatever the number of processes.
  virtual void sum(double* values, std::size_t count) const = 0;
  // On process 0: every process's `local` concatenated in rank order (z slabs: the whole grid).
  // Elsewhere `all` is left empty.
  virtual void gather(const std::vector<float>& local, std::vector<float>& all) const = 0;
};

// The single process (sum and gather copy).
const Processes& one_process();

// Whether this build has MPI (cmake -DSFRC_MPI=ON).
bool mpi_built();

// MPI for a tool's lifetime. MPI is initialised only when the process was started by an MPI
// launcher (mpirun, mpiexec, srun: their environment variables say so), so that a plain run
// stays the serial path and needs no MPI runtime. Under a launcher in a build without MPI, the
// constructor throws.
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
  // Ends every process of the job (MPI_Abort) with `code`; a no-op without MPI.
  [[noreturn]] void abort(int code) const;
  // The processes of MPI_COMM_WORLD (one_process() when not active).
  const Processes& processes() const;

 private:
  bool active_ = false;
  int rank_ = 0, size_ = 1, size_here_ = 1;
  std::unique_ptr<Processes> world_;
};

// Whether the environment says an MPI launcher started this process, with more than one process.
bool launched_as_several_processes();

// FFTW-MPI's z slab of this process for the whole grid `shape` (z_begin, z_count and the local
// allocation filled in), over MPI_COMM_WORLD.
GridShape mpi_slab(const GridShape& shape);

// FFTW-MPI 3-d transforms of the slab `slab` (from mpi_slab) over MPI_COMM_WORLD; plans made on
// `scratch` (overwritten). Wisdom is read on process 0 and broadcast.
std::unique_ptr<FftEngine> make_fftw_mpi_engine(const GridShape& slab, TensorField& scratch, Planning planning,
                                                int threads, const std::string& wisdom_file);

}  // namespace sfrc::fft
