#include "sfrc/dem/scenes/scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <fmt/format.h>

#include "sfrc/core/elasticity.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/paths.hpp"
#include "sfrc/dem/bonds/interface_physics.hpp"

namespace sfrc::dem {
namespace {

constexpr Dimension kPerTime{0, 0, -1};
constexpr Dimension kMoment{1, 2, -2};

const std::vector<std::string> kAxes{"x", "y", "z"};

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

const char* solver_name(SolverKind s) {
  switch (s) {
    case SolverKind::explicit_dynamics: return "explicit";
    case SolverKind::linear_static: return "linear-static";
    case SolverKind::quasi_static: return "quasi-static";
  }
  return "?";
}

Scene read_scene(const Config& c) {
  Scene s;
  s.source = c.source();
  s.name = c.choice("scene", "custom", {"tensile", "delamination", "custom"});
  const std::string solver = c.choice("solver", "linear-static", {"explicit", "linear-static", "quasi-static"});
  s.solver = solver == "explicit" ? SolverKind::explicit_dynamics
             : solver == "quasi-static" ? SolverKind::quasi_static
                                        : SolverKind::linear_static;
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
    s.interface = law;
  }
  if (c.has("calibration")) {
    const std::string path = c.string("calibration");
    const std::string dir = parent_directory(c.source());
    s.calibration = path.empty() || path[0] == '/' || dir.empty() ? path : dir + "/" + path;
  }
  s.build.sort = c.boolean("sort", true);
  s.build.mass_from_compacity = c.choice("density_scaling", "compacity", {"compacity", "none"}) == "compacity";

