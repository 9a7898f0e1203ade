#pragma once
// Scene kinds: what `scene: NAME` selects. Each kind is one file under src/scenes/ that
// registers a factory under its YAML name (SFRC_REGISTER(SceneKindRegistry, "name", ...)).
// A kind reads its own section of the scene (the key of its name), adds its groups, boundary
// conditions and sensors when the scene is applied to a model (returning a SceneSetup), and
// through that setup tells the run what only it knows: a loading time it imposes, a fundamental
// period in closed form, series beside the sensors', a progress line, and its result after the
// run. docs/architecture.md, "How to add a scene".
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sfrc/core/config.hpp"
#include "sfrc/core/json.hpp"
#include "sfrc/core/registry.hpp"
#include "sfrc/dem/boundary/boundary.hpp"
#include "sfrc/dem/model/model.hpp"

namespace sfrc::io {
class File;
}

namespace sfrc::dem {

struct Scene;
struct ResolvedScene;
struct SensorSpec;
struct Energies;
class Recorder;

// What a kind's resolution works on: the model's particles and extent, the groups and boundary
// built so far, and the sensors (a kind puts its own first).
struct SceneResolution {
  const Scene& scene;
  const Particles& particles;
  const Extent& extent;
  double duration;          // loading time: displacements reach their value then (static solvers: 1)
  Motion::Profile profile;  // of the scene's motions
  std::map<std::string, std::vector<std::uint32_t>>& groups;
  Boundary& boundary;
  std::uint16_t fixed;      // the motion of held degrees of freedom
  std::vector<SensorSpec>& sensors;
  // Prescribes DOF `dof` of particle `particle` by `motion`; two different conditions on one DOF
  // are refused naming `field`.
  std::function<void(std::uint32_t particle, int dof, std::uint16_t motion, const std::string& field)> constrain;
};

// One point of the series, as a kind's extra series see it.
struct RecordPoint {
  double time = 0;
  const Model& model;
  const ResolvedScene& scene;
  const std::vector<double>& reactions;  // per constraint
  const Energies* energies;              // null when the scene tracks none
  const Recorder& recorder;              // the sensors' values of this point are recorded already
};

struct SeriesName {
  std::string name, units;
};

// A scene kind applied to a model.
class SceneSetup {
 public:
  virtual ~SceneSetup() = default;
  // The loading time the kind imposes by itself (a tensile velocity), s; 0 when it imposes none.
  virtual double loading_time() const { return 0; }
  // The static probe's stand-in for a velocity motion (default: one second of motion), m.
  virtual double probe_displacement(const Motion& velocity) const { return velocity.value; }
  // The fundamental period in closed form from the static probe's reactions, s; 0: the run
  // finds the lowest mode the loading excites.
  virtual double fundamental_period(const Model&, const ResolvedScene& /*probe*/,
                                    const std::vector<double>& /*reactions*/) const {
    return 0;
  }
  // Series recorded beside the sensors', and their values at each point.
  virtual std::vector<SeriesName> series() const { return {}; }
  virtual void record(const RecordPoint&, double* /*values*/) const {}
  // Its part of the progress line.
  virtual std::string status(const Recorder&) const { return ""; }
  // After the run: its result into the --json summary (and kept for the files).
  virtual void analyse(const Model&, const ResolvedScene&, const std::vector<double>& /*reactions*/, Json& /*summary*/) {}
  // Its record in a run file: groups and attributes beside /series and /frames.
  virtual void write_run(io::File&) const {}
  // An output of kind `effective` (output.kind: effective), for kinds that measure moduli.
  virtual bool writes_effective() const { return false; }
  virtual void write_effective(io::File&, const Model&, const std::string& /*solver*/, double /*seconds*/) const {}
};

class SceneKind {
 public:
  virtual ~SceneKind() = default;
  // Reads the kind's section from the scene's root `c`; `scene` holds what is read before it
  // (solver, physics, materials). Errors name the file and the key.
  virtual void read(const Config& c, const Scene& scene) = 0;
  // Group names the kind defines (refused under `groups`).
  virtual std::vector<std::string> group_names() const { return {}; }
  // Whether output.kind: effective is allowed.
  virtual bool measures_moduli() const { return false; }
  // Adds the kind's groups, conditions and sensors; returns its setup.
  virtual std::shared_ptr<SceneSetup> resolve(SceneResolution& r) const = 0;
};

using SceneKindFactory = std::unique_ptr<SceneKind> (*)();
using SceneKindRegistry = Registry<SceneKindFactory>;

// The kind registered under `name` with default settings (for scenes built in code); an error
// for an unknown name.
std::shared_ptr<SceneKind> make_scene_kind(const std::string& name);

}  // namespace sfrc::dem
