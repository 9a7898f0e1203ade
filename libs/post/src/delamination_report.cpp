#include "sfrc/post/delamination_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sfrc/core/error.hpp"
#include "sfrc/core/units.hpp"
#include "sfrc/io/h5.hpp"
#include "sfrc/io/run_schema.hpp"
#include "sfrc/io/schema.hpp"

namespace sfrc::post {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The series a comparison reads (io::run_schema gives their units).
const std::vector<std::string> kSeries{"time", "displacement", "force", "crack_length", "dissipated", "external_work"};

double relative(double value, double reference) {
  if (!std::isfinite(value) || !std::isfinite(reference) || reference == 0) return kNaN;
  return (value - reference) / std::abs(reference);
}

// A curve with strictly increasing displacement, so that it can be read at a displacement.
struct Monotone {
  std::vector<double> d, F, a;
};

// The loading envelope of a DEM record: the records where the displacement reaches a new
// maximum (a displacement-controlled test). On a plateau (e.g. a crack jump at held displacement)
// the last record stands for that displacement: the state after the event.
Monotone envelope(const DelaminationSeries& s) {
  Monotone m;
  for (std::size_t i = 0; i < s.displacement.size(); ++i) {
    const double d = s.displacement[i];
    if (!std::isfinite(d) || (!m.d.empty() && d < m.d.back())) continue;
    if (!m.d.empty() && d == m.d.back()) {
      m.F.back() = s.force[i];
      m.a.back() = s.crack_length[i];
      continue;
    }
    m.d.push_back(d);
    m.F.push_back(s.force[i]);
    m.a.push_back(s.crack_length[i]);
  }
  return m;
}

// y(v) by linear interpolation on increasing x; NaN outside [x.front(), x.back()].
double at(const std::vector<double>& x, const std::vector<double>& y, double v) {
  if (x.empty() || !(v >= x.front() && v <= x.back())) return kNaN;
  const auto j = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), v) - x.begin());
  if (j >= x.size()) return y.back();
  const double t = (v - x[j - 1]) / (x[j] - x[j - 1]);
  return y[j - 1] + t * (y[j] - y[j - 1]);
}

// The displacement at which the crack length first exceeds `level` (linear between records).
double first_exceeding(const std::vector<double>& d, const std::vector<double>& a, double level) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] > level) {
      if (i == 0) return d[0];
      const double t = (level - a[i - 1]) / (a[i] - a[i - 1]);
      return d[i - 1] + t * (d[i] - d[i - 1]);
    }
  return kNaN;
}

// A ratio as a percentage, signed unless `sign` is false ("" for NaN).
std::string percent(double ratio, int decimals = 1, bool sign = true) {
  if (!std::isfinite(ratio)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, sign ? "%+.*f %%" : "%.*f %%", decimals, 100 * ratio + 0.0);  // + 0.0: no "-0"
  return buf;
}

// Axis labels of the plot, in the conventions of DelaminationModel (docs/validation.md,
// "Which length is which").
std::pair<std::string, std::string> axis_labels(const std::string& test) {
  if (test == "DCB") return {"displacement of one arm, Delta (mm)", "load on one arm, P (N)"};
  if (test == "ELS") return {"load-point deflection, Delta (mm)", "end load, P (N)"};
  return {"lever load-point displacement (mm)", "load on the lever, F (N)"};
}

Table curve_table(const DelaminationSeries& s) {
  Table t({"time_s", "displacement_m", "force_N", "crack_length_m", "dissipated_J", "external_work_J"});
  for (std::size_t i = 0; i < s.time.size(); ++i)
    t.add_row({csv_number(s.time[i]), csv_number(s.displacement[i]), csv_number(s.force[i]),
               csv_number(s.crack_length[i]), csv_number(s.dissipated[i]), csv_number(s.external_work[i])});
  return t;
}

std::vector<std::string> error_header() {
  std::vector<std::string> h{"name", "file", "test"};
  for (const auto& [k, v] : error_fields(DelaminationErrors{})) h.push_back(k);
  h.push_back("particles");
  h.push_back("wall_seconds");
  return h;
}

std::vector<std::string> error_row(const std::string& name, const DelaminationRun& run, const DelaminationErrors& e) {
  std::vector<std::string> row{name, run.file, run.specimen.test};
  for (const auto& [k, v] : error_fields(e)) row.push_back(csv_number(v));
  row.push_back(csv_number(run.particles));
  row.push_back(csv_number(run.wall_seconds));
  return row;
}

