#include "sfrc/fft/split_transforms.hpp"

#include <fftw3.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <vector>

#include "fftw_planner.hpp"
#include "sfrc/core/error.hpp"

namespace sfrc::fft {

namespace {

struct FftwBuffer {
  double* p = nullptr;
  explicit FftwBuffer(std::size_t doubles) : p(static_cast<double*>(fftw_malloc(sizeof(double) * std::max<std::size_t>(doubles, 2)))) {
    if (!p) throw std::bad_alloc();
    std::fill(p, p + std::max<std::size_t>(doubles, 2), 0.0);
  }
  ~FftwBuffer() { fftw_free(p); }
  FftwBuffer(FftwBuffer&& o) noexcept : p(o.p) { o.p = nullptr; }
  FftwBuffer(const FftwBuffer&) = delete;
};

fftw_complex* as_complex(double* p) { return reinterpret_cast<fftw_complex*>(p); }

// Lines per block of the line pass: the block (6 components x nz lines) should stay in cache,
// and each gathered run (one row of the block, `w` complex numbers from one x-y plane) should
// be long: with 7 lines (112 bytes, sized for the second-level cache) 384^3 ran 1.07x the
// separate passes, with 32 (512 bytes) 0.77x (docs/benchmarks.md).
std::size_t line_block(std::size_t nz, std::size_t nxc, std::size_t requested) {
  std::size_t w = requested;
  if (w == 0) w = std::max<std::size_t>(32, (256 * 1024) / (6 * 16 * std::max<std::size_t>(nz, 1)));
  return std::clamp<std::size_t>(w, 1, nxc);
}

}  // namespace

struct SplitTransforms::Impl {
  GridShape shape;
  int threads = 1;
  std::size_t plane = 0, width = 1;  // doubles per plane; lines per block
  struct Work {
    std::vector<FftwBuffer> a, b, block;  // 6 each: input plane, output plane, line block
  };
  std::vector<Work> work;
  fftw_plan plane_r2c = nullptr, plane_c2r = nullptr;
  std::array<fftw_plan, 2> line_forward{}, line_backward{};  // blocks of `width` lines, and the remainder
  std::size_t remainder = 0;

  ~Impl() {
    std::lock_guard<std::mutex> lock(detail::fftw_planner_mutex());
    for (fftw_plan p : {plane_r2c, plane_c2r, line_forward[0], line_forward[1], line_backward[0], line_backward[1]})
      if (p) fftw_destroy_plan(p);
  }
};

SplitTransforms::SplitTransforms(const GridShape& s, Planning planning, int threads, const std::string& wisdom,
                                 std::size_t lines_per_block)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.shape = s;
  m.threads = std::max(1, threads);
  const std::size_t nx = s.n[0], ny = s.n[1], nz = s.n[2], nxc = s.complex_x();
  m.plane = ny * s.padded_x();
  m.width = line_block(nz, nxc, lines_per_block);
  m.remainder = nxc % m.width;
  m.work.resize(static_cast<std::size_t>(m.threads));
  for (auto& w : m.work)
    for (int c = 0; c < 6; ++c) {
      w.a.emplace_back(m.plane);
      w.b.emplace_back(m.plane);
      w.block.emplace_back(2 * nz * m.width);
    }
  std::lock_guard<std::mutex> lock(detail::fftw_planner_mutex());
  // Plans on thread 0's buffers, executed on every thread's (same alignment: fftw_malloc).
  const unsigned flags = planning == Planning::measure ? FFTW_MEASURE : FFTW_ESTIMATE;
  if (planning == Planning::measure && !wisdom.empty()) fftw_import_wisdom_from_filename(wisdom.c_str());
  static const bool threads_ok = fftw_init_threads() != 0;
  if (threads_ok) fftw_plan_with_nthreads(1);  // each thread runs its own plane or block
  double* a = m.work[0].a[0].p;
  double* b = m.work[0].b[0].p;
  m.plane_r2c = fftw_plan_dft_r2c_2d(int(ny), int(nx), b, as_complex(b), flags);
  m.plane_c2r = fftw_plan_dft_c2r_2d(int(ny), int(nx), as_complex(a), a, flags);
  const int n = int(nz);
  auto lines = [&](std::size_t count, int sign) {
    fftw_complex* blk = as_complex(m.work[0].block[0].p);
    return fftw_plan_many_dft(1, &n, int(count), blk, nullptr, int(count), 1, blk, nullptr, int(count), 1, sign, flags);
  };
  m.line_forward[0] = lines(m.width, FFTW_FORWARD);
  m.line_backward[0] = lines(m.width, FFTW_BACKWARD);
  if (m.remainder) {
    m.line_forward[1] = lines(m.remainder, FFTW_FORWARD);
    m.line_backward[1] = lines(m.remainder, FFTW_BACKWARD);
  }
  if (!m.plane_r2c || !m.plane_c2r || !m.line_forward[0] || !m.line_backward[0] ||
      (m.remainder && (!m.line_forward[1] || !m.line_backward[1])))
    throw Error("FFTW could not make the split (plane and line) plans for this grid");
  if (planning == Planning::measure && !wisdom.empty()) fftw_export_wisdom_to_filename(wisdom.c_str());
}

