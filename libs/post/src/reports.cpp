#include "sfrc/post/reports.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "sfrc/core/error.hpp"
#include "sfrc/core/paths.hpp"
#include "sfrc/io/effective.hpp"
#include "sfrc/io/h5.hpp"
#include "sfrc/io/schema.hpp"
#include "sfrc/post/bending_report.hpp"
#include "sfrc/post/delamination_report.hpp"
#include "sfrc/post/effective_table.hpp"
#include "sfrc/post/plot.hpp"

namespace fs = std::filesystem;

namespace sfrc::post {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::vector<std::string> kConstants{"E11", "E22", "E33", "nu12", "nu13", "nu23", "G12", "G13", "G23"};

// Constants of every model in an effective file, from the attributes (partial results too).
std::vector<NamedProperties> read_properties(const std::string& path) {
  std::vector<NamedProperties> out;
  for (const auto& e : io::read_effective(path)) {
    NamedProperties p;
    p.name = e.model;
    for (const auto& key : kConstants) {
      double v = kNaN;
      for (const auto& [k, x] : e.attributes)
        if (k == key) v = x;
      p.values.push_back({key, {v, kNaN}});
    }
    out.push_back(p);
  }
  return out;
}

struct Stats {
  double mean = kNaN, sd = kNaN;
  int n = 0;
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  double m = 0;
  for (double x : v)
    if (std::isfinite(x)) {
      m += x;
      ++s.n;
    }
  if (s.n == 0) return s;
  m /= s.n;
  double q = 0;
  for (double x : v)
    if (std::isfinite(x)) q += (x - m) * (x - m);
  s.mean = m;
  s.sd = s.n > 1 ? std::sqrt(q / (s.n - 1)) : kNaN;
  return s;
}

// "@name": a root attribute of any sfrc file (e.g. @volume_fraction_particles of a model file).
bool is_attribute(const std::string& q) { return !q.empty() && q[0] == '@'; }
double unit_scale(const std::string& q) { return is_attribute(q) || q.rfind("nu", 0) == 0 ? 1.0 : 1e-9; }
std::string unit_label(const std::string& q) {
  if (is_attribute(q)) return q.substr(1);
  return q.rfind("nu", 0) == 0 ? q : q + " (GPa)";
}

// --- effective-table ---------------------------------------------------------------------------
ReportResult effective_report(const ReportSpec& spec, const std::vector<std::string>& inputs, const std::string& folder) {
  ReportResult r;
  std::optional<ReferenceTable> reference;
  if (!spec.reference.empty()) reference = load_reference_table(spec.reference, spec.base_dir);
  std::vector<std::string> order;
  std::map<std::string, std::map<std::string, std::vector<double>>> pool;
  for (const auto& path : inputs)
    for (const auto& p : read_properties(path)) {
      if (!spec.models.empty() && std::find(spec.models.begin(), spec.models.end(), p.name) == spec.models.end()) continue;
      if (!pool.count(p.name)) order.push_back(p.name);
      for (const auto& [k, v] : p.values) pool[p.name][k].push_back(v.first);
    }
  std::vector<NamedProperties> rows;
  for (const auto& name : order) {
    NamedProperties p;
    p.name = name;
    for (const auto& key : kConstants) {
      const Stats s = stats(pool[name][key]);
      p.values.push_back({key, {s.mean, s.sd}});
      p.samples = std::max(p.samples, s.n);
    }
    rows.push_back(p);
  }
  const Table t = effective_table(rows, reference ? &*reference : nullptr);
  write_report_file(folder, "table.csv", t.csv(), r);
  std::string md = t.markdown();
  if (reference) md += "\nPaper values: " + reference->source + "\n";
  write_report_file(folder, "table.md", md, r);
  r.text = t.text();
  for (const auto& p : rows) {
    Json j = Json::object();
    for (const auto& [k, v] : p.values) j[k] = v.first;
    j["samples"] = p.samples;
    r.summary["models"][p.name] = j;
  }
  return r;
}

// --- convergence -------------------------------------------------------------------------------
ReportResult convergence_report(const ReportSpec& spec, const std::vector<std::string>& inputs, const std::string& folder) {
  ReportResult r;
  if (spec.members.size() != inputs.size())
    throw Error(ErrorContext{"", "members", std::to_string(spec.members.size()),
                             "one member per input (" + std::to_string(inputs.size()) + ")"},
                "a convergence report needs the parameter values of each input (sfrc-run gathers give them)");
  std::optional<ReferenceTable> reference;
  if (!spec.reference.empty()) reference = load_reference_table(spec.reference, spec.base_dir);
  // (group, x) -> quantity -> values
  std::map<std::string, std::map<double, std::map<std::string, std::vector<double>>>> data;
  std::vector<std::pair<std::string, std::map<std::string, double>>> lines;  // label -> quantity -> value
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const auto& m = spec.members[i];
    const std::string step = m.count("step") ? m.at("step") : "";
    const bool effective = io::file_kind(inputs[i]) == "effective";
    const auto props = effective ? read_properties(inputs[i]) : std::vector<NamedProperties>{};
    if (std::find(spec.reference_steps.begin(), spec.reference_steps.end(), step) != spec.reference_steps.end()) {
      for (const auto& p : props) {
        if (!spec.reference_models.empty() &&
            std::find(spec.reference_models.begin(), spec.reference_models.end(), p.name) == spec.reference_models.end())
          continue;
        std::map<std::string, double> q;
        for (const auto& name : spec.quantities) q[name] = p.get(name);
        lines.push_back({p.name, q});
      }
      continue;
    }
    if (!m.count(spec.x))
      throw Error(ErrorContext{inputs[i], "x", spec.x, "a swept parameter of the gathered step"},
                  "this input has no value for the x parameter");
    const double x = std::atof(m.at(spec.x).c_str());
    const std::string group = spec.group_by.empty() ? "" : (m.count(spec.group_by) ? m.at(spec.group_by) : "");
    const NamedProperties* p = nullptr;
    for (const auto& q : props)
      if (spec.model.empty() || q.name == spec.model) p = &q;
    bool needs_model = false;
    for (const auto& name : spec.quantities) needs_model |= !is_attribute(name);
    if (!p && needs_model)
      throw Error(ErrorContext{inputs[i], "model", spec.model, "a model in the file"}, "no such model in the file");
    for (const auto& name : spec.quantities)
      data[group][x][name].push_back(is_attribute(name) ? io::File::open_read(inputs[i]).attribute_number(name.substr(1))
                                                        : p->get(name));
  }
  if (reference)
    for (const auto& row : spec.reference_rows) {
      std::map<std::string, double> q;
      for (const auto& name : spec.quantities) {
        const ReferenceValue* v = reference->find(row, name);
        q[name] = v ? v->value : kNaN;
      }
      lines.push_back({row + " (paper)", q});
    }
  // CSV: group, x, n, then mean and sd per quantity.
  std::string csv = (spec.group_by.empty() ? std::string("group") : spec.group_by) + "," + spec.x + ",n";
  for (const auto& q : spec.quantities) csv += "," + q + "_mean," + q + "_sd";
  csv += "\n";
  std::vector<std::string> md_header{spec.group_by.empty() ? "" : spec.group_by, spec.x, "n"};
  for (const auto& q : spec.quantities) md_header.push_back(unit_label(q));
  Table t(md_header);
  for (const auto& [group, by_x] : data)
    for (const auto& [x, qs] : by_x) {
      int n = 0;
      std::string row = group + "," + csv_number(x);
      std::vector<std::string> cells{group, csv_number(x), ""};
      std::string rest;
      for (const auto& q : spec.quantities) {
        const Stats s = stats(qs.at(q));
        n = std::max(n, s.n);
        rest += "," + csv_number(s.mean) + "," + csv_number(s.sd);
        std::string cell = fixed(s.mean * unit_scale(q), 4);
        if (std::isfinite(s.sd)) cell += " ± " + fixed(s.sd * unit_scale(q), 4);
        cells.push_back(cell);
      }
      cells[2] = std::to_string(n);
      csv += row + "," + std::to_string(n) + rest + "\n";
      t.add_row(cells);
    }
  for (const auto& [label, q] : lines) {
    std::vector<std::string> cells{label, "", ""};
    for (const auto& name : spec.quantities) cells.push_back(fixed(q.at(name) * unit_scale(name), 4));
    t.add_row(cells);
  }
  write_report_file(folder, "convergence.csv", csv, r);
  std::string lines_csv = "label";
  for (const auto& q : spec.quantities) lines_csv += "," + q;
  lines_csv += "\n";
  for (const auto& [label, q] : lines) {
    lines_csv += label;
    for (const auto& name : spec.quantities) lines_csv += "," + csv_number(q.at(name));
    lines_csv += "\n";
  }
  write_report_file(folder, "reference_lines.csv", lines_csv, r);
  write_report_file(folder, "convergence.md", t.markdown(), r);
  r.text = t.text();
  // The plot: one panel per quantity, error bars over seeds, reference lines dashed.
  Json args = Json::object();
  Json quantities = Json::array();
  for (const auto& q : spec.quantities) quantities.push_back(q);
  args["quantities"] = quantities;
  args["x"] = spec.x;
  args["title"] = spec.title.empty() ? std::string("convergence") : spec.title;
  add_plot(folder, "convergence", args, "convergence.png", r);
  return r;
}

