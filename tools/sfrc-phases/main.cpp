// sfrc-phases: the phase of each particle of a packing from the fibres of a `fibres` file
// (paper sec. 3.4, Fig. 10b), bond kinds matrix / fibre / interface. Writes a file of kind `model`.
#include "sfrc/app/tool.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/io/schema.hpp"
#include "sfrc/micro/fibres.hpp"
#include "sfrc/pack/packing_file.hpp"
#include "sfrc/pack/phases.hpp"

using namespace sfrc;

int main(int argc, char** argv) {
  app::ToolInfo info;
  info.name = "sfrc-phases";
  info.estimate = pack::phases_cost;
  info.size_keys = "the packing input's particles";
  info.summary = "Phases of a packing's particles from a fibre set (glass inside a fibre), bond kinds";
  info.inputs_help = "PACKING.h5 (kind packing) and FIBRES.h5 (kind fibres), in either order";
  info.min_inputs = info.max_inputs = 2;
  return app::run_tool(argc, argv, info, [](app::Invocation& inv) {
    const Config& c = inv.config;
    pack::PhaseSettings s;
    s.mapping = c.choice("box_mapping", "same", {"same", "scale"}) == "scale" ? pack::BoxMapping::scale
                                                                             : pack::BoxMapping::same;
    s.tolerance = c.number("box_tolerance", 1e-6, Range::closed(0.0, 0.1));
    s.threads = static_cast<int>(c.integer("threads", 0, Range::closed(0, 1024)));
    inv.config_complete();
    // The two inputs by kind, in either order.
    std::string packing_path, fibres_path;
    for (const auto& path : inv.inputs) {
      const std::string kind = io::file_kind(path);
      if (kind == "packing" && packing_path.empty()) packing_path = path;
      else if (kind == "fibres" && fibres_path.empty()) fibres_path = path;
      else
        throw Error(ErrorContext{path, "@kind", kind, "one 'packing' file and one 'fibres' file"},
                    "wrong kind of input file");
    }
    s.packing_name = packing_path;
    s.fibres_name = fibres_path;
    const pack::Packing p = pack::read_packing(packing_path);
    const micro::FibreSet f = micro::read_fibres(fibres_path);
    for (int k = 0; k < 3; ++k)
      if (p.box.periodic[k] && !f.periodic[k])
        spdlog::warn("the packing is periodic along {} but the fibres are not: the phases do not match across that face",
                     "xyz"[k]);
    pack::PhaseReport r;
    const pack::Model m = pack::assign_phases(p, f, s, &r);
    pack::write_model(inv.output, m, {"sfrc-phases", inv.command_line, c.dump()},
                      {{"volume_fraction_particles", r.volume_fraction},
                       {"number_fraction_particles", r.number_fraction},
                       {"volume_fraction_fibres", r.fibre_volume_fraction},
                       {"interface_bonds", static_cast<double>(r.bonds_interface)},
                       {"fibre_scale", r.scale}});
    spdlog::info("{} particles against {} fibres{}: {} glass, {} matrix; particle-based Vf {:.5f} by volume, {:.5f} by "
                 "count (fibres {:.5f}); bonds: {} matrix, {} fibre, {} interface; fibre surface in the box {:.6g} m^2; "
                 "assigned in {:.3f} s",
                 p.size(), f.size(), r.scale != 1.0 ? fmt::format(" (fibre box scaled by {:.6g})", r.scale) : "",
                 r.glass, r.matrix, r.volume_fraction, r.number_fraction, r.fibre_volume_fraction, r.bonds_matrix,
                 r.bonds_fibre, r.bonds_interface, m.interface_area, r.seconds);
    spdlog::info("wrote {}", inv.output);
    Json j = Json::object();
    j["particles"] = static_cast<std::uint64_t>(p.size());
    j["fibres"] = static_cast<std::uint64_t>(f.size());
    j["glass_particles"] = static_cast<std::uint64_t>(r.glass);
    j["volume_fraction_particles"] = r.volume_fraction;
    j["number_fraction_particles"] = r.number_fraction;
    j["volume_fraction_fibres"] = r.fibre_volume_fraction;
    j["bonds"] = Json::object();
    j["bonds"]["matrix"] = static_cast<std::uint64_t>(r.bonds_matrix);
    j["bonds"]["fibre"] = static_cast<std::uint64_t>(r.bonds_fibre);
    j["bonds"]["interface"] = static_cast<std::uint64_t>(r.bonds_interface);
    j["interface_area"] = m.interface_area;
    j["fibre_scale"] = r.scale;
    j["seconds_assign"] = r.seconds;
    j["output"] = inv.output;
    return j;
  });
}
