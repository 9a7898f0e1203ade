#pragma once
// Voxel grids of a fibre set (paper sec. 3.4): a phase per voxel by sampling the voxel centre,
// and optionally the exact fibre volume fraction per voxel ("composite voxels", Kabel, Merkert
// & Schneider 2015): for grid-aligned cylinders it factorises into the axial overlap times the
// area of disk and square, both computed exactly.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sfrc/core/cost.hpp"
#include "sfrc/micro/fibres.hpp"

namespace sfrc::micro {

struct Grid {
  std::array<std::size_t, 3> cells{0, 0, 0};  // nx, ny, nz
  std::array<double, 3> spacing{0, 0, 0};     // m
  std::array<double, 3> origin{0, 0, 0};      // m
  std::array<bool, 3> periodic{true, true, true};
  std::vector<std::uint8_t> phase;            // [planes][ny][nx], 0 matrix, 1 fibre
  std::vector<float> fibre_fraction;          // same layout; empty unless requested
  // The z planes held: all of them, or a process's slab (read_grid_planes): stored plane p is
  // the grid's plane (z_first + p) mod nz.
  std::size_t z_first = 0;
  std::size_t size() const { return cells[0] * cells[1] * cells[2]; }
  std::size_t index(std::size_t i, std::size_t j, std::size_t k) const { return (k * cells[1] + j) * cells[0] + i; }
  double phase_fraction() const;     // share of fibre voxels
  double fraction_mean() const;      // mean of fibre_fraction (NaN when absent)
};

struct VoxeliseSettings {
  std::size_t voxels = 128;      // voxels along the longest box edge
  bool composite = false;        // also compute fibre_fraction
  int threads = 0;               // 0: OpenMP default
};

// The grid covers the fibres' box; voxels are cubes of edge (longest edge / voxels) as nearly as
// the other edges allow (their counts are rounded, their spacing adjusted to fit exactly).
Grid voxelise(const FibreSet& fibres, const VoxeliseSettings& settings);

// Files of kind `grid` (docs/file-formats.md), with an XDMF companion.
struct GridFileInfo {
  std::string tool, command_line, config_yaml;
  double volume_fraction_exact = 0.0;
};
void write_grid(const std::string& path, const Grid& grid, const GridFileInfo& info);
Grid read_grid(const std::string& path);
// The planes z_first, z_first + 1, ... (planes of them, wrapped modulo nz: a slab with halo
// planes) of a grid file; cells, spacing and the rest as read_grid.
Grid read_grid_planes(const std::string& path, long z_first, std::size_t planes);
// The grid's cells (nx, ny, nz) from its file, nothing else read.
std::array<std::size_t, 3> grid_cells(const std::string& path);

// sfrc-voxelise's cost: centre sampling and, with composite voxels, the fraction per voxel.
CostEstimate voxelise_cost(const Config& config, const InputSizes& inputs);

}  // namespace sfrc::micro