// The table for people (terminal and errors.md).
Table summary_table() {
  return Table({"run", "test", "peak F DEM (N)", "peak F LEFM (N)", "peak F", "onset d DEM (mm)",
                "onset d LEFM (mm)", "onset d", "growth onset d", "RMS F / F_peak", "RMS a / a0", "n",
                "W vs U + D", "D vs G_c A", "particles", "wall (s)"});
}

std::vector<std::string> summary_row(const std::string& name, const DelaminationRun& run, const DelaminationErrors& e) {
  const std::string& test = run.specimen.test;
  return {name,
          test,
          fixed(e.peak_force, 2),
          fixed(e.reference_peak_force, 2),
          percent(e.peak_force_error),
          fixed(1e3 * e.onset_displacement, 4),
          fixed(1e3 * e.reference_onset_displacement, 4),
          percent(e.onset_displacement_error),
          percent(e.growth_onset_error),
          percent(e.force_rms, 2, false),
          percent(e.crack_length_rms, 2, false),
          std::to_string(e.propagation_points),
          percent(e.energy_balance_error),
          percent(e.fracture_energy_error),
          std::isfinite(run.particles) ? std::to_string(static_cast<long long>(run.particles)) : "",
          std::isfinite(run.wall_seconds) ? fixed(run.wall_seconds, 1) : ""};
}

}  // namespace

// ---------------------------------------------------------------------------------------------

DelaminationRun read_delamination_run(const std::string& path) {
  const io::File f = io::open_kind(path, "run");
  namespace attr = io::run_schema::delamination;
  DelaminationRun run;
  run.file = path;
  if (f.has_attribute("particle_count")) run.particles = static_cast<double>(f.attribute_integer("particle_count", 0, 1e15));
  if (f.has_attribute("wall_seconds")) run.wall_seconds = f.attribute_number("wall_seconds");
  if (!f.exists(attr::group))
    throw Error(ErrorContext{path, "/delamination", "", "a run of sfrc-dem's delamination scene (DCB, ELS or MMB)"},
                "missing group: this run is not a delamination test (the group holds the specimen's attributes)");
  const io::Group g = f.group(attr::group);
  if (!g.has_attribute(attr::test))
    throw Error(ErrorContext{path, "/delamination/@test", "", "DCB, ELS or MMB"}, "missing attribute");
  DelaminationSpecimen& s = run.specimen;
  s.test = g.attribute_string(attr::test);
  if (s.test != "DCB" && s.test != "ELS" && s.test != "MMB")
    throw Error(ErrorContext{path, "/delamination/@test", s.test, "DCB, ELS or MMB"}, "unknown delamination test");
  auto required = [&](const char* name) {
    if (!g.has_attribute(name))
      throw Error(ErrorContext{path, std::string("/delamination/@") + name, "", "a number in SI units"},
                  "missing attribute (the " + s.test + " reference needs it)");
    return g.attribute_number(name);
  };
  auto optional = [&](const char* name, double fallback) {
    return g.has_attribute(name) ? g.attribute_number(name) : fallback;
  };
  s.width = required(attr::width);
  s.thickness = required(attr::thickness);
  s.crack_length = required(attr::crack_length);
  s.E = required(attr::E);
  s.nu = optional(attr::nu, kNaN);  // needed by the isotropic correction only (delamination_model)
  if (s.test == "DCB") {
    s.G_Ic = required(attr::G_Ic);
    s.length = required(attr::length);
  } else if (s.test == "ELS") {
    s.G_IIc = required(attr::G_IIc);
    s.free_length = required(attr::free_length);
    s.shear_modulus = required(attr::shear_modulus);
  } else {
    s.G_Ic = required(attr::G_Ic);
    s.G_IIc = required(attr::G_IIc);
    s.power = required(attr::power);
    const std::string law = g.has_attribute(attr::law) ? g.attribute_string(attr::law) : "power";
    if (law != "power" && law != "benzeggagh-kenane")
      throw Error(ErrorContext{path, "/delamination/@law", law, "power or benzeggagh-kenane"},
                  "unknown mixed-mode law");
    if (law == "benzeggagh-kenane") {
      s.benzeggagh_kenane = true;
      s.eta = required(attr::eta_bk);
    }
    s.half_span = required(attr::half_span);
    s.lever_arm = required(attr::lever_arm);
  }
  // The series, 1-D and of one length, in SI units: /series/time and those of the run schema
  // the comparison needs.
  auto units_of = [](const std::string& name) -> std::string {
    if (name == "time") return "s";
    for (const auto& [n, u] : io::run_schema::kDelaminationSeries)
      if (name == n) return u;
    return "";
  };
  std::vector<std::pair<std::string, std::string>> series;
  for (const auto& name : kSeries) series.emplace_back(name, units_of(name));
  std::vector<std::vector<double>*> into{&run.series.time,         &run.series.displacement, &run.series.force,
                                         &run.series.crack_length, &run.series.dissipated,   &run.series.external_work};
  read_run_series(f, path, series, into, "delamination");
  if (run.series.time.size() < 2)
    throw Error(ErrorContext{path, "/series/time", std::to_string(run.series.time.size()) + " records", "2 or more"},
                "too few records to compare with a curve");
  if (f.exists("model/particles/radius")) {
    const auto r = f.read<double>("model/particles/radius");
    double sum = 0;
    for (double x : r) sum += x;
    if (!r.empty()) run.particle_diameter = 2 * sum / static_cast<double>(r.size());
  }
  return run;
}

