// FFT homogeniser: time per iteration against the FFTs it needs alone, memory per voxel, one vs
// two threads, iterations to 1e-6 for PA6/GF30, and iterations against the phase contrast.
// Usage: bench_fft [max N (default 128)] [--estimate] [--em] [--no-tables] [--only-max]
//        [--threads 1|2] [--fused-only] [--lines W (z lines per block of the fused line sweep)]
// (FFTW_MEASURE plans by default; --em: Eyre-Milton rows only; --only-max: N = max N only)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <omp.h>

#include "bench_common.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/core/progress.hpp"
#include "sfrc/fft/solver.hpp"
#include "sfrc/micro/generator.hpp"
#include "sfrc/micro/voxelise.hpp"

using namespace sfrc;

namespace {
fft::MaterialGrid rev(std::size_t n) {
  micro::GeneratorSettings gs;
  gs.lengths.values = {180e-6};
  const auto fibres = micro::generate_fibres(gs);
  micro::VoxeliseSettings vs;
  vs.voxels = n;
  micro::Grid g = micro::voxelise(fibres, vs);
  fft::MaterialGrid m;
  m.shape.n = g.cells;
  m.spacing = g.spacing;
  m.phase = g.phase;
  m.phases = {{2.03e9, 0.33}, {72.5e9, 0.22}};
  return m;
}
const char* name(fft::Scheme s) {
  return s == fft::Scheme::eyre_milton ? "eyre-milton" : s == fft::Scheme::basic ? "basic" : "cg";
}
}  // namespace

