#pragma once
// Random close packings of spheres for the equivalent continuous domain of the DEM (paper
// sec. 3.1): Gaussian polydispersity, a target compacity (0.64), walls or periodic faces, and
// cohesive bonds where L_ij <= (1 + eps)(R_i + R_j) (paper eq. 2). Structure of arrays.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "sfrc/core/cost.hpp"
#include "sfrc/core/config.hpp"
#include "sfrc/core/error.hpp"

namespace sfrc::pack {

// An axis-aligned box; each face pair is a plane wall or periodic.
struct Box {
  std::array<double, 3> origin{0, 0, 0};  // m
  std::array<double, 3> size{1e-3, 1e-3, 1e-3};  // m
  std::array<bool, 3> periodic{false, false, false};
  double volume() const { return size[0] * size[1] * size[2]; }
};

// Spheres and their bonds.
struct Packing {
  Box box;
  std::vector<double> position;      // [n][3] m
  std::vector<double> radius;        // [n] m
  std::vector<std::uint32_t> pairs;  // [m][2], i < j, sorted
  double epsilon = 0.0;              // bonding tolerance of eq. 2
  std::uint64_t seed = 0;

  std::size_t size() const { return radius.size(); }
  std::size_t bonds() const { return pairs.size() / 2; }
  double compacity() const;     // sum of sphere volumes / box volume
  double coordination() const;  // 2 m / n (0 for n = 0)
};

struct PackSettings {
  Box box;
  std::size_t particles = 10000;      // target count; 0: from mean_radius
  double mean_radius = 0.0;           // m, used when particles == 0
  double compacity = 0.64;
  double polydispersity = 0.3;        // coefficient of variation of the radii
  double truncation = 3.0;            // radii within mean (1 +- truncation CV), and >= 0.05 mean
  std::optional<double> coordination = 8.2;  // target mean bonds per particle, or
  std::optional<double> epsilon;             // a given tolerance
  std::uint64_t seed = 1;
  double overlap_tolerance = 1e-3;    // largest overlap / smaller radius accepted
  double start_compacity = 0.50;      // compacity of the first relaxation (growth starts there)
  int growth_stages = 0;              // relaxations between start_compacity and the target (0: direct)
  int max_iterations = 20000;         // FIRE iterations over all stages
  int threads = 0;                    // 0: OpenMP default
  std::size_t parallel_threshold = 50000;  // fewer particles: one thread (barriers cost more)
};

// Keys (docs/file-formats.md): particles | mean_radius, compacity, polydispersity, truncation,
// coordination | epsilon, seed, box_size [x, y, z], box_origin, periodic (bool or [bx, by, bz]),
// overlap_tolerance, start_compacity, growth_stages, max_iterations, threads, parallel_threshold.
PackSettings read_pack_settings(const Config& config);

// Quality of a packing (paper sec. 3.1).
struct Quality {
  std::size_t particles = 0, bonds = 0;
  double compacity = 0.0;             // sum of sphere volumes / box volume
  double coordination = 0.0;          // 2 m / n
  std::vector<std::size_t> coordination_histogram;  // [k]: particles with k bonds
  double max_overlap = 0.0;           // largest (Ri + Rj - Lij) / min(Ri, Rj) (walls: / Ri), >= 0
  double min_gap = 0.0;               // smallest Lij / (Ri + Rj) - 1 over bonds
  double max_gap = 0.0;               // largest over bonds (<= epsilon)
  std::array<double, 3> fabric{0, 0, 0};  // eigenvalues of <n n> over bonds, ascending (1/3 isotropic)
  std::size_t without_bonds = 0;
  double mean_radius = 0.0, min_radius = 0.0, max_radius = 0.0, radius_cv = 0.0;
};
Quality measure_quality(const Packing& packing, int threads = 0);

struct PackReport {
  Quality quality;
  int iterations = 0;                // FIRE iterations, all stages
  int neighbour_rebuilds = 0;
  std::size_t rattlers_moved = 0;    // particles without a bond moved onto their nearest neighbour
  std::size_t state_bytes = 0;       // peak working memory of the packer
  double seconds_relax = 0.0, seconds_bonds = 0.0, seconds_total = 0.0;
  int threads = 1;
};

// The error thrown when the target compacity is out of reach: `reached` is the highest
// compacity at which the relaxation met overlap_tolerance (by bisection from the jammed state).
class CompacityOutOfReach : public Error {
 public:
  CompacityOutOfReach(ErrorContext context, const std::string& problem, double reached)
      : Error(std::move(context), problem), reached(reached) {}
  double reached;
};

// Packs and bonds. Throws CompacityOutOfReach when the target is out of reach, sfrc::Error on
// other bad settings. Deterministic: the same settings give the same bits, whatever the thread
// count.
Packing pack(const PackSettings& settings, PackReport* report = nullptr);

// Bonds of eq. 2 for a given epsilon, or epsilon solved for a target coordination (exact: the
// midpoint between the gaps of ranks m and m + 1, m = round(z n / 2)). Particles left without
// a bond are moved along the line to their nearest neighbour until they touch it (they are
// free to: a rattler has no overlap in its cage); `moved` counts them. Replaces pairs.
void bond(Packing& packing, std::optional<double> coordination, std::optional<double> epsilon,
          int threads = 0, std::size_t* moved = nullptr);

// sfrc-pack's cost: 89-243 s for 10^6 particles on 2 cores, ~290 bytes per particle
// (docs/benchmarks.md).
CostEstimate pack_cost(const Config& config, const InputSizes& inputs);

}  // namespace sfrc::pack