DelaminationModel delamination_model(const DelaminationSpecimen& s, bool isotropic_correction) {
  auto chi = [&] {
    if (!isotropic_correction) return 0.0;
    if (!std::isfinite(s.nu))
      throw Error(ErrorContext{"", "/delamination/@nu", "", "a Poisson ratio in (-1, 0.5), or correction: none"},
                  "missing attribute (the isotropic crack-length correction needs it)");
    return isotropic_crack_length_correction(s.nu);
  };
  if (s.test == "DCB") {
    DcbSpec d;
    d.length = s.length;
    d.width = s.width;
    d.thickness = s.thickness;
    d.crack_length = s.crack_length;
    d.E = s.E;
    d.G_Ic = s.G_Ic;
    d.crack_length_correction = chi();
    d.displacement = DcbDisplacement::arm;
    return dcb_model(d);
  }
  if (s.test == "ELS") {
    ElsSpec e;  // the crack-length correction is a DCB / MMB option (ELS: shear modulus)
    e.free_length = s.free_length;
    e.width = s.width;
    e.thickness = s.thickness;
    e.crack_length = s.crack_length;
    e.E = s.E;
    e.G_IIc = s.G_IIc;
    e.shear_modulus = s.shear_modulus;
    return els_model(e);
  }
  if (s.test != "MMB")
    throw Error(ErrorContext{"", "/delamination/@test", s.test, "DCB, ELS or MMB"}, "unknown delamination test");
  MmbSpec m;
  m.half_span = s.half_span;
  m.lever_arm = s.lever_arm;
  m.width = s.width;
  m.thickness = s.thickness;
  m.crack_length = s.crack_length;
  m.E = s.E;
  m.G_Ic = s.G_Ic;
  m.G_IIc = s.G_IIc;
  m.power = s.power;
  m.benzeggagh_kenane = s.benzeggagh_kenane;
  m.eta = s.eta;
  m.crack_length_correction = chi();
  return mmb_model(m);
}

