#pragma once
// The command line every sfrc tool shares (docs/user-guide.md):
//   sfrc-<tool> [CONFIG.yaml] [inputs...] -o OUTPUT [--set key=value]... [--json] [-v|-q]
// A tool provides its description and a function from an Invocation to a JSON summary;
// run_tool() handles parsing, logging, errors (one line, non-zero exit) and --json output.
#include <functional>
#include <string>
#include <vector>

#include "sfrc/core/config.hpp"
#include "sfrc/core/cost.hpp"
#include "sfrc/core/json.hpp"

namespace sfrc::parallel {
class MpiSession;
}

namespace sfrc::app {

struct ToolInfo {
  std::string name;          // "sfrc-meanfield"
  std::string summary;       // one line for --help
  std::string inputs_help;   // e.g. "FIBRES.h5: a file of kind fibres"
  int min_inputs = 0;        // positional inputs besides the YAML configuration
  int max_inputs = 0;
  bool needs_output = true;  // -o required
  std::string default_output;
  // What -o names: a file (checked by check_output_file before the tool runs: never an input,
  // nothing but a regular file overwritten, its .xdmf companion colliding with nothing), or a
  // folder the tool checks itself (sfrc-post).
  bool output_is_folder = false;
  // The tool's cost model (--check --estimate prints its answer as JSON); none: a small job.
  // A run whose estimated peak memory exceeds the memory it may use (memory_budget()) is refused
  // before it allocates, naming `size_keys`: the keys and inputs that set the size.
  CostModel estimate;
  std::string size_keys;
  std::vector<std::pair<std::string, std::string>> flags;  // extra boolean flags: name, help
  // An MPI process other than rank 0 (process_label: "rank 1 of 2"): it writes no output, so -o
  // is neither checked nor locked; it logs errors only, shows no progress and prints no --json.
  bool secondary_process = false;
  std::string process_label;  // in error messages when not empty
  // A distributed run: its processes, and how many of them share this machine's memory (the
  // memory check compares the cost model's bytes per process with the budget over them).
  int processes = 1;
  int processes_on_this_machine = 1;
};

struct Invocation {
  Config config;                    // the YAML file (or empty) with --set overrides applied
  std::string config_path;          // "" when no YAML file was given
  std::vector<std::string> inputs;  // positional arguments that are not the YAML file
  std::string output;               // -o
  std::string command_line;         // the whole command, for provenance
  bool json = false;
  std::vector<std::string> flags;   // extra flags given
  bool check_only = false;          // --check: validate the configuration, run nothing
  bool has_flag(const std::string& name) const;

  // Tools call this once they have read their whole configuration (before reading inputs or
  // computing): unknown keys are reported, with --check the tool stops here, exit 0, and a run
  // whose cost model expects more memory than memory_budget() is refused.
  void config_complete();

  // Set by run_tool from the ToolInfo.
  CostModel estimate;
  std::string size_keys;
  int processes = 1, processes_on_this_machine = 1;
};

// The memory a run may plan for, bytes: SFRC_MEMORY_BYTES when set (a batch job's limit), else
// the smaller of the machine's memory and its control group's limit (containers, Slurm).
double memory_budget();

// The sizes of a run's inputs as the cost models take them: the particles of a packing or a
// phase model, the voxels per edge of a grid; the defaults where an input is neither (or is not
// readable: the tool reports that itself).
InputSizes input_sizes(const std::vector<std::string>& inputs);

using ToolMain = std::function<Json(Invocation&)>;

// Refuses an output file that would destroy data: one that resolves to an input or the
// configuration file (the same path through ".." or links, or a hard link of it), an existing
// path that is not a regular file (a folder, a device), or one whose ParaView companion (.xdmf)
// is the output itself, an input or an input's companion. Errors name -o, the value and why.
void check_output_file(const std::string& output, const std::vector<std::string>& inputs,
                       const std::string& config_path = "");



// Returns the process exit code: 0 on success, 1 on an sfrc::Error, 2 on a usage error.
int run_tool(int argc, char** argv, const ToolInfo& info, const ToolMain& main);

// run_tool for a tool that runs on several processes under an MPI launcher: the session
// (parallel::MpiSession) for the tool's lifetime, a launch the build cannot serve refused as an
// error, the ToolInfo's process fields filled (ranks other than 0 secondary), and a run that
// fails on one process ending them all.
using DistributedToolMain = std::function<Json(Invocation&, const parallel::MpiSession&)>;
int run_distributed_tool(int argc, char** argv, ToolInfo info, const DistributedToolMain& main);

}  // namespace sfrc::app
