#pragma once
// Helpers for the tests that run scenes: small packings on disk and scenes from YAML text.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "sfrc/core/config.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/core/progress.hpp"
#include "sfrc/dem/run/run.hpp"
#include "sfrc/pack/packing.hpp"
#include "sfrc/pack/packing_file.hpp"

namespace sfrc::dem::test {

inline std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::path(testing::TempDir()) / "sfrc_dem";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// A packing of n spheres in a 1 mm cube with walls (CV 0.3, z 8.2), on disk.
inline std::string packing_file(std::size_t n, std::uint64_t seed, double compacity = 0.58) {
  const std::string path = temp_path("packing_" + std::to_string(n) + "_" + std::to_string(seed) + "_" +
                                     std::to_string(static_cast<int>(compacity * 1000)) + ".h5");
  if (std::filesystem::exists(path)) return path;
  pack::PackSettings s;
  s.particles = n;
  s.compacity = compacity;
  s.seed = seed;
  const pack::Packing p = pack::pack(s);
  pack::write_packing(path, p, {"test", "", ""});
  return path;
}

inline Scene scene_from(const std::string& yaml) {
  const Config c = Config::from_text(yaml, "scene.yaml");
  Scene s = read_scene(c);
  c.check_unknown_keys();
  return s;
}

inline Json run(const std::string& yaml, const std::vector<std::string>& inputs, const std::string& output,
                bool resume = false, std::uint64_t interrupt_after = 0) {
  static const bool quiet = [] {
    log::init(-1);
    Progress::set_mode(Progress::Mode::silent);
    return true;
  }();
  (void)quiet;
  RunOptions o;
  o.inputs = inputs;
  o.output = output;
  o.resume = resume;
  o.interrupt_after = interrupt_after;
  o.config_yaml = yaml;
  return run_scene(scene_from(yaml), o);
}

inline double number(const Json& j, const std::string& a, const std::string& b) { return j.find(a)->find(b)->number(); }

}  // namespace sfrc::dem::test