DelaminationErrors compare_delamination(const DelaminationSeries& dem, const DelaminationModel& model,
                                        const DelaminationCurve& ref, double onset_growth) {
  DelaminationErrors e;
  const std::size_t n = dem.displacement.size();
  const double a0 = model.initial_crack_length;
  // Peak force and the displacement there (the DEM onset: LEFM's peak is at onset for the stable
  // tests; the reference's onset is the end of its elastic branch).
  const auto peak = static_cast<std::size_t>(std::max_element(dem.force.begin(), dem.force.end()) - dem.force.begin());
  e.peak_force = dem.force[peak];
  e.reference_peak_force = ref.peak.force;
  e.peak_force_error = relative(e.peak_force, e.reference_peak_force);
  e.onset_displacement = dem.displacement[peak];
  e.reference_onset_displacement = ref.onset.displacement;
  e.onset_displacement_error = relative(e.onset_displacement, e.reference_onset_displacement);
  // Growth onset: the same measurement on both curves.
  std::vector<double> rd, rF, ra;
  for (const auto& p : ref.points) {
    rd.push_back(p.displacement);
    rF.push_back(p.force);
    ra.push_back(p.crack_length);
  }
  e.onset_growth = onset_growth;
  e.growth_onset_displacement = first_exceeding(dem.displacement, dem.crack_length, a0 + onset_growth);
  e.reference_growth_onset_displacement = first_exceeding(rd, ra, a0 + onset_growth);
  e.growth_onset_error = relative(e.growth_onset_displacement, e.reference_growth_onset_displacement);
  // RMS over the reference's propagation points that lie within the DEM's displacement range
  // (points of a jump or a snap-back are not functions of the displacement: left out).
  const Monotone m = envelope(dem);
  double sf = 0, sa = 0;
  for (const auto& p : ref.points) {
    if (p.branch != Branch::propagation) continue;
    const double F = at(m.d, m.F, p.displacement), a = at(m.d, m.a, p.displacement);
    if (!std::isfinite(F) || !std::isfinite(a)) continue;
    sf += (F - p.force) * (F - p.force);
    sa += (a - p.crack_length) * (a - p.crack_length);
    ++e.propagation_points;
  }
  e.force_rms = e.propagation_points ? std::sqrt(sf / e.propagation_points) / e.reference_peak_force : kNaN;
  e.crack_length_rms = e.propagation_points ? std::sqrt(sa / e.propagation_points) / a0 : kNaN;
  // Energies at the last record. The specimen is linear at a fixed crack length, so its stored
  // energy is the secant work_factor F d / 2 (two arms in the DCB).
  const std::size_t last = n - 1;
  e.external_work = dem.external_work[last];
  for (std::size_t i = 1; i < n; ++i)
    e.curve_work += 0.5 * (dem.force[i] + dem.force[i - 1]) * (dem.displacement[i] - dem.displacement[i - 1]);
  e.curve_work *= ref.work_factor;
  e.work_error = relative(e.external_work, e.curve_work);
  e.stored_energy = 0.5 * ref.work_factor * dem.force[last] * dem.displacement[last];
  e.dissipated = dem.dissipated[last];
  e.energy_balance_error = -relative(e.stored_energy + e.dissipated, e.external_work);  // (W - U - D) / W
  // Fracture energy of the reference from a0 to the DEM's final crack length (w times the
  // integral of G at the criterion: G_c w (a_end - a0) for DCB and ELS).
  e.final_crack_length = dem.crack_length[last];
  const double a_end = std::min(e.final_crack_length, model.final_crack_length);
  e.fracture_energy = model.dissipated_energy(a_end);
  e.fracture_energy_error = relative(e.dissipated, e.fracture_energy);
  for (const auto& p : ref.points)
    if (p.crack_length <= a_end) e.reference_excess_energy = p.excess_energy;
  return e;
}

std::vector<std::pair<std::string, double>> error_fields(const DelaminationErrors& e) {
  return {{"peak_force_N", e.peak_force},
          {"reference_peak_force_N", e.reference_peak_force},
          {"peak_force_error", e.peak_force_error},
          {"onset_displacement_m", e.onset_displacement},
          {"reference_onset_displacement_m", e.reference_onset_displacement},
          {"onset_displacement_error", e.onset_displacement_error},
          {"onset_growth_m", e.onset_growth},
          {"growth_onset_displacement_m", e.growth_onset_displacement},
          {"reference_growth_onset_displacement_m", e.reference_growth_onset_displacement},
          {"growth_onset_error", e.growth_onset_error},
          {"propagation_points", static_cast<double>(e.propagation_points)},
          {"force_rms", e.force_rms},
          {"crack_length_rms", e.crack_length_rms},
          {"external_work_J", e.external_work},
          {"curve_work_J", e.curve_work},
          {"work_error", e.work_error},
          {"stored_energy_J", e.stored_energy},
          {"dissipated_J", e.dissipated},
          {"energy_balance_error", e.energy_balance_error},
          {"final_crack_length_m", e.final_crack_length},
          {"fracture_energy_J", e.fracture_energy},
          {"fracture_energy_error", e.fracture_energy_error},
          {"reference_excess_energy_J", e.reference_excess_energy}};
}

void read_delamination_keys(const Config& c, ReportSpec& s) {
  s.correction = c.choice("correction", "isotropic", {"none", "isotropic"});
  s.displacement_controlled = c.boolean("displacement_controlled", true);
  s.onset_growth = c.optional_quantity("onset_growth", dim::length, Range::positive()).value_or(0.0);
  s.reference_points = static_cast<int>(c.integer("reference_points", 400, Range::closed(2, 1e6)));
  s.title = c.string("title", "");
}

