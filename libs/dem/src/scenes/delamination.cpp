#include "sfrc/dem/scenes/delamination.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "sfrc/core/error.hpp"
#include "sfrc/dem/bonds/interface_links.hpp"
#include "sfrc/dem/bonds/interface_physics.hpp"
#include "sfrc/dem/measure/sensors.hpp"
#include "sfrc/dem/solvers/explicit.hpp"
#include "sfrc/io/h5.hpp"
#include "sfrc/io/run_schema.hpp"

namespace sfrc::dem {
namespace {

double component(V3 v, int a) { return a == 0 ? v.x : a == 1 ? v.y : v.z; }

class DelaminationSetup final : public SceneSetup {
 public:
  DelaminationSpec spec;
  InterfaceSpec links;
  DelaminationGeometry geometry;

  // The measurements in the conventions of libs/post/delamination.hpp (docs/validation.md,
  // "Which length is which"), as io::run_schema::kDelaminationSeries declares them.
  std::vector<SeriesName> series() const override {
    std::vector<SeriesName> out;
    for (const auto& [name, units] : io::run_schema::kDelaminationSeries) out.push_back({name, units});
    return out;
  }
  void record(const RecordPoint& point, double* values) const override {
    const DelaminationGeometry& g = geometry;
    const Model& model = point.model;
    const Particles& p = model.particles;
    const int a = g.normal_axis;
    const double f_load = component(point.recorder.last("force_load"), a);
    const double u_load = mean_displacement(p.x, p.x0, g.load, a);
    double F = 0, delta = 0, F1 = 0, F2 = 0, d1 = 0, d2 = 0;
    if (spec.test == "DCB") {
      F = f_load;  // pull on the upper arm
      delta = u_load;
    } else if (spec.test == "ELS") {
      F = -f_load;
      delta = -u_load;
    } else {
      const double L = spec.half_span, c = spec.lever_arm;
      if (!point.scene.boundary.levers.empty()) {  // the lever's load, shared by eqs. 19-20
        F = point.scene.boundary.levers[0].force(point.time, point.scene.boundary.motions, p.x, p.x0);
        F1 = F * c / L;
        F2 = F * (c + L) / L;
      } else {
        F1 = f_load;                           // pull on the upper arm at the hinge (eq. 19)
        F2 = -component(point.recorder.last("force_roller"), a);  // push of the mid-span roller (eq. 20)
        F = F2 - F1;                           // the lever's balance: F1 + F = F2
      }
      d1 = u_load;                               // the lower hinge is held
      d2 = -mean_displacement(p.x, p.x0, g.roller, a);
      delta = (c / L) * d1 + ((c + L) / L) * d2;  // work-conjugate of F
    }
    const double measured[9] = {delta, F, crack_length(g, model), model.dissipated(),
                              point.energies ? point.energies->external : 0.0, F1, F2, d1, d2};
    std::copy(measured, measured + 9, values);
  }
  std::string status(const Recorder& rec) const override {
    return fmt::format(", F = {:.4g} N, a = {:.4g} mm", rec.get("force").values.back(), 1e3 * rec.get("crack_length").values.back());
  }
  void write_run(io::File& f) const override {
    namespace attr = io::run_schema::delamination;
    io::Group g = f.create_group(attr::group);
    const DelaminationSpec& s = spec;
    const InterfaceSpec& i = links;
    const DelaminationGeometry& d = geometry;
    g.set_attribute(attr::test, s.test);
    g.set_attribute(attr::length, d.length);
    g.set_attribute(attr::width, d.width);
    g.set_attribute(attr::thickness, d.thickness);
    g.set_attribute(attr::crack_length, d.crack_length);
    g.set_attribute(attr::E, s.E);
    g.set_attribute(attr::nu, s.nu);
    g.set_attribute(attr::G_Ic, i.G_Ic);
    g.set_attribute(attr::G_IIc, i.G_IIc);
    g.set_attribute(attr::power, i.alpha);
    g.set_attribute(attr::law, i.benzeggagh_kenane ? "benzeggagh-kenane" : "power");
    g.set_attribute(attr::eta_bk, i.eta_bk);
    g.set_attribute(attr::free_length, d.free_length);
    g.set_attribute(attr::shear_modulus, s.shear_modulus);
    g.set_attribute(attr::half_span, s.half_span);
    g.set_attribute(attr::lever_arm, s.lever_arm);
    g.set_attribute(attr::velocity_ratio, s.velocity_ratio);
  }
};

class DelaminationKind final : public SceneKind {
 public:
  DelaminationSpec spec;

