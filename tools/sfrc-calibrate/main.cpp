// sfrc-calibrate: linear-static tensile tests on a packing over a grid of r_mu, fits of
// r_mu = P(nu_M) and E_mu = Q(r_mu) E_M (paper eqs. 5-6), the reachable nu_M range and the
// inversion for target materials. Writes a file of kind `calibration` (used by sfrc-dem).
#include "sfrc/app/tool.hpp"
#include "sfrc/calib/calibration.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/core/progress.hpp"
#include "sfrc/dem/model/build.hpp"

using namespace sfrc;

int main(int argc, char** argv) {
  app::ToolInfo info;
  info.name = "sfrc-calibrate";
  info.estimate = calib::calibration_cost;
  info.size_keys = "the packing input's particles";
  info.summary = "Calibration of the beam parameters (r_mu, E_mu) against (E, nu) by tensile tests on a packing";
  info.inputs_help = "PACKING.h5 (kind packing or model)";
  info.min_inputs = info.max_inputs = 1;
  return app::run_tool(argc, argv, info, [](app::Invocation& inv) {
    const calib::CalibrationSettings s = calib::read_calibration_settings(inv.config);
    inv.config_complete();
    const dem::Specimen sp = dem::read_specimen(inv.inputs[0]);
    spdlog::info("{} particles, {} bonds (coordination {:.3f}, compacity {:.4f}): {} r_mu values x {} axes", sp.radius.size(),
                 sp.pairs.size() / 2, 2.0 * static_cast<double>(sp.pairs.size() / 2) / static_cast<double>(sp.radius.size()),
                 sp.box.compacity, s.r_mu.size(), s.axes.size());
    Progress progress("calibration", static_cast<double>(s.r_mu.size() * s.volumetric.size()));
    std::size_t done = 0;
    const calib::CalibrationResult r = calib::calibrate(sp, s, [&](const calib::GridPoint& p) {
      progress.update(static_cast<double>(++done),
                      fmt::format("r_mu {} b {} nu {:.4f} E/E_mu {:.4g}", p.r, p.b, p.nu_mean, p.E_mean));
      spdlog::debug("r_mu {}, b {}: nu_M {:.5f}, E_M / E_mu {:.5g} ({:.2f} s)", p.r, p.b, p.nu_mean, p.E_mean, p.seconds);
    });
    progress.finish();
    calib::write_calibration(inv.output, r, "sfrc-calibrate", inv.command_line, inv.config.dump(), inv.inputs[0]);
    const dem::CalibrationTable& t = r.table;
    spdlog::info("reachable nu_M: [{:.4f}, {:.4f}] (r_mu {} to {}); fit errors: r_mu {:.2e}, E_M / E_mu {:.2e} (relative)",
                 t.nu_min, t.nu_max, t.r_min, t.r_max, t.fit_error_r, t.fit_error_E);
    Json j = Json::object();
    Json grid = Json::array();
    for (const auto& p : r.points) {
      Json g = Json::object();
      g["r_mu"] = p.r;
      g["volumetric"] = p.b;
      g["nu_M"] = p.nu_mean;
      g["E_M_over_E_mu"] = p.E_mean;
      g["seconds"] = p.seconds;
      grid.push_back(g);
    }
    j["grid"] = grid;
    j["nu_min"] = t.nu_min;
    j["nu_max"] = t.nu_max;
    j["fit_error_r"] = t.fit_error_r;
    j["fit_error_E"] = t.fit_error_E;
    if (t.volumetric) {
      j["fit_error_nu_over_b"] = t.volumetric->fit_error_nu;
      j["fit_error_E_over_b"] = t.volumetric->fit_error_E;
      j["nu_min_over_b"] = t.volumetric->nu_min;
      j["nu_max_over_b"] = t.volumetric->nu_max;
      spdlog::info("with the volumetric term (b in [{}, {}]): reachable nu_M [{:.4f}, {:.4f}]; fits within {:.2e} in nu_M, "
                   "{:.2e} in E_M / E_mu (relative)",
                   t.volumetric->b.front(), t.volumetric->b.back(), t.volumetric->nu_min, t.volumetric->nu_max,
                   t.volumetric->fit_error_nu, t.volumetric->fit_error_E);
    }
    j["P"] = Json::Array(t.P.begin(), t.P.end());
    j["S"] = Json::Array(t.S.begin(), t.S.end());
    Json targets = Json::object();
    for (const auto& tr : r.targets) {
      Json k = Json::object();
      k["E"] = tr.target.E;
      k["nu"] = tr.target.nu;
      k["nu_used"] = tr.nu_used;
      k["r_mu"] = tr.r_mu;
      k["E_mu"] = tr.E_mu;
      k["volumetric"] = tr.volumetric;
      if (!tr.note.empty()) {
        k["note"] = tr.note;
        spdlog::warn("{}", tr.note);
      }
      if (tr.E_check > 0) {
        k["E_check"] = tr.E_check;
        k["nu_check"] = tr.nu_check;
        k["nu_check_per_axis"] = Json::Array(tr.nu_check_axes.begin(), tr.nu_check_axes.end());
      }
      spdlog::info("{}: E = {:.4g} GPa, nu = {} -> r_mu = {:.4f}, E_mu = {:.5g} GPa, b = {:.4f}{}", tr.target.name,
                   tr.target.E / 1e9, tr.target.nu, tr.r_mu, tr.E_mu / 1e9, tr.volumetric,
                   tr.E_check > 0 ? fmt::format(" (check: E = {:.4g} GPa, nu = {:.4f})", tr.E_check / 1e9, tr.nu_check) : "");
      targets[tr.target.name] = k;
    }
    j["targets"] = targets;
    j["particles"] = static_cast<std::uint64_t>(r.particles);
    j["coordination"] = r.coordination;
    j["seconds"] = r.seconds;
    j["output"] = inv.output;
    spdlog::info("wrote {} ({:.1f} s)", inv.output, r.seconds);
    return j;
  });
}
