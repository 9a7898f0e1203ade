#include "sfrc/post/delamination.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "sfrc/core/error.hpp"

namespace sfrc::post {

namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void check(bool ok, const std::string& field, double value, const std::string& unit, const std::string& allowed,
           const std::string& problem) {
  if (!ok) throw Error(ErrorContext{"", field, num(value) + (unit.empty() ? "" : " " + unit), allowed}, problem);
}

void positive(const std::string& field, double v, const std::string& unit) {
  check(std::isfinite(v) && v > 0, field, v, unit, "(0, inf)" + (unit.empty() ? "" : " " + unit),
        "must be positive and finite");
}

void non_negative(const std::string& field, double v, const std::string& unit) {
  check(std::isfinite(v) && v >= 0, field, v, unit, "[0, inf)" + (unit.empty() ? "" : " " + unit),
        "must be non-negative and finite");
}

void crack_within(const std::string& field, double a0, const std::string& length_field, double length) {
  check(std::isfinite(a0) && a0 > 0 && a0 < length, field, a0, "m",
        "(0, " + num(length) + ") m, shorter than " + length_field, "initial crack length out of range");
}

// 5-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr std::array<double, 5> kGaussX{-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                        0.9061798459386640};
constexpr std::array<double, 5> kGaussW{0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                        0.4786286704993665, 0.2369268850561891};

// w * integral over [a, b] of the total energy release rate at the critical force.
double fracture_energy(const DelaminationModel& m, double a, double b, int intervals) {
  double sum = 0;
  const double step = (b - a) / intervals;
  for (int i = 0; i < intervals; ++i) {
    const double mid = a + (i + 0.5) * step;
    for (std::size_t q = 0; q < kGaussX.size(); ++q) {
      const double s = mid + 0.5 * step * kGaussX[q];
      sum += kGaussW[q] * 0.5 * step * m.energy_release(s, m.critical_force(s)).total();
    }
  }
  return m.width * sum;
}

// Second derivative of a cubic compliance (for the slope of the propagation path).
double curvature(const CubicCompliance& c, double a) { return 6 * c.k * (a + c.e); }

// d(delta)/da along the propagation path delta(a) = C(a) F_c(a), with
// F_c = S^(-1/(2 alpha)), S = sum over modes of (g_m / G_mc)^alpha, g_m = k_m^2 C_m'(a) / (2 w).
double path_displacement(const DelaminationModel& m, double a);

double path_slope(const DelaminationModel& m, double a) {
  if (m.benzeggagh_kenane) {
    // Central difference: delta(a) is smooth, and the closed form is not worth its length.
    const double h = 1e-5 * std::max(a, m.final_crack_length - m.initial_crack_length);
    return (path_displacement(m, a + h) - path_displacement(m, a - h)) / (2 * h);
  }
  const double alpha = m.power;
  double S = 0, dS = 0;
  auto add = [&](double k, const CubicCompliance& c, double Gc) {
    const double g = k * k * c.slope(a) / (2 * m.width);
    if (!(g > 0) || !std::isfinite(Gc)) return;
    const double dg = k * k * curvature(c, a) / (2 * m.width);
    S += std::pow(g / Gc, alpha);
    dS += alpha * std::pow(g / Gc, alpha - 1) * dg / Gc;
  };
  add(m.k_I, m.C_I, m.G_Ic);
  add(m.k_II, m.C_II, m.G_IIc);
  const double F = std::pow(S, -1 / (2 * alpha));
  const double dF = -F / (2 * alpha) * dS / S;
  const double dC = m.k_I * m.k_I * m.C_I.slope(a) + m.k_II * m.k_II * m.C_II.slope(a);
  return dC * F + m.compliance(a) * dF;
}

// Equilibrium (reported) displacement on the propagation path.
double path_displacement(const DelaminationModel& m, double a) {
  return m.reported_compliance(a) * m.critical_force(a);
}

DelaminationPoint state(const DelaminationModel& m, double a, double F, double dissipated, Branch branch) {
  DelaminationPoint p;
  p.displacement = m.reported_compliance(a) * F;
  p.force = F;
  p.crack_length = a;
  const EnergyRelease g = m.energy_release(a, F);
  p.G_I = g.G_I;
  p.G_II = g.G_II;
  p.stored_energy = m.stored_energy(a, F);
  p.dissipated_energy = dissipated;
  p.branch = branch;
  return p;
}

// Bisection for a sign change of f on [lo, hi] (f(lo) and f(hi) of opposite signs).
template <class F>
double bisect(F f, double lo, double hi) {
  const bool lo_negative = f(lo) < 0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(hi)); ++i) {
    const double mid = 0.5 * (lo + hi);
    if ((f(mid) < 0) == lo_negative)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

double resolve_final(const DelaminationModel& m, const CurveOptions& o) {
  check(o.elastic_points >= 2, "options.elastic_points", o.elastic_points, "", "[2, inf)", "too few points");
  check(o.propagation_points >= 2, "options.propagation_points", o.propagation_points, "", "[2, inf)",
        "too few points");
  check(o.jump_points >= 2, "options.jump_points", o.jump_points, "", "[2, inf)", "too few points");
  if (std::isnan(o.final_crack_length)) return m.final_crack_length;
  check(o.final_crack_length > m.initial_crack_length && o.final_crack_length <= m.final_crack_length,
        "options.final_crack_length", o.final_crack_length, "m",
        "(" + num(m.initial_crack_length) + ", " + num(m.final_crack_length) + "] m, beyond a0 and within the " +
            m.test + " beam model",
        "final crack length out of range");
  return o.final_crack_length;
}

void finish(DelaminationCurve& c) {
  c.peak = c.points.front();
  for (const auto& p : c.points)
    if (p.force > c.peak.force) c.peak = p;
}

DelaminationCurve start_curve(const DelaminationModel& m) {
  DelaminationCurve c;
  c.test = m.test;
  c.force_meaning = m.force_meaning;
  c.displacement_meaning = m.displacement_meaning;
  c.work_factor = 1 / m.reported_per_conjugate;
  return c;
}

void add_elastic(const DelaminationModel& m, const CurveOptions& o, DelaminationCurve& c) {
  const double a0 = m.initial_crack_length;
  const double Fc = m.critical_force(a0);
  for (int i = 0; i < o.elastic_points; ++i)
    c.points.push_back(state(m, a0, Fc * i / (o.elastic_points - 1), 0.0, Branch::elastic));
  c.onset = c.points.back();
}

}  // namespace

