// sfrc-fft: effective stiffness of a voxel grid by FFT homogenisation (Eyre-Milton by default;
// paper sec. 3.4, Table 2). Writes a file of kind `effective` (model name "fft").
// Under mpirun with several processes, the grid is distributed in FFTW-MPI z slabs; every
// process reads its slab of the grid file (and a halo plane on each side), process 0 writes the
// output once every collective step is done.
#include <sys/resource.h>

#include "sfrc/app/tool.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/fft/output.hpp"
#include "sfrc/io/h5.hpp"
#include "sfrc/io/schema.hpp"
#include "sfrc/micro/voxelise.hpp"
#include "sfrc/parallel/processes.hpp"

using namespace sfrc;

namespace {
double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) * 1024.0;
}
}  // namespace

int main(int argc, char** argv) {
  app::ToolInfo info;
  info.name = "sfrc-fft";
  info.estimate = fft::homogenisation_cost;
  info.size_keys = "the grid input's voxels";
  info.summary = "FFT homogenisation (Eyre-Milton, basic, conjugate gradients) of a voxel grid";
  info.inputs_help = "GRID.h5 (kind grid)";
  info.min_inputs = info.max_inputs = 1;
  return app::run_distributed_tool(argc, argv, info, [](app::Invocation& inv, const parallel::MpiSession& mpi) {
    fft::FftSettings s = fft::read_fft_settings(inv.config);
    inv.config_complete();
    s.solver.processes = &mpi.processes();
    const auto [first_plane, planes] = fft::planes_to_read(micro::grid_cells(inv.inputs[0]), mpi.processes());
    micro::Grid grid = micro::read_grid_planes(inv.inputs[0], first_plane, planes);
    const fft::MaterialGrid mg = fft::material_grid(grid.cells, grid.spacing, std::move(grid.phase),
                                                    std::move(grid.fibre_fraction), s, grid.z_first);
    const double per_voxel = fft::bytes_per_voxel(s.solver, !mg.fibre_fraction.empty());
    spdlog::info("{} x {} x {} voxels, {} scheme, {} operator: about {:.0f} MiB ({:.0f} bytes per voxel){}",
                 mg.shape.n[0], mg.shape.n[1], mg.shape.n[2], fft::kSchemeNames.name(s.solver.scheme),
                 fft::kGreenOperatorNames.name(s.solver.green),
                 per_voxel * static_cast<double>(mg.shape.voxels()) / (1 << 20), per_voxel,
                 mpi.active() ? fmt::format(", over {} processes", mpi.size()) : std::string());
    const fft::Homogenisation h = fft::homogenise(mg, s.solver, s.load, s.axis);
    fft::require_converged(h, s, inv.config.source());
    // The last collective step: after it, process 0 writes alone.
    const fft::LocalFields fields = s.write_fields ? fft::solve_local_fields(mg, s) : fft::LocalFields{};
    Json j = Json::object();
    if (mpi.rank() != 0) return j;

    io::OutputFile out(inv.output);
    io::write_header(out.file(), "effective", {"sfrc-fft", inv.command_line, inv.config.dump(), ""});
    Json model = fft::write_effective_fft(out.file(), h, s, peak_rss_bytes());
    if (s.write_fields) fft::write_local_fields(out.file(), mg, fields);
    out.commit();
    if (s.write_fields) fft::write_local_fields_xdmf(inv.output, mg);
    spdlog::info("wrote {}", inv.output);
    j["models"]["fft"] = model;
    j["output"] = inv.output;
    return j;
  });
}
