#include "sfrc/pipeline/pipeline.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "sfrc/core/config.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/hash.hpp"

namespace sfrc::pipeline {

std::string Job::label() const {
  std::string out = step;
  if (!member.empty()) {
    out += "[";
    bool first = true;
    for (const auto& [k, v] : member) {
      out += (first ? "" : " ") + k + "=" + v;
      first = false;
    }
    out += "]";
  }
  return out;
}

namespace {

std::string emit(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

[[noreturn]] void fail(const std::string& file, const std::string& field, const std::string& value,
                       const std::string& problem, const std::string& allowed = "") {
  throw Error(ErrorContext{file, field, value, allowed}, problem);
}

// Names referenced as ${name} in a YAML tree.
void references(const YAML::Node& n, std::set<std::string>& out) {
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    for (std::size_t p = s.find("${"); p != std::string::npos; p = s.find("${", p + 2)) {
      const auto end = s.find('}', p);
      if (end == std::string::npos) break;
      out.insert(s.substr(p + 2, end - p - 2));
    }
  } else if (n.IsSequence() || n.IsMap()) {
    for (const auto& child : n) references(n.IsMap() ? child.second : child, out);
  }
}

// Substitutes ${name}: a whole-string reference takes the value's YAML (a list stays a list);
// an embedded one its text.
YAML::Node substitute(const YAML::Node& n, const std::map<std::string, YAML::Node>& values, const std::string& file,
                      const std::string& where) {
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s.size() > 3 && s.rfind("${", 0) == 0 && s.back() == '}' && s.find("${", 2) == std::string::npos) {
      const std::string name = s.substr(2, s.size() - 3);
      const auto it = values.find(name);
      if (it == values.end()) fail(file, where, s, "reference to an unknown parameter '" + name + "'");
      return YAML::Clone(it->second);
    }
    std::string out = s;
    for (std::size_t p = out.find("${"); p != std::string::npos; p = out.find("${", p)) {
      const auto end = out.find('}', p);
      if (end == std::string::npos) break;
      const std::string name = out.substr(p + 2, end - p - 2);
      const auto it = values.find(name);
      if (it == values.end()) fail(file, where, s, "reference to an unknown parameter '" + name + "'");
      const std::string text = it->second.IsScalar() ? it->second.Scalar() : emit(it->second);
      out.replace(p, end - p + 1, text);
      p += text.size();
    }
    return YAML::Node(out);
  }
  if (n.IsSequence()) {
    YAML::Node out(YAML::NodeType::Sequence);
    for (const auto& c : n) out.push_back(substitute(c, values, file, where));
    return out;
  }
  if (n.IsMap()) {
    YAML::Node out(YAML::NodeType::Map);
    for (const auto& kv : n)
      out[kv.first.as<std::string>()] = substitute(kv.second, values, file, where + "." + kv.first.as<std::string>());
    return out;
  }
  return YAML::Clone(n);
}

struct Step {
  std::string name, tool;
  YAML::Node with;
  std::vector<std::string> inputs;
  bool gather = false;
  int ranks = 1;
  std::vector<std::string> launcher{"mpirun"};
  std::set<int> dims;  // sweep dimensions it depends on
};

