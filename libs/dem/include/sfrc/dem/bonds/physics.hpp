#pragma once
// Bond physics: what a scene's `physics: [...]` list names. Each physics is one file under
// src/bonds/ that registers a factory under its YAML name (SFRC_REGISTER(BondPhysicsRegistry,
// "name", ...)); the scene reader resolves the list through the registry. A physics reads its
// own section of the scene (the key of its name), may take bonds away from the beams before the
// model is built (BuildOptions), and adds its BondSet to the model. docs/architecture.md,
// "How to add a bond physics".
#include <memory>
#include <string>
#include <vector>

#include "sfrc/core/config.hpp"
#include "sfrc/core/json.hpp"
#include "sfrc/core/registry.hpp"
#include "sfrc/dem/model/build.hpp"

namespace sfrc::dem {

// What a physics sees when it adds its bonds.
struct PhysicsBuild {
  const Specimen& specimen;
  const std::vector<BeamLaw>& laws;  // beam law per bond kind (matrix, fibre, interface)
  const BuildReport& report;         // the bonds the build left to this physics (split_pairs)
  std::string source;                // the scene file, for errors
};

class BondPhysics {
 public:
  virtual ~BondPhysics() = default;
  // Reads the physics' settings from the scene's root section `scene` (its own key, by
  // convention the physics' name); errors name the file and the key.
  virtual void read(const Config& scene) = 0;
  // Which bonds the beams leave to this physics (e.g. those crossing a plane).
  virtual void configure_build(const Specimen&, BuildOptions&) const {}
  // Adds its bond set(s) to `model`; returns what --json reports of them (null: nothing).
  virtual Json add_bonds(const PhysicsBuild& build, Model& model) const = 0;
};

using BondPhysicsFactory = std::unique_ptr<BondPhysics> (*)();
using BondPhysicsRegistry = Registry<BondPhysicsFactory>;

// The physics of a scene, in the order of its list (the beams first).
struct PhysicsList {
  std::vector<std::string> names{"beams"};
  std::vector<std::shared_ptr<const BondPhysics>> physics;

  bool has(const std::string& name) const;
  // The physics of that name, or null.
  const BondPhysics* find(const std::string& name) const;
};

// Reads `physics` of a scene (default [beams]) and each physics' settings; an unknown name is
// refused with the registered ones as the allowed list.
PhysicsList read_physics(const Config& scene);

}  // namespace sfrc::dem
