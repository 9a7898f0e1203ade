#include "sfrc/dem/measure/sensors.hpp"

#include <algorithm>
#include <cmath>

#include "sfrc/core/error.hpp"
#include "sfrc/io/h5.hpp"

namespace sfrc::dem {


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
  if (scene.setup)
    for (const auto& [name, units] : scene.setup->series()) series_.push_back({name, units, 1, {}});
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
  if (scene_.setup) {
    const std::size_t extra = series_.size() - k;
    std::vector<double> values(extra, 0.0);
    scene_.setup->record(RecordPoint{t, model, scene_, reactions, energies, *this}, values.data());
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

}  // namespace sfrc::dem