  if (s.name == "delamination") {
    if (!interface_spec(s.physics))
      c.fail("physics", "the delamination scene needs interface links", "physics: [beams, interface_links]");
    const Config d = c.section("delamination");
    DelaminationSpec& t = s.delamination;
    t.enabled = true;
    t.test = d.choice("test", "DCB", {"DCB", "ELS", "MMB"});
    t.displacement = d.quantity("displacement", dim::length, Range::positive());
    t.load_depth = d.number("load_depth", 1.0, Range::open_closed(0.0, 20.0));
    t.E = d.quantity("E", dim::pressure, Range::positive());
    t.nu = d.number("nu", 0.3, Range::open(-1.0, 0.5));
    if (t.test == "ELS") {
      t.free_length = d.quantity("free_length", "0 m", dim::length, Range::non_negative());
      t.shear_modulus = d.quantity("shear_modulus", "0 Pa", dim::pressure, Range::non_negative());
    }
    if (t.test == "MMB") {
      t.half_span = d.quantity("half_span", dim::length, Range::positive());
      t.lever_arm = d.quantity("lever_arm", dim::length, Range::positive());
      t.lever = d.boolean("lever", true);
      if (!t.lever) t.velocity_ratio = d.number("velocity_ratio", Range::open(0.0, 100.0));
      if (t.lever && s.solver == SolverKind::linear_static)
        d.fail("lever", "the MMB lever needs the explicit or the quasi-static solver",
               "solver: explicit or quasi-static, or lever: false with velocity_ratio");
    }
  } else if (c.has("delamination")) {
    c.fail("delamination", "delamination settings without the delamination scene", "scene: delamination");
  }
  if (s.name == "tensile") {
    s.tensile.enabled = true;
    if (const auto t = c.optional_section("tensile")) {
      s.tensile.axis = axis_index(t->choice("axis", "x", kAxes));
      s.tensile.strain = t->number("strain", 1e-4, Range::open_closed(0.0, 0.1));
      if (t->has("velocity")) s.tensile.velocity = t->quantity("velocity", dim::velocity, Range::positive());
      s.tensile.clamped = t->choice("faces", "sliding", {"sliding", "clamped"}) == "clamped";
      s.tensile.depth = t->number("depth", 1.0, Range::open_closed(0.0, 20.0));
      s.tensile.gauge = t->number("gauge", 0.5, Range::open_closed(0.0, 1.0));
    }
  } else if (c.has("tensile")) {
    c.fail("tensile", "tensile settings without the tensile scene", "scene: tensile");
  }
  if (const auto g = c.optional_section("groups"))
    for (const auto& name : g->keys()) {
      if (s.tensile.enabled && (name == "bottom" || name == "top" || name == "gauge"))
        g->fail(name, "this group name is taken by the tensile scene", "another name than bottom, top, gauge");
      s.groups.push_back({name, read_selector(*g, name)});
    }
  std::set<std::string> names;
  for (const auto& [n, sel] : s.groups) names.insert(n);
  if (s.tensile.enabled) names.insert({"bottom", "top", "gauge"});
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
  ExplicitSettings& e = s.explicit_settings;
  e.mass_scaling = 0.05;
  if (const auto x = c.optional_section("explicit")) {
    e.mass_scaling = x->number("mass_scaling", 0.05, Range::closed(0.0, 0.5));
    e.Ct = x->number("Ct", 0.3, Range::open_closed(0.0, 2.0));
    e.time_step = x->quantity("time_step", "0 s", dim::time, Range::non_negative());
    e.beta = x->number("beta", 0.0, Range::closed(0.0, 1e6));
    e.alpha = x->quantity("alpha", "0 1/s", kPerTime, Range::non_negative());
    e.local_damping = x->number("local_damping", 0.0, Range::closed_open(0.0, 1.0));
    e.check_interval = static_cast<int>(x->integer("check_interval", 100, Range::closed(1, 1e9)));
    e.energy_growth_limit = x->number("energy_growth_limit", 1e3, Range::open(1.0, 1e300));
  }
  if (s.solver != SolverKind::explicit_dynamics && c.has("explicit"))
    c.fail("explicit", "explicit settings with another solver", "solver: explicit");
  LinearSettings& ls = s.linear;
  if (const auto x = c.optional_section("linear")) {
    const std::string m = x->choice("solver", "auto", {"auto", "direct", "amg", "jacobi"});
    ls.method = m == "direct" ? LinearSettings::Method::direct
                : m == "amg" ? LinearSettings::Method::amg
                : m == "jacobi" ? LinearSettings::Method::jacobi
                                : LinearSettings::Method::automatic;
    ls.tolerance = x->number("tolerance", 1e-8, Range::open(0.0, 1.0));
    ls.balance_tolerance = x->number("balance_tolerance", 1e-6, Range::open(0.0, 1.0));
    ls.max_iterations = static_cast<int>(x->integer("max_iterations", 1000, Range::closed(1, 1e7)));
    ls.direct_limit = static_cast<std::size_t>(x->integer("direct_limit", 2000, Range::closed(0, 1e12)));
    if (const auto a = x->optional_section("amg")) {
      ls.amg.strength = a->number("strength", 0.0, Range::closed(0.0, 1.0));
      ls.amg.pre_smooth = static_cast<int>(a->integer("pre_smooth", 2, Range::closed(0, 20)));
      ls.amg.post_smooth = static_cast<int>(a->integer("post_smooth", 2, Range::closed(0, 20)));
      ls.amg.coarse_size = static_cast<std::size_t>(a->integer("coarse_size", 1500, Range::closed(1, 1e9)));
    }
  }
  if (const auto q = c.optional_section("quasi_static")) {
    s.quasi_static.increments = static_cast<int>(q->integer("increments", 5, Range::closed(1, 1e7)));
    s.quasi_static.tolerance = q->number("tolerance", 1e-8, Range::open(0.0, 1.0));
    s.quasi_static.max_iterations = static_cast<int>(q->integer("max_iterations", 20, Range::closed(1, 10000)));
    const std::string k = q->choice("stiffness", "every-iteration", {"every-iteration", "every-increment", "adaptive"});
    s.quasi_static.stiffness = k == "every-iteration"   ? QuasiStaticSettings::Stiffness::every_iteration
                               : k == "every-increment" ? QuasiStaticSettings::Stiffness::every_increment
                                                        : QuasiStaticSettings::Stiffness::adaptive;
    const std::string ctl = q->choice("control", "displacement", {"displacement", "crack-tip", "dissipation"});
    s.quasi_static.control = ctl == "crack-tip"     ? QuasiStaticSettings::Control::crack_tip
                             : ctl == "dissipation" ? QuasiStaticSettings::Control::dissipation
                                                : QuasiStaticSettings::Control::displacement;
    s.quasi_static.tip_step = q->number("tip_step", 0.25, Range::closed(1e-6, 10.0));
    s.quasi_static.dissipation_step = q->number("dissipation_step", 4.0, Range::closed(1e-6, 1e4));
    s.quasi_static.max_increments = static_cast<int>(q->integer("max_increments", 100000, Range::closed(1, 1e8)));
    s.quasi_static.cutbacks = static_cast<int>(q->integer("cutbacks", 6, Range::closed(0, 30)));
    s.quasi_static.tangent = q->choice("link_stiffness", "tangent", {"tangent", "secant"}) == "tangent";
    s.quasi_static.tangent_rises = static_cast<int>(q->integer("tangent_rises", 2, Range::closed(1, 10000)));
    s.quasi_static.matrix_updates = q->choice("matrix", "updated", {"updated", "factorised"}) == "updated";
    s.quasi_static.max_updated_links =
        static_cast<std::size_t>(q->integer("max_updated_links", 100, Range::closed(1, 100000)));
    s.quasi_static.line_search = static_cast<int>(q->integer("line_search", 4, Range::closed(0, 30)));
  }
  if (s.solver != SolverKind::quasi_static && c.has("quasi_static"))
    c.fail("quasi_static", "quasi-static settings with another solver", "solver: quasi-static");
  if (const auto o = c.optional_section("output")) {
    s.output.kind = o->choice("kind", "run", {"run", "effective"});
    s.output.series = static_cast<std::size_t>(o->integer("series", 200, Range::closed(2, 1e8)));
    s.output.frames = static_cast<std::size_t>(o->integer("frames", 5, Range::closed(0, 1e6)));
    s.output.checkpoint_seconds = o->quantity("checkpoint_interval", "300 s", dim::time, Range::positive());
    s.output.checkpoint_steps = static_cast<std::uint64_t>(o->integer("checkpoint_steps", 0, Range::closed(0, 1e15)));
  }
  if (s.output.kind == "effective" && !s.tensile.enabled)
    c.fail("output", "an `effective` output needs the tensile scene", "kind: run, or scene: tensile");
  return s;
}


namespace {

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

// The supports and imposed displacements of DCB, ELS and MMB (scene.hpp, DelaminationSpec).
// Load lines act on whole layers in the imposed direction only; one particle per loaded arm is
// pinned in the two other directions, so that the arms' ends rotate freely as beam theory has it.
template <typename Constrain>
DelaminationSetup resolve_delamination(const Scene& scene, const Particles& p, const Extent& ext, Boundary& b,
                                       Motion::Profile profile, double duration,
                                       std::map<std::string, std::vector<std::uint32_t>>& groups, Constrain&& constrain) {
  const DelaminationSpec& d = scene.delamination;
  const InterfaceSpec& links = *interface_spec(scene.physics);
  DelaminationSetup s;
  s.spec = d;
  const int ax = 0, na = links.axis, wa = 3 - ax - na;
  if (na == ax)
    throw Error(ErrorContext{scene.source, "interface_links.axis", "x", "y or z"},
                "the delamination scene runs along x: the interface normal must be another axis");
  s.length_axis = ax;
  s.normal_axis = na;
  s.x_min = ext.lo[ax];
  s.length = ext.hi[ax] - ext.lo[ax];
  s.width = ext.hi[wa] - ext.lo[wa];
  s.thickness = ext.hi[na] - ext.lo[na];
  s.crack_length = links.precrack_length;
  s.bin = 2 * ext.mean_radius;
  const double mid = ext.lo[na] + links.at * s.thickness;
  // Supports (ELS clamp) are layers of load_depth diameters; load lines and hinges are lines: the
  // particles whose centres lie within load_depth mean radii / 2 of the outermost centres, so
  // that a loaded arm end rotates (a layer one diameter deep held at one displacement acts as a
  // guide and stiffens the arm: 40 % too stiff in the 5,000-particle DCB).
  const double depth = d.load_depth * 2 * ext.mean_radius;
  const double line = d.load_depth * 0.5 * ext.mean_radius;
  double c_lo = std::numeric_limits<double>::infinity(), c_hi = -c_lo, z_hi = -c_lo;
  for (std::size_t i = 0; i < p.size(); ++i) {
    c_lo = std::min(c_lo, p.x0[3 * i + ax]);
    c_hi = std::max(c_hi, p.x0[3 * i + ax]);
    z_hi = std::max(z_hi, p.x0[3 * i + na]);
  }
  auto pick = [&](auto&& in) {
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (in(&p.x0[3 * i], p.radius[i])) out.push_back(static_cast<std::uint32_t>(i));
    return out;
  };
  auto at_start = [&](const double* x, double) { return x[ax] <= c_lo + line; };
  auto at_end = [&](const double* x, double) { return x[ax] >= c_hi - line; };
  auto upper = [&](const double* x, double) { return x[na] > mid; };
  auto require = [&](const std::vector<std::uint32_t>& g, const std::string& name) {
    if (g.empty())
      throw Error(ErrorContext{scene.source, "delamination.load_depth", std::to_string(d.load_depth),
                               "a layer that holds particles"},
                  "the " + d.test + " group '" + name + "' selects no particle");
    groups[name] = g;
  };
  // The member nearest to the middle of the group's cross-section, pinned in the other directions
  // (or in `only` when given).
  auto pin = [&](const std::vector<std::uint32_t>& g, int motion_dof, std::uint16_t fixed, int only = -1) {
    double c[3] = {0, 0, 0};
    for (auto i : g)
      for (int a = 0; a < 3; ++a) c[a] += p.x0[3 * i + a] / static_cast<double>(g.size());
    std::uint32_t best = g[0];
    double dbest = std::numeric_limits<double>::infinity();
    for (auto i : g) {
      double dd = 0;
      for (int a = 0; a < 3; ++a) dd += (p.x0[3 * i + a] - c[a]) * (p.x0[3 * i + a] - c[a]);
      if (dd < dbest) {
        dbest = dd;
        best = i;
      }
    }
    for (int a = 0; a < 3; ++a)
      if (a != motion_dof && (only < 0 || a == only)) constrain(best, a, fixed, -3, "delamination");
  };
  const std::uint16_t fixed = b.add_motion({});
  auto motion = [&](double value) {
    Motion m;
    m.kind = Motion::Kind::displacement;
    m.value = value;
    m.duration = duration;
    m.profile = profile;
    return b.add_motion(m);
  };
  auto impose = [&](const std::vector<std::uint32_t>& g, std::uint16_t m) {
    for (auto i : g) constrain(i, na, m, -3, "delamination");
  };
  if (d.test == "DCB") {
    const auto top = pick([&](const double* x, double r) { return at_start(x, r) && upper(x, r); });
    const auto bottom = pick([&](const double* x, double r) { return at_start(x, r) && !upper(x, r); });
    require(top, "load");
    require(bottom, "lower_arm_load");
    impose(top, motion(d.displacement));
    impose(bottom, motion(-d.displacement));
    pin(top, na, fixed);
    pin(bottom, na, fixed);
    // The two pins lie on one line along the normal: the far end holds the rotation about it.
    const auto far = pick(at_end);
    require(far, "far_end");
    pin(far, na, fixed, wa);
    s.load = top;
  } else if (d.test == "ELS") {
    const double free = d.free_length > 0 ? d.free_length : s.length - depth;
    s.free_length = free;
    if (free >= s.length)
      throw Error(ErrorContext{scene.source, "delamination.free_length", std::to_string(free) + " m",
                               "(0, " + std::to_string(s.length) + ") m"},
                  "the free length leaves no clamped part");
    const auto clamp = pick([&](const double* x, double) { return x[ax] >= s.x_min + free; });
    const auto load = pick(at_start);
    require(clamp, "clamp");
    require(load, "load");
    for (auto i : clamp)
      for (int a = 0; a < 6; ++a) constrain(i, a, fixed, -3, "delamination");
    impose(load, motion(-d.displacement));
    s.load = load;
  } else {  // MMB
    const double L = d.half_span;
    if (L + depth >= s.length)
      throw Error(ErrorContext{scene.source, "delamination.half_span", std::to_string(L) + " m",
                               "(0, " + std::to_string(s.length - depth) + ") m"},
                  "the mid-span roller lies outside the specimen");
    const auto hinge = pick([&](const double* x, double r) { return at_start(x, r) && upper(x, r); });
    const auto lower = pick([&](const double* x, double r) { return at_start(x, r) && !upper(x, r); });
    const auto far = pick([&](const double* x, double r) { return at_end(x, r) && !upper(x, r); });
    const auto roller = pick([&](const double* x, double r) {
      return x[na] + r >= z_hi + r - depth && std::fabs(x[ax] - (s.x_min + L)) <= line;
    });
    require(hinge, "load");
    require(lower, "lower_hinge");
    require(far, "far_support");
    require(roller, "roller");
    impose(lower, fixed);
    impose(far, fixed);
    if (d.lever) {
      // The lever's load point moves by `displacement`: F1 = F c / L on the hinge (eq. 19),
      // F2 = F (c + L) / L on the roller (eq. 20); its stiffness is set by the run (a penalty).
      Lever l;
      l.a = hinge;
      l.b = roller;
      l.axis = na;
      l.wa = d.lever_arm / L;
      l.wb = (d.lever_arm + L) / L;
      l.motion = motion(d.displacement);
      b.levers.push_back(l);
    } else {
      impose(hinge, motion(d.displacement));
      impose(roller, motion(-d.velocity_ratio * d.displacement));
    }
    pin(hinge, na, fixed);
    pin(lower, na, fixed);
    pin(far, na, fixed, wa);  // the rotation about the hinges' line
    s.load = hinge;
    s.roller = roller;
  }
  return s;
}

}  // namespace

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