// A launcher's command line, split on spaces ("mpiexec --oversubscribe").
std::vector<std::string> split_words(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream in(text);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// The top-level keys of a pipeline.
const std::set<std::string> kPipelineKeys{"name", "description", "parameters", "sweep", "steps", "cost"};

YAML::Node read_document(const std::string& path) {
  YAML::Node doc;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail(path, "", "", "a folder, not a pipeline file", "a YAML pipeline file");
  if (std::filesystem::exists(path, ec)) Config::from_file(path);  // refuses a key given twice, naming it
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    fail(path, "", "", "no such file");
  } catch (const YAML::Exception& e) {
    fail(path, "", "", "malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!doc.IsMap()) fail(path, "", "", "a pipeline is a mapping with name, parameters, sweep, steps");
  for (const auto& kv : doc) {
    const std::string k = kv.first.as<std::string>();
    if (!kPipelineKeys.count(k)) fail(path, k, "", "unknown key", "name, description, parameters, sweep, steps, cost");
  }
  if (!doc["parameters"]) doc["parameters"] = YAML::Node(YAML::NodeType::Map);
  return doc;
}

// Overrides: "voxels=[32,64]" sets a parameter; a dotted path with a structure key sets that,
// and a null value (~) removes it (steps.dem.with.explicit=~ when another solver is chosen,
// sweep=~ when the swept parameter is no longer used).
void apply_overrides(YAML::Node& doc, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) fail("--set", "", o, "malformed override", "key=value");
    std::string key = o.substr(0, eq);
    YAML::Node value;
    try {
      value = YAML::Load(o.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      fail("--set", key, o.substr(eq + 1), "malformed value: " + e.msg);
    }
    const std::string head = key.substr(0, key.find('.'));
    if (!kPipelineKeys.count(head)) key = "parameters." + key;
    YAML::Node cursor;
    cursor.reset(doc);
    std::stringstream ss(key);
    std::string part;
    std::vector<std::string> parts;
    while (std::getline(ss, part, '.')) parts.push_back(part);
    if (parts.size() == 2 && parts[0] == "parameters" && !doc["parameters"][parts[1]])
      fail("--set", parts[1], o.substr(eq + 1), "unknown parameter",
           [&] {
             std::string k;
             for (const auto& p : doc["parameters"]) k += (k.empty() ? "" : ", ") + p.first.as<std::string>();
             return k;
           }());
    if (value.IsNull() && !(key == "sweep" || (parts[0] == "steps" && parts.size() >= 3)))
      fail("--set", key, o.substr(eq + 1), "only the keys of a step or the sweep can be removed",
           "steps.NAME.with.KEY=~, sweep=~");
    if (value.IsNull() && key == "sweep") {
      if (!doc["sweep"]) fail("--set", key, o.substr(eq + 1), "nothing to remove", "the pipeline has no sweep");
      doc.remove("sweep");
      continue;
    }
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      if (!cursor[parts[i]] || !cursor[parts[i]].IsMap()) cursor[parts[i]] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cursor[parts[i]];
      cursor.reset(next);
    }
    if (value.IsNull()) {
      if (!cursor[parts.back()])
        fail("--set", key, o.substr(eq + 1), "nothing to remove", "an existing key of the step");
      cursor.remove(parts.back());
    } else {
      cursor[parts.back()] = value;
    }
  }

}

// A sweep dimension: one parameter (matrix) or several zipped ones, of one length.
struct Dim {
  std::vector<std::string> names;
  std::size_t size = 0;
};

struct Sweep {
  std::vector<Dim> dims;
  std::map<std::string, int> dim_of;  // parameter -> its dimension
};

Sweep read_sweep(const YAML::Node& doc, const std::map<std::string, YAML::Node>& params, const std::string& path) {
  Sweep sw;
  std::vector<Dim>& dims = sw.dims;
  std::map<std::string, int>& dim_of = sw.dim_of;
  auto add_dim = [&](const std::vector<std::string>& names, const std::string& field) {
    Dim d;
    d.names = names;
    for (const auto& n : names) {
      if (!params.count(n)) fail(path, field, n, "the sweep names an unknown parameter");
      const YAML::Node& v = params.at(n);
      const std::size_t size = v.IsSequence() ? v.size() : 1;
      if (d.size != 0 && size != d.size)
        fail(path, field, n, "zipped parameters need lists of the same length (" + std::to_string(d.size) + ")");
      d.size = size;
      if (dim_of.count(n)) fail(path, field, n, "a parameter is swept twice");
      dim_of[n] = static_cast<int>(dims.size());
    }
    if (d.size == 0) fail(path, field, names[0], "an empty list");
    dims.push_back(d);
  };
  if (const YAML::Node sweep = doc["sweep"]) {
    if (!sweep.IsMap()) fail(path, "sweep", YAML::Dump(sweep), "a sweep is a mapping", "sweep: {matrix: [...], zip: [[...]]}");
    for (const auto& kv : sweep) {
      const std::string k = kv.first.as<std::string>();
      if (k == "matrix") {
        for (const auto& n : kv.second) add_dim({n.as<std::string>()}, "sweep.matrix");
      } else if (k == "zip") {
        for (const auto& group : kv.second) {
          std::vector<std::string> names;
          for (const auto& n : group) names.push_back(n.as<std::string>());
          add_dim(names, "sweep.zip");
        }
      } else {
        fail(path, "sweep." + k, "", "unknown key", "matrix, zip");
      }
    }
  }

  return sw;
}

