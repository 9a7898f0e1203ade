#pragma once
// Mixed-mode fracture criteria, one type per law, shared by the DEM's cohesive law
// (dem/bonds/cohesive_law.hpp) and sfrc-post's beam-theory references (post/delamination.hpp):
// a new law is a type here with its failure index (for the references) and its failure opening
// along a proportional path (for the links), and its name in the interface_links reader.
#include <cmath>
#include <variant>

namespace sfrc {

// Eq. 26 of the paper: (G_I / G_Ic)^alpha + (G_II / G_IIc)^alpha = 1.
struct PowerLaw {
  double alpha = 1;
};
// Benzeggagh & Kenane (1996): G_c = G_Ic + (G_IIc - G_Ic) B^eta, B = G_II / (G_I + G_II).
struct BenzeggaghKenane {
  double eta = 1.45;
};
using MixedModeLaw = std::variant<PowerLaw, BenzeggaghKenane>;

// The failure index at energy release rates G_I, G_II: 1 on the failure locus (power law: its
// left side, a mode that is absent contributing nothing; B-K: G / G_c(B)).
inline double failure_index(const MixedModeLaw& law, double G_I, double G_II, double G_Ic, double G_IIc) {
  if (const auto* bk = std::get_if<BenzeggaghKenane>(&law)) {
    const double G = G_I + G_II;
    if (!(G > 0)) return 0.0;
    return G / (G_Ic + (G_IIc - G_Ic) * std::pow(G_II / G, bk->eta));
  }
  const double alpha = std::get<PowerLaw>(law).alpha;
  return std::pow(G_I / G_Ic, alpha) + std::pow(G_II / G_IIc, alpha);
}

// The index is homogeneous in the energy release rates, of this degree (so of twice it in a load).
inline double failure_index_degree(const MixedModeLaw& law) {
  return std::holds_alternative<BenzeggaghKenane>(law) ? 1.0 : std::get<PowerLaw>(law).alpha;
}

// The failure opening Ume of a cohesive link along a proportional path (eqs. 25-27): stiffnesses
// K0n, K0s, mode mix eta^2 = (Us / Un)^2, onset opening Uce (eq. 24), link area A. Along the path
// G_I = K0n Ume Uce / (2 A (1 + eta^2)) and G_II = eta^2 K0s / K0n G_I (eq. 25); the criterion
// at failure gives Ume (eq. 27 for the power law, with the power -1/alpha).
inline double failure_opening(const MixedModeLaw& law, double area, double Kn, double Ks, double eta2, double onset,
                              double G_Ic, double G_IIc) {
  if (const auto* bk = std::get_if<BenzeggaghKenane>(&law)) {
    const double B = eta2 * Ks / (Kn + eta2 * Ks);  // G_II / G by eq. 25
    const double Gc = G_Ic + (G_IIc - G_Ic) * std::pow(B, bk->eta);
    const double k_eff = (Kn + eta2 * Ks) / (1 + eta2);  // G = k_eff Uce Ume / (2A)
    return 2 * area * Gc / (k_eff * onset);
  }
  const double a = std::get<PowerLaw>(law).alpha;
  const double sum = std::pow(Kn / G_Ic, a) + std::pow(eta2 * Ks / G_IIc, a);
  return 2 * area * (1 + eta2) / onset * std::pow(sum, -1.0 / a);
}

}  // namespace sfrc
