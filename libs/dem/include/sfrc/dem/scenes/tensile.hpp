#pragma once
// The `tensile` scene (paper sec. 3.3): one face held along the axis (sliding, or clamped), the
// opposite face pulled by an imposed strain (or velocity, explicit solver), and E and nu measured
// on the central region as an extensometer would (nu from its lateral contraction). Groups
// `bottom`, `top` and `gauge`; sensors force_top, force_bottom, displacement_top and energies.
#include <optional>
#include <vector>

#include "sfrc/dem/scenes/scene.hpp"
#include "sfrc/dem/solvers/linear_static.hpp"

namespace sfrc::dem {

struct TensileSpec {
  int axis = 0;
  double strain = 1e-4;              // imposed nominal strain (displacement = strain x length)
  std::optional<double> velocity;    // imposed velocity instead (m/s; explicit solver)
  bool clamped = false;              // faces: clamped (all DOFs) or sliding (axial DOF only)
  double depth = 1.0;                // face layer, in mean particle diameters
  double gauge = 0.5;                // central region (fraction of each edge) for the strains
};

struct TensileResult {
  double E = 0;          // (F_top / A) / eps_axial of the central region (an extensometer)
  double E_faces = 0;    // (F_top / A) / (u_top / L): the faces' strain
  double nu = 0;         // -(eps_l1 + eps_l2) / (2 eps_axial), central region
  double nu_lateral[2] = {0, 0};
  double stress = 0, strain = 0, strain_gauge[3] = {0, 0, 0};  // strain_gauge in axis, lateral1, lateral2 order
  double force_top = 0, force_bottom = 0;
  double length = 0, area = 0, displacement = 0;
};

// A tensile scene built in code (calibration, benchmarks): linear-static, these settings.
Scene tensile_scene(const TensileSpec& spec, const LinearSettings& linear = {});

// The tensile scene solved linear-statically on `model` (left in its loaded state).
TensileResult solve_tensile_linear(Model& model, const Scene& scene, LinearReport* report = nullptr);

}  // namespace sfrc::dem
