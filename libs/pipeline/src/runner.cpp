#include "sfrc/pipeline/runner.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "sfrc/core/config.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/json.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/core/progress.hpp"
#include "sfrc/io/h5.hpp"

namespace fs = std::filesystem;

namespace sfrc::pipeline {

std::string short_name(const std::string& tool);

namespace {

// Tools whose output is a folder rather than one HDF5 file.
bool writes_folder(const std::string& tool) { return tool == "sfrc-post"; }

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

std::string tail(const std::string& text, int lines) {
  std::size_t pos = text.size();
  for (int i = 0; i <= lines && pos > 0; ++i) {
    pos = text.rfind('\n', pos - 1);
    if (pos == std::string::npos) return text;
  }
  return text.substr(pos + 1);
}

volatile std::sig_atomic_t g_interrupted = 0;
void on_signal(int) { g_interrupted = 1; }

struct Child {
  pid_t pid;
  std::size_t job;
  std::chrono::steady_clock::time_point start;
};

// Starts `argv` with stdout and stderr to files; returns the pid.
// Jobs whose tool expects them to take less than this do not take a share of the cores: a long
// step started beside a short one gets them all (the two overlap for seconds).
constexpr double kShortJobSeconds = 30;

// The threads of a step: the cores shared among the long jobs that run at once (those running and
// those ready to start, at most -j), and among a distributed step's processes, unless the user
// set OMP_NUM_THREADS (docs/user-guide.md).
std::string step_threads(std::size_t jobs_at_once, int ranks = 1) {
  if (const char* set = std::getenv("OMP_NUM_THREADS")) return set;
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t share = std::max<std::size_t>(1, jobs_at_once) * static_cast<std::size_t>(std::max(1, ranks));
  return std::to_string(std::max<std::size_t>(1, cores / share));
}

pid_t spawn(const std::vector<std::string>& argv, const std::string& out, const std::string& err,
            const std::string& cwd, const std::string& step_key, const std::string& threads) {
  const pid_t pid = fork();
  if (pid < 0) throw Error("cannot start a process (fork failed)");
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);  // a killed sfrc-run takes its running tools with it
    const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o < 0 || e < 0) _exit(126);
    dup2(o, STDOUT_FILENO);
    dup2(e, STDERR_FILENO);
    if (chdir(cwd.c_str()) != 0) _exit(126);
    setenv("SFRC_STEP_KEY", step_key.c_str(), 1);
    setenv("OMP_NUM_THREADS", threads.c_str(), 1);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());  // a launcher (mpirun) is found on PATH; tools by their path
    _exit(127);
  }
  return pid;
}

std::vector<std::string> command(const Plan& plan, const RunOptions& o, const Job& job, bool check) {
  std::vector<std::string> argv;
  if (job.ranks > 1 && !check) {  // LAUNCHER -n RANKS TOOL ...
    argv = job.launcher;
    argv.push_back("-n");
    argv.push_back(std::to_string(job.ranks));
  }
  argv.push_back((fs::path(o.tools_dir) / job.tool).string());
  argv.push_back("config.yaml");
  if (!check)
    for (std::size_t j : job.inputs) argv.push_back(fs::absolute(job_output(o, plan.jobs[j])).string());
  argv.push_back("-o");
  argv.push_back(fs::absolute(job_output(o, job)).string());
  argv.push_back("--json");
  if (check) argv.push_back("--check");
  return argv;
}

}  // namespace

// Folders are named by tool and key, not by step: two steps (or sweeps) that would run the same
// tool on the same configuration and inputs share one run.
std::string short_name(const std::string& tool) { return tool.rfind("sfrc-", 0) == 0 ? tool.substr(5) : tool; }

std::string job_folder(const RunOptions& o, const Job& job) {
  return (fs::path(o.workdir) / short_name(job.tool) / job.key.substr(0, 16)).string();
}

std::string job_output(const RunOptions& o, const Job& job) {
  return (fs::path(job_folder(o, job)) / (writes_folder(job.tool) ? "report" : short_name(job.tool) + ".h5")).string();
}

