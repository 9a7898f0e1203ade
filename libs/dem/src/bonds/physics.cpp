#include "sfrc/dem/bonds/physics.hpp"

#include <algorithm>

namespace sfrc::dem {
namespace {

// The cohesive beams (paper sec. 3.2, eqs. 1-4): the base set of every bonded model.
// build_model makes them from the scene's materials (material, or matrix / fibre / interface),
// which the scene reads; this physics has no section of its own.
class Beams final : public BondPhysics {
 public:
  void read(const Config&) override {}
  Json add_bonds(const PhysicsBuild&, Model&) const override { return Json(); }
};

SFRC_REGISTER(BondPhysicsRegistry, "beams", []() -> std::unique_ptr<BondPhysics> { return std::make_unique<Beams>(); });

}  // namespace

bool PhysicsList::has(const std::string& name) const {
  return std::find(names.begin(), names.end(), name) != names.end();
}

const BondPhysics* PhysicsList::find(const std::string& name) const {
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return physics[k].get();
  return nullptr;
}

PhysicsList read_physics(const Config& c) {
  const BondPhysicsRegistry& registry = BondPhysicsRegistry::instance();
  PhysicsList list;
  list.names = c.strings("physics", {"beams"});
  for (const auto& name : list.names) {
    const BondPhysicsFactory* make = registry.find(name);
    if (!make) c.fail("physics", "unknown physics '" + name + "'", registry.names_text());
    if (std::count(list.names.begin(), list.names.end(), name) > 1)
      c.fail("physics", "physics '" + name + "' listed twice", "each physics once");
    std::unique_ptr<BondPhysics> p = (*make)();
    p->read(c);
    list.physics.push_back(std::move(p));
  }
  if (!list.has("beams")) c.fail("physics", "a bonded model needs its beams", "[beams]");
  // A physics' section without the physics in the list is a mistake, not a silent no-op.
  for (const auto& name : registry.names())
    if (!list.has(name) && c.has(name))
      c.fail(name, name + " settings without the physics", "physics: [beams, " + name + "]");
  return list;
}

}  // namespace sfrc::dem
