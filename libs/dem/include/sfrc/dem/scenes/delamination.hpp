#pragma once
// The `delamination` scene (paper sec. 4.2): the supports and imposed displacements of DCB, ELS
// or MMB on a beam specimen (length along x, interface normal z, cracked end at x min) with
// interface links across its mid-plane, and the measurements (force, reported displacement,
// crack length, dissipated energy) in the conventions of libs/post/delamination.hpp
// (docs/validation.md, "Which length is which").
#include <string>
#include <vector>

#include "sfrc/dem/scenes/scene.hpp"

namespace sfrc::dem {

struct DelaminationSpec {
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

// The specimen as the scene found it on the model.
struct DelaminationGeometry {
  int length_axis = 0, normal_axis = 2;
  double x_min = 0, length = 0, width = 0, thickness = 0;  // specimen extent, m
  double crack_length = 0;                                  // a0, m
  double free_length = 0;                                   // ELS: load line to clamp, m (0 otherwise)
  double bin = 0;                                           // crack-front bin width, m
  // Groups whose reactions give the force: DCB top arm; ELS load; MMB upper hinge and roller.
  std::vector<std::uint32_t> load, roller;
};

// The geometry of a resolved delamination scene, or null for another scene.
const DelaminationGeometry* delamination_geometry(const ResolvedScene& scene);

// The crack length from the broken interface links (from the loaded end): the first bin of one
// mean diameter along the specimen that is less than half broken.
double crack_length(const DelaminationGeometry& geometry, const Model& model);

}  // namespace sfrc::dem
