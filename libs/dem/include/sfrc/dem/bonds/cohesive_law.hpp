#pragma once
// Bilinear cohesive law of an interface link (paper sec. 4, eqs. 11-28; Camanho & Davila 2002):
// a normal spring K0n and a tangential one K0s between two particles, damaged together by one
// variable D in [0, 1] (Kn = (1 - D) K0n, Ks = (1 - D) K0s, eqs. 13 and 18), except that
// compression is never damaged (contact carries it).
//
// Onset (eqs. 21-24): effective opening Ue = sqrt(<Un>^2 + Us^2), mode mix eta = Us / Un; the
// quadratic criterion (Un/Ucn)^2 + (Us/Ucs)^2 = 1 with Ucn = N / K0n, Ucs = S / K0s (eqs. 11, 15)
// gives Uce = Ucn Ucs sqrt(1 + eta^2) / sqrt(Ucs^2 + (eta Ucn)^2) (eq. 24, the root taken over the
// whole denominator: the paper's typesetting leaves it ambiguous, only this reading is a length).
//
// Failure (eqs. 25-27): along a proportional path the link dissipates per unit area
//   G_I = K0n Ume Uce / (2 A (1 + eta^2)),  G_II = K0s eta^2 Ume Uce / (2 A (1 + eta^2))   (eq. 25)
// and the power law (G_I/GIc)^alpha + (G_II/GIIc)^alpha = 1 (eq. 26) gives
//   Ume = 2 A (1 + eta^2) / Uce [(K0n/GIc)^alpha + (eta^2 K0s/GIIc)^alpha]^(-1/alpha)       (eq. 27)
// (as printed, with the power -1/alpha: A K0 / G has the dimension of a length, so Ume is one;
// for eta = 0 it reduces to eq. 12, Ume = 2 A GIc / N, and for un <= 0 to eq. 16).
// With one D on both springs the work per mode is exactly A G_I and A G_II even when
// K0n != K0s, because eq. 25 splits the energy with the same stiffnesses (docs/validation.md).
// The Benzeggagh-Kenane law is an option: Gc = GIc + (GIIc - GIc) B^eta_bk, B = G_II/(G_I + G_II).
//
// Damage (eq. 28): D = Ume (Ue - Uce) / (Ue (Ume - Uce)), kept as a history maximum: D never
// decreases (unloading and reloading follow the secant (1 - D) K0), also when the mode mix
// changes during softening. A brittle link (Ume <= Uce: Gc too small for the strength) breaks
// at onset and then dissipates its elastic energy at onset, more than A Gc: the law cannot
// dissipate less (tests pin this).
#include <algorithm>
#include <cmath>

#include "sfrc/core/mixed_mode.hpp"

namespace sfrc::dem {

struct CohesiveParameters {
  double Kn = 0, Ks = 0;      // initial stiffnesses K0n, K0s, N/m
  double N = 0, S = 0;        // critical normal and tangential forces (sigma_max A, tau_max A), N
  double GIc = 0, GIIc = 0;   // critical energy release rates, J/m^2
  double area = 0;            // A, m^2 (the link's share of the interface, eqs. 12 and 16)
  double alpha = 1.0;         // power-law exponent (eq. 26): 1 or 2
  bool benzeggagh_kenane = false;
  double eta_bk = 1.45;       // Benzeggagh-Kenane exponent (when selected)

