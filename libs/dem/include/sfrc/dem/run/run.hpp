#pragma once
// Running a scene end to end (what sfrc-dem does): inputs (a `packing` or `model` file and
// optionally a `calibration`), the model, the solver the scene names, the sensors' time series,
// snapshots, checkpoints and resume, and the output file: kind `run` (docs/file-formats.md) with
// an XDMF temporal collection for ParaView, or kind `effective` for the tensile result.
//
// Checkpoints (explicit solver; quasi-static between increments) go to a work folder beside the output (.<name>.work/) with the
// snapshots written so far; --resume continues from the last one to the same bits as an
// uninterrupted run. SIGINT and SIGTERM write a checkpoint and stop with an error naming
// --resume. The final file is written under a temporary name and renamed when complete.
#include <cstdint>
#include <string>
#include <vector>

#include "sfrc/core/cost.hpp"
#include "sfrc/core/json.hpp"
#include "sfrc/dem/scenes/scene.hpp"

namespace sfrc::dem {

struct RunOptions {
  std::vector<std::string> inputs;  // the specimen, and optionally a calibration file
  std::string output;
  bool resume = false;
  std::string tool = "sfrc-dem";
  std::string command_line;
  std::string config_yaml;          // the resolved configuration (provenance, checkpoint check)
  std::uint64_t interrupt_after = 0;  // stop as on SIGINT after so many steps of this run (tests)
};

// Runs the scene; returns the JSON summary (E, nu for the tensile scene, timings, solver data).
Json run_scene(const Scene& scene, const RunOptions& options);

// sfrc-dem's cost for a specimen of inputs.particles: linear-static, one solve (6.5e-5 s and
// 14.5 kB per particle); quasi-static, ~3 solves per increment, or under path following through
// a delamination ~2.5e-5 n^2 s (6 s at 600 particles, 42 s at 1,500, 85 s at 2,000, 760 s at
// 4,000: docs/validation.md; within a factor of 2 to 3); linear.solver: petsc per process of a
// distributed run (inputs.processes); explicit, ~6.4e6 particle-steps/s on one
// thread (about twice on two), 1,282 B per particle and a rough 8e4 steps per loading period (the
// true count depends on T1 / dt).
CostEstimate run_cost(const Config& config, const InputSizes& inputs);

// The work folder of an output path: "<dir>/.<name>.work".
std::string work_folder(const std::string& output);

}  // namespace sfrc::dem
