#pragma once
// Running a plan: each job in its own folder named by its key, so that an unchanged job never
// runs twice and an interrupted pipeline resumes where it stopped. A job counts as done only
// when its `done.json` exists, written after the tool exited with success (tools write their
// outputs under temporary names and rename them when complete).
#include <string>
#include <vector>

#include "sfrc/core/cost.hpp"
#include "sfrc/pipeline/pipeline.hpp"

namespace sfrc::pipeline {

struct RunOptions {
  std::string workdir;    // jobs go to <workdir>/<step>/<key prefix>/
  std::string tools_dir;  // where sfrc-<tool> executables are
  int parallel = 1;       // -j
  bool dry_run = false;
};

using Estimate = CostEstimate;
// A job's cost as its tool estimates it (`TOOL config.yaml --check --estimate`, with the input
// sizes its steps give: sfrc/core/cost.hpp); an invalid configuration is an error naming the step.
Estimate estimate(const Plan& plan, const RunOptions& options, const Job& job);

struct JobStatus {
  std::string folder;
  std::string output;  // the job's output file or folder
  bool cached = false;
  bool ran = false;
  double seconds = 0;
};

struct RunReport {
  std::vector<JobStatus> jobs;
  int ran = 0, cached = 0;
  double seconds = 0;
};

// The folder and output path a job uses under `workdir`.
std::string job_folder(const RunOptions& options, const Job& job);
std::string job_output(const RunOptions& options, const Job& job);

// Validates every job's configuration with the tool's --check first (unknown keys, bad values),
// then runs the jobs that are not done, up to `parallel` at a time. Throws sfrc::Error naming
// the step, its log and the last lines of the log when a tool fails; finished jobs are kept.
RunReport run_plan(const Plan& plan, const RunOptions& options);

// The text of the plan (--dry-run): one line per job with cached state and estimates.
std::string describe_plan(const Plan& plan, const RunOptions& options);

}  // namespace sfrc::pipeline