ReportResult delamination_report(const ReportSpec& spec, const std::vector<std::string>& inputs,
                                 const std::string& folder) {
  ReportResult r;
  if (!spec.members.empty() && spec.members.size() != inputs.size())
    throw Error(ErrorContext{"", "members", std::to_string(spec.members.size()),
                             "one member per input (" + std::to_string(inputs.size()) + ")"},
                "the members do not match the inputs");
  const std::vector<std::string> names = run_names(spec, inputs);
  CurveOptions options;
  options.propagation_points = spec.reference_points;
  Table errors(error_header()), people = summary_table();
  Json trade = Json::array();  // error against wall time, the runs that have both
  // Plot panels: one row per distinct reference (same test and specimen), its runs in it.
  struct Panel {
    std::string test, reference_csv, reference_file;
    std::vector<std::string> runs;
  };
  std::vector<Panel> panels;
  r.summary["correction"] = spec.correction;
  r.summary["displacement_controlled"] = spec.displacement_controlled;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const DelaminationRun run = read_delamination_run(inputs[i]);
    DelaminationModel model;
    DelaminationCurve ref;
    try {
      model = delamination_model(run.specimen, spec.correction == "isotropic");
      ref = spec.displacement_controlled ? displacement_controlled(model, options) : equilibrium_curve(model, options);
    } catch (const Error& e) {
      throw e.with_file(inputs[i]);
    }
    // Onset by crack growth: one particle diameter unless given; a0/100 without particles.
    const double growth = spec.onset_growth > 0                       ? spec.onset_growth
                          : std::isfinite(run.particle_diameter) ? run.particle_diameter
                                                                      : run.specimen.crack_length / 100;
    const DelaminationErrors e = compare_delamination(run.series, model, ref, growth);
    const std::string& name = names[i];
    const std::string test = run.specimen.test;
    write_report_file(folder, name + "-curve.csv", curve_table(run.series).csv(), r);
    const std::string reference_csv = delamination_table(ref).csv();
    write_report_file(folder, name + "-reference.csv", reference_csv, r);
    Table one(error_header());
    one.add_row(error_row(name, run, e));
    write_report_file(folder, name + "-errors.csv", one.csv(), r);
    errors.add_row(error_row(name, run, e));
    people.add_row(summary_row(name, run, e));
    Json j = Json::object();
    j["file"] = inputs[i];
    j["test"] = test;
    for (const auto& [k, v] : error_fields(e)) j[k] = v;
    j["particles"] = run.particles;
    j["wall_seconds"] = run.wall_seconds;
    if (std::isfinite(run.wall_seconds) && std::isfinite(e.force_rms)) {
      Json point = Json::object();
      point["name"] = name;
      point["wall_seconds"] = run.wall_seconds;
      point["peak_force_error"] = e.peak_force_error;
      point["growth_onset_error"] = e.growth_onset_error;
      point["force_rms"] = e.force_rms;
      point["crack_length_rms"] = e.crack_length_rms;
      trade.push_back(point);
    }
    r.summary["runs"][name] = j;
    if (!std::isfinite(e.force_rms))
      r.warnings.push_back(name + ": the run does not reach the reference's propagation branch (no RMS figures)");
    auto same = std::find_if(panels.begin(), panels.end(),
                             [&](const Panel& p) { return p.test == test && p.reference_csv == reference_csv; });
    if (same == panels.end()) {
      panels.push_back({test, reference_csv, name + "-reference.csv", {}});
      same = panels.end() - 1;
    }
    same->runs.push_back(name);
  }
  write_report_file(folder, "errors.csv", errors.csv(), r);
  const std::string md =
      "# DEM delamination runs against the LEFM reference\n\n"
      "Reference: beam theory (" + std::string(spec.correction == "isotropic" ? "isotropic crack-length correction chi(nu) for DCB and MMB" : "simple beam theory") +
      (spec.displacement_controlled ? ", under displacement control" : ", equilibrium path") + ").\n\n" + people.markdown() +
      "\npeak F, onset d, growth onset d, W vs U + D and D vs G_c A: signed relative differences, DEM against "
      "reference; onset d: DEM at its peak force; growth onset d: where the crack has grown by `onset_growth_m` "
      "(errors.csv); RMS over the n reference propagation points within the DEM's displacement range. "
      "Definitions: docs/validation.md, \"Comparing DEM runs (sfrc-post report: delamination)\".\n";
  write_report_file(folder, "errors.md", md, r);
  r.text = people.text();
  // The plot: force and crack length against the displacement, DEM in colour, reference in black.
  Json panel_args = Json::array();
  for (const auto& p : panels) {
    const auto [x_label, f_label] = axis_labels(p.test);
    Json panel = Json::object();
    panel["test"] = p.test;
    panel["x_label"] = x_label;
    panel["force_label"] = f_label;
    panel["reference"] = p.reference_file;
    Json runs = Json::array();
    for (const auto& n : p.runs) runs.push_back(n);
    panel["runs"] = runs;
    panel_args.push_back(panel);
  }
  Json args = Json::object();
  args["panels"] = panel_args;
  args["title"] = spec.title;
  // Two runs or more with wall times: their errors against the time too (trade.png).
  if (trade.items().size() >= 2) args["trade"] = trade;
  add_plot(folder, "delamination", args, "delamination.png", r);
  return r;
}

}  // namespace sfrc::post
