#include <fftw3.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/fft/engine.hpp"
#include "fftw_planner.hpp"

namespace sfrc::fft {

std::mutex& detail::fftw_planner_mutex() {
  static std::mutex m;
  return m;
}

namespace {

class FftwEngine final : public FftEngine {
 public:
  FftwEngine(const GridShape& s, TensorField& scratch, Planning planning, int threads, const std::string& wisdom)
      : wisdom_(wisdom) {
    std::lock_guard<std::mutex> lock(detail::fftw_planner_mutex());
    static const bool threads_ok = fftw_init_threads() != 0;
    if (threads_ok) fftw_plan_with_nthreads(std::max(1, threads));
    const unsigned flags = planning == Planning::measure ? FFTW_MEASURE : FFTW_ESTIMATE;
    if (planning == Planning::measure && !wisdom_.empty()) fftw_import_wisdom_from_filename(wisdom_.c_str());
    // One plan for one component (row-major dims z, y, x; in place, x padded), executed on each
    // of the 6 components with the new-array interface: measured here, planning a single
    // transform is 4x cheaper than a batch of 6 and the transforms are as fast (docs/benchmarks.md).
    const int dims[3] = {static_cast<int>(s.n[2]), static_cast<int>(s.n[1]), static_cast<int>(s.n[0])};
    double* data = scratch.component(0);
    auto* spectrum = reinterpret_cast<fftw_complex*>(data);
    forward_ = fftw_plan_dft_r2c(3, dims, data, spectrum, flags);
    backward_ = fftw_plan_dft_c2r(3, dims, spectrum, data, flags);
    if (!forward_ || !backward_) throw Error("FFTW could not make a plan for this grid");
    if (planning == Planning::measure && !wisdom_.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(std::filesystem::path(wisdom_).parent_path(), ec);
      if (!fftw_export_wisdom_to_filename(wisdom_.c_str())) spdlog::debug("could not save FFTW wisdom to {}", wisdom_);
    }
  }
  ~FftwEngine() override {
    std::lock_guard<std::mutex> lock(detail::fftw_planner_mutex());
    fftw_destroy_plan(forward_);
    fftw_destroy_plan(backward_);
  }
  void forward(TensorField& f) override {
    for (int c = 0; c < TensorField::kComponents; ++c)
      fftw_execute_dft_r2c(forward_, f.component(c), reinterpret_cast<fftw_complex*>(f.component(c)));
  }
  void backward(TensorField& f) override {
    for (int c = 0; c < TensorField::kComponents; ++c)
      fftw_execute_dft_c2r(backward_, reinterpret_cast<fftw_complex*>(f.component(c)), f.component(c));
  }
  std::string name() const override { return "fftw"; }

 private:
  fftw_plan forward_ = nullptr, backward_ = nullptr;
  std::string wisdom_;
};

}  // namespace

std::unique_ptr<FftEngine> make_fftw_engine(const GridShape& shape, TensorField& scratch, Planning planning,
                                            int threads, const std::string& wisdom_file) {
  return std::make_unique<FftwEngine>(shape, scratch, planning, threads, wisdom_file);
}

std::string default_wisdom_file() {
  if (const char* w = std::getenv("SFRC_FFTW_WISDOM"); w && *w) return w;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/sfrc/fftw-wisdom";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/sfrc/fftw-wisdom";
  return "";
}

}  // namespace sfrc::fft
