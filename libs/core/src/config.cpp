#include "sfrc/core/config.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "sfrc/core/error.hpp"

namespace sfrc {

struct Config::State {
  std::string source;
  YAML::Node root;
  std::set<std::string> used;   // dotted paths of keys asked for (present or defaulted)
  std::set<std::string> whole;  // keys whose whole subtree another layer consumes
};

struct Config::Node {
  YAML::Node node;
};

namespace {

// The dotted path of the first key that a mapping of `n` repeats, "" when none (YAML parsers
// keep the first and drop the other silently).
std::string repeated_key(const YAML::Node& n, const std::string& path) {
  if (n.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : n) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : YAML::Dump(kv.first);
      const std::string at = path.empty() ? key : path + "." + key;
      if (!seen.insert(key).second) return at;
      if (const std::string r = repeated_key(kv.second, at); !r.empty()) return r;
    }
  } else if (n.IsSequence()) {
    std::size_t i = 0;
    for (const auto& item : n)
      if (const std::string r = repeated_key(item, path + "[" + std::to_string(i++) + "]"); !r.empty()) return r;
  }
  return "";
}

// The first mapping key that is not a plain scalar (YAML allows `? {a: 1}: b`), with where it is;
// every reader takes keys as names.
struct BadKey {
  std::string path;
  int line = 0, column = 0;
};
std::optional<BadKey> non_scalar_key(const YAML::Node& n, const std::string& path) {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      if (!kv.first.IsScalar())
        return BadKey{path.empty() ? "(root)" : path, kv.first.Mark().line + 1, kv.first.Mark().column + 1};
      const std::string at = path.empty() ? kv.first.Scalar() : path + "." + kv.first.Scalar();
      if (const auto bad = non_scalar_key(kv.second, at)) return bad;
    }
  } else if (n.IsSequence()) {
    std::size_t i = 0;
    for (const auto& item : n)
      if (const auto bad = non_scalar_key(item, path + "[" + std::to_string(i++) + "]")) return bad;
  }
  return std::nullopt;
}

std::string format_number(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string scalar_text(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "(empty)";
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

}  // namespace

bool Range::contains(double x) const {
  if (std::isnan(x)) return false;
  const bool above = lo_closed ? x >= lo : x > lo;
  const bool below = hi_closed ? x <= hi : x < hi;
  return above && below;
}

std::string Range::text(const std::string& unit) const {
  auto bound = [](double v) {
    if (std::isinf(v)) return std::string(v > 0 ? "inf" : "-inf");
    return format_number(v);
  };
  std::string out = std::string(lo_closed ? "[" : "(") + bound(lo) + ", " + bound(hi) + (hi_closed ? "]" : ")");
  if (!unit.empty() && unit != "1") out += " " + unit;
  return out;
}

Config::Config(std::shared_ptr<State> state, std::shared_ptr<Node> node, std::string path)
    : state_(std::move(state)), node_(std::move(node)), path_(std::move(path)) {}

Config Config::from_text(const std::string& text, const std::string& source) {
  auto state = std::make_shared<State>();
  state->source = source;
  try {
    state->root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(ErrorContext{source, "", "", ""},
                "malformed YAML at line " + std::to_string(e.mark.line + 1) + ", column " +
                    std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (const auto bad = non_scalar_key(state->root, ""))
    throw Error(ErrorContext{source, bad->path, fmt::format("line {}, column {}", bad->line, bad->column), "a plain name"},
                "a mapping key that is not a name");
  if (const std::string twice = repeated_key(state->root, ""); !twice.empty())
    throw Error(ErrorContext{source, twice, "", "each key once in a mapping"}, "the key is given twice");
  if (state->root.IsNull()) state->root = YAML::Node(YAML::NodeType::Map);
  if (!state->root.IsMap())
    throw Error(ErrorContext{source, "", "", "a YAML mapping of keys to values"},
                "the document is not a mapping");
  auto node = std::make_shared<Node>(Node{state->root});
  return Config(state, node, "");
}

Config Config::from_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const bool exists = std::filesystem::exists(path);
    throw Error(ErrorContext{path, "", "", ""},
                exists ? "cannot read the file" : "no such file");
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return from_text(buffer.str(), path);
}

Config Config::empty(const std::string& source) { return from_text("{}", source); }

void Config::apply_override(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error(ErrorContext{"--set", "", assignment, "key=value, nested keys with dots"},
                "malformed override");
  const std::string key = assignment.substr(0, eq);
  const std::string value_text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    throw Error(ErrorContext{"--set", key, value_text, "a YAML value"}, "malformed value: " + e.msg);
  }
  if (non_scalar_key(value, key))
    throw Error(ErrorContext{"--set", key, value_text, "plain names as keys"}, "a mapping key that is not a name");
  // Walk (and create) the mapping path. yaml-cpp nodes have reference semantics, so reset() is
  // used to move the cursor without assigning through it.
  YAML::Node cursor;
  cursor.reset(node_->node);
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty())
      throw Error(ErrorContext{"--set", key, value_text, "key=value, nested keys with dots"},
                  "empty key component");
    if (dot == std::string::npos) {
      cursor[part] = value;
      break;
    }
    if (!cursor[part].IsDefined() || !cursor[part].IsMap()) cursor[part] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = cursor[part];
    cursor.reset(next);
    start = dot + 1;
  }
}