  if (scene.tensile.enabled) {
    const TensileSpec& t = scene.tensile;
    TensileSetup ts;
    ts.axis = t.axis;
    ts.lateral[0] = (t.axis + 1) % 3;
    ts.lateral[1] = (t.axis + 2) % 3;
    Selector bottom, top;
    bottom.kind = top.kind = Selector::Kind::plane;
    bottom.axis = top.axis = t.axis;
    bottom.at = Selector::At::min;
    top.at = Selector::At::max;
    bottom.depth = top.depth = t.depth * 2 * ext.mean_radius;
    ts.bottom = select(bottom, p, ext);
    ts.top = select(top, p, ext);
    if (ts.bottom.empty() || ts.top.empty()) fail("tensile.depth", std::to_string(t.depth), "a layer that holds particles", "empty face");
    for (auto i : ts.bottom)
      if (std::binary_search(ts.top.begin(), ts.top.end(), i))
        fail("tensile.depth", std::to_string(t.depth), "thinner face layers", "the two faces overlap: the specimen is too short");
    Selector gauge;
    gauge.kind = Selector::Kind::box;
    gauge.relative = true;
    for (int a = 0; a < 3; ++a) {
      gauge.lo[a] = 0.5 - 0.5 * t.gauge;
      gauge.hi[a] = 0.5 + 0.5 * t.gauge;
    }
    ts.gauge = select(gauge, p, ext);
    if (ts.gauge.size() < 4) fail("tensile.gauge", std::to_string(t.gauge), "a larger central region", "too few particles in the gauge region");
    auto mean = [&](const std::vector<std::uint32_t>& g, int a) {
      double s = 0;
      for (auto i : g) s += p.x0[3 * i + a];
      return s / static_cast<double>(g.size());
    };
    ts.length = mean(ts.top, t.axis) - mean(ts.bottom, t.axis);
    ts.area = (ext.hi[ts.lateral[0]] - ext.lo[ts.lateral[0]]) * (ext.hi[ts.lateral[1]] - ext.lo[ts.lateral[1]]);
    ts.displacement = t.strain * ts.length;
    r.groups["bottom"] = ts.bottom;
    r.groups["top"] = ts.top;
    r.groups["gauge"] = ts.gauge;
    Motion pull;
    if (t.velocity && scene.solver == SolverKind::explicit_dynamics) {
      pull.kind = Motion::Kind::velocity;
      pull.value = *t.velocity;
    } else {
      pull.kind = Motion::Kind::displacement;
      pull.value = ts.displacement;
      pull.duration = duration;
      pull.profile = profile;
    }
    const auto up = b.add_motion(pull);
    const int entry = -2;
    for (auto i : ts.bottom)
      for (int d = 0; d < 6; ++d)
        if (d == t.axis || t.clamped) constrain(i, d, fixed, entry, "tensile");
    for (auto i : ts.top) {
      constrain(i, t.axis, up, entry, "tensile");
      if (t.clamped)
        for (int d = 0; d < 6; ++d)
          if (d != t.axis) constrain(i, d, fixed, entry, "tensile");
    }
    if (!t.clamped) {
      // Rigid-body motions left by sliding faces: lateral translations and the rotation about the
      // axis, held at two bottom particles.
      const int l0 = ts.lateral[0], l1 = ts.lateral[1];
      const double c0 = 0.5 * (ext.lo[l0] + ext.hi[l0]), c1 = 0.5 * (ext.lo[l1] + ext.hi[l1]);
      std::uint32_t a = ts.bottom[0], far = ts.bottom[0];
      double best = std::numeric_limits<double>::infinity();
      for (auto i : ts.bottom) {
        const double d = std::hypot(p.x0[3 * i + l0] - c0, p.x0[3 * i + l1] - c1);
        if (d < best) {
          best = d;
          a = i;
        }
      }
      double dmax = -1;
      for (auto i : ts.bottom) {
        const double d = std::fabs(p.x0[3 * i + l0] - p.x0[3 * a + l0]);
        if (d > dmax) {
          dmax = d;
          far = i;
        }
      }
      constrain(a, l0, fixed, entry, "tensile");
      constrain(a, l1, fixed, entry, "tensile");
      if (far != a) constrain(far, l1, fixed, entry, "tensile");
    }
    r.tensile = ts;
  }

