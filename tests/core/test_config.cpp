#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sfrc/core/config.hpp"
#include "sfrc/core/error.hpp"

using namespace sfrc;

namespace {
std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST(Config, ReadsQuantitiesWithUnits) {
  const Config c = Config::from_text("matrix: {E: 2.03 GPa, nu: 0.33}\nlength: 10 um\n", "a.yaml");
  const Config m = c.section("matrix");
  EXPECT_DOUBLE_EQ(m.quantity("E", dim::pressure, Range::positive()), 2.03e9);
  EXPECT_DOUBLE_EQ(m.number("nu", Range::open(-1, 0.5)), 0.33);
  EXPECT_DOUBLE_EQ(c.quantity("length", dim::length, Range::positive()), 1e-5);
  EXPECT_NO_THROW(c.check_unknown_keys());
}

TEST(Config, WrongDimensionNamesFileAndField) {
  const Config c = Config::from_text("fibre_diameter: 2 GPa\n", "run.yaml");
  const std::string msg = message_of([&] { c.quantity("fibre_diameter", dim::length, Range::positive()); });
  EXPECT_TRUE(contains(msg, "run.yaml")) << msg;
  EXPECT_TRUE(contains(msg, "fibre_diameter")) << msg;
  EXPECT_TRUE(contains(msg, "2 GPa")) << msg;
  EXPECT_TRUE(contains(msg, "wrong unit")) << msg;
}

TEST(Config, OutOfRangeNamesTheAllowedRange) {
  const Config c = Config::from_text("m: {E: -2 GPa}\nvolume_fraction: 1.2\n", "x.yaml");
  std::string msg = message_of([&] { c.section("m").quantity("E", dim::pressure, Range::positive()); });
  EXPECT_TRUE(contains(msg, "m.E")) << msg;
  EXPECT_TRUE(contains(msg, "(0, inf) Pa")) << msg;
  msg = message_of([&] { c.number("volume_fraction", Range::closed(0, 1)); });
  EXPECT_TRUE(contains(msg, "[0, 1]")) << msg;
}

TEST(Config, RejectsNan) {
  const Config c = Config::from_text("x: .nan\ny: nan\n", "x.yaml");
  EXPECT_THROW(c.number("x", Range::any()), Error);
  EXPECT_THROW(c.number("y", Range::any()), Error);
}

TEST(Config, UnknownKeyIsReportedWithSuggestion) {
  const Config c = Config::from_text("volume_fracton: 0.2\nseed: 1\n", "typo.yaml");
  c.integer("seed", Range::any());
  c.number("volume_fraction", 0.157, Range::closed(0, 1));
  const std::string msg = message_of([&] { c.check_unknown_keys(); });
  EXPECT_TRUE(contains(msg, "volume_fracton")) << msg;
  EXPECT_TRUE(contains(msg, "did you mean 'volume_fraction'")) << msg;
}

TEST(Config, UnknownNestedKey) {
  const Config c = Config::from_text("matrix: {E: 1 GPa, nuu: 0.3}\n", "n.yaml");
  c.section("matrix").quantity("E", dim::pressure, Range::positive());
  const std::string msg = message_of([&] { c.check_unknown_keys(); });
  EXPECT_TRUE(contains(msg, "matrix.nuu")) << msg;
}

TEST(Config, MalformedYamlNamesLine) {
  const std::string msg = message_of([] { Config::from_text("a: 1\nb: [1, 2\n", "bad.yaml"); });
  EXPECT_TRUE(contains(msg, "bad.yaml")) << msg;
  EXPECT_TRUE(contains(msg, "malformed YAML")) << msg;
}

TEST(Config, MissingFile) {
  const std::string msg = message_of([] { Config::from_file("/nonexistent/dir/x.yaml"); });
  EXPECT_TRUE(contains(msg, "/nonexistent/dir/x.yaml")) << msg;
  EXPECT_TRUE(contains(msg, "no such file")) << msg;
}

TEST(Config, OverridesCreateNestedKeysAndLists) {
  Config c = Config::from_text("matrix: {E: 1 GPa}\n", "o.yaml");
  c.apply_override("matrix.E=3 GPa");
  c.apply_override("fibre.nu=0.2");
  c.apply_override("voxels=[32, 64]");
  EXPECT_DOUBLE_EQ(c.section("matrix").quantity("E", dim::pressure, Range::positive()), 3e9);
  EXPECT_DOUBLE_EQ(c.section("fibre").number("nu", Range::any()), 0.2);
  EXPECT_EQ(c.strings("voxels"), (std::vector<std::string>{"32", "64"}));
  EXPECT_THROW(c.apply_override("no-equals-sign"), Error);
}

TEST(Config, DefaultsAppearInTheResolvedDump) {
  const Config c = Config::from_text("{}", "d.yaml");
  EXPECT_EQ(c.integer("seed", 7, Range::any()), 7);
  EXPECT_EQ(c.choice("axis", "x", {"x", "y", "z"}), "x");
  const std::string dump = c.dump();
  EXPECT_TRUE(contains(dump, "seed: 7")) << dump;
  EXPECT_TRUE(contains(dump, "axis: x")) << dump;
}

TEST(Config, ChoiceListsAlternatives) {
  const Config c = Config::from_text("axis: w\n", "c.yaml");
  const std::string msg = message_of([&] { c.choice("axis", {"x", "y", "z"}); });
  EXPECT_TRUE(contains(msg, "x, y, z")) << msg;
}

TEST(Config, IntegerRejectsFractions) {
  const Config c = Config::from_text("n: 2.5\n", "i.yaml");
  EXPECT_THROW(c.integer("n", Range::any()), Error);
}

// 1e12 is a whole number in exponent form: taken as the integer it is; beyond int64 or a
// fraction is refused (a reader that casts would make 1e20 a wrapped value, 2.5 a 2).
TEST(Config, IntegerTakesWholeNumbersInExponentForm) {
  const Config c = Config::from_text("n: 1e12\nbig: 1e20\nhalf: 2.5e0\nkey: 1\nkey2: x\n", "i.yaml");
  EXPECT_EQ(c.integer("n", Range::any()), 1000000000000);
  EXPECT_TRUE(contains(message_of([&] { c.integer("big", Range::any()); }), "too large"));
  EXPECT_TRUE(contains(message_of([&] { c.integer("half", Range::any()); }), "whole number"));
  EXPECT_TRUE(contains(message_of([&] { c.integer("key2", Range::any()); }), "expected an integer"));
}

// A key given twice is refused with its dotted path (YAML keeps the first silently).
TEST(Config, KeyGivenTwiceIsRefused) {
  const std::string msg = message_of([] { Config::from_text("a: 1\nm: {x: 1, y: 2, x: 3}\n", "d.yaml"); });
  EXPECT_TRUE(contains(msg, "d.yaml")) << msg;
  EXPECT_TRUE(contains(msg, "m.x")) << msg;
  EXPECT_TRUE(contains(msg, "given twice")) << msg;
}

TEST(Config, EditDistance) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("same", "same"), 0u);
}

TEST(Config, MissingKeyPointsAtItsTypo) {
  const Config c = Config::from_text("volume_fracton: 0.2\n", "t.yaml");
  const std::string msg = message_of([&] { c.number("volume_fraction", Range::closed(0, 1)); });
  EXPECT_TRUE(contains(msg, "volume_fracton")) << msg;
  EXPECT_TRUE(contains(msg, "typo")) << msg;
}
