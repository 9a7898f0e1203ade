// A toy scene kind, the proof that one is one file and one registration: the face at x min held
// (all six degrees of freedom), the face at x max pulled along x by a total force
// `toy_pull.force` shared by its particles; the result is the compliance u / F of the pulled face
// (its mean displacement along x over the force), in the --json summary and the run file.
#include "sfrc/dem/measure/sensors.hpp"
#include "sfrc/dem/scenes/scene.hpp"
#include "sfrc/io/h5.hpp"

namespace sfrc::dem {
namespace {

class ToyPullSetup final : public SceneSetup {
 public:
  double force = 0, displacement = 0;
  std::vector<std::uint32_t> pulled;

  void analyse(const Model& model, const ResolvedScene&, const std::vector<double>&, Json& summary) override {
    for (auto i : pulled) displacement += (model.particles.x[3 * i] - model.particles.x0[3 * i]) / static_cast<double>(pulled.size());
    Json j = Json::object();
    j["force"] = force;
    j["displacement"] = displacement;
    j["compliance"] = displacement / force;
    summary["toy_pull"] = j;
  }
  void write_run(io::File& f) const override {
    io::Group g = f.create_group("toy_pull");
    g.set_attribute("compliance", displacement / force);
  }
};

class ToyPullKind final : public SceneKind {
 public:
  void read(const Config& c, const Scene&) override {
    force_ = c.section("toy_pull").quantity("force", dim::force, Range::positive());
  }
  std::vector<std::string> group_names() const override { return {"held", "pulled"}; }
  std::shared_ptr<SceneSetup> resolve(SceneResolution& r) const override {
    auto setup = std::make_shared<ToyPullSetup>();
    setup->force = force_;
    Selector face;
    face.kind = Selector::Kind::plane;
    face.axis = 0;
    face.at = Selector::At::min;
    const std::vector<std::uint32_t> held = select(face, r.particles, r.extent);
    face.at = Selector::At::max;
    setup->pulled = select(face, r.particles, r.extent);
    r.groups["held"] = held;
    r.groups["pulled"] = setup->pulled;
    for (auto i : held)
      for (int d = 0; d < 6; ++d) r.constrain(i, d, r.fixed, "toy_pull");
    for (auto i : setup->pulled) r.boundary.load(i, 0, force_ / static_cast<double>(setup->pulled.size()), r.duration);
    add_energy_sensor(r.sensors);
    return setup;
  }

 private:
  double force_ = 0;
};

SFRC_REGISTER(SceneKindRegistry, "toy_pull", []() -> std::unique_ptr<SceneKind> { return std::make_unique<ToyPullKind>(); });

}  // namespace
}  // namespace sfrc::dem
