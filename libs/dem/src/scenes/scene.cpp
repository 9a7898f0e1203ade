#include "sfrc/dem/scenes/scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <fmt/format.h>

#include "sfrc/core/elasticity.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/paths.hpp"

namespace sfrc::dem {
namespace {

constexpr Dimension kPerTime{0, 0, -1};
constexpr Dimension kMoment{1, 2, -2};

const std::vector<std::string> kAxes{"x", "y", "z"};

// The owner of the DOFs a scene kind prescribes (the user's boundary entries are numbered from 0):
// a DOF the kind holds may be refined by a boundary entry, two entries may not share one.
constexpr int kSceneKindEntry = -2;

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

Selector read_selector(const Config& g, const std::string& name) {
  Selector s;
  s.field = g.field(name);
  const Config c = g.section(name);
  const std::vector<std::string> kinds{"all", "box", "plane", "half_space", "ids"};
  std::vector<std::string> given;
  for (const auto& k : kinds)
    if (c.has(k)) given.push_back(k);
  if (given.size() != 1) g.fail(name, "a group is selected by exactly one of", "all, box, plane, half_space, ids");
  const std::string& k = given[0];
  if (k == "all") {
    s.kind = Selector::Kind::all;
    c.boolean("all", true);
  } else if (k == "box") {
    s.kind = Selector::Kind::box;
    const Config b = c.section("box");
    s.relative = b.boolean("relative", false);
    const Dimension d = s.relative ? dim::none : dim::length;
    const auto lo = b.quantities("min", d, Range::any()), hi = b.quantities("max", d, Range::any());
    if (lo.size() != 3 || hi.size() != 3) b.fail("min", "expected three coordinates", "[x, y, z]");
    for (int a = 0; a < 3; ++a) {
      s.lo[a] = lo[a];
      s.hi[a] = hi[a];
      if (!(hi[a] >= lo[a])) b.fail("max", "max below min", ">= min, per axis");
    }
  } else if (k == "plane") {
    s.kind = Selector::Kind::plane;
    const Config p = c.section("plane");
    s.axis = axis_index(p.choice("axis", kAxes));
    const std::string at = p.string("at");
    if (at == "min") s.at = Selector::At::min;
    else if (at == "max") s.at = Selector::At::max;
    else {
      s.at = Selector::At::value;
      s.value = p.quantity("at", dim::length, Range::any());
    }
    s.depth = p.quantity("depth", "0 m", dim::length, Range::non_negative());
  } else if (k == "half_space") {
    s.kind = Selector::Kind::half_space;
    const Config h = c.section("half_space");
    const auto pt = h.quantities("point", dim::length, Range::any());
    const auto nr = h.quantities("normal", dim::none, Range::any());
    if (pt.size() != 3 || nr.size() != 3) h.fail("point", "expected three coordinates", "[x, y, z]");
    const double len = std::sqrt(nr[0] * nr[0] + nr[1] * nr[1] + nr[2] * nr[2]);
    if (!(len > 0)) h.fail("normal", "the normal is zero", "a non-zero vector");
    for (int a = 0; a < 3; ++a) {
      s.point[a] = pt[a];
      s.normal[a] = nr[a] / len;
    }
  } else {
    s.kind = Selector::Kind::ids;
    for (double v : c.quantities("ids", dim::none, Range::closed(0, 4294967295.0))) s.ids.push_back(static_cast<std::uint32_t>(v));
  }
  return s;
}

std::array<double, 6> read_dof_values(const Config& c, const std::string& key, Dimension translation, Dimension rotation,
                                      std::array<bool, 6>& dofs) {
  std::array<double, 6> v{};
  const Config m = c.section(key);
  for (const auto& k : m.keys()) {
    const int d = dof_index(k);
    if (d < 0) m.fail(k, "unknown degree of freedom", "x, y, z, rx, ry, rz");
    v[d] = m.quantity(k, d < 3 ? translation : rotation, Range::any());
    dofs[d] = true;
  }
  if (m.keys().empty()) c.fail(key, "no degree of freedom given", "a map such as {x: 1 um}");
  return v;
}

BoundarySpec read_boundary(const Config& c) {
  BoundarySpec b;
  b.field = c.path();
  b.group = c.string("group");
  const std::vector<std::string> kinds{"fix", "displacement", "velocity", "symmetry", "force", "moment"};
  std::vector<std::string> given;
  for (const auto& k : kinds)
    if (c.has(k)) given.push_back(k);
  if (given.size() != 1) c.fail("group", "a boundary entry has exactly one of", "fix, displacement, velocity, symmetry, force, moment");
  const std::string& k = given[0];
  if (k == "fix") {
    b.kind = BoundarySpec::Kind::fix;
    for (const auto& name : c.strings("fix")) {
      if (name == "all") {
        b.dofs.fill(true);
        continue;
      }
      const int d = dof_index(name);
      if (d < 0) c.fail("fix", "unknown degree of freedom '" + name + "'", "x, y, z, rx, ry, rz or all");
      b.dofs[d] = true;
    }
  } else if (k == "displacement") {
    b.kind = BoundarySpec::Kind::displacement;
    b.value = read_dof_values(c, k, dim::length, dim::none, b.dofs);
  } else if (k == "velocity") {
    b.kind = BoundarySpec::Kind::velocity;
    b.value = read_dof_values(c, k, dim::velocity, kPerTime, b.dofs);
  } else if (k == "symmetry") {
    b.kind = BoundarySpec::Kind::symmetry;
    const int a = axis_index(c.choice("symmetry", kAxes));
    b.dofs[a] = true;                  // no displacement across the plane
    b.dofs[3 + (a + 1) % 3] = true;    // no rotation about the in-plane axes
    b.dofs[3 + (a + 2) % 3] = true;
  } else if (k == "force") {
    b.kind = BoundarySpec::Kind::force;
    b.value = read_dof_values(c, k, dim::force, dim::force, b.dofs);
    for (int d = 3; d < 6; ++d)
      if (b.dofs[d]) c.fail("force", "a force acts on x, y, z", "x, y, z (moments under `moment`)");
  } else {
    b.kind = BoundarySpec::Kind::moment;
    std::array<bool, 6> dofs{};
    const auto v = read_dof_values(c, k, kMoment, kMoment, dofs);
    for (int d = 0; d < 3; ++d) {
      if (dofs[d + 3]) c.fail("moment", "moments are given about x, y, z", "x, y, z");
      b.dofs[d + 3] = dofs[d];
      b.value[d + 3] = v[d];
    }
  }
  return b;
}

}  // namespace

std::shared_ptr<SceneKind> make_scene_kind(const std::string& name) {
  const SceneKindFactory* make = SceneKindRegistry::instance().find(name);
  if (!make)
    throw Error(ErrorContext{"", "scene", name, SceneKindRegistry::instance().names_text()}, "unknown scene");
  return (*make)();
}

std::uint32_t nearest_member(const std::vector<std::uint32_t>& members, const Particles& p,
                             const std::array<double, 3>& point, const std::array<bool, 3>& along) {
  std::uint32_t best = members[0];
  double best_distance = std::numeric_limits<double>::infinity();
  for (auto i : members) {
    double d2 = 0;
    for (int a = 0; a < 3; ++a)
      if (along[a]) d2 += (p.x0[3 * i + a] - point[a]) * (p.x0[3 * i + a] - point[a]);
    if (d2 < best_distance) {
      best_distance = d2;
      best = i;
    }
  }
  return best;
}

void add_energy_sensor(std::vector<SensorSpec>& sensors) {
  for (const auto& s : sensors)
    if (s.kind == SensorSpec::Kind::energies) return;
  sensors.push_back(SensorSpec{SensorSpec::Kind::energies, "energy", ""});
}

const char* solver_name(SolverKind s) { return kSolverNames.name(s); }

Scene read_scene(const Config& c) {
  Scene s;
  s.source = c.source();
  s.name = c.choice("scene", "custom", SceneKindRegistry::instance().names());
  s.solver = kSolverNames.value(c.choice("solver", "linear-static", kSolverNames.names()));
  s.physics = read_physics(c);

  // Materials: one for a packing, or matrix and fibre for a phase model.
  if (c.has("material")) s.material = read_phase(c, "material");
  if (c.has("matrix")) s.matrix = read_phase(c, "matrix");
  if (c.has("fibre")) s.fibre = read_phase(c, "fibre");
  if (s.material && (s.matrix || s.fibre))
    c.fail("material", "give either `material` (one phase) or `matrix` and `fibre`", "one of the two forms");
  if (!s.material && !s.matrix) c.fail("material", "missing material", "material: {E_mu, r_mu} or {E, nu}; or matrix and fibre");
  if (c.has("interface")) {
    const Config i = c.section("interface");
    BeamLaw law;
    law.E = i.quantity("E_mu", dim::pressure, Range::positive());
    law.r = i.number("r_mu", Range::open_closed(0.0, 1.0));
    law.nu = i.number("nu_mu", 0.3, Range::open(-1.0, 0.5));
    if (i.has("strength")) law.strength = i.quantity("strength", dim::pressure, Range::positive());
    law.volumetric = i.number("volumetric", 0.0, Range::closed(kVolumetricMin, kVolumetricMax));
    s.interface = law;
  }
  if (c.has("calibration")) {
    const std::string path = c.string("calibration");
    const std::string dir = parent_directory(c.source());
    s.calibration = path.empty() || path[0] == '/' || dir.empty() ? path : dir + "/" + path;
  }
  s.build.sort = c.boolean("sort", true);
  s.build.mass_from_compacity = c.choice("density_scaling", "compacity", {"compacity", "none"}) == "compacity";

  // The scene kind's own section; another kind's section is a mistake, not a silent no-op.
  std::shared_ptr<SceneKind> kind = make_scene_kind(s.name);
  kind->read(c, s);
  s.kind = kind;
  for (const auto& name : SceneKindRegistry::instance().names())
    if (name != s.name && c.has(name)) c.fail(name, name + " settings without the " + name + " scene", "scene: " + name);
  const std::vector<std::string> reserved = kind->group_names();
  if (const auto g = c.optional_section("groups"))
    for (const auto& name : g->keys()) {
      if (std::find(reserved.begin(), reserved.end(), name) != reserved.end())
        g->fail(name, "this group name is taken by the " + s.name + " scene", "another name than " + join(reserved));
      s.groups.push_back({name, read_selector(*g, name)});
    }
  std::set<std::string> names;
  for (const auto& [n, sel] : s.groups) names.insert(n);
  names.insert(reserved.begin(), reserved.end());
  const auto bsections = c.sections("boundary");
  for (std::size_t k = 0; k < bsections.size(); ++k) {
    BoundarySpec b = read_boundary(bsections[k]);
    if (!names.count(b.group)) bsections[k].fail("group", "unknown group '" + b.group + "'", "a group defined under `groups`");
    s.boundary.push_back(b);
  }
  const auto ssections = c.sections("sensors");
  std::set<std::string> sensor_names;
  for (std::size_t k = 0; k < ssections.size(); ++k) {
    const Config& sc = ssections[k];
    SensorSpec sp;
    const std::vector<std::string> kinds{"force", "moment", "displacement", "rotation", "energies"};
    std::vector<std::string> given;
    for (const auto& kk : kinds)
      if (sc.has(kk)) given.push_back(kk);
    if (given.size() != 1) sc.fail("name", "a sensor has exactly one of", "force, moment, displacement, rotation (a group), energies: true");
    const std::string& kk = given[0];
    if (kk == "energies") {
      sp.kind = SensorSpec::Kind::energies;
      sc.boolean("energies", true);
      sp.name = sc.string("name", "energy");
    } else {
      sp.kind = kk == "force" ? SensorSpec::Kind::force
                : kk == "moment" ? SensorSpec::Kind::moment
                : kk == "displacement" ? SensorSpec::Kind::displacement
                                       : SensorSpec::Kind::rotation;
      sp.group = sc.string(kk);
      if (!names.count(sp.group)) sc.fail(kk, "unknown group '" + sp.group + "'", "a group defined under `groups`");
      sp.name = sc.string("name", kk + "_" + sp.group);
    }
    if (!sensor_names.insert(sp.name).second) sc.fail("name", "two sensors named '" + sp.name + "'", "unique names");
    s.sensors.push_back(sp);
  }

  if (const auto l = c.optional_section("loading")) {
    s.loading.duration = l->quantity("duration", "0 s", dim::time, Range::non_negative());
    s.loading.periods = l->number("periods", 20, Range::open(0.0, 1e9));
    s.loading.hold = l->number("hold", 0.0, Range::closed(0.0, 100.0));
    s.loading.damping_ratio = l->number("damping_ratio", 0.0, Range::closed(0.0, 100.0));
    s.loading.profile = l->choice("profile", "smooth", {"smooth", "linear"}) == "smooth" ? Motion::Profile::smooth
                                                                                        : Motion::Profile::linear;
  }
  s.explicit_settings = read_explicit_settings(c);
  if (s.solver != SolverKind::explicit_dynamics && c.has("explicit"))
    c.fail("explicit", "explicit settings with another solver", "solver: explicit");
  s.linear = read_linear_settings(c);
  s.quasi_static = read_quasi_static_settings(c);
  if (s.solver != SolverKind::quasi_static && c.has("quasi_static"))
    c.fail("quasi_static", "quasi-static settings with another solver", "solver: quasi-static");
  if (const auto o = c.optional_section("output")) {
    s.output.kind = o->choice("kind", "run", {"run", "effective"});
    s.output.series = static_cast<std::size_t>(o->integer("series", 200, Range::closed(2, 1e8)));
    s.output.frames = static_cast<std::size_t>(o->integer("frames", 5, Range::closed(0, 1e6)));
    s.output.checkpoint_seconds = o->quantity("checkpoint_interval", "300 s", dim::time, Range::positive());
    s.output.checkpoint_steps = static_cast<std::uint64_t>(o->integer("checkpoint_steps", 0, Range::closed(0, 1e15)));
  }
  if (s.output.kind == "effective" && !kind->measures_moduli())
    c.fail("output", "an `effective` output needs the tensile scene", "kind: run, or scene: tensile");
  return s;
}


std::vector<std::uint32_t> select(const Selector& s, const Particles& p, const Extent& ext) {
  std::vector<std::uint32_t> out;
  const std::size_t n = p.size();
  const double depth = s.depth > 0 ? s.depth : 2 * ext.mean_radius;
  for (std::size_t i = 0; i < n; ++i) {
    const double* x = &p.x0[3 * i];
    bool in = false;
    switch (s.kind) {
      case Selector::Kind::all:
        in = true;
        break;
      case Selector::Kind::box: {
        in = true;
        for (int a = 0; a < 3; ++a) {
          const double lo = s.relative ? ext.lo[a] + s.lo[a] * (ext.hi[a] - ext.lo[a]) : s.lo[a];
          const double hi = s.relative ? ext.lo[a] + s.hi[a] * (ext.hi[a] - ext.lo[a]) : s.hi[a];
          in = in && x[a] >= lo && x[a] <= hi;
        }
        break;
      }
      case Selector::Kind::plane: {
        const double c = x[s.axis], r = p.radius[i];
        if (s.at == Selector::At::min) in = c - r <= ext.lo[s.axis] + depth;
        else if (s.at == Selector::At::max) in = c + r >= ext.hi[s.axis] - depth;
        else in = std::fabs(c - s.value) <= 0.5 * depth;
        break;
      }
      case Selector::Kind::half_space: {
        double d = 0;
        for (int a = 0; a < 3; ++a) d += (x[a] - s.point[a]) * s.normal[a];
        in = d >= 0;
        break;
      }
      case Selector::Kind::ids:
        in = std::binary_search(s.ids.begin(), s.ids.end(), p.id[i]);
        break;
    }
    if (in) out.push_back(static_cast<std::uint32_t>(i));
  }
  return out;
}



ResolvedScene resolve_scene(const Scene& scene, const Model& model, double duration) {
  ResolvedScene r;
  r.loading_duration = duration;
  const Particles& p = model.particles;
  const Extent ext = extent(p);
  auto fail = [&](const std::string& field, const std::string& value, const std::string& allowed, const std::string& problem) {
    throw Error(ErrorContext{scene.source, field, value, allowed}, problem);
  };
  for (const auto& [name, sel] : scene.groups) {
    Selector s = sel;
    std::sort(s.ids.begin(), s.ids.end());
    r.groups[name] = select(s, p, ext);
    if (r.groups[name].empty())
      fail(sel.field, name, "a selection that holds particles", "group '" + name + "' selects no particle");
  }
  Boundary& b = r.boundary;
  const auto fixed = b.add_motion({});
  std::vector<std::int32_t> owner(6 * p.size(), -1);  // which entry prescribed each DOF
  auto constrain = [&](std::uint32_t i, int d, std::uint16_t motion, int entry, const std::string& field) {
    std::int32_t& o = owner[6 * i + d];
    if (o >= 0 && o != entry)
      fail(field, fmt::format("particle {} DOF {}", p.id[i], dof_name(d)), "one condition per degree of freedom",
           "two boundary conditions act on the same degree of freedom");
    o = entry;
    b.constrain(i, d, motion, d < 3 ? p.x0[3 * i + d] : 0.0);
  };
  Motion::Profile profile = scene.loading.profile;

  // The scene kind's groups, conditions and sensors (its sensors first, the user's after).
  std::vector<SensorSpec> sensors = scene.sensors;
  SceneResolution resolution{scene, p, ext, duration, profile, r.groups, b, fixed, sensors,
                             [&](std::uint32_t i, int d, std::uint16_t motion, const std::string& field) {
                               constrain(i, d, motion, kSceneKindEntry, field);
                             }};
  r.setup = scene.kind->resolve(resolution);

  for (std::size_t k = 0; k < scene.boundary.size(); ++k) {
    const BoundarySpec& bs = scene.boundary[k];
    const auto it = r.groups.find(bs.group);
    const std::vector<std::uint32_t>& members = it->second;
    const int entry = static_cast<int>(k);
    if (bs.kind == BoundarySpec::Kind::force || bs.kind == BoundarySpec::Kind::moment) {
      for (int d = 0; d < 6; ++d)
        if (bs.dofs[d])
          for (auto i : members) b.load(i, d, bs.value[d] / static_cast<double>(members.size()), duration);
      continue;
    }
    for (int d = 0; d < 6; ++d) {
      if (!bs.dofs[d]) continue;
      std::uint16_t motion = fixed;
      if (bs.kind == BoundarySpec::Kind::displacement || bs.kind == BoundarySpec::Kind::velocity) {
        Motion mo;
        mo.kind = bs.kind == BoundarySpec::Kind::displacement ? Motion::Kind::displacement : Motion::Kind::velocity;
        mo.value = bs.value[d];
        mo.duration = bs.kind == BoundarySpec::Kind::displacement ? duration : 0.0;
        mo.profile = profile;
        motion = b.add_motion(mo);
      }
      for (auto i : members) constrain(i, d, motion, entry, bs.field);
    }
  }
  b.finalise();
  // Loads on prescribed DOFs cannot act.
  const auto mask = b.masks(p.size());
  for (const auto& l : b.loads)
    if (mask[l.particle] & (1u << l.dof))
      fail("boundary", fmt::format("particle {} DOF {}", p.id[l.particle], dof_name(l.dof)), "a free degree of freedom",
           "a force or moment on a prescribed degree of freedom");

  for (const auto& sp : sensors) {
    ResolvedSensor rs;
    rs.spec = sp;
    if (sp.kind == SensorSpec::Kind::energies) {
      r.needs_energy = true;
      r.sensors.push_back(rs);
      continue;
    }
    rs.members = r.groups.at(sp.group);
    for (std::size_t k = 0; k < b.constraints.size(); ++k)
      if (std::binary_search(rs.members.begin(), rs.members.end(), b.constraints[k].particle)) rs.constraints.push_back(k);
    for (std::size_t k = 0; k < b.loads.size(); ++k)
      if (std::binary_search(rs.members.begin(), rs.members.end(), b.loads[k].particle)) rs.loads.push_back(k);
    for (auto i : rs.members) rs.centre += load3(&p.x0[3 * i]);
    rs.centre = (1.0 / static_cast<double>(rs.members.size())) * rs.centre;
    r.sensors.push_back(rs);
  }
  return r;
}

}  // namespace sfrc::dem
