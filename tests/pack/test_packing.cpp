// The packer: targets met, determinism, extremes (paper sec. 3.1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "pack_test_util.hpp"
#include "sfrc/core/config.hpp"
#include "sfrc/core/rng.hpp"
#include "sfrc/pack/packing.hpp"

using namespace sfrc;
using namespace sfrc::pack;
using sfrc::pack::test::message_of;
using sfrc::pack::test::small;

namespace {

// Share of random points inside at least one sphere (periodic images or walls), with a cell
// list of its own: an estimate of the union's volume fraction, independent of the packer.
double monte_carlo_compacity(const Packing& p, std::size_t samples, std::uint64_t seed) {
  const double r_max = *std::max_element(p.radius.begin(), p.radius.end());
  int nc[3];
  for (int k = 0; k < 3; ++k) nc[k] = std::max(1, static_cast<int>(p.box.size[k] / (2 * r_max)));
  auto cell_of = [&](const double* x, int k) {
    const int c = static_cast<int>(std::floor((x[k] - p.box.origin[k]) / p.box.size[k] * nc[k]));
    return std::clamp(c, 0, nc[k] - 1);
  };
  std::vector<std::vector<std::size_t>> cells(static_cast<std::size_t>(nc[0] * nc[1] * nc[2]));
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double* x = &p.position[3 * i];
    cells[static_cast<std::size_t>((cell_of(x, 2) * nc[1] + cell_of(x, 1)) * nc[0] + cell_of(x, 0))].push_back(i);
  }
  Rng rng(seed);
  std::size_t inside = 0;
  for (std::size_t s = 0; s < samples; ++s) {
    double x[3];
    for (int k = 0; k < 3; ++k) x[k] = p.box.origin[k] + rng.uniform() * p.box.size[k];
    bool hit = false;
    const int c0 = cell_of(x, 0), c1 = cell_of(x, 1), c2 = cell_of(x, 2);
    for (int dz = -1; dz <= 1 && !hit; ++dz)
      for (int dy = -1; dy <= 1 && !hit; ++dy)
        for (int dx = -1; dx <= 1 && !hit; ++dx) {
          int c[3] = {c0 + dx, c1 + dy, c2 + dz};
          bool ok = true;
          for (int k = 0; k < 3; ++k) {
            if (p.box.periodic[k]) c[k] = (c[k] + nc[k]) % nc[k];
            ok = ok && c[k] >= 0 && c[k] < nc[k];
          }
          if (!ok) continue;
          for (std::size_t i : cells[static_cast<std::size_t>((c[2] * nc[1] + c[1]) * nc[0] + c[0])]) {
            double d2 = 0;
            for (int k = 0; k < 3; ++k) {
              const double d = test::image(p.box, p.position[3 * i + k] - x[k], k);
              d2 += d * d;
            }
            if (d2 <= p.radius[i] * p.radius[i]) {
              hit = true;
              break;
            }
          }
        }
    inside += hit;
  }
  return static_cast<double>(inside) / static_cast<double>(samples);
}

void expect_inside_walls(const Packing& p, double tol) {
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      if (p.box.periodic[k]) continue;
      const double x = p.position[3 * i + k] - p.box.origin[k];
      ASSERT_GE(x, p.radius[i] * (1 - tol)) << i;
      ASSERT_LE(x + p.radius[i] * (1 - tol), p.box.size[k]) << i;
    }
}

}  // namespace

