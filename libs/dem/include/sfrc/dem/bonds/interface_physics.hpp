#pragma once
// The `interface_links` physics (paper secs. 4, 5): the bonds that cross a plane (surface:
// plane), or the fibre/matrix bonds of a phase model (surface: fibres, with the local normal of
// the fibre's surface that sfrc-phases records), become cohesive links (interface_links.hpp)
// instead of beams; a pre-crack region of a plane has none, or broken ones that act as contact. Its settings are the scene's `interface_links` section
// (docs/file-formats.md); scenes that measure the interface (delamination) read them here.
#include "sfrc/dem/bonds/physics.hpp"

namespace sfrc::dem {

struct InterfaceSpec {
  enum class Surface { plane, fibres } surface = Surface::plane;
  int axis = 2;                      // normal of the plane
  double at = 0.5;                   // plane position: fraction of the specimen's extent along axis
  double normal_strength = 0;        // sigma_max, Pa (N = sigma_max A, eq. 11)
  double shear_strength = 0;         // tau_max, Pa (S = tau_max A, eq. 15)
  double G_Ic = 0, G_IIc = 0;        // J/m^2
  double alpha = 1;                  // power law (eq. 26)
  bool benzeggagh_kenane = false;
  double eta_bk = 1.45;
  // Stiffness: "auto" (per unit area, K_n/A = 4 sigma_max^2 / (2 G_Ic) and K_s/A = 4 tau_max^2 /
  // (2 G_IIc): the onset opening a quarter of the failure opening, so that the law is not brittle),
  // "beam" (the axial and lateral stiffness of the beam each link replaces: E A / L, 12 E I / L^3)
  // or a penalty per unit area (N/m^3) for K_n, with K_s = shear_ratio K_n.
  enum class Stiffness { automatic, beam, per_area } stiffness = Stiffness::automatic;
  double stiffness_per_area = 0;
  double shear_ratio = 1;
  // Link area A (eqs. 12, 16): "tributary" (interface area / number of links, so that the energy
  // per unit crack area is G_c) or "beam" (the mean beam cross-section, as the paper writes).
  bool tributary_area = true;
  int precrack_axis = 0;             // pre-crack along this axis, from the specimen's min face
  double precrack_length = 0;        // a0, m
  bool contact = true;               // broken and pre-crack links resist closing
  double contact_smoothing = 0;      // their contact law rounded over +-this x the onset opening N / K_n
  // normals: follow (turn with the link's particles) or fixed; auto follows on the fibres'
  // surface, which a bent beam turns, and keeps a plane's fixed (interface_links.hpp).
  bool normals_follow = false;
};

// The interface_links settings of a scene's physics, or null when it has none.
const InterfaceSpec* interface_spec(const PhysicsList& physics);

}  // namespace sfrc::dem