// ---------------------------------------------------------------------------------------------

double williams_crack_length_correction(double E11, double E22, double G13) {
  positive("E11", E11, "Pa");
  positive("E22", E22, "Pa");
  positive("G13", G13, "Pa");
  const double Gamma = 1.18 * std::sqrt(E11 * E22) / G13;
  const double r = Gamma / (1 + Gamma);
  return std::sqrt(E11 / (11 * G13) * (3 - 2 * r * r));
}

double isotropic_crack_length_correction(double nu) {
  check(std::isfinite(nu) && nu > -1 && nu < 0.5, "nu", nu, "", "(-1, 0.5)", "bad Poisson ratio");
  return williams_crack_length_correction(1.0, 1.0, 1.0 / (2 * (1 + nu)));
}

double CubicCompliance::value(double a) const { return k * (a + e) * (a + e) * (a + e) + s * a + c0; }
double CubicCompliance::slope(double a) const { return 3 * k * (a + e) * (a + e) + s; }

double EnergyRelease::mixity() const {
  const double G = total();
  return G > 0 ? G_II / G : std::numeric_limits<double>::quiet_NaN();
}

double DelaminationModel::compliance(double a) const { return k_I * k_I * C_I.value(a) + k_II * k_II * C_II.value(a); }

double DelaminationModel::reported_compliance(double a) const { return reported_per_conjugate * compliance(a); }

EnergyRelease DelaminationModel::energy_release(double a, double F) const {
  // Irwin-Kies per mode: G_m = P_m^2 C_m'(a) / (2 w).
  const double PI = k_I * F, PII = k_II * F;
  return {PI * PI * C_I.slope(a) / (2 * width), PII * PII * C_II.slope(a) / (2 * width)};
}

double DelaminationModel::failure_index(double a, double F) const {
  const EnergyRelease g = energy_release(a, F);
  return sfrc::failure_index(mixed_mode(), g.G_I, g.G_II, G_Ic, G_IIc);
}

double DelaminationModel::critical_force(double a) const {
  // The index is homogeneous in F, of degree 2 alpha (power law) or 2 (B-K: psi does not
  // depend on F): index(F) = F^degree index(1).
  const double degree = 2.0 * failure_index_degree(mixed_mode());
  return std::pow(failure_index(a, 1.0), -1 / degree);
}

