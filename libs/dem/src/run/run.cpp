#include "sfrc/dem/run/run.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "sfrc/core/error.hpp"
#include "sfrc/core/hash.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/core/progress.hpp"
#include "sfrc/dem/bonds/interface_physics.hpp"
#include "sfrc/dem/solvers/quasi_static.hpp"
#include "sfrc/dem/measure/sensors.hpp"
#include "sfrc/dem/model/state.hpp"
#include "sfrc/io/effective.hpp"
#include "sfrc/io/h5.hpp"
#include "sfrc/io/schema.hpp"
#include "sfrc/io/xdmf.hpp"

namespace fs = std::filesystem;

namespace sfrc::dem {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_signal(int) { g_interrupted = 1; }

struct SignalGuard {
  void (*previous_int)(int);
  void (*previous_term)(int);
  SignalGuard() {
    g_interrupted = 0;
    previous_int = std::signal(SIGINT, on_signal);
    previous_term = std::signal(SIGTERM, on_signal);
  }
  ~SignalGuard() {
    std::signal(SIGINT, previous_int);
    std::signal(SIGTERM, previous_term);
  }
};

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// --- inputs and materials ----------------------------------------------------------------------
struct Inputs {
  Specimen specimen;
  std::optional<CalibrationTable> calibration;
  std::vector<std::string> files;
};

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

struct Materials {
  std::vector<BeamLaw> laws;
  std::array<double, 2> densities{0, 0};
  std::vector<ResolvedPhase> phases;
};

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

// --- frames --------------------------------------------------------------------------------------
void write_frame(io::Group& g, const Model& model, double t, std::uint64_t step, bool dynamic) {
  const Particles& p = model.particles;
  const std::size_t n = p.size();
  g.set_attribute("time", t);
  g.set_attribute("step", static_cast<std::int64_t>(step));
  g.write("position", p.x, {n, 3}, "m");
  std::vector<float> u(3 * n), q(4 * n);
  for (std::size_t k = 0; k < 3 * n; ++k) u[k] = static_cast<float>(p.x[k] - p.x0[k]);
  for (std::size_t k = 0; k < 4 * n; ++k) q[k] = static_cast<float>(p.q[k]);
  g.write("displacement", u, {n, 3}, "m");
  g.write("orientation", q, {n, 4}, "1");
  if (dynamic) {
    std::vector<float> v(3 * n);
    for (std::size_t k = 0; k < 3 * n; ++k) v[k] = static_cast<float>(p.v[k]);
    g.write("velocity", v, {n, 3}, "m/s");
  }
  // Per-bond arrays over all bonds (the order of /model/bonds/pairs), zero for the other sets.
  const std::size_t m = model.bond_count();
  std::size_t offset = 0;
  for (const auto& set : model.bonds) {
    for (const auto& a : set->outputs(p)) {
      std::vector<float> v(m, 0.0f);
      std::copy(a.values.begin(), a.values.end(), v.begin() + static_cast<std::ptrdiff_t>(offset));
      g.write("bond_" + a.name, v, {m}, a.units);
    }
    offset += set->size();
  }
}

void copy_frame(const io::Group& from, io::Group& to) {
  to.set_attribute("time", from.attribute_number("time"));
  to.set_attribute("step", static_cast<std::int64_t>(from.attribute_number("step")));
  for (const auto& name : from.children()) {
    io::Shape shape;
    const io::Group::Info info = from.info(name);
    if (info.type == io::ElementType::f64) {
      const auto v = from.read<double>(name, {}, "", &shape);
      to.write(name, v, shape, from.units(name));
    } else {
      const auto v = from.read<float>(name, {}, "", &shape);
      to.write(name, v, shape, from.units(name));
    }
  }
}

// ParaView: particles (Polyvertex) and bonds (Polyline) as two temporal collections.
void write_xdmf_series(const std::string& xdmf, const std::string& h5, const Model& model,
                       const std::vector<double>& times, bool dynamic) {
  const std::size_t n = model.size();
  const std::string file = fs::path(h5).filename().string();
  std::ostringstream s;
  s.precision(17);
  s << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"3.0\">\n  <Domain>\n";
  auto item = [&](const std::string& path, const std::string& dims, const std::string& type, int precision) {
    s << "          <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type << "\" Precision=\"" << precision
      << "\" Format=\"HDF\">" << file << ":" << path << "</DataItem>\n";
  };
  auto attribute = [&](const std::string& name, const std::string& path, const std::string& kind, const std::string& dims,
                       const std::string& center, int precision, const std::string& type = "Float") {
    s << "        <Attribute Name=\"" << name << "\" AttributeType=\"" << kind << "\" Center=\"" << center << "\">\n";
    item(path, dims, type, precision);
    s << "        </Attribute>\n";
  };
  const std::size_t m = model.bond_count();
  for (int part = 0; part < (m ? 2 : 1); ++part) {
    s << "    <Grid Name=\"" << (part == 0 ? "particles" : "bonds") << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t f = 0; f < times.size(); ++f) {
      const std::string fr = fmt::format("/frames/{:06d}", f);
      s << "      <Grid Name=\"" << (part == 0 ? "particles" : "bonds") << "\" GridType=\"Uniform\">\n"
        << "        <Time Value=\"" << times[f] << "\"/>\n";
      if (part == 0) {
        s << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n";
      } else {
        s << "        <Topology TopologyType=\"Polyline\" NumberOfElements=\"" << m << "\" NodesPerElement=\"2\">\n";
        item("/model/bonds/pairs", std::to_string(m) + " 2", "UInt", 4);
        s << "        </Topology>\n";
      }
      s << "        <Geometry GeometryType=\"XYZ\">\n";
      item(fr + "/position", std::to_string(n) + " 3", "Float", 8);
      s << "        </Geometry>\n";
      if (part == 0) {
        attribute("radius", "/model/particles/radius", "Scalar", std::to_string(n), "Node", 8);
        attribute("phase", "/model/particles/phase", "Scalar", std::to_string(n), "Node", 1, "UChar");
        attribute("displacement", fr + "/displacement", "Vector", std::to_string(n) + " 3", "Node", 4);
        if (dynamic) attribute("velocity", fr + "/velocity", "Vector", std::to_string(n) + " 3", "Node", 4);
      } else {
        for (const auto& set : model.bonds)
          for (const auto& a : set->outputs(model.particles))
            attribute(a.name, fr + "/bond_" + a.name, "Scalar", std::to_string(m), "Cell", 4);
      }
      s << "      </Grid>\n";
    }
    s << "    </Grid>\n";
  }
  s << "  </Domain>\n</Xdmf>\n";
  io::write_text_atomic(xdmf, s.str());
}

