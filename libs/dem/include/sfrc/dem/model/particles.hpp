#pragma once
// Particles of the discrete element model in structure of arrays: one array
// per quantity, indices not pointers, no per-particle heap object. Vectors are [n][3] and
// quaternions [n][4] (w, x, y, z) in C order, SI units. Angular velocities are in the global
// frame; orientations rotate body-frame vectors into the global frame.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sfrc::dem {

struct Particles {
  std::vector<double> x;        // [n][3] position, m
  std::vector<double> v;        // [n][3] velocity, m/s
  std::vector<double> q;        // [n][4] orientation, unit quaternion
  std::vector<double> w;        // [n][3] angular velocity, rad/s
  std::vector<double> x0;       // [n][3] reference position (displacement = x - x0)
  std::vector<double> radius;   // [n] m
  std::vector<double> mass;     // [n] kg
  std::vector<double> inertia;  // [n] kg m^2 (spheres: 2/5 m R^2)
  std::vector<std::uint8_t> phase;  // [n] 0 matrix, 1 fibre
  std::vector<std::uint32_t> id;    // [n] index in the input file (particles are reordered)

  std::size_t size() const { return radius.size(); }
  // Appends a particle at rest with the identity orientation.
  void add(double px, double py, double pz, double r, double m, double rotational_inertia, std::uint8_t ph = 0);
  // Resizes every array to n (new particles at the origin, at rest).
  void resize(std::size_t n);
  // Reorders every array: particle k of the result is particle order[k] of this one.
  void permute(const std::vector<std::uint32_t>& order);
  // Bytes held per particle (all arrays).
  static constexpr std::size_t bytes_per_particle() { return (3 * 4 + 4 + 3) * 8 + 1 + 4; }
};

// Mean particle radius and the bounding box of the particle surfaces (reference positions).
struct Extent {
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
  double mean_radius = 0;
};
Extent extent(const Particles& p);

}  // namespace sfrc::dem