double DelaminationModel::stored_energy(double a, double F) const { return 0.5 * F * F * compliance(a); }

double DelaminationModel::dissipated_energy(double a) const {
  if (a <= initial_crack_length) return 0;
  return fracture_energy(*this, initial_crack_length, a, 64);
}

// ---------------------------------------------------------------------------------------------

DelaminationModel dcb_model(const DcbSpec& s) {
  positive("dcb.length", s.length, "m");
  positive("dcb.width", s.width, "m");
  positive("dcb.thickness", s.thickness, "m");
  crack_within("dcb.crack_length", s.crack_length, "dcb.length", s.length);
  positive("dcb.E", s.E, "Pa");
  positive("dcb.G_Ic", s.G_Ic, "J/m^2");
  non_negative("dcb.crack_length_correction", s.crack_length_correction, "");
  const double h = s.thickness / 2;
  DelaminationModel m;
  m.test = "DCB";
  m.force_meaning = "load on each arm at the load line, P (N)";
  m.displacement_meaning = s.displacement == DcbDisplacement::arm
                               ? "displacement of each arm's load point, Delta = opening / 2 (m)"
                               : "opening: relative displacement of the two load points, 2 Delta (m)";
  m.width = s.width;
  m.initial_crack_length = s.crack_length;
  m.final_crack_length = s.length;  // the arms separate completely
  m.G_Ic = s.G_Ic;
  m.k_I = 1;
  // Two cantilevers of length a + chi h, each of second moment w h^3 / 12:
  // opening = 2 P (a + chi h)^3 / (3 E I) = 8 P (a + chi h)^3 / (E w h^3).
  m.C_I = {8 / (s.E * s.width * h * h * h), s.crack_length_correction * h, 0, 0};
  m.reported_per_conjugate = s.displacement == DcbDisplacement::arm ? 0.5 : 1.0;
  return m;
}

DelaminationModel els_model(const ElsSpec& s) {
  positive("els.free_length", s.free_length, "m");
  positive("els.width", s.width, "m");
  positive("els.thickness", s.thickness, "m");
  crack_within("els.crack_length", s.crack_length, "els.free_length", s.free_length);
  positive("els.E", s.E, "Pa");
  positive("els.G_IIc", s.G_IIc, "J/m^2");
  non_negative("els.shear_modulus", s.shear_modulus, "Pa");
  positive("els.shear_coefficient", s.shear_coefficient, "");
  const double h = s.thickness / 2, L = s.free_length, Ewh3 = s.E * s.width * h * h * h;
  DelaminationModel m;
  m.test = "ELS";
  m.force_meaning = "load at the cracked end, P (N)";
  m.displacement_meaning = "deflection of the load point relative to the clamp, Delta (m)";
  m.width = s.width;
  m.initial_crack_length = s.crack_length;
  m.final_crack_length = L;  // the crack reaches the clamp
  m.G_IIc = s.G_IIc;
  m.k_II = 1;
  // Cantilever of free length L, moment P x: two arms in parallel (2 E w h^3/12) over the crack
  // 0 < x < a, the full section (E w (2h)^3/12) over a < x < L:
  //   C = (3 a^3 + L^3) / (2 E w h^3) [+ L / (2 k G13 w h), shear, the same strain P / (2 k G w h)
  //   in both regions].
  const double shear = s.shear_modulus > 0 ? L / (2 * s.shear_coefficient * s.shear_modulus * s.width * h) : 0.0;
  m.C_II = {3 / (2 * Ewh3), 0, 0, L * L * L / (2 * Ewh3) + shear};
  return m;
}