// Whether a job's recorded result can be reused: done.json, and an output that is whole (an HDF5
// file with its root `kind`, or a report folder of sfrc-post); a broken one runs again.
bool cached_and_whole(const RunOptions& o, const Job& job) {
  if (!fs::exists(fs::path(job_folder(o, job)) / "done.json")) return false;
  const std::string out = job_output(o, job);
  if (writes_folder(job.tool)) return fs::exists(fs::path(out) / ".sfrc-post-report");
  try {
    return io::File::open_read(out).has_attribute("kind");
  } catch (const Error&) {
    spdlog::warn("{}: the recorded output {} is not a whole sfrc file: the step runs again", job.label(), out);
    return false;
  }
}

// Particles of a job's specimen: the `particles` of the packing step among its inputs (through a
// phases step), or 10,000.
double input_particles(const Plan& plan, const Job& job) {
  for (std::size_t j : job.inputs) {
    const Job& in = plan.jobs[j];
    try {
      const Config c = Config::from_text(in.config_yaml, in.step);
      if (in.tool == "sfrc-pack" && c.has("particles")) return parse_quantity(c.string("particles")).value;
      if (in.tool == "sfrc-phases") return input_particles(plan, in);
    } catch (const Error&) {
    }
  }
  return 10000;
}

// Runs a job's tool on its configuration (config.yaml, written into `folder`) with `argv`, a
// check that stops after reading it; returns its standard output (NAME.out), or the error naming
// the step with the tool's words (NAME.log) when the tool refuses the configuration.
std::string check_configuration(const Plan& plan, const Job& job, const std::vector<std::string>& argv,
                                const fs::path& folder, const std::string& name) {
  io::write_text_atomic((folder / "config.yaml").string(), job.config_yaml);
  const std::string out = (folder / (name + ".out")).string(), log = (folder / (name + ".log")).string();
  const pid_t pid = spawn(argv, out, log, folder.string(), job.key, "1");
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw Error(ErrorContext{plan.source, "steps." + job.step + ".with", "", ""},
                "the configuration of step '" + job.label() + "' is not valid for " + job.tool + ":\n" + tail(slurp(log), 5));
  return slurp(out);
}

// Voxels per edge of a job's grid: the `voxels` of the voxelise step among its inputs, or 128.
double input_voxels(const Plan& plan, const Job& job) {
  for (std::size_t j : job.inputs) {
    try {
      const Config in = Config::from_text(plan.jobs[j].config_yaml, plan.jobs[j].step);
      if (in.has("voxels")) return parse_quantity(in.string("voxels")).value;
    } catch (const Error&) {
    }
  }
  return 128;
}

// A job's cost as its tool estimates it (`--check --estimate`: the tool checks the configuration
// and answers from it and the sizes of the inputs its steps will make); an invalid configuration
// is an error naming the step, as when the plan runs.
Estimate estimate(const Plan& plan, const RunOptions& o, const Job& job) {
  std::string pattern = (fs::temp_directory_path() / "sfrc-estimate-XXXXXX").string();
  const char* made = mkdtemp(pattern.data());
  if (!made) throw Error("cannot make a temporary folder for the estimates in " + fs::temp_directory_path().string());
  const fs::path dir(made);
  const std::vector<std::string> argv{(fs::path(o.tools_dir) / job.tool).string(), "config.yaml", "--check", "--estimate",
                                      "--input-particles", std::to_string(input_particles(plan, job)),
                                      "--input-voxels", std::to_string(input_voxels(plan, job)),
                                      "--processes", std::to_string(job.ranks)};
  std::string out;
  try {
    out = check_configuration(plan, job, argv, dir, "estimate");
  } catch (...) {
    fs::remove_all(dir);
    throw;
  }
  fs::remove_all(dir);
  Estimate e;
  const Json j = Json::parse(out);
  e.seconds = j.find("seconds")->number();
  e.bytes = j.find("bytes")->number();
  return e;
}