  MixedModeLaw mixed_mode() const {
    return benzeggagh_kenane ? MixedModeLaw{BenzeggaghKenane{eta_bk}} : MixedModeLaw{PowerLaw{alpha}};
  }
};

struct CohesiveResponse {
  double fn = 0;       // normal force (positive: tension opposes opening), N
  double ks = 0;       // current tangential stiffness: shear force = ks * us (vector)
  double kn = 0;       // current normal stiffness (secant)
  double damage = 0;   // updated D
  double dissipated = 0;  // energy dissipated by this update, J
};

// Onset and failure openings for the current mix (eqs. 24 and 27, or B-K).
struct CohesiveOpenings {
  double onset = 0, failure = 0;
};

inline CohesiveOpenings cohesive_openings(const CohesiveParameters& p, double un, double us) {
  const double ucn = p.N / p.Kn, ucs = p.S / p.Ks;
  const double ums = 2 * p.area * p.GIIc / p.S;  // eq. 16
  CohesiveOpenings o;
  if (un <= 0) {  // closed or compressed: pure shear (eqs. 24 and 27, second branches)
    o.onset = ucs;
    o.failure = std::max(ums, ucs);  // brittle: breaks at onset
    return o;
  }
  const double eta = us / un, eta2 = eta * eta;
  o.onset = ucn * ucs * std::sqrt((1 + eta2) / (ucs * ucs + eta2 * ucn * ucn));
  o.failure = failure_opening(p.mixed_mode(), p.area, p.Kn, p.Ks, eta2, o.onset, p.GIc, p.GIIc);
  o.failure = std::max(o.failure, o.onset);  // brittle: breaks at onset
  return o;
}

// The damage of eq. 28 at effective opening ue (eq. 21) for the openings o of its mode mix,
// without history: 0 below onset, 1 past failure.
inline double cohesive_damage(double ue, const CohesiveOpenings& o) {
  if (ue >= o.failure) return 1.0;
  if (ue > o.onset) return std::min(1.0, o.failure * (ue - o.onset) / (ue * (o.failure - o.onset)));  // eq. 28
  return 0.0;
}

// The energy dissipated from d_old to d_new > d_old at a mode mix of openings o, k_eff Ue^2 =
// K0n un^2 + K0s us^2: that of the softening path, the integral of 1/2 k_eff Ue(D)^2 dD with
// Ue(D) = Ume Uce / (Ume - D (Ume - Uce)) the inverse of eq. 28,
//   = 1/2 k_eff (Ume Uce)^2 / (Ume - Uce) [1 / (Ume - d_new b) - 1 / (Ume - d_old b)],  b = Ume - Uce,
// so that a link dissipates exactly 1/2 k_eff Uce Ume (A G_c) however large the steps are (a
// step that jumps past Ume would count 1/2 dD K0 u^2 at an opening the link never carried).
inline double cohesive_dissipation(double k_eff, const CohesiveOpenings& o, double d_old, double d_new) {
  const double b = o.failure - o.onset;
  if (b <= 1e-12 * o.failure) return 0.5 * k_eff * o.onset * o.onset * (d_new - d_old);  // brittle: the onset energy
  const double a = o.failure * o.onset;
  return 0.5 * k_eff * a * a / b * (1 / (o.failure - d_new * b) - 1 / (o.failure - d_old * b));
}

// One update of a link at normal opening un (m, positive = opening) and tangential opening
// magnitude us (m, >= 0), from damage `d_old`: the damage never decreases, and the energy the
// step dissipates is cohesive_dissipation's.
inline CohesiveResponse cohesive_update(const CohesiveParameters& p, double un, double us, double d_old) {
  CohesiveResponse r;
  const double unp = std::max(un, 0.0), ue2 = unp * unp + us * us;
  r.damage = d_old;
  if (ue2 > 0) {
    const CohesiveOpenings o = cohesive_openings(p, un, us);
    r.damage = std::max(d_old, cohesive_damage(std::sqrt(ue2), o));
    if (r.damage > d_old) r.dissipated = cohesive_dissipation((p.Kn * unp * unp + p.Ks * us * us) / ue2, o, d_old, r.damage);
  }
  const double d = r.damage;
  r.kn = un > 0 ? (1 - d) * p.Kn : p.Kn;  // compression is not damaged
  r.ks = (1 - d) * p.Ks;
  r.fn = r.kn * un;
  return r;
}

}  // namespace sfrc::dem