void write_model_info(io::File& f, const Model& model, const Specimen& sp) {
  const Particles& p = model.particles;
  const std::size_t n = p.size();
  io::Group g = f.create_group("model/particles");
  g.write("reference_position", p.x0, {n, 3}, "m");
  g.write("radius", p.radius, {n}, "m");
  g.write("mass", p.mass, {n}, "kg");
  g.write("phase", p.phase, {n}, "1");
  g.write("input_index", p.id, {n}, "1");
  io::Group b = f.create_group("model/bonds");
  std::vector<std::uint32_t> pairs;
  std::vector<std::uint8_t> kind;
  for (const auto& set : model.bonds) {
    pairs.insert(pairs.end(), set->pairs().begin(), set->pairs().end());
    for (std::size_t k = 0; k < set->size(); ++k) kind.push_back(set->kind(k));
  }
  if (!pairs.empty()) {
    b.write("pairs", pairs, {pairs.size() / 2, 2}, "1");
    if (kind.size() == pairs.size() / 2) b.write("kind", kind, {kind.size()}, "1");
  }
  f.group("model").set_attribute("source", sp.source);
}

std::string state_hash(const RunOptions& o, const std::vector<std::string>& files) {
  Sha256 h;
  h.update(o.config_yaml);
  for (const auto& f : files) h.update(sha256_file(f));
  return h.hex();
}

// The lever's compliance C (load-point displacement per newton) from the linear response `st`
// to its unit loads; an error when the lever's groups do not move.
double lever_compliance(const Lever& l, const Model& model, const LinearSolution& st, const Scene& scene) {
  std::vector<double> x = model.particles.x0;
  for (std::size_t k = 0; k < x.size(); ++k) x[k] += st.u[k];
  const double C = l.displacement(x, model.particles.x0);
  if (!(C > 0))
    throw Error(ErrorContext{scene.source, "delamination", "", "a lever with a positive compliance"},
                "the lever's groups do not move under its load");
  return C;
}

// The checkpoint to resume from (--resume), checked against this run's configuration and inputs;
// none, with a warning, when the work folder has none.
std::optional<io::File> checkpoint_to_resume(const std::string& checkpoint, const std::string& hash,
                                             const std::string& work) {
  if (!fs::exists(checkpoint)) {
    spdlog::warn("no checkpoint in {}: starting from the beginning", work);
    return std::nullopt;
  }
  io::File cf = io::File::open_read(checkpoint);
  if (cf.attribute_string("state_hash") != hash)
    throw Error(ErrorContext{checkpoint, "@state_hash", "", "the configuration and inputs of the interrupted run"},
                "the checkpoint belongs to another configuration or other inputs: run without --resume");
  return cf;
}

