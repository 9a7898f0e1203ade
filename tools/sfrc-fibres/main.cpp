// sfrc-fibres: random aligned short fibres in a periodic cubic box (paper sec. 3.4, Fig. 10),
// optionally cut to a non-periodic sub-volume (sec. 5.2), or one straight fibre centred in a
// non-periodic box (layout: single, sec. 5.1). Writes a file of kind `fibres`.
#include "sfrc/app/tool.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/micro/generator.hpp"

using namespace sfrc;

int main(int argc, char** argv) {
  app::ToolInfo info;
  info.name = "sfrc-fibres";
  info.estimate = micro::fibres_cost;
  info.size_keys = "box_size, fibre_diameter, shape_factor";
  info.summary =
      "Random aligned short fibres (shape factor, volume fraction, scale ratio) in a periodic box, or one fibre in a box";
  return app::run_tool(argc, argv, info, [](app::Invocation& inv) {
    const micro::GeneratorSettings settings = micro::read_generator_settings(inv.config);
    inv.config_complete();
    micro::GeneratorReport report;
    const micro::FibreSet fibres = micro::generate_fibres(settings, &report);
    micro::write_fibres(inv.output, fibres, {"sfrc-fibres", inv.command_line, inv.config.dump()});
    const double vf = fibres.volume_fraction();
    if (settings.layout == micro::GeneratorSettings::Layout::single)
      spdlog::info("one fibre (D {:.6g} um, L {:.6g} um) along {} centred in a {:.6g} x {:.6g} x {:.6g} um box (not "
                   "periodic): Vf = {:.6f}",
                   settings.fibre_diameter * 1e6, fibres.length[0] * 1e6, "xyz"[settings.axis],
                   fibres.box_size[0] * 1e6, fibres.box_size[1] * 1e6, fibres.box_size[2] * 1e6, vf);
    else
      spdlog::info("{} fibres (L/D {:.3g}, D {:.3g} um) in a {:.4g} x {:.4g} x {:.4g} um box{}: Vf = {:.6f} "
                   "(target {:.6f}); {} by random sequential addition, {} by relaxation ({} sweeps); {:.2f} s",
                   fibres.size(), settings.lengths.mean() / settings.fibre_diameter, settings.fibre_diameter * 1e6,
                   fibres.box_size[0] * 1e6, fibres.box_size[1] * 1e6, fibres.box_size[2] * 1e6,
                   settings.subvolume_origin ? " (sub-volume)" : " (periodic)", vf, settings.volume_fraction,
                   report.placed_by_rsa, report.placed_by_relaxation, report.relaxation_sweeps, report.seconds);
    spdlog::info("wrote {}", inv.output);
    Json j = Json::object();
    j["fibres"] = static_cast<std::uint64_t>(fibres.size());
    j["volume_fraction"] = vf;
    j["volume_fraction_target"] = fibres.volume_fraction_target;
    j["box_size"] = Json::Array{fibres.box_size[0], fibres.box_size[1], fibres.box_size[2]};
    j["placed_by_rsa"] = static_cast<std::uint64_t>(report.placed_by_rsa);
    j["placed_by_relaxation"] = static_cast<std::uint64_t>(report.placed_by_relaxation);
    j["rsa_jamming_fraction"] = report.rsa_jamming_fraction;
    j["seconds"] = report.seconds;
    j["output"] = inv.output;
    return j;
  });
}
