#pragma once
// What a tool expects a job to cost before it runs: each tool's cost model sits beside its
// code and answers `--check --estimate` (sfrc-run --dry-run asks every job's tool), from its
// configuration and the sizes of its inputs, which the configurations of the steps that make
// those inputs give (the inputs themselves need not exist yet).
#include <exception>
#include <functional>
#include <string>

#include "sfrc/core/config.hpp"

namespace sfrc {

struct CostEstimate {
  double seconds = 0.5;  // wall time on one core of this kind of machine (docs/benchmarks.md)
  double bytes = 5e7;    // peak memory (of each process, for a distributed run)
};

struct InputSizes {
  double particles = 10000;  // of the specimen (a packing or a phase model)
  double voxels = 128;       // per edge of the grid
  double processes = 1;      // of a distributed run (sfrc-run's ranks): the cost is per process
};

using CostModel = std::function<CostEstimate(const Config& config, const InputSizes& inputs)>;

// A number of the configuration for a cost model (a quantity's SI value), or `fallback` when the
// key is absent or not a number (the tool's own reading reports that).
inline double cost_number(const Config& c, const std::string& key, double fallback) {
  if (!c.has(key)) return fallback;
  try {
    return parse_quantity(c.string(key)).value;
  } catch (const std::exception&) {
    return fallback;
  }
}

}  // namespace sfrc
