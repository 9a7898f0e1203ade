#pragma once
// Boundary conditions as data: per degree of freedom of a particle (ux uy uz rx ry rz), a
// prescribed motion (fixed, imposed velocity, imposed displacement) or an applied load. The
// solvers integrate every particle and then overwrite the prescribed degrees of freedom from
// this short list, so the hot loops carry no per-DOF branch.
#include <cstdint>
#include <string>
#include <vector>

namespace sfrc::dem {

enum Dof : std::uint8_t { ux = 0, uy = 1, uz = 2, rx = 3, ry = 4, rz = 5 };
const char* dof_name(int dof);  // "x", "y", "z", "rx", "ry", "rz"
int dof_index(const std::string& name);  // -1 when unknown

// u(t) of a prescribed degree of freedom (a displacement in m or a rotation in rad).
struct Motion {
  enum class Kind : std::uint8_t { fixed, velocity, displacement };
  enum class Profile : std::uint8_t { linear, smooth };
  Kind kind = Kind::fixed;
  double value = 0;     // velocity (m/s, rad/s) or final displacement (m, rad)
  double duration = 0;  // displacement: reached at this time, then held; velocity: ramp-up time
  Profile profile = Profile::linear;  // displacement: linear, or smooth (zero velocity at both ends)
  double u(double t) const;
  double du(double t) const;  // velocity
};

struct Constraint {
  std::uint32_t particle = 0;
  std::uint8_t dof = 0;
  std::uint16_t motion = 0;  // index into Boundary::motions
  double base = 0;           // reference coordinate (translations: x0 of the particle)
};

// A force (N) or moment (N m) on one DOF, scaled in time by the same profiles as a motion.
struct PointLoad {
  std::uint32_t particle = 0;
  std::uint8_t dof = 0;
  double value = 0;
  double duration = 0;  // ramp from 0 to value over this time (0: applied at once)
  double at(double t) const;
};

// A rigid weightless lever (the MMB's, paper eqs. 19-20) whose load point follows a motion: it
// pulls group `a` along +axis with F wa and pushes group `b` along -axis with F wb (each shared
// equally by the members), F = stiffness (u(t) - delta), delta = wa delta_a + wb delta_b the
// load-point displacement, delta_a the mean displacement of `a` along +axis, delta_b that of `b`
// along -axis. The stiffness is a penalty (the machine): F is the lever's load, delta its
// measured displacement. Explicit solver only.
// Mean displacement (x - x0) along `axis` of a group of particles ([n][3] arrays); 0 when empty.
double mean_displacement(const std::vector<double>& x, const std::vector<double>& x0,
                         const std::vector<std::uint32_t>& group, int axis);

struct Lever {
  std::vector<std::uint32_t> a, b;
  int axis = 2;
  double wa = 0, wb = 0;
  std::uint16_t motion = 0;
  double stiffness = 0;  // N/m
  double displacement(const std::vector<double>& x, const std::vector<double>& x0) const;  // delta
  // Adds its loads for F = 1 N to `loads` ([n][6]): wa / |a| on each of a along +axis, wb / |b|
  // on each of b along -axis; also the gradient of delta in the positions.
  void add_unit_loads(std::vector<double>& loads) const;
  double force(double t, const std::vector<Motion>& motions, const std::vector<double>& x,
               const std::vector<double>& x0) const;
};

struct Boundary {
  std::vector<Motion> motions;
  std::vector<Constraint> constraints;  // at most one per (particle, dof)
  std::vector<PointLoad> loads;
  std::vector<Lever> levers;

  // Adds a motion and returns its index.
  std::uint16_t add_motion(const Motion& m);
  // Prescribes `dof` of `particle`; a DOF prescribed twice keeps the last motion (finalise()).
  void constrain(std::uint32_t particle, int dof, std::uint16_t motion, double base);
  void load(std::uint32_t particle, int dof, double value, double duration = 0);
  // Sorts the constraints by particle then DOF (deterministic order), removes duplicates.
  // Solvers call it; constrain() after finalise() needs another finalise().
  void finalise();
  // Mask of prescribed DOFs per particle (bit d for DOF d), [n].
  std::vector<std::uint8_t> masks(std::size_t n) const;
  // u(t) of every constraint (static solvers: the prescribed values from the reference state).
  std::vector<double> displacements(double t) const;
  // The loads at time t as a [n][6] vector (forces then moments per particle).
  std::vector<double> load_vector(double t, std::size_t n) const;
};

}  // namespace sfrc::dem
