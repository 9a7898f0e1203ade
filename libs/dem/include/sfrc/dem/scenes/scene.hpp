#pragma once
// Scenes: what a DEM run does, as a YAML file. A scene names its kind (scene_kind.hpp: tensile,
// delamination, custom, each in its own file), its solver, the bond physics it needs (nothing
// else is computed), particle groups selected by geometry, boundary conditions per degree of
// freedom, sensors, and the outputs. docs/file-formats.md lists every key.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sfrc/core/config.hpp"
#include "sfrc/core/names.hpp"
#include "sfrc/dem/bonds/physics.hpp"
#include "sfrc/dem/boundary/boundary.hpp"
#include "sfrc/dem/model/build.hpp"
#include "sfrc/dem/solvers/explicit.hpp"
#include "sfrc/dem/solvers/linear_static.hpp"
#include "sfrc/dem/solvers/quasi_static.hpp"
#include "sfrc/dem/model/phase_laws.hpp"
#include "sfrc/dem/model/model.hpp"
#include "sfrc/dem/scenes/scene_kind.hpp"

namespace sfrc::dem {

enum class SolverKind { explicit_dynamics, linear_static, quasi_static };
inline constexpr NameTable kSolverNames{Named<SolverKind>{SolverKind::explicit_dynamics, "explicit"},
                                        Named<SolverKind>{SolverKind::linear_static, "linear-static"},
                                        Named<SolverKind>{SolverKind::quasi_static, "quasi-static"}};
const char* solver_name(SolverKind s);

// A group of particles selected by geometry.
struct Selector {
  enum class Kind { all, box, plane, half_space, ids };
  Kind kind = Kind::all;
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};  // box (m, or fractions of the bounding box)
  bool relative = false;
  int axis = 0;                                     // plane
  enum class At { min, max, value } at = At::min;
  double value = 0;                                 // plane at a coordinate (m)
  double depth = 0;                                 // plane: layer thickness (m); 0: one mean diameter
  std::array<double, 3> point{0, 0, 0}, normal{1, 0, 0};  // half-space: (x - point) . normal >= 0
  std::vector<std::uint32_t> ids;                   // input particle indices
  std::string field;                                // configuration key, for errors
};

struct BoundarySpec {
  enum class Kind { fix, displacement, velocity, symmetry, force, moment };
  Kind kind = Kind::fix;
  std::string group;
  std::array<bool, 6> dofs{};      // which DOFs
  std::array<double, 6> value{};   // per DOF (displacement m / rad, velocity m/s / rad/s, force N, moment N m)
  std::string field;
};

struct SensorSpec {
  enum class Kind { force, moment, displacement, rotation, energies };
  Kind kind = Kind::force;
  std::string name, group;
};

struct LoadingSpec {
  // Mass-proportional damping as a fraction of critical for the fundamental mode (explicit):
  // alpha = 2 xi (2 pi / T1), set once T1 is known (0: use explicit.alpha).
  double damping_ratio = 0;
  double duration = 0;     // s: time to reach the imposed displacements (0: from periods)
  double periods = 20;     // loading time over the fundamental period T1 (explicit)
  double hold = 0.0;       // extra time after loading, as a fraction of the loading time
  Motion::Profile profile = Motion::Profile::smooth;
};

struct OutputSpec {
  std::string kind = "run";         // run | effective (tensile result as kind effective)
  std::size_t series = 200;         // series points over the run (explicit)
  std::size_t frames = 5;           // snapshots over the run (0: none; static solvers: the final state)
  double checkpoint_seconds = 300;  // wall time between checkpoints (explicit; quasi-static: between increments)
  std::uint64_t checkpoint_steps = 0;  // or every so many steps or increments (0: by wall time)
};

struct Scene {
  std::string name = "custom";
  SolverKind solver = SolverKind::linear_static;
  PhysicsList physics;  // bond physics (bonds/physics.hpp), the beams first
  std::vector<std::pair<std::string, Selector>> groups;
  std::vector<BoundarySpec> boundary;
  std::vector<SensorSpec> sensors;
  std::shared_ptr<SceneKind> kind = make_scene_kind("custom");  // what `scene` names (scene_kind.hpp)
  LoadingSpec loading;
  ExplicitSettings explicit_settings;
  LinearSettings linear;
  QuasiStaticSettings quasi_static;
  OutputSpec output;
  std::optional<PhaseSpec> material, matrix, fibre;
  std::optional<BeamLaw> interface;  // explicit interface beams (default: eqs. 7-8)
  std::string calibration;           // path ("" when none)
  BuildOptions build;
  std::string source;                // configuration file
};

// Reads and checks a scene (every error names the file and the key).
Scene read_scene(const Config& c);

// A scene applied to a model: group members, the boundary, the sensors' particles.
struct ResolvedSensor {
  SensorSpec spec;
  std::vector<std::uint32_t> members;      // sorted particle indices
  std::vector<std::size_t> constraints;    // indices into Boundary::constraints of members
  std::vector<std::size_t> loads;          // indices into Boundary::loads of members
  V3 centre{0, 0, 0};                      // reference centroid of the group (moments)
};

struct ResolvedScene {
  std::map<std::string, std::vector<std::uint32_t>> groups;
  Boundary boundary;
  std::vector<ResolvedSensor> sensors;
  std::shared_ptr<SceneSetup> setup;  // the scene kind on this model
  double loading_duration = 0;  // s (motions reach their value then)
  bool needs_energy = false;
};

// `loading_duration` is the time over which displacements are applied (explicit; static
// solvers pass 1). Errors name the scene file and the group or boundary entry.
ResolvedScene resolve_scene(const Scene& scene, const Model& model, double loading_duration);

// The particles a selector holds (indices into the model, ascending).
std::vector<std::uint32_t> select(const Selector& selector, const Particles& particles, const Extent& extent);

// The member of a group whose reference position is nearest to `point`, the distance measured
// along the axes marked in `along` (the first of equals).
std::uint32_t nearest_member(const std::vector<std::uint32_t>& members, const Particles& particles,
                             const std::array<double, 3>& point, const std::array<bool, 3>& along);

// Appends an energies sensor unless the list has one (scenes that report an energy balance).
void add_energy_sensor(std::vector<SensorSpec>& sensors);

}  // namespace sfrc::dem