  void read(const Config& c, const Scene& scene) override {
    if (!interface_spec(scene.physics))
      c.fail("physics", "the delamination scene needs interface links", "physics: [beams, interface_links]");
    const Config d = c.section("delamination");
    DelaminationSpec& t = spec;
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
      if (t.lever && scene.solver == SolverKind::linear_static)
        d.fail("lever", "the MMB lever needs the explicit or the quasi-static solver",
               "solver: explicit or quasi-static, or lever: false with velocity_ratio");
    }
  }
  std::shared_ptr<SceneSetup> resolve(SceneResolution& r) const override;
};

// The supports and imposed displacements of DCB, ELS and MMB (delamination.hpp, DelaminationSpec).
// Load lines act on whole layers in the imposed direction only; one particle per loaded arm is
// pinned in the two other directions, so that the arms' ends rotate freely as beam theory has it.
std::shared_ptr<SceneSetup> DelaminationKind::resolve(SceneResolution& r) const {
  const Scene& scene = r.scene;
  const Particles& p = r.particles;
  const Extent& ext = r.extent;
  Boundary& b = r.boundary;
  const DelaminationSpec& d = spec;
  const InterfaceSpec& links = *interface_spec(scene.physics);
  auto setup = std::make_shared<DelaminationSetup>();
  setup->spec = d;
  setup->links = links;
  DelaminationGeometry& s = setup->geometry;
  const int length_axis = 0, normal_axis = links.axis, width_axis = 3 - length_axis - normal_axis;
  if (normal_axis == length_axis)
    throw Error(ErrorContext{scene.source, "interface_links.axis", "x", "y or z"},
                "the delamination scene runs along x: the interface normal must be another axis");
  s.length_axis = length_axis;
  s.normal_axis = normal_axis;
  s.x_min = ext.lo[length_axis];
  s.length = ext.hi[length_axis] - ext.lo[length_axis];
  s.width = ext.hi[width_axis] - ext.lo[width_axis];
  s.thickness = ext.hi[normal_axis] - ext.lo[normal_axis];
  s.crack_length = links.precrack_length;
  if (!(s.crack_length < s.length))
    throw Error(ErrorContext{scene.source, "interface_links.precrack.length", std::to_string(s.crack_length) + " m",
                             "[0, " + std::to_string(s.length) + ") m, shorter than the specimen"},
                "the pre-crack is as long as the specimen or longer");
  s.bin = 2 * ext.mean_radius;
  const double mid = ext.lo[normal_axis] + links.at * s.thickness;
  // Supports (ELS clamp) are layers of load_depth diameters; load lines and hinges are lines: the
  // particles whose centres lie within load_depth mean radii / 2 of the outermost centres, so
  // that a loaded arm end rotates (a layer one diameter deep held at one displacement acts as a
  // guide and stiffens the arm; docs/validation.md).
  const double depth = d.load_depth * 2 * ext.mean_radius;
  const double line = d.load_depth * 0.5 * ext.mean_radius;
  double c_lo = std::numeric_limits<double>::infinity(), c_hi = -c_lo, z_hi = -c_lo;
  for (std::size_t i = 0; i < p.size(); ++i) {
    c_lo = std::min(c_lo, p.x0[3 * i + length_axis]);
    c_hi = std::max(c_hi, p.x0[3 * i + length_axis]);
    z_hi = std::max(z_hi, p.x0[3 * i + normal_axis]);
  }
  auto pick = [&](auto&& in) {
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (in(&p.x0[3 * i], p.radius[i])) out.push_back(static_cast<std::uint32_t>(i));
    return out;
  };
  auto at_start = [&](const double* x, double) { return x[length_axis] <= c_lo + line; };
  auto at_end = [&](const double* x, double) { return x[length_axis] >= c_hi - line; };
  auto upper = [&](const double* x, double) { return x[normal_axis] > mid; };
  auto require = [&](const std::vector<std::uint32_t>& g, const std::string& name) {
    if (g.empty())
      throw Error(ErrorContext{scene.source, "delamination.load_depth", std::to_string(d.load_depth),
                               "a layer that holds particles"},
                  "the " + d.test + " group '" + name + "' selects no particle");
    r.groups[name] = g;
  };
  // The member nearest to the middle of the group's cross-section, pinned in the other directions
  // (or in `only` when given).
  auto pin = [&](const std::vector<std::uint32_t>& g, int motion_dof, std::uint16_t fixed, int only = -1) {
    std::array<double, 3> c{0, 0, 0};
    for (auto i : g)
      for (int a = 0; a < 3; ++a) c[a] += p.x0[3 * i + a] / static_cast<double>(g.size());
    const std::uint32_t best = nearest_member(g, p, c, {true, true, true});
    for (int a = 0; a < 3; ++a)
      if (a != motion_dof && (only < 0 || a == only)) r.constrain(best, a, fixed, "delamination");
  };
  const std::uint16_t fixed = b.add_motion({});
  auto motion = [&](double value) {
    Motion m;
    m.kind = Motion::Kind::displacement;
    m.value = value;
    m.duration = r.duration;
    m.profile = r.profile;
    return b.add_motion(m);
  };
  auto impose = [&](const std::vector<std::uint32_t>& g, std::uint16_t m) {
    for (auto i : g) r.constrain(i, normal_axis, m, "delamination");
  };
  if (d.test == "DCB") {
    const auto top = pick([&](const double* x, double r) { return at_start(x, r) && upper(x, r); });
    const auto bottom = pick([&](const double* x, double r) { return at_start(x, r) && !upper(x, r); });
    require(top, "load");
    require(bottom, "lower_arm_load");
    impose(top, motion(d.displacement));
    impose(bottom, motion(-d.displacement));
    pin(top, normal_axis, fixed);
    pin(bottom, normal_axis, fixed);
    // The two pins lie on one line along the normal: the far end holds the rotation about it.
    const auto far = pick(at_end);
    require(far, "far_end");
    pin(far, normal_axis, fixed, width_axis);
    s.load = top;
  } else if (d.test == "ELS") {
    const double free = d.free_length > 0 ? d.free_length : s.length - depth;
    s.free_length = free;
    if (free >= s.length)
      throw Error(ErrorContext{scene.source, "delamination.free_length", std::to_string(free) + " m",
                               "(0, " + std::to_string(s.length) + ") m"},
                  "the free length leaves no clamped part");
    const auto clamp = pick([&](const double* x, double) { return x[length_axis] >= s.x_min + free; });
    const auto load = pick(at_start);
    require(clamp, "clamp");
    require(load, "load");
    for (auto i : clamp)
      for (int a = 0; a < 6; ++a) r.constrain(i, a, fixed, "delamination");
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
      return x[normal_axis] + r >= z_hi + r - depth && std::fabs(x[length_axis] - (s.x_min + L)) <= line;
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
      l.axis = normal_axis;
      l.wa = d.lever_arm / L;
      l.wb = (d.lever_arm + L) / L;
      l.motion = motion(d.displacement);
      b.levers.push_back(l);
    } else {
      impose(hinge, motion(d.displacement));
      impose(roller, motion(-d.velocity_ratio * d.displacement));
    }
    pin(hinge, normal_axis, fixed);
    pin(lower, normal_axis, fixed);
    pin(far, normal_axis, fixed, width_axis);  // the rotation about the hinges' line
    s.load = hinge;
    s.roller = roller;
  }
  // The force sensors of the load (and roller), and the energies.
  r.sensors.insert(r.sensors.begin(), SensorSpec{SensorSpec::Kind::force, "force_load", "load"});
  if (!s.roller.empty()) r.sensors.insert(r.sensors.begin() + 1, SensorSpec{SensorSpec::Kind::force, "force_roller", "roller"});
  add_energy_sensor(r.sensors);
  return setup;
}

