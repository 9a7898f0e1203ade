#pragma once
// What sfrc-fft writes: a file of kind `effective` (model "fft", docs/file-formats.md) with the
// effective stiffness, the solver's record per load case and, on request, the local fields of
// the first load case; and the memory a homogenisation needs per voxel.
#include <string>
#include <vector>

#include "sfrc/core/cost.hpp"
#include "sfrc/core/json.hpp"
#include "sfrc/fft/settings.hpp"

namespace sfrc::io {
class File;
}

namespace sfrc::fft {

// Bytes per voxel: the fields the scheme keeps (6 components of 8 bytes each), the phase byte
// and, with composite voxels, the fibre fraction (float).
double bytes_per_voxel(const SolverSettings& solver, bool composite_voxels);

// An error naming max_iterations of `source` when a load case did not reach the tolerance.
void require_converged(const Homogenisation& h, const FftSettings& s, const std::string& source);

// The result in /effective/fft (constants, C, iterations, residual, timings, the scheme, operator
// and load set, the peak memory measured) with a group per load case; returns the --json model.
Json write_effective_fft(io::File& file, const Homogenisation& h, const FftSettings& s, double peak_memory_bytes);

// The local strain and stress of the first load case (a solve of its own; Mandel components,
// float32, [nz][ny][nx][6]), whole on process 0 (gathered from the slabs when distributed).
struct LocalFields {
  std::string load_case;
  std::vector<float> strain, stress;
};
LocalFields solve_local_fields(const MaterialGrid& mg, const FftSettings& s);
// /fields with them, and their XDMF companion beside `output`.
void write_local_fields(io::File& file, const MaterialGrid& mg, const LocalFields& fields);
void write_local_fields_xdmf(const std::string& output, const MaterialGrid& mg);

// sfrc-fft's cost on a grid of inputs.voxels per edge: an iteration costs ~0.95 FFT pairs with
// the fused sweeps, 0.87 s at 256^3 on one core here (docs/benchmarks.md): 2.2e-9 s x V log2 V;
// 65 iterations per strain case at 1e-5..1e-6 (90 under stress loading).
CostEstimate homogenisation_cost(const Config& config, const InputSizes& inputs);

}  // namespace sfrc::fft
