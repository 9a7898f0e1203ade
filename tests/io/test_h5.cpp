#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sfrc/core/error.hpp"
#include "sfrc/io/h5.hpp"
#include "sfrc/io/xdmf.hpp"

using namespace sfrc;
using namespace sfrc::io;
namespace fs = std::filesystem;

namespace {
std::string temp_path(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / "sfrc_io";
  fs::create_directories(dir);
  return (dir / name).string();
}
std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(H5, RoundTripTypesShapesUnitsAttributes) {
  const std::string path = temp_path("roundtrip.h5");
  {
    File f = File::create(path);
    Group g = f.create_group("particles/sub");
    g.write<double>("position", std::vector<double>{1, 2, 3, 4, 5, 6}, {2, 3}, "m");
    g.write<std::uint32_t>("pairs", std::vector<std::uint32_t>{0, 1}, {1, 2}, "1");
    g.write<std::uint8_t>("phase", std::vector<std::uint8_t>{0, 1, 1}, {3}, "1");
    g.set_attribute("compacity", 0.64);
    g.set_attribute("seed", std::int64_t{42});
    g.set_attribute("spacing", std::vector<double>{1e-6, 2e-6, 3e-6});
    g.set_attribute("note", "ünïcode");
    f.write_string("provenance/config", "a: 1\n");
  }
  File f = File::open_read(path);
  Group g = f.group("particles/sub");
  Shape shape;
  const auto pos = g.read<double>("position", {0, 3}, "m", &shape);
  EXPECT_EQ(shape, (Shape{2, 3}));
  EXPECT_DOUBLE_EQ(pos[5], 6.0);
  EXPECT_EQ(g.read<std::uint32_t>("pairs")[1], 1u);
  // Integer datasets may be read into another integer type.
  EXPECT_EQ(g.read<std::int64_t>("phase")[2], 1);
  EXPECT_DOUBLE_EQ(g.attribute_number("compacity"), 0.64);
  EXPECT_DOUBLE_EQ(g.attribute_number("seed"), 42.0);
  EXPECT_EQ(g.attribute_numbers("spacing").size(), 3u);
  EXPECT_EQ(g.attribute_string("note"), "ünïcode");
  EXPECT_EQ(f.read_string("provenance/config"), "a: 1\n");
  EXPECT_EQ(g.units("position"), "m");
  EXPECT_TRUE(f.exists("particles/sub/phase"));
  EXPECT_FALSE(f.exists("particles/nothing/here"));
}

TEST(H5, ReadValidationNamesFileAndDataset) {
  const std::string path = temp_path("validate.h5");
  {
    File f = File::create(path);
    f.write<double>("a", std::vector<double>(6, 1.0), {2, 3}, "m");
  }
  File f = File::open_read(path);
  std::string msg = message_of([&] { f.read<double>("a", {0, 2}); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("/a"), std::string::npos) << msg;
  EXPECT_NE(msg.find("wrong shape [2, 3]"), std::string::npos) << msg;
  msg = message_of([&] { f.read<std::uint32_t>("a"); });
  EXPECT_NE(msg.find("wrong type float64"), std::string::npos) << msg;
  msg = message_of([&] { f.read<double>("a", {}, "Pa"); });
  EXPECT_NE(msg.find("wrong units"), std::string::npos) << msg;
  msg = message_of([&] { f.read<double>("missing"); });
  EXPECT_NE(msg.find("missing dataset"), std::string::npos) << msg;
}

TEST(H5, LargeDatasetsAreChunkedAndCompressed) {
  const std::string path = temp_path("big.h5");
  const std::size_t n = 128;
  std::vector<std::uint8_t> grid(n * n * n, 0);
  for (std::size_t i = 0; i < grid.size(); i += 7) grid[i] = 1;
  {
    File f = File::create(path);
    f.write("grid", grid, {n, n, n}, "1");
  }
  EXPECT_LT(fs::file_size(path), grid.size() / 4);  // compression worked
  File f = File::open_read(path);
  EXPECT_EQ(f.read<std::uint8_t>("grid"), grid);
}

// A snapshot held in memory (nothing on disk) copies into a file on disk with its datasets,
// units and attributes; a copy onto an existing name is refused and leaves it as it was.
TEST(H5, InMemoryGroupCopiesIntoAFileAndNeverOverwrites) {
  const std::string path = temp_path("copy_target.h5");
  const std::vector<double> big(300000, 0.25), small{1.0, -2.0, 3.5};
  {
    File memory = File::in_memory("snapshot"), other = File::in_memory("snapshot");  // two of one name
    other.create_group("state").write("small", big, {100000, 3}, "m");
    Group g = memory.create_group("state");
    g.write("big", big, {100000, 3}, "m");
    g.create_group("inner").write("small", small, {3}, "N");
    g.set_attribute("count", std::int64_t{7});
    EXPECT_FALSE(fs::exists("snapshot"));
    File f = File::create(path);
    f.create_group("old").write("small", small, {3}, "N");
    f.create_group("target").copy_group(g, "state");
    const std::string message = message_of([&] { f.copy_group(g, "old"); });
    EXPECT_NE(message.find("already exists"), std::string::npos) << message;
    EXPECT_NE(message.find("old"), std::string::npos) << message;
  }
  const File f = File::open_read(path);
  EXPECT_EQ(f.read<double>("target/state/big", {100000, 3}, "m"), big);
  EXPECT_EQ(f.read<double>("target/state/inner/small", {3}, "N"), small);
  EXPECT_EQ(f.group("target/state").attribute_number("count"), 7.0);
  EXPECT_EQ(f.read<double>("old/small", {3}, "N"), small);
  EXPECT_FALSE(f.exists("old/big"));
}

TEST(H5, NotAnHdf5File) {
  const std::string path = temp_path("not.h5");
  std::ofstream(path) << "plain text";
  const std::string msg = message_of([&] { File::open_read(path); });
  EXPECT_NE(msg.find("not an HDF5 file"), std::string::npos) << msg;
  EXPECT_NE(message_of([&] { File::open_read(temp_path("absent.h5")); }).find("no such file"), std::string::npos);
}

TEST(OutputFileTest, NothingUnderTheFinalNameUntilCommit) {
  const std::string path = temp_path("atomic.h5");
  fs::remove(path);
  {
    OutputFile out(path);
    out.file().write<double>("x", std::vector<double>{1}, {1}, "1");
    EXPECT_FALSE(fs::exists(path));
    out.commit();
  }
  EXPECT_TRUE(fs::exists(path));
  // An abandoned output leaves neither the final file nor a temporary behind.
  const std::string other = temp_path("abandoned.h5");
  fs::remove(other);
  {
    OutputFile out(other);
    out.file().write<double>("x", std::vector<double>{1}, {1}, "1");
  }
  EXPECT_FALSE(fs::exists(other));
  for (const auto& entry : fs::directory_iterator(fs::path(other).parent_path()))
    EXPECT_EQ(entry.path().filename().string().find(".abandoned.h5.tmp"), std::string::npos);
}

TEST(OutputFileTest, ExistingFileSurvivesAFailedRewrite) {
  const std::string path = temp_path("keep.h5");
  {
    OutputFile out(path);
    out.file().write<double>("x", std::vector<double>{1}, {1}, "1");
    out.commit();
  }
  try {
    OutputFile out(path);
    out.file().write<double>("x", std::vector<double>{2}, {1}, "1");
    throw Error("simulated failure before commit");
  } catch (const Error&) {
  }
  File f = File::open_read(path);
  EXPECT_DOUBLE_EQ(f.read<double>("x")[0], 1.0);
}

TEST(Xdmf, GridAndPointsCompanionsReferenceTheDatasets) {
  const std::string h5 = temp_path("view.h5");
  XdmfGrid g;
  g.cells_zyx = {4, 5, 6};
  g.spacing_xyz = {1e-6, 1e-6, 1e-6};
  g.arrays.push_back({"phase", "/grid/phase", "UChar", 1, 1, "Cell"});
  write_xdmf(xdmf_companion(h5), h5, g);
  std::ifstream in(xdmf_companion(h5));
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("3DCoRectMesh\" Dimensions=\"5 6 7\""), std::string::npos) << text;
  EXPECT_NE(text.find("view.h5:/grid/phase"), std::string::npos) << text;

  XdmfPoints p;
  p.points = 10;
  p.positions = "/particles/position";
  p.lines = 3;
  p.line_connectivity = "/bonds/pairs";
  write_xdmf(temp_path("pts.xdmf"), h5, p);
  std::ifstream in2(temp_path("pts.xdmf"));
  const std::string t2((std::istreambuf_iterator<char>(in2)), {});
  EXPECT_NE(t2.find("Polyvertex"), std::string::npos);
  EXPECT_NE(t2.find("Polyline"), std::string::npos);
}