// Writes a checkpoint (complete or not at all): the run's state hash, the solver's own
// attributes (`attributes(file)`), its state and the series recorded so far.
template <class Solver, class Attributes>
void write_checkpoint(const std::string& path, const std::string& hash, const Solver& solver, const Recorder& rec,
                      Attributes attributes) {
  io::OutputFile cf(path);
  cf.file().set_attribute("state_hash", hash);
  attributes(cf.file());
  io::Group g = cf.file().create_group("checkpoint");
  solver.save(g);
  io::Group series = cf.file().create_group("series");
  rec.save(series);
  cf.commit();
}

std::string frame_file(const std::string& work, std::uint64_t step) {
  return (fs::path(work) / fmt::format("frame_{:012d}.h5", step)).string();
}

}  // namespace

std::string work_folder(const std::string& output) {
  const fs::path p(output);
  return (p.parent_path() / ("." + p.filename().string() + ".work")).string();
}

Json run_scene(const Scene& scene, const RunOptions& o) {
  const double t_start = now();
  const Inputs in = read_inputs(scene, o);
  const Materials mat = resolve_materials(scene, in);
  BuildReport br;
  BuildOptions bo = scene.build;
  for (const auto& physics : scene.physics.physics) physics->configure_build(in.specimen, bo);
  Model model = build_model(in.specimen, mat.laws, mat.densities, bo, &br);
  std::vector<std::pair<std::string, Json>> physics_json;
  for (std::size_t k = 0; k < scene.physics.names.size(); ++k) {
    Json j = scene.physics.physics[k]->add_bonds(PhysicsBuild{in.specimen, mat.laws, br, scene.source}, model);
    if (j.is_object()) physics_json.emplace_back(scene.physics.names[k], std::move(j));
  }
  if (br.dropped_particles)
    spdlog::warn("{} particles in {} clusters not bonded to the specimen dropped", br.dropped_particles, br.dropped_clusters);
  if (br.dropped_periodic)
    spdlog::info("{} bonds across the periodic faces of {} dropped: the specimen is a free block", br.dropped_periodic,
                 in.specimen.source);
  spdlog::info("{} particles, {} beams ({} matrix, {} fibre, {} interface); {:.0f} MiB of model state", br.particles, br.bonds,
               br.bonds_by_kind[0], br.bonds_by_kind[1], br.bonds_by_kind[2], static_cast<double>(br.bytes) / 1048576.0);
  for (std::size_t k = 0; k < mat.phases.size(); ++k)
    spdlog::info("phase {}: E_mu = {:.5g} GPa, r_mu = {:.4g}, nu_mu = {}{}", mat.phases[k].name, mat.phases[k].law.E / 1e9,
                 mat.phases[k].law.r, mat.phases[k].law.nu,
                 mat.phases[k].calibrated ? fmt::format(" (from E = {:.4g} GPa, nu = {:.4f} by {})", mat.phases[k].E_target / 1e9,
                                                        mat.phases[k].nu_used, in.calibration->source)
                                          : "");
  const bool dynamic = scene.solver == SolverKind::explicit_dynamics;
  Json summary = Json::object();
  summary["solver"] = solver_name(scene.solver);
  summary["scene"] = scene.name;
  summary["particles"] = static_cast<std::uint64_t>(br.particles);
  summary["bonds"] = static_cast<std::uint64_t>(br.bonds);
  summary["dropped_periodic_bonds"] = static_cast<std::uint64_t>(br.dropped_periodic);
  summary["dropped_particles"] = static_cast<std::uint64_t>(br.dropped_particles);
  Json phases = Json::array();
  for (const auto& p : mat.phases) {
    Json j = Json::object();
    j["name"] = p.name;
    j["E_mu"] = p.law.E;
    j["r_mu"] = p.law.r;
    j["nu_mu"] = p.law.nu;
    if (p.calibrated) {
      j["nu_target"] = p.nu_target;
      j["nu_used"] = p.nu_used;
      if (!p.note.empty()) j["note"] = p.note;
    }
    phases.push_back(j);
  }
  summary["phases"] = phases;
  for (const auto& [name, j] : physics_json) summary[name] = j;

  // Loading time: static solvers use a pseudo-time of 1; explicit from the scene, the loading
  // time its kind imposes (a tensile velocity), or a number of fundamental periods.
  double duration = 1.0, T1 = 0;
  std::vector<double> static_shape;  // [n][6] static response to the prescribed motions (damping reference)
  double lever_stiffness = 0;        // N/m, the MMB lever's penalty (from the static probe)
  if (dynamic) {
    const ResolvedScene probe = resolve_scene(scene, model, 1.0);
    if (scene.loading.duration > 0) {
      duration = scene.loading.duration;
    } else if (probe.setup->loading_time() > 0) {
      duration = probe.setup->loading_time();
    }
    // The fundamental period: in closed form when the scene kind knows it from a static solve
    // (tensile: the bar's first longitudinal mode), otherwise the lowest mode excited by the
    // loading (two inverse iterations from the static response).
    Boundary b = probe.boundary;
    std::vector<double> prescribed = b.displacements(1.0);  // velocities: the scene's stand-in (SceneSetup)
    for (std::size_t k = 0; k < prescribed.size(); ++k) {
      const Motion& mo = b.motions[b.constraints[k].motion];
      if (mo.kind == Motion::Kind::velocity) prescribed[k] = probe.setup->probe_displacement(mo);
    }
    // A lever enters the static probe as its loads for F = 1 N: the response per newton gives its
    // compliance C (load-point displacement per newton), the penalty stiffness 20 / C and the
    // static shape per unit of its motion.
    std::vector<double> loads = b.load_vector(1.0, model.size());
    const std::vector<Lever> levers = b.levers;
    b.levers.clear();
    for (const Lever& l : levers) l.add_unit_loads(loads);
    try {
      const LinearSolution st = solve_linear(model, b, prescribed, loads, scene.linear);
      double shape_scale = 1.0;
      if (!levers.empty()) {
        const double C = lever_compliance(levers[0], model, st, scene);
        lever_stiffness = 20.0 / C;
        shape_scale = b.motions[levers[0].motion].value / C;
        spdlog::info("lever: compliance {:.4g} m/N at a0, penalty stiffness {:.4g} N/m (20x the specimen's)", C,
                     lever_stiffness);
      }
      static_shape.assign(6 * model.size(), 0.0);
      for (std::size_t i = 0; i < model.size(); ++i)
        for (int d = 0; d < 3; ++d) {
          static_shape[6 * i + d] = shape_scale * st.u[3 * i + d];
          static_shape[6 * i + 3 + d] = shape_scale * st.theta[3 * i + d];
        }
      T1 = probe.setup->fundamental_period(model, probe, st.reactions);
      if (!(T1 > 0)) {
        std::vector<double> start(6 * model.size());
        for (std::size_t i = 0; i < model.size(); ++i)
          for (int d = 0; d < 3; ++d) {
            start[6 * i + d] = st.u[3 * i + d];
            start[6 * i + 3 + d] = st.theta[3 * i + d];
          }
        T1 = 2 * std::numbers::pi / fundamental_frequency(model, b, scene.linear, start, 2);
      }
    } catch (const Error& e) {
      if (scene.loading.duration <= 0 && !(probe.setup->loading_time() > 0)) throw;
      spdlog::warn("no fundamental period ({}): the loading rate is not reported in periods", e.what());
    }
    if (duration == 1.0 && scene.loading.duration <= 0 && !(probe.setup->loading_time() > 0)) {
      if (!(T1 > 0))
        throw Error(ErrorContext{scene.source, "loading.duration", "0 s", "(0, inf) s"},
                    "give the loading time: the fundamental period could not be found");
      duration = scene.loading.periods * T1;
    }
    spdlog::info("fundamental period T1 = {:.4g} s; loading over {:.4g} s = {:.3g} T1", T1, duration,
                 T1 > 0 ? duration / T1 : 0.0);
  }
  ResolvedScene rs = resolve_scene(scene, model, duration);
  if (!dynamic && !rs.boundary.levers.empty()) {
    // The quasi-static lever: the same penalty as the explicit one's, from its linear compliance.
    Boundary b = rs.boundary;
    b.levers.clear();
    std::vector<double> loads(6 * model.size(), 0.0);
    rs.boundary.levers[0].add_unit_loads(loads);
    const LinearSolution st = solve_linear(model, b, std::vector<double>(b.constraints.size(), 0.0), loads, scene.linear);
    lever_stiffness = 20.0 / lever_compliance(rs.boundary.levers[0], model, st, scene);
    spdlog::info("lever: penalty stiffness {:.4g} N/m (20x the specimen's at a0)", lever_stiffness);
  }
  if (scene.solver == SolverKind::quasi_static && scene.quasi_static.control != QuasiStaticSettings::Control::displacement)
    // Path following scales the motions by the load factor: u = lambda u(end). A linear profile
    // makes the sensors' u(t) at t = lambda end the same (the lever's force).
    for (auto& mo : rs.boundary.motions) mo.profile = Motion::Profile::linear;
  for (auto& l : rs.boundary.levers) {
    if (!(lever_stiffness > 0))
      throw Error(ErrorContext{scene.source, "delamination.lever", "true", "a lever whose compliance is known"},
                  "no static response to size the lever's stiffness");
    l.stiffness = lever_stiffness;
  }
  const double total = duration * (1.0 + (dynamic ? scene.loading.hold : 0.0));
  Recorder rec(rs);
  std::vector<double> reactions(rs.boundary.constraints.size(), 0.0);
  std::vector<double> frame_times;
  const std::string work = work_folder(o.output);
  Json solver_json = Json::object();
  const bool want_effective = scene.output.kind == "effective";
  const std::size_t frames = want_effective ? 0 : scene.output.frames;
  std::vector<std::string> frame_files;
  double seconds_solve = 0;

  if (!dynamic) {
    // Static solvers: the reference state, then the loaded state(s). The quasi-static solver
    // checkpoints between increments and resumes (the reference state is then in the work folder).
    const std::string checkpoint = (fs::path(work) / "checkpoint.h5").string();
    const std::string hash = state_hash(o, in.files);
    std::optional<io::File> resume_from;
    if (scene.solver == SolverKind::quasi_static && o.resume) resume_from = checkpoint_to_resume(checkpoint, hash, work);
    if (!resume_from) {
      Energies e0;
      rec.record(0.0, 0, model, reactions, &e0);
      fs::remove_all(work);
      if (frames) {
        fs::create_directories(work);
        io::File ff = io::File::create(frame_file(work, 0));
        write_frame(ff, model, 0.0, 0, false);
      }
    }
    if (frames) {
      frame_files.push_back(frame_file(work, 0));
      frame_times.push_back(0.0);
    }
    const double t0 = now();
    if (scene.solver == SolverKind::linear_static) {
      const Boundary& b = rs.boundary;
      const std::vector<double> prescribed = b.displacements(duration), loads = b.load_vector(duration, model.size());
      const LinearSolution s = solve_linear(model, b, prescribed, loads, scene.linear);
      apply_increment(model, s.u, s.theta);
      reactions = s.reactions;
      Energies e;
      for (std::size_t k = 0; k < prescribed.size(); ++k) e.external += 0.5 * reactions[k] * prescribed[k];
      for (const auto& l : b.loads)
        e.external += 0.5 * l.at(duration) * (l.dof < 3 ? s.u[3 * l.particle + l.dof] : s.theta[3 * l.particle + l.dof - 3]);
      std::vector<double> f(3 * model.size()), m(3 * model.size());
      model.forces(f.data(), m.data(), &e.bonds);
      e.elastic = e.bonds.total();
      rec.record(duration, 1, model, reactions, &e);
      const LinearReport& r = s.report;
      solver_json["method"] = r.method;
      solver_json["iterations"] = r.iterations;
      solver_json["residual"] = r.residual;
      solver_json["reaction_balance"] = r.balance;
      solver_json["seconds_assemble"] = r.seconds_assemble;
      solver_json["seconds_setup"] = r.seconds_setup;
      solver_json["seconds_solve"] = r.seconds_solve;
      solver_json["matrix_bytes"] = static_cast<std::uint64_t>(r.matrix_bytes);
      solver_json["solver_bytes"] = static_cast<std::uint64_t>(r.solver_bytes);
      Json levels = Json::array();
      for (const auto& l : r.levels) levels.push_back(static_cast<std::uint64_t>(l.rows));
      solver_json["levels"] = levels;
      spdlog::info("linear-static ({}): {} iterations, residual {:.2e}, reaction balance {:.2e}; assembly {:.2f} s, setup "
                   "{:.2f} s, solve {:.2f} s",
                   r.method, r.iterations, r.residual, r.balance, r.seconds_assemble, r.seconds_setup, r.seconds_solve);
    } else {
      QuasiStaticSolver qs(model, rs.boundary, scene.quasi_static, scene.linear);
      Json incs = Json::array();
      int newton = 0, tip_increments = 0, first = 1;
      const QuasiStaticSettings& qss = scene.quasi_static;
      const bool tip = qss.control != QuasiStaticSettings::Control::displacement;
      if (resume_from) {
        qs.load(resume_from->group("checkpoint"));
        rec.load(resume_from->group("series"));
        incs = Json::parse(resume_from->attribute_string("increments"));
        first = static_cast<int>(resume_from->attribute_number("increment")) + 1;
        newton = static_cast<int>(resume_from->attribute_number("newton_iterations"));
        tip_increments = static_cast<int>(resume_from->attribute_number("constrained_increments"));
        resume_from.reset();
        spdlog::info("resumed from {} at increment {} (load factor {:.4g})", checkpoint, first - 1,
                     tip ? qs.load_factor() : static_cast<double>(first - 1) / qss.increments);
      }
      auto save_checkpoint = [&](int k) {
        fs::create_directories(work);
        write_checkpoint(checkpoint, hash, qs, rec, [&](io::File& f) {
          f.set_attribute("increment", static_cast<std::int64_t>(k));
          f.set_attribute("newton_iterations", static_cast<std::int64_t>(newton));
          f.set_attribute("constrained_increments", static_cast<std::int64_t>(tip_increments));
          f.set_attribute("increments", incs.dump());
        });
      };
      SignalGuard guard;
      Progress progress("quasi-static", 1.0);
      double last_checkpoint = t0, reached = 0;
      // Displacement control: `increments` equal steps in time. Crack-tip control: increments of
      // the load factor until it reaches 1 (the final displacement), each recorded.
      for (int k = first; tip ? qs.load_factor() < 1.0 - 1e-12 : k <= qss.increments; ++k) {
        if (tip && k > qss.max_increments)
          throw Error(ErrorContext{scene.source, "quasi_static.max_increments", std::to_string(qss.max_increments),
                                   "more increments or a larger quasi_static.tip_step"},
                      fmt::format("crack-tip control reached load factor {:.4g} of 1 in {} increments", qs.load_factor(),
                                  qss.max_increments));
        const IncrementReport ir = tip ? qs.follow(duration) : qs.advance_to(duration * k / qss.increments);
        const double t = ir.time;
        newton += ir.iterations;
        tip_increments += ir.tip_control;
        Energies e = qs.energies();
        rec.record(t, static_cast<std::uint64_t>(k), model, qs.reactions(), &e);
        Json j = Json::object();
        j["iterations"] = ir.iterations;
        j["linear_iterations"] = ir.linear_iterations;
        j["residual"] = ir.residual;
        j["reaction_balance"] = ir.balance;
        if (tip) {
          j["load_factor"] = ir.load_factor;
          j["control"] = !ir.tip_control ? "load-factor" : ir.dissipation_control ? "dissipation" : "crack-tip";
          j["tip_opening_m"] = ir.tip_opening;
          j["cutbacks"] = ir.cutbacks;
          j["tangent_matrices"] = ir.tangent_matrices;
          j["secant_matrices"] = ir.secant_matrices;
          j["line_searches"] = ir.line_searches;
          spdlog::info("increment {} ({}): load factor {:.4f}, {} Newton iterations ({} linear), out-of-balance {:.2e}, "
                       "reaction balance {:.2e}{}",
                       k, !ir.tip_control ? "load factor" : ir.dissipation_control ? "dissipation" : "crack tip", ir.load_factor, ir.iterations,
                       ir.linear_iterations, ir.residual, ir.balance,
                       ir.cutbacks ? fmt::format(", step halved {} times", ir.cutbacks) : "");
        } else {
          spdlog::info("increment {}/{}: {} Newton iterations ({} linear), out-of-balance {:.2e}, reaction balance {:.2e}",
                       k, qss.increments, ir.iterations, ir.linear_iterations, ir.residual, ir.balance);
        }
        incs.push_back(j);
        reached = std::max(reached, tip ? qs.load_factor() : static_cast<double>(k) / qss.increments);
        std::string status = fmt::format("increment {}", k);
        if (rec.points()) status += rs.setup->status(rec);
        progress.update(reached, status);
        const bool finished = tip ? qs.load_factor() >= 1.0 - 1e-12 : k >= qss.increments;
        const bool interrupted =
            g_interrupted || (o.interrupt_after && static_cast<std::uint64_t>(k - first + 1) >= o.interrupt_after);
        const bool by_steps = scene.output.checkpoint_steps && k % scene.output.checkpoint_steps == 0;
        if ((interrupted || by_steps || now() - last_checkpoint > scene.output.checkpoint_seconds) && !finished) {
          save_checkpoint(k);
          last_checkpoint = now();
          if (interrupted)
            throw Error(ErrorContext{o.output, "", "", ""},
                        fmt::format("interrupted after increment {} (load factor {:.6g}); checkpoint written to {}: "
                                    "continue with --resume",
                                    k, tip ? qs.load_factor() : static_cast<double>(k) / qss.increments, checkpoint));
        }
      }
      progress.finish();
      reactions = qs.reactions();
      solver_json["resumed_after_increment"] = first - 1;
      solver_json["increments"] = incs;
      solver_json["newton_iterations"] = newton;
      if (tip) {
        solver_json["crack_tip_increments"] = tip_increments;
        solver_json["factorisations"] = qs.factorisations();
        solver_json["column_solves"] = qs.column_solves();
        spdlog::info("path following: {} increments, {} Newton iterations, {} factorisations, {} solves for updates",
                     incs.items().size(), newton, qs.factorisations(), qs.column_solves());
      }
      solver_json["method"] = qs.last_linear().method;
    }
    seconds_solve = now() - t0;
    if (frames) {
      io::File ff = io::File::create(frame_file(work, 1));
      write_frame(ff, model, duration, 1, false);
      frame_files.push_back(frame_file(work, 1));
      frame_times.push_back(duration);
    }
  } else {
    ExplicitSettings es = scene.explicit_settings;
    es.track_energy = rs.needs_energy;
    if (scene.loading.damping_ratio > 0) {
      if (!(T1 > 0))
        throw Error(ErrorContext{scene.source, "loading.damping_ratio", std::to_string(scene.loading.damping_ratio),
                                 "explicit.alpha instead"},
                    "no fundamental period to scale the damping by");
      es.alpha = 2 * scene.loading.damping_ratio * 2 * std::numbers::pi / T1;
      // Damp the velocity relative to the quasi-static one (the static shape moved at the rate of
      // the prescribed motions), when every prescribed motion is a displacement on one profile.
      const Motion* rate = nullptr;
      bool one_profile = true;
      for (const auto& mo : rs.boundary.motions)
        if (mo.kind == Motion::Kind::displacement && mo.value != 0) {
          if (!rate) rate = &mo;
          one_profile = one_profile && mo.duration == rate->duration && mo.profile == rate->profile;
        } else if (mo.kind == Motion::Kind::velocity) {
          one_profile = false;
        }
      if (rate && one_profile && static_shape.size() == 6 * model.size()) {
        es.reference_rate = *rate;
        es.reference_shape = static_shape;
      }
      spdlog::info("damping: alpha = {:.4g} 1/s ({} of critical at T1){}", es.alpha, scene.loading.damping_ratio,
                   es.reference_shape.empty() ? "" : ", on the velocity relative to the quasi-static one");
    }
    ExplicitSolver solver(model, rs.boundary, es);
    const auto steps_total = static_cast<std::uint64_t>(std::ceil(total / solver.stability().dt - 1e-9));
    solver.set_time_step(total / static_cast<double>(steps_total));  // the last step lands on the end
    const Stability& st = solver.stability();
    spdlog::info("explicit: dt = {:.4g} s (eq. 9 dt_crit {:.4g} s x Ct {}{}; stability limit {:.4g} s, omega_max {:.4g} "
                 "rad/s by {} Lanczos steps), {} steps over {:.4g} s",
                 st.dt, st.dt_critical, es.Ct, es.beta > 1 ? fmt::format(" / beta {}", es.beta) : "", st.dt_limit,
                 st.omega_max, st.lanczos_iterations, steps_total, total);
    if (st.scaled_particles)
      spdlog::info("selective mass scaling: {} particles ({:.1f} %) heavier, {:.3f} % mass added (explicit.mass_scaling {})",
                   st.scaled_particles, 100.0 * static_cast<double>(st.scaled_particles) / static_cast<double>(model.size()),
                   100 * st.added_mass, es.mass_scaling);
    const std::uint64_t every = std::max<std::uint64_t>(1, steps_total / std::max<std::size_t>(1, scene.output.series - 1));
    auto frame_due = [&](std::uint64_t s) {
      if (!frames) return false;
      if (s == 0 || s == steps_total) return true;
      for (std::size_t j = 1; j < frames; ++j)
        if (s == steps_total * j / frames) return true;
      return false;
    };
    const std::string checkpoint = (fs::path(work) / "checkpoint.h5").string();
    const std::string hash = state_hash(o, in.files);
    bool resumed = false;
    std::optional<io::File> resume_from = o.resume ? checkpoint_to_resume(checkpoint, hash, work) : std::nullopt;
    if (resume_from) {
      solver.load(resume_from->group("checkpoint"));
      rec.load(resume_from->group("series"));
      resume_from.reset();  // closed before the next checkpoint replaces it
      resumed = true;
      // Snapshots after the checkpoint will be written again.
      for (const auto& e : fs::directory_iterator(work)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("frame_", 0) == 0 && std::stoull(name.substr(6, 12)) > solver.steps()) fs::remove(e.path());
      }
      spdlog::info("resumed from {} at step {} (t = {:.4g} s)", checkpoint, solver.steps(), solver.time());
    } else {
      fs::remove_all(work);
    }
    fs::create_directories(work);
    auto energies = [&]() -> std::optional<Energies> {
      if (!rs.needs_energy) return std::nullopt;
      return solver.energies();
    };
    if (!resumed) {
      const auto e = energies();
      rec.record(0.0, 0, model, solver.reactions(), e ? &*e : nullptr);
      if (frame_due(0)) {
        io::File ff = io::File::create(frame_file(work, 0));
        write_frame(ff, model, 0.0, 0, true);
      }
    }
    auto save_checkpoint = [&]() {
      write_checkpoint(checkpoint, hash, solver, rec,
                       [&](io::File& f) { f.set_attribute("step", static_cast<std::int64_t>(solver.steps())); });
    };
    SignalGuard guard;
    Progress progress("explicit", static_cast<double>(steps_total));
    const double t0 = now();
    double last_checkpoint = t0;
    const std::uint64_t first = solver.steps();
    while (solver.steps() < steps_total) {
      solver.step();
      const std::uint64_t s = solver.steps();
      if (s % every == 0 || s == steps_total) {
        const auto e = energies();
        rec.record(solver.time(), s, model, solver.reactions(), e ? &*e : nullptr);
      }
      if (frame_due(s)) {
        io::File ff = io::File::create(frame_file(work, s));
        write_frame(ff, model, solver.time(), s, true);
      }
      const bool interrupted = g_interrupted || (o.interrupt_after && s - first >= o.interrupt_after);
      const bool by_steps = scene.output.checkpoint_steps && s % scene.output.checkpoint_steps == 0;
      const bool by_time = (s & 255) == 0 && now() - last_checkpoint > scene.output.checkpoint_seconds;
      if ((interrupted || by_steps || by_time) && s < steps_total) {
        save_checkpoint();
        last_checkpoint = now();
        if (interrupted)
          throw Error(ErrorContext{o.output, "", "", ""},
                      fmt::format("interrupted at step {} of {} (t = {:.6g} s); checkpoint written to {}: continue "
                                  "with --resume",
                                  s, steps_total, solver.time(), checkpoint));
      }
      if ((s & 1023) == 0) {
        std::string status = fmt::format("t = {:.4g} s", solver.time());
        if (rec.points()) status += rs.setup->status(rec);
        progress.update(static_cast<double>(s), status);
      }
    }
    progress.finish();
    seconds_solve = now() - t0;
    for (const auto& e : fs::directory_iterator(work)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("frame_", 0) == 0) frame_files.push_back(e.path().string());
    }
    std::sort(frame_files.begin(), frame_files.end());
    for (const auto& f : frame_files) frame_times.push_back(io::File::open_read(f).attribute_number("time"));
    reactions = solver.reactions();
    solver_json["time_step"] = st.dt;
    solver_json["dt_critical"] = st.dt_critical;
    solver_json["dt_limit"] = st.dt_limit;
    solver_json["omega_max"] = st.omega_max;
    solver_json["omega_bound"] = st.omega_bound;
    solver_json["beta_K"] = st.beta_K;
    solver_json["xi_max"] = st.xi_max;
    solver_json["added_mass"] = st.added_mass;
    solver_json["mass_scaled_particles"] = static_cast<std::uint64_t>(st.scaled_particles);
    solver_json["steps"] = static_cast<std::uint64_t>(steps_total);
    solver_json["steps_this_run"] = static_cast<std::uint64_t>(steps_total - first);
    solver_json["particle_steps_per_second"] =
        seconds_solve > 0 ? static_cast<double>(model.size()) * static_cast<double>(steps_total - first) / seconds_solve : 0.0;
    if (rs.needs_energy) {
      const Energies e = solver.energies();
      solver_json["energy_balance_error"] = e.external > 0 ? e.balance_error() / e.external : e.balance_error();
    }
  }
  solver_json["seconds"] = seconds_solve;
  if (dynamic) {
    solver_json["fundamental_period"] = T1;
    solver_json["loading_time"] = duration;
    solver_json["loading_periods"] = T1 > 0 ? duration / T1 : 0.0;
  }
  summary["solver_report"] = solver_json;

  // The scene kind's result (tensile: E and nu).
  rs.setup->analyse(model, rs, reactions, summary);
  summary["seconds"] = now() - t_start;

  // Output.
  io::OutputFile out(o.output);
  io::File& f = out.file();
  if (want_effective) {
    io::write_header(f, "effective", {o.tool, o.command_line, o.config_yaml, ""});
    rs.setup->write_effective(f, model, solver_name(scene.solver), now() - t_start);
    out.commit();
    fs::remove_all(work);
    summary["output"] = o.output;
    return summary;
  }
  io::write_header(f, "run", {o.tool, o.command_line, o.config_yaml, ""});
  f.set_attribute("scene", scene.name);
  f.set_attribute("solver", solver_name(scene.solver));
  f.set_attribute("particle_count", static_cast<std::int64_t>(model.size()));
  f.set_attribute("bond_count", static_cast<std::int64_t>(model.bond_count()));
  write_model_info(f, model, in.specimen);
  rs.setup->write_run(f);
  io::Group sg = f.create_group("series");
  rec.save(sg);
  io::Group fr = f.create_group("frames");
  for (std::size_t k = 0; k < frame_files.size(); ++k) {
    const io::File ff = io::File::open_read(frame_files[k]);
    io::Group g = fr.create_group(fmt::format("{:06d}", k));
    copy_frame(ff, g);
  }
  io::Group state = f.create_group("state");
  save_model_state(state, model);
  out.commit();
  if (!frame_files.empty()) write_xdmf_series(io::xdmf_companion(o.output), o.output, model, frame_times, dynamic);
  fs::remove_all(work);
  summary["output"] = o.output;
  return summary;
}

}  // namespace sfrc::dem
