#include <chrono>

#include "run_parts.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/hash.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/io/schema.hpp"

namespace sfrc::dem::run_parts {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

Inputs read_inputs(const Scene& scene, const RunOptions& o) {
  Inputs in;
  bool have_specimen = false;
  for (const auto& path : o.inputs) {
    const std::string kind = io::file_kind(path);
    if ((kind == "packing" || kind == "model") && !have_specimen) {
      in.specimen = read_specimen(path);
      have_specimen = true;
    } else if (kind == "calibration" && !in.calibration) {
      in.calibration = read_calibration(path);
    } else {
      throw Error(ErrorContext{path, "@kind", kind, "one 'packing' or 'model' file, and at most one 'calibration' file"},
                  "wrong kind of input file");
    }
    in.files.push_back(path);
  }
  if (!have_specimen)
    throw Error(ErrorContext{"", "inputs", "", "a 'packing' (sfrc-pack) or 'model' (sfrc-phases) file"},
                "no specimen among the inputs");
  if (!scene.calibration.empty()) {
    if (in.calibration)
      throw Error(ErrorContext{scene.source, "calibration", scene.calibration, "one calibration"},
                  "a calibration is given both as an input file and in the configuration");
    in.calibration = read_calibration(scene.calibration);
    in.files.push_back(scene.calibration);
  }
  return in;
}

Materials resolve_materials(const Scene& s, const Inputs& in) {
  Materials m;
  const CalibrationTable* cal = in.calibration ? &*in.calibration : nullptr;
  if (s.material) {
    const ResolvedPhase p = resolve_phase(*s.material, cal, s.source);
    m.phases = {p};
    m.laws = {p.law, p.law, p.law};
    m.densities = {p.density, p.density};
  } else {
    if (!s.fibre && in.specimen.has_phases)
      throw Error(ErrorContext{s.source, "fibre", "", "a fibre phase for a model with phases"}, "missing fibre phase");
    const ResolvedPhase a = resolve_phase(*s.matrix, cal, s.source);
    const ResolvedPhase b = s.fibre ? resolve_phase(*s.fibre, cal, s.source) : a;
    m.phases = {a, b};
    m.laws = bond_kind_laws(a.law, b.law, s.interface);
    m.densities = {a.density, b.density};
  }
  for (const auto& p : m.phases)
    if (!p.note.empty()) spdlog::warn("{}", p.note);
  if (s.solver == SolverKind::explicit_dynamics)
    for (std::size_t k = 0; k < m.phases.size(); ++k)
      if (!(m.densities[k] > 0))
        throw Error(ErrorContext{s.source, (s.material ? s.material->field : k == 0 ? s.matrix->field : s.fibre->field) + ".density",
                                 "", "(0, inf) kg/m^3"},
                    "the explicit solver needs the density of every phase");
  return m;
}

std::string state_hash(const RunOptions& o, const std::vector<std::string>& files) {
  Sha256 h;
  h.update(o.config_yaml);
  for (const auto& f : files) h.update(sha256_file(f));
  return h.hex();
}

}  // namespace sfrc::dem::run_parts
