// Command-line behaviour of the tools, as data (tests/tools/cases/*.yaml): each case runs a tool
// and checks its exit status, the words its messages and its output must contain, the keys and
// values of its JSON summary, and whether the output file exists afterwards.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "sfrc/core/json.hpp"

namespace fs = std::filesystem;

namespace {

struct Case {
  std::string name;
  YAML::Node node;
};

std::vector<Case> load_cases() {
  std::vector<Case> out;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(std::string(SFRC_TEST_SOURCE_DIR) + "/tests/tools/cases"))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files)
    for (const auto& n : YAML::LoadFile(f.string())) out.push_back({n["name"].as<std::string>(), n});
  return out;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

struct Result {
  int status;
  std::string out, err;
};

Result run(const std::string& command, const std::string& dir) {
  const std::string out_file = dir + "/stdout.txt", err_file = dir + "/stderr.txt";
  const std::string full = "cd '" + dir + "' && " + command + " >'" + out_file + "' 2>'" + err_file + "'";
  const int raw = std::system(full.c_str());
  auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out_file), slurp(err_file)};
}

// The value at a dotted key of a JSON summary ("models.fft.E11"; a number indexes an array:
// "cells.0"), or nullptr.
const sfrc::Json* json_at(const sfrc::Json& j, const std::string& p) {
  const sfrc::Json* cur = &j;
  std::size_t start = 0;
  while (cur && start <= p.size()) {
    const auto dot = p.find('.', start);
    const std::string part = p.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (cur->is_array()) {
      const auto& items = cur->items();
      const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
      cur = index && std::stoul(part) < items.size() ? &items[std::stoul(part)] : nullptr;
    } else {
      cur = cur->find(part);
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return cur;
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

// Every file and folder under `dir` with its content ("" for a folder), but the driver's captures.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = fs::relative(entry.path(), dir).string();
    if (name == "stdout.txt" || name == "stderr.txt") continue;
    std::string content;
    if (entry.is_regular_file()) {
      std::ifstream in(entry.path(), std::ios::binary);
      content.assign((std::istreambuf_iterator<char>(in)), {});
    }
    out[name] = content;
  }
  return out;
}

class ToolCli : public testing::TestWithParam<Case> {};

TEST_P(ToolCli, Behaves) {
  const Case& c = GetParam();
  const fs::path dir = fs::path(testing::TempDir()) / ("sfrc_cli_" + c.name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto expand = [&](std::string s) {
    s = replace_all(s, "{tmp}", dir.string());
    s = replace_all(s, "{data}", SFRC_TEST_DATA_DIR);
    s = replace_all(s, "{bin}", SFRC_TEST_BIN_DIR);
    return s;
  };
  if (c.node["files"])
    for (const auto& f : c.node["files"]) {
      std::ofstream(dir / f.first.as<std::string>()) << expand(f.second.as<std::string>());
    }
  std::string command = std::string(SFRC_TEST_BIN_DIR) + "/" + expand(c.node["run"].as<std::string>());
  const int want = c.node["exit"] ? c.node["exit"].as<int>() : 0;
  // A refused run of one tool leaves the folder as it found it: nothing created, changed or
  // removed (the driver's own stdout.txt and stderr.txt aside). When a failure case is a set-up
  // chain ending in `&& TOOL ...`, the set-up runs first and the folder is compared around the
  // last command.
  const std::size_t last_and = command.rfind("&&");
  const bool ends_in_one_command =
      want != 0 && last_and != std::string::npos && command.find_first_of("&;|()", last_and + 2) == std::string::npos;
  if (ends_in_one_command) {
    const std::string setup = command.substr(0, last_and);
    const Result s = run(setup, dir.string());
    ASSERT_EQ(s.status, 0) << "the set-up of a failure case failed: " << setup << "\nstderr:\n" << s.err;
    command = command.substr(last_and + 2);
  }
  const bool one_command = command.find_first_of("&;|()") == std::string::npos;
  const auto before = want != 0 && one_command ? snapshot(dir) : std::map<std::string, std::string>{};
  const Result r = run(command, dir.string());
  EXPECT_EQ(r.status, want) << command << "\nstderr:\n" << r.err;
  if (want != 0 && one_command) {
    const auto after = snapshot(dir);
    for (const auto& [path, content] : after) {
      const auto was = before.find(path);
      EXPECT_TRUE(was != before.end()) << "the refused run created " << path;
      if (was != before.end()) {
        EXPECT_TRUE(was->second == content) << "the refused run changed " << path;
      }
    }
    for (const auto& [path, content] : before) EXPECT_TRUE(after.count(path)) << "the refused run removed " << path;
  }
  if (c.node["stderr"])
    for (const auto& word : c.node["stderr"]) {
      const std::string w = expand(word.as<std::string>());
      EXPECT_NE(r.err.find(w), std::string::npos) << "stderr lacks '" << w << "':\n" << r.err;
    }
  if (c.node["stdout"])
    for (const auto& word : c.node["stdout"]) {
      const std::string w = expand(word.as<std::string>());
      EXPECT_NE(r.out.find(w), std::string::npos) << "stdout lacks '" << w << "':\n" << r.out;
    }
  if (c.node["json"] || c.node["values"]) {
    sfrc::Json j;
    ASSERT_NO_THROW(j = sfrc::Json::parse(r.out)) << r.out;
    if (c.node["json"]) {
      for (const auto& path : c.node["json"])
        EXPECT_NE(json_at(j, path.as<std::string>()), nullptr) << "JSON summary lacks " << path << ":\n" << r.out;
    }
    // values: {key: [expected, tolerance]} (absolute) or {key: text}.
    if (c.node["values"]) {
      for (const auto& v : c.node["values"]) {
        const std::string key = v.first.as<std::string>();
        const sfrc::Json* x = json_at(j, key);
        ASSERT_NE(x, nullptr) << "JSON summary lacks " << key << ":\n" << r.out;
        if (v.second.IsSequence()) {
          ASSERT_TRUE(x->is_number()) << key << " is not a number:\n" << r.out;
          EXPECT_NEAR(x->number(), v.second[0].as<double>(), v.second[1].as<double>()) << key;
        } else {
          ASSERT_TRUE(x->is_string()) << key << " is not text:\n" << r.out;
          EXPECT_EQ(x->string(), v.second.as<std::string>()) << key;
        }
      }
    }
  }
  if (c.node["creates"]) {
    for (const auto& f : c.node["creates"]) EXPECT_TRUE(fs::exists(expand(f.as<std::string>()))) << f;
  }
  if (c.node["absent"]) {
    for (const auto& f : c.node["absent"]) EXPECT_FALSE(fs::exists(expand(f.as<std::string>()))) << f;
  }
  // No temporary files may be left behind in the working directory, whatever happened.
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
}

INSTANTIATE_TEST_SUITE_P(Cases, ToolCli, testing::ValuesIn(load_cases()),
                         [](const testing::TestParamInfo<Case>& info) { return info.param.name; });

}  // namespace