// --- series ------------------------------------------------------------------------------------
// "path" or "path:k" (column k of a [t, n] dataset).
std::vector<double> read_column(const io::File& f, const std::string& spec) {
  const auto colon = spec.rfind(':');
  const std::string path = colon == std::string::npos ? spec : spec.substr(0, colon);
  io::Shape shape;
  const auto data = f.read<double>(path, {}, "", &shape);
  if (colon == std::string::npos) {
    if (shape.size() != 1)
      throw Error(ErrorContext{f.file_name(), path, io::shape_text(shape), "a 1-d dataset, or path:column"}, "pick a column");
    return data;
  }
  const std::size_t k = std::stoul(spec.substr(colon + 1));
  if (shape.size() != 2 || k >= shape[1])
    throw Error(ErrorContext{f.file_name(), path, spec, "column < " + std::to_string(shape.size() == 2 ? shape[1] : 0)},
                "no such column");
  std::vector<double> out(shape[0]);
  for (std::size_t i = 0; i < shape[0]; ++i) out[i] = data[i * shape[1] + k];
  return out;
}

ReportResult series_report(const ReportSpec& spec, const std::vector<std::string>& inputs, const std::string& folder) {
  ReportResult r;
  Json files = Json::array();
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const io::File f = io::File::open_read(inputs[i]);
    const auto x = read_column(f, spec.series_x);
    std::string csv = spec.series_x;
    std::vector<std::vector<double>> ys;
    for (const auto& y : spec.series_y) {
      ys.push_back(read_column(f, y));
      if (ys.back().size() != x.size())
        throw Error(ErrorContext{inputs[i], y, std::to_string(ys.back().size()), std::to_string(x.size()) + " values"},
                    "the series lengths differ");
      csv += "," + y;
    }
    csv += "\n";
    for (std::size_t t = 0; t < x.size(); ++t) {
      csv += csv_number(x[t]);
      for (const auto& y : ys) csv += "," + csv_number(y[t]);
      csv += "\n";
    }
    const std::string name = "series_" + std::to_string(i) + ".csv";
    write_report_file(folder, name, csv, r);
    Json file = Json::object();
    file["csv"] = name;
    file["label"] = fs::path(inputs[i]).filename().string();
    files.push_back(file);
  }
  Json args = Json::object();
  args["x"] = spec.series_x;
  args["files"] = files;
  add_plot(folder, "series", args, "series.png", r);
  return r;
}

}  // namespace