SplitTransforms::~SplitTransforms() = default;

int SplitTransforms::threads() const { return impl_->threads; }

std::size_t SplitTransforms::bytes() const {
  const Impl& m = *impl_;
  return m.work.size() * 6 * sizeof(double) * (2 * m.plane + 2 * m.shape.n[2] * m.width);
}

void SplitTransforms::plane_pass(TensorField& in, Input input, TensorField* out, const PlaneKernel& kernel) {
  run_planes(in, input, out, kernel, 1.0);
}

void SplitTransforms::inverse_planes(TensorField& field, double scale) {
  run_planes(field, Input::spectral_keep_real, nullptr, PlaneKernel{}, scale);
}

void SplitTransforms::run_planes(TensorField& in, Input input, TensorField* out, const PlaneKernel& kernel, double scale) {
  Impl& m = *impl_;
  const std::size_t nx = m.shape.n[0], ny = m.shape.n[1], nz = m.shape.n[2], px = m.shape.padded_x();
  const std::size_t plane = m.plane;
#pragma omp parallel num_threads(m.threads)
  {
    const int t = omp_get_thread_num();
    Impl::Work& w = m.work[static_cast<std::size_t>(t)];
#pragma omp for schedule(static)
    for (std::size_t k = 0; k < nz; ++k) {
      const double* src[6];
      double* dst[6];
      for (int c = 0; c < 6; ++c) {
        double* p = in.component(c) + k * plane;
        dst[c] = w.b[c].p;
        if (input == Input::real) {
          src[c] = p;
          continue;
        }
        double* a = w.a[c].p;
        std::copy(p, p + plane, a);
        fftw_execute_dft_c2r(m.plane_c2r, as_complex(a), a);
        src[c] = a;
        if (input == Input::spectral_keep_real)
          for (std::size_t j = 0; j < ny; ++j) {
            if (scale == 1.0)
              std::copy(a + j * px, a + j * px + nx, p + j * px);
            else
              for (std::size_t i = 0; i < nx; ++i) p[j * px + i] = scale * a[j * px + i];
            std::fill(p + j * px + nx, p + (j + 1) * px, 0.0);  // padding stays zero
          }
      }
      if (!out) continue;
      kernel(k, t, src, dst);
      for (int c = 0; c < 6; ++c) {
        fftw_execute_dft_r2c(m.plane_r2c, dst[c], as_complex(dst[c]));
        std::copy(dst[c], dst[c] + plane, out->component(c) + k * plane);
      }
    }
  }
}

void SplitTransforms::line_pass(TensorField& field, const LineKernel& kernel) {
  Impl& m = *impl_;
  const std::size_t ny = m.shape.n[1], nz = m.shape.n[2], nxc = m.shape.complex_x();
  const std::size_t blocks = (nxc + m.width - 1) / m.width;
#pragma omp parallel num_threads(m.threads)
  {
    Impl::Work& w = m.work[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(static)
    for (std::size_t index = 0; index < ny * blocks; ++index) {
      const std::size_t ky = index / blocks, kx0 = (index % blocks) * m.width;
      const std::size_t count = std::min(m.width, nxc - kx0);
      const int which = count == m.width ? 0 : 1;
      std::complex<double>* blk[6];
      for (int c = 0; c < 6; ++c) {
        blk[c] = reinterpret_cast<std::complex<double>*>(w.block[c].p);
        const std::complex<double>* s = field.spectrum(c);
        for (std::size_t kz = 0; kz < nz; ++kz) {
          const std::complex<double>* row = s + (kz * ny + ky) * nxc + kx0;
          std::copy(row, row + count, blk[c] + kz * count);
        }
        fftw_execute_dft(m.line_forward[which], as_complex(w.block[c].p), as_complex(w.block[c].p));
      }
      kernel(ky, kx0, count, blk);
      for (int c = 0; c < 6; ++c) {
        fftw_execute_dft(m.line_backward[which], as_complex(w.block[c].p), as_complex(w.block[c].p));
        std::complex<double>* s = field.spectrum(c);
        for (std::size_t kz = 0; kz < nz; ++kz)
          std::copy(blk[c] + kz * count, blk[c] + (kz + 1) * count, s + (kz * ny + ky) * nxc + kx0);
      }
    }
  }
}

}  // namespace sfrc::fft
