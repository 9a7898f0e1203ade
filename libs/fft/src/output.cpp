#include "sfrc/fft/output.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/io/effective.hpp"
#include "sfrc/io/h5.hpp"
#include "sfrc/io/xdmf.hpp"

namespace sfrc::fft {
namespace {

// Speed-up over the processes of a distributed run, per process (docs/benchmarks.md, "FFT on
// several processes").
constexpr double kDistributedEfficiency = 0.75;

// Local fields in C order [nz][ny][nx][6] (this process's planes), float32, Mandel components.
std::vector<float> unpad(const TensorField& f) {
  const auto& s = f.shape();
  std::vector<float> out(6 * s.n[0] * s.n[1] * s.local_nz());
  for (std::size_t k = 0; k < s.local_nz(); ++k)
    for (std::size_t j = 0; j < s.n[1]; ++j)
      for (std::size_t i = 0; i < s.n[0]; ++i)
        for (int c = 0; c < 6; ++c)
          out[6 * ((k * s.n[1] + j) * s.n[0] + i) + c] =
              static_cast<float>(f.component(c)[(k * s.n[1] + j) * s.padded_x() + i]);
  return out;
}

// Iterations summed and the largest final residual over the load cases.
struct Totals {
  int iterations = 0;
  double residual = 0;
  bool converged = true;
};
Totals totals(const Homogenisation& h) {
  Totals t;
  for (const auto& c : h.cases) {
    t.iterations += c.iterations;
    t.residual = std::max(t.residual, c.residuals.empty() ? 0.0 : c.residuals.back());
    t.converged = t.converged && c.converged;
  }
  return t;
}

}  // namespace

double bytes_per_voxel(const SolverSettings& solver, bool composite_voxels) {
  const int fields = solver.scheme == Scheme::conjugate_gradient ? 4 : solver.single_field ? 1 : 2;
  return fields * 48.0 + 1 + (composite_voxels ? 4 : 0);
}

void require_converged(const Homogenisation& h, const FftSettings& s, const std::string& source) {
  const Totals t = totals(h);
  if (!t.converged)
    throw Error(ErrorContext{source, "max_iterations", std::to_string(s.solver.max_iterations),
                             "more iterations, a looser tolerance or another scheme"},
                "the FFT solver did not reach the tolerance (residual " + std::to_string(t.residual) +
                    "); nothing was written");
}

Json write_effective_fft(io::File& file, const Homogenisation& h, const FftSettings& s, double peak_memory_bytes) {
  const Totals t = totals(h);
  const int iterations = t.iterations;
  const double residual = t.residual;
  const auto constants = named_constants(h);
  io::EffectiveResult r{"fft", h.C, {}};
  for (const auto& kv : constants) r.attributes.push_back(kv);
  r.attributes.emplace_back("iterations", iterations);
  r.attributes.emplace_back("residual", residual);
  r.attributes.emplace_back("seconds", h.seconds);
  r.attributes.emplace_back("memory_bytes", static_cast<double>(h.bytes));
  r.attributes.emplace_back("reference_stiffness", h.c0);
  r.attributes.emplace_back("contrast", h.contrast);
  io::write_effective(file, r);
  io::Group g = file.group("effective/fft");
  g.set_attribute("scheme", kSchemeNames.name(s.solver.scheme));
  g.set_attribute("green_operator", kGreenOperatorNames.name(s.solver.green));
  g.set_attribute("load", kLoadSetNames.name(s.load));
  g.set_attribute("peak_memory_bytes", peak_memory_bytes);
  Json cases = Json::array();
  for (const auto& c : h.cases) {
    io::Group cg = g.create_group("cases/" + c.name.substr(c.name.find_last_of(' ') + 1));
    cg.write("residuals", c.residuals, {c.residuals.size()}, "1");
    std::vector<double> st(c.mean_stress.begin(), c.mean_stress.end()), sn(c.mean_strain.begin(), c.mean_strain.end());
    cg.write("mean_stress", st, {6}, "Pa");
    cg.write("mean_strain", sn, {6}, "1");
    cg.set_attribute("iterations", static_cast<std::int64_t>(c.iterations));
    cg.set_attribute("equilibrium", c.equilibrium);
    cg.set_attribute("seconds", c.seconds);
    Json jc = Json::object();
    jc["name"] = c.name;
    jc["iterations"] = c.iterations;
    jc["residual"] = c.residuals.empty() ? 0.0 : c.residuals.back();
    jc["equilibrium"] = c.equilibrium;
    jc["seconds"] = c.seconds;
    cases.push_back(jc);
  }
  std::string line;
  for (const auto& [name, value] : constants)
    line += fmt::format("{}{} = {:.4g}{}", line.empty() ? "" : ", ", name, name[0] == 'n' ? value : value / 1e9,
                        name[0] == 'n' ? "" : " GPa");
  spdlog::info("{}; {} iterations in {:.2f} s (contrast {:.3g}, c0 = {:.4g} GPa)", line, iterations, h.seconds,
               h.contrast, h.c0 / 1e9);
  Json model = io::effective_json(r);
  model["cases"] = cases;
  model["peak_memory_bytes"] = peak_memory_bytes;
  return model;
}

LocalFields solve_local_fields(const MaterialGrid& mg, const FftSettings& s) {
  Homogeniser solver(mg, s.solver);
  LoadCase load;
  if (s.load == LoadSet::uniaxial) {
    load.name = "uniaxial";
    load.stress_controlled.fill(true);
    load.stress[s.axis] = 1e-3 * solver.reference_stiffness();
  } else {
    load.name = "xx";
    load.strain[0] = 1e-3;
  }
  solver.solve(load);
  TensorField strain(solver.slab()), stress(solver.slab());
  solver.local_fields(strain, stress);
  const parallel::Processes& processes = s.solver.processes ? *s.solver.processes : parallel::one_process();
  LocalFields out;
  out.load_case = load.name;
  processes.gather(unpad(strain), out.strain);
  processes.gather(unpad(stress), out.stress);
  return out;
}

void write_local_fields(io::File& file, const MaterialGrid& mg, const LocalFields& fields) {
  const io::Shape shape{mg.shape.n[2], mg.shape.n[1], mg.shape.n[0], 6};
  io::Group fg = file.create_group("fields");
  fg.write("strain", fields.strain, shape, "1");
  fg.write("stress", fields.stress, shape, "Pa");
  fg.set_attribute("load_case", fields.load_case);
  fg.set_attribute("spacing", std::vector<double>(mg.spacing.begin(), mg.spacing.end()));
}

void write_local_fields_xdmf(const std::string& output, const MaterialGrid& mg) {
  io::XdmfGrid x;
  x.cells_zyx = {mg.shape.n[2], mg.shape.n[1], mg.shape.n[0]};
  x.spacing_xyz = mg.spacing;
  x.arrays.push_back({"strain", "/fields/strain", "Float", 4, 6, "Cell"});
  x.arrays.push_back({"stress", "/fields/stress", "Float", 4, 6, "Cell"});
  io::write_xdmf(io::xdmf_companion(output), output, x);
}

CostEstimate homogenisation_cost(const Config& c, const InputSizes& inputs) {
  const double voxels = inputs.voxels * inputs.voxels * inputs.voxels;
  const std::string load = c.has("load") ? c.string("load") : "all";
  const double cases = load == "all" ? 6 : load == "normal" ? 3 : 1;
  const double per_iteration = 2.2e-9 * voxels * std::log2(std::max(voxels, 2.0));
  CostEstimate e;
  e.seconds = cases * (load == "uniaxial" ? 90 : 65) * per_iteration;
  e.bytes = voxels * (c.has("memory") && c.string("memory") == "one-field" ? 50.0 : 100.0);
  // Distributed: each process holds its slab of the fields and of the phase array; the
  // transforms' all-to-all exchanges make the time fall slower than 1/P (docs/benchmarks.md).
  const double processes = std::max(1.0, inputs.processes);
  if (processes > 1) {
    e.bytes = e.bytes / processes;
    e.seconds = e.seconds / (processes * kDistributedEfficiency);
  }
  return e;
}

}  // namespace sfrc::fft