// The steps in the order they are written, and the index of each name.
std::vector<Step> read_steps(const YAML::Node& doc, const std::string& path, std::map<std::string, std::size_t>& index) {
  if (!doc["steps"] || !doc["steps"].IsMap() || doc["steps"].size() == 0) fail(path, "steps", "", "no steps");
  std::vector<Step> steps;
  for (const auto& kv : doc["steps"]) {
    Step s;
    s.name = kv.first.as<std::string>();
    const YAML::Node& n = kv.second;
    const std::string where = "steps." + s.name;
    for (const auto& f : n) {
      const std::string k = f.first.as<std::string>();
      if (k != "tool" && k != "with" && k != "inputs" && k != "gather" && k != "ranks" && k != "launcher")
        fail(path, where + "." + k, "", "unknown key", "tool, with, inputs, gather, ranks, launcher");
    }
    if (!n["tool"]) fail(path, where + ".tool", "", "missing tool");
    s.tool = n["tool"].as<std::string>();
    // A tool by its name, found beside sfrc-run: a path would run anything, and write outside the
    // work folder (job folders are named after the tool).
    const bool name_ok = s.tool.rfind("sfrc-", 0) == 0 && s.tool.size() > 5 &&
                         s.tool.find_first_not_of("abcdefghijklmnopqrstuvwxyz-", 5) == std::string::npos;
    if (!name_ok) fail(path, where + ".tool", s.tool, "not a tool name", "the name of an sfrc tool (sfrc-fft, sfrc-dem, ...)");
    s.with = n["with"] ? n["with"] : YAML::Node(YAML::NodeType::Map);
    if (n["inputs"])
      for (const auto& i : n["inputs"]) s.inputs.push_back(i.as<std::string>());
    if (n["gather"]) {
      bool gather = false;
      if (!n["gather"].IsScalar() || !YAML::convert<bool>::decode(n["gather"], gather))
        fail(path, where + ".gather", emit(n["gather"]), "expected a boolean", "true or false");
      s.gather = gather;
    }
    if (n["ranks"]) {
      const std::string text = emit(n["ranks"]);
      long ranks = 0;
      const bool whole = n["ranks"].IsScalar() && YAML::convert<long>::decode(n["ranks"], ranks);
      if (!whole || ranks < 1 || ranks > kMaxRanks)
        fail(path, where + ".ranks", text, "not a number of processes", "a whole number in [1, " + std::to_string(kMaxRanks) + "]");
      if (ranks > 1 && !runs_distributed(s.tool))
        fail(path, where + ".ranks", text, s.tool + " runs on one process (its distributed runs are not built)",
             "1, or a tool that runs distributed: sfrc-fft, sfrc-dem (linear.solver: petsc)");
      s.ranks = static_cast<int>(ranks);
    }
    if (n["launcher"]) {
      s.launcher = n["launcher"].IsScalar() ? split_words(n["launcher"].as<std::string>()) : std::vector<std::string>{};
      if (s.launcher.empty())
        fail(path, where + ".launcher", emit(n["launcher"]), "not a launcher", "a command such as mpirun, mpiexec or srun");
    }
    index[s.name] = steps.size();
    steps.push_back(s);
  }
  return steps;
}