TEST(Packing, PeriodicTargetsMet) {
  PackReport r;
  const Packing p = pack::pack(small(3000, true), &r);
  const Quality& q = r.quality;
  EXPECT_EQ(p.size(), 3000u);
  EXPECT_NEAR(q.compacity, 0.64, 1e-12);  // radii are scaled to the target exactly
  EXPECT_NEAR(q.coordination, 8.2, 1e-12);  // m = round(z n / 2) bonds: 8.2 x 3000 / 2 is whole
  EXPECT_LE(q.max_overlap, 1e-3);
  EXPECT_EQ(q.without_bonds, 0u);
  EXPECT_LE(q.max_gap, p.epsilon);
  // Isotropy: the fabric tensor of ~12 000 random bond directions is 1/3 I within ~1/sqrt(m).
  for (double e : q.fabric) EXPECT_NEAR(e, 1.0 / 3.0, 0.03);
  EXPECT_NEAR(q.fabric[0] + q.fabric[1] + q.fabric[2], 1.0, 1e-12);  // trace of <n n>
  // Gaussian truncated at mean +- 3 sd (symmetric, so the mean stays): CV = 0.3 x 0.98658.
  EXPECT_NEAR(q.radius_cv, 0.3 * 0.98658, 0.015);
  EXPECT_GE(q.min_radius, 0.1 * q.mean_radius * (1 - 1e-9));
  EXPECT_LE(q.max_radius, 1.9 * q.mean_radius * 1.05);
  // The tolerance that gives z = 8.2 lies near the values measured for other force-biased
  // packings (notes/dem.md: 0.063 monodisperse, 0.078 for CV 0.3 at compacity 0.65); a looser
  // packing at 0.64 needs a little more.
  EXPECT_GT(p.epsilon, 0.04);
  EXPECT_LT(p.epsilon, 0.15);
  // Particles are ordered along a Hilbert curve: consecutive particles are neighbours in space.
  double consecutive = 0;
  for (std::size_t i = 1; i < p.size(); ++i) consecutive += test::distance(p, i - 1, i);
  EXPECT_LT(consecutive / static_cast<double>(p.size() - 1), 0.25 * 1e-3);  // random order: ~0.5 mm
}

TEST(Packing, UnionOfSpheresFillsTheCompacity) {
  // Monte Carlo volume of the union: overlaps or spheres leaving the box would show as a
  // deficit; 2e5 points give a standard error of 0.0011.
  const Packing p = pack::pack(small(2000, true));
  EXPECT_NEAR(monte_carlo_compacity(p, 200000, 9), 0.64, 0.005);
  const Packing w = pack::pack(small(2000, false, 0.55));
  EXPECT_NEAR(monte_carlo_compacity(w, 200000, 10), 0.55, 0.005);
  expect_inside_walls(w, 1e-3);
}

TEST(Packing, WallsKeepTheSpheresInside) {
  PackReport r;
  const Packing p = pack::pack(small(4000, false, 0.6), &r);
  expect_inside_walls(p, 1e-3);
  EXPECT_NEAR(r.quality.compacity, 0.6, 1e-12);
  EXPECT_NEAR(r.quality.coordination, 8.2, 1e-12);
  EXPECT_EQ(r.quality.without_bonds, 0u);
}

TEST(Packing, SameSeedSameBitsWhateverTheThreads) {
  PackSettings s = small(2500, true);
  s.parallel_threshold = 0;  // threads even for a small packing
  s.threads = 1;
  const Packing a = pack::pack(s);
  s.threads = 2;
  const Packing b = pack::pack(s);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.pairs, b.pairs);
  EXPECT_EQ(a.epsilon, b.epsilon);
  s.seed = 2;
  const Packing c = pack::pack(s);
  EXPECT_NE(a.position, c.position);
  EXPECT_NE(a.radius, c.radius);
}

TEST(Packing, SingleParticle) {
  PackSettings s = small(1, false, 0.3);
  s.coordination.reset();
  s.epsilon = 0.1;
  PackReport r;
  const Packing p = pack::pack(s, &r);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p.radius[0], std::cbrt(0.3 * 1e-9 * 3 / (4 * M_PI)), 1e-15);
  EXPECT_EQ(p.bonds(), 0u);
  expect_inside_walls(p, 0);
  // A target coordination needs neighbours: at most n - 1.
  const std::string msg = message_of([] { pack::pack(small(1, false, 0.3)); });
  EXPECT_NE(msg.find("coordination"), std::string::npos) << msg;
  EXPECT_NE(msg.find("n - 1"), std::string::npos) << msg;
}

TEST(Packing, SingleParticleCannotExceedTheInscribedSphere) {
  PackSettings s = small(1, false, 0.64);
  s.overlap_tolerance = 1e-7;
  s.coordination.reset();
  s.epsilon = 0.1;
  try {
    pack::pack(s);
    FAIL() << "no error";
  } catch (const CompacityOutOfReach& e) {
    EXPECT_NEAR(e.reached, M_PI / 6, 1e-3);  // a sphere inscribed in the cube
    EXPECT_LE(e.reached, M_PI / 6 + 1e-9);
    EXPECT_NE(std::string(e.what()).find("compacity"), std::string::npos);
  }
}

