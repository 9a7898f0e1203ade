#pragma once
// Linear-elastic fracture mechanics (beam theory) references for the three delamination tests of
// the paper's sec. 4: DCB (mode I), ELS (mode II) and MMB (mixed mode I+II). For each test: the
// force/displacement and crack-length/displacement curves under displacement control, the
// elastic branch up to propagation onset, then the propagation branch (the crack length at which
// the energy release rate meets the fracture criterion), the elastic energy stored and the energy
// dissipated. Derivation, assumptions and the meaning of every length: docs/validation.md,
// "Delamination references (DCB, ELS, MMB)". SI units throughout (m, N, Pa, J, J/m^2).
//
// Every test is reduced to one control force F, its work-conjugate displacement delta, and two
// mode loads P_I = k_I F (equal and opposite on the two arms at the cracked end) and
// P_II = k_II F (symmetric: both arms deflect alike), with compliances C_I(a), C_II(a) per mode
// load. The two load systems do no work on each other's displacements, so
//   delta = F (k_I^2 C_I + k_II^2 C_II),  U = F delta / 2,
//   G_I = P_I^2 C_I'(a) / (2 w),  G_II = P_II^2 C_II'(a) / (2 w)        (Irwin-Kies).
#include <limits>
#include <string>
#include <vector>

#include "sfrc/core/mixed_mode.hpp"
#include "sfrc/post/table.hpp"

