// Phases of particles from fibres (paper sec. 3.4, Fig. 10b), against hand-built cases.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pack_test_util.hpp"
#include "sfrc/core/rng.hpp"
#include "sfrc/micro/generator.hpp"
#include "sfrc/micro/voxelise.hpp"
#include "sfrc/pack/phases.hpp"

using namespace sfrc;
using namespace sfrc::pack;
using sfrc::pack::test::message_of;

namespace {

// One fibre along x in the unit cube: centre (0.5, 0.5, 0.5), radius 1/8, length 1/2 (dyadic
// numbers: the boundary cases are exact).
micro::FibreSet one_fibre(bool periodic, std::array<double, 3> centre = {0.5, 0.5, 0.5}, int axis = 0) {
  micro::FibreSet f;
  f.box_size = {1, 1, 1};
  f.periodic = {periodic, periodic, periodic};
  f.axis = axis;
  f.add(centre, 0.5, 0.125);
  return f;
}

std::uint8_t phase_at(const micro::FibreSet& f, std::array<double, 3> x) {
  return point_phases(x.data(), 1, f)[0];
}

}  // namespace

TEST(Phases, HandBuiltPoints) {
  const micro::FibreSet f = one_fibre(false);
  EXPECT_EQ(phase_at(f, {0.5, 0.5, 0.5}), 1);               // on the axis
  EXPECT_EQ(phase_at(f, {0.3, 0.5, 0.5}), 1);               // on the axis, off centre
  EXPECT_EQ(phase_at(f, {0.5, 0.625, 0.5}), 1);             // exactly at the radius
  EXPECT_EQ(phase_at(f, {0.5, 0.5, 0.375}), 1);
  EXPECT_EQ(phase_at(f, {0.5, std::nextafter(0.625, 1.0), 0.5}), 0);  // just beyond it
  const double s = std::sqrt(0.5) * 0.125;                  // at the radius, diagonally
  EXPECT_EQ(phase_at(f, {0.5, 0.5 + s * 0.999999, 0.5 + s * 0.999999}), 1);
  EXPECT_EQ(phase_at(f, {0.5, 0.5 + s * 1.000001, 0.5 + s * 1.000001}), 0);
  EXPECT_EQ(phase_at(f, {0.75, 0.5, 0.5}), 1);              // exactly at the fibre's end
  EXPECT_EQ(phase_at(f, {0.25, 0.5, 0.5}), 1);
  EXPECT_EQ(phase_at(f, {std::nextafter(0.75, 1.0), 0.5, 0.5}), 0);  // beyond the end
  EXPECT_EQ(phase_at(f, {0.8, 0.5, 0.5}), 0);
  EXPECT_EQ(phase_at(f, {0.5, 0.1, 0.9}), 0);
}

TEST(Phases, FibreAxisAlongZ) {
  const micro::FibreSet f = one_fibre(false, {0.5, 0.5, 0.5}, 2);
  EXPECT_EQ(phase_at(f, {0.5, 0.5, 0.74}), 1);
  EXPECT_EQ(phase_at(f, {0.74, 0.5, 0.5}), 0);
  EXPECT_EQ(phase_at(f, {0.625, 0.5, 0.3}), 1);
}

TEST(Phases, PeriodicImagesAcrossFaces) {
  // A fibre whose disk crosses the face y = 0 and whose length crosses x = 1.
  const micro::FibreSet per = one_fibre(true, {0.9375, 0.0625, 0.5});
  const micro::FibreSet cut = one_fibre(false, {0.9375, 0.0625, 0.5});
  const std::array<double, 3> across_y{0.9, 0.96875, 0.5};     // 0.09375 from the axis through y = 0
  const std::array<double, 3> across_x{0.125, 0.0625, 0.5};    // x + 1 = 1.125 < 0.9375 + 0.25
  const std::array<double, 3> across_both{0.125, 0.984375, 0.5};
  EXPECT_EQ(phase_at(per, across_y), 1);
  EXPECT_EQ(phase_at(per, across_x), 1);
  EXPECT_EQ(phase_at(per, across_both), 1);
  EXPECT_EQ(phase_at(cut, across_y), 0);  // no images when the fibre box is not periodic
  EXPECT_EQ(phase_at(cut, across_x), 0);
  EXPECT_EQ(phase_at(per, {0.125, 0.5, 0.5}), 0);
  // At a corner: the disk is cut into four by the faces y = 0 and z = 0.
  const micro::FibreSet corner = one_fibre(true, {0.5, 0.0, 0.0});
  EXPECT_EQ(phase_at(corner, {0.5, 0.9375, 0.9375}), 1);
  EXPECT_EQ(phase_at(corner, {0.5, 0.0625, 0.9375}), 1);
  EXPECT_EQ(phase_at(corner, {0.5, 0.875, 0.875}), 0);  // sqrt 2 / 8 > 1 / 8
}