DelaminationModel mmb_model(const MmbSpec& s) {
  positive("mmb.half_span", s.half_span, "m");
  const double L = s.half_span, c = s.lever_arm;
  check(std::isfinite(c) && c >= L / 3, "mmb.lever_arm", c, "m", "[" + num(L / 3) + ", inf) m, at least half_span/3",
        "below L/3 the mode I load (3c - L)/(4L) F would press the arms together");
  positive("mmb.width", s.width, "m");
  positive("mmb.thickness", s.thickness, "m");
  crack_within("mmb.crack_length", s.crack_length, "mmb.half_span", L);
  positive("mmb.E", s.E, "Pa");
  positive("mmb.G_Ic", s.G_Ic, "J/m^2");
  positive("mmb.G_IIc", s.G_IIc, "J/m^2");
  positive("mmb.power", s.power, "");
  if (s.benzeggagh_kenane) positive("mmb.eta", s.eta, "");
  non_negative("mmb.crack_length_correction", s.crack_length_correction, "");
  const double h = s.thickness / 2, Ewh3 = s.E * s.width * h * h * h, chi_h = s.crack_length_correction * h;
  DelaminationModel m;
  m.test = "MMB";
  m.force_meaning = "load on the lever at distance c beyond the mid-span roller, F (N)";
  m.displacement_meaning = "displacement of the lever's load point, (c/L) delta_1 + ((c+L)/L) delta_2 (m)";
  m.width = s.width;
  m.initial_crack_length = s.crack_length;
  m.final_crack_length = L;  // the crack reaches the mid-span roller; the formulas change beyond
  m.G_Ic = s.G_Ic;
  m.G_IIc = s.G_IIc;
  m.power = s.power;
  m.benzeggagh_kenane = s.benzeggagh_kenane;
  m.eta = s.eta;
  // Reeder & Crews (1990): F1 = P_I + P_II/4 and the lower arm's reaction -P_I + P_II/4 give
  // P_I = F (3c - L)/(4L) (DCB loading) and P_II = F2 = F (c + L)/L (ENF loading, span 2L).
  m.k_I = (3 * c - L) / (4 * L);
  m.k_II = (c + L) / L;
  m.C_I = {8 / Ewh3, chi_h, 0, 0};
  // ENF: mid-span deflection per mid-span load (3 a^3 + 2 L^3) / (8 E w h^3).
  m.C_II = {3 / (8 * Ewh3), 0.42 * chi_h, 0, L * L * L / (4 * Ewh3)};
  return m;
}

// ---------------------------------------------------------------------------------------------

const char* branch_name(Branch b) {
  switch (b) {
    case Branch::elastic: return "elastic";
    case Branch::propagation: return "propagation";
    case Branch::snap_back: return "snap_back";
    case Branch::jump: return "jump";
  }
  return "?";
}

DelaminationCurve equilibrium_curve(const DelaminationModel& m, const CurveOptions& o) {
  const double af = resolve_final(m, o);
  const double a0 = m.initial_crack_length;
  DelaminationCurve c = start_curve(m);
  add_elastic(m, o, c);
  auto slope = [&](double a) { return path_slope(m, a); };
  double dissipated = 0, a_prev = a0;
  for (int j = 1; j < o.propagation_points; ++j) {
    const double a = a0 + (af - a0) * j / (o.propagation_points - 1);
    dissipated += fracture_energy(m, a_prev, a, 1);
    a_prev = a;
    c.points.push_back(
        state(m, a, m.critical_force(a), dissipated, slope(a) < 0 ? Branch::snap_back : Branch::propagation));
  }
  // The (first) snap-back: from onset or from a local maximum of the displacement to the point
  // where the path's slope turns positive again, or to the final crack length.
  const auto first = std::find_if(c.points.begin(), c.points.end(),
                                  [](const auto& p) { return p.branch == Branch::snap_back; });
  if (first != c.points.end() || slope(a0) < 0) {
    c.snap_back = true;
    const auto from = first != c.points.end() ? first : c.points.begin() + (o.elastic_points - 1);
    const auto stop = std::find_if(from, c.points.end(), [](const auto& p) { return p.branch == Branch::propagation; });
    c.snap_back_end = stop == c.points.end() ? af : bisect(slope, (stop - 1)->crack_length, stop->crack_length);
  }
  finish(c);
  return c;
}