namespace sfrc::post {

// ---------------------------------------------------------------------------------------------
// Specimens. h is the thickness of one arm (half the total thickness 2h, the paper's 2e).

// Which displacement a DCB curve reports (the force is always the load on one arm).
enum class DcbDisplacement {
  arm,      // displacement of one arm's load point, half the opening: the paper's Delta (sec. 4.1)
  opening,  // relative displacement of the two load points (the work-conjugate of the arm load)
};

struct DcbSpec {
  double length = 0;        // l: specimen length, load line (cracked end) to the far end, m
  double width = 0;         // w, m
  double thickness = 0;     // 2h: total thickness (the paper's 2e), m
  double crack_length = 0;  // a0: initial crack length measured from the load line, m
  double E = 0;             // axial (bending) modulus of the arms, E11, Pa
  double G_Ic = 0;          // mode I critical energy release rate, J/m^2
  // chi of the corrected beam theory (Williams 1989; ASTM D5528): the arm is a cantilever of
  // length a + chi h, which accounts for root rotation and shear. 0: simple beam theory.
  double crack_length_correction = 0;
  DcbDisplacement displacement = DcbDisplacement::arm;
};

struct ElsSpec {
  double free_length = 0;   // L: free length, clamp to load line (the paper's l, sec. 4.2), m
  double width = 0;         // w, m
  double thickness = 0;     // 2h: total thickness (the paper's 2e), m
  double crack_length = 0;  // a0: initial crack length measured from the load line, m
  double E = 0;             // axial (bending) modulus, E11, Pa
  double G_IIc = 0;         // mode II critical energy release rate, J/m^2
  // Transverse shear modulus G13 for the Timoshenko shear deflection L / (2 k G13 w h) at the load
  // point (independent of a, so G_II is unchanged). 0: Euler-Bernoulli (no shear deflection).
  double shear_modulus = 0;
  double shear_coefficient = 5.0 / 6.0;  // k of a rectangular section
};

struct MmbSpec {
  // L: half-span, from the hinge at the cracked end to the mid-span roller. It is the lever
  // distance l of the paper's eqs. 19-20 (the moment balance of the lever about the roller).
  double half_span = 0;
  double lever_arm = 0;     // c: mid-span roller to the point where F acts on the lever, m
  double width = 0;         // w, m
  double thickness = 0;     // 2h: total thickness (the paper's 2e), m
  double crack_length = 0;  // a0: initial crack length measured from the hinge (load line), m
  double E = 0;             // axial (bending) modulus, E11, Pa
  double G_Ic = 0;          // J/m^2
  double G_IIc = 0;         // J/m^2
  double power = 1;         // alpha of the power law (G_I/G_Ic)^alpha + (G_II/G_IIc)^alpha = 1 (eq. 26)
  // Or the Benzeggagh-Kenane (1996) criterion G = G_Ic + (G_IIc - G_Ic) (G_II/G)^eta.
  bool benzeggagh_kenane = false;
  double eta = 1;
  // chi: a + chi h in the mode I part and a + 0.42 chi h in the mode II part (ASTM D6671).
  double crack_length_correction = 0;
};

// chi of Williams (1989), Hashemi, Kinloch & Williams (1990), ASTM D5528:
//   chi = sqrt( E11 / (11 G13) (3 - 2 (Gamma / (1 + Gamma))^2) ),  Gamma = 1.18 sqrt(E11 E22) / G13.
double williams_crack_length_correction(double E11, double E22, double G13);
// The same for an isotropic arm (E22 = E11, G13 = E / (2 (1 + nu))): 0.653 at nu = 0.24. Kanninen's
// (1973) beam on a Winkler foundation gives 6^(-1/4) = 0.639 without shear.
double isotropic_crack_length_correction(double nu);

// ---------------------------------------------------------------------------------------------
// The reduced model.

// C(a) = k (a + e)^3 + s a + c0 (m/N) and its derivative with respect to the crack length.
struct CubicCompliance {
  double k = 0;   // m^-2 N^-1
  double e = 0;   // crack-length correction chi h, m
  double s = 0;   // N^-1 (linear, e.g. shear of cracked arms)
  double c0 = 0;  // m/N (independent of a)
  double value(double a) const;
  double slope(double a) const;
};

struct EnergyRelease {
  double G_I = 0;   // J/m^2
  double G_II = 0;  // J/m^2
  double total() const { return G_I + G_II; }
  double mixity() const;  // G_II / G (NaN when G = 0)
};

struct DelaminationModel {
  std::string test;                   // "DCB", "ELS", "MMB"
  std::string force_meaning;          // what F is
  std::string displacement_meaning;   // what the reported displacement is
  double width = 0;                   // w, m
  double initial_crack_length = 0;    // a0, m
  double final_crack_length = 0;      // where the beam model ends (specimen split, clamp, roller), m
  double G_Ic = std::numeric_limits<double>::infinity();   // infinite where the mode is absent
  double G_IIc = std::numeric_limits<double>::infinity();
  double power = 1;                   // alpha
  bool benzeggagh_kenane = false;     // instead of the power law: G = G_Ic + (G_IIc - G_Ic) psi^eta
  double eta = 1;
  MixedModeLaw mixed_mode() const {
    return benzeggagh_kenane ? MixedModeLaw{BenzeggaghKenane{eta}} : MixedModeLaw{PowerLaw{power}};
  }
  double k_I = 0, k_II = 0;           // P_I / F, P_II / F
  CubicCompliance C_I, C_II;          // displacement conjugate to P_I (opening) and P_II, per load
  double reported_per_conjugate = 1;  // reported displacement / delta (DCB arm displacement: 1/2)

