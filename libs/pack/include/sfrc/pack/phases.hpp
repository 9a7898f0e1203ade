#pragma once
// The phase of each particle from the fibres (paper sec. 3.4, Fig. 10b): glass when its centre
// lies inside a fibre (distance to the axis <= radius, within the fibre's length; periodic
// images of the fibres included when the fibre box is periodic), matrix otherwise; bonds are
// matrix-matrix, fibre-fibre or interface.
#include <cstdint>
#include <string>
#include <vector>

#include "sfrc/core/cost.hpp"
#include "sfrc/micro/fibres.hpp"
#include "sfrc/pack/packing.hpp"
#include "sfrc/pack/packing_file.hpp"

namespace sfrc::pack {

// How the fibre box maps onto the packing box: `same` requires equal boxes (origin and size
// within a relative tolerance); `scale` maps the fibre box onto the packing box by a uniform
// scaling (their shapes must agree), which keeps the fibre volume fraction.
enum class BoxMapping { same, scale };

struct PhaseSettings {
  BoxMapping mapping = BoxMapping::same;
  double tolerance = 1e-6;  // relative, on box edges
  int threads = 0;
  std::string packing_name = "packing", fibres_name = "fibres";  // for messages
};

struct PhaseReport {
  std::size_t glass = 0, matrix = 0;
  std::size_t bonds_matrix = 0, bonds_fibre = 0, bonds_interface = 0;
  double volume_fraction = 0.0;         // particle-based Vf: glass sphere volume / all spheres
  double number_fraction = 0.0;         // glass particles / all particles
  double fibre_volume_fraction = 0.0;   // of the fibres (exact)
  double scale = 1.0;                   // fibre box -> packing box
  double seconds = 0.0;                 // assignment only
};

// Phase of each point xyz[3 i..] (0 matrix, 1 glass) against fibres already in the points'
// frame: a cell list over the box holds every fibre image that reaches each cell.
std::vector<std::uint8_t> point_phases(const double* xyz, std::size_t n, const micro::FibreSet& fibres,
                                       int threads = 0);

// Maps the fibres onto the packing's box (checks them per settings.mapping); throws an
// sfrc::Error naming both files and both boxes when they do not match.
micro::FibreSet map_fibres(const micro::FibreSet& fibres, const Box& box, const PhaseSettings& settings,
                           double* scale = nullptr);

// Phases, bond kinds, the fibre surface's normal at each interface bond and the fibre surface
// inside the box (Model::interface_normal, interface_area; docs/file-formats.md, kind model).
Model assign_phases(const Packing& packing, const micro::FibreSet& fibres, const PhaseSettings& settings = {},
                    PhaseReport* report = nullptr);

// Bond kinds from phases: 0 if both matrix, 1 if both glass, 2 otherwise.
std::vector<std::uint8_t> bond_kinds(const std::vector<std::uint32_t>& pairs, const std::vector<std::uint8_t>& phase);

// sfrc-phases's cost: the distance of every particle to the nearest fibre axis.
CostEstimate phases_cost(const Config& config, const InputSizes& inputs);

}  // namespace sfrc::pack
