// The same-bits guard: the small runs of same-bits-runs.yaml (every tool, every DEM solver, the
// delamination scenes) give outputs whose datasets and attributes hash to the values recorded in
// same-bits-checksums.yaml. A refactoring must not change a single bit; a change of results on
// purpose records new checksums in the same commit (SFRC_UPDATE_SAME_BITS=1 ctest -R SameBits),
// with the reason in its message. The checksums hold for the build they were recorded on
// (compiler, flags, CPU features, BLAS kernel): another build skips, saying why.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "h5_digest.hpp"
#include "sfrc/core/hash.hpp"

namespace fs = std::filesystem;
using sfrc::Sha256;
using sfrc::test::file_digests;
using sfrc::test::Ignore;

namespace {

const std::string kDir = std::string(SFRC_TEST_SOURCE_DIR) + "/tests/regression";
const std::string kRuns = kDir + "/same-bits-runs.yaml";
const std::string kChecksums = kDir + "/same-bits-checksums.yaml";

// What the bits depend on besides the sources.
std::string build_signature() {
  std::string s = std::string("g++ ") + __VERSION__ + "; " + SFRC_BUILD_FLAGS;
  __builtin_cpu_init();
  s += "; cpu:";
  if (__builtin_cpu_supports("avx2")) s += " avx2";
  if (__builtin_cpu_supports("fma")) s += " fma";
  if (__builtin_cpu_supports("avx512f")) s += " avx512f";
  const char* blas = std::getenv("OPENBLAS_CORETYPE");
  s += std::string("; OPENBLAS_CORETYPE=") + (blas ? blas : "");
  return s;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

int run_command(const std::string& command, const fs::path& dir) {
  const std::string full = "cd '" + dir.string() + "' && " + command + " >>'" + (dir / "log.txt").string() + "' 2>&1";
  const int raw = std::system(full.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

}  // namespace

TEST(SameBits, SmallRunsOfEveryToolAndSolverKeepTheirRecordedBits) {
  const YAML::Node spec = YAML::LoadFile(kRuns);
  const bool update = std::getenv("SFRC_UPDATE_SAME_BITS") != nullptr;
  YAML::Node recorded;
  if (!update) {
    ASSERT_TRUE(fs::exists(kChecksums)) << kChecksums << " is missing: record it with SFRC_UPDATE_SAME_BITS=1";
    recorded = YAML::LoadFile(kChecksums);
    if (recorded["build"].as<std::string>() != build_signature())
      GTEST_SKIP() << "the checksums were recorded on another build (" << recorded["build"].as<std::string>()
                   << "); this is " << build_signature() << ": record them for this build at the commit before a change";
  }
  Ignore ignore;
  for (const auto& a : spec["ignore"]["attributes"]) ignore.attributes.insert(a.as<std::string>());
  for (const auto& g : spec["ignore"]["groups"]) ignore.groups.insert(g.as<std::string>());

  const fs::path dir = fs::path(testing::TempDir()) / "sfrc_same_bits";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& f : spec["files"]) std::ofstream(dir / f.first.as<std::string>()) << f.second.as<std::string>();

  YAML::Node digests;
  for (const auto& run : spec["runs"]) {
    const std::string name = run["name"].as<std::string>();
    std::string command = replace_all(run["run"].as<std::string>(), "{bin}", SFRC_TEST_BIN_DIR);
    if (command.rfind(SFRC_TEST_BIN_DIR, 0) != 0) command = std::string(SFRC_TEST_BIN_DIR) + "/" + command;
    ASSERT_EQ(run_command(command, dir), 0) << name << ": " << command << "\nsee " << (dir / "log.txt");
    for (const auto& o : run["outputs"]) {
      const std::string file = o.as<std::string>();
      const auto d = file_digests((dir / file).string(), ignore);
      ASSERT_FALSE(d.empty()) << name << ": " << file << " is not an HDF5 file";
      for (const auto& [object, digest] : d) digests[file][object] = digest;
    }
  }

  if (update) {
    YAML::Emitter e;
    e << YAML::BeginMap << YAML::Key << "build" << YAML::Value << build_signature() << YAML::Key << "files" << YAML::Value
      << digests << YAML::EndMap;
    std::ofstream(kChecksums) << "# Written by test_same_bits.cpp (SFRC_UPDATE_SAME_BITS=1): do not edit.\n"
                              << e.c_str() << "\n";
    std::cout << "recorded " << kChecksums << "\n";
    return;
  }
  // Every recorded object has the same digest, and nothing new appeared.
  for (const auto& file : recorded["files"]) {
    const std::string f = file.first.as<std::string>();
    for (const auto& object : file.second) {
      const std::string o = object.first.as<std::string>();
      const YAML::Node now = digests[f][o];
      EXPECT_TRUE(now && now.as<std::string>() == object.second.as<std::string>())
          << f << " " << o << " changed" << (now ? "" : " (missing)");
    }
  }
  for (const auto& file : digests)
    for (const auto& object : file.second)
      EXPECT_TRUE(recorded["files"][file.first.as<std::string>()][object.first.as<std::string>()])
          << file.first << " " << object.first << " is new: record the checksums again";
}
