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

// The work folder of an output path: "<dir>/.<name>.work".
std::string work_folder(const std::string& output);

}  // namespace sfrc::dem