  if (scene.delamination.enabled) r.delamination = resolve_delamination(scene, p, ext, b, profile, duration, r.groups, constrain);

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

  std::vector<SensorSpec> sensors = scene.sensors;
  if (r.delamination) {
    sensors.insert(sensors.begin(), SensorSpec{SensorSpec::Kind::force, "force_load", "load"});
    if (!r.delamination->roller.empty()) sensors.insert(sensors.begin() + 1, SensorSpec{SensorSpec::Kind::force, "force_roller", "roller"});
    bool energies = false;
    for (const auto& s : scene.sensors) energies = energies || s.kind == SensorSpec::Kind::energies;
    if (!energies) sensors.push_back(SensorSpec{SensorSpec::Kind::energies, "energy", ""});
  }
  if (scene.tensile.enabled) {
    sensors.insert(sensors.begin(), {SensorSpec{SensorSpec::Kind::force, "force_top", "top"},
                                     SensorSpec{SensorSpec::Kind::force, "force_bottom", "bottom"},
                                     SensorSpec{SensorSpec::Kind::displacement, "displacement_top", "top"}});
    bool energies = false;
    for (const auto& s : scene.sensors) energies = energies || s.kind == SensorSpec::Kind::energies;
    if (!energies) sensors.push_back(SensorSpec{SensorSpec::Kind::energies, "energy", ""});
  }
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
