// Files of kind packing and model: round trip and read-side validation.
#include <gtest/gtest.h>

#include <filesystem>

#include "pack_test_util.hpp"
#include "sfrc/io/h5.hpp"
#include "sfrc/io/schema.hpp"
#include "sfrc/micro/fibres.hpp"
#include "sfrc/pack/packing_file.hpp"

using namespace sfrc;
using namespace sfrc::pack;
using sfrc::pack::test::message_of;

namespace {

std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::path(testing::TempDir()) / "sfrc_pack";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

Packing tiny() {
  Packing p;
  p.box.size = {1e-3, 2e-3, 1e-3};
  p.box.origin = {0, -1e-3, 0};
  p.box.periodic = {true, false, false};
  p.position = {1e-4, 0, 5e-4, 2e-4, 0, 5e-4, 3e-4, 1e-4, 5e-4};
  p.radius = {5e-5, 5e-5, 6e-5};
  p.pairs = {0, 1, 1, 2};
  p.epsilon = 0.05;
  p.seed = 7;
  return p;
}

// Writes a packing file by hand with one dataset replaced (or left out when data is empty).
void write_broken(const std::string& path, const std::string& dataset, const std::vector<std::uint32_t>& data,
                  const io::Shape& shape, const std::string& kind = "packing") {
  const Packing p = tiny();
  io::OutputFile out(path);
  io::File& f = out.file();
  io::write_header(f, kind, {"test", "", "", ""});
  f.set_attribute("compacity", 0.1);
  f.set_attribute("coordination", 1.0);
  f.set_attribute("epsilon", 0.05);
  f.set_attribute("seed", std::int64_t{7});
  f.write("particles/position", p.position, {3, 3}, "m");
  f.write("particles/radius", p.radius, {3}, "m");
  if (dataset != "bonds/pairs") f.write("bonds/pairs", p.pairs, {2, 2}, "1");
  else if (!data.empty()) f.write("bonds/pairs", data, shape, "1");
  f.write("box/size", p.box.size.data(), {3}, "m");
  f.write("box/origin", p.box.origin.data(), {3}, "m");
  const std::uint8_t per[3] = {1, 0, 0};
  f.write("box/periodic", per, {3}, "1");
  out.commit();
}

}  // namespace

TEST(PackingFile, RoundTrip) {
  const std::string path = temp_path("tiny.h5");
  const Packing p = tiny();
  Quality q = measure_quality(p);
  write_packing(path, p, {"test", "cmd", "particles: 3\n"}, &q);
  EXPECT_TRUE(std::filesystem::exists(temp_path("tiny.xdmf")));
  const Packing r = read_packing(path);
  EXPECT_EQ(r.position, p.position);
  EXPECT_EQ(r.radius, p.radius);
  EXPECT_EQ(r.pairs, p.pairs);
  EXPECT_EQ(r.box.size, p.box.size);
  EXPECT_EQ(r.box.origin, p.box.origin);
  EXPECT_EQ(r.box.periodic, p.box.periodic);
  EXPECT_EQ(r.epsilon, 0.05);
  EXPECT_EQ(r.seed, 7u);
  const io::File f = io::open_kind(path, "packing");
  EXPECT_NEAR(f.attribute_number("coordination"), 4.0 / 3.0, 1e-15);
  EXPECT_NEAR(f.attribute_number("compacity"), p.compacity(), 1e-18);
}

TEST(PackingFile, ModelRoundTripAndConsistency) {
  const std::string path = temp_path("model.h5");
  Model m{tiny(), {1, 1, 0}, {1, 2}};
  write_model(path, m, {"test", "", ""});
  const Model r = read_model(path);
  EXPECT_EQ(r.phase, m.phase);
  EXPECT_EQ(r.kind, m.kind);
  // A model is not a packing, and the reader says so.
  const std::string msg = message_of([&] { read_packing(path); });
  EXPECT_NE(msg.find("wrong kind"), std::string::npos) << msg;
  EXPECT_NE(msg.find("packing"), std::string::npos) << msg;
  // Kinds that contradict the phases.
  Model bad{tiny(), {1, 1, 0}, {1, 1}};
  write_model(temp_path("bad_model.h5"), bad, {"test", "", ""});
  const std::string k = message_of([&] { read_model(temp_path("bad_model.h5")); });
  EXPECT_NE(k.find("/bonds/kind"), std::string::npos) << k;
  EXPECT_NE(k.find("row 1"), std::string::npos) << k;
}

TEST(PackingFile, ReadSideValidation) {
  const std::string path = temp_path("broken.h5");
  write_broken(path, "bonds/pairs", {}, {});
  std::string msg = message_of([&] { read_packing(path); });
  EXPECT_NE(msg.find("broken.h5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("/bonds/pairs"), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing"), std::string::npos) << msg;

  write_broken(path, "bonds/pairs", {0, 1, 2, 1, 2, 0}, {2, 3});
  msg = message_of([&] { read_packing(path); });
  EXPECT_NE(msg.find("/bonds/pairs"), std::string::npos) << msg;
  EXPECT_NE(msg.find("wrong shape"), std::string::npos) << msg;

  write_broken(path, "bonds/pairs", {0, 1, 2, 1}, {2, 2});
  msg = message_of([&] { read_packing(path); });
  EXPECT_NE(msg.find("row 1: [2, 1]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("i < j"), std::string::npos) << msg;

  write_broken(path, "bonds/pairs", {0, 1, 1, 3}, {2, 2});
  msg = message_of([&] { read_packing(path); });
  EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
  EXPECT_NE(msg.find("< 3"), std::string::npos) << msg;

  write_broken(path, "", {}, {}, "fibres");
  msg = message_of([&] { read_packing(path); });
  EXPECT_NE(msg.find("wrong kind"), std::string::npos) << msg;

  // A centre outside the box.
  Packing p = tiny();
  p.position[4] = 1.5e-3;
  write_packing(path, p, {"test", "", ""});
  msg = message_of([&] { read_packing(path); });
  EXPECT_NE(msg.find("/particles/position"), std::string::npos) << msg;
  EXPECT_NE(msg.find("outside the box"), std::string::npos) << msg;
}

TEST(PackingFile, NothingHalfWritten) {
  // A failed write (here: an inconsistent model) leaves no file and no temporary behind. In a
  // folder of its own: ctest runs the other tests beside it, and their writes have temporaries.
  const auto dir = std::filesystem::path(testing::TempDir()) / "sfrc_pack_nothing_half_written";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "never.h5").string();
  Model m{tiny(), {1, 0}, {}};
  EXPECT_THROW(write_model(path, m, {"test", "", ""}), Error);
  EXPECT_FALSE(std::filesystem::exists(path));
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}
