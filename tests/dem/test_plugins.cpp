// The plugin mechanism end to end: sfrc-dem's own main linked with a toy bond physics and a toy
// scene kind (tests/dem/plugins/, one file and one registration each) runs a scene that names
// both. The toy springs stiffen the block (a smaller compliance), their energy enters the
// balance of the static run (Clapeyron: the work of the load equals the energy stored in every
// bond set, which fails if the toy's forces, stiffness and energy disagree or if the run skipped
// its set), their per-bond output reaches the frames, and the real sfrc-dem, built without them,
// refuses both names.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "sfrc/core/json.hpp"
#include "sfrc/io/h5.hpp"

namespace fs = std::filesystem;
using namespace sfrc;

namespace {

struct Outcome {
  int status = -1;
  std::string out, err;
};

Outcome run(const fs::path& dir, const std::string& command) {
  const std::string full = "cd '" + dir.string() + "' && " + command + " >out.txt 2>err.txt";
  const int raw = std::system(full.c_str());
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(dir / "out.txt"), slurp(dir / "err.txt")};
}

// The toy_pull scene with the given physics; `springs`: with the toy springs' section.
std::string scene(const std::string& physics, bool springs) {
  return "scene: toy_pull\nsolver: linear-static\nphysics: " + physics +
         "\nmaterial: {E_mu: 10 GPa, r_mu: 0.5}\ntoy_pull: {force: 0.1 N}\noutput: {frames: 1}\n" +
         (springs ? "toy_springs: {stiffness: 3e5 N/m}\n" : "");
}

// Each test in a folder of its own (ctest runs them side by side), with a packing and the scenes.
class Plugins : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) / ("sfrc_dem_plugins_" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ASSERT_EQ(run(std::string(SFRC_TEST_BIN_DIR) + "/sfrc-pack -o pack.h5 --set particles=400 --set compacity=0.55 -q").status, 0);
    std::ofstream(dir_ / "beams.yaml") << scene("[beams]", false);
    std::ofstream(dir_ / "stray.yaml") << scene("[beams]", true);
    std::ofstream(dir_ / "springs.yaml") << scene("[beams, toy_springs]", true);
  }
  Outcome run(const std::string& command) const { return ::run(dir_, command); }
  fs::path dir_;
};

TEST_F(Plugins, AToyPhysicsAndAToySceneRunEndToEndThroughSfrcDem) {
  // Without the springs their section is refused (a physics' settings without the physics).
  const Outcome refused = run(std::string(SFRC_DEM_TOYS) + " stray.yaml pack.h5 -o stray.h5");
  EXPECT_NE(refused.status, 0);
  EXPECT_NE(refused.err.find("toy_springs settings without the physics"), std::string::npos) << refused.err;
  const Outcome plain = run(std::string(SFRC_DEM_TOYS) + " beams.yaml pack.h5 -o beams.h5 --json");
  const Outcome stiff = run(std::string(SFRC_DEM_TOYS) + " springs.yaml pack.h5 -o springs.h5 --json");
  ASSERT_EQ(plain.status, 0) << plain.err;
  ASSERT_EQ(stiff.status, 0) << stiff.err;
  const Json a = Json::parse(plain.out), b = Json::parse(stiff.out);
  const double c_plain = a.find("toy_pull")->find("compliance")->number();
  const double c_stiff = b.find("toy_pull")->find("compliance")->number();
  EXPECT_GT(c_plain, 0.0);
  EXPECT_LT(c_stiff, 0.95 * c_plain) << "the springs do not stiffen the block";
  const double springs = b.find("toy_springs")->find("springs")->number();
  EXPECT_GT(springs, 400.0);

  // Clapeyron, with the springs' energy: work of the load = energy stored in all bond sets, to
  // the order of the strain (~2e-5 here: the stored energy is evaluated at the displaced
  // configuration); the springs take 43 % off the compliance, so a run that skipped their
  // energy would miss about as much of it.
  const io::File f = io::File::open_read((dir_ / "springs.h5").string());
  const auto work = f.read<double>("series/energy_external"), stored = f.read<double>("series/energy_elastic");
  ASSERT_FALSE(work.empty());
  EXPECT_GT(work.back(), 0.0);
  EXPECT_NEAR(stored.back(), work.back(), 1e-3 * work.back());
  EXPECT_NEAR(f.group("toy_pull").attribute_number("compliance"), c_stiff, 1e-12 * c_stiff);
  // The toy's per-bond output in the frames, beside the beams' (one array over all bonds).
  const auto force = f.read<float>("frames/000001/bond_toy_force");
  EXPECT_EQ(force.size(), static_cast<std::size_t>(f.attribute_number("bond_count")));
}

TEST_F(Plugins, SfrcDemWithoutThePluginsRefusesTheirNames) {
  const Outcome scene_refused = run(std::string(SFRC_TEST_BIN_DIR) + "/sfrc-dem springs.yaml pack.h5 -o x.h5");
  EXPECT_NE(scene_refused.status, 0);
  EXPECT_NE(scene_refused.err.find("toy_pull"), std::string::npos) << scene_refused.err;
  EXPECT_NE(scene_refused.err.find("custom, delamination, tensile"), std::string::npos) << scene_refused.err;
  EXPECT_FALSE(fs::exists(dir_ / "x.h5"));
}

}  // namespace
