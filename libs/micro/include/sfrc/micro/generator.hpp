#pragma once
// Random aligned short fibres in a periodic cubic box (paper sec. 3.4): random sequential
// addition, then, past the jamming of RSA, batches of overlapping fibres relaxed apart. Or a
// single straight fibre centred in a non-periodic box (the bending specimen of sec. 5.1).
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "sfrc/core/cost.hpp"
#include "sfrc/core/config.hpp"
#include "sfrc/micro/fibres.hpp"

namespace sfrc {
class Rng;
}

namespace sfrc::micro {

// Fibre lengths: constant, a discrete table (lengths with weights), or a histogram (bin edges
// with counts, uniform within a bin), like the paper's Figure 2.
struct LengthDistribution {
  enum class Kind { constant, table, histogram };
  Kind kind = Kind::constant;
  std::vector<double> values;   // constant: {L}; table: lengths; histogram: bin edges
  std::vector<double> weights;  // table: one per length; histogram: one per bin
  double mean() const;          // number average (the paper's Ln)
  double max() const;
  double sample(Rng& rng) const;
};

struct GeneratorSettings {
  enum class Layout { random, single };
  Layout layout = Layout::random;
  std::array<double, 3> box_size{0, 0, 0};  // single: the box (m); random: scale_ratio x mean length
  double fibre_diameter = 10e-6;
  LengthDistribution lengths;  // default: constant shape_factor x diameter
  double volume_fraction = 0.157;
  double scale_ratio = 1.5;  // box edge / mean fibre length
  int axis = 0;
  double min_gap = 0.0;      // minimum surface distance between fibres
  std::uint64_t seed = 1;
  int rsa_attempts = 1000;      // random tries per fibre before RSA is declared jammed
  int relaxation_sweeps = 4000; // per batch of overlapping fibres before giving up
  // Non-periodic sub-volume cut from the periodic box (paper sec. 5.2).
  std::optional<std::array<double, 3>> subvolume_origin, subvolume_size;
};

// Keys: layout (random | single). random: fibre_diameter, shape_factor | fibre_length |
// length_distribution, volume_fraction, scale_ratio, axis, min_gap, seed, rsa_attempts,
// relaxation_sweeps, subvolume{origin, size}. single: box_size, fibre_diameter, axis,
// fibre_length (default the box edge along the axis); the keys of random are refused.
GeneratorSettings read_generator_settings(const Config& config);

struct GeneratorReport {
  std::size_t fibres = 0;
  std::size_t placed_by_rsa = 0;
  std::size_t placed_by_relaxation = 0;
  int relaxation_sweeps = 0;
  double rsa_jamming_fraction = 0.0;  // Vf when RSA jammed (0 if it never did)
  double seconds = 0.0;
};

// Throws sfrc::Error when the target is out of reach, with the highest fraction reached.
FibreSet generate_fibres(const GeneratorSettings& settings, GeneratorReport* report = nullptr);

// The part of a periodic set inside an axis-aligned box (not periodic): fibres clipped along
// their axis; fibres that stick out sideways are kept whole (consumers only ask about points
// inside the box), and the volume fraction counts only what is inside.
FibreSet cut_subvolume(const FibreSet& periodic, const std::array<double, 3>& origin,
                       const std::array<double, 3>& size);

// Smallest surface distance between any two fibres (periodic images included); +inf for < 2.
double minimum_surface_distance(const FibreSet& fibres);

// sfrc-fibres's cost: a fraction of a second and a few MB at any of the paper's sizes.
CostEstimate fibres_cost(const Config& config, const InputSizes& inputs);

}  // namespace sfrc::micro