DelaminationCurve displacement_controlled(const DelaminationModel& m, const CurveOptions& o) {
  DelaminationCurve eq = equilibrium_curve(m, o);
  if (!eq.snap_back) return eq;
  const double af = resolve_final(m, o);
  const double a0 = m.initial_crack_length;
  DelaminationCurve c = start_curve(m);
  c.snap_back = true;
  c.snap_back_end = eq.snap_back_end;
  add_elastic(m, o, c);
  const double step = (af - a0) / (o.propagation_points - 1);
  auto slope = [&](double a) { return path_slope(m, a); };
  double a = a0;          // current crack length
  double excess = 0;      // energy released on earlier jumps beyond the fracture energy
  double dissipated = 0;  // fracture energy so far
  bool at_maximum = slope(a0) < 0;  // the equilibrium displacement would decrease from here
  while (a < af) {
    if (at_maximum) {
      // Jump: the displacement is held while the crack runs, until the equilibrium path comes
      // back up to that displacement, or the crack reaches the end.
      const double held = path_displacement(m, a);
      auto below = [&](double s) { return path_displacement(m, s) - held; };
      double land = af;
      for (double lo = a + 1e-6 * step, s = std::min(af, a + step);; lo = s, s = std::min(af, s + step)) {
        if (below(s) >= 0) {
          land = below(lo) < 0 ? bisect(below, lo, s) : s;
          break;
        }
        if (s >= af) break;
      }
      const DelaminationPoint& start = c.points.back();
      const double work = start.stored_energy + start.dissipated_energy + start.excess_energy;  // W, constant
      const double conjugate = held / m.reported_per_conjugate;
      double a_prev = a;
      for (int j = 1; j < o.jump_points; ++j) {
        const double s = a + (land - a) * j / (o.jump_points - 1);
        dissipated += fracture_energy(m, a_prev, s, 1);
        a_prev = s;
        DelaminationPoint p = state(m, s, conjugate / m.compliance(s), dissipated, Branch::jump);
        p.displacement = held;
        p.excess_energy = work - p.stored_energy - p.dissipated_energy;
        c.points.push_back(p);
      }
      excess = c.points.back().excess_energy;
      a = land;
      at_maximum = false;
      continue;
    }
    // Stable growth to the next grid point, or to the next local maximum of the displacement.
    double next = std::min(af, a + step);
    if (slope(next) < 0) {
      next = bisect(slope, a, next);
      at_maximum = true;
    }
    if (next > a) {
      dissipated += fracture_energy(m, a, next, 1);
      DelaminationPoint p = state(m, next, m.critical_force(next), dissipated, Branch::propagation);
      p.excess_energy = excess;
      c.points.push_back(p);
    }
    a = next;
  }
  finish(c);
  return c;
}

DelaminationCurve dcb_curve(const DcbSpec& spec, const CurveOptions& options) {
  return equilibrium_curve(dcb_model(spec), options);
}
DelaminationCurve els_curve(const ElsSpec& spec, const CurveOptions& options) {
  return equilibrium_curve(els_model(spec), options);
}
DelaminationCurve mmb_curve(const MmbSpec& spec, const CurveOptions& options) {
  return equilibrium_curve(mmb_model(spec), options);
}

MmbLeverState mmb_lever_state(const MmbSpec& spec, double a, double F) {
  const DelaminationModel m = mmb_model(spec);
  check(std::isfinite(a) && a > 0 && a <= spec.half_span, "crack_length", a, "m",
        "(0, " + num(spec.half_span) + "] m, up to mmb.half_span", "crack length out of range");
  const double L = spec.half_span, c = spec.lever_arm;
  MmbLeverState s;
  s.F = F;
  s.F1 = F * c / L;                  // eq. 19
  s.F2 = F * (c + L) / L;            // eq. 20
  s.hinge_reaction = F * (L - c) / (2 * L);
  s.end_reaction = s.F2 / 2;
  s.P_I = m.k_I * F;
  s.P_II = m.k_II * F;
  // Castigliano on U = C_I P_I^2/2 + C_II P_II^2/2 with P_I = F1 - F2/4, P_II = F2:
  // delta_1 = dU/dF1 = C_I P_I, delta_2 = dU/dF2 = -C_I P_I/4 + C_II P_II.
  s.opening = m.C_I.value(a) * s.P_I;
  s.midspan_deflection = -s.opening / 4 + m.C_II.value(a) * s.P_II;
  // Rigid lever through the hinge point (rising delta_1) and the roller (going down delta_2).
  s.load_point_displacement = c / L * s.opening + (c + L) / L * s.midspan_deflection;
  s.velocity_ratio = s.opening != 0 ? s.midspan_deflection / s.opening : std::numeric_limits<double>::infinity();
  return s;
}

Table delamination_table(const DelaminationCurve& curve) {
  Table t({"displacement_m", "force_N", "crack_length_m", "G_I_J_per_m2", "G_II_J_per_m2", "stored_energy_J",
           "dissipated_energy_J", "excess_energy_J", "branch"});
  auto g = [](double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return std::string(buf);
  };
  for (const auto& p : curve.points)
    t.add_row({g(p.displacement), g(p.force), g(p.crack_length), g(p.G_I), g(p.G_II), g(p.stored_energy),
               g(p.dissipated_energy), g(p.excess_energy), branch_name(p.branch)});
  return t;
}

}  // namespace sfrc::post
