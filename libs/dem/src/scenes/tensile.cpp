#include "sfrc/dem/scenes/tensile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "sfrc/core/elasticity.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/dem/measure/sensors.hpp"
#include "sfrc/io/effective.hpp"
#include "sfrc/io/h5.hpp"

namespace sfrc::dem {
namespace {

const std::vector<std::string> kAxes{"x", "y", "z"};

struct TensileGeometry {
  int axis = 0, lateral[2] = {1, 2};
  std::vector<std::uint32_t> bottom, top, gauge;
  double length = 0;        // between the mean positions of the two faces (reference)
  double area = 0;          // lateral extent product (particle surfaces)
  double displacement = 0;  // imposed on the top face
};

// From the current state and the axial reactions of the two faces.
TensileResult analyse_faces(const TensileGeometry& t, const Model& model, double force_top, double force_bottom) {
  const Particles& p = model.particles;
  TensileResult r;
  r.length = t.length;
  r.area = t.area;
  r.force_top = force_top;
  r.force_bottom = force_bottom;
  double top = 0;
  for (auto i : t.top) top += p.x[3 * i + t.axis] - p.x0[3 * i + t.axis];
  double bottom = 0;
  for (auto i : t.bottom) bottom += p.x[3 * i + t.axis] - p.x0[3 * i + t.axis];
  r.displacement = top / static_cast<double>(t.top.size()) - bottom / static_cast<double>(t.bottom.size());
  r.stress = force_top / t.area;
  r.strain = r.displacement / t.length;
  r.E_faces = r.stress / r.strain;
  // Least-squares slopes du_a / dx_a over the central region.
  const int axes[3] = {t.axis, t.lateral[0], t.lateral[1]};
  const double m = static_cast<double>(t.gauge.size());
  for (int k = 0; k < 3; ++k) {
    const int a = axes[k];
    double sx = 0, su = 0;
    for (auto i : t.gauge) {
      sx += p.x0[3 * i + a];
      su += p.x[3 * i + a] - p.x0[3 * i + a];
    }
    const double mx = sx / m, mu = su / m;
    double sxx = 0, sxu = 0;
    for (auto i : t.gauge) {
      const double dx = p.x0[3 * i + a] - mx, du = p.x[3 * i + a] - p.x0[3 * i + a] - mu;
      sxx += dx * dx;
      sxu += dx * du;
    }
    r.strain_gauge[k] = sxx > 0 ? sxu / sxx : 0.0;
  }
  r.E = r.stress / r.strain_gauge[0];
  r.nu_lateral[0] = -r.strain_gauge[1] / r.strain_gauge[0];
  r.nu_lateral[1] = -r.strain_gauge[2] / r.strain_gauge[0];
  r.nu = 0.5 * (r.nu_lateral[0] + r.nu_lateral[1]);
  return r;
}

// The axial resultants of the top and bottom faces from the reactions.
void face_forces(const TensileGeometry& t, const Boundary& boundary, const std::vector<double>& reactions, double& top,
                 double& bottom) {
  top = bottom = 0;
  for (std::size_t k = 0; k < boundary.constraints.size(); ++k) {
    const Constraint& c = boundary.constraints[k];
    if (c.dof != t.axis) continue;
    if (std::binary_search(t.top.begin(), t.top.end(), c.particle)) top += reactions[k];
    else if (std::binary_search(t.bottom.begin(), t.bottom.end(), c.particle)) bottom += reactions[k];
  }
}

Json result_json(const TensileResult& r) {
  Json j = Json::object();
  j["E"] = r.E;
  j["E_faces"] = r.E_faces;
  j["nu"] = r.nu;
  j["nu_lateral"] = Json::Array{r.nu_lateral[0], r.nu_lateral[1]};
  j["stress"] = r.stress;
  j["strain"] = r.strain;
  j["strain_gauge"] = Json::Array{r.strain_gauge[0], r.strain_gauge[1], r.strain_gauge[2]};
  j["force_top"] = r.force_top;
  j["force_bottom"] = r.force_bottom;
  j["length"] = r.length;
  j["area"] = r.area;
  return j;
}

class TensileSetup final : public SceneSetup {
 public:
  TensileSpec spec;
  TensileGeometry geometry;
  TensileResult result;