const std::string& Config::source() const { return state_->source; }
std::string Config::path() const { return path_; }
std::string Config::field(const std::string& key) const { return join(path_, key); }

bool Config::has(const std::string& key) const {
  const YAML::Node n = node_->node[key];
  return n.IsDefined() && !n.IsNull();
}
bool Config::is_map(const std::string& key) const { return has(key) && node_->node[key].IsMap(); }
bool Config::is_sequence(const std::string& key) const { return has(key) && node_->node[key].IsSequence(); }

std::vector<std::string> Config::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : node_->node) out.push_back(kv.first.as<std::string>());
  return out;
}

void Config::mark_used(const std::string& key) const {
  state_->used.insert(field(key));
  state_->whole.insert(field(key));
}

void Config::note(const std::string& key) const { state_->used.insert(field(key)); }

namespace {
// A key of this section close to `key` that no getter asked for: likely a typo of it.
std::string typo_of(const YAML::Node& node, const std::string& key) {
  if (!node.IsMap()) return "";
  for (const auto& kv : node) {
    const std::string k = kv.first.as<std::string>();
    if (k != key && edit_distance(k, key) <= std::max<std::size_t>(2, key.size() / 4)) return k;
  }
  return "";
}
}  // namespace

void Config::fail(const std::string& key, const std::string& problem, const std::string& allowed) const {
  if (!has(key)) {
    const std::string typo = typo_of(node_->node, key);
    if (!typo.empty())
      throw Error(ErrorContext{state_->source, field(typo), "", ""},
                  problem + " '" + key + "'; is '" + typo + "' a typo of it?");
  }
  const YAML::Node n = node_->node[key];
  std::string value = n.IsDefined() ? scalar_text(n) : "";
  throw Error(ErrorContext{state_->source, field(key), value, allowed}, problem);
}

Config Config::section(const std::string& key) const {
  note(key);
  if (!has(key)) fail(key, "missing required section");
  if (!node_->node[key].IsMap()) fail(key, "expected a mapping (a section of keys)");
  auto n = std::make_shared<Node>(Node{node_->node[key]});
  return Config(state_, n, field(key));
}

std::vector<Config> Config::sections(const std::string& key) const {
  note(key);
  std::vector<Config> out;
  if (!has(key)) return out;
  const YAML::Node list = node_->node[key];
  if (!list.IsSequence()) fail(key, "expected a list of mappings");
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!list[i].IsMap()) fail(key, "item " + std::to_string(i) + " is not a mapping");
    auto n = std::make_shared<Node>(Node{list[i]});
    out.push_back(Config(state_, n, field(key) + "." + std::to_string(i)));
  }
  return out;
}

