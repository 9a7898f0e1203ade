#pragma once
// Files of kind `packing` and `model` (docs/file-formats.md), with XDMF companions: particles
// as a Polyvertex grid (radius, phase as point arrays), bonds as Polyline cells (kind).
#include <cstdint>
#include <string>
#include <vector>

#include "sfrc/pack/packing.hpp"

namespace sfrc::pack {

// A packing with the phase of each particle and the kind of each bond (paper sec. 3.4).
struct Model {
  Packing packing;
  std::vector<std::uint8_t> phase;  // [n]: 0 matrix, 1 fibre (glass)
  std::vector<std::uint8_t> kind;   // [m]: 0 matrix-matrix, 1 fibre-fibre, 2 interface
  // The fibre surface at each interface bond (kind 2, in bond order): the unit normal of the
  // fibre's surface nearest the bond's midpoint, pointing out of the fibre (radial from the
  // axis on the mantle, along the axis on an end cap). Empty in files written before it.
  std::vector<double> interface_normal;  // [k][3]
  double interface_area = 0;              // fibre surface inside the box, m^2 (0: unknown)
};

struct FileInfo {
  std::string tool, command_line, config_yaml;
};

// Writes atomically (temporary name, renamed when complete), then the .xdmf companion.
// `quality` (optional) adds the quality figures as attributes and /quality datasets.
void write_packing(const std::string& path, const Packing& packing, const FileInfo& info,
                   const Quality* quality = nullptr);
void write_model(const std::string& path, const Model& model, const FileInfo& info,
                 const std::vector<std::pair<std::string, double>>& attributes = {});

// Read with validation: kind, datasets, shapes, units, pairs in range with i < j, centres in
// the box, positive radii; errors name the file and the dataset.
Packing read_packing(const std::string& path);
Model read_model(const std::string& path);

}  // namespace sfrc::pack