// The steps in an order where every input comes first (a cycle is an error, and so is an input
// that names no step).
std::vector<std::size_t> topological_order(const std::vector<Step>& steps, const std::map<std::string, std::size_t>& index,
                                           const std::string& path) {
  std::vector<int> state(steps.size(), 0);  // 0 new, 1 visiting, 2 done
  std::vector<std::size_t> order;
  std::function<void(std::size_t, std::vector<std::string>&)> visit = [&](std::size_t i, std::vector<std::string>& chain) {
    if (state[i] == 2) return;
    chain.push_back(steps[i].name);
    if (state[i] == 1) {
      std::string c;
      for (const auto& x : chain) c += (c.empty() ? "" : " -> ") + x;
      fail(path, "steps." + steps[i].name + ".inputs", c, "the steps form a cycle");
    }
    state[i] = 1;
    for (const auto& in : steps[i].inputs) {
      if (!index.count(in)) {
        std::string names;
        for (const auto& s : steps) names += (names.empty() ? "" : ", ") + s.name;
        fail(path, "steps." + steps[i].name + ".inputs", in, "no such step", names);
      }
      visit(index.at(in), chain);
    }
    state[i] = 2;
    chain.pop_back();
    order.push_back(i);
  };
  for (std::size_t i = 0; i < steps.size(); ++i) {
    std::vector<std::string> chain;
    visit(i, chain);
  }
  return order;
}

// The sweep dimensions of each step: those of the parameters it references, and its inputs'
// unless it gathers them; a swept parameter no step uses is an error.
void step_dimensions(std::vector<Step>& steps, const std::vector<std::size_t>& order,
                     const std::map<std::string, std::size_t>& index, const std::map<std::string, YAML::Node>& params,
                     Sweep& sw, const std::string& path) {
  std::map<std::string, int>& dim_of = sw.dim_of;
  std::set<int> used_dims;
  for (std::size_t i : order) {
    Step& s = steps[i];
    std::set<std::string> refs;
    references(s.with, refs);
    for (const auto& r : refs) {
      if (!params.count(r)) fail(path, "steps." + s.name + ".with", "${" + r + "}", "reference to an unknown parameter");
      if (dim_of.count(r)) s.dims.insert(dim_of[r]);
    }
    if (!s.gather)
      for (const auto& in : s.inputs) {
        const auto& d = steps[index.at(in)].dims;
        s.dims.insert(d.begin(), d.end());
      }
    used_dims.insert(s.dims.begin(), s.dims.end());
    for (const auto& in : s.inputs) {
      const auto& d = steps[index.at(in)].dims;
      used_dims.insert(d.begin(), d.end());
    }
  }
  for (std::size_t d = 0; d < sw.dims.size(); ++d)
    if (!used_dims.count(static_cast<int>(d))) fail(path, "sweep", sw.dims[d].names[0], "a swept parameter that no step uses");

}

