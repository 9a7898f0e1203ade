// FFTW-MPI: the grid in z slabs over MPI_COMM_WORLD, MPI initialised by parallel::MpiSession (FFTW manual, "Distributed-memory FFTW
// with MPI"). The spectrum stays transposed between the forward and the backward transform
// (FFTW_MPI_TRANSPOSED_OUT / _IN): two transposes per pair instead of four; the projection walks
// it as [ky][kz][kx] (GridShape's spectral rows).
#include <fftw3-mpi.h>
#include <mpi.h>

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/fft/engine.hpp"
#include "fftw_planner.hpp"

namespace sfrc::fft {

namespace {

void init_fftw_mpi() {
  static const bool ready = [] {
    fftw_init_threads();  // before fftw_mpi_init (FFTW manual, "Combining MPI and Threads")
    fftw_mpi_init();
    return true;
  }();
  (void)ready;
}

class FftwMpiEngine final : public FftEngine {
 public:
  FftwMpiEngine(const GridShape& s, TensorField& scratch, Planning planning, int threads, const std::string& wisdom) {
    std::lock_guard<std::mutex> lock(detail::fftw_planner_mutex());
    init_fftw_mpi();
    fftw_plan_with_nthreads(std::max(1, threads));
    const unsigned flags = planning == Planning::measure ? FFTW_MEASURE : FFTW_ESTIMATE;
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    const bool use_wisdom = planning == Planning::measure && !wisdom.empty();
    if (use_wisdom) {
      if (rank == 0) fftw_import_wisdom_from_filename(wisdom.c_str());
      fftw_mpi_broadcast_wisdom(MPI_COMM_WORLD);
    }
    const auto nz = static_cast<ptrdiff_t>(s.n[2]), ny = static_cast<ptrdiff_t>(s.n[1]),
               nx = static_cast<ptrdiff_t>(s.n[0]);
    double* data = scratch.component(0);
    auto* spectrum = reinterpret_cast<fftw_complex*>(data);
    forward_ = fftw_mpi_plan_dft_r2c_3d(nz, ny, nx, data, spectrum, MPI_COMM_WORLD, flags | FFTW_MPI_TRANSPOSED_OUT);
    backward_ = fftw_mpi_plan_dft_c2r_3d(nz, ny, nx, spectrum, data, MPI_COMM_WORLD, flags | FFTW_MPI_TRANSPOSED_IN);
    if (!forward_ || !backward_) throw Error("FFTW-MPI could not make a plan for this grid");
    if (use_wisdom) {
      fftw_mpi_gather_wisdom(MPI_COMM_WORLD);
      if (rank == 0) {
        std::error_code ec;
        std::filesystem::create_directories(std::filesystem::path(wisdom).parent_path(), ec);
        if (!fftw_export_wisdom_to_filename(wisdom.c_str())) spdlog::debug("could not save FFTW wisdom to {}", wisdom);
      }
    }
  }
  ~FftwMpiEngine() override {
    std::lock_guard<std::mutex> lock(detail::fftw_planner_mutex());
    fftw_destroy_plan(forward_);
    fftw_destroy_plan(backward_);
  }
  void forward(TensorField& f) override {
    for (int c = 0; c < TensorField::kComponents; ++c)
      fftw_mpi_execute_dft_r2c(forward_, f.component(c), reinterpret_cast<fftw_complex*>(f.component(c)));
  }
  void backward(TensorField& f) override {
    for (int c = 0; c < TensorField::kComponents; ++c)
      fftw_mpi_execute_dft_c2r(backward_, reinterpret_cast<fftw_complex*>(f.component(c)), f.component(c));
  }
  std::string name() const override { return "fftw-mpi"; }

 private:
  fftw_plan forward_ = nullptr, backward_ = nullptr;
};

}  // namespace

GridShape mpi_slab(const GridShape& shape) {
  {
    std::lock_guard<std::mutex> lock(detail::fftw_planner_mutex());
    init_fftw_mpi();
  }
  ptrdiff_t local_planes = 0, first_plane = 0, local_ky = 0, first_ky = 0;
  const ptrdiff_t complex_count = fftw_mpi_local_size_3d_transposed(
      static_cast<ptrdiff_t>(shape.n[2]), static_cast<ptrdiff_t>(shape.n[1]),
      static_cast<ptrdiff_t>(shape.complex_x()), MPI_COMM_WORLD, &local_planes, &first_plane, &local_ky, &first_ky);
  GridShape slab = shape;
  slab.z_begin = static_cast<std::size_t>(first_plane);
  slab.z_count = static_cast<std::size_t>(local_planes);
  slab.spectrum_transposed = true;
  slab.ky_begin = static_cast<std::size_t>(first_ky);
  slab.ky_count = static_cast<std::size_t>(local_ky);
  slab.min_component_doubles = std::max<std::size_t>(2 * static_cast<std::size_t>(complex_count), 8);
  return slab;
}

std::unique_ptr<FftEngine> make_fftw_mpi_engine(const GridShape& slab, TensorField& scratch, Planning planning,
                                                int threads, const std::string& wisdom_file) {
  return std::make_unique<FftwMpiEngine>(slab, scratch, planning, threads, wisdom_file);
}

}  // namespace sfrc::fft
