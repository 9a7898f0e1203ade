// sfrc-run: runs a YAML pipeline (docs/user-guide.md) with sweeps, gathers, caching and resume.
//   sfrc-run pipelines/quickstart.yaml [--set key=value]... [-j N] [--dry-run] [--workdir DIR]
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>

#include "sfrc/core/error.hpp"
#include "sfrc/core/json.hpp"
#include "sfrc/core/lock.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/core/version.hpp"
#include "sfrc/pipeline/runner.hpp"

namespace fs = std::filesystem;
using namespace sfrc;

namespace {
std::string exe_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

// `sfrc-x --version`, cached per tool.
std::string tool_version(const std::string& dir, const std::string& tool) {
  static std::map<std::string, std::string> cache;
  if (const auto it = cache.find(tool); it != cache.end()) return it->second;
  std::string out;
  const std::string cmd = "'" + (fs::path(dir) / tool).string() + "' --version 2>/dev/null";
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[256];
    while (fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  return cache[tool] = out;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"Run an sfrc pipeline: steps, sweeps and gathers, each step cached by the hash of its inputs", "sfrc-run"};
  std::string file;
  std::vector<std::string> overrides;
  pipeline::RunOptions options;
  int verbose = 0;
  bool quiet = false, show_version = false;
  cli.add_option("pipeline", file, "pipeline YAML file")->required();
  cli.add_option("--set", overrides, "override a parameter (voxels=[32,64]) or any key (steps.fft.with.tolerance=1e-5)");
  cli.add_option("-j,--jobs", options.parallel, "independent steps run in parallel")->check(CLI::Range(1, 64));
  cli.add_flag("--dry-run", options.dry_run, "print the plan, what is cached and the estimated cost; run nothing");
  cli.add_option("--workdir", options.workdir, "where steps write (default: runs/<pipeline name>)");
  cli.add_flag("-v,--verbose", verbose, "more messages");
  cli.add_flag("-q,--quiet", quiet, "only warnings and errors");
  cli.add_flag("--version", show_version, "print the version and exit");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (show_version) {
      std::printf("%s\n", creator("sfrc-run").c_str());
      return 0;
    }
    return cli.exit(e);
  }
  log::init(quiet ? -1 : verbose);
  try {
    options.tools_dir = exe_dir();
    const pipeline::Plan plan = pipeline::load_plan(file, overrides, [&](const std::string& tool) {
      return tool_version(options.tools_dir, tool);
    });
    if (options.workdir.empty()) options.workdir = (fs::path("runs") / plan.name).string();
    std::error_code ec;
    if (fs::exists(options.workdir, ec) && !fs::is_directory(options.workdir, ec))
      throw Error(ErrorContext{"(command line)", "--workdir", options.workdir, "a folder (made when missing)"},
                  "it exists and is not a folder");
    if (options.dry_run) {
      std::printf("%s", pipeline::describe_plan(plan, options).c_str());
      return 0;
    }
    // One sfrc-run per work folder: a second one would run every job again beside the first.
    fs::create_directories(options.workdir);
    const std::string lock_file = (fs::path(options.workdir) / ".sfrc-run.lock").string();
    const std::optional<FileLock> lock = FileLock::try_lock(lock_file);
    if (!lock)
      throw Error(ErrorContext{"(command line)", "--workdir", options.workdir, "a folder no other sfrc-run works in"},
                  "another sfrc-run is running in this folder (it holds " + lock_file + "): wait for it");
    const pipeline::RunReport report = pipeline::run_plan(plan, options);
    // Final outputs: jobs that no other job consumes.
    std::set<std::size_t> consumed;
    for (const auto& j : plan.jobs) consumed.insert(j.inputs.begin(), j.inputs.end());
    const std::size_t shared = plan.jobs.size() - static_cast<std::size_t>(report.ran + report.cached);
    spdlog::info("{}: {} steps ran, {} were cached{}, {:.1f} s", plan.name, report.ran, report.cached,
                 shared ? fmt::format(", {} shared the run of an identical step", shared) : "", report.seconds);
    for (std::size_t i = 0; i < plan.jobs.size(); ++i) {
      if (consumed.count(i)) continue;
      // Reports print their table.
      std::ifstream in(fs::path(report.jobs[i].folder) / "done.json");
      const std::string text((std::istreambuf_iterator<char>(in)), {});
      try {
        const Json done = Json::parse(text);
        if (const Json* s = done.find("summary"))
          if (const Json* t = s->find("text"); t && t->is_string() && !t->string().empty())
            spdlog::info("{}:\n{}", plan.jobs[i].label(), t->string());
      } catch (const Error&) {
      }
      spdlog::info("  {}: {}", plan.jobs[i].label(), report.jobs[i].output);
    }
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "sfrc-run: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {  // a file system or allocation failure: reported, never an abort
    std::fprintf(stderr, "sfrc-run: error: %s\n", e.what());
    return 1;
  }
}