void write_report_file(const std::string& folder, const std::string& name, const std::string& text, ReportResult& r) {
  std::ofstream(fs::path(folder) / name) << text;
  r.files.push_back(name);
}

namespace {
// File-name-safe text: letters, digits, '.', '_' and '-'.
std::string safe(const std::string& s) {
  std::string out;
  for (unsigned char c : s) out += std::isalnum(c) || c == '.' || c == '_' || c == '-' ? static_cast<char>(c) : '_';
  return out.empty() ? "run" : out;
}
}  // namespace

std::vector<std::string> run_names(const ReportSpec& spec, const std::vector<std::string>& inputs) {
  std::vector<std::string> names;
  std::set<std::string> taken;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    std::string name;
    if (!spec.members.empty()) {
      const auto& m = spec.members[i];
      name = m.count("step") ? m.at("step") : "run";
      for (const auto& [k, v] : m)
        if (k != "step") name += "-" + k + "-" + v;
    } else {
      name = fs::path(inputs[i]).stem().string();
    }
    name = safe(name);
    std::string unique = name;
    for (int k = 2; taken.count(unique); ++k) unique = name + "-" + std::to_string(k);
    taken.insert(unique);
    names.push_back(unique);
  }
  return names;
}

void read_run_series(const io::File& f, const std::string& path,
                     const std::vector<std::pair<std::string, std::string>>& names_and_units,
                     const std::vector<std::vector<double>*>& into, const std::string& what) {
  std::string needed;
  for (std::size_t k = 0; k < names_and_units.size(); ++k)
    needed += (k == 0 ? "/series/" : k + 1 == names_and_units.size() ? " and " : ", ") + names_and_units[k].first;
  for (std::size_t k = 0; k < names_and_units.size(); ++k) {
    const auto& [series, units] = names_and_units[k];
    const std::string name = "series/" + series;
    if (!f.exists(name))
      throw Error(ErrorContext{path, "/" + name, "", "a 1-d float64 dataset [t] in " + units},
                  "missing series: a " + what + " run needs " + needed);
    *into[k] = f.read<double>(name, {0}, units);
    if (into[k]->size() != into[0]->size())
      throw Error(ErrorContext{path, "/" + name, std::to_string(into[k]->size()) + " values",
                               std::to_string(into[0]->size()) + " values, as /series/" + names_and_units[0].first},
                  "the series lengths differ");
  }
}

