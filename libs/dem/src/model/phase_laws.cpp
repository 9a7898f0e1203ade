#include "sfrc/dem/model/phase_laws.hpp"

#include <algorithm>
#include <functional>
#include <optional>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "sfrc/core/error.hpp"
#include "sfrc/core/materials.hpp"
#include "sfrc/core/paths.hpp"
#include "sfrc/io/schema.hpp"

namespace sfrc::dem {
namespace {
double polynomial(const std::vector<double>& c, double x) {
  double s = 0;
  for (std::size_t k = c.size(); k-- > 0;) s = s * x + c[k];
  return s;
}
}  // namespace

namespace {
constexpr std::int64_t kLargestFitDegree = 8;  // sfrc-calibrate's `degree` range

// sum_pq c[p][q] x^p y^q, c of (dx + 1) x (dy + 1)
double polynomial_2d(const std::vector<double>& c, int dx, int dy, double x, double y) {
  double s = 0;
  for (int p = dx; p >= 0; --p) {
    double row = 0;
    for (int q = dy; q >= 0; --q) row = row * y + c[static_cast<std::size_t>(p * (dy + 1) + q)];
    s = s * x + row;
  }
  return s;
}

// x in [lo, hi] with f(x) = target for f monotone on it (bisection); nullopt when target is not
// between f(lo) and f(hi).
std::optional<double> solve_monotone(const std::function<double(double)>& f, double lo, double hi, double target) {
  double flo = f(lo) - target, fhi = f(hi) - target;
  if (flo == 0) return lo;
  if (fhi == 0) return hi;
  if ((flo > 0) == (fhi > 0)) return std::nullopt;
  for (int it = 0; it < 200 && hi - lo > 1e-14 * std::max(1.0, std::fabs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi), fm = f(mid) - target;
    if ((fm > 0) == (flo > 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}
}  // namespace

double CalibrationTable::VolumetricGrid::nu_at(double r, double bv) const {
  return polynomial_2d(N, degree_r, degree_b, r, bv);
}
double CalibrationTable::VolumetricGrid::stiffness_ratio(double r, double bv) const {
  return r * r * polynomial_2d(T, degree_r, degree_b, r, bv);
}

double CalibrationTable::r_of_nu(double nu) const { return polynomial(P, nu); }
double CalibrationTable::stiffness_ratio(double r) const { return r * r * polynomial(S, r); }

CalibrationTable read_calibration(const std::string& path) {
  const io::File f = io::open_kind(path, "calibration");
  const io::Group g = f.group("calibration");
  CalibrationTable t;
  io::Shape shape;
  t.r_mu = g.read<double>("r_mu", {0}, "1", &shape);
  const std::size_t k = shape[0];
  t.nu_M = g.read<double>("nu_M", {k}, "1");
  t.E_M_over_E_mu = g.read<double>("E_M_over_E_mu", {k}, "1");
  t.P = g.read<double>("P", {0}, "1");
  t.S = g.read<double>("S", {0}, "1");
  t.nu_mu = g.attribute_number("nu_mu");
  t.nu_min = g.attribute_number("nu_min");
  t.nu_max = g.attribute_number("nu_max");
  t.r_min = g.attribute_number("r_min");
  t.r_max = g.attribute_number("r_max");
  t.fit_error_r = g.attribute_number("fit_error_r");
  t.fit_error_E = g.attribute_number("fit_error_E");
  t.source = path;
  if (k < 2 || t.P.empty() || t.S.empty() || !(t.nu_max >= t.nu_min))
    throw Error(ErrorContext{path, "/calibration", std::to_string(k) + " points", "2 or more points and fitted P, S"},
                "incomplete calibration");
  if (g.exists("volumetric")) {
    const io::Group v = g.group("volumetric");
    CalibrationTable::VolumetricGrid grid;
    grid.b = v.read<double>("b", {0}, "1", &shape);
    const std::size_t nb = shape[0];
    grid.nu_M = v.read<double>("nu_M", {k, nb}, "1");
    grid.E_M_over_E_mu = v.read<double>("E_M_over_E_mu", {k, nb}, "1");
    grid.degree_r = static_cast<int>(v.attribute_integer("degree_r", 0, kLargestFitDegree));
    grid.degree_b = static_cast<int>(v.attribute_integer("degree_b", 0, kLargestFitDegree));
    const std::size_t coefficients = static_cast<std::size_t>((grid.degree_r + 1) * (grid.degree_b + 1));
    grid.N = v.read<double>("N", {static_cast<std::size_t>(grid.degree_r + 1), static_cast<std::size_t>(grid.degree_b + 1)}, "1");
    grid.T = v.read<double>("T", {static_cast<std::size_t>(grid.degree_r + 1), static_cast<std::size_t>(grid.degree_b + 1)}, "1");
    grid.fit_error_nu = v.attribute_number("fit_error_nu");
    grid.fit_error_E = v.attribute_number("fit_error_E");
    grid.nu_min = v.attribute_number("nu_min");
    grid.nu_max = v.attribute_number("nu_max");
    if (nb < 2 || grid.N.size() != coefficients || !std::is_sorted(grid.b.begin(), grid.b.end()))
      throw Error(ErrorContext{path, "/calibration/volumetric", std::to_string(nb) + " values of b",
                               "2 or more ascending values and fitted N, T"},
                  "incomplete calibration over b");
    t.volumetric = std::move(grid);
  }
  return t;
}

PhaseSpec read_phase(const Config& c, const std::string& key) {
  PhaseSpec s;
  s.field = c.field(key);
  s.name = key;
  if (!c.has(key)) c.fail(key, "missing phase: give {E_mu: ..., r_mu: ...}, {E: ..., nu: ...} or a material file name");
  if (!c.is_map(key)) {
    const Material m = read_material(c, key);
    s.name = m.name;
    s.E = m.elastic.E;
    s.nu = m.elastic.nu;
    s.density = m.density;
    return s;
  }
  const Config b = c.section(key);
  if (b.has("file")) {
    const Material m = read_material(c, key);  // file plus E, nu overrides
    s.name = m.name;
    s.E = m.elastic.E;
    s.nu = m.elastic.nu;
    s.density = m.density;
  }
  s.name = b.string("name", s.name);
  if (b.has("E_mu")) s.E_mu = b.quantity("E_mu", dim::pressure, Range::positive());
  if (b.has("r_mu")) s.r_mu = b.number("r_mu", Range::open_closed(0.0, 1.0));
  if (b.has("E") && !b.has("file")) s.E = b.quantity("E", dim::pressure, Range::positive());
  if (b.has("nu") && !b.has("file")) s.nu = b.number("nu", Range::open(-1.0, 0.5));
  s.nu_mu = b.number("nu_mu", 0.3, Range::open(-1.0, 0.5));
  if (b.has("density")) s.density = b.quantity("density", dim::density, Range::positive());
  if (b.has("strength")) s.strength = b.quantity("strength", dim::pressure, Range::positive());
  if (b.has("volumetric")) s.volumetric = b.number("volumetric", Range::closed(kVolumetricMin, kVolumetricMax));
  b.mark_used("source");
  if (s.E_mu && !s.r_mu) b.fail("r_mu", "the beam parameters come in pairs", "both E_mu and r_mu, or E and nu");
  if (s.r_mu && !s.E_mu && !(s.E && s.nu))
    b.fail("E_mu", "the beam parameters come in pairs",
           "both E_mu and r_mu, E and nu, or E, nu and r_mu (with a calibration over b)");
  if (s.volumetric && !s.E_mu)
    b.fail("volumetric", "b is given with the beam parameters; with E and nu the calibration chooses it",
           "E_mu, r_mu and volumetric, or E and nu (with a calibration over b)");
  if (!s.E_mu && !(s.E && s.nu)) b.fail("E_mu", "no elastic parameters", "E_mu and r_mu, or E and nu (with a calibration)");
  return s;
}

namespace {
// (E, nu) through a calibration over (r_mu, b): see resolve_phase.
void resolve_with_volumetric(const PhaseSpec& s, const CalibrationTable& cal, const std::string& config_file,
                             ResolvedPhase& r) {
  const CalibrationTable::VolumetricGrid& g = *cal.volumetric;
  const double nu = *s.nu, b_min = g.b.front(), b_max = g.b.back();
  auto out_of_region = [&](const std::string& where, double lo, double hi) {
    return Error(ErrorContext{config_file, s.field + ".nu", fmt::format("{}", nu),
                              fmt::format("[{:.4f}, {:.4f}] {}", lo, hi, where)},
                 fmt::format("nu out of the region the calibration {} covers (b in [{}, {}], r_mu in [{}, {}])",
                             cal.source, b_min, b_max, cal.r_min, cal.r_max));
  };
  double radius = 0;
  if (s.r_mu) {
    radius = *s.r_mu;
    if (radius < cal.r_min || radius > cal.r_max)
      throw Error(ErrorContext{config_file, s.field + ".r_mu", fmt::format("{}", radius),
                               fmt::format("[{}, {}] (the calibration's grid)", cal.r_min, cal.r_max)},
                  "r_mu outside the calibrated grid");
  } else {
    // b = 0 where the beams alone reach nu (nu falls with r_mu), else the end of the b = 0 curve
    // nearest to nu, where the term takes over continuously.
    const auto beams_only = [&](double x) { return g.nu_at(x, 0.0); };
    const std::optional<double> on_beams = solve_monotone(beams_only, cal.r_min, cal.r_max, nu);
    if (on_beams) {
      r.law.r = *on_beams;
      r.law.volumetric = 0;
      r.nu_used = nu;
      r.law.E = *s.E / g.stiffness_ratio(r.law.r, 0.0);
      r.fit_error_nu = g.fit_error_nu;
      return;
    }
    radius = std::fabs(beams_only(cal.r_min) - nu) < std::fabs(beams_only(cal.r_max) - nu) ? cal.r_min : cal.r_max;
  }
  const auto at_radius = [&](double bv) { return g.nu_at(radius, bv); };
  const std::optional<double> b = solve_monotone(at_radius, b_min, b_max, nu);
  if (!b) {
    const double lo = std::min(at_radius(b_min), at_radius(b_max)), hi = std::max(at_radius(b_min), at_radius(b_max));
    throw out_of_region(fmt::format("at r_mu = {}", radius), lo, hi);
  }
  r.law.r = radius;
  r.law.volumetric = *b;
  r.nu_used = nu;
  r.law.E = *s.E / g.stiffness_ratio(radius, *b);
  r.fit_error_nu = g.fit_error_nu;
}
}  // namespace

ResolvedPhase resolve_phase(const PhaseSpec& s, const CalibrationTable* cal, const std::string& config_file) {
  ResolvedPhase r;
  r.name = s.name;
  r.density = s.density;
  r.law.nu = s.nu_mu;
  r.law.strength = s.strength;
  r.law.volumetric = s.volumetric.value_or(0.0);
  if (s.E_mu) {
    r.law.E = *s.E_mu;
    r.law.r = *s.r_mu;
    return r;
  }
  if (!cal)
    throw Error(ErrorContext{config_file, s.field, fmt::format("E = {:.4g} GPa, nu = {}", *s.E / 1e9, *s.nu),
                             "E_mu and r_mu, or a calibration file (sfrc-calibrate) as an input or `calibration:`"},
                "macroscopic parameters need a calibration to become beam parameters (eqs. 5-6)");
  r.calibrated = true;
  r.law.nu = cal->nu_mu;
  r.E_target = *s.E;
  r.nu_target = *s.nu;
  if (cal->volumetric) {
    resolve_with_volumetric(s, *cal, config_file, r);
    return r;
  }
  if (s.r_mu)
    throw Error(ErrorContext{config_file, s.field + ".r_mu", fmt::format("{}", *s.r_mu),
                             "E_mu with r_mu, or a calibration over b (sfrc-calibrate volumetric: [...])"},
                "a calibration without the volumetric term chooses r_mu itself (eq. 5)");
  r.nu_used = std::clamp(*s.nu, cal->nu_min, cal->nu_max);
  if (r.nu_used != r.nu_target)
    r.note = fmt::format("{}: nu = {} is out of the reachable range [{:.4f}, {:.4f}] of the calibration{}; the nearest "
                         "reachable value {:.4f} is used",
                         s.field, r.nu_target, cal->nu_min, cal->nu_max, cal->source.empty() ? "" : " " + cal->source,
                         r.nu_used);
  r.law.r = std::clamp(cal->r_of_nu(r.nu_used), cal->r_min, cal->r_max);
  r.law.E = *s.E / cal->stiffness_ratio(r.law.r);  // eq. 6: E_mu = Q(r_mu) E_M
  return r;
}

std::vector<BeamLaw> bond_kind_laws(const BeamLaw& m, const BeamLaw& f, const std::optional<BeamLaw>& interface) {
  BeamLaw i;
  if (interface) {
    i = *interface;
  } else {
    i.E = 0.5 * (m.E + f.E);  // eq. 7
    i.r = 0.5 * (m.r + f.r);  // eq. 8
    i.nu = 0.5 * (m.nu + f.nu);
    i.strength = std::min(m.strength, f.strength);
    i.volumetric = 0.5 * (m.volumetric + f.volumetric);
  }
  return {m, f, i};
}

}  // namespace sfrc::dem