std::optional<Config> Config::optional_section(const std::string& key) const {
  note(key);
  if (!has(key)) return std::nullopt;
  return section(key);
}

namespace {
double checked(const Config& c, const std::string& key, double value, const Range& allowed,
               const std::string& unit) {
  if (!std::isfinite(value)) c.fail(key, "the value is not a finite number", allowed.text(unit));
  if (!allowed.contains(value)) c.fail(key, "out of range", allowed.text(unit));
  return value;
}
}  // namespace

double Config::to_si(const std::string& key, const std::string& text, Dimension d, const Range& allowed,
                     const std::string& what) const {
  Quantity q;
  try {
    q = parse_quantity(text);
  } catch (const Error& e) {
    fail(key, what + e.problem(), describe(d));
  }
  // A bare number is taken as SI; a unit must have the right dimension.
  const bool bare = q.dimension == dim::none && text.find('%') == std::string::npos && d != dim::none;
  if (!bare && !(q.dimension == d))
    fail(key, what + "wrong unit: expected " + describe(d) + ", got " + si_unit(q.dimension),
         allowed.text(si_unit(d)));
  if (!allowed.contains(q.value)) fail(key, what + "out of range", allowed.text(si_unit(d)));
  return q.value;
}

double Config::number(const std::string& key, const Range& allowed) const {
  return quantity(key, dim::none, allowed);
}

double Config::number(const std::string& key, double fallback, const Range& allowed) const {
  note(key);
  if (!has(key)) {
    node_->node[key] = fallback;
    return checked(*this, key, fallback, allowed, "");
  }
  return number(key, allowed);
}

double Config::quantity(const std::string& key, Dimension d, const Range& allowed) const {
  note(key);
  if (!has(key)) fail(key, "missing required value: " + describe(d));
  const YAML::Node n = node_->node[key];
  if (!n.IsScalar()) fail(key, "expected " + describe(d));
  return to_si(key, n.Scalar(), d, allowed, "");
}

double Config::quantity(const std::string& key, const std::string& fallback, Dimension d,
                        const Range& allowed) const {
  note(key);
  if (!has(key)) node_->node[key] = fallback;
  return quantity(key, d, allowed);
}

std::optional<double> Config::optional_quantity(const std::string& key, Dimension d,
                                                const Range& allowed) const {
  note(key);
  if (!has(key)) return std::nullopt;
  return quantity(key, d, allowed);
}

std::int64_t Config::integer(const std::string& key, const Range& allowed) const {
  note(key);
  if (!has(key)) fail(key, "missing required integer");
  const YAML::Node n = node_->node[key];
  if (!n.IsScalar()) fail(key, "expected an integer");
  std::int64_t v = 0;
  try {
    v = n.as<std::int64_t>();
  } catch (const YAML::Exception&) {
    // 1e12 is an integer too: a whole number in exponent form is taken; its range is checked.
    double d = 0;
    try {
      d = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "expected an integer", allowed.text());
    }
    if (!(std::isfinite(d) && d == std::floor(d))) fail(key, "expected a whole number", allowed.text());
    if (std::fabs(d) >= 9.2e18) fail(key, "too large for an integer", allowed.text());
    checked(*this, key, d, allowed, "");
    v = static_cast<std::int64_t>(d);
  }
  checked(*this, key, static_cast<double>(v), allowed, "");
  return v;
}

std::int64_t Config::integer(const std::string& key, std::int64_t fallback, const Range& allowed) const {
  note(key);
  if (!has(key)) node_->node[key] = fallback;
  return integer(key, allowed);
}

bool Config::boolean(const std::string& key, bool fallback) const {
  note(key);
  if (!has(key)) {
    node_->node[key] = fallback;
    return fallback;
  }
  try {
    return node_->node[key].as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "expected a boolean", "true or false");
  }
}

