#include "sfrc/post/bending_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "sfrc/core/error.hpp"
#include "sfrc/core/units.hpp"
#include "sfrc/io/effective.hpp"
#include "sfrc/io/h5.hpp"
#include "sfrc/io/schema.hpp"
#include "sfrc/post/reference.hpp"
#include "sfrc/post/table.hpp"

namespace fs = std::filesystem;

namespace sfrc::post {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::vector<std::string> kAxes{"x", "y", "z"};

// The series the report reads, with their units (the bending scene's record).
const std::vector<std::pair<std::string, std::string>> kSeries{
    {"time", "s"},         {"deflection", "m"},     {"force", "N"},          {"broken_ratio", "1"},
    {"damaged_ratio", "1"}, {"broken_area", "m^2"}, {"dissipated", "J"},     {"external_work", "J"},
    {"energy_balance_error", "J"}};

double relative(double value, double reference) {
  if (!std::isfinite(value) || !std::isfinite(reference) || reference == 0) return kNaN;
  return (value - reference) / std::abs(reference);
}

std::string metres(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g m", x);
  return buf;
}

// A ratio as a percentage, signed unless `sign` is false ("" for NaN).
std::string percent(double ratio, int decimals = 1, bool sign = true) {
  if (!std::isfinite(ratio)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, sign ? "%+.*f %%" : "%.*f %%", decimals, 100 * ratio + 0.0);  // + 0.0: no "-0"
  return buf;
}

std::string general(double x, int digits = 4) {
  if (!std::isfinite(x)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

int axis_index(const std::string& path, const std::string& attribute, const std::string& name) {
  for (int a = 0; a < 3; ++a)
    if (kAxes[a] == name) return a;
  throw Error(ErrorContext{path, "/bending/@" + attribute, name, "x, y or z"}, "unknown axis");
}

// Two runs of one specimen: the same particles, beam and supports.
bool same_specimen(const BendingRun& a, const BendingRun& b) {
  const BendingSpecimen &s = a.specimen, &t = b.specimen;
  auto close = [](double x, double y) { return std::abs(x - y) <= 1e-9 * std::max(std::abs(x), std::abs(y)); };
  return a.particle_count == b.particle_count && s.length_axis == t.length_axis && s.load_axis == t.load_axis &&
         s.symmetry == t.symmetry && close(s.length, t.length) && close(s.width, t.width) &&
         close(s.thickness, t.thickness) && close(s.span, t.span);
}

Table curve_table(const BendingSeries& s) {
  Table t({"deflection_m", "force_N", "broken_ratio", "damaged_ratio", "dissipated_J"});
  for (std::size_t i = 0; i < s.time.size(); ++i)
    t.add_row({csv_number(s.deflection[i]), csv_number(s.force[i]), csv_number(s.broken_ratio[i]),
               csv_number(s.damaged_ratio[i]), csv_number(s.dissipated[i])});
  return t;
}

// A run's beam theory with one effective input's moduli, and the DEM's difference to it.
struct EffectiveSlope {
  BeamTheory beam;
  double error = kNaN;  // (k DEM - k Timoshenko) / k Timoshenko
};

// The columns of one effective model in bending.csv, by name, in order.
std::vector<std::pair<std::string, double>> effective_fields(const std::string& label, const EffectiveSlope& e) {
  return {{"E_L_" + label + "_Pa", e.beam.E},
          {"G_LZ_" + label + "_Pa", e.beam.G},
          {"slope_euler_bernoulli_" + label + "_N_per_m", e.beam.slope_euler_bernoulli},
          {"slope_timoshenko_" + label + "_N_per_m", e.beam.slope_timoshenko},
          {"slope_timoshenko_" + label + "_error", e.error}};
}

std::vector<std::string> csv_header(const std::vector<EffectiveModel>& effective) {
  std::vector<std::string> h{"name", "file", "solver", "predicted_onset_from"};
  for (const auto& [k, v] : figure_fields(BendingFigures{})) h.push_back(k);
  for (const auto& m : effective)
    for (const auto& [k, v] : effective_fields(m.label, EffectiveSlope{})) h.push_back(k);
  return h;
}

// `slopes`: one per effective model (empty: blank cells, the paper's row).
std::vector<std::string> csv_row(const std::string& name, const std::string& file, const std::string& solver,
                                 const std::string& from, const BendingFigures& f,
                                 const std::vector<EffectiveModel>& effective,
                                 const std::vector<EffectiveSlope>& slopes) {
  std::vector<std::string> row{name, file, solver, from};
  for (const auto& [k, v] : figure_fields(f)) row.push_back(csv_number(v));
  for (std::size_t m = 0; m < effective.size(); ++m)
    for (const auto& [k, v] : effective_fields(effective[m].label, m < slopes.size() ? slopes[m] : EffectiveSlope{}))
      row.push_back(csv_number(v));
  return row;
}

// The table for people (terminal and bending.md).
Table people_table(const std::vector<EffectiveModel>& effective) {
  std::vector<std::string> h{"run", "solver", "k DEM (N/mm)", "k Timoshenko (N/mm)", "k vs Timoshenko", "k vs E-B"};
  for (const auto& m : effective) {
    h.push_back("k " + m.label + " (N/mm)");
    h.push_back("k vs " + m.label);
  }
  for (const char* c : {"onset d (mm)", "onset F (N)", "predicted d (mm)", "predicted F (N)", "predicted by",
                        "onset d", "peak F (N)", "at d (mm)", "final d (mm)", "broken", "damaged",
                        "D / A_broken (J/m^2)", "vs G_c", "balance / W"})
    h.emplace_back(c);
  return Table(h);
}

// `slopes`: one per effective model (empty: blank cells, the paper's row).
std::vector<std::string> people_row(const std::string& name, const std::string& solver, const std::string& from,
                                    const BendingFigures& f, std::size_t effective_models,
                                    const std::vector<EffectiveSlope>& slopes) {
  std::vector<std::string> row{name,
                               solver,
                               general(1e-3 * f.fit.slope),
                               general(1e-3 * f.slope_timoshenko),
                               percent(f.slope_timoshenko_error),
                               percent(f.slope_euler_bernoulli_error)};
  for (std::size_t m = 0; m < effective_models; ++m) {
    const EffectiveSlope e = m < slopes.size() ? slopes[m] : EffectiveSlope{};
    row.push_back(general(1e-3 * e.beam.slope_timoshenko));
    row.push_back(percent(e.error));
  }
  const std::vector<std::string> rest{
          fixed(1e3 * f.onset_deflection, 4),
          general(f.onset_force),
          fixed(1e3 * f.predicted_onset_deflection, 4),
          general(f.predicted_onset_force),
          from,
          percent(f.onset_deflection_error),
          general(f.peak_force),
          fixed(1e3 * f.peak_deflection, 4),
          fixed(1e3 * f.final_deflection, 4),
          percent(f.final_broken_ratio, 2, false),
          percent(f.final_damaged_ratio, 2, false),
          general(f.energy_per_broken_area),
          general(f.energy_ratio, 3),
          general(f.energy_balance, 2)};
  row.insert(row.end(), rest.begin(), rest.end());
  return row;
}

// The paper's row in the columns whose meaning its text gives (bending.md says which).
BendingFigures paper_figures(const ReferenceTable& t, const std::string& row) {
  auto get = [&](const char* q) {
    const ReferenceValue* v = t.find(row, q);
    return v ? v->value : kNaN;
  };
  BendingFigures f;
  f.fit.slope = get("linear_limit_force") / get("linear_limit_deflection");  // secant to the end of the linear part
  f.onset_deflection = get("damage_onset_deflection");
  f.peak_force = std::isfinite(get("rise_force")) ? get("rise_force") : get("saturation_force");
  f.peak_deflection = std::isfinite(get("rise_force")) ? kNaN : get("saturation_deflection");
  f.final_deflection = get("final_deflection");
  f.final_broken_ratio = get("final_broken_ratio");
  f.G_c = std::min(get("G_Ic"), get("G_IIc"));
  return f;
}

// The paper's points on the plot: (deflection, value, label) where the text gives both, a level
// where it gives no deflection.
Json paper_points(const ReferenceTable& t, const std::string& row) {
  auto get = [&](const char* q) {
    const ReferenceValue* v = t.find(row, q);
    return v ? v->value : kNaN;
  };
  Json force = Json::array(), force_levels = Json::array(), ratio = Json::array(), ratio_levels = Json::array();
  auto point = [](Json& list, double d, double y, const std::string& label) {
    if (!std::isfinite(d) || !std::isfinite(y)) return;
    Json p = Json::object();
    p["d"] = d;
    p["y"] = y;
    p["label"] = label;
    list.push_back(p);
  };
  auto level = [](Json& list, double y, const std::string& label) {
    if (!std::isfinite(y)) return;
    Json p = Json::object();
    p["y"] = y;
    p["label"] = label;
    list.push_back(p);
  };
  point(force, get("linear_limit_deflection"), get("linear_limit_force"), "end of the linear part");
  point(force, get("slope_change_deflection"), get("slope_change_force"), "change of slope");
  point(force, get("saturation_deflection"), get("saturation_force"), "saturation");
  level(force_levels, get("rise_force"), "rises to " + general(get("rise_force"), 5) + " N");
  point(ratio, get("damage_onset_deflection"), 0.0, "damage appears");
  point(ratio, get("final_deflection"), get("final_broken_ratio"),
        percent(get("final_broken_ratio"), 3, false) + " broken");
  level(ratio_levels, get("midplane_broken_ratio"),
        percent(get("midplane_broken_ratio"), 2, false) + " broken, mid-plane reached");
  Json j = Json::object();
  j["label"] = "paper (" + row + ")";
  j["force"] = force;
  j["force_levels"] = force_levels;
  j["ratio"] = ratio;
  j["ratio_levels"] = ratio_levels;
  return j;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

BendingRun read_bending_run(const std::string& path) {
  const io::File f = io::open_kind(path, "run");
  BendingRun run;
  run.file = path;
  if (!f.exists("bending"))
    throw Error(ErrorContext{path, "/bending", "", "a run of sfrc-dem's bending scene"},
                "missing group: this run is not a three-point bending test (the group holds the specimen's "
                "attributes)");
  const io::Group g = f.group("bending");
  auto required = [&](const char* name) {
    if (!g.has_attribute(name))
      throw Error(ErrorContext{path, std::string("/bending/@") + name, "", "a number in SI units"},
                  "missing attribute");
    return g.attribute_number(name);
  };
  auto optional = [&](const char* name) { return g.has_attribute(name) ? g.attribute_number(name) : kNaN; };
  auto axis = [&](const char* name) {
    if (!g.has_attribute(name))
      throw Error(ErrorContext{path, std::string("/bending/@") + name, "", "x, y or z"}, "missing attribute");
    return axis_index(path, name, g.attribute_string(name));
  };
  BendingSpecimen& s = run.specimen;
  s.length_axis = axis("length_axis");
  s.load_axis = axis("load_axis");
  if (s.load_axis == s.length_axis)
    throw Error(ErrorContext{path, "/bending/@load_axis", kAxes[s.load_axis], "an axis other than @length_axis"},
                "the load and the beam lie along the same axis");
  s.symmetry = required("symmetry") != 0;
  s.length = required("length");
  s.width = required("width");
  s.thickness = required("thickness");
  s.span = required("span");
  s.displacement = required("displacement");
  s.EI = required("EI");
  s.GA = required("GA");
  s.slope_euler_bernoulli = required("slope_euler_bernoulli");
  s.slope_timoshenko = required("slope_timoshenko");
  s.G_Ic = optional("G_Ic");
  s.G_IIc = optional("G_IIc");
  s.links = g.has_attribute("links") ? g.attribute_number("links") : 0.0;
  s.link_area = optional("link_area");
  s.onset_deflection = optional("onset_deflection");
  s.onset_force = optional("onset_force");
  if (f.has_attribute("solver")) run.solver = f.attribute_string("solver");
  if (f.has_attribute("particle_count")) run.particle_count = f.attribute_number("particle_count");
  std::vector<std::vector<double>*> into{&run.series.time,          &run.series.deflection,   &run.series.force,
                                         &run.series.broken_ratio,  &run.series.damaged_ratio, &run.series.broken_area,
                                         &run.series.dissipated,    &run.series.external_work,
                                         &run.series.energy_balance_error};
  read_run_series(f, path, kSeries, into, "bending");
  if (run.series.time.size() < 2)
    throw Error(ErrorContext{path, "/series/time", std::to_string(run.series.time.size()) + " records", "2 or more"},
                "too few records for a force/deflection curve");
  return run;
}

ElasticFit elastic_slope(const BendingSeries& s, double skip) {
  const std::size_t n = s.deflection.size();
  std::size_t end = 0;  // records [0, end) are undamaged
  while (end < n && !(s.damaged_ratio[end] > 0)) ++end;
  ElasticFit fit;
  if (end == 0) return fit;
  const double d0 = s.deflection[0], from = d0 + skip * (s.deflection[end - 1] - d0);
  double sd = 0, sF = 0, sdd = 0, sdF = 0;
  std::size_t last = 0;
  for (std::size_t i = 0; i < end; ++i) {
    const double d = s.deflection[i], F = s.force[i];
    if (d < from || !std::isfinite(d) || !std::isfinite(F)) continue;
    sd += d;
    sF += F;
    sdd += d * d;
    sdF += d * F;
    ++fit.points;
    last = i;
  }
  if (fit.points == 1) {
    if (s.deflection[last] == 0) {
      fit.points = 0;
      return fit;
    }
    fit.slope = s.force[last] / s.deflection[last];
    fit.intercept = 0;
    return fit;
  }
  if (fit.points < 2) return fit;
  const double m = fit.points, det = m * sdd - sd * sd;
  if (!(det > 0)) return fit;
  fit.slope = (m * sdF - sd * sF) / det;
  fit.intercept = (sF - fit.slope * sd) / m;
  return fit;
}

BendingFigures bending_figures(const BendingRun& run) {
  const BendingSeries& s = run.series;
  const BendingSpecimen& b = run.specimen;
  const std::size_t n = s.time.size(), last = n - 1;
  BendingFigures f;
  f.fit = elastic_slope(s);
  auto slope = [](double k) { return k > 0 ? k : kNaN; };  // 0: the scene had no moduli
  f.slope_timoshenko = slope(b.slope_timoshenko);
  f.slope_euler_bernoulli = slope(b.slope_euler_bernoulli);
  f.slope_timoshenko_error = relative(f.fit.slope, f.slope_timoshenko);
  f.slope_euler_bernoulli_error = relative(f.fit.slope, f.slope_euler_bernoulli);
  for (std::size_t i = 0; i < n; ++i)
    if (s.damaged_ratio[i] > 0) {
      f.onset_deflection = s.deflection[i];
      f.onset_force = s.force[i];
      break;
    }
  set_predicted_onset(f, b.onset_deflection, b.onset_force);
  const auto peak = static_cast<std::size_t>(std::max_element(s.force.begin(), s.force.end()) - s.force.begin());
  f.peak_force = s.force[peak];
  f.peak_deflection = s.deflection[peak];
  f.final_deflection = s.deflection[last];
  f.final_broken_ratio = s.broken_ratio[last];
  f.final_damaged_ratio = s.damaged_ratio[last];
  f.dissipated = s.dissipated[last];
  f.broken_area = s.broken_area[last];
  f.energy_per_broken_area = f.broken_area > 0 ? f.dissipated / f.broken_area : kNaN;
  f.G_c = std::min(b.G_Ic, b.G_IIc);  // NaN without links
  f.energy_ratio = f.G_c > 0 ? f.energy_per_broken_area / f.G_c : kNaN;
  f.external_work = s.external_work[last];
  f.energy_balance = f.external_work != 0 ? std::abs(s.energy_balance_error[last]) / std::abs(f.external_work) : kNaN;
  return f;
}

void set_predicted_onset(BendingFigures& f, double deflection, double force) {
  f.predicted_onset_deflection = deflection;
  f.predicted_onset_force = force;
  f.onset_deflection_error = relative(f.onset_deflection, deflection);
}

double beam_slope(double span, double EI, double GA, bool symmetry) {
  // The formula of libs/dem/src/scenes/bending.cpp, `bending_slope` (the run's /bending@slope_*),
  // written again here: sfrc-post does not depend on the DEM.
  constexpr double kShearCorrection = 5.0 / 6.0;  // rectangular section (Timoshenko)
  const double compliance = span * span * span / (48 * EI) + (GA > 0 ? span / (4 * kShearCorrection * GA) : 0.0);
  return (symmetry ? 0.5 : 1.0) / compliance;
}

std::vector<EffectiveModel> read_effective_models(const std::string& path) {
  std::string axis;
  {
    const io::File f = io::open_kind(path, "effective");
    if (f.has_attribute("axis")) axis = f.attribute_string("axis");
  }
  std::vector<EffectiveModel> out;
  for (const auto& e : io::read_effective(path)) {
    const std::string field = "/effective/" + e.model + "/C";
    for (const auto& row : e.C)
      for (double x : row)
        if (!std::isfinite(x))
          throw Error(ErrorContext{path, field, "NaN or infinite entries",
                                   "a complete stiffness (sfrc-fft: load: all)"},
                      "incomplete effective stiffness: the beam theory needs E along the beam and the shear modulus "
                      "of the loaded plane");
    const double smallest = min_eigenvalue(e.C);
    if (!(smallest > 0))
      throw Error(ErrorContext{path, field, "smallest eigenvalue " + general(smallest) + " Pa",
                               "> 0 (a positive definite stiffness)"},
                  "the effective stiffness is not positive definite: no beam theory from it");
    out.push_back({path, e.model, e.model, axis, e.C});
  }
  if (out.empty())
    throw Error(ErrorContext{path, "/effective", "no model", "one or more /effective/<model>/C"},
                "the effective file holds no model");
  return out;
}

BeamTheory homogeneous_beam(const BendingSpecimen& s, const Mat6& C) {
  const Mat6 S = inverse6(C);
  const int L = s.length_axis, Z = s.load_axis, W = 3 - L - Z;  // W: across the beam
  BeamTheory t;
  t.E = 1 / S[L][L];
  t.G = 1 / S[3 + W][3 + W];  // Voigt 23, 13, 12: the shear of the plane normal to W
  const double b = s.width, h = s.thickness;
  const double EI = t.E * b * h * h * h / 12, GA = t.G * b * h;
  t.slope_euler_bernoulli = beam_slope(s.span, EI, 0.0, s.symmetry);
  t.slope_timoshenko = beam_slope(s.span, EI, GA, s.symmetry);
  return t;
}

std::vector<std::pair<std::string, double>> figure_fields(const BendingFigures& f) {
  return {{"slope_N_per_m", f.fit.slope},
          {"slope_intercept_N", f.fit.intercept},
          {"slope_points", static_cast<double>(f.fit.points)},
          {"slope_timoshenko_N_per_m", f.slope_timoshenko},
          {"slope_timoshenko_error", f.slope_timoshenko_error},
          {"slope_euler_bernoulli_N_per_m", f.slope_euler_bernoulli},
          {"slope_euler_bernoulli_error", f.slope_euler_bernoulli_error},
          {"onset_deflection_m", f.onset_deflection},
          {"onset_force_N", f.onset_force},
          {"predicted_onset_deflection_m", f.predicted_onset_deflection},
          {"predicted_onset_force_N", f.predicted_onset_force},
          {"onset_deflection_error", f.onset_deflection_error},
          {"peak_force_N", f.peak_force},
          {"peak_deflection_m", f.peak_deflection},
          {"final_deflection_m", f.final_deflection},
          {"final_broken_ratio", f.final_broken_ratio},
          {"final_damaged_ratio", f.final_damaged_ratio},
          {"dissipated_J", f.dissipated},
          {"broken_area_m2", f.broken_area},
          {"energy_per_broken_area_J_per_m2", f.energy_per_broken_area},
          {"G_c_J_per_m2", f.G_c},
          {"energy_ratio", f.energy_ratio},
          {"external_work_J", f.external_work},
          {"energy_balance", f.energy_balance}};
}

DebondingMap debonding_map(const std::string& path, int axis, double at, double half_width) {
  const io::File f = io::open_kind(path, "run");
  DebondingMap map;
  map.axis = axis;
  map.at = at;
  for (const char* name : {"model/particles/reference_position", "model/particles/radius"})
    if (!f.exists(name))
      throw Error(ErrorContext{path, std::string("/") + name, "", "the model's particles"},
                  "missing dataset: the debonding map needs the particles' reference positions and radii");
  const auto x = f.read<double>("model/particles/reference_position", {0, 3}, "m");
  const auto r = f.read<double>("model/particles/radius", {x.size() / 3}, "m");
  if (r.empty()) throw Error(ErrorContext{path, "/model/particles/radius", "0 particles", "1 or more"}, "no particles");
  map.lo = std::numeric_limits<double>::infinity();
  map.hi = -map.lo;
  double sum = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    map.lo = std::min(map.lo, x[3 * i + axis] - r[i]);
    map.hi = std::max(map.hi, x[3 * i + axis] + r[i]);
    sum += r[i];
  }
  if (!(at >= map.lo && at <= map.hi))
    throw Error(ErrorContext{path, "cut.at", metres(at),
                             "[" + metres(map.lo) + ", " + metres(map.hi) + "]: the specimen along " + kAxes[axis]},
                "the cut plane lies outside the specimen");
  map.half_width = half_width > 0 ? half_width : 2 * sum / static_cast<double>(r.size());
  // The interface links: the bond set whose law is "interface".
  std::string set;
  if (f.exists("state/bond_sets"))
    for (const auto& k : f.group("state/bond_sets").children()) {
      const io::Group g = f.group("state/bond_sets/" + k);
      if (g.has_attribute("law") && g.attribute_string("law") == "interface") set = "state/bond_sets/" + k;
    }
  if (set.empty()) return map;
  const auto pairs = f.read<std::uint32_t>(set + "/pairs", {0, 2});
  const auto damage = f.read<double>(set + "/damage", {pairs.size() / 2});
  map.links = damage.size();
  const int u = axis == 0 ? 1 : 0, v = axis == 2 ? 1 : 2;
  for (std::size_t b = 0; b < map.links; ++b) {
    const std::uint32_t i = pairs[2 * b], j = pairs[2 * b + 1];
    if (i >= r.size() || j >= r.size())
      throw Error(ErrorContext{path, "/" + set + "/pairs", std::to_string(std::max(i, j)),
                               "< " + std::to_string(r.size()) + " (the particles)"},
                  "a link names a particle that does not exist");
    auto mid = [&](int a) { return 0.5 * (x[3 * i + a] + x[3 * j + a]); };
    if (std::abs(mid(axis) - at) <= map.half_width) map.points.push_back({mid(u), mid(v), damage[b]});
  }
  return map;
}

void read_bending_keys(const Config& c, ReportSpec& s) {
  s.reference_row = c.string("reference_row", "");
  if (!s.reference_row.empty() && s.reference.empty())
    c.fail("reference_row", "a reference row needs a reference table", "with reference: (e.g. paper-bending)");
  if (const auto cut = c.optional_section("cut")) {
    const std::string axis = cut->choice("axis", kAxes);
    s.cut_axis = static_cast<int>(std::find(kAxes.begin(), kAxes.end(), axis) - kAxes.begin());
    s.cut_at = cut->quantity("at", dim::length, Range::any());
  }
  s.title = c.string("title", "");
}

ReportResult bending_report(const ReportSpec& spec, const std::vector<std::string>& inputs, const std::string& folder) {
  ReportResult r;
  if (!spec.members.empty() && spec.members.size() != inputs.size())
    throw Error(ErrorContext{"", "members", std::to_string(spec.members.size()),
                             "one member per input (" + std::to_string(inputs.size()) + ")"},
                "the members do not match the inputs");
  std::optional<ReferenceTable> reference;
  std::string row = spec.reference_row;
  if (!spec.reference.empty()) {
    reference = load_reference_table(spec.reference, spec.base_dir);
    std::string rows;
    for (const auto& [name, values] : reference->rows) rows += (rows.empty() ? "" : ", ") + name;
    if (row.empty() && reference->rows.size() == 1) row = reference->rows.front().first;
    const bool found = std::any_of(reference->rows.begin(), reference->rows.end(),
                                   [&](const auto& kv) { return kv.first == row; });
    if (!found)
      throw Error(ErrorContext{reference->path, "reference_row", row, rows},
                  row.empty() ? "which row of the reference table? (reference_row)"
                              : "no such row in the reference table");
  }
  // The runs (rows) and the effective inputs (columns), each named among its own kind.
  std::vector<std::string> run_inputs, effective_inputs;
  ReportSpec run_spec = spec, effective_spec = spec;
  run_spec.members.clear();
  effective_spec.members.clear();
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const std::string kind = io::file_kind(inputs[i]);
    if (kind != "run" && kind != "effective")
      throw Error(ErrorContext{inputs[i], "@kind", kind, "run, effective"},
                  "wrong kind of file: this input must be a 'run' file (a bending run) or an 'effective' file (the "
                  "homogenised moduli for the runs' beam theory)");
    const bool effective = kind == "effective";
    (effective ? effective_inputs : run_inputs).push_back(inputs[i]);
    if (!spec.members.empty()) (effective ? effective_spec : run_spec).members.push_back(spec.members[i]);
  }
  if (run_inputs.empty())
    throw Error(ErrorContext{"", "inputs", std::to_string(inputs.size()) + " effective files",
                             "one or more run files of the bending scene"},
                "no bending run to report on (effective files only give the runs their beam theory)");
  const std::vector<std::string> names = run_names(run_spec, run_inputs);
  std::vector<EffectiveModel> effective;
  {
    const std::vector<std::string> effective_names = run_names(effective_spec, effective_inputs);
    std::vector<std::size_t> from_input;
    std::map<std::string, int> holders;
    for (std::size_t k = 0; k < effective_inputs.size(); ++k)
      for (auto& m : read_effective_models(effective_inputs[k])) {
        ++holders[m.model];
        effective.push_back(std::move(m));
        from_input.push_back(k);
      }
    for (std::size_t m = 0; m < effective.size(); ++m)
      if (holders[effective[m].model] > 1)
        effective[m].label = effective_names[from_input[m]] + ":" + effective[m].model;
  }
  std::vector<BendingRun> runs;
  for (const auto& path : run_inputs) runs.push_back(read_bending_run(path));
  std::vector<BendingFigures> figures;
  std::vector<std::string> from(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    figures.push_back(bending_figures(runs[i]));
    if (std::isfinite(runs[i].specimen.onset_deflection)) {
      from[i] = names[i];
      continue;
    }
    // A linear-static run of the same specimen supplies the elastic prediction.
    for (std::size_t j = 0; j < runs.size(); ++j)
      if (j != i && runs[j].solver == "linear-static" && std::isfinite(runs[j].specimen.onset_deflection) &&
          same_specimen(runs[i], runs[j])) {
        set_predicted_onset(figures[i], runs[j].specimen.onset_deflection, runs[j].specimen.onset_force);
        from[i] = names[j];
        break;
      }
  }
  Table csv(csv_header(effective)), people = people_table(effective);
  Json plot_runs = Json::array(), maps = Json::array();
  std::set<std::pair<std::string, int>> axis_warned;  // (effective file, run's length axis)
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string& name = names[i];
    const BendingFigures& f = figures[i];
    const BendingSpecimen& b = runs[i].specimen;
    std::vector<EffectiveSlope> slopes;
    for (const auto& m : effective) {
      EffectiveSlope e;
      e.beam = homogeneous_beam(b, m.C);
      e.error = relative(f.fit.slope, e.beam.slope_timoshenko);
      slopes.push_back(e);
      if (!m.axis.empty() && m.axis != kAxes[b.length_axis] && axis_warned.insert({m.file, b.length_axis}).second)
        r.warnings.push_back(m.file + ": its fibres lie along " + m.axis + " (@axis), the beam of " + name +
                             " along " + kAxes[b.length_axis] +
                             ": E_L is the modulus across the fibres (sfrc-meanfield axis: " + kAxes[b.length_axis] +
                             " puts them along the beam)");
    }
    write_report_file(folder, name + "-curve.csv", curve_table(runs[i].series).csv(), r);
    csv.add_row(csv_row(name, run_inputs[i], runs[i].solver, from[i], f, effective, slopes));
    people.add_row(people_row(name, runs[i].solver, from[i], f, effective.size(), slopes));
    Json j = Json::object();
    j["file"] = run_inputs[i];
    j["solver"] = runs[i].solver;
    j["predicted_onset_from"] = from[i];
    for (const auto& [k, v] : figure_fields(f)) j[k] = v;
    for (std::size_t m = 0; m < effective.size(); ++m) {
      Json e = Json::object();
      e["E_L_Pa"] = slopes[m].beam.E;
      e["G_LZ_Pa"] = slopes[m].beam.G;
      e["slope_euler_bernoulli_N_per_m"] = slopes[m].beam.slope_euler_bernoulli;
      e["slope_timoshenko_N_per_m"] = slopes[m].beam.slope_timoshenko;
      e["slope_timoshenko_error"] = slopes[m].error;
      j["effective"][effective[m].label] = e;
    }
    if (!std::isfinite(f.fit.slope))
      r.warnings.push_back(name + ": no undamaged record past the first 20 % of the elastic range (damage from " +
                           general(1e3 * f.onset_deflection) + " mm): no elastic slope");
    // The Timoshenko line up to the onset (predicted, else measured, else the whole run), never
    // past the run's largest deflection; the effective inputs' lines up to that deflection.
    double largest = 0;
    for (double d : runs[i].series.deflection)
      if (std::isfinite(d)) largest = std::max(largest, d);
    const double onset = std::isfinite(f.predicted_onset_deflection) ? f.predicted_onset_deflection
                         : std::isfinite(f.onset_deflection)          ? f.onset_deflection
                                                                      : largest;
    Json p = Json::object();
    p["name"] = name;
    p["curve"] = name + "-curve.csv";
    p["slope_timoshenko"] = f.slope_timoshenko;
    p["line_end"] = std::min(onset, largest);
    p["largest_deflection"] = largest;
    Json lines = Json::array();
    for (std::size_t m = 0; m < effective.size(); ++m) {
      Json l = Json::object();
      l["label"] = effective[m].label;
      l["slope"] = slopes[m].beam.slope_timoshenko;
      lines.push_back(l);
    }
    p["effective"] = lines;
    plot_runs.push_back(p);
    if (spec.cut_axis >= 0) {
      DebondingMap map;
      try {
        map = debonding_map(run_inputs[i], spec.cut_axis, spec.cut_at);
      } catch (const Error& e) {
        throw e.with_file(run_inputs[i]);
      }
      if (map.links == 0) {
        r.warnings.push_back(name + ": no interface links in the file: no debonding map");
      } else {
        Table t({"u_m", "v_m", "damage"});
        for (const auto& q : map.points) t.add_row({csv_number(q.u), csv_number(q.v), csv_number(q.damage)});
        write_report_file(folder, name + "-map.csv", t.csv(), r);
        const int a = spec.cut_axis, u = a == 0 ? 1 : 0, v = a == 2 ? 1 : 2;
        Json m = Json::object();
        m["name"] = name;
        m["csv"] = name + "-map.csv";
        m["png"] = name + "-map.png";
        m["u_label"] = kAxes[u] + " (mm)";
        m["v_label"] = kAxes[v] + " (mm)";
        m["title"] = name + ": " + std::to_string(map.points.size()) + " links within " +
                     general(1e3 * map.half_width, 3) + " mm of " + kAxes[a] + " = " + general(1e3 * map.at, 4) + " mm";
        maps.push_back(m);
        j["map_links"] = static_cast<double>(map.points.size());
        j["map_half_width_m"] = map.half_width;
      }
    }
    r.summary["runs"][name] = j;
  }
  for (const auto& m : effective) {
    Json e = Json::object();
    e["file"] = m.file;
    e["model"] = m.model;
    e["axis"] = m.axis;
    r.summary["effective"][m.label] = e;
  }
  std::string md = "# Three-point bending with fibre/matrix debonding\n\n";
  Json plot_reference;
  if (reference) {
    const BendingFigures p = paper_figures(*reference, row);
    const std::string label = "paper:" + row;
    csv.add_row(csv_row(label, reference->path, "", "", p, effective, {}));
    people.add_row(people_row(label, "", "", p, effective.size(), {}));
    plot_reference = paper_points(*reference, row);
    Json values = Json::object();
    for (const auto& [name, list] : reference->rows)
      if (name == row)
        for (const auto& [q, v] : list) values[q] = v.value;
    r.summary["reference"]["table"] = reference->path;
    r.summary["reference"]["row"] = row;
    r.summary["reference"]["values"] = values;
  }
  write_report_file(folder, "bending.csv", csv.csv(), r);
  md += people.markdown() +
        "\nk DEM: least-squares line F = a + k d over the records before the first damaged link, leaving out the "
        "first 20 % of that range (a two-record static run: F / d); against beam theory of the section "
        "(/bending@slope_timoshenko, slope_euler_bernoulli; blank when the scene had no moduli). onset: the first "
        "record with a damaged link; predicted: the elastic prediction of a linear-static run of the same specimen "
        "(/bending@onset_deflection, of the run named under \"predicted by\"). broken, damaged: shares of the "
        "interface links at the end. D / A_broken: dissipated energy over the broken links' area at the end, vs G_c "
        "= min(G_Ic, G_IIc) as a ratio (> 1: damaged links that have not broken hold the rest). balance / W: "
        "|energy balance error| over the external work at the end. Columns: bending.csv (SI units).\n";
  if (!effective.empty()) {
    md += "\nk <model>: Timoshenko beam theory of each run's beam (section, span, symmetry of /bending) made of the "
          "homogenised material of an effective input: E = E_L = 1 / S_LL along the run's length axis, G = G_LZ = 1 / "
          "S of the shear in the plane of the length and load axes (S = C^-1, /effective/<model>/C); k vs <model>: "
          "the DEM's slope against it. The models:\n\n";
    for (const auto& m : effective)
      md += "- " + m.label + ": " + m.file + (m.axis.empty() ? "" : " (fibres along " + m.axis + ")") + "\n";
  }
  if (reference) {
    md += "\nPaper (" + reference->source + "), row `" + row +
          "`: k is the secant to the end of its linear part (linear_limit_force / linear_limit_deflection), onset d "
          "where damage appears, peak F the force it rises to (single) or saturates at (multi).\n\nAll values of the "
          "row, SI units:\n\n";
    for (const auto& [name, list] : reference->rows)
      if (name == row)
        for (const auto& [q, v] : list) md += "- " + q + ": " + csv_number(v.value) + "\n";
  }
  write_report_file(folder, "bending.md", md, r);
  r.text = people.text();
  Json args = Json::object();
  args["runs"] = plot_runs;
  args["maps"] = maps;
  args["reference"] = plot_reference;
  args["title"] = spec.title;
  add_plot(folder, "bending", args, "bending.png", r);
  for (const auto& m : maps.items())
    if (fs::exists(fs::path(folder) / m.find("png")->string())) r.files.push_back(m.find("png")->string());
  return r;
}

}  // namespace sfrc::post
