// sfrc-dem: runs a scene (tensile test, or a custom one) on a packing or a phase model with the
// cohesive-beam DEM (paper secs. 3.2-3.4, 4.1): explicit, linear-static or quasi-static solver.
// Writes a file of kind `run` (time series, snapshots, final state; XDMF for ParaView) or, for
// the tensile scene with output.kind: effective, a file of kind `effective` (model "dem").
#include <cstdlib>

#include "sfrc/app/tool.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/dem/run/run.hpp"
#include "sfrc/dem/scenes/scene.hpp"

using namespace sfrc;

int main(int argc, char** argv) {
  app::ToolInfo info;
  info.name = "sfrc-dem";
  info.estimate = dem::run_cost;
  info.size_keys = "solver, the specimen input's particles";
  info.summary =
      "Cohesive-beam DEM: scenes (tensile, delamination: DCB, ELS, MMB; custom) with interface links and explicit, "
      "linear-static or quasi-static solvers";
  info.inputs_help = "PACKING.h5 or MODEL.h5 (kind packing or model), optionally CALIBRATION.h5 (kind calibration)";
  info.min_inputs = 1;
  info.max_inputs = 2;
  info.flags = {{"resume", "continue an interrupted run from its last checkpoint (same configuration and inputs)"}};
  return app::run_tool(argc, argv, info, [](app::Invocation& inv) {
    const dem::Scene scene = dem::read_scene(inv.config);
    inv.config_complete();
    dem::RunOptions o;
    o.inputs = inv.inputs;
    o.output = inv.output;
    o.resume = inv.has_flag("resume");
    o.command_line = inv.command_line;
    o.config_yaml = inv.config.dump();
    // Testing aid: stop as on Ctrl-C after so many steps (checkpoint written, exit status 1).
    if (const char* s = std::getenv("SFRC_DEM_INTERRUPT_AFTER_STEPS")) o.interrupt_after = std::strtoull(s, nullptr, 10);
    Json summary = dem::run_scene(scene, o);
    spdlog::info("wrote {}", inv.output);
    return summary;
  });
}
