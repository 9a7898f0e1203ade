#pragma once
// Small fixed-size vector and quaternion arithmetic for the DEM kernels (header-only, inline,
// no allocation). Quaternions are (w, x, y, z), unit, and rotate body-frame vectors into the
// global frame: v_global = q v_body q^-1.
#include <cmath>
#include <vector>

namespace sfrc::dem {

struct V3 {
  double x, y, z;
};
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator-(V3 a) { return {-a.x, -a.y, -a.z}; }
inline V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline V3& operator+=(V3& a, V3 b) {
  a.x += b.x;
  a.y += b.y;
  a.z += b.z;
  return a;
}
inline V3& operator-=(V3& a, V3 b) {
  a.x -= b.x;
  a.y -= b.y;
  a.z -= b.z;
  return a;
}
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double norm(V3 a) { return std::sqrt(dot(a, a)); }
inline V3 load3(const double* p) { return {p[0], p[1], p[2]}; }
inline void store3(double* p, V3 a) {
  p[0] = a.x;
  p[1] = a.y;
  p[2] = a.z;
}
inline void add3(double* p, V3 a) {
  p[0] += a.x;
  p[1] += a.y;
  p[2] += a.z;
}
inline void sub3(double* p, V3 a) {
  p[0] -= a.x;
  p[1] -= a.y;
  p[2] -= a.z;
}

struct Q4 {
  double w, x, y, z;
  V3 vec() const { return {x, y, z}; }
};
inline Q4 load4(const double* p) { return {p[0], p[1], p[2], p[3]}; }
inline void store4(double* p, Q4 q) {
  p[0] = q.w;
  p[1] = q.x;
  p[2] = q.y;
  p[3] = q.z;
}
inline Q4 operator*(Q4 a, Q4 b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline Q4 conj(Q4 q) { return {q.w, -q.x, -q.y, -q.z}; }
inline Q4 normalised(Q4 q) {
  const double s = 1.0 / std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {s * q.w, s * q.x, s * q.y, s * q.z};
}
// q v q^-1 for a unit quaternion (Rodrigues form: two cross products).
inline V3 rotate(Q4 q, V3 v) {
  const V3 u = q.vec();
  const V3 t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}
// The exact unit quaternion of the rotation vector theta (angle |theta| about theta/|theta|).
// Below |theta| = 1e-2 the series of sin(a/2)/a and cos(a/2) is exact to rounding (next term
// a^6/46080 < 3e-17), which avoids trigonometry in the integrator for the usual tiny w dt.
inline Q4 rotation_quaternion(V3 theta) {
  const double a2 = dot(theta, theta);
  double c, s;  // cos(a/2), sin(a/2)/a
  if (a2 < 1e-4) {
    c = 1.0 - a2 / 8.0 + a2 * a2 / 384.0;
    s = 0.5 - a2 / 48.0 + a2 * a2 / 3840.0;
  } else {
    const double a = std::sqrt(a2);
    c = std::cos(0.5 * a);
    s = std::sin(0.5 * a) / a;
  }
  return {c, s * theta.x, s * theta.y, s * theta.z};
}
// Rotation vector of a unit quaternion (inverse of rotation_quaternion), angle in [0, pi].
inline V3 rotation_vector(Q4 q) {
  if (q.w < 0) q = {-q.w, -q.x, -q.y, -q.z};
  const V3 v = q.vec();
  const double s = norm(v);
  if (s < 1e-12) return 2.0 * v;
  const double angle = 2.0 * std::atan2(s, q.w);
  return (angle / s) * v;
}


// [n][6] per-particle degrees of freedom (translations then rotations) from [n][3] translations
// and [n][3] rotations (or moments from forces and moments), times `scale`.
inline std::vector<double> interleave_dofs(const std::vector<double>& translation, const std::vector<double>& rotation,
                                           double scale = 1.0) {
  const std::size_t n = translation.size() / 3;
  std::vector<double> out(6 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) {
      out[6 * i + d] = scale * translation[3 * i + d];
      out[6 * i + 3 + d] = scale * rotation[3 * i + d];
    }
  return out;
}

}  // namespace sfrc::dem
