#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include "sfrc/core/error.hpp"
#include "sfrc/micro/generator.hpp"
#include "sfrc/micro/voxelise.hpp"

using namespace sfrc;
using namespace sfrc::micro;

namespace {
FibreSet rev(double sr = 1.5, int axis = 0, std::uint64_t seed = 1) {
  GeneratorSettings s;
  s.lengths.values = {180e-6};
  s.scale_ratio = sr;
  s.axis = axis;
  s.seed = seed;
  return generate_fibres(s);
}
Grid vox(const FibreSet& f, std::size_t n, bool composite = false, int threads = 0) {
  VoxeliseSettings s;
  s.voxels = n;
  s.composite = composite;
  s.threads = threads;
  return voxelise(f, s);
}
std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::path(testing::TempDir()) / "sfrc_micro";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}
}  // namespace

TEST(Voxelise, CentreSamplingConvergesToTheExactFraction) {
  const FibreSet f = rev();
  const double exact = f.volume_fraction();
  const double e32 = std::abs(vox(f, 32).phase_fraction() - exact);
  const double e256 = std::abs(vox(f, 256).phase_fraction() - exact);
  EXPECT_LT(e256, 0.004 * exact);
  EXPECT_LT(e256, e32);
}

TEST(Voxelise, CompositeVoxelsHoldTheExactFraction) {
  const FibreSet f = rev();
  for (std::size_t n : {8, 32, 100}) {
    const Grid g = vox(f, n, true);
    EXPECT_NEAR(g.fraction_mean(), f.volume_fraction(), 2e-6) << n;  // float storage
    for (float x : g.fibre_fraction) {
      ASSERT_GE(x, 0.0f);
      ASSERT_LE(x, 1.0f);
    }
  }
}

TEST(Voxelise, SingleVoxel) {
  const FibreSet f = rev();
  const Grid g = vox(f, 1, true);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_NEAR(g.fibre_fraction[0], f.volume_fraction(), 1e-6);
}

// One fibre along x of radius r on a grid of spacing h: the fibre voxels are the lattice points
// of the disk times the voxel centres within the length.
TEST(Voxelise, HandBuiltFibreCountsLatticePoints) {
  FibreSet f;
  f.box_size = {40e-6, 40e-6, 40e-6};
  const double r = 7.3e-6, L = 21e-6;
  f.add({20e-6, 20e-6, 20e-6}, L, r);
  const Grid g = vox(f, 40);  // h = 1 um, centres at k + 0.5 um
  std::size_t disk = 0;
  for (int j = 0; j < 40; ++j)
    for (int k = 0; k < 40; ++k) {
      const double y = (j + 0.5) - 20, z = (k + 0.5) - 20;
      disk += y * y + z * z <= 7.3 * 7.3;
    }
  const std::size_t axial = 21;  // centres 10.5 .. 29.5 um lie in [9.5, 30.5]
  std::size_t ones = 0;
  for (auto p : g.phase) ones += p;
  EXPECT_EQ(ones, disk * axial);
}

// Wrapping across faces: shifting a fibre by whole voxels, also across the periodic faces and
// onto a face exactly, shifts its voxels and changes nothing else.
TEST(Voxelise, TranslationAcrossPeriodicFaces) {
  FibreSet f;
  f.box_size = {40e-6, 40e-6, 40e-6};
  f.add({20.2e-6, 20.3e-6, 20.1e-6}, 25e-6, 6e-6);
  const Grid g0 = vox(f, 40, true);
  FibreSet s = f;
  s.centre = {20.2e-6 + 30e-6, 20.3e-6 - 25e-6, 20.1e-6 + 19e-6};  // crosses three faces
  const Grid g1 = vox(s, 40, true);
  for (std::size_t k = 0; k < 40; ++k)
    for (std::size_t j = 0; j < 40; ++j)
      for (std::size_t i = 0; i < 40; ++i) {
        const std::size_t v0 = g0.index(i, j, k), v1 = g1.index((i + 30) % 40, (j + 15) % 40, (k + 19) % 40);
        ASSERT_EQ(g0.phase[v0], g1.phase[v1]);
        ASSERT_NEAR(g0.fibre_fraction[v0], g1.fibre_fraction[v1], 1e-5);
      }
  FibreSet face = f;
  face.centre = {0.0, 0.0, 0.0};  // axis on two faces, centre on the third
  EXPECT_NEAR(vox(face, 40, true).fraction_mean(), face.volume_fraction(), 1e-6);
}

TEST(Voxelise, IndependentOfTheThreadCount) {
  const FibreSet f = rev();
  const Grid a = vox(f, 64, true, 1), b = vox(f, 64, true, 2);
  EXPECT_EQ(a.phase, b.phase);
  EXPECT_EQ(a.fibre_fraction, b.fibre_fraction);
}

