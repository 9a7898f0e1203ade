// The linear-static solver's run: the reference state, one solve at the end of the loading, and
// the energy of the loaded state (external work 1/2 F u against the bonds' stored energy of the
// linear solution).
#include <filesystem>

#include "run_parts.hpp"
#include "sfrc/core/log.hpp"

namespace fs = std::filesystem;

namespace sfrc::dem::run_parts {

void start_static(RunContext& c, bool resumed, SolveResult& result) {
  if (!resumed) {
    Energies e0;
    c.rec.record(0.0, 0, c.model, std::vector<double>(c.rs.boundary.constraints.size(), 0.0), &e0);
    fs::remove_all(c.work);
    if (c.frames) {
      fs::create_directories(c.work);
      io::File ff = io::File::create(frame_file(c.work, 0));
      write_frame(ff, c.model, 0.0, 0, false);
    }
  }
  if (c.frames) {
    result.frame_files.push_back(frame_file(c.work, 0));
    result.frame_times.push_back(0.0);
  }
}

void finish_static(RunContext& c, SolveResult& result) {
  if (!c.frames) return;
  io::File ff = io::File::create(frame_file(c.work, 1));
  write_frame(ff, c.model, c.loading.duration, 1, false);
  result.frame_files.push_back(frame_file(c.work, 1));
  result.frame_times.push_back(c.loading.duration);
}

SolveResult run_linear_static(RunContext& c) {
  SolveResult result;
  start_static(c, false, result);
  Model& model = c.model;
  const ResolvedScene& rs = c.rs;
  const double duration = c.loading.duration;
  const Boundary& b = rs.boundary;
  const std::vector<double> prescribed = b.displacements(duration), loads = b.load_vector(duration, model.size());
  const LinearSolution s = solve_linear(model, b, prescribed, loads, c.scene.linear);
  result.reactions = s.reactions;
  const std::vector<double>& reactions = result.reactions;
  Energies e;
  for (std::size_t k = 0; k < prescribed.size(); ++k) e.external += 0.5 * reactions[k] * prescribed[k];
  for (const auto& l : b.loads)
    e.external += 0.5 * l.at(duration) * (l.dof < 3 ? s.u[3 * l.particle + l.dof] : s.theta[3 * l.particle + l.dof - 3]);
  // The stored energy of the linear solution, 1/2 y^T K y: the bonds' energy of the solution
  // scaled by kEnergyProbe (quadratic in it) over kEnergyProbe^2, so that the finite rotations
  // of a large imposed displacement do not enter it; then the reference state back and the
  // whole solution applied.
  constexpr double kEnergyProbe = 1e-6;
  const std::vector<double> x_reference = model.particles.x, q_reference = model.particles.q;
  auto scaled = [](const std::vector<double>& v, double factor) {
    std::vector<double> out(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out[i] = factor * v[i];
    return out;
  };
  apply_increment(model, scaled(s.u, kEnergyProbe), scaled(s.theta, kEnergyProbe));
  std::vector<double> f(3 * model.size()), m(3 * model.size());
  model.forces(f.data(), m.data(), &e.bonds);
  e.bonds = e.bonds.scaled(1.0 / (kEnergyProbe * kEnergyProbe));
  e.elastic = e.bonds.total();
  model.particles.x = x_reference;
  model.particles.q = q_reference;
  apply_increment(model, s.u, s.theta);
  c.rec.record(duration, 1, model, reactions, &e);
  const LinearReport& report = s.report;
  result.report["method"] = report.method;
  result.report["iterations"] = report.iterations;
  result.report["residual"] = report.residual;
  result.report["reaction_balance"] = report.balance;
  result.report["seconds_assemble"] = report.seconds_assemble;
  result.report["seconds_setup"] = report.seconds_setup;
  result.report["seconds_solve"] = report.seconds_solve;
  result.report["matrix_bytes"] = static_cast<std::uint64_t>(report.matrix_bytes);
  result.report["solver_bytes"] = static_cast<std::uint64_t>(report.solver_bytes);
  Json levels = Json::array();
  for (const auto& l : report.levels) levels.push_back(static_cast<std::uint64_t>(l.rows));
  result.report["levels"] = levels;
  spdlog::info("linear-static ({}): {} iterations, residual {:.2e}, reaction balance {:.2e}; assembly {:.2f} s, setup "
               "{:.2f} s, solve {:.2f} s",
               report.method, report.iterations, report.residual, report.balance, report.seconds_assemble, report.seconds_setup, report.seconds_solve);
  finish_static(c, result);
  return result;
}

}  // namespace sfrc::dem::run_parts
