#include "sfrc/dem/scenes/bending.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "sfrc/core/elasticity.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/dem/bonds/interface_links.hpp"
#include "sfrc/dem/bonds/interface_physics.hpp"
#include "sfrc/dem/measure/sensors.hpp"
#include "sfrc/io/h5.hpp"

namespace sfrc::dem {
namespace {

const std::vector<std::string> kAxes{"x", "y", "z"};
constexpr double kShearCorrection = 5.0 / 6.0;  // rectangular section (Timoshenko)

double component(V3 v, int a) { return a == 0 ? v.x : a == 1 ? v.y : v.z; }

class BendingSetup final : public SceneSetup {
 public:
  BendingSpec spec;
  BendingGeometry geometry;
  std::optional<InterfaceSpec> interface_settings;  // when the scene has interface links
  std::size_t link_count = 0;
  double link_area = 0;
  bool linear = false;  // a linear-static run: its state scales with the load

  std::vector<SeriesName> series() const override {
    return {{"deflection", "m"},   {"deflection_below", "m"}, {"force", "N"},        {"support_force", "N"}, {"broken_ratio", "1"},
            {"damaged_ratio", "1"}, {"broken_area", "m^2"}, {"dissipated", "J"},   {"external_work", "J"},
            {"broken_mode_ii_share", "1"}};
  }
  void record(const RecordPoint& point, double* values) const override {
    const BendingGeometry& g = geometry;
    const Model& model = point.model;
    const int a = g.load_axis;
    double broken = 0, damaged = 0, links = 0, area = 0, broken_mode_ii = 0;
    if (const InterfaceLinks* l = interface_links(model)) {
      links = static_cast<double>(l->size());
      for (std::size_t b = 0; b < l->size(); ++b) {
        broken += l->damage(b) >= 1.0;
        damaged += l->damage(b) > 0.0;
        if (l->damage(b) >= 1.0 && std::isfinite(l->onset_mode_ii_share(b))) broken_mode_ii += l->onset_mode_ii_share(b);
      }
      area = l->area();
    }
    const double measured[10] = {-mean_displacement(model.particles.x, model.particles.x0, g.load, a),
                                -mean_displacement(model.particles.x, model.particles.x0, g.below_load, a),
                                -component(point.recorder.last("force_load"), a),  // pushes along -load_axis
                                component(point.recorder.last("force_support"), a),
                                links > 0 ? broken / links : 0.0,
                                links > 0 ? damaged / links : 0.0,
                                broken * area,
                                model.dissipated(),
                                point.energies ? point.energies->external : 0.0,
                                broken > 0 ? broken_mode_ii / broken : 0.0};  // mean over the broken links
    std::copy(measured, measured + 10, values);
  }
  std::string status(const Recorder& rec) const override {
    return fmt::format(", F = {:.4g} N at {:.4g} mm, broken {:.2f} %", rec.get("force").values.back(),
                       1e3 * rec.get("deflection").values.back(), 100 * rec.get("broken_ratio").values.back());
  }
  void analyse(const Model& model, const ResolvedScene& scene, const std::vector<double>& reactions,
               Json& summary) override {
    Json j = Json::object();
    BendingGeometry& g = geometry;
    // The onset of the intact elastic model: its displacements and rotations scale with the
    // load, and so do the links' linearised openings at a fixed mode mix (onset_load_factor).
    const InterfaceLinks* links = interface_links(model);
    if (linear && links && links->intact() == links->size()) {
      const Particles& p = model.particles;
      std::vector<double> u(3 * p.size()), theta(3 * p.size());
      for (std::size_t i = 0; i < p.size(); ++i) {
        store3(&theta[3 * i], rotation_vector(load4(&p.q[4 * i])));  // from the reference orientation
        for (int a = 0; a < 3; ++a) u[3 * i + a] = p.x[3 * i + a] - p.x0[3 * i + a];
      }
      double lambda = std::numeric_limits<double>::infinity();
      std::size_t first = 0;
      for (std::size_t b = 0; b < links->size(); ++b) {
        const double l = links->onset_load_factor(p, b, u.data(), theta.data());
        if (l < lambda) {
          lambda = l;
          first = b;
        }
      }
      if (std::isfinite(lambda)) {
        V3 load{0, 0, 0}, moment{0, 0, 0};
        for (const ResolvedSensor& sensor : scene.sensors)
          if (sensor.spec.name == "force_load")
            resultant(sensor, model, scene.boundary, reactions, scene.loading_duration, load, moment);
        const double force = -component(load, g.load_axis);  // the loading line pushes along -load_axis
        const double deflection = -mean_displacement(model.particles.x, model.particles.x0, g.load, g.load_axis);
        g.onset_deflection = lambda * deflection;
        g.onset_force = lambda * force;
        const auto& ij = links->pairs();
        for (int a = 0; a < 3; ++a)
          g.onset_point[a] = 0.5 * (model.particles.x0[3 * ij[2 * first] + a] + model.particles.x0[3 * ij[2 * first + 1] + a]);
        j["onset_deflection"] = g.onset_deflection;
        j["onset_force"] = g.onset_force;
        j["onset_point"] = Json::Array{g.onset_point[0], g.onset_point[1], g.onset_point[2]};
      }
    }
    j["span"] = g.span;
    j["symmetry"] = g.symmetry;
    j["EI"] = g.EI;
    j["GA"] = g.GA;
    j["slope_euler_bernoulli"] = g.slope_euler_bernoulli;
    j["slope_timoshenko"] = g.slope_timoshenko;
    if (links) {
      j["links"] = static_cast<std::uint64_t>(links->size());
      link_count = links->size();
      link_area = links->area();
    }
    summary["bending"] = j;
  }
  void write_run(io::File& f) const override {
    io::Group g = f.create_group("bending");
    const BendingGeometry& s = geometry;
    g.set_attribute("length_axis", std::string(kAxes[s.length_axis]));
    g.set_attribute("load_axis", std::string(kAxes[s.load_axis]));
    g.set_attribute("symmetry", s.symmetry ? 1.0 : 0.0);
    g.set_attribute("length", s.length);
    g.set_attribute("width", s.width);
    g.set_attribute("thickness", s.thickness);
    g.set_attribute("span", s.span);
    g.set_attribute("displacement", spec.displacement);
    g.set_attribute("EI", s.EI);
    g.set_attribute("GA", s.GA);
    g.set_attribute("slope_euler_bernoulli", s.slope_euler_bernoulli);
    g.set_attribute("slope_timoshenko", s.slope_timoshenko);
    if (s.onset_deflection > 0) {
      g.set_attribute("onset_deflection", s.onset_deflection);
      g.set_attribute("onset_force", s.onset_force);
    }
    if (interface_settings) {
      g.set_attribute("G_Ic", interface_settings->G_Ic);
      g.set_attribute("G_IIc", interface_settings->G_IIc);
      g.set_attribute("normal_strength", interface_settings->normal_strength);
      g.set_attribute("shear_strength", interface_settings->shear_strength);
      g.set_attribute("links", static_cast<double>(link_count));
      g.set_attribute("link_area", link_area);
    }
  }
};

class BendingKind final : public SceneKind {
 public:
  BendingSpec spec;

