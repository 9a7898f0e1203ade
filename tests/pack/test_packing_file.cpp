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
  Model m{tiny(), {1, 1, 0}, {1, 2}, {}, 0};
  write_model(path, m, {"test", "", ""});
  const Model r = read_model(path);
  EXPECT_EQ(r.phase, m.phase);
  EXPECT_EQ(r.kind, m.kind);
  // A model is not a packing, and the reader says so.
  const std::string msg = message_of([&] { read_packing(path); });
  EXPECT_NE(msg.find("wrong kind"), std::string::npos) << msg;
  EXPECT_NE(msg.find("packing"), std::string::npos) << msg;
  // Kinds that contradict the phases.
  Model bad{tiny(), {1, 1, 0}, {1, 1}, {}, 0};
  write_model(temp_path("bad_model.h5"), bad, {"test", "", ""});
  const std::string k = message_of([&] { read_model(temp_path("bad_model.h5")); });
  EXPECT_NE(k.find("/bonds/kind"), std::string::npos) << k;
  EXPECT_NE(k.find("row 1"), std::string::npos) << k;
}

namespace {

// tiny() with particles 0 and 2 glass: both bonds are interface bonds.
Model two_interfaces() {
  Model m{tiny(), {1, 0, 1}, {2, 2}, {}, 0};
  m.interface_normal = {0.6, 0.8, 0.0, 0.0, -1.0, 0.0};
  m.interface_area = 1.2345678901234567e-7;
  return m;
}

// A model file by hand, with `rows` rows of normals (one per interface bond is right).
void write_model_by_hand(const std::string& path, std::size_t rows) {
  const Model m = two_interfaces();
  {
    io::OutputFile out(path);
    io::File& f = out.file();
    io::write_header(f, "model", {"test", "", "", ""});
    f.set_attribute("compacity", 0.1);
    f.set_attribute("coordination", 1.0);
    f.set_attribute("epsilon", 0.05);
    f.set_attribute("seed", std::int64_t{7});
    f.write("particles/position", m.packing.position, {3, 3}, "m");
    f.write("particles/radius", m.packing.radius, {3}, "m");
    f.write("particles/phase", m.phase, {3}, "1");
    f.write("bonds/pairs", m.packing.pairs, {2, 2}, "1");
    f.write("bonds/kind", m.kind, {2}, "1");
    std::vector<double> normals(3 * rows, 0.0);
    for (std::size_t r = 0; r < rows; ++r) normals[3 * r] = 1.0;
    f.write("bonds/interface_normal", normals, {rows, 3}, "1");
    f.write("box/size", m.packing.box.size.data(), {3}, "m");
    f.write("box/origin", m.packing.box.origin.data(), {3}, "m");
    const std::uint8_t per[3] = {1, 0, 0};
    f.write("box/periodic", per, {3}, "1");
    out.commit();
  }
}

}  // namespace

TEST(PackingFile, ModelKeepsInterfaceNormalsAndAreaBitForBit) {
  const std::string path = temp_path("model_normals.h5");
  const Model m = two_interfaces();
  write_model(path, m, {"test", "", ""});
  const Model r = read_model(path);
  EXPECT_EQ(r.interface_normal, m.interface_normal);
  EXPECT_EQ(r.interface_area, m.interface_area);
  const io::File f = io::open_kind(path, "model");
  EXPECT_EQ(f.info("bonds/interface_normal").shape, (io::Shape{2, 3}));
  EXPECT_EQ(f.units("bonds/interface_normal"), "1");
  // No interface bond: an empty [0, 3] dataset, read back empty.
  const Model none{tiny(), {0, 0, 0}, {0, 0}, {}, 0};
  write_model(path, none, {"test", "", ""});
  EXPECT_EQ(io::open_kind(path, "model").info("bonds/interface_normal").shape, (io::Shape{0, 3}));
  EXPECT_TRUE(read_model(path).interface_normal.empty());
}

TEST(PackingFile, ModelWithoutInterfaceNormalsStillReads) {
  // A model without normals (as written before they existed): no dataset, no attribute.
  const std::string path = temp_path("model_old.h5");
  const Model m{tiny(), {1, 1, 0}, {1, 2}, {}, 0};
  write_model(path, m, {"test", "", ""});
  const io::File f = io::open_kind(path, "model");
  EXPECT_FALSE(f.exists("bonds/interface_normal"));
  EXPECT_FALSE(f.has_attribute("interface_area"));
  const Model r = read_model(path);
  EXPECT_TRUE(r.interface_normal.empty());
  EXPECT_EQ(r.interface_area, 0.0);
  EXPECT_EQ(r.kind, m.kind);
}

TEST(PackingFile, ModelWithBadInterfaceNormalsIsRefused) {
  // A normal that is not a unit vector: the dataset and the row are named.
  const std::string path = temp_path("model_bad_normal.h5");
  Model m = two_interfaces();
  m.interface_normal[5] = 1.00001;  // row 1: [0, -1, 1.00001]
  write_model(path, m, {"test", "", ""});
  std::string msg = message_of([&] { read_model(path); });
  EXPECT_NE(msg.find("model_bad_normal.h5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("/bonds/interface_normal"), std::string::npos) << msg;
  EXPECT_NE(msg.find("row 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unit vector"), std::string::npos) << msg;
  m.interface_normal = {1.0, 0.0, 0.0, 0.0, 1.0 + 1e-7, 0.0};  // within 1e-6
  write_model(path, m, {"test", "", ""});
  EXPECT_EQ(read_model(path).interface_normal, m.interface_normal);
  // Three rows for two interface bonds.
  write_model_by_hand(path, 2);
  EXPECT_EQ(read_model(path).interface_normal.size(), 6u);
  write_model_by_hand(path, 3);
  msg = message_of([&] { read_model(path); });
  EXPECT_NE(msg.find("/bonds/interface_normal"), std::string::npos) << msg;
  EXPECT_NE(msg.find("3 rows"), std::string::npos) << msg;
  EXPECT_NE(msg.find("one per interface bond"), std::string::npos) << msg;
  // The writer refuses normals that are not one per interface bond.
  Model short_normals = two_interfaces();
  short_normals.interface_normal.resize(3);
  msg = message_of([&] { write_model(temp_path("never_normals.h5"), short_normals, {"test", "", ""}); });
  EXPECT_NE(msg.find("/bonds/interface_normal"), std::string::npos) << msg;
  EXPECT_NE(msg.find("inconsistent model"), std::string::npos) << msg;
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
  Model m{tiny(), {1, 0}, {}, {}, 0};
  EXPECT_THROW(write_model(path, m, {"test", "", ""}), Error);
  EXPECT_FALSE(std::filesystem::exists(path));
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}
