// sfrc-pack: a random close packing of polydisperse spheres in a box with cohesive bonds
// (paper sec. 3.1). Writes a file of kind `packing` with an XDMF companion.
#include "sfrc/app/tool.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/pack/packing.hpp"
#include "sfrc/pack/packing_file.hpp"

using namespace sfrc;

int main(int argc, char** argv) {
  app::ToolInfo info;
  info.name = "sfrc-pack";
  info.estimate = pack::pack_cost;
  info.size_keys = "particles";
  info.summary = "Random close packing of polydisperse spheres (compacity, coordination) with cohesive bonds";
  return app::run_tool(argc, argv, info, [](app::Invocation& inv) {
    const pack::PackSettings s = pack::read_pack_settings(inv.config);
    inv.config_complete();
    std::string faces, along;
    for (int k = 0; k < 3; ++k)
      if (s.box.periodic[k]) along += std::string(along.empty() ? "" : ", ") + "xyz"[k];
    faces = along.empty() ? "walls" : along.size() == 7 ? "periodic" : "periodic along " + along + ", walls elsewhere";
    spdlog::info("packing {} in a {:.4g} x {:.4g} x {:.4g} mm box ({}), compacity {}, CV {}, {}",
                 s.particles ? fmt::format("{} spheres", s.particles)
                             : fmt::format("spheres of mean radius {:.4g} um", s.mean_radius * 1e6),
                 s.box.size[0] * 1e3, s.box.size[1] * 1e3, s.box.size[2] * 1e3, faces, s.compacity, s.polydispersity,
                 s.coordination ? fmt::format("coordination {}", *s.coordination) : fmt::format("epsilon {}", *s.epsilon));
    pack::PackReport r;
    const pack::Packing p = pack::pack(s, &r);
    pack::write_packing(inv.output, p, {"sfrc-pack", inv.command_line, inv.config.dump()}, &r.quality);
    const pack::Quality& q = r.quality;
    std::string hist;
    for (std::size_t k = 0; k < q.coordination_histogram.size(); ++k)
      if (q.coordination_histogram[k]) hist += fmt::format(" {}:{}", k, q.coordination_histogram[k]);
    spdlog::info("{} particles (radius {:.4g} um mean, CV {:.3f}, {:.4g}-{:.4g} um), {} bonds: compacity {:.5f}, "
                 "coordination {:.4f} (eps {:.5f}), largest overlap {:.3g} of a radius",
                 q.particles, q.mean_radius * 1e6, q.radius_cv, q.min_radius * 1e6, q.max_radius * 1e6, q.bonds,
                 q.compacity, q.coordination, p.epsilon, q.max_overlap);
    spdlog::info("fabric eigenvalues {:.4f} {:.4f} {:.4f} (1/3 isotropic); {} without bonds, {} rattlers moved onto a "
                 "neighbour; bonds per particle:{}",
                 q.fabric[0], q.fabric[1], q.fabric[2], q.without_bonds, r.rattlers_moved, hist);
    spdlog::info("{} FIRE iterations, {} neighbour-list builds, {} threads: {:.2f} s packing, {:.2f} s bonds; "
                 "{:.0f} bytes per particle",
                 r.iterations, r.neighbour_rebuilds, r.threads, r.seconds_relax, r.seconds_bonds,
                 static_cast<double>(r.state_bytes) / static_cast<double>(std::max<std::size_t>(1, q.particles)));
    spdlog::info("wrote {}", inv.output);
    Json j = Json::object();
    j["particles"] = static_cast<std::uint64_t>(q.particles);
    j["bonds"] = static_cast<std::uint64_t>(q.bonds);
    j["compacity"] = q.compacity;
    j["coordination"] = q.coordination;
    j["epsilon"] = p.epsilon;
    j["max_overlap"] = q.max_overlap;
    j["fabric_eigenvalues"] = Json::Array{q.fabric[0], q.fabric[1], q.fabric[2]};
    Json h = Json::array();
    for (auto c : q.coordination_histogram) h.push_back(static_cast<std::uint64_t>(c));
    j["coordination_histogram"] = h;
    j["without_bonds"] = static_cast<std::uint64_t>(q.without_bonds);
    j["rattlers_moved"] = static_cast<std::uint64_t>(r.rattlers_moved);
    j["mean_radius"] = q.mean_radius;
    j["radius_cv"] = q.radius_cv;
    j["iterations"] = r.iterations;
    j["seconds"] = r.seconds_total;
    j["bytes_per_particle"] = static_cast<double>(r.state_bytes) / static_cast<double>(std::max<std::size_t>(1, q.particles));
    j["output"] = inv.output;
    return j;
  });
}
