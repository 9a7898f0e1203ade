#pragma once
// Building a DEM model from a packing (kind `packing`: one material) or a phase model (kind
// `model`: phases and bond kinds): particles sorted along a Hilbert curve (neighbours in space
// become neighbours in memory), bonds renumbered, sorted and turned into cohesive beams with
// the parameters of their kind. Bonds that cross a periodic face of the packing are dropped (the
// DEM specimen is a free block; the count is reported), and so are particles not connected to
// the largest bonded cluster (a floating pair would make the static problem singular).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sfrc/dem/model/phase_laws.hpp"
#include "sfrc/dem/model/model.hpp"

namespace sfrc::dem {

struct Geometry {
  std::array<double, 3> origin{0, 0, 0}, size{0, 0, 0};
  std::array<bool, 3> periodic{false, false, false};
  double compacity = 0;
};

// The particles and bonds of an input file, before any physics.
struct Specimen {
  Geometry box;
  std::vector<double> position, radius;  // [n][3], [n]
  std::vector<std::uint8_t> phase;       // [n] (all 0 for a packing)
  std::vector<std::uint32_t> pairs;      // [m][2]
  std::vector<std::uint8_t> kind;        // [m] 0 matrix, 1 fibre, 2 interface
  // The fibre surface's outward unit normal at each interface bond, in bond order ([k][3], k the
  // bonds of kind 2; empty when the file has none) and the fibre surface area (m^2, 0: unknown).
  std::vector<double> interface_normal;
  double interface_area = 0;
  bool has_phases = false;               // a `model` file
  std::string source;
};
// Reads a file of kind packing or model (the kind decides); errors name the file.
Specimen read_specimen(const std::string& path);

struct BuildOptions {
  bool sort = true;                   // Hilbert order
  bool mass_from_compacity = true;    // particle density = material density / compacity
  // Bonds whose two particles lie on either side of the plane x[split_axis] = split_at are not
  // made beams: they go to BuildReport::split_pairs (for a bond physics, e.g. interface links).
  int split_axis = -1;
  double split_at = 0;  // m
  // Bonds of this kind (2: the fibre/matrix interface) go to split_pairs too, but those of a
  // particle that has no other kind of bond stay beams; -1: none.
  int split_kind = -1;
};

struct BuildReport {
  std::size_t particles = 0, bonds = 0;
  std::array<std::size_t, 3> bonds_by_kind{0, 0, 0};
  std::size_t dropped_periodic = 0;
  std::size_t dropped_particles = 0, dropped_clusters = 0;  // not connected to the largest cluster
  double compacity = 0, density_scale = 1;
  std::size_t bytes = 0;  // particles and bonds
  std::vector<std::uint32_t> split_pairs;  // [k][2] solver indices, the first below the plane
  std::vector<std::uint8_t> split_kind;    // [k] bond kind
  std::vector<std::uint32_t> split_source; // [k] index of the bond in the specimen
};

// laws[kind], densities[phase] (kg/m^3; 0 allowed for static solvers: unit density is used).
Model build_model(const Specimen& specimen, const std::vector<BeamLaw>& laws, const std::array<double, 2>& densities,
                  const BuildOptions& options = {}, BuildReport* report = nullptr);

}  // namespace sfrc::dem