// One job per step and point of its dimensions: its configuration with the parameters
// substituted, its inputs (the matching jobs of its input steps, or all of them for a gather),
// and its cache key (tool version, tool, configuration, inputs' keys).
void expand_jobs(Plan& plan, const std::vector<Step>& steps, const std::vector<std::size_t>& order,
                 std::map<std::string, std::size_t>& index, const std::map<std::string, YAML::Node>& params, Sweep& sw,
                 const std::string& path, const std::function<std::string(const std::string&)>& tool_version) {
  std::vector<Dim>& dims = sw.dims;
  std::map<std::string, int>& dim_of = sw.dim_of;
  auto value_of = [&](const std::string& name, std::size_t k) {
    const YAML::Node& v = params.at(name);
    return v.IsSequence() ? v[k] : v;
  };
  std::map<std::size_t, std::vector<std::size_t>> jobs_of;           // step -> job indices
  std::vector<std::vector<std::size_t>> job_member;
  for (std::size_t i : order) {
    const Step& s = steps[i];
    const std::vector<int> sd(s.dims.begin(), s.dims.end());
    std::size_t count = 1;
    for (int d : sd) count *= dims[d].size;
    for (std::size_t m = 0; m < count; ++m) {
      std::vector<std::size_t> idx(dims.size(), SIZE_MAX);
      std::size_t rest = m;
      for (auto d = sd.rbegin(); d != sd.rend(); ++d) {
        idx[*d] = rest % dims[*d].size;
        rest /= dims[*d].size;
      }
      Job job;
      job.step = s.name;
      job.tool = s.tool;
      job.gather = s.gather;
      job.ranks = s.ranks;
      if (s.ranks > 1) job.launcher = s.launcher;
      // yaml-cpp nodes alias on assignment: build the map from clones, never assign into it.
      std::map<std::string, YAML::Node> values;
      for (const auto& [name, v] : params) {
        const bool swept = dim_of.count(name) && s.dims.count(dim_of[name]);
        const YAML::Node value = swept ? YAML::Clone(value_of(name, idx[dim_of[name]])) : YAML::Clone(v);
        values.emplace(name, value);
        if (swept) job.member[name] = emit(value);
      }
      YAML::Node config = substitute(s.with, values, path, "steps." + s.name + ".with");
      // Inputs: the matching job of each input step, or all of them for a gather.
      YAML::Node members(YAML::NodeType::Sequence);
      for (const auto& in : s.inputs) {
        for (std::size_t j : jobs_of[index[in]]) {
          bool match = true;
          for (int d : sd)
            if (job_member[j][d] != SIZE_MAX && job_member[j][d] != idx[d]) match = false;
          if (!match) continue;
          job.inputs.push_back(j);
          if (s.gather) {
            YAML::Node m(YAML::NodeType::Map);
            m["step"] = in;
            for (const auto& [k, v] : plan.jobs[j].member) m[k] = YAML::Load(v);
            members.push_back(m);
          }
        }
      }
      if (s.gather) config["members"] = members;
      job.config_yaml = YAML::Dump(config);
      // Key: tool version, tool, configuration, inputs' keys and, when distributed, the number
      // of processes (the FFTs' rounding, and so the bits, depend on it).
      Sha256 h;
      h.update(tool_version(s.tool)).update("\n").update(s.tool).update("\n").update(job.config_yaml);
      for (std::size_t j : job.inputs) h.update("\n").update(plan.jobs[j].key);
      if (s.ranks > 1) h.update("\nranks ").update(std::to_string(s.ranks));
      job.key = h.hex();
      jobs_of[i].push_back(plan.jobs.size());
      job_member.push_back(idx);
      plan.jobs.push_back(job);
    }
  }
}

}  // namespace

namespace {
Plan read_plan(const std::string& path, const std::vector<std::string>& overrides,
               const std::function<std::string(const std::string&)>& tool_version) {
  YAML::Node doc = read_document(path);
  apply_overrides(doc, overrides);
  Plan plan;
  plan.source = path;
  plan.name = doc["name"] ? doc["name"].as<std::string>() : "pipeline";
  // The name is a folder under runs/: one plain component.
  if (plan.name.empty() || plan.name == "." || plan.name == ".." ||
      plan.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-") != std::string::npos)
    fail(path, "name", plan.name, "not a plain folder name", "letters, digits, '_', '.', '-' (no '/')");
  std::map<std::string, YAML::Node> params;
  for (const auto& kv : doc["parameters"]) params[kv.first.as<std::string>()] = kv.second;
  Sweep sweep = read_sweep(doc, params, path);
  std::map<std::string, std::size_t> index;
  std::vector<Step> steps = read_steps(doc, path, index);
  const std::vector<std::size_t> order = topological_order(steps, index, path);
  step_dimensions(steps, order, index, params, sweep, path);
  expand_jobs(plan, steps, order, index, params, sweep, path, tool_version);
  return plan;
}
}  // namespace

bool runs_distributed(const std::string& tool) { return tool == "sfrc-fft" || tool == "sfrc-dem"; }

Plan load_plan(const std::string& path, const std::vector<std::string>& overrides,
               const std::function<std::string(const std::string&)>& tool_version) {
  try {
    return read_plan(path, overrides, tool_version);
  } catch (const YAML::Exception& e) {
    // A node of the wrong type where the reader expects a scalar, a list or a map (a map as a
    // step's tool, a scalar as its inputs): the mark is where it is in the file.
    fail(path, e.mark.is_null() ? "" : fmt::format("line {}, column {}", e.mark.line + 1, e.mark.column + 1), "",
         "malformed pipeline: " + e.msg, "the layout of docs/user-guide.md, \"sfrc-run and pipelines\"");
  }
}

}  // namespace sfrc::pipeline