TEST(Packing, TwoParticlesAreMovedIntoContact) {
  PackSettings s = small(2, false, 0.2, 0.0);
  s.coordination.reset();
  s.epsilon = 0.01;
  PackReport r;
  const Packing p = pack::pack(s, &r);
  ASSERT_EQ(p.size(), 2u);
  ASSERT_EQ(p.bonds(), 1u);  // no particle without a bond: one was moved onto the other
  const double gap = test::distance(p, 0, 1) / (p.radius[0] + p.radius[1]) - 1;
  EXPECT_GE(gap, -1e-3);
  EXPECT_LE(gap, 0.01);
  expect_inside_walls(p, 1e-3);
}

TEST(Packing, TwoEqualSpheresBeyondTheCubeDiagonalLimit) {
  // Two equal spheres fit in a unit cube up to d = sqrt 3 / (1 + sqrt 3) (along the diagonal):
  // compacity 2 (pi / 6) d^3 = 0.26684.
  const double d = std::sqrt(3.0) / (1 + std::sqrt(3.0));
  const double limit = M_PI / 3 * d * d * d;
  PackSettings s = small(2, false, 0.3, 0.0);
  s.coordination = 1;
  s.overlap_tolerance = 1e-7;  // the limit holds for spheres that do not overlap
  try {
    pack::pack(s);
    FAIL() << "no error";
  } catch (const CompacityOutOfReach& e) {
    EXPECT_LE(e.reached, limit * (1 + 1e-6));
    EXPECT_GT(e.reached, 0.2);
  }
  s.compacity = 0.25;
  const Packing p = pack::pack(s);
  EXPECT_EQ(p.bonds(), 1u);
  EXPECT_GE(test::distance(p, 0, 1), (p.radius[0] + p.radius[1]) * (1 - 1e-3));
}

TEST(Packing, HighPolydispersity) {
  PackSettings s = small(3000, true, 0.64, 0.6);
  PackReport r;
  const Packing p = pack::pack(s, &r);
  const Quality& q = r.quality;
  EXPECT_GT(q.min_radius, 0.0);
  EXPECT_GE(q.min_radius / q.mean_radius, 0.05 * 0.95);   // truncated at 0.05 mean
  EXPECT_LE(q.max_radius / q.mean_radius, 2.8 * 1.05);    // and at mean + 3 sd
  EXPECT_GT(q.radius_cv, 0.45);
  EXPECT_NEAR(q.coordination, 8.2, 1e-12);
  EXPECT_EQ(q.without_bonds, 0u);
  EXPECT_LE(q.max_overlap, 1e-3);
}

TEST(Packing, ElongatedBeam) {
  // The DCB specimen's 45 x 6 x 3 mm, scaled down by 10, with walls.
  PackSettings s = small(6000, false, 0.6);
  s.box.size = {4.5e-3, 0.6e-3, 0.3e-3};
  s.box.origin = {-1e-3, 0, 2e-3};
  PackReport r;
  const Packing p = pack::pack(s, &r);
  expect_inside_walls(p, 1e-3);
  EXPECT_NEAR(r.quality.compacity, 0.6, 1e-12);
  EXPECT_NEAR(r.quality.coordination, 8.2, 1e-12);
  EXPECT_EQ(r.quality.without_bonds, 0u);
  EXPECT_LE(r.quality.max_overlap, 1e-3);
  // Centres fill the whole length: the first and last tenth are populated alike.
  std::size_t head = 0, tail = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.position[3 * i] - s.box.origin[0];
    head += x < 0.45e-3;
    tail += x > 4.05e-3;
  }
  EXPECT_NEAR(static_cast<double>(head), static_cast<double>(tail), 0.2 * static_cast<double>(head));
}

TEST(Packing, CompacityOutOfReachGivesTheValueReached) {
  // Monodisperse spheres jam near 0.64 (random close packing): 0.70 cannot be reached.
  PackSettings s = small(1500, true, 0.70, 0.0);
  s.max_iterations = 6000;
  try {
    pack::pack(s);
    FAIL() << "no error";
  } catch (const CompacityOutOfReach& e) {
    EXPECT_LT(e.reached, 0.70);
    EXPECT_GT(e.reached, 0.55);
    const std::string msg = e.what();
    EXPECT_NE(msg.find("compacity"), std::string::npos) << msg;
    EXPECT_NE(msg.find("highest compacity reached"), std::string::npos) << msg;
  }
}

