#pragma once
// The command line every sfrc tool shares (docs/user-guide.md):
//   sfrc-<tool> [CONFIG.yaml] [inputs...] -o OUTPUT [--set key=value]... [--json] [-v|-q]
// A tool provides its description and a function from an Invocation to a JSON summary;
// run_tool() handles parsing, logging, errors (one line, non-zero exit) and --json output.
#include <functional>
#include <string>
#include <vector>

#include "sfrc/core/config.hpp"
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

// Returns the process exit code: 0 on success, 1 on an sfrc::Error, 2 on a usage error.
int run_tool(int argc, char** argv, const ToolInfo& info, const ToolMain& main);

}  // namespace sfrc::app