  double compliance(double a) const;                     // delta / F, m/N
  double reported_compliance(double a) const;            // reported displacement / F, m/N
  EnergyRelease energy_release(double a, double F) const;
  double failure_index(double a, double F) const;        // (G_I/G_Ic)^alpha + (G_II/G_IIc)^alpha, or G / G_c(psi)
  double critical_force(double a) const;                 // F at which the failure index is 1
  double stored_energy(double a, double F) const;        // F^2 C(a) / 2, J
  // Fracture energy spent in growing the crack from a0 to a on the propagation path:
  // w * integral of G_I + G_II at the critical force (= G_c w (a - a0) for a pure mode), J.
  double dissipated_energy(double a) const;
};

DelaminationModel dcb_model(const DcbSpec& spec);
DelaminationModel els_model(const ElsSpec& spec);
DelaminationModel mmb_model(const MmbSpec& spec);

// ---------------------------------------------------------------------------------------------
// Curves.

enum class Branch {
  elastic,      // loading at a = a0, no crack growth
  propagation,  // equilibrium crack growth, displacement increasing (stable)
  snap_back,    // equilibrium crack growth with displacement decreasing (unstable under
                // displacement control: a machine cannot follow it; see displacement_controlled)
  jump,         // displacement held while the crack runs unstably (displacement_controlled only)
};
const char* branch_name(Branch b);

struct DelaminationPoint {
  double displacement = 0;       // reported displacement, m (see DelaminationCurve)
  double force = 0;              // N
  double crack_length = 0;       // from the load line, m
  double G_I = 0, G_II = 0;      // energy release rates in this state, J/m^2
  double stored_energy = 0;      // elastic energy, J
  double dissipated_energy = 0;  // fracture energy spent since a0, J
  // On a jump: elastic energy released beyond the fracture energy (kinetic energy, then damping,
  // in a dynamic test); it stays constant after the jump. 0 on equilibrium paths. J.
  double excess_energy = 0;
  Branch branch = Branch::elastic;
};

struct DelaminationCurve {
  std::string test;
  std::string force_meaning;
  std::string displacement_meaning;
  // External work = work_factor * integral of force d(displacement): 2 for DCB curves reporting
  // the arm displacement (two arms, each moved by Delta), 1 otherwise.
  double work_factor = 1;
  std::vector<DelaminationPoint> points;
  DelaminationPoint onset;        // end of the elastic branch
  DelaminationPoint peak;         // the point of largest force
  bool snap_back = false;         // the equilibrium path has a branch of decreasing displacement
  double snap_back_end = std::numeric_limits<double>::quiet_NaN();  // crack length where it ends, m
};

struct CurveOptions {
  int elastic_points = 20;       // points on the elastic branch, origin and onset included (>= 2)
  int propagation_points = 400;  // points on the propagation branch, onset included (>= 2)
  int jump_points = 50;          // points on a jump (displacement_controlled), landing included (>= 2)
  // End of the propagation branch; NaN: the model's final crack length.
  double final_crack_length = std::numeric_limits<double>::quiet_NaN();
};

// The equilibrium path: elastic branch at a0 up to onset, then G at the fracture criterion for a
// from a0 to the final crack length. Where the displacement decreases, points are flagged
// snap_back (and the curve's snap_back is set): the path is returned as it is.
DelaminationCurve equilibrium_curve(const DelaminationModel& model, const CurveOptions& options = {});

// What a displacement-controlled machine records: the equilibrium path where it is stable; where
// it snaps back, the crack jumps at constant displacement from onset to the stable branch at the
// same displacement (points flagged jump, with the excess energy released). If the stable branch
// is never reached, the jump runs to the final crack length.
DelaminationCurve displacement_controlled(const DelaminationModel& model, const CurveOptions& options = {});

// Equilibrium curves of the three tests (the paper's displacement conventions).
DelaminationCurve dcb_curve(const DcbSpec& spec, const CurveOptions& options = {});
DelaminationCurve els_curve(const ElsSpec& spec, const CurveOptions& options = {});
DelaminationCurve mmb_curve(const MmbSpec& spec, const CurveOptions& options = {});

// The MMB lever and specimen in one state (simple beam theory, rigid weightless lever).
struct MmbLeverState {
  double F = 0;                 // load on the lever, N
  double F1 = 0;                // pull on the upper arm at the hinge, F c / L (eq. 19), N
  double F2 = 0;                // push of the mid-span roller, F (c + L) / L (eq. 20), N
  double hinge_reaction = 0;    // on the lower arm at the cracked end, F (L - c) / (2 L), up positive, N
  double end_reaction = 0;      // at the far support, F2 / 2, N
  double P_I = 0, P_II = 0;     // mode loads F (3c - L) / (4L), F (c + L) / L (Reeder & Crews 1990), N
  double opening = 0;           // delta_1: upper-arm hinge point rising, relative to the lower arm, m
  double midspan_deflection = 0;  // delta_2: mid-span roller point going down, m
  double load_point_displacement = 0;  // (c/L) delta_1 + ((c+L)/L) delta_2, m
  double velocity_ratio = 0;    // delta_2 / delta_1 (= V2/V1 of a proportional test)
};
MmbLeverState mmb_lever_state(const MmbSpec& spec, double crack_length, double F);

// A curve as a table (SI units), one row per point, for CSV files and plots.
Table delamination_table(const DelaminationCurve& curve);

}  // namespace sfrc::post