TEST(Phases, SameAsVoxelCentres) {
  // The voxeliser's centre sampling and the particle phase use the same rule: every voxel
  // centre gets the voxel's phase (a paper-size REV, periodic).
  micro::GeneratorSettings g;
  g.lengths.values = {180e-6};
  const micro::FibreSet f = micro::generate_fibres(g);
  micro::VoxeliseSettings vs;
  vs.voxels = 48;
  const micro::Grid grid = micro::voxelise(f, vs);
  std::vector<double> xyz;
  for (std::size_t k = 0; k < grid.cells[2]; ++k)
    for (std::size_t j = 0; j < grid.cells[1]; ++j)
      for (std::size_t i = 0; i < grid.cells[0]; ++i) {
        xyz.push_back(grid.origin[0] + (static_cast<double>(i) + 0.5) * grid.spacing[0]);
        xyz.push_back(grid.origin[1] + (static_cast<double>(j) + 0.5) * grid.spacing[1]);
        xyz.push_back(grid.origin[2] + (static_cast<double>(k) + 0.5) * grid.spacing[2]);
      }
  const auto phase = point_phases(xyz.data(), grid.size(), f);
  std::size_t differ = 0;
  for (std::size_t v = 0; v < grid.size(); ++v) differ += phase[v] != grid.phase[v];
  EXPECT_EQ(differ, 0u);
  EXPECT_GT(grid.phase_fraction(), 0.1);
}

TEST(Phases, BondKindsAndCounts) {
  const micro::FibreSet f = one_fibre(false);
  Packing p;
  p.box.size = {1, 1, 1};
  p.position = {0.5, 0.5, 0.5, 0.6, 0.5, 0.5, 0.5, 0.7, 0.5, 0.5, 0.9, 0.5};  // glass, glass, matrix, matrix
  p.radius = {0.05, 0.05, 0.05, 0.05};
  p.pairs = {0, 1, 1, 2, 2, 3, 0, 3};
  PhaseReport r;
  const Model m = assign_phases(p, f, {}, &r);
  EXPECT_EQ(m.phase, (std::vector<std::uint8_t>{1, 1, 0, 0}));
  EXPECT_EQ(m.kind, (std::vector<std::uint8_t>{1, 2, 0, 2}));
  EXPECT_EQ(r.glass, 2u);
  EXPECT_EQ(r.bonds_interface, 2u);
  EXPECT_EQ(r.bonds_fibre, 1u);
  EXPECT_EQ(r.bonds_matrix, 1u);
  EXPECT_DOUBLE_EQ(r.number_fraction, 0.5);
  EXPECT_DOUBLE_EQ(r.volume_fraction, 0.5);
}