SFRC_REGISTER(SceneKindRegistry, "delamination",
              []() -> std::unique_ptr<SceneKind> { return std::make_unique<DelaminationKind>(); });

}  // namespace

double crack_length(const DelaminationGeometry& s, const Model& model) {
  const InterfaceLinks* links = interface_links(model);
  if (!links || links->size() == 0 || !(s.bin > 0)) return s.crack_length;
  // Broken and total links per bin of one mean diameter along the specimen, by the reference
  // midpoint of each link; the front is the first bin (from the loaded end) less than half broken.
  const Particles& p = model.particles;
  const auto bins = static_cast<std::size_t>(std::ceil(s.length / s.bin)) + 1;
  std::vector<double> total(bins, 0.0), broken(bins, 0.0);
  const auto& ij = links->pairs();
  for (std::size_t b = 0; b < links->size(); ++b) {
    const double x = 0.5 * (p.x0[3 * ij[2 * b] + s.length_axis] + p.x0[3 * ij[2 * b + 1] + s.length_axis]) - s.x_min;
    const auto k = std::min(bins - 1, static_cast<std::size_t>(std::max(0.0, x / s.bin)));
    total[k] += 1;
    broken[k] += links->damage(b) >= 1.0 ? 1.0 : 0.0;
  }
  for (std::size_t k = 0; k < bins; ++k)
    if (total[k] > 0 && broken[k] < 0.5 * total[k])
      return (static_cast<double>(k) + broken[k] / total[k]) * s.bin;
  return s.length;
}

const DelaminationGeometry* delamination_geometry(const ResolvedScene& scene) {
  const auto* setup = dynamic_cast<const DelaminationSetup*>(scene.setup.get());
  return setup ? &setup->geometry : nullptr;
}

}  // namespace sfrc::dem
