#include "sfrc/dem/run/run.hpp"

#include <omp.h>

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "run_parts.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/dem/model/state.hpp"
#include "sfrc/io/schema.hpp"
#include "sfrc/io/xdmf.hpp"

namespace fs = std::filesystem;

namespace sfrc::dem {

using namespace run_parts;

std::string work_folder(const std::string& output) {
  const fs::path p(output);
  return (p.parent_path() / ("." + p.filename().string() + ".work")).string();
}

namespace {
// Speed-up per process of PETSc's distributed solve (1.66x on 2, docs/benchmarks.md).
constexpr double kPetscEfficiency = 0.83;
}  // namespace

CostEstimate run_cost(const Config& c, const InputSizes& inputs) {
  const double n = inputs.particles;
  const std::string solver = c.has("solver") ? c.string("solver") : "linear-static";
  if (solver == "explicit") {
    const double periods = c.has("loading") ? cost_number(c.section("loading"), "periods", 20.0) : 20.0;
    // One thread: 37.9 ns per bond-step at 4.1 bonds per particle, 6.4e6 particle-steps/s; the
    // state with the force pass's scratch 1,282 B per particle (docs/benchmarks.md).
    return {n * periods * 8e4 / 6.4e6, 1282.0 * n};
  }
  const std::optional<Config> qs = c.optional_section("quasi_static");
  if (solver == "quasi-static" && qs && qs->has("control") && qs->string("control") != "displacement")
    return {2.5e-5 * n * n, 14.5e3 * n};
  const double increments = solver == "quasi-static" && qs ? cost_number(*qs, "increments", 5.0) : 5.0;
  if (solver == "quasi-static") return {6.5e-5 * n * 3 * increments, 14.5e3 * n};
  // Linear-static, measured on the 10^6-particle PA6/GF30 REV (docs/benchmarks.md): the
  // matrix-free multigrid peaks at 3.1 kB per particle, 2.7 kB with the implicit prolongator,
  // in 1.1e-4 s and 1.3e-4 s per particle; the assembled matrix (and the direct solver of
  // small models) at 14.5 kB.
  std::string stiffness = "auto", prolongator = "stored", method = "auto";
  double direct_limit = 2000;
  if (const auto linear = c.optional_section("linear")) {
    if (linear->has("stiffness")) stiffness = linear->string("stiffness");
    if (linear->has("solver")) method = linear->string("solver");
    direct_limit = cost_number(*linear, "direct_limit", direct_limit);
    if (const auto amg = linear->optional_section("amg"); amg && amg->has("prolongator"))
      prolongator = amg->string("prolongator");
  }
  if (method == "petsc") {
    // PETSc's GAMG, assembled, on the 10^5-particle tensile test (docs/benchmarks.md): 2.1e-4 s
    // and 14.3 kB per particle on one process; on two, 1.66x faster and 16.4 kB per particle on
    // each (every process holds the model and the matrix).
    const double processes = std::max(1.0, inputs.processes);
    if (processes == 1) return {2.1e-4 * n, 14.3e3 * n};
    return {2.1e-4 * n / (processes * kPetscEfficiency), 16.4e3 * n};
  }
  const bool direct = method == "direct" || (method == "auto" && n <= direct_limit);
  if (stiffness == "assembled" || direct || method == "jacobi") return {6.5e-5 * n, 14.5e3 * n};
  return prolongator == "implicit" ? CostEstimate{1.3e-4 * n, 2.7e3 * n} : CostEstimate{1.1e-4 * n, 3.1e3 * n};
}

// Inputs -> model (the beams, then each bond physics' sets) -> loading -> the scene on the model
// -> the solver's run -> the scene kind's result -> the output file.
Json run_scene(const Scene& scene, const RunOptions& o) {
  const double t_start = now();
  const Inputs in = read_inputs(scene, o);
  log::memory("inputs read");
  const Materials mat = resolve_materials(scene, in);
  BuildReport br;
  BuildOptions bo = scene.build;
  for (const auto& physics : scene.physics.physics) physics->configure_build(in.specimen, bo);
  Model model = build_model(in.specimen, mat.laws, mat.densities, bo, &br);
  log::memory("model built");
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
  spdlog::info("{} particles, {} beams ({} matrix, {} fibre, {} interface); {:.0f} MiB of model state; bond passes on {} "
               "threads (OMP_NUM_THREADS; the bits do not depend on it)",
               br.particles, br.bonds, br.bonds_by_kind[0], br.bonds_by_kind[1], br.bonds_by_kind[2],
               static_cast<double>(br.bytes) / 1048576.0, omp_get_max_threads());
  for (std::size_t k = 0; k < mat.phases.size(); ++k)
    spdlog::info("phase {}: E_mu = {:.5g} GPa, r_mu = {:.4g}, nu_mu = {}{}{}", mat.phases[k].name, mat.phases[k].law.E / 1e9,
                 mat.phases[k].law.r, mat.phases[k].law.nu,
                 mat.phases[k].law.volumetric != 0 ? fmt::format(", volumetric b = {:.4f}", mat.phases[k].law.volumetric) : "",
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
    j["volumetric"] = p.law.volumetric;
    if (p.calibrated) {
      j["nu_target"] = p.nu_target;
      j["nu_used"] = p.nu_used;
      if (!p.note.empty()) j["note"] = p.note;
    }
    phases.push_back(j);
  }
  summary["phases"] = phases;
  for (const auto& [name, j] : physics_json) summary[name] = j;

  Loading loading = find_loading(scene, model);
  ResolvedScene rs = resolve_scene(scene, model, loading.duration);
  set_lever_stiffness(scene, model, loading, rs);
  Recorder rec(rs);
  const bool want_effective = scene.output.kind == "effective";
  RunContext c{scene, o, model, rs, rec, loading, work_folder(o.output), "", state_hash(o, in.files),
               want_effective ? 0 : scene.output.frames};
  c.checkpoint = (fs::path(c.work) / "checkpoint.h5").string();
  log::memory("scene resolved");
  const double t_solve = now();
  SolveResult solved;
  try {
    solved = scene.solver == SolverKind::linear_static  ? run_linear_static(c)
             : scene.solver == SolverKind::quasi_static ? run_quasi_static(c)
                                                        : run_explicit(c);
  } catch (...) {
    // The explicit and quasi-static runs keep their work folder for --resume; a linear-static
    // run has nothing to resume: its snapshots go with it.
    if (scene.solver == SolverKind::linear_static) fs::remove_all(c.work);
    throw;
  }
  Json& solver_json = solved.report;
  if (!solver_json.find("seconds")) solver_json["seconds"] = now() - t_solve;
  solver_json["peak_resident_bytes"] = log::peak_resident_bytes();
  if (dynamic) {
    solver_json["fundamental_period"] = loading.T1;
    solver_json["loading_time"] = loading.duration;
    solver_json["loading_periods"] = loading.T1 > 0 ? loading.duration / loading.T1 : 0.0;
  }
  summary["solver_report"] = solver_json;

  // The scene kind's result (tensile: E and nu).
  rs.setup->analyse(model, rs, solved.reactions, summary);
  summary["seconds"] = now() - t_start;

  // Output.
  io::OutputFile out(o.output);
  io::File& f = out.file();
  if (want_effective) {
    io::write_header(f, "effective", {o.tool, o.command_line, o.config_yaml, ""});
    rs.setup->write_effective(f, model, solver_name(scene.solver), now() - t_start);
    out.commit();
    fs::remove_all(c.work);
    summary["output"] = o.output;
    return summary;
  }
  io::write_header(f, "run", {o.tool, o.command_line, o.config_yaml, ""});
  f.set_attribute("scene", scene.name);
  f.set_attribute("solver", solver_name(scene.solver));
  f.set_attribute("particle_count", static_cast<std::int64_t>(model.size()));
  f.set_attribute("bond_count", static_cast<std::int64_t>(model.bond_count()));
  f.set_attribute("wall_seconds", now() - t_start);  // of this invocation (a resumed run: its last part)
  write_model_info(f, model, in.specimen);
  rs.setup->write_run(f);
  io::Group sg = f.create_group("series");
  rec.save(sg);
  io::Group fr = f.create_group("frames");
  for (std::size_t k = 0; k < solved.frame_files.size(); ++k) {
    const io::File ff = io::File::open_read(solved.frame_files[k]);
    io::Group g = fr.create_group(fmt::format("{:06d}", k));
    copy_frame(ff, g);
  }
  io::Group state = f.create_group("state");
  save_model_state(state, model);
  out.commit();
  if (!solved.frame_files.empty())
    write_xdmf_series(io::xdmf_companion(o.output), o.output, model, solved.frame_times, dynamic);
  fs::remove_all(c.work);
  summary["output"] = o.output;
  return summary;
}

}  // namespace sfrc::dem