  std::vector<std::string> group_names() const override { return {"load", "support", "symmetry", "below_load"}; }
  void read(const Config& c, const Scene&) override {
    const Config b = c.section("bending");
    BendingSpec& s = spec;
    s.length_axis = axis_index(b.choice("length_axis", "x", kAxes));
    s.load_axis = axis_index(b.choice("load_axis", "z", kAxes));
    if (s.load_axis == s.length_axis)
      b.fail("load_axis", "the load acts across the beam, not along it",
             "an axis other than length_axis (" + kAxes[s.length_axis] + ")");
    s.symmetry = b.boolean("symmetry", true);
    s.displacement = b.quantity("displacement", dim::length, Range::positive());
    s.line_width = b.number("line_width", 1.0, Range::closed(0.1, 20.0));
    s.support_inset = b.quantity("support_inset", "0 m", dim::length, Range::non_negative());
  }
  std::shared_ptr<SceneSetup> resolve(SceneResolution& r) const override;
};

// The phases' macroscopic moduli (E, G) as the scene gives them, or zeros.
void phase_moduli(const Scene& scene, std::array<double, 2>& E, std::array<double, 2>& G) {
  E = G = {0, 0};
  auto take = [](const std::optional<PhaseSpec>& p, double& e, double& g) {
    if (!p || !p->E || !p->nu) return;
    e = *p->E;
    g = *p->E / (2 * (1 + *p->nu));
  };
  if (scene.material) {
    take(scene.material, E[0], G[0]);
    E[1] = E[0];
    G[1] = G[0];
  } else {
    take(scene.matrix, E[0], G[0]);
    take(scene.fibre, E[1], G[1]);
  }
}

std::shared_ptr<SceneSetup> BendingKind::resolve(SceneResolution& r) const {
  const Scene& scene = r.scene;
  const Particles& p = r.particles;
  const Extent& ext = r.extent;
  const BendingSpec& d = spec;
  auto setup = std::make_shared<BendingSetup>();
  setup->spec = d;
  setup->linear = scene.solver == SolverKind::linear_static;
  if (const InterfaceSpec* links = interface_spec(scene.physics)) setup->interface_settings = *links;
  BendingGeometry& g = setup->geometry;
  const int L = d.length_axis, Z = d.load_axis, W = 3 - L - Z;
  g.length_axis = L;
  g.load_axis = Z;
  g.width_axis = W;
  g.symmetry = d.symmetry;
  g.length = ext.hi[L] - ext.lo[L];
  g.width = ext.hi[W] - ext.lo[W];
  g.thickness = ext.hi[Z] - ext.lo[Z];
  const double inf = std::numeric_limits<double>::infinity();
  double c_lo = inf, c_hi = -inf, z_lo = inf, z_hi = -inf;
  for (std::size_t i = 0; i < p.size(); ++i) {
    c_lo = std::min(c_lo, p.x0[3 * i + L]);
    c_hi = std::max(c_hi, p.x0[3 * i + L]);
    z_lo = std::min(z_lo, p.x0[3 * i + Z]);
    z_hi = std::max(z_hi, p.x0[3 * i + Z]);
  }
  const double w = d.line_width * 2 * ext.mean_radius;
  const double reach = d.symmetry ? g.length : 0.5 * g.length;  // from an end to the loading line
  if (!(d.support_inset + w < reach))
    throw Error(ErrorContext{scene.source, "bending.support_inset", fmt::format("{:.6g} m", d.support_inset),
                             fmt::format("[0, {:.6g}) m: the supports inside the specimen, short of the loading line",
                                         reach - w)},
                "the supports lie outside the beam or beyond its loading line");
  auto pick = [&](auto&& in) {
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (in(&p.x0[3 * i], p.radius[i])) out.push_back(static_cast<std::uint32_t>(i));
    return out;
  };
  auto require = [&](const std::vector<std::uint32_t>& group, const std::string& name) {
    if (group.empty())
      throw Error(ErrorContext{scene.source, "bending.line_width", fmt::format("{}", d.line_width),
                               "a width that holds particles"},
                  "the bending group '" + name + "' selects no particle");
  };
  const double mid = 0.5 * (c_lo + c_hi);
  auto lower = [&](const double* x) { return x[Z] <= z_lo + w; };
  auto upper = [&](const double* x) { return x[Z] >= z_hi - w; };
  // Supports: lower edge lines `support_inset` in from the far end (both ends without symmetry).
  auto near_end = [&](const double* x, double end, double dir) {
    return std::fabs(x[L] - (end - dir * d.support_inset)) <= w;
  };
  const auto far_support = pick([&](const double* x, double) { return lower(x) && near_end(x, c_hi, 1.0); });
  std::vector<std::uint32_t> near_support, load, plane;
  if (d.symmetry) {
    load = pick([&](const double* x, double) { return upper(x) && x[L] <= c_lo + w; });
    g.below_load = pick([&](const double* x, double) { return lower(x) && x[L] <= c_lo + w; });
    // The symmetry plane: the particles that touch the specimen's min face (within half a mean radius).
    plane = pick([&](const double* x, double radius) { return x[L] - radius <= ext.lo[L] + 0.5 * ext.mean_radius; });
    require(plane, "symmetry");
  } else {
    near_support = pick([&](const double* x, double) { return lower(x) && near_end(x, c_lo, -1.0); });
    load = pick([&](const double* x, double) { return upper(x) && std::fabs(x[L] - mid) <= 0.5 * w; });
    g.below_load = pick([&](const double* x, double) { return lower(x) && std::fabs(x[L] - mid) <= 0.5 * w; });
    require(near_support, "support (near end)");
  }
  require(far_support, "support");
  require(load, "load");
  require(g.below_load, "below_load");
  std::vector<std::uint32_t> supports = far_support;
  supports.insert(supports.end(), near_support.begin(), near_support.end());
  std::sort(supports.begin(), supports.end());
  r.groups["load"] = load;
  r.groups["support"] = supports;
  r.groups["below_load"] = g.below_load;
  if (!plane.empty()) r.groups["symmetry"] = plane;
  Boundary& b = r.boundary;
  Motion m;
  m.kind = Motion::Kind::displacement;
  m.value = -d.displacement;
  m.duration = r.duration;
  m.profile = r.profile;
  const std::uint16_t push = b.add_motion(m);
  for (auto i : load) r.constrain(i, Z, push, "bending");
  for (auto i : supports) r.constrain(i, Z, r.fixed, "bending");
  for (auto i : plane) {  // mirror plane normal to L: no displacement across it, no rotation about the in-plane axes
    r.constrain(i, L, r.fixed, "bending");
    r.constrain(i, 3 + W, r.fixed, "bending");
    r.constrain(i, 3 + Z, r.fixed, "bending");
  }
  // The rigid motions the lines leave free: across the width (and, without the symmetry plane,
  // along the length and the rotation about the load axis), held at the lines' middle particles.
  auto centre_of = [&](const std::vector<std::uint32_t>& group) {
    std::array<double, 3> c{0, 0, 0};
    for (auto i : group)
      for (int a = 0; a < 3; ++a) c[a] += p.x0[3 * i + a] / static_cast<double>(group.size());
    return nearest_member(group, p, c, {true, true, true});
  };
  const std::uint32_t load_pin = centre_of(load);
  r.constrain(load_pin, W, r.fixed, "bending");
  if (!d.symmetry) {
    r.constrain(load_pin, L, r.fixed, "bending");
    r.constrain(centre_of(far_support), W, r.fixed, "bending");
  }
  g.load = load;
  g.supports = supports;
  auto mean_along = [&](const std::vector<std::uint32_t>& group) {
    double s = 0;
    for (auto i : group) s += p.x0[3 * i + L] / static_cast<double>(group.size());
    return s;
  };
  g.span = d.symmetry ? 2 * (mean_along(far_support) - ext.lo[L]) : mean_along(far_support) - mean_along(near_support);
  std::array<double, 2> E{}, G{};
  phase_moduli(scene, E, G);
  if (E[0] > 0 && E[1] > 0) {
    bending_section(p, E, G, g);
    g.slope_euler_bernoulli = bending_slope(g.span, g.EI, 0.0, g.symmetry);
    g.slope_timoshenko = bending_slope(g.span, g.EI, g.GA, g.symmetry);
    spdlog::info("bending: span {:.4g} mm{}, {} loaded and {} supporting particles; beam theory of the section: "
                 "F/deflection {:.4g} N/mm (Euler-Bernoulli), {:.4g} N/mm (Timoshenko)",
                 1e3 * g.span, d.symmetry ? " (half modelled)" : "", load.size(), supports.size(),
                 1e-3 * g.slope_euler_bernoulli, 1e-3 * g.slope_timoshenko);
  }
  r.sensors.insert(r.sensors.begin(), SensorSpec{SensorSpec::Kind::force, "force_load", "load"});
  r.sensors.insert(r.sensors.begin() + 1, SensorSpec{SensorSpec::Kind::force, "force_support", "support"});
  add_energy_sensor(r.sensors);
  return setup;
}

SFRC_REGISTER(SceneKindRegistry, "bending", []() -> std::unique_ptr<SceneKind> { return std::make_unique<BendingKind>(); });

}  // namespace

void bending_section(const Particles& p, const std::array<double, 2>& E, const std::array<double, 2>& G,
                     BendingGeometry& g) {
  const Extent ext = extent(p);
  const int Z = g.load_axis, L = g.length_axis, W = 3 - L - Z;
  const double length = ext.hi[L] - ext.lo[L], b = ext.hi[W] - ext.lo[W], h = ext.hi[Z] - ext.lo[Z];
  const double volume = length * b * h;
  double spheres = 0;
  for (std::size_t i = 0; i < p.size(); ++i) spheres += p.radius[i] * p.radius[i] * p.radius[i];
  auto share = [&](std::size_t i) { return volume * p.radius[i] * p.radius[i] * p.radius[i] / spheres; };
  double ev = 0, evz = 0;  // the modulus-weighted centroid
  for (std::size_t i = 0; i < p.size(); ++i) {
    ev += E[p.phase[i] ? 1 : 0] * share(i);
    evz += E[p.phase[i] ? 1 : 0] * share(i) * p.x0[3 * i + Z];
  }
  const double zc = evz / ev;
  double moment = 0, e_moment = 0, g_volume = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v = share(i), dz = p.x0[3 * i + Z] - zc;
    const double w = v * (dz * dz + std::cbrt(v) * std::cbrt(v) / 12);  // the cube's second moment about zc
    moment += w;
    e_moment += E[p.phase[i] ? 1 : 0] * w;
    g_volume += G[p.phase[i] ? 1 : 0] * v;
  }
  g.EI = (b * h * h * h / 12) * e_moment / moment;
  g.GA = b * h * g_volume / volume;
}

double bending_slope(double span, double EI, double GA, bool symmetry) {
  const double compliance = span * span * span / (48 * EI) + (GA > 0 ? span / (4 * kShearCorrection * GA) : 0.0);
  return (symmetry ? 0.5 : 1.0) / compliance;
}

const BendingGeometry* bending_geometry(const ResolvedScene& scene) {
  const auto* setup = dynamic_cast<const BendingSetup*>(scene.setup.get());
  return setup ? &setup->geometry : nullptr;
}

}  // namespace sfrc::dem
