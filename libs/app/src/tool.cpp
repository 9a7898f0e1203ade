#include "sfrc/app/tool.hpp"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "sfrc/core/error.hpp"
#include "sfrc/core/lock.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/core/progress.hpp"
#include "sfrc/core/version.hpp"
#include "sfrc/io/h5.hpp"
#include "sfrc/io/schema.hpp"
#include "sfrc/parallel/processes.hpp"

namespace sfrc::app {

bool Invocation::has_flag(const std::string& name) const {
  return std::find(flags.begin(), flags.end(), name) != flags.end();
}

namespace {
struct CheckedOnly {};  // thrown by config_complete() under --check
}  // namespace

void Invocation::config_complete() {
  config.check_unknown_keys();
  if (check_only) throw CheckedOnly{};
  if (!estimate) return;
  const double budget = memory_budget() / std::max(1, processes_on_this_machine);
  InputSizes sizes = input_sizes(inputs);
  sizes.processes = processes;
  const CostEstimate cost = estimate(config, sizes);
  if (cost.bytes > budget) {
    char need[64], have[64];
    std::snprintf(need, sizeof need, "%.3g GB", cost.bytes / 1e9);
    std::snprintf(have, sizeof have, "%.3g GB", budget / 1e9);
    throw Error(ErrorContext{config.source(), size_keys.empty() ? "(the problem size)" : size_keys,
                             std::string("about ") + need + " of memory", std::string("at most ") + have},
                std::string("the run would need more memory than the ") + have +
                    " it may use (this machine's memory, or SFRC_MEMORY_BYTES); nothing was written; "
                    "--check --estimate gives the cost");
  }
}

double memory_budget() {
  if (const char* set = std::getenv("SFRC_MEMORY_BYTES")) {
    char* end = nullptr;
    const double v = std::strtod(set, &end);
    if (end == set || *end != '\0' || !(v > 0))
      throw Error(ErrorContext{"(environment)", "SFRC_MEMORY_BYTES", set, "(0, inf) bytes"}, "not a memory size");
    return v;
  }
  double bytes = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
  std::ifstream cgroup("/sys/fs/cgroup/memory.max");  // cgroup v2; "max" when unlimited
  std::string limit;
  if (cgroup >> limit && limit != "max") {
    char* end = nullptr;
    const double v = std::strtod(limit.c_str(), &end);
    if (end != limit.c_str() && v > 0) bytes = std::min(bytes, v);
  }
  return bytes;
}

InputSizes input_sizes(const std::vector<std::string>& inputs) {
  InputSizes sizes;
  for (const auto& path : inputs) {
    try {
      const std::string kind = io::file_kind(path);
      const io::File file = io::File::open_read(path);
      if ((kind == "packing" || kind == "model") && file.exists("particles/radius")) {
        sizes.particles = static_cast<double>(file.info("particles/radius").shape.at(0));
      } else if (kind == "grid" && file.exists("grid/phase")) {
        double cells = 1;
        for (auto n : file.info("grid/phase").shape) cells *= static_cast<double>(n);
        sizes.voxels = std::cbrt(cells);
      }
    } catch (const std::exception&) {
      // Not an sfrc file, or not readable: the tool's own reading says so.
    }
  }
  return sizes;
}

namespace {
bool is_yaml(const std::string& path) {
  auto ends = [&](const std::string& ext) {
    return path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
  };
  return ends(".yaml") || ends(".yml");
}

std::string quote(const std::string& arg) {
  if (arg.find_first_of(" \t'\"$\\") == std::string::npos && !arg.empty()) return arg;
  std::string out = "'";
  for (char c : arg) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

void check_output_file(const std::string& output, const std::vector<std::string>& inputs,
                       const std::string& config_path) {
  namespace fs = std::filesystem;
  auto refuse = [&](const std::string& problem) {
    throw Error(ErrorContext{"(command line)", "-o", output, "a new file or a regular file that is no input"}, problem);
  };
  // The same file: one path resolved through ".." and symbolic links, or one inode (a hard link).
  auto same = [](const fs::path& a, const fs::path& b) {
    std::error_code ea, eb;
    const fs::path ca = fs::weakly_canonical(a, ea), cb = fs::weakly_canonical(b, eb);
    if (!ea && !eb && ca == cb) return true;
    return fs::exists(a, ea) && fs::exists(b, eb) && fs::equivalent(a, b, ea);
  };
  if (output.empty()) refuse("an empty path");
  const fs::path out(output);
  std::error_code ec;
  const fs::file_status st = fs::status(out, ec);
  if (fs::exists(st) && !fs::is_regular_file(st))
    refuse(fs::is_directory(st) ? "it is a folder" : "it exists and is not a regular file (a device?): nothing is written there");
  const fs::path companion = fs::path(output).replace_extension(".xdmf");
  if (same(companion, out)) refuse("its ParaView companion (.xdmf) would overwrite it: give the output another extension (.h5)");
  if (!config_path.empty() && same(out, config_path)) refuse("it is the configuration file " + config_path);
  for (const auto& in : inputs) {
    if (same(out, in)) refuse("it is the input " + in + ": the input would be lost");
    const fs::path in_companion = fs::path(in).replace_extension(".xdmf");
    if (same(companion, in) || same(companion, in_companion))
      refuse("its ParaView companion " + companion.string() + " is the input " + in + " or its companion: choose another name");
  }
}

int run_tool(int argc, char** argv, const ToolInfo& info, const ToolMain& main) {
  CLI::App cli{info.summary, info.name};
  std::vector<std::string> positional;
  std::vector<std::string> overrides;
  Invocation inv{Config::empty("(command line)"), "", {}, info.default_output, "", false, {}, false, info.estimate,
                 info.size_keys, info.processes, info.processes_on_this_machine};
  int verbose = 0;
  bool quiet = false;
  bool show_version = false;
  cli.add_option("files", positional,
                 "[CONFIG.yaml] then inputs" + (info.inputs_help.empty() ? "" : ": " + info.inputs_help));
  auto* out_opt = cli.add_option("-o,--output", inv.output, "output file");
  cli.add_option("--set", overrides, "override a configuration key: key=value (nested keys with dots)");
  cli.add_flag("--json", inv.json, "print a JSON summary on stdout");
  cli.add_flag("-v,--verbose", verbose, "more messages (repeat for more)");
  cli.add_flag("-q,--quiet", quiet, "only warnings and errors");
  cli.add_flag("--version", show_version, "print the version and exit");
  cli.add_flag("--check", inv.check_only, "validate the configuration (keys, values, units) and exit");
  bool estimate = false;
  InputSizes sizes;
  cli.add_flag("--estimate", estimate, "with --check: print the expected wall time and memory as JSON");
  cli.add_option("--input-particles", sizes.particles, "with --estimate: particles of the specimen input");
  cli.add_option("--input-voxels", sizes.voxels, "with --estimate: voxels per edge of the grid input");
  cli.add_option("--processes", sizes.processes, "with --estimate: the processes of a distributed run");
  std::vector<std::unique_ptr<bool>> flag_storage;
  for (const auto& [name, help] : info.flags) {
    flag_storage.push_back(std::make_unique<bool>(false));
    cli.add_flag("--" + name, *flag_storage.back(), help);
  }
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }
  if (estimate) inv.check_only = true;  // an estimate checks the configuration and runs nothing
  if (show_version) {
    std::cout << creator(info.name) << "\n";
    return 0;
  }
  for (std::size_t i = 0; i < flag_storage.size(); ++i)
    if (*flag_storage[i]) inv.flags.push_back(info.flags[i].first);

  log::init(quiet ? -1 : verbose);
  if (info.secondary_process) {
    spdlog::set_level(spdlog::level::err);
    Progress::set_mode(Progress::Mode::silent);
  }
  const std::string who = info.process_label.empty() ? info.name : info.name + " (" + info.process_label + ")";
  for (int i = 0; i < argc; ++i) inv.command_line += (i ? " " : "") + quote(argv[i]);

  try {
    if (!positional.empty() && is_yaml(positional.front())) {
      inv.config_path = positional.front();
      positional.erase(positional.begin());
      inv.config = Config::from_file(inv.config_path);
    }
    for (const auto& o : overrides) inv.config.apply_override(o);
    inv.inputs = positional;
    const int n = static_cast<int>(inv.inputs.size());
    if (!inv.check_only && (n < info.min_inputs || n > info.max_inputs)) {
      std::string want = info.min_inputs == info.max_inputs
                             ? std::to_string(info.min_inputs)
                             : std::to_string(info.min_inputs) + " to " + std::to_string(info.max_inputs);
      std::fprintf(stderr, "%s: error: expected %s input file(s)%s, got %d (see --help)\n", info.name.c_str(),
                   want.c_str(), info.inputs_help.empty() ? "" : (" (" + info.inputs_help + ")").c_str(), n);
      return 2;
    }
    if (info.needs_output && !inv.check_only && inv.output.empty() && out_opt->count() == 0) {
      std::fprintf(stderr, "%s: error: an output file is required: -o OUTPUT (see --help)\n", info.name.c_str());
      return 2;
    }
    const bool owns_output = info.needs_output && !info.secondary_process;
    if (owns_output && !inv.check_only && !info.output_is_folder) {
      check_output_file(inv.output, inv.inputs, inv.config_path);
    }
    // One process per output: a second one refuses instead of sharing its work folder.
    const std::filesystem::path parent = std::filesystem::path(inv.output).parent_path();
    const bool locks = owns_output && !inv.check_only && !inv.output.empty() &&
                       (parent.empty() || std::filesystem::is_directory(parent));
    const std::optional<FileLock> lock = locks ? FileLock::try_lock(lock_path_of(inv.output)) : std::nullopt;
    if (locks && !lock)
      throw Error(ErrorContext{"(command line)", "-o", inv.output, "an output no other running sfrc tool writes"},
                  "another process is writing this output (it holds " + lock_path_of(inv.output) + "): wait for it");
    Json summary;
    try {
      summary = main(inv);
    } catch (const CheckedOnly&) {
      if (estimate && !info.secondary_process) {
        const CostEstimate cost = info.estimate ? info.estimate(inv.config, sizes) : CostEstimate{};
        Json j = Json::object();
        j["seconds"] = cost.seconds;
        j["bytes"] = cost.bytes;
        std::cout << j.dump() << std::endl;
      }
      if (!info.secondary_process) std::fprintf(stderr, "%s: configuration ok\n", info.name.c_str());
      return 0;
    }
    inv.config.check_unknown_keys();
    if (inv.json && !info.secondary_process) std::cout << summary.dump(2) << std::endl;
    return 0;
  } catch (const Error& e) {
    // An error about a configuration field that a library raised without knowing the file.
    const bool about_config = e.context().file.empty() && !e.context().field.empty();
    const Error full = about_config ? e.with_file(inv.config.source()) : e;
    std::fprintf(stderr, "%s: error: %s\n", who.c_str(), full.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: error: out of memory (reduce the problem size)\n", who.c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", who.c_str(), e.what());
    return 1;
  }
}

int run_distributed_tool(int argc, char** argv, ToolInfo info, const DistributedToolMain& main) {
  std::unique_ptr<parallel::MpiSession> mpi;
  try {
    mpi = std::make_unique<parallel::MpiSession>(argc, argv);
  } catch (const Error& e) {
    std::fprintf(stderr, "%s: error: %s\n", info.name.c_str(), e.what());
    return 1;
  }
  if (mpi->active()) {
    info.secondary_process = mpi->rank() != 0;
    info.process_label = "rank " + std::to_string(mpi->rank()) + " of " + std::to_string(mpi->size());
    info.processes = mpi->size();
    info.processes_on_this_machine = mpi->size_on_this_machine();
  }
  const int code = run_tool(argc, argv, info, [&](Invocation& inv) { return main(inv, *mpi); });
  // A process that failed alone would leave the others waiting in a collective step: end them all.
  if (code != 0 && mpi->active()) mpi->abort(code);
  return code;
}

}  // namespace sfrc::app