std::string describe_plan(const Plan& plan, const RunOptions& o) {
  std::ostringstream s;
  double total = 0, peak = 0;
  int cached = 0;
  s << "plan " << plan.name << " (" << plan.source << "): " << plan.jobs.size() << " jobs in " << o.workdir << "\n";
  std::set<std::string> counted;  // jobs with the same key share one folder and run once
  std::map<std::string, Estimate> estimates;
  for (const auto& job : plan.jobs) {
    const bool done = cached_and_whole(o, job);
    if (!fs::exists(fs::path(o.tools_dir) / job.tool))
      throw Error(ErrorContext{plan.source, "steps." + job.step + ".tool", job.tool, "an sfrc tool in " + o.tools_dir},
                  "unknown tool");
    if (!estimates.count(job.key)) estimates[job.key] = estimate(plan, o, job);
    const Estimate& e = estimates[job.key];
    if (!done && counted.insert(job.key).second) total += e.seconds;
    peak = std::max(peak, e.bytes);
    cached += done;
    char line[512];
    const std::string tool = job.ranks > 1 ? job.tool + " x" + std::to_string(job.ranks) : job.tool;
    std::snprintf(line, sizeof line, "  %-8s %-48s %-15s ~%9.1f s  ~%8.0f MiB%s\n", done ? "cached" : "to run",
                  job.label().c_str(), tool.c_str(), e.seconds, e.bytes / 1048576.0, job.ranks > 1 ? " per process" : "");
    s << line;
  }
  char line[256];
  std::snprintf(line, sizeof line, "%d of %zu cached; estimated %.0f s of work left (one job at a time), largest job ~%.0f MiB\n",
                cached, plan.jobs.size(), total, peak / 1048576.0);
  s << line;
  return s.str();
}