// One microstructure along x, and the same with its coordinates permuted cyclically so that the
// fibres lie along y or along z, voxelise to the same grids, permuted: every centre-sampled phase
// and every composite fraction. Catches a voxeliser that ignores the fibre axis, swaps the two
// transverse axes or handles periodic images along one axis only.
TEST(Voxelise, PermutedAxesGivePermutedGrids) {
  const FibreSet fx = rev(1.5, 0, 4);
  const Grid gx = vox(fx, 48, true);
  for (int axis : {1, 2}) {
    FibreSet f = fx;
    f.axis = axis;
    for (std::size_t n = 0; n < fx.size(); ++n)
      for (int k = 0; k < 3; ++k) f.centre[3 * n + (axis + k) % 3] = fx.centre[3 * n + k];
    const Grid g = vox(f, 48, true);
    ASSERT_EQ(g.cells, gx.cells);
    std::size_t phase_differs = 0;
    double fraction_differs = 0;
    for (std::size_t k = 0; k < gx.cells[2]; ++k)
      for (std::size_t j = 0; j < gx.cells[1]; ++j)
        for (std::size_t i = 0; i < gx.cells[0]; ++i) {
          std::array<std::size_t, 3> q{};
          q[axis] = i;
          q[(axis + 1) % 3] = j;
          q[(axis + 2) % 3] = k;
          const std::size_t a = gx.index(i, j, k), b = g.index(q[0], q[1], q[2]);
          phase_differs += gx.phase[a] != g.phase[b];
          fraction_differs = std::max(fraction_differs, double(std::abs(gx.fibre_fraction[a] - g.fibre_fraction[b])));
        }
    EXPECT_EQ(phase_differs, 0u) << "axis " << axis;
    EXPECT_LT(fraction_differs, 1e-6) << "axis " << axis;
  }
}

TEST(Voxelise, NonPeriodicSubVolume) {
  const FibreSet f = rev();
  const FibreSet sub = cut_subvolume(f, {10e-6, 50e-6, 20e-6}, {200e-6, 100e-6, 150e-6});
  const Grid g = vox(sub, 100, true);
  EXPECT_EQ(g.cells[0], 100u);
  EXPECT_EQ(g.cells[1], 50u);
  EXPECT_EQ(g.cells[2], 75u);
  EXPECT_NEAR(g.fraction_mean(), sub.volume_fraction(), 1e-6);
}

// A process's slab with its halo planes: planes z_first, z_first + 1, ... wrapped modulo nz,
// each the whole grid's plane; a count beyond the grid's planes is refused.
TEST(GridFile, PlanesWrapAroundTheGridAsTheWholeReadHasThem) {
  const FibreSet f = rev();
  const Grid g = vox(f, 13, true);
  const std::string path = temp_path("grid_planes.h5");
  write_grid(path, g, {"test", "", "", f.volume_fraction()});
  const std::size_t nz = g.cells[2], plane = g.cells[0] * g.cells[1];
  ASSERT_EQ(grid_cells(path), g.cells);
  for (const auto& [first, count] : std::vector<std::pair<long, std::size_t>>{{-1, 5}, {6, 8}, {0, nz}, {12, 1}}) {
    const Grid s = read_grid_planes(path, first, count);
    const std::size_t z0 = static_cast<std::size_t>((first + long(nz)) % long(nz));
    EXPECT_EQ(s.z_first, z0);
    ASSERT_EQ(s.phase.size(), count * plane);
    ASSERT_EQ(s.fibre_fraction.size(), count * plane);
    for (std::size_t p = 0; p < count; ++p) {
      const std::size_t z = (z0 + p) % nz;
      for (std::size_t v = 0; v < plane; ++v) {
        ASSERT_EQ(s.phase[p * plane + v], g.phase[z * plane + v]) << first << " " << p;
        ASSERT_EQ(s.fibre_fraction[p * plane + v], g.fibre_fraction[z * plane + v]) << first << " " << p;
      }
    }
  }
  EXPECT_THROW(read_grid_planes(path, 0, nz + 1), Error);
}

TEST(GridFile, RoundTripAndValidation) {
  const FibreSet f = rev();
  const Grid g = vox(f, 24, true);
  const std::string path = temp_path("grid.h5");
  write_grid(path, g, {"test", "", "", f.volume_fraction()});
  const Grid back = read_grid(path);
  EXPECT_EQ(back.cells, g.cells);
  EXPECT_EQ(back.phase, g.phase);
  EXPECT_EQ(back.fibre_fraction, g.fibre_fraction);
  EXPECT_DOUBLE_EQ(back.spacing[0], g.spacing[0]);
  EXPECT_TRUE(std::filesystem::exists(temp_path("grid.xdmf")));
  const std::string fpath = temp_path("fibres.h5");
  write_fibres(fpath, f, {"test", "", ""});
  const FibreSet fb = read_fibres(fpath);
  EXPECT_EQ(fb.centre, f.centre);
  EXPECT_NEAR(fb.volume_fraction(), f.volume_fraction(), 1e-15);
  EXPECT_THROW(read_grid(fpath), Error);    // a fibres file is not a grid
  EXPECT_THROW(read_fibres(path), Error);   // and the other way round
}
