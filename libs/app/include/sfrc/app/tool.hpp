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
  CostModel estimate;
  std::vector<std::pair<std::string, std::string>> flags;  // extra boolean flags: name, help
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
  // computing): unknown keys are reported, and with --check the tool stops here, exit 0.
  void config_complete();
};

using ToolMain = std::function<Json(Invocation&)>;

// Refuses an output file that would destroy data: one that resolves to an input or the
// configuration file (the same path through ".." or links, or a hard link of it), an existing
// path that is not a regular file (a folder, a device), or one whose ParaView companion (.xdmf)
// is the output itself, an input or an input's companion. Errors name -o, the value and why.
void check_output_file(const std::string& output, const std::vector<std::string>& inputs,
                       const std::string& config_path = "");



// Returns the process exit code: 0 on success, 1 on an sfrc::Error, 2 on a usage error.
int run_tool(int argc, char** argv, const ToolInfo& info, const ToolMain& main);

}  // namespace sfrc::app
