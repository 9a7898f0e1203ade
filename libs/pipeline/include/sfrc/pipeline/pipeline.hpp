#pragma once
// A pipeline (docs/user-guide.md, "sfrc-run and pipelines"): parameters, a sweep over some of them, and steps that run
// a tool on a configuration (`with`) and on the outputs of earlier steps (`inputs`).
//
//   name: quickstart
//   parameters: {voxels: [24, 32], seed: [1, 2], scale_ratio: 1.5}
//   sweep: {matrix: [voxels, seed], zip: [[a, b]]}
//   steps:
//     fibres: {tool: sfrc-fibres, with: {seed: "${seed}", scale_ratio: "${scale_ratio}"}}
//     grid:   {tool: sfrc-voxelise, inputs: [fibres], with: {voxels: "${voxels}"}}
//     table:  {tool: sfrc-post, inputs: [grid], gather: true, with: {report: convergence}}
//
// A step of a tool that runs distributed (sfrc-fft; sfrc-dem with PETSc) may take `ranks: N`: it then runs as
// `LAUNCHER -n N TOOL ...`, the launcher `mpirun` unless `launcher:` names another ("srun",
// "mpiexec --oversubscribe"); its threads are the step's share of the cores over N.
//
// A step runs once per combination of the swept parameters it depends on: those its `with`
// refers to, and those of its inputs. A gather step runs once over all of its inputs' runs
// (`members` in its configuration lists each input's parameter values).
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sfrc::pipeline {

struct Job {
  std::string step;
  std::string tool;
  std::map<std::string, std::string> member;  // swept parameter -> value (YAML text)
  std::string config_yaml;                    // resolved `with` block
  std::vector<std::size_t> inputs;            // jobs whose outputs are the inputs, in order
  bool gather = false;
  int ranks = 1;                              // MPI processes
  std::vector<std::string> launcher;          // program and its arguments, before "-n ranks"
  std::string key;                            // content hash: tool version, config, inputs' keys, ranks
  std::string label() const;                  // "grid[voxels=32 seed=1]"
};

struct Plan {
  std::string name;
  std::string source;
  std::vector<Job> jobs;  // in dependency order
};

// Loads and expands a pipeline. `overrides` are "key=value": a top-level key names a parameter
// (--set voxels=[32,64]); any other path addresses the document (--set steps.fft.with.tolerance=1e-5).
// `tool_version(tool)` gives the version string that enters each job's key.
// Errors name the file and the field: unknown step in inputs, a cycle, a sweep parameter that no
// step uses, a reference to an unknown parameter, zip lists of different lengths, ranks that are
// not a whole number in [1, kMaxRanks] or that a tool without distributed runs is given.
inline constexpr int kMaxRanks = 65536;
// The tools that run distributed under an MPI launcher.
bool runs_distributed(const std::string& tool);
Plan load_plan(const std::string& path, const std::vector<std::string>& overrides,
               const std::function<std::string(const std::string&)>& tool_version);

}  // namespace sfrc::pipeline
