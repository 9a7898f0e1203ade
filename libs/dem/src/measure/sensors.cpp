#include "sfrc/dem/measure/sensors.hpp"

#include <algorithm>
#include <cmath>

#include "sfrc/core/error.hpp"
#include "sfrc/dem/bonds/interface_links.hpp"
#include "sfrc/io/h5.hpp"

namespace sfrc::dem {

namespace {
const char* const kDelaminationSeries[][2] = {{"displacement", "m"}, {"force", "N"},      {"crack_length", "m"},
                                              {"dissipated", "J"},   {"external_work", "J"}, {"force_1", "N"},
                                              {"force_2", "N"},      {"opening", "m"},       {"midspan_deflection", "m"}};

double component(V3 v, int a) { return a == 0 ? v.x : a == 1 ? v.y : v.z; }
}  // namespace

Recorder::Recorder(const ResolvedScene& scene) : scene_(scene) {
  series_.push_back({"time", "s", 1, {}});
  series_.push_back({"step", "1", 1, {}});
  for (const auto& s : scene.sensors) {
    switch (s.spec.kind) {
      case SensorSpec::Kind::force: series_.push_back({s.spec.name, "N", 3, {}}); break;
      case SensorSpec::Kind::moment: series_.push_back({s.spec.name, "N m", 3, {}}); break;
      case SensorSpec::Kind::displacement: series_.push_back({s.spec.name, "m", 3, {}}); break;
      case SensorSpec::Kind::rotation: series_.push_back({s.spec.name, "rad", 3, {}}); break;
      case SensorSpec::Kind::energies:
        for (const char* e : {"external", "elastic", "kinetic", "damped", "dissipated", "axial", "bending", "torsion", "shear",
                              "balance_error"})
          series_.push_back({s.spec.name + "_" + e, "J", 1, {}});
        break;
    }
  }
  if (scene.delamination)
    for (const auto& [name, units] : kDelaminationSeries) series_.push_back({name, units, 1, {}});
}


double crack_length(const DelaminationSetup& s, const Model& model) {
  const InterfaceLinks* links = nullptr;
  for (const auto& set : model.bonds)
    if (const auto* l = dynamic_cast<const InterfaceLinks*>(set.get())) links = l;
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

const Series& Recorder::get(const std::string& name) const {
  for (const auto& s : series_)
    if (s.name == name) return s;
  throw Error("no series named " + name);
}

V3 Recorder::last(const std::string& name) const {
  const Series& s = get(name);
  const std::size_t k = s.values.size();
  return {s.values[k - 3], s.values[k - 2], s.values[k - 1]};
}

void resultant(const ResolvedSensor& s, const Model& model, const Boundary& b, const std::vector<double>& reactions,
               double t, V3& force, V3& moment) {
  const Particles& p = model.particles;
  force = {0, 0, 0};
  moment = {0, 0, 0};
  auto add = [&](std::uint32_t i, int dof, double value) {
    V3 e{0, 0, 0};
    (&e.x)[dof % 3] = value;
    if (dof < 3) {
      force += e;
      moment += cross(load3(&p.x[3 * i]) - s.centre, e);
    } else {
      moment += e;
    }
  };
  for (auto k : s.constraints) add(b.constraints[k].particle, b.constraints[k].dof, reactions[k]);
  for (auto k : s.loads) add(b.loads[k].particle, b.loads[k].dof, b.loads[k].at(t));
}

void Recorder::record(double t, std::uint64_t step, const Model& model, const std::vector<double>& reactions,
                      const Energies* energies) {
  std::size_t k = 0;
  series_[k++].values.push_back(t);
  series_[k++].values.push_back(static_cast<double>(step));
  const Particles& p = model.particles;
  for (const auto& s : scene_.sensors) {
    if (s.spec.kind == SensorSpec::Kind::energies) {
      Energies e = energies ? *energies : Energies{};
      const double values[10] = {e.external,     e.elastic,       e.kinetic,     e.damped,     e.dissipated,
                                 e.bonds.axial,  e.bonds.bending, e.bonds.torsion, e.bonds.shear, e.balance_error()};
      for (double v : values) series_[k++].values.push_back(v);
      continue;
    }
    V3 v{0, 0, 0};
    if (s.spec.kind == SensorSpec::Kind::force || s.spec.kind == SensorSpec::Kind::moment) {
      V3 f, m;
      resultant(s, model, scene_.boundary, reactions, t, f, m);
      v = s.spec.kind == SensorSpec::Kind::force ? f : m;
    } else {
      for (auto i : s.members)
        v += s.spec.kind == SensorSpec::Kind::displacement ? load3(&p.x[3 * i]) - load3(&p.x0[3 * i])
                                                           : rotation_vector(load4(&p.q[4 * i]));
      v = (1.0 / static_cast<double>(s.members.size())) * v;
    }
    auto& vals = series_[k++].values;
    vals.insert(vals.end(), {v.x, v.y, v.z});
  }
  if (const auto& d = scene_.delamination) {
    // The conventions of libs/post/delamination.hpp (docs/validation.md, "Which length is which").
    const int a = d->normal_axis;
    const double f_load = component(last("force_load"), a);
    const double u_load = mean_displacement(p.x, p.x0, d->load, a);
    double F = 0, delta = 0, F1 = 0, F2 = 0, d1 = 0, d2 = 0;
    if (d->spec.test == "DCB") {
      F = f_load;  // pull on the upper arm
      delta = u_load;
    } else if (d->spec.test == "ELS") {
      F = -f_load;
      delta = -u_load;
    } else {
      const double L = d->spec.half_span, c = d->spec.lever_arm;
      if (!scene_.boundary.levers.empty()) {  // the lever's load, shared by eqs. 19-20
        F = scene_.boundary.levers[0].force(t, scene_.boundary.motions, p.x, p.x0);
        F1 = F * c / L;
        F2 = F * (c + L) / L;
      } else {
        F1 = f_load;                           // pull on the upper arm at the hinge (eq. 19)
        F2 = -component(last("force_roller"), a);  // push of the mid-span roller (eq. 20)
        F = F2 - F1;                           // the lever's balance: F1 + F = F2
      }
      d1 = u_load;                               // the lower hinge is held
      d2 = -mean_displacement(p.x, p.x0, d->roller, a);
      delta = (c / L) * d1 + ((c + L) / L) * d2;  // work-conjugate of F
    }
    const double values[9] = {delta, F, crack_length(*d, model), model.dissipated(), energies ? energies->external : 0.0,
                              F1, F2, d1, d2};
    for (double v : values) series_[k++].values.push_back(v);
  }
}

void Recorder::save(io::Group& g) const {
  for (const auto& s : series_) {
    const std::size_t n = s.values.size() / static_cast<std::size_t>(s.components);
    if (s.components == 1) g.write(s.name, s.values, {n}, s.units);
    else g.write(s.name, s.values, {n, static_cast<std::size_t>(s.components)}, s.units);
  }
}

void Recorder::load(const io::Group& g) {
  for (auto& s : series_) s.values = g.read<double>(s.name);
}

TensileResult analyse_tensile(const TensileSetup& t, const Model& model, double force_top, double force_bottom) {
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

void tensile_forces(const ResolvedScene& rs, const std::vector<double>& reactions, double& top, double& bottom) {
  const TensileSetup& t = *rs.tensile;
  top = bottom = 0;
  for (std::size_t k = 0; k < rs.boundary.constraints.size(); ++k) {
    const Constraint& c = rs.boundary.constraints[k];
    if (c.dof != t.axis) continue;
    if (std::binary_search(t.top.begin(), t.top.end(), c.particle)) top += reactions[k];
    else if (std::binary_search(t.bottom.begin(), t.bottom.end(), c.particle)) bottom += reactions[k];
  }
}

TensileResult solve_tensile_linear(Model& model, const Scene& scene, LinearReport* report) {
  const ResolvedScene rs = resolve_scene(scene, model, 1.0);
  if (!rs.tensile) throw Error("solve_tensile_linear: not a tensile scene");
  const Boundary& b = rs.boundary;
  const LinearSolution s = solve_linear(model, b, b.displacements(1.0), {}, scene.linear);
  apply_increment(model, s.u, s.theta);
  if (report) *report = s.report;
  double top = 0, bottom = 0;
  tensile_forces(rs, s.reactions, top, bottom);
  return analyse_tensile(*rs.tensile, model, top, bottom);
}

}  // namespace sfrc::dem
