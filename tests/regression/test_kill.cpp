// Killed runs: SIGKILL at random moments of sfrc-pack, sfrc-fft and sfrc-dem (explicit and
// quasi-static, checkpointing often), then the same command again (sfrc-dem with --resume) until
// it finishes. No killed run leaves an output behind, and the finished output has the bits of an
// uninterrupted run of the same command (datasets and attributes, provenance and wall times left
// out, as in the same-bits guard).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "h5_digest.hpp"
#include "sfrc/core/rng.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kBin = SFRC_TEST_BIN_DIR;

// Runs `command` in `dir` through the shell; one tool is exec'd (the tool is the child itself, so
// SIGKILL reaches it), a chain of commands is not. Kills it with SIGKILL after `kill_after` seconds
// (counted from when `wait_for` exists, when given: a checkpoint, so that the kill lands after it
// on a machine of any speed) unless it ended before. Returns the exit status, or -1 when it was
// killed.
int run(const std::string& command, const fs::path& dir, double kill_after = -1, const fs::path& wait_for = {}) {
  const bool chain = command.find("&&") != std::string::npos;
  const std::string full = "cd '" + dir.string() + "' && " + (chain ? "" : "exec ") + command + " >>'" +
                           (dir / "log.txt").string() + "' 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", full.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  if (kill_after >= 0) {
    if (!wait_for.empty())
      while (!fs::exists(wait_for)) {
        if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(kill_after);
    while (std::chrono::steady_clock::now() < end) {
      if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    kill(pid, SIGKILL);
  }
  waitpid(pid, &status, 0);
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
}

double seconds_of(const std::string& command, const fs::path& dir, int* status) {
  const auto t0 = std::chrono::steady_clock::now();
  *status = run(command, dir);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Scenario {
  std::string name;
  std::string command;  // makes `output` from the inputs made by the setup
  std::string output;
  std::string resume;   // appended after a kill ("" : the same command again)
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

sfrc::test::Ignore ignore() {
  sfrc::test::Ignore i;
  i.attributes = {"created", "creator", "command_line", "seconds", "wall_seconds", "peak_memory_bytes", "source", "calibration_source"};
  i.groups = {"/provenance"};
  return i;
}

}  // namespace

TEST(KilledRuns, RerunOrResumeGivesTheBitsOfAnUninterruptedRun) {
  const fs::path dir = fs::path(testing::TempDir()) / "sfrc_kill";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "explicit.yaml") << "scene: tensile\nsolver: explicit\n"
                                          "material: {E_mu: 10 GPa, r_mu: 0.5, density: 1000 kg/m^3}\n"
                                          "loading: {periods: 6}\nexplicit: {beta: 1}\n"
                                          "output: {frames: 3, series: 50, checkpoint_steps: 100}\n";
  std::ofstream(dir / "quasi-static.yaml") << "scene: tensile\nsolver: quasi-static\n"
                                              "material: {E_mu: 10 GPa, r_mu: 0.5}\n"
                                              "quasi_static: {increments: 8}\n"
                                              "output: {frames: 2, checkpoint_steps: 1}\n";
  const std::string setup = kBin + "/sfrc-fibres -o fibres.h5 -q && " + kBin +
                            "/sfrc-voxelise fibres.h5 -o grid.h5 --set voxels=48 --set composite=true -q && " + kBin +
                            "/sfrc-pack -o pack.h5 --set particles=3000 --set compacity=0.55 -q";
  ASSERT_EQ(run(setup, dir), 0) << "see " << (dir / "log.txt");

  const std::vector<Scenario> scenarios = {
      {"pack", kBin + "/sfrc-pack -o out-pack.h5 --set particles=15000 --set periodic=true -q", "out-pack.h5", ""},
      {"fft", kBin + "/sfrc-fft grid.h5 -o out-fft.h5 --set matrix=pa6 --set fibre=e-glass --set planning=estimate -q",
       "out-fft.h5", ""},
      {"dem-explicit", kBin + "/sfrc-dem explicit.yaml pack.h5 -o out-explicit.h5", "out-explicit.h5", " --resume"},
      {"dem-quasi-static", kBin + "/sfrc-dem quasi-static.yaml pack.h5 -o out-qs.h5", "out-qs.h5", " --resume"},
  };
  sfrc::Rng rng(20261223);  // fixed: the same kill moments on every run of the test
  for (const Scenario& s : scenarios) {
    // The uninterrupted run, then the output moved aside as the reference.
    int status = 0;
    const double full = seconds_of(s.command, dir, &status);
    ASSERT_EQ(status, 0) << s.name << ": " << s.command << "\nsee " << (dir / "log.txt");
    const auto reference = sfrc::test::file_digests((dir / s.output).string(), ignore());
    ASSERT_FALSE(reference.empty()) << s.name;
    fs::remove(dir / s.output);
    fs::remove(dir / (fs::path(s.output).stem().string() + ".xdmf"));

    // Killed up to three times at random moments, each time started again; then to the end. A run
    // that resumes is killed within the first quarter of its time after its first checkpoint
    // (sfrc-dem's `.OUTPUT.work/checkpoint.h5`), the others past the first 40 % of their run.
    fs::remove(dir / "log.txt");
    int kills = 0;
    std::string command = s.command;
    const fs::path checkpoint = s.resume.empty() ? fs::path() : dir / ("." + s.output + ".work") / "checkpoint.h5";
    for (int attempt = 0; attempt < 3; ++attempt) {
      const double after = s.resume.empty() ? rng.uniform(0.4, 0.9) * full : rng.uniform(0.0, 0.25) * full;
      const int code = run(command, dir, after, checkpoint);
      if (code != -1) {
        ASSERT_EQ(code, 0) << s.name << ": attempt " << attempt << "\nsee " << (dir / "log.txt");
        break;
      }
      ++kills;
      EXPECT_FALSE(fs::exists(dir / s.output)) << s.name << ": a killed run left its output behind";
      command = s.command + s.resume;
    }
    if (!fs::exists(dir / s.output)) {
      ASSERT_EQ(run(command, dir), 0) << s.name << "\nsee " << (dir / "log.txt");
    }
    EXPECT_GE(kills, 1) << s.name << ": no run was killed (the command took " << full << " s)";
    if (!s.resume.empty() && kills > 0) {
      EXPECT_NE(slurp(dir / "log.txt").find("resumed from"), std::string::npos) << s.name << ": no run resumed from a checkpoint";
    }
    EXPECT_EQ(sfrc::test::file_digests((dir / s.output).string(), ignore()), reference)
        << s.name << ": " << kills << " kills, then " << command;
  }
}