TEST(Packing, MeanRadiusGivesTheCount) {
  PackSettings s = small(0, true);
  s.mean_radius = 40e-6;
  PackReport r;
  const Packing p = pack::pack(s, &r);
  // n = compacity V / (4/3 pi E[R^3]), E[R^3] = mean^3 (1 + 3 CV^2) for a (nearly) Gaussian.
  const double cv = 0.3 * 0.98658;
  const double expected = 0.64 * 1e-9 / (4.0 / 3.0 * M_PI * std::pow(40e-6, 3) * (1 + 3 * cv * cv));
  EXPECT_NEAR(static_cast<double>(p.size()), expected, 0.03 * expected);
  EXPECT_NEAR(r.quality.mean_radius, 40e-6, 0.02 * 40e-6);
  EXPECT_NEAR(r.quality.compacity, 0.64, 1e-12);
}

TEST(Packing, PeriodicBoxTooSmallForItsParticles) {
  const std::string msg = message_of([] { pack::pack(small(20, true)); });
  EXPECT_NE(msg.find("box_size"), std::string::npos) << msg;
  EXPECT_NE(msg.find("periodic"), std::string::npos) << msg;
}

TEST(PackSettings, KeysUnitsAndRanges) {
  const Config c = Config::from_text(
      "particles: 5000\nbox_size: [45 mm, 6 mm, 3 mm]\nperiodic: [true, false, false]\ncompacity: 0.62\n"
      "polydispersity: 0.2\nepsilon: 0.07\nseed: 4\n",
      "p.yaml");
  const PackSettings s = read_pack_settings(c);
  c.check_unknown_keys();
  EXPECT_EQ(s.particles, 5000u);
  EXPECT_NEAR(s.box.size[0], 45e-3, 1e-15);
  EXPECT_NEAR(s.box.size[2], 3e-3, 1e-15);
  EXPECT_TRUE(s.box.periodic[0]);
  EXPECT_FALSE(s.box.periodic[1]);
  EXPECT_FALSE(s.coordination.has_value());
  EXPECT_DOUBLE_EQ(*s.epsilon, 0.07);
  EXPECT_EQ(s.seed, 4u);
  auto error = [](const std::string& yaml) {
    return message_of([&] {
      const Config c = Config::from_text(yaml, "bad.yaml");
      read_pack_settings(c);
      c.check_unknown_keys();
    });
  };
  std::string m = error("compacity: 0.75\n");
  EXPECT_NE(m.find("compacity"), std::string::npos) << m;
  EXPECT_NE(m.find("0.7404"), std::string::npos) << m;
  m = error("particles: -5\n");
  EXPECT_NE(m.find("particles"), std::string::npos) << m;
  EXPECT_NE(m.find("-5"), std::string::npos) << m;
  m = error("particles: 100\nmean_radius: 10 um\n");
  EXPECT_NE(m.find("only one"), std::string::npos) << m;
  m = error("coordination: 8.2\nepsilon: 0.1\n");
  EXPECT_NE(m.find("only one"), std::string::npos) << m;
  m = error("box_size: [1 mm, 1 mm]\n");
  EXPECT_NE(m.find("three lengths"), std::string::npos) << m;
  m = error("box_size: [1 mm, 1 s, 1 mm]\n");
  EXPECT_NE(m.find("wrong unit"), std::string::npos) << m;
  m = error("polydispersity: 1.5\n");
  EXPECT_NE(m.find("[0, 1]"), std::string::npos) << m;
  m = error("compacty: 0.6\n");
  EXPECT_NE(m.find("did you mean 'compacity'"), std::string::npos) << m;
}

TEST(Packing, StateBytesPerParticle) {
  PackReport r;
  pack::pack(small(20000, true), &r);
  const double per = static_cast<double>(r.state_bytes) / 20000.0;
  // 8 million particles must fit in 24 GiB: under 3 kB per particle; the arrays need far less.
  EXPECT_LT(per, 400.0);
  EXPECT_GT(per, 4 * 24.0);  // at least centres, velocities, forces, reference positions
}
