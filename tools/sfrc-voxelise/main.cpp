// sfrc-voxelise: a fibres file -> a voxel grid of phases (and optionally fibre fractions).
#include <chrono>

#include "sfrc/app/tool.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/micro/voxelise.hpp"

using namespace sfrc;

int main(int argc, char** argv) {
  app::ToolInfo info;
  info.name = "sfrc-voxelise";
  info.estimate = micro::voxelise_cost;
  info.size_keys = "voxels";
  info.summary = "Voxel grid of a fibre set: phase by voxel centre, optional exact fibre fraction per voxel";
  info.inputs_help = "FIBRES.h5 (kind fibres)";
  info.min_inputs = info.max_inputs = 1;
  return app::run_tool(argc, argv, info, [](app::Invocation& inv) {
    const Config& c = inv.config;
    micro::VoxeliseSettings s;
    s.voxels = static_cast<std::size_t>(c.integer("voxels", 128, Range::closed(1, 4096)));
    s.composite = c.boolean("composite", false);
    s.threads = static_cast<int>(c.integer("threads", 0, Range::closed(0, 1024)));
    inv.config_complete();
    const micro::FibreSet fibres = micro::read_fibres(inv.inputs[0]);
    const double bytes = static_cast<double>(s.voxels) * s.voxels * s.voxels * (s.composite ? 5.0 : 1.0);
    spdlog::info("voxelising {} fibres on about {}^3 voxels ({:.0f} MiB)", fibres.size(), s.voxels, bytes / (1 << 20));
    const auto t0 = std::chrono::steady_clock::now();
    const micro::Grid grid = micro::voxelise(fibres, s);
    const auto t1 = std::chrono::steady_clock::now();
    const double exact = fibres.volume_fraction();
    micro::write_grid(inv.output, grid, {"sfrc-voxelise", inv.command_line, c.dump(), exact});
    const auto t2 = std::chrono::steady_clock::now();
    const double vox = std::chrono::duration<double>(t1 - t0).count(), write = std::chrono::duration<double>(t2 - t1).count();
    spdlog::info("{} x {} x {} voxels: Vf = {:.5f} by centres{}, exact {:.5f}; voxelised in {:.2f} s, written in {:.2f} s",
                 grid.cells[0], grid.cells[1], grid.cells[2], grid.phase_fraction(),
                 s.composite ? fmt::format(", {:.5f} composite", grid.fraction_mean()) : std::string(), exact, vox, write);
    spdlog::info("wrote {}", inv.output);
    Json j = Json::object();
    j["cells"] = Json::Array{static_cast<std::uint64_t>(grid.cells[0]), static_cast<std::uint64_t>(grid.cells[1]),
                             static_cast<std::uint64_t>(grid.cells[2])};
    j["volume_fraction"] = grid.phase_fraction();
    if (s.composite) j["volume_fraction_composite"] = grid.fraction_mean();
    j["volume_fraction_exact"] = exact;
    j["memory_bytes"] = static_cast<double>(grid.size()) * (s.composite ? 5.0 : 1.0);
    j["seconds_voxelise"] = vox;
    j["seconds_write"] = write;
    j["output"] = inv.output;
    return j;
  });
}
