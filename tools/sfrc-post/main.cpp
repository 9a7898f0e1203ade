// sfrc-post: tables (CSV, Markdown) and plots (PNG) from sfrc files: the paper's Table 2 layout,
// convergence curves with error bars over seeds (Figure 8), time series, DEM delamination runs
// against beam theory (DCB, ELS, MMB), DEM three-point bending with fibre/matrix debonding. Writes a folder.
#include <unistd.h>

#include <filesystem>

#include "sfrc/app/tool.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/post/report_folder.hpp"
#include "sfrc/post/reports.hpp"

namespace fs = std::filesystem;
using namespace sfrc;

int main(int argc, char** argv) {
  app::ToolInfo info;
  info.name = "sfrc-post";
  info.summary = "Tables and plots: effective-table, convergence, series, delamination, bending (-o names a folder)";
  info.inputs_help =
      "files to report on (kind effective, or run for series and delamination; run and effective for bending)";
  info.min_inputs = 1;
  info.max_inputs = 100000;
  info.output_is_folder = true;
  return app::run_tool(argc, argv, info, [](app::Invocation& inv) {
    const post::ReportSpec spec = post::read_report(inv.config);
    inv.config_complete();
    post::check_report_folder(inv.output, inv.inputs);
    const fs::path final_dir(inv.output);
    const fs::path temp = final_dir.parent_path() / ("." + final_dir.filename().string() + ".tmp." + std::to_string(getpid()));
    fs::remove_all(temp);
    fs::create_directories(temp);
    post::ReportResult r;
    try {
      r = post::make_report(spec, inv.inputs, temp.string());
    } catch (...) {
      fs::remove_all(temp);
      throw;
    }
    post::commit_report_folder(temp.string(), final_dir.string());
    if (!r.text.empty()) spdlog::info("\n{}", r.text);
    for (const auto& w : r.warnings) spdlog::warn("{}", w);
    for (const auto& f : r.files) spdlog::info("wrote {}", (final_dir / f).string());
    Json j = r.summary;
    j["text"] = r.text;
    Json files = Json::array();
    for (const auto& f : r.files) files.push_back((final_dir / f).string());
    j["files"] = files;
    j["output"] = inv.output;
    return j;
  });
}
