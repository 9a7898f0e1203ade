#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "sfrc/core/config.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/rng.hpp"
#include "sfrc/io/h5.hpp"
#include "sfrc/micro/generator.hpp"
#include "sfrc/micro/voxelise.hpp"

using namespace sfrc;
using namespace sfrc::micro;

namespace {
GeneratorSettings settings(double vf, double sr, std::uint64_t seed = 1) {
  GeneratorSettings s;
  s.lengths.values = {18 * s.fibre_diameter};
  s.volume_fraction = vf;
  s.scale_ratio = sr;
  s.seed = seed;
  return s;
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

TEST(Generator, PaperRevMeetsTheVolumeFractionWithoutOverlaps) {
  for (double sr : {1.2, 1.5, 3.0}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const FibreSet f = generate_fibres(settings(0.157, sr, seed));
      EXPECT_NEAR(f.volume_fraction(), 0.157, 5e-4) << sr;
      EXPECT_NEAR(f.volume_fraction(), 0.157, 1e-12) << "closed exactly by one shortened fibre";
      EXPECT_GE(minimum_surface_distance(f), 0.0) << sr << " " << seed;
      EXPECT_NEAR(f.box_size[0], sr * 180e-6, 1e-15);
    }
  }
}

TEST(Generator, FibreCountOfTheRev) {
  // SR 1.5, L/D 18, D 10 um: box 270 um; pi 5^2 180 um^3 per fibre -> 218.6 fibres at 15.7 %.
  const FibreSet f = generate_fibres(settings(0.157, 1.5));
  EXPECT_EQ(f.size(), 219u);
  int shortened = 0;
  for (double L : f.length) shortened += std::abs(L - 180e-6) > 1e-15;
  EXPECT_EQ(shortened, 1);
}

TEST(Generator, MinimumGapIsKept) {
  GeneratorSettings s = settings(0.25, 1.5);
  s.min_gap = 1e-6;
  const FibreSet f = generate_fibres(s);
  EXPECT_GE(minimum_surface_distance(f), 1e-6 * (1 - 1e-9));
}

TEST(Generator, BeyondRandomSequentialAdditionJamming) {
  const auto t0 = std::chrono::steady_clock::now();
  GeneratorReport report;
  const FibreSet f = generate_fibres(settings(0.45, 1.5), &report);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(seconds, 60.0);
  EXPECT_GT(report.placed_by_relaxation, 0u);  // RSA alone jams well below 0.45
  EXPECT_LT(report.rsa_jamming_fraction, 0.45);
  EXPECT_NEAR(f.volume_fraction(), 0.45, 1e-12);
  EXPECT_GE(minimum_surface_distance(f), 0.0);
}

TEST(Generator, UnreachableFractionReportsTheHighestReached) {
  GeneratorSettings s = settings(0.8, 1.5);
  s.relaxation_sweeps = 300;
  const std::string msg = message_of([&] { generate_fibres(s); });
  EXPECT_NE(msg.find("cannot reach"), std::string::npos) << msg;
  EXPECT_NE(msg.find("relaxation reached"), std::string::npos) << msg;
  EXPECT_NE(msg.find("volume_fraction"), std::string::npos) << msg;
}

TEST(Generator, SameSeedSameFibres) {
  const FibreSet a = generate_fibres(settings(0.3, 1.5, 7)), b = generate_fibres(settings(0.3, 1.5, 7));
  const FibreSet c = generate_fibres(settings(0.3, 1.5, 8));
  EXPECT_EQ(a.centre, b.centre);
  EXPECT_EQ(a.length, b.length);
  EXPECT_NE(a.centre, c.centre);
}

TEST(Generator, ScaleRatioOneGivesContinuousFibres) {
  const FibreSet f = generate_fibres(settings(0.157, 1.0));
  EXPECT_GE(minimum_surface_distance(f), 0.0);
  EXPECT_NEAR(f.volume_fraction(), 0.157, 1e-12);
}

TEST(Generator, BoxSmallerThanAFibreIsRefused) {
  const Config c = Config::from_text("scale_ratio: 0.8\n", "sr.yaml");
  const std::string msg = message_of([&] { read_generator_settings(c); });
  EXPECT_NE(msg.find("scale_ratio"), std::string::npos) << msg;
  EXPECT_NE(msg.find("own periodic image"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[1"), std::string::npos) << msg;
}

TEST(Generator, FractionAboveTheGeometricLimitIsRefused) {
  const Config c = Config::from_text("volume_fraction: 0.95\n", "vf.yaml");
  const std::string msg = message_of([&] { read_generator_settings(c); });
  EXPECT_NE(msg.find("volume_fraction"), std::string::npos) << msg;
  EXPECT_NE(msg.find("0.9068"), std::string::npos) << msg;
}

TEST(Generator, EmptySet) {
  const FibreSet f = generate_fibres(settings(0.0, 1.5));
  EXPECT_EQ(f.size(), 0u);
  EXPECT_EQ(f.volume_fraction(), 0.0);
}

// Fibres along z: the file gives every fibre the direction (0, 0, 1), and the set is free of
// overlaps as z-aligned cylinders but not when read as x-aligned ones. Catches a generator that
// packs along x whatever the axis (or labels the set with an axis it did not pack along).
TEST(Generator, AxisSelectsTheFibreDirection) {
  GeneratorSettings s = settings(0.157, 1.5);
  s.axis = 2;
  const FibreSet f = generate_fibres(s);
  EXPECT_GE(minimum_surface_distance(f), 0.0);
  FibreSet along_x = f;
  along_x.axis = 0;
  EXPECT_LT(minimum_surface_distance(along_x), 0.0);
  const std::string path = (std::filesystem::path(testing::TempDir()) / "sfrc_micro_axis_z.h5").string();
  write_fibres(path, f, {"test", "", ""});
  const auto direction = io::File::open_read(path).read<double>("fibres/direction");
  ASSERT_EQ(direction.size(), 3 * f.size());
  for (std::size_t i = 0; i < f.size(); ++i)
    EXPECT_EQ((std::array<double, 3>{direction[3 * i], direction[3 * i + 1], direction[3 * i + 2]}),
              (std::array<double, 3>{0, 0, 1})) << "fibre " << i;
}

TEST(LengthDistributions, MeansAndSampling) {
  LengthDistribution h;
  h.kind = LengthDistribution::Kind::histogram;
  h.values = {100e-6, 200e-6, 300e-6};
  h.weights = {3, 1};
  EXPECT_NEAR(h.mean(), (150e-6 * 3 + 250e-6) / 4, 1e-18);
  Rng rng(1);
  double sum = 0;
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    const double L = h.sample(rng);
    ASSERT_GE(L, 100e-6);
    ASSERT_LE(L, 300e-6);
    sum += L;
  }
  EXPECT_NEAR(sum / n, h.mean(), 1.5e-6);
  LengthDistribution t;
  t.kind = LengthDistribution::Kind::table;
  t.values = {100e-6, 200e-6};
  t.weights = {1, 1};
  EXPECT_NEAR(t.mean(), 150e-6, 1e-18);
}

TEST(Generator, HistogramLengthsWithoutOverlaps) {
  const Config c = Config::from_text(
      "length_distribution: {bin_edges: [60 um, 120 um, 180 um, 240 um], counts: [1, 3, 1]}\n"
      "scale_ratio: 1.6\nvolume_fraction: 0.2\n",
      "h.yaml");
  const GeneratorSettings s = read_generator_settings(c);
  EXPECT_NO_THROW(c.check_unknown_keys());
  const FibreSet f = generate_fibres(s);
  EXPECT_NEAR(f.volume_fraction(), 0.2, 1e-12);
  EXPECT_GE(minimum_surface_distance(f), 0.0);
  EXPECT_NEAR(f.box_size[0], 1.6 * 150e-6, 1e-15);
}

// Two fibres that overlap only through periodic images (across a face and across a corner).
TEST(MinimumDistance, SeesPeriodicImagesAcrossFacesAndCorners) {
  FibreSet f;
  f.box_size = {100e-6, 100e-6, 100e-6};
  f.axis = 0;
  f.add({10e-6, 1e-6, 1e-6}, 50e-6, 5e-6);
  f.add({10e-6, 99e-6, 99e-6}, 50e-6, 5e-6);  // 2.8 um away across the y-z corner
  EXPECT_LT(minimum_surface_distance(f), 0.0);
  FibreSet g = f;
  g.centre[4] = 50e-6;
  g.centre[5] = 50e-6;
  EXPECT_GT(minimum_surface_distance(g), 0.0);
  FibreSet h;  // across the axial face: one at x = 5 um, one at x = 75 um, lengths 50 um
  h.box_size = f.box_size;
  h.add({5e-6, 50e-6, 50e-6}, 50e-6, 5e-6);
  h.add({75e-6, 50e-6, 50e-6}, 50e-6, 5e-6);  // image at -25 um: ends at 0 and -20 um overlap
  EXPECT_LT(minimum_surface_distance(h), 0.0);
}

TEST(SubVolume, WholeBoxKeepsTheVolumeFraction) {
  const FibreSet f = generate_fibres(settings(0.157, 1.5));
  const FibreSet sub = cut_subvolume(f, {0, 0, 0}, f.box_size);
  EXPECT_NEAR(sub.volume_fraction(), f.volume_fraction(), 1e-12);
  EXPECT_FALSE(sub.periodic[0]);
}

// Paper sec. 5.2: a 0.1 x 1 x 0.1 mm slab of a 1 mm cube, fibres along y. Every piece lies in
// the slab along y and reaches into it across x and z; the pieces' volume equals the fibre
// volume of the uncut periodic set within the slab, summed from its composite voxels (exact per
// voxel, an independent clipping with its own periodic images). Catches pieces lost or kept
// twice at the slab's faces or across the periodic faces, and a wrongly clipped disk.
TEST(SubVolume, PaperSlabAlongY) {
  GeneratorSettings s = settings(0.157, 1e-3 / 180e-6);
  s.axis = 1;
  const FibreSet whole = generate_fibres(s);
  const std::array<double, 3> origin{0.2e-3, 0, 0.5e-3}, size{0.1e-3, 1e-3, 0.1e-3};
  s.subvolume_origin = origin;
  s.subvolume_size = size;
  const FibreSet sub = generate_fibres(s);
  EXPECT_NEAR(sub.box_size[1], 1e-3, 1e-15);
  for (std::size_t i = 0; i < sub.size(); ++i) {
    const double* c = &sub.centre[3 * i];
    EXPECT_GE(c[1] - sub.length[i] / 2, -1e-15);
    EXPECT_LE(c[1] + sub.length[i] / 2, 1e-3 + 1e-15);
    for (int k : {0, 2}) {
      EXPECT_GT(c[k], origin[k] - sub.radius[i]) << "piece " << i;
      EXPECT_LT(c[k], origin[k] + size[k] + sub.radius[i]) << "piece " << i;
    }
  }
  // 50 voxels of 20 um: the slab is voxels 10-14 along x and 25-29 along z.
  VoxeliseSettings vs;
  vs.voxels = 50;
  vs.composite = true;
  const Grid g = voxelise(whole, vs);
  ASSERT_EQ(g.cells[0], 50u);
  double voxels = 0;
  for (std::size_t k = 25; k < 30; ++k)
    for (std::size_t j = 0; j < 50; ++j)
      for (std::size_t i = 10; i < 15; ++i) voxels += g.fibre_fraction[g.index(i, j, k)];
  const double slab = size[0] * size[1] * size[2];
  EXPECT_NEAR(sub.volume_fraction() * slab, voxels * g.spacing[0] * g.spacing[1] * g.spacing[2], 1e-5 * 0.157 * slab);
}

// The bending specimen of the paper's sec. 5.1: one fibre of D = 5 mm / 11 along x through a
// 5 x 1 x 1 mm box. Vf = pi D^2 / 4 / (1 mm^2) = 0.1623 (the paper quotes 15.7 %).
TEST(Generator, LayoutSingleIsOneCentredFibreInANonPeriodicBox) {
  const Config c = Config::from_text("layout: single\nbox_size: [5 mm, 1 mm, 1 mm]\nfibre_diameter: 0.454545454545 mm\n",
                                     "single.yaml");
  const GeneratorSettings s = read_generator_settings(c);
  const FibreSet f = generate_fibres(s);
  const double d = 0.454545454545e-3, pi = std::numbers::pi;
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f.periodic, (std::array<bool, 3>{false, false, false}));
  EXPECT_EQ(f.box_origin, (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(f.box_size, (std::array<double, 3>{5e-3, 1e-3, 1e-3}));
  EXPECT_EQ(f.axis, 0);
  EXPECT_EQ(f.centre, (std::vector<double>{2.5e-3, 0.5e-3, 0.5e-3}));
  EXPECT_EQ(f.length[0], 5e-3);
  EXPECT_EQ(f.radius[0], 0.5 * d);
  const double vf = pi * d * d / 4 / (1e-3 * 1e-3);
  EXPECT_NEAR(f.volume_fraction(), vf, 1e-12 * vf);
  EXPECT_NEAR(f.volume_fraction(), 0.1623, 5e-5);
  EXPECT_NEAR(f.volume_fraction_target, vf, 1e-12 * vf);
  // Along y, shorter than the box: centred, caps inside.
  const Config y = Config::from_text("layout: single\nbox_size: [1 mm, 4 mm, 2 mm]\nfibre_diameter: 0.5 mm\n"
                                     "fibre_length: 3 mm\naxis: y\n",
                                     "y.yaml");
  const FibreSet g = generate_fibres(read_generator_settings(y));
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g.axis, 1);
  EXPECT_EQ(g.centre, (std::vector<double>{0.5e-3, 2e-3, 1e-3}));
  EXPECT_EQ(g.length[0], 3e-3);
  const double vg = pi * 0.25e-6 / 4 * 3e-3 / (8e-9);
  EXPECT_NEAR(g.volume_fraction(), vg, 1e-12 * vg);
}

TEST(Generator, LayoutSingleRefusesKeysOfRandomSetsAndFibresWiderThanTheBox) {
  const std::string base = "layout: single\nbox_size: [5 mm, 1 mm, 1 mm]\n";
  for (const std::string key : {"shape_factor: 18", "volume_fraction: 0.1", "scale_ratio: 1.5", "seed: 3",
                                "min_gap: 1 um", "rsa_attempts: 10", "relaxation_sweeps: 10",
                                "subvolume: {origin: [0, 0, 0], size: [1, 1, 1]}",
                                "length_distribution: {lengths: [1 mm], weights: [1]}"}) {
    const std::string name = key.substr(0, key.find(':'));
    const std::string msg = message_of([&] { read_generator_settings(Config::from_text(base + key + "\n", "s.yaml")); });
    EXPECT_NE(msg.find("s.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'" + name + "'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("layout: single"), std::string::npos) << msg;
  }
  // The diameter must be below the smaller edge across the axis (1 mm).
  std::string msg = message_of([&] { read_generator_settings(Config::from_text(base + "fibre_diameter: 1 mm\n", "s.yaml")); });
  EXPECT_NE(msg.find("fibre_diameter"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(0, 0.001) m"), std::string::npos) << msg;
  EXPECT_NO_THROW(read_generator_settings(Config::from_text(base + "fibre_diameter: 0.999 mm\n", "s.yaml")));
  // Along y the cross-section is x by z.
  msg = message_of([&] {
    read_generator_settings(Config::from_text("layout: single\nbox_size: [0.5 mm, 5 mm, 1 mm]\naxis: y\n"
                                              "fibre_diameter: 0.6 mm\n", "s.yaml"));
  });
  EXPECT_NE(msg.find("(0, 0.0005) m"), std::string::npos) << msg;
  // Not longer than the box; the box is required and has three edges.
  msg = message_of([&] { read_generator_settings(Config::from_text(base + "fibre_length: 6 mm\n", "s.yaml")); });
  EXPECT_NE(msg.find("fibre_length"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(0, 0.005] m"), std::string::npos) << msg;
  msg = message_of([&] { read_generator_settings(Config::from_text("layout: single\n", "s.yaml")); });
  EXPECT_NE(msg.find("box_size"), std::string::npos) << msg;
  msg = message_of([&] { read_generator_settings(Config::from_text("layout: single\nbox_size: [1 mm, 1 mm]\n", "s.yaml")); });
  EXPECT_NE(msg.find("three lengths"), std::string::npos) << msg;
  // box_size belongs to layout single.
  msg = message_of([&] { read_generator_settings(Config::from_text("box_size: [1 mm, 1 mm, 1 mm]\n", "s.yaml")); });
  EXPECT_NE(msg.find("box_size"), std::string::npos) << msg;
  EXPECT_NE(msg.find("layout: single"), std::string::npos) << msg;
  msg = message_of([&] { read_generator_settings(Config::from_text("layout: grid\n", "s.yaml")); });
  EXPECT_NE(msg.find("random"), std::string::npos) << msg;
  EXPECT_NE(msg.find("single"), std::string::npos) << msg;
}

TEST(Generator, LayoutRandomIsTheDefaultAndWritesNoLayoutKey) {
  // The resolved configuration of a random set is what it was before layouts existed.
  const Config c = Config::from_text("seed: 2\n", "r.yaml");
  const GeneratorSettings s = read_generator_settings(c);
  EXPECT_EQ(s.layout, GeneratorSettings::Layout::random);
  EXPECT_EQ(c.dump().find("layout"), std::string::npos) << c.dump();
  const Config explicit_random = Config::from_text("layout: random\nseed: 2\n", "r.yaml");
  const FibreSet a = generate_fibres(s), b = generate_fibres(read_generator_settings(explicit_random));
  EXPECT_EQ(a.centre, b.centre);
  EXPECT_EQ(a.periodic, (std::array<bool, 3>{true, true, true}));
}