int main(int argc, char** argv) {
  log::init(-1);
  Progress::set_mode(Progress::Mode::silent);
  const std::size_t max_n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 128;
  bool measure = true, only_em = false, tables = true;
  int only_threads = 0;
  bool fused_only = false;
  std::size_t lines = 0;  // z lines per block of the fused line sweep (0: the default)
  std::size_t min_n = 64;
  for (int a = 2; a < argc; ++a) {
    if (std::strcmp(argv[a], "--estimate") == 0) measure = false;
    if (std::strcmp(argv[a], "--em") == 0) only_em = true;  // Eyre-Milton rows only
    if (std::strcmp(argv[a], "--no-tables") == 0) tables = false;  // skip the iteration tables
    if (std::strcmp(argv[a], "--only-max") == 0) min_n = max_n;
    if (std::strcmp(argv[a], "--fused-only") == 0) fused_only = true;
    if (std::strcmp(argv[a], "--lines") == 0 && a + 1 < argc) lines = std::strtoul(argv[++a], nullptr, 10);
    if (std::strcmp(argv[a], "--threads") == 0 && a + 1 < argc) only_threads = std::atoi(argv[++a]);
  }
  bench::print_header("sfrc-fft: time per iteration, memory, threads", argc, argv);
  std::printf("| N | scheme | fields | passes | threads | FFT pair s | iteration s | iteration / FFT pair | MiB | bytes/voxel |\n"
              "|---:|---|---:|---|---:|---:|---:|---:|---:|---:|\n");
  for (std::size_t n : {64u, 128u, 256u, 384u}) {
    if (n > max_n) break;
    if (n < min_n) continue;
    const fft::MaterialGrid g = rev(n);
    for (int threads : {1, 2}) {
      if (only_threads && threads != only_threads) continue;
      // The FFTs alone: one forward and one backward transform of a 6-component field.
      omp_set_num_threads(threads);  // fftw3_omp draws its threads from OpenMP
      fft::TensorField f(g.shape);
      auto engine = fft::make_fftw_engine(g.shape, f, measure ? fft::Planning::measure : fft::Planning::estimate, threads,
                                          measure ? fft::default_wisdom_file() : "");
      f.fill({1, 2, 3, 4, 5, 6});
      const int reps = n <= 128 ? 10 : 3;
      const double t0 = bench::now();
      for (int r = 0; r < reps; ++r) {
        engine->forward(f);
        engine->backward(f);
      }
      const double fft_pair = (bench::now() - t0) / reps;
      struct Variant {
        fft::Scheme scheme;
        bool single, fused;
      };
      for (Variant v : {Variant{fft::Scheme::eyre_milton, false, true}, Variant{fft::Scheme::eyre_milton, false, false},
                        Variant{fft::Scheme::eyre_milton, true, true}, Variant{fft::Scheme::eyre_milton, true, false},
                        Variant{fft::Scheme::basic, false, true}, Variant{fft::Scheme::conjugate_gradient, false, false}}) {
        if (only_em && v.scheme != fft::Scheme::eyre_milton) continue;
        if (fused_only && !v.fused) continue;
        fft::SolverSettings s;
        s.scheme = v.scheme;
        s.single_field = v.single;
        s.fused_passes = v.fused;
        s.lines_per_block = lines;
        s.threads = threads;
        s.tolerance = 1e-30;  // run a fixed number of iterations
        s.planning = measure ? fft::Planning::measure : fft::Planning::estimate;
        s.wisdom_file = measure ? fft::default_wisdom_file() : "";
        fft::LoadCase load;
        load.strain[0] = 1e-3;
        // Per iteration: the difference of two solves of different lengths, so that the set-up
        // and the final equilibrium check (one more FFT pair) cancel out.
        const int few = n <= 128 ? 5 : 2, many = n <= 128 ? 25 : 7;
        s.max_iterations = few;
        fft::Homogeniser h_few(g, s);
        const double t_few = h_few.solve(load).seconds;
        s.max_iterations = many;
        fft::Homogeniser h_many(g, s);
        const double t_many = h_many.solve(load).seconds;
        const double per_it = (t_many - t_few) / (many - few);
        const int fields = v.scheme == fft::Scheme::conjugate_gradient ? 4 : v.single ? 1 : 2;
        std::printf("| %zu | %s | %d | %s | %d | %.4f | %.4f | %.2f | %.0f | %.1f |\n", n, name(v.scheme), fields,
                    v.fused ? "fused" : "separate", threads, fft_pair,
                    per_it, per_it / fft_pair, h_many.bytes() / 1048576.0, double(h_many.bytes()) / double(g.shape.voxels()));
      }
    }
  }
  std::printf("\nPeak RSS: %.0f MiB\n\n", bench::peak_rss_mib());
  if (!tables) return 0;

  // Iterations to a relative tolerance of 1e-6, PA6/GF30 REV at 48^3 (3 normal load cases).
  std::printf("### Iterations to 1e-6 (PA6/GF30, 48^3, normal load cases)\n\n| scheme | iterations (3 cases) | E11 GPa | nu12 |\n|---|---:|---:|---:|\n");
  const fft::MaterialGrid g48 = rev(48);
  for (fft::Scheme scheme : {fft::Scheme::eyre_milton, fft::Scheme::basic, fft::Scheme::conjugate_gradient}) {
    fft::SolverSettings s;
    s.scheme = scheme;
    const auto h = fft::homogenise(g48, s, fft::LoadSet::normal);
    int it = 0;
    for (const auto& c : h.cases) it += c.iterations;
    const auto named = fft::named_constants(h);
    std::printf("| %s | %d | %.4f | %.4f |\n", name(scheme), it, named[0].second / 1e9, named[3].second);
  }

  // Iterations against contrast (one uniaxial / xx case, 32^3 REV, tolerance 1e-6).
  std::printf("\n### Iterations against phase contrast (32^3 REV, tolerance 1e-6, one load case)\n\n"
              "| contrast E_f/E_m | eyre-milton | basic | cg | sqrt(contrast) |\n|---:|---:|---:|---:|---:|\n");
  fft::MaterialGrid g32 = rev(32);
  for (double contrast : {10.0, 100.0, 1e3, 1e4}) {
    g32.phases = {{2.03e9, 0.33}, {2.03e9 * contrast, 0.22}};
    int its[3];
    int k = 0;
    for (fft::Scheme scheme : {fft::Scheme::eyre_milton, fft::Scheme::basic, fft::Scheme::conjugate_gradient}) {
      fft::SolverSettings s;
      s.scheme = scheme;
      s.max_iterations = 200000;
      fft::Homogeniser h(g32, s);
      fft::LoadCase load;
      load.strain[0] = 1e-3;
      its[k++] = h.solve(load).iterations;
    }
    std::printf("| %.0f | %d | %d | %d | %.1f |\n", contrast, its[0], its[1], its[2], std::sqrt(contrast));
  }
  return 0;
}
