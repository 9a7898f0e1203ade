// Expansion of pipelines into jobs: sweeps, dependencies, gathers, overrides, keys, errors.
#include <set>

#include "pipeline_test_util.hpp"
#include "sfrc/pipeline/pipeline.hpp"

using namespace sfrc;
using namespace sfrc::pipeline;
using sfrc::testing::fresh_dir;
using sfrc::testing::message_of;
using sfrc::testing::write;

namespace {
const char* kPipeline = R"(
name: t
parameters: {seed: [1, 2], voxels: [8, 12, 16], tol: 1e-5}
sweep: {matrix: [seed, voxels]}
steps:
  fibres: {tool: sfrc-fibres, with: {seed: "${seed}"}}
  grid: {tool: sfrc-voxelise, inputs: [fibres], with: {voxels: "${voxels}"}}
  fft: {tool: sfrc-fft, inputs: [grid], with: {tolerance: "${tol}", note: "v${voxels}"}}
  mf: {tool: sfrc-meanfield, with: {volume_fraction: 0.157}}
  report: {tool: sfrc-post, gather: true, inputs: [fft, mf], with: {report: convergence, x: voxels}}
)";
std::string version(const std::string&) { return "test 1.0"; }
std::size_t count(const Plan& p, const std::string& step) {
  std::size_t n = 0;
  for (const auto& j : p.jobs) n += j.step == step;
  return n;
}
const Job& job(const Plan& p, const std::string& label) {
  for (const auto& j : p.jobs)
    if (j.label() == label) return j;
  throw std::runtime_error("no job " + label);
}
}  // namespace

TEST(PipelinePlan, SweepsFollowDependencies) {
  const auto dir = fresh_dir("plan");
  const Plan p = load_plan(write(dir / "p.yaml", kPipeline), {}, version);
  EXPECT_EQ(count(p, "fibres"), 2u);  // depends on seed only
  EXPECT_EQ(count(p, "grid"), 6u);    // seed x voxels
  EXPECT_EQ(count(p, "fft"), 6u);     // inherits grid's sweep
  EXPECT_EQ(count(p, "mf"), 1u);
  EXPECT_EQ(count(p, "report"), 1u);
  const Job& report = job(p, "report");
  EXPECT_EQ(report.inputs.size(), 7u);  // 6 fft runs and the mean-field one
  EXPECT_NE(report.config_yaml.find("members"), std::string::npos);
  // Each grid job takes the fibres job of its own seed.
  const Job& g = job(p, "grid[seed=2 voxels=12]");
  ASSERT_EQ(g.inputs.size(), 1u);
  EXPECT_EQ(p.jobs[g.inputs[0]].label(), "fibres[seed=2]");
  EXPECT_NE(g.config_yaml.find("voxels: 12"), std::string::npos);
  // Embedded references become text.
  EXPECT_NE(job(p, "fft[seed=1 voxels=16]").config_yaml.find("note: v16"), std::string::npos);
  // Dependency order: every input comes before its consumer.
  for (std::size_t i = 0; i < p.jobs.size(); ++i)
    for (std::size_t in : p.jobs[i].inputs) EXPECT_LT(in, i);
}

TEST(PipelinePlan, KeysChangeOnlyDownstreamOfAChange) {
  const auto dir = fresh_dir("keys");
  const std::string file = write(dir / "p.yaml", kPipeline);
  const Plan a = load_plan(file, {}, version), b = load_plan(file, {}, version);
  const Plan c = load_plan(file, {"tol=1e-6"}, version);
  for (std::size_t i = 0; i < a.jobs.size(); ++i) EXPECT_EQ(a.jobs[i].key, b.jobs[i].key);  // deterministic
  EXPECT_EQ(job(a, "grid[seed=1 voxels=8]").key, job(c, "grid[seed=1 voxels=8]").key);
  EXPECT_NE(job(a, "fft[seed=1 voxels=8]").key, job(c, "fft[seed=1 voxels=8]").key);
  EXPECT_NE(job(a, "report").key, job(c, "report").key);
  // A new tool version invalidates everything.
  const Plan d = load_plan(file, {}, [](const std::string&) { return "test 2.0"; });
  EXPECT_NE(job(a, "fibres[seed=1]").key, job(d, "fibres[seed=1]").key);
}

TEST(PipelinePlan, OverridesSetParametersAndPaths) {
  const auto dir = fresh_dir("overrides");
  const std::string file = write(dir / "p.yaml", kPipeline);
  const Plan p = load_plan(file, {"voxels=[32, 64]", "seed=[3]", "steps.mf.with.volume_fraction=0.2"}, version);
  EXPECT_EQ(count(p, "grid"), 2u);
  EXPECT_NE(job(p, "mf").config_yaml.find("0.2"), std::string::npos);
  EXPECT_NE(message_of([&] { load_plan(file, {"voxles=[8]"}, version); }).find("unknown parameter"), std::string::npos);
  // ~ removes a step's key (the settings of a solver not chosen); a key that is not there is an error.
  const Plan q = load_plan(file, {"steps.fft.with.note=~"}, version);
  EXPECT_EQ(job(q, "fft[seed=1 voxels=8]").config_yaml.find("note"), std::string::npos);
  EXPECT_NE(job(q, "fft[seed=1 voxels=8]").config_yaml.find("tolerance"), std::string::npos);
  EXPECT_NE(job(p, "fft[seed=3 voxels=32]").config_yaml.find("note"), std::string::npos);
  EXPECT_NE(message_of([&] { load_plan(file, {"steps.fft.with.notes=~"}, version); }).find("nothing to remove"),
            std::string::npos);
  const Plan r = load_plan(file, {"sweep=~", "seed=1", "voxels=8"}, version);  // no sweep: one job per step
  EXPECT_EQ(count(r, "grid"), 1u);
  EXPECT_NE(message_of([&] { load_plan(file, {"tol=~"}, version); }).find("only the keys of a step or the sweep"), std::string::npos);
}

