#include "sfrc/dem/model/phase_laws.hpp"

#include <algorithm>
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
  if (s.E_mu.has_value() != s.r_mu.has_value())
    b.fail(s.E_mu ? "r_mu" : "E_mu", "the beam parameters come in pairs", "both E_mu and r_mu, or E and nu");
  if (!s.E_mu && !(s.E && s.nu)) b.fail("E_mu", "no elastic parameters", "E_mu and r_mu, or E and nu (with a calibration)");
  return s;
}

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
