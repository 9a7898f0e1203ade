#pragma once
// Helpers for the tests that run scenes: small packings on disk and scenes from YAML text.
#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "sfrc/core/config.hpp"
#include "sfrc/core/hash.hpp"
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

// The stamp of the packer these tests link: the test program's size and modification time (it is
// relinked whenever libs/pack or anything else it links changes); "" where it cannot be read.
inline std::string packer_stamp() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::canonical("/proc/self/exe", ec);
  if (ec) return "";
  const auto size = std::filesystem::file_size(exe, ec);
  const auto time = std::filesystem::last_write_time(exe, ec);
  if (ec) return "";
  return std::to_string(size) + "@" + std::to_string(time.time_since_epoch().count());
}

// A packing on disk, made once and reused by later tests and runs of the same program: the file
// name carries a hash of every packer input and of packer_stamp(), so a changed setting or a
// rebuilt packer makes a fresh one (with no stamp, one per process). Catches tests running on
// a packing left in the temporary folder by another packer or other settings.
inline std::string cached_packing(const std::string& name, const pack::PackSettings& s) {
  static const std::string stamp = [] {
    const std::string st = packer_stamp();
    return st.empty() ? "pid" + std::to_string(::getpid()) : st;
  }();
  std::string key = stamp;
  auto add = [&](double x) { key += fmt::format(" {:.17g}", x); };
  for (int k = 0; k < 3; ++k) {
    add(s.box.origin[k]);
    add(s.box.size[k]);
    add(s.box.periodic[k]);
  }
  for (double x : {double(s.particles), s.mean_radius, s.compacity, s.polydispersity, s.truncation,
                   s.coordination.value_or(-1), s.epsilon.value_or(-1), double(s.seed), s.overlap_tolerance,
                   s.start_compacity, double(s.growth_stages), double(s.max_iterations)})
    add(x);
  const std::string path = temp_path(name + "_" + sha256_hex(key).substr(0, 16) + ".h5");
  if (std::filesystem::exists(path)) return path;
  pack::write_packing(path, pack::pack(s), {"test", "", ""});
  return path;
}

// A packing of n spheres in a 1 mm cube with walls (CV 0.3, z 8.2), on disk.
inline std::string packing_file(std::size_t n, std::uint64_t seed, double compacity = 0.58) {
  pack::PackSettings s;
  s.particles = n;
  s.compacity = compacity;
  s.seed = seed;
  return cached_packing("packing_" + std::to_string(n) + "_" + std::to_string(seed), s);
}

// A packed box (walls, CV 0.3, z 8.2) of `size` at the origin, on disk (cached_packing: made
// again when an input or the packer changes).
inline std::string packed_box(const std::string& name, const std::array<double, 3>& size, std::size_t particles,
                              double compacity, std::uint64_t seed) {
  pack::PackSettings s;
  s.box.size = size;
  s.particles = particles;
  s.compacity = compacity;
  s.seed = seed;
  return cached_packing(name, s);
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