  double loading_time() const override { return spec.velocity ? geometry.displacement / *spec.velocity : 0.0; }
  double probe_displacement(const Motion&) const override { return geometry.displacement; }
  // The first longitudinal mode of the bar held at both faces: T1 = 2 L sqrt(rho / E), with E
  // from the static probe.
  double fundamental_period(const Model& model, const ResolvedScene& probe, const std::vector<double>& reactions) const override {
    double force = 0, bottom = 0, mass = 0;
    face_forces(geometry, probe.boundary, reactions, force, bottom);
    for (double m : model.particles.mass) mass += m;
    const Extent ext = extent(model.particles);
    const int a = geometry.axis;
    const double E = force / geometry.area / spec.strain;
    const double rho = mass / (geometry.area * (ext.hi[a] - ext.lo[a]));
    return 2 * geometry.length * std::sqrt(rho / E);
  }
  std::string status(const Recorder& rec) const override {
    const V3 F = rec.last("force_top");
    return fmt::format(", F = {:.4g} N", (&F.x)[geometry.axis]);
  }
  void analyse(const Model& model, const ResolvedScene& rs, const std::vector<double>& reactions, Json& summary) override {
    double top = 0, bottom = 0;
    face_forces(geometry, rs.boundary, reactions, top, bottom);
    result = analyse_faces(geometry, model, top, bottom);
    summary["tensile"] = result_json(result);
    spdlog::info("tensile along {}: E = {:.5g} GPa (central strain; {:.5g} GPa from the faces); nu = {:.4f} ({:.4f}, {:.4f}); "
                 "top/bottom force {:.5g} / {:.5g} N",
                 "xyz"[geometry.axis], result.E / 1e9, result.E_faces / 1e9, result.nu, result.nu_lateral[0],
                 result.nu_lateral[1], result.force_top, result.force_bottom);
  }
  void write_run(io::File& f) const override {
    const TensileResult& r = result;
    io::Group g = f.create_group("result");
    g.set_attribute("E", r.E);
    g.set_attribute("E_faces", r.E_faces);
    g.set_attribute("nu", r.nu);
    g.set_attribute("nu_lateral", std::vector<double>{r.nu_lateral[0], r.nu_lateral[1]});
    g.set_attribute("stress", r.stress);
    g.set_attribute("strain", r.strain);
    g.set_attribute("strain_gauge", std::vector<double>{r.strain_gauge[0], r.strain_gauge[1], r.strain_gauge[2]});
    g.set_attribute("force_top", r.force_top);
    g.set_attribute("force_bottom", r.force_bottom);
    g.set_attribute("length", r.length);
    g.set_attribute("area", r.area);
  }
  bool writes_effective() const override { return true; }
  // The tensile result in the effective-properties table (C unknown: NaN).
  void write_effective(io::File& f, const Model& model, const std::string& solver, double seconds) const override {
    const TensileResult& tr = result;
    io::EffectiveResult r;
    r.model = "dem";
    for (auto& row : r.C) row.fill(std::numeric_limits<double>::quiet_NaN());
    const int a = geometry.axis;
    const int l0 = geometry.lateral[0], l1 = geometry.lateral[1];
    r.attributes.emplace_back(fmt::format("E{}{}", a + 1, a + 1), tr.E);
    auto nu_name = [](int i, int j) { return fmt::format("nu{}{}", std::min(i, j) + 1, std::max(i, j) + 1); };
    if (l0 > a) r.attributes.emplace_back(nu_name(a, l0), tr.nu_lateral[0]);
    if (l1 > a) r.attributes.emplace_back(nu_name(a, l1), tr.nu_lateral[1]);
    r.attributes.emplace_back("E_faces", tr.E_faces);
    r.attributes.emplace_back("nu_mean", tr.nu);
    r.attributes.emplace_back("particles", static_cast<double>(model.size()));
    r.attributes.emplace_back("bonds", static_cast<double>(model.bond_count()));
    r.attributes.emplace_back("seconds", seconds);
    io::write_effective(f, r);
    io::Group g = f.group("effective/dem");
    g.set_attribute("solver", solver);
    g.set_attribute("axis", std::string(1, "xyz"[a]));
  }
};

class TensileKind final : public SceneKind {
 public:
  TensileSpec spec;