void add_plot(const std::string& folder, const std::string& script, const Json& arguments, const std::string& png,
              ReportResult& r) {
  std::string why;
  if (run_plot_script(folder, script, arguments, why))
    r.files.push_back(png);
  else
    r.warnings.push_back("no plot: " + why);
  // The script and its arguments stay beside the data (re-plotted by `python3 plot.py` there).
  if (fs::exists(fs::path(folder) / "plot.py")) r.files.insert(r.files.end(), {"plot.py", "plot.json"});
}

ReportSpec read_report(const Config& c) {
  ReportSpec s;
  s.kind = c.choice("report", {"effective-table", "convergence", "series", "delamination", "bending"});
  s.base_dir = parent_directory(c.source());
  s.reference = c.string("reference", "");
  for (const auto& m : c.sections("members")) {
    std::map<std::string, std::string> values;
    for (const auto& k : m.keys()) values[k] = m.string(k);
    s.members.push_back(values);
  }
  if (s.kind == "effective-table") {
    s.models = c.strings("models", std::vector<std::string>{});
  } else if (s.kind == "convergence") {
    s.x = c.string("x");
    s.group_by = c.string("group_by", "");
    s.model = c.string("model", "");
    s.title = c.string("title", "");
    s.quantities = c.strings("quantities", std::vector<std::string>{"E11", "nu12"});
    for (const auto& q : s.quantities)
      if (!is_attribute(q) && std::find(kConstants.begin(), kConstants.end(), q) == kConstants.end())
        c.fail("quantities", "unknown quantity '" + q + "'",
               "E11, E22, E33, nu12, nu13, nu23, G12, G13, G23, or @attribute (a root attribute of the inputs)");
    s.reference_rows = c.strings("reference_rows", std::vector<std::string>{});
    s.reference_steps = c.strings("reference_steps", std::vector<std::string>{});
    s.reference_models = c.strings("reference_models", std::vector<std::string>{});
  } else if (s.kind == "delamination") {
    read_delamination_keys(c, s);
  } else if (s.kind == "bending") {
    read_bending_keys(c, s);
  } else {
    s.series_x = c.string("series_x");
    s.series_y = c.strings("series_y");
  }
  return s;
}

ReportResult make_report(const ReportSpec& spec, const std::vector<std::string>& inputs, const std::string& folder) {
  if (inputs.empty()) throw Error(ErrorContext{"", "inputs", "", "one or more files"}, "nothing to report on");
  if (spec.kind == "effective-table") return effective_report(spec, inputs, folder);
  if (spec.kind == "convergence") return convergence_report(spec, inputs, folder);
  if (spec.kind == "delamination") return delamination_report(spec, inputs, folder);
  if (spec.kind == "bending") return bending_report(spec, inputs, folder);
  return series_report(spec, inputs, folder);
}

}  // namespace sfrc::post