RunReport run_plan(const Plan& plan, const RunOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  RunReport report;
  report.jobs.resize(plan.jobs.size());
  for (std::size_t i = 0; i < plan.jobs.size(); ++i) {
    const Job& job = plan.jobs[i];
    JobStatus& st = report.jobs[i];
    st.folder = job_folder(o, job);
    st.output = job_output(o, job);
    st.cached = cached_and_whole(o, job);
    if (!fs::exists(fs::path(o.tools_dir) / job.tool))
      throw Error(ErrorContext{plan.source, "steps." + job.step + ".tool", job.tool,
                               "an sfrc tool in " + o.tools_dir},
                  "unknown tool");
  }
  // 1. Check every configuration that will run (fast: the tools stop after reading it).
  std::set<std::string> checked;
  for (std::size_t i = 0; i < plan.jobs.size(); ++i) {
    const Job& job = plan.jobs[i];
    if (report.jobs[i].cached || checked.count(job.key)) continue;
    checked.insert(job.key);
    fs::create_directories(report.jobs[i].folder);
    check_configuration(plan, job, command(plan, o, job, true), report.jobs[i].folder, "check");
  }
  // 2. Run, up to `parallel` jobs at a time, in dependency order.
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::vector<int> state(plan.jobs.size(), 0);  // 0 waiting, 1 running, 2 done
  for (std::size_t i = 0; i < plan.jobs.size(); ++i)
    if (report.jobs[i].cached) state[i] = 2;
  // Jobs with the same key are one run: the first one runs, the others follow it.
  std::map<std::string, std::size_t> first_of;
  std::vector<std::size_t> same_as(plan.jobs.size());
  for (std::size_t i = 0; i < plan.jobs.size(); ++i) {
    const auto [it, inserted] = first_of.emplace(plan.jobs[i].key, i);
    same_as[i] = it->second;
    if (!inserted && state[i] != 2) state[i] = 3;  // 3: waits for its twin
  }
  std::size_t remaining = 0;
  for (std::size_t i = 0; i < plan.jobs.size(); ++i) remaining += state[i] == 0 || state[i] == 1;
  Progress progress("pipeline " + plan.name, static_cast<double>(remaining));
  std::vector<Child> running;
  std::map<std::size_t, double> seconds_of;  // the tools' estimates of the jobs, once asked
  std::size_t finished = 0;
  auto stop_children = [&]() {
    for (const auto& c : running) kill(c.pid, SIGTERM);
    for (const auto& c : running) waitpid(c.pid, nullptr, 0);
    running.clear();
  };
  while (finished < remaining) {
    if (g_interrupted) {
      stop_children();
      throw Error("interrupted: finished jobs are kept; run the same command again to resume");
    }
    // Launch ready jobs.
    auto is_ready = [&](std::size_t i) {
      if (state[i] != 0) return false;
      for (std::size_t j : plan.jobs[i].inputs)
        if (state[j] != 2) return false;
      return true;
    };
    // The long jobs among those running and those ready (the tools' estimates, asked once per job).
    auto is_long = [&](std::size_t i) {
      if (!seconds_of.count(i)) seconds_of[i] = estimate(plan, o, plan.jobs[i]).seconds;
      return seconds_of[i] >= kShortJobSeconds;
    };
    std::size_t long_jobs = 0;
    for (const Child& c : running) long_jobs += is_long(c.job);
    for (std::size_t i = 0; i < plan.jobs.size(); ++i) long_jobs += is_ready(i) && is_long(i);
    const std::size_t jobs_at_once =
        std::clamp<std::size_t>(long_jobs, 1, static_cast<std::size_t>(std::max(1, o.parallel)));
    for (std::size_t i = 0; i < plan.jobs.size() && static_cast<int>(running.size()) < std::max(1, o.parallel); ++i) {
      if (!is_ready(i)) continue;
      const JobStatus& st = report.jobs[i];
      fs::create_directories(st.folder);
      io::write_text_atomic((fs::path(st.folder) / "config.yaml").string(), plan.jobs[i].config_yaml);
      spdlog::debug("running {}", plan.jobs[i].label());
      const pid_t pid = spawn(command(plan, o, plan.jobs[i], false), (fs::path(st.folder) / "summary.json").string(),
                              (fs::path(st.folder) / "log.txt").string(), st.folder, plan.jobs[i].key,
                              step_threads(jobs_at_once, plan.jobs[i].ranks));
      running.push_back({pid, i, std::chrono::steady_clock::now()});
      state[i] = 1;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    auto it = std::find_if(running.begin(), running.end(), [&](const Child& c) { return c.pid == pid; });
    if (it == running.end()) continue;
    const std::size_t i = it->job;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->start).count();
    running.erase(it);
    JobStatus& st = report.jobs[i];
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      stop_children();
      // Ctrl-C reaches the steps too (one process group): an interruption, not a failure.
      if (g_interrupted) throw Error("interrupted: finished jobs are kept; run the same command again to resume");
      const std::string log = (fs::path(st.folder) / "log.txt").string();
      const std::string how = WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                              : WIFSIGNALED(status) ? std::string("killed by signal ") + std::to_string(WTERMSIG(status))
                                                    : std::string("stopped");
      throw Error(ErrorContext{plan.source, "steps." + plan.jobs[i].step, plan.jobs[i].label(), ""},
                  "step failed (" + how + "); log " + log + ":\n" + tail(slurp(log), 8) + "finished steps are kept");
    }
    Json done = Json::object();
    done["step"] = plan.jobs[i].step;
    done["label"] = plan.jobs[i].label();
    done["key"] = plan.jobs[i].key;
    done["seconds"] = seconds;
    try {
      done["summary"] = Json::parse(slurp((fs::path(st.folder) / "summary.json").string()));
    } catch (const Error&) {
      done["summary"] = Json();
    }
    io::write_text_atomic((fs::path(st.folder) / "done.json").string(), done.dump(2) + "\n");
    state[i] = 2;
    for (std::size_t t = 0; t < plan.jobs.size(); ++t)
      if (state[t] == 3 && same_as[t] == i) state[t] = 2;
    st.ran = true;
    st.seconds = seconds;
    ++finished;
    ++report.ran;
    progress.update(static_cast<double>(finished), plan.jobs[i].label());
  }
  progress.finish();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  for (const auto& st : report.jobs) report.cached += st.cached;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace sfrc::pipeline