  void read(const Config& c, const Scene&) override {
    if (const auto t = c.optional_section("tensile")) {
      spec.axis = axis_index(t->choice("axis", "x", kAxes));
      spec.strain = t->number("strain", 1e-4, Range::open_closed(0.0, 0.1));
      if (t->has("velocity")) spec.velocity = t->quantity("velocity", dim::velocity, Range::positive());
      spec.clamped = t->choice("faces", "sliding", {"sliding", "clamped"}) == "clamped";
      spec.depth = t->number("depth", 1.0, Range::open_closed(0.0, 20.0));
      spec.gauge = t->number("gauge", 0.5, Range::open_closed(0.0, 1.0));
    }
  }
  std::vector<std::string> group_names() const override { return {"bottom", "top", "gauge"}; }
  bool measures_moduli() const override { return true; }
  std::shared_ptr<SceneSetup> resolve(SceneResolution& r) const override;
};

std::shared_ptr<SceneSetup> TensileKind::resolve(SceneResolution& r) const {
  const TensileSpec& t = spec;
  const Particles& p = r.particles;
  const Extent& ext = r.extent;
  auto fail = [&](const std::string& field, const std::string& value, const std::string& allowed, const std::string& problem) {
    throw Error(ErrorContext{r.scene.source, field, value, allowed}, problem);
  };
  auto setup = std::make_shared<TensileSetup>();
  setup->spec = t;
  TensileGeometry& ts = setup->geometry;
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
  if (t.velocity && r.scene.solver == SolverKind::explicit_dynamics) {
    pull.kind = Motion::Kind::velocity;
    pull.value = *t.velocity;
  } else {
    pull.kind = Motion::Kind::displacement;
    pull.value = ts.displacement;
    pull.duration = r.duration;
    pull.profile = r.profile;
  }
  const auto up = r.boundary.add_motion(pull);
  for (auto i : ts.bottom)
    for (int d = 0; d < 6; ++d)
      if (d == t.axis || t.clamped) r.constrain(i, d, r.fixed, "tensile");
  for (auto i : ts.top) {
    r.constrain(i, t.axis, up, "tensile");
    if (t.clamped)
      for (int d = 0; d < 6; ++d)
        if (d != t.axis) r.constrain(i, d, r.fixed, "tensile");
  }
  if (!t.clamped) {
    // Rigid-body motions left by sliding faces: lateral translations and the rotation about the
    // axis, held at two bottom particles.
    const int l0 = ts.lateral[0], l1 = ts.lateral[1];
    const double c0 = 0.5 * (ext.lo[l0] + ext.hi[l0]), c1 = 0.5 * (ext.lo[l1] + ext.hi[l1]);
    std::array<double, 3> centre{0, 0, 0};
    centre[l0] = c0;
    centre[l1] = c1;
    std::array<bool, 3> lateral{false, false, false};
    lateral[l0] = lateral[l1] = true;
    const std::uint32_t a = nearest_member(ts.bottom, p, centre, lateral);
    std::uint32_t far = ts.bottom[0];
    double dmax = -1;
    for (auto i : ts.bottom) {
      const double d = std::fabs(p.x0[3 * i + l0] - p.x0[3 * a + l0]);
      if (d > dmax) {
        dmax = d;
        far = i;
      }
    }
    r.constrain(a, l0, r.fixed, "tensile");
    r.constrain(a, l1, r.fixed, "tensile");
    if (far != a) r.constrain(far, l1, r.fixed, "tensile");
  }
  r.sensors.insert(r.sensors.begin(), {SensorSpec{SensorSpec::Kind::force, "force_top", "top"},
                                       SensorSpec{SensorSpec::Kind::force, "force_bottom", "bottom"},
                                       SensorSpec{SensorSpec::Kind::displacement, "displacement_top", "top"}});
  add_energy_sensor(r.sensors);
  return setup;
}

SFRC_REGISTER(SceneKindRegistry, "tensile", []() -> std::unique_ptr<SceneKind> { return std::make_unique<TensileKind>(); });

}  // namespace

Scene tensile_scene(const TensileSpec& spec, const LinearSettings& linear) {
  Scene s;
  s.name = "tensile";
  auto kind = std::make_shared<TensileKind>();
  kind->spec = spec;
  s.kind = kind;
  s.linear = linear;
  return s;
}

TensileResult solve_tensile_linear(Model& model, const Scene& scene, LinearReport* report) {
  const ResolvedScene rs = resolve_scene(scene, model, 1.0);
  const auto* setup = dynamic_cast<const TensileSetup*>(rs.setup.get());
  if (!setup) throw Error("solve_tensile_linear: not a tensile scene");
  const Boundary& b = rs.boundary;
  const LinearSolution s = solve_linear(model, b, b.displacements(1.0), {}, scene.linear);
  apply_increment(model, s.u, s.theta);
  if (report) *report = s.report;
  double top = 0, bottom = 0;
  face_forces(setup->geometry, b, s.reactions, top, bottom);
  return analyse_faces(setup->geometry, model, top, bottom);
}

}  // namespace sfrc::dem
