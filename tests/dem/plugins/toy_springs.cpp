// A toy bond physics, the proof that one is one file and one registration: central linear
// springs (stiffness `toy_springs.stiffness`, N/m) on the beams' pairs, beside the beams. Its
// forces, stiffness and energy are consistent (f = -dU/du, K = -df/du at the reference), which
// the plugin test checks through the energy balance of a static run.
#include <cmath>

#include "sfrc/dem/bonds/physics.hpp"
#include "sfrc/dem/linalg/vec.hpp"
#include "sfrc/io/h5.hpp"

namespace sfrc::dem {
namespace {

class ToySprings final : public BondSet {
 public:
  ToySprings(const Particles& p, std::vector<std::uint32_t> pairs, double stiffness)
      : ij_(std::move(pairs)), k_(stiffness) {
    for (std::size_t b = 0; b < ij_.size() / 2; ++b) L0_.push_back(length(p.x, b));
  }
  std::size_t size() const override { return L0_.size(); }
  std::size_t intact() const override { return size(); }
  const std::vector<std::uint32_t>& pairs() const override { return ij_; }
  std::uint8_t kind(std::size_t) const override { return 4; }

  void add_forces(const Particles& p, double* f, double* /*m*/, BondEnergy* energy) override {
    for (std::size_t b = 0; b < size(); ++b) {
      const std::uint32_t i = ij_[2 * b], j = ij_[2 * b + 1];
      const V3 d = load3(&p.x[3 * j]) - load3(&p.x[3 * i]);
      const double L = norm(d), stretch = L - L0_[b];
      const V3 fi = (k_ * stretch / L) * d;  // pulls i towards j when stretched
      for (int a = 0; a < 3; ++a) {
        f[3 * i + a] += (&fi.x)[a];
        f[3 * j + a] -= (&fi.x)[a];
      }
      if (energy) energy->axial += 0.5 * k_ * stretch * stretch;
    }
  }
  void add_stiffness_product(const Particles& p, const double* u, const double*, double scale, double* f,
                             double*) const override {
    for (std::size_t b = 0; b < size(); ++b) {
      const std::uint32_t i = ij_[2 * b], j = ij_[2 * b + 1];
      const V3 e = direction(p.x, b);
      const double stretch = dot(e, load3(&u[3 * j]) - load3(&u[3 * i]));
      for (int a = 0; a < 3; ++a) {
        f[3 * i + a] += scale * k_ * stretch * (&e.x)[a];
        f[3 * j + a] -= scale * k_ * stretch * (&e.x)[a];
      }
    }
  }
  void add_frequency_bounds(const Particles& p, double* lt, double*) const override {
    for (std::size_t b = 0; b < size(); ++b) {
      const std::uint32_t i = ij_[2 * b], j = ij_[2 * b + 1];
      const double cross = k_ / std::sqrt(p.mass[i] * p.mass[j]);
      lt[i] += k_ / p.mass[i] + cross;
      lt[j] += k_ / p.mass[j] + cross;
    }
  }
  // k e e^T on the translations: [[K, -K], [-K, K]] in (ui ti uj tj) order.
  void for_each_element(const Particles& p, const ElementSink& sink) const override {
    double k[144];
    for (std::size_t b = 0; b < size(); ++b) {
      const V3 e = direction(p.x, b);
      std::fill(k, k + 144, 0.0);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          const double v = k_ * (&e.x)[r] * (&e.x)[c];
          k[12 * r + c] = k[12 * (6 + r) + 6 + c] = v;
          k[12 * r + 6 + c] = k[12 * (6 + r) + c] = -v;
        }
      sink(ij_[2 * b], ij_[2 * b + 1], k);
    }
  }
  std::vector<BondArray> outputs(const Particles& p) const override {
    BondArray force{"toy_force", "N", std::vector<double>(size(), 0.0), 1};
    for (std::size_t b = 0; b < size(); ++b) force.values[b] = k_ * (length(p.x, b) - L0_[b]);
    return {force};
  }
  void save(io::Group& g) const override { g.write("rest_length", L0_, {L0_.size()}, "m"); }
  void load(const io::Group& g) override { L0_ = g.read<double>("rest_length"); }
  std::size_t bytes() const override { return L0_.size() * (sizeof(double) + 2 * sizeof(std::uint32_t)); }

 private:
  V3 chord(const std::vector<double>& x, std::size_t b) const {
    return load3(&x[3 * ij_[2 * b + 1]]) - load3(&x[3 * ij_[2 * b]]);
  }
  double length(const std::vector<double>& x, std::size_t b) const { return norm(chord(x, b)); }
  V3 direction(const std::vector<double>& x, std::size_t b) const {
    const V3 d = chord(x, b);
    return (1.0 / norm(d)) * d;
  }
  std::vector<std::uint32_t> ij_;
  std::vector<double> L0_;
  double k_;
};

class ToySpringsPhysics final : public BondPhysics {
 public:
  void read(const Config& scene) override {
    stiffness_ = scene.section("toy_springs").quantity("stiffness", Dimension{1, 0, -2}, Range::positive());
  }
  Json add_bonds(const PhysicsBuild&, Model& model) const override {
    model.bonds.push_back(std::make_unique<ToySprings>(model.particles, model.beams()->pairs(), stiffness_));
    Json j = Json::object();
    j["springs"] = static_cast<std::uint64_t>(model.bonds.back()->size());
    return j;
  }

 private:
  double stiffness_ = 0;
};

SFRC_REGISTER(BondPhysicsRegistry, "toy_springs",
              []() -> std::unique_ptr<BondPhysics> { return std::make_unique<ToySpringsPhysics>(); });

}  // namespace
}  // namespace sfrc::dem
