#pragma once
// The `bending` scene (paper sec. 5): three-point bending of a beam (long axis `length_axis`,
// loaded along -`load_axis`). The supports are edge lines (the particles within `line_width`
// mean diameters of the outermost centres at a lower edge) held along the load axis; the
// loading line is an upper edge line moved down by an imposed displacement. With `symmetry`
// (the paper's Fig. 20) only the half beam from the mid-span plane (the specimen's min face
// along the length axis) to one support is modelled: that face is a symmetry plane and carries
// the loading line; otherwise supports at both ends and the loading line at mid-span.
// Measured: force and deflection of the loading line (and of the lower edge below it, free of
// the indentation under the line), the supports' reaction, the broken and
// damaged share of the interface links, the broken area, the dissipated and external energy;
// the beam-theory slope of the same section for reference (bending_reference).
#include <array>
#include <cstdint>
#include <vector>

#include "sfrc/dem/scenes/scene.hpp"

namespace sfrc::dem {

struct BendingSpec {
  int length_axis = 0, load_axis = 2;
  bool symmetry = true;
  double displacement = 0;   // final deflection of the loading line, m
  double line_width = 1;     // edge lines: mean diameters from the outermost centres, in both directions
  double support_inset = 0;  // supports this far in from the specimen's end faces, m
};

// The beam as the scene found it on the model.
struct BendingGeometry {
  int length_axis = 0, load_axis = 2, width_axis = 1;
  bool symmetry = true;
  double length = 0, width = 0, thickness = 0;  // specimen extent (particle surfaces), m
  double span = 0;   // distance between the supports of the whole beam, m (twice the half for symmetry)
  std::vector<std::uint32_t> load, supports;  // loading line; support lines
  std::vector<std::uint32_t> below_load;      // the lower edge under the loading line (no local indentation)
  // The section's stiffness from the particles (bending_section) and the beam-theory slopes
  // F / deflection of the modelled part (0 when the materials give no macroscopic moduli).
  double EI = 0, GA = 0, slope_euler_bernoulli = 0, slope_timoshenko = 0;
  // A linear-static run with interface links: where and when the first link of the intact
  // elastic model reaches its damage onset (0 otherwise).
  double onset_deflection = 0, onset_force = 0;
  std::array<double, 3> onset_point{0, 0, 0};
};

// The beam's section stiffness, the rectangle's second moment and area shared among the phases
// as the particles share them: each particle stands for a cube of its phase's material holding a
// share V_i of the specimen's volume proportional to its own, so that
//   EI = (b h^3 / 12) sum_i E_i w_i / sum_i w_i,  w_i = V_i ((z_i - z_c)^2 + V_i^(2/3) / 12)
// (z_c the modulus-weighted centroid: the transformed section of beam theory; the centres stay
// a radius inside the faces, so the particles' own sum of w_i falls a few % short of b h^3 / 12)
// and GA = b h sum_i G_i V_i / sum_i V_i.
void bending_section(const Particles& particles, const std::array<double, 2>& E, const std::array<double, 2>& G,
                     BendingGeometry& geometry);

// Three-point bending slope F / deflection of the modelled part: the whole beam's load P at
// mid-span over its deflection, P S^3 / (48 EI) + P S / (4 kappa G A) (Timoshenko; GA = 0:
// Euler-Bernoulli), halved for the symmetric half (it carries P / 2). kappa = 5/6 (rectangle).
double bending_slope(double span, double EI, double GA, bool symmetry);

// The geometry of a resolved bending scene, or null for another scene.
const BendingGeometry* bending_geometry(const ResolvedScene& scene);

}  // namespace sfrc::dem
