// sfrc-fft: effective stiffness of a voxel grid by FFT homogenisation (Eyre-Milton by default;
// paper sec. 3.4, Table 2). Writes a file of kind `effective` (model name "fft").
#include <sys/resource.h>

#include <cmath>

#include "sfrc/app/tool.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/fft/settings.hpp"
#include "sfrc/io/effective.hpp"
#include "sfrc/io/schema.hpp"
#include "sfrc/io/xdmf.hpp"
#include "sfrc/micro/voxelise.hpp"

using namespace sfrc;

namespace {
double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) * 1024.0;
}
// Local fields in C order [nz][ny][nx][6], float32, Mandel components.
std::vector<float> unpad(const fft::TensorField& f) {
  const auto& s = f.shape();
  std::vector<float> out(6 * s.voxels());
  for (std::size_t k = 0; k < s.n[2]; ++k)
    for (std::size_t j = 0; j < s.n[1]; ++j)
      for (std::size_t i = 0; i < s.n[0]; ++i)
        for (int c = 0; c < 6; ++c)
          out[6 * ((k * s.n[1] + j) * s.n[0] + i) + c] =
              static_cast<float>(f.component(c)[(k * s.n[1] + j) * s.padded_x() + i]);
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  app::ToolInfo info;
  info.name = "sfrc-fft";
  info.summary = "FFT homogenisation (Eyre-Milton, basic, conjugate gradients) of a voxel grid";
  info.inputs_help = "GRID.h5 (kind grid)";
  info.min_inputs = info.max_inputs = 1;
  return app::run_tool(argc, argv, info, [](app::Invocation& inv) {
    fft::FftSettings s = fft::read_fft_settings(inv.config);
    inv.config_complete();
    micro::Grid grid = micro::read_grid(inv.inputs[0]);
    const fft::MaterialGrid mg = fft::material_grid(grid.cells, grid.spacing, std::move(grid.phase),
                                                    std::move(grid.fibre_fraction), s);
    const double per_voxel =
        (s.solver.scheme == fft::Scheme::conjugate_gradient ? 4 : s.solver.single_field ? 1 : 2) * 48.0 + 1 +
        (mg.fibre_fraction.empty() ? 0 : 4);
    spdlog::info("{} x {} x {} voxels, {} scheme, {} operator: about {:.0f} MiB ({:.0f} bytes per voxel)",
                 mg.shape.n[0], mg.shape.n[1], mg.shape.n[2], fft::kSchemeNames.name(s.solver.scheme),
                 fft::kGreenOperatorNames.name(s.solver.green),
                 per_voxel * static_cast<double>(mg.shape.voxels()) / (1 << 20), per_voxel);
    const fft::Homogenisation h = fft::homogenise(mg, s.solver, s.load, s.axis);

    int iterations = 0;
    double residual = 0;
    bool converged = true;
    for (const auto& c : h.cases) {
      iterations += c.iterations;
      residual = std::max(residual, c.residuals.empty() ? 0.0 : c.residuals.back());
      converged = converged && c.converged;
    }
    if (!converged)
      throw Error(ErrorContext{inv.config.source(), "max_iterations", std::to_string(s.solver.max_iterations),
                               "more iterations, a looser tolerance or another scheme"},
                  "the FFT solver did not reach the tolerance (residual " + std::to_string(residual) +
                      "); nothing was written");
    const auto constants = fft::named_constants(h);
    io::EffectiveResult r{"fft", h.C, {}};
    for (const auto& kv : constants) r.attributes.push_back(kv);
    r.attributes.emplace_back("iterations", iterations);
    r.attributes.emplace_back("residual", residual);
    r.attributes.emplace_back("seconds", h.seconds);
    r.attributes.emplace_back("memory_bytes", static_cast<double>(h.bytes));
    r.attributes.emplace_back("reference_stiffness", h.c0);
    r.attributes.emplace_back("contrast", h.contrast);

    io::OutputFile out(inv.output);
    io::write_header(out.file(), "effective", {"sfrc-fft", inv.command_line, inv.config.dump(), ""});
    io::write_effective(out.file(), r);
    io::Group g = out.file().group("effective/fft");
    g.set_attribute("scheme", fft::kSchemeNames.name(s.solver.scheme));
    g.set_attribute("green_operator", fft::kGreenOperatorNames.name(s.solver.green));
    g.set_attribute("load", fft::kLoadSetNames.name(s.load));
    g.set_attribute("peak_memory_bytes", peak_rss_bytes());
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
    if (s.write_fields) {
      // Local fields of the first load case (Mandel components, float32).
      fft::SolverSettings one = s.solver;
      fft::Homogeniser solver(mg, one);
      fft::LoadCase load;
      if (s.load == fft::LoadSet::uniaxial) {
        load.name = "uniaxial";
        load.stress_controlled.fill(true);
        load.stress[s.axis] = 1e-3 * solver.reference_stiffness();
      } else {
        load.name = "xx";
        load.strain[0] = 1e-3;
      }
      solver.solve(load);
      fft::TensorField strain(mg.shape), stress(mg.shape);
      solver.local_fields(strain, stress);
      const io::Shape shape{mg.shape.n[2], mg.shape.n[1], mg.shape.n[0], 6};
      io::Group fg = out.file().create_group("fields");
      fg.write("strain", unpad(strain), shape, "1");
      fg.write("stress", unpad(stress), shape, "Pa");
      fg.set_attribute("load_case", load.name);
      fg.set_attribute("spacing", std::vector<double>(mg.spacing.begin(), mg.spacing.end()));
    }
    out.commit();
    if (s.write_fields) {
      io::XdmfGrid x;
      x.cells_zyx = {mg.shape.n[2], mg.shape.n[1], mg.shape.n[0]};
      x.spacing_xyz = mg.spacing;
      x.arrays.push_back({"strain", "/fields/strain", "Float", 4, 6, "Cell"});
      x.arrays.push_back({"stress", "/fields/stress", "Float", 4, 6, "Cell"});
      io::write_xdmf(io::xdmf_companion(inv.output), inv.output, x);
    }
    std::string line;
    for (const auto& [name, value] : constants)
      line += fmt::format("{}{} = {:.4g}{}", line.empty() ? "" : ", ", name, name[0] == 'n' ? value : value / 1e9,
                          name[0] == 'n' ? "" : " GPa");
    spdlog::info("{}; {} iterations in {:.2f} s (contrast {:.3g}, c0 = {:.4g} GPa)", line, iterations, h.seconds,
                 h.contrast, h.c0 / 1e9);
    spdlog::info("wrote {}", inv.output);
    Json model = io::effective_json(r);
    model["cases"] = cases;
    Json j = Json::object();
    j["models"]["fft"] = model;
    j["output"] = inv.output;
    return j;
  });
}