std::string Config::string(const std::string& key) const {
  note(key);
  if (!has(key)) fail(key, "missing required value");
  const YAML::Node n = node_->node[key];
  if (!n.IsScalar()) fail(key, "expected a single value");
  return n.Scalar();
}

std::string Config::string(const std::string& key, const std::string& fallback) const {
  note(key);
  if (!has(key)) node_->node[key] = fallback;
  return string(key);
}

namespace {
std::string join_choices(const std::vector<std::string>& choices) {
  std::string out;
  for (const auto& c : choices) out += (out.empty() ? "" : ", ") + c;
  return out;
}
std::string nearest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const auto d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}
}  // namespace

std::string Config::choice(const std::string& key, const std::vector<std::string>& choices) const {
  const std::string v = string(key);
  if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
    const std::string hint = nearest(v, choices);
    fail(key, hint.empty() ? "unknown choice" : "unknown choice (did you mean '" + hint + "'?)",
         join_choices(choices));
  }
  return v;
}

std::string Config::choice(const std::string& key, const std::string& fallback,
                           const std::vector<std::string>& choices) const {
  note(key);
  if (!has(key)) node_->node[key] = fallback;
  return choice(key, choices);
}

std::vector<std::string> Config::strings(const std::string& key) const {
  note(key);
  if (!has(key)) fail(key, "missing required list");
  const YAML::Node n = node_->node[key];
  std::vector<std::string> out;
  if (n.IsScalar()) {
    out.push_back(n.Scalar());
    return out;
  }
  if (!n.IsSequence()) fail(key, "expected a list of values");
  for (const auto& item : n) {
    if (!item.IsScalar()) fail(key, "expected a list of single values");
    out.push_back(item.Scalar());
  }
  return out;
}

std::vector<std::string> Config::strings(const std::string& key, const std::vector<std::string>& fallback) const {
  note(key);
  if (!has(key)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (const auto& s : fallback) seq.push_back(s);
    node_->node[key] = seq;
  }
  return strings(key);
}

std::vector<double> Config::quantities(const std::string& key, Dimension d, const Range& allowed) const {
  const auto items = strings(key);
  std::vector<double> out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    out.push_back(to_si(key, items[i], d, allowed, "item " + std::to_string(i) + ": "));
  }
  return out;
}

namespace {
void find_unknown(const YAML::Node& node, const std::string& path, const std::set<std::string>& used,
                  const std::set<std::string>& whole, const std::string& source) {
  if (node.IsSequence()) {  // lists of mappings (read with sections())
    for (std::size_t i = 0; i < node.size(); ++i)
      if (node[i].IsMap()) find_unknown(node[i], path + "." + std::to_string(i), used, whole, source);
    return;
  }
  if (!node.IsMap()) return;
  std::vector<std::string> known_here;
  for (const auto& u : used) {
    const std::string prefix = path.empty() ? "" : path + ".";
    if (u.size() > prefix.size() && u.compare(0, prefix.size(), prefix) == 0 &&
        u.find('.', prefix.size()) == std::string::npos)
      known_here.push_back(u.substr(prefix.size()));
  }
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const std::string full = path.empty() ? key : path + "." + key;
    if (whole.count(full) != 0) continue;
    if (used.count(full) == 0) {
      const std::string hint = nearest(key, known_here);
      throw Error(ErrorContext{source, full, "", known_here.empty() ? "" : join_choices(known_here)},
                  hint.empty() ? "unknown key" : "unknown key (did you mean '" + hint + "'?)");
    }
    find_unknown(kv.second, full, used, whole, source);
  }
}
}  // namespace

void Config::check_unknown_keys() const { find_unknown(node_->node, path_, state_->used, state_->whole, state_->source); }

std::string Config::dump() const {
  YAML::Emitter e;
  e << node_->node;
  return e.c_str();
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0u : 1u)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace sfrc
