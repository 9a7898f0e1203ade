#pragma once
// Scenes (DESIGN.md sec. 5): what a DEM run does, as a YAML file. A scene names its solver, the
// physics it needs (nothing else is computed), particle groups selected by geometry, boundary
// conditions per degree of freedom, sensors, and the outputs. The `tensile` preset builds the
// groups, conditions and sensors of a tensile test (clamped face, imposed displacement or
// velocity on the opposite face) and measures E and nu. docs/file-formats.md lists every key.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sfrc/core/config.hpp"
#include "sfrc/dem/bonds/physics.hpp"
#include "sfrc/dem/boundary/boundary.hpp"
#include "sfrc/dem/model/build.hpp"
#include "sfrc/dem/solvers/explicit.hpp"
#include "sfrc/dem/solvers/linear_static.hpp"
#include "sfrc/dem/model/material.hpp"
#include "sfrc/dem/model/model.hpp"

namespace sfrc::dem {

enum class SolverKind { explicit_dynamics, linear_static, quasi_static };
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

struct TensileSpec {
  bool enabled = false;
  int axis = 0;
  double strain = 1e-4;              // imposed nominal strain (displacement = strain x length)
  std::optional<double> velocity;    // imposed velocity instead (m/s; explicit solver)
  bool clamped = false;              // faces: clamped (all DOFs) or sliding (axial DOF only)
  double depth = 1.0;                // face layer, in mean particle diameters
  double gauge = 0.5;                // central region (fraction of each edge) for the strains
};

// A delamination test (scene `delamination`): groups, supports and the imposed displacements of
// DCB, ELS or MMB on a beam specimen (length along x, interface normal z, cracked end at x min),
// and the measurements (force, reported displacement, crack length, dissipated energy) in the
// conventions of libs/post/delamination.hpp (docs/validation.md, "Which length is which").
struct DelaminationSpec {
  bool enabled = false;
  std::string test = "DCB";          // DCB, ELS, MMB
  double displacement = 0;           // final imposed displacement: DCB each arm, ELS load point, MMB delta_1
  double load_depth = 1;             // clamp layer: load_depth diameters; load lines: load_depth / 2 radii
  double free_length = 0;            // ELS: load line to clamp (0: specimen length minus one layer), m
  double half_span = 0;              // MMB: hinge to mid-span roller L, m
  double lever_arm = 0;              // MMB: c, m
  double velocity_ratio = 0;         // MMB without lever: delta_2 / delta_1 imposed
  bool lever = true;                 // MMB: a rigid lever (eqs. 19-20) moved at its load point by `displacement`
  double E = 0, nu = 0.3;            // for the reference (E11 of the arms)
  double shear_modulus = 0;          // ELS reference, Pa (0: none)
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

struct QuasiStaticSettings {
  int increments = 5;
  double tolerance = 1e-8;          // out-of-balance force / reaction scale
  int max_iterations = 20;          // Newton iterations per increment
  // When to rebuild (and factorise) the secant stiffness: every Newton iteration, once per
  // increment, or adaptively (once per increment, again whenever an iteration reduces the
  // out-of-balance force by less than half: damage has softened the model since).
  enum class Stiffness { every_iteration, every_increment, adaptive } stiffness = Stiffness::every_iteration;
  // Path following (indirect displacement control, de Borst 1987): `displacement` brings each
  // increment to the prescribed motions of its time; `crack-tip` scales the motions and loads
  // by an unknown load factor (u = lambda u(end), f = lambda f(end)) whenever that gives the
  // smaller step, with the constraint that the effective opening of the crack-tip link (the
  // unbroken interface link closest to failure, Ue / Ume largest) grows by tip_step x its failure
  // opening Ume per increment; the load point may then move back (snap-back). It stops when
  // lambda reaches 1 (the scene's final displacement); `increments` sets the largest step 1/increments.
  // `dissipation` (Gutierrez 2004, Verhoosel et al. 2009): the constraint is the energy the
  // increment dissipates, dissipation_step x the mean link's A G_c, whichever links soften.
  enum class Control { displacement, crack_tip, dissipation } control = Control::displacement;
  double tip_step = 0.25;        // crack-tip: growth of the tip link's Ue per increment / its Ume
  double dissipation_step = 4;   // dissipation: energy per increment / the mean link's A G_c (validation: 4 beat 0.5 on DCB, ELS, MMB)
  int max_increments = 100000;   // crack-tip: increments before giving up
  int cutbacks = 6;              // crack-tip: halvings of the step after a failed increment
  // crack-tip (link_stiffness): the interface links' part of the Newton matrix, the tangent of
  // the softening links (LDL', indefinite past a local snap-back; direct solver only) or the
  // secant (1 - D) K, used anyway when the tangent cannot be factorised or Newton cycles on it.
  bool tangent = true;
  int tangent_rises = 2;  // rises of the out-of-balance force after which an increment goes on with the secant
  // crack-tip, direct solver: keep one factorised secant matrix K0 and add the links whose
  // stiffness changed since as a low-rank (Woodbury) update, so that a Newton iteration costs a
  // solve instead of a factorisation; K0 is refactorised once more than max_updated_links
  // links have changed, and after a failed increment.
  bool matrix_updates = true;
  std::size_t max_updated_links = 100;
  // Path following: backtracking line search. A Newton step that raises the out-of-balance force
  // is halved (from the iterate it started at) up to line_search times and the best fraction is
  // kept: it breaks the two-cycles of a piecewise-linear law (a link or a contact switching state
  // between two iterates). 0: full steps.
  int line_search = 4;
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
  TensileSpec tensile;
  DelaminationSpec delamination;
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

struct TensileSetup {
  int axis = 0, lateral[2] = {1, 2};
  std::vector<std::uint32_t> bottom, top, gauge;
  double length = 0;        // between the mean positions of the two faces (reference)
  double area = 0;          // lateral extent product (particle surfaces)
  double displacement = 0;  // imposed on the top face
};

struct DelaminationSetup {
  DelaminationSpec spec;
  int length_axis = 0, normal_axis = 2;
  double x_min = 0, length = 0, width = 0, thickness = 0;  // specimen extent, m
  double crack_length = 0;                                  // a0, m
  double free_length = 0;                                   // ELS: load line to clamp, m (0 otherwise)
  double bin = 0;                                           // crack-front bin width, m
  // Groups whose reactions give the force: DCB top arm; ELS load; MMB upper hinge and roller.
  std::vector<std::uint32_t> load, roller;
};

struct ResolvedScene {
  std::map<std::string, std::vector<std::uint32_t>> groups;
  Boundary boundary;
  std::vector<ResolvedSensor> sensors;
  std::optional<TensileSetup> tensile;
  std::optional<DelaminationSetup> delamination;
  double loading_duration = 0;  // s (motions reach their value then)
  bool needs_energy = false;
};

// `loading_duration` is the time over which displacements are applied (explicit; static
// solvers pass 1). Errors name the scene file and the group or boundary entry.
ResolvedScene resolve_scene(const Scene& scene, const Model& model, double loading_duration);


}  // namespace sfrc::dem