TEST(PipelinePlan, ZippedSweeps) {
  const auto dir = fresh_dir("zip");
  const std::string ok = write(dir / "z.yaml", R"(
parameters: {a: [1, 2, 3], b: [x, y, z]}
sweep: {zip: [[a, b]]}
steps:
  s: {tool: sfrc-fibres, with: {seed: "${a}", note: "${b}"}}
)");
  const Plan p = load_plan(ok, {}, version);
  ASSERT_EQ(count(p, "s"), 3u);
  EXPECT_EQ(p.jobs[1].member.at("b"), "y");
  const std::string bad = write(dir / "bad.yaml", R"(
parameters: {a: [1, 2, 3], b: [x, y]}
sweep: {zip: [[a, b]]}
steps:
  s: {tool: sfrc-fibres, with: {seed: "${a}", note: "${b}"}}
)");
  EXPECT_NE(message_of([&] { load_plan(bad, {}, version); }).find("same length"), std::string::npos);
}

TEST(PipelinePlan, ErrorsNameTheFileAndTheField) {
  const auto dir = fresh_dir("errors");
  struct Case {
    const char* yaml;
    const char* words;
  };
  const Case cases[] = {
      {"steps: {a: {tool: sfrc-fibres, inputs: [b]}}\n", "no such step"},
      {"steps: {a: {tool: sfrc-fibres, inputs: [b]}, b: {tool: sfrc-fibres, inputs: [a]}}\n", "cycle"},
      {"parameters: {s: [1, 2]}\nsweep: {matrix: [s]}\nsteps: {a: {tool: sfrc-fibres}}\n", "no step uses"},
      {"steps: {a: {tool: sfrc-fibres, with: {seed: \"${nope}\"}}}\n", "unknown parameter"},
      {"steps: {a: {tool: sfrc-fibres, wiht: {seed: 1}}}\n", "unknown key"},
      {"steps: {a: {with: {seed: 1}}}\n", "missing tool"},
      {"stepz: {}\n", "unknown key"},
      {"parameters: {s: [1]}\nsweep: {matrix: [t]}\nsteps: {a: {tool: sfrc-fibres}}\n", "unknown parameter"},
      {"steps: [1, 2\n", "malformed YAML"},
      {"steps: {a: {tool: sfrc-fft, ranks: 0}}\n", "not a number of processes"},
      {"steps: {a: {tool: sfrc-fft, ranks: 2.5}}\n", "not a number of processes"},
      {"steps: {a: {tool: sfrc-fft, ranks: 100000}}\n", "[1, 65536]"},
      {"steps: {a: {tool: sfrc-pack, ranks: 2}}\n", "sfrc-pack runs on one process"},
      {"steps: {a: {tool: sfrc-fft, ranks: 2, launcher: \"\"}}\n", "not a launcher"},
  };
  int i = 0;
  for (const auto& c : cases) {
    const std::string file = write(dir / ("e" + std::to_string(i++) + ".yaml"), c.yaml);
    const std::string msg = message_of([&] { load_plan(file, {}, version); });
    EXPECT_NE(msg.find(c.words), std::string::npos) << c.yaml << " -> " << msg;
    EXPECT_NE(msg.find(file), std::string::npos) << msg;
  }
  EXPECT_NE(message_of([&] { load_plan((dir / "missing.yaml").string(), {}, version); }).find("no such file"),
            std::string::npos);
}

// A step with ranks runs under its launcher; the ranks enter its key (the FFTs' rounding depends
// on the processes) and so its consumers' keys, while ranks: 1 is the step without them.
TEST(PipelinePlan, DistributedStepsCarryTheirLauncherAndRanksInTheKey) {
  const auto dir = fresh_dir("ranks");
  const char* base = "steps:\n  fibres: {tool: sfrc-fibres}\n  grid: {tool: sfrc-voxelise, inputs: [fibres]}\n"
                     "  post: {tool: sfrc-post, inputs: [fft], with: {report: convergence}}\n";
  const Plan plain = load_plan(write(dir / "a.yaml", std::string(base) + "  fft: {tool: sfrc-fft, inputs: [grid]}\n"), {}, version);
  const Plan one = load_plan(write(dir / "b.yaml", std::string(base) + "  fft: {tool: sfrc-fft, inputs: [grid], ranks: 1}\n"), {}, version);
  const Plan four = load_plan(write(dir / "c.yaml", std::string(base) +
                                                        "  fft: {tool: sfrc-fft, inputs: [grid], ranks: 4, launcher: srun --mpi=pmi2}\n"),
                              {}, version);
  EXPECT_EQ(job(plain, "fft").key, job(one, "fft").key);
  EXPECT_EQ(job(plain, "fft").ranks, 1);
  EXPECT_TRUE(job(plain, "fft").launcher.empty());
  EXPECT_NE(job(plain, "fft").key, job(four, "fft").key);
  EXPECT_NE(job(plain, "post").key, job(four, "post").key);
  EXPECT_EQ(job(plain, "grid").key, job(four, "grid").key);
  EXPECT_EQ(job(four, "fft").ranks, 4);
  EXPECT_EQ(job(four, "fft").launcher, (std::vector<std::string>{"srun", "--mpi=pmi2"}));
  const Plan default_launcher =
      load_plan(write(dir / "d.yaml", std::string(base) + "  fft: {tool: sfrc-fft, inputs: [grid], ranks: 2}\n"), {}, version);
  EXPECT_EQ(job(default_launcher, "fft").launcher, std::vector<std::string>{"mpirun"});
}