TEST(Phases, BoxesMustMatchOrScale) {
  const micro::FibreSet f = one_fibre(false);
  Packing p;
  p.box.size = {2, 2, 2};
  p.position = {1.0, 1.0, 1.0, 1.0, 1.3, 1.0};  // on the scaled axis; 0.3 from it (radius 0.25)
  p.radius = {0.1, 0.1};
  PhaseSettings s;
  s.packing_name = "pack.h5";
  s.fibres_name = "fibres.h5";
  const std::string msg = message_of([&] { assign_phases(p, f, s); });
  EXPECT_NE(msg.find("pack.h5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fibres.h5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("differ"), std::string::npos) << msg;
  EXPECT_NE(msg.find("box_mapping"), std::string::npos) << msg;
  s.mapping = BoxMapping::scale;
  PhaseReport r;
  const Model m = assign_phases(p, f, s, &r);
  EXPECT_DOUBLE_EQ(r.scale, 2.0);
  EXPECT_EQ(m.phase, (std::vector<std::uint8_t>{1, 0}));
  EXPECT_NEAR(r.fibre_volume_fraction, f.volume_fraction(), 1e-15);  // scaling keeps Vf
  p.box.size = {2, 2, 3};
  const std::string shape = message_of([&] { assign_phases(p, f, s); });
  EXPECT_NE(shape.find("same shape"), std::string::npos) << shape;
}

TEST(Phases, ManyPointsAgainstManyFibresQuickly) {
  // Uniform random points against the SR 3 REV (1749 fibres): the share of glass points
  // estimates Vf (binomial error sqrt(Vf (1 - Vf) / n) = 0.0005 at 5e5 points).
  micro::GeneratorSettings g;
  g.lengths.values = {180e-6};
  g.scale_ratio = 3;
  const micro::FibreSet f = micro::generate_fibres(g);
  const std::size_t n = 500000;
  std::vector<double> xyz(3 * n);
  Rng rng(5);
  for (double& x : xyz) x = rng.uniform() * f.box_size[0];
  const auto phase = point_phases(xyz.data(), n, f);
  std::size_t glass = 0;
  for (auto v : phase) glass += v;
  EXPECT_NEAR(static_cast<double>(glass) / static_cast<double>(n), f.volume_fraction(), 4 * 0.0005);
}

namespace {

// A fibre along x centred in a packing's box (not periodic).
micro::FibreSet fibre_in(const Box& box, double length, double radius) {
  micro::FibreSet f;
  f.box_origin = box.origin;
  f.box_size = box.size;
  f.periodic = {false, false, false};
  f.add({box.origin[0] + 0.5 * box.size[0], box.origin[1] + 0.5 * box.size[1], box.origin[2] + 0.5 * box.size[2]},
        length, radius);
  return f;
}

Packing no_particles(const micro::FibreSet& f) {
  Packing p;
  p.box.origin = f.box_origin;
  p.box.size = f.box_size;
  return p;
}

}  // namespace

TEST(Phases, InterfaceNormalsAreUnitOutwardRadialOnTheMantleAndAxialAtTheCaps) {
  const Packing p = pack::pack(pack::test::small(3000, false, 0.58));
  const double radius = 0.2e-3;
  for (const double length : {0.5e-3, 1e-3}) {  // caps inside the box; spanning it
    const micro::FibreSet f = fibre_in(p.box, length, radius);
    const double* c = f.centre.data();
    const Model m = assign_phases(p, f);
    std::size_t interface = 0, caps = 0, row = 0;
    for (auto k : m.kind) interface += k == 2;
    ASSERT_GT(interface, 100u) << length;
    ASSERT_EQ(m.interface_normal.size(), 3 * interface);
    for (std::size_t b = 0; b < m.kind.size(); ++b) {
      if (m.kind[b] != 2) continue;
      const double* n = &m.interface_normal[3 * row++];
      const std::uint32_t i = p.pairs[2 * b], j = p.pairs[2 * b + 1];
      double mid[3];
      for (int k = 0; k < 3; ++k) mid[k] = 0.5 * (p.position[3 * i + k] + p.position[3 * j + k]);
      EXPECT_NEAR(std::hypot(n[0], n[1], n[2]), 1.0, 1e-14) << "bond " << b;
      if (std::abs(n[0]) == 1.0) {  // an end cap: +x beyond the right one, -x beyond the left
        ++caps;
        EXPECT_EQ(n[1], 0.0);
        EXPECT_EQ(n[2], 0.0);
        EXPECT_GT(n[0] * (mid[0] - c[0]), 0.5 * length) << "bond " << b;
      } else {  // the mantle: across the axis, away from it
        EXPECT_EQ(n[0], 0.0) << "bond " << b;
        EXPECT_GT(n[1] * (mid[1] - c[1]) + n[2] * (mid[2] - c[2]), 0.0) << "bond " << b;
      }
    }
    if (length < p.box.size[0]) EXPECT_GT(caps, 10u);
    else EXPECT_EQ(caps, 0u);  // no midpoint lies beyond a cap on the box's faces
  }
}

TEST(Phases, InterfaceNormalsOfHandBuiltBonds) {
  // one_fibre: axis y = z = 1/2, x in [1/4, 3/4], radius 1/8. Rows in bond order.
  const micro::FibreSet f = one_fibre(false);
  Packing p;
  p.box.size = {1, 1, 1};
  p.position = {0.5,    0.5,    0.5,    0.5, 0.5,    0.75, 0.71875, 0.5, 0.5, 0.84375, 0.5, 0.5,
                0.3125, 0.4375, 0.5,    0.1875, 0.5625, 0.5};
  p.radius.assign(6, 0.05);
  // glass 0 - matrix 1 across the mantle (+z); glass 2 - matrix 3 beyond the right cap (+x);
  // glass 4 - matrix 5 with the midpoint on the axis at the left cap's rim: the bond's radial
  // direction (+y).
  p.pairs = {0, 1, 2, 3, 4, 5};
  const Model m = assign_phases(p, f);
  EXPECT_EQ(m.phase, (std::vector<std::uint8_t>{1, 0, 1, 0, 1, 0}));
  EXPECT_EQ(m.interface_normal, (std::vector<double>{0, 0, 1, 1, 0, 0, 0, 1, 0}));
}

TEST(Phases, InterfaceNormalsAcrossAPeriodicFace) {
  // The fibre's axis at y = 1/16 in a box periodic in y; the matrix particle at y = 7/8 is
  // 1/8 below the glass particle at y = 0 across the face: the normal is -y (not +y, which the
  // midpoint inside the box would give).
  const micro::FibreSet f = one_fibre(true, {0.5, 0.0625, 0.5});
  Packing p;
  p.box.size = {1, 1, 1};
  p.box.periodic = {true, true, true};
  p.position = {0.5, 0.0, 0.5, 0.5, 0.875, 0.5};
  p.radius = {0.05, 0.05};
  p.pairs = {0, 1};
  const Model m = assign_phases(p, f);
  EXPECT_EQ(m.phase, (std::vector<std::uint8_t>{1, 0}));
  EXPECT_EQ(m.interface_normal, (std::vector<double>{0, -1, 0}));
}

TEST(Phases, InterfaceAreaIsTheFibreSurfaceInsideTheBox) {
  Box box;
  box.size = {1e-3, 1e-3, 1e-3};
  const double r = 0.2e-3, pi = std::numbers::pi;
  // Inside: mantle and both caps.
  const micro::FibreSet inside = fibre_in(box, 0.5e-3, r);
  EXPECT_NEAR(assign_phases(no_particles(inside), inside).interface_area, 2 * pi * r * 0.5e-3 + 2 * pi * r * r,
              1e-12 * (2 * pi * r * 0.5e-3 + 2 * pi * r * r));
  // Spanning the box: the mantle only, its caps on the faces.
  const micro::FibreSet spanning = fibre_in(box, 1e-3, r);
  EXPECT_NEAR(assign_phases(no_particles(spanning), spanning).interface_area, 2 * pi * r * 1e-3,
              1e-12 * 2 * pi * r * 1e-3);
  // A periodic fibre across x = 1 and y = 0: its images add up to one whole fibre.
  const micro::FibreSet across = one_fibre(true, {0.9375, 0.0625, 0.5});
  const double whole = 2 * pi * 0.125 * 0.5 + 2 * pi * 0.125 * 0.125;
  EXPECT_NEAR(assign_phases(no_particles(across), across).interface_area, whole, 1e-12 * whole);
  // The paper's periodic REV (219 fibres, many across faces): every fibre counts once, whole.
  micro::GeneratorSettings g;
  g.lengths.values = {180e-6};
  const micro::FibreSet rev = micro::generate_fibres(g);
  Packing box_only;
  box_only.box.size = rev.box_size;
  double expected = 0;
  for (std::size_t i = 0; i < rev.size(); ++i)
    expected += 2 * pi * rev.radius[i] * rev.length[i] + 2 * pi * rev.radius[i] * rev.radius[i];
  EXPECT_NEAR(assign_phases(box_only, rev).interface_area, expected, 1e-12 * expected);
}
