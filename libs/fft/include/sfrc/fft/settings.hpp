#pragma once
// sfrc-fft's configuration: materials per phase, scheme, operator, tolerance, load set.
#include <string>
#include <utility>

#include "sfrc/core/config.hpp"
#include "sfrc/core/names.hpp"
#include "sfrc/fft/solver.hpp"

namespace sfrc::fft {

struct FftSettings {
  SolverSettings solver;
  LoadSet load = LoadSet::all;
  int axis = 0;  // uniaxial
  std::vector<Isotropic> phases;  // 0 matrix, 1 fibre
  std::vector<std::string> phase_names;
  std::string composite = "auto";  // auto, none, laminate, voigt, reuss
  bool write_fields = false;
};

// The names of the schemes, Green operators and load sets in configurations and files.
inline constexpr NameTable kSchemeNames{Named<Scheme>{Scheme::eyre_milton, "eyre-milton"}, Named<Scheme>{Scheme::basic, "basic"},
                                        Named<Scheme>{Scheme::conjugate_gradient, "cg"}};
inline constexpr NameTable kGreenOperatorNames{Named<GreenOperator>{GreenOperator::continuous, "continuous"},
                                               Named<GreenOperator>{GreenOperator::willot, "willot"}};
inline constexpr NameTable kLoadSetNames{Named<LoadSet>{LoadSet::all, "all"}, Named<LoadSet>{LoadSet::normal, "normal"},
                                         Named<LoadSet>{LoadSet::uniaxial, "uniaxial"}};

// Keys: matrix, fibre (materials), scheme (eyre-milton, basic, cg), green_operator (continuous,
// willot), tolerance, max_iterations, memory (two-fields, one-field), load (all, normal,
// uniaxial), axis, passes (fused, separate), composite (auto, none, laminate, voigt, reuss), threads, planning
// (estimate, measure), reference_stiffness, fields (write local fields of the first load case).
FftSettings read_fft_settings(const Config& config);

// Builds the material grid from a grid file's phase (and fibre fraction) arrays: all its planes,
// or those from plane z_first (MaterialGrid::z_first).
MaterialGrid material_grid(const std::array<std::size_t, 3>& cells, const std::array<double, 3>& spacing,
                           std::vector<std::uint8_t> phase, std::vector<float> fraction, const FftSettings& s,
                           std::size_t z_first = 0);
// The planes a process reads: its slab of the FFTW-MPI decomposition (mpi_slab) with a halo
// plane on each side, or all of them on one process. {first plane (may be -1: wrapped), count}.
std::pair<long, std::size_t> planes_to_read(const std::array<std::size_t, 3>& cells, const parallel::Processes& processes);

}  // namespace sfrc::fft
