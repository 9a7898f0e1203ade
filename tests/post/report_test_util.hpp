#pragma once
// Helpers of the report tests: a report made from YAML text, and one figure of its --json summary.
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "sfrc/core/config.hpp"
#include "sfrc/core/json.hpp"
#include "sfrc/post/reports.hpp"

namespace sfrc::post::test {

// The report that `yaml` (sfrc-post's configuration) makes of `inputs` in folder `out`.
inline ReportResult report(const std::string& yaml, const std::vector<std::string>& inputs,
                           const std::filesystem::path& out) {
  const Config c = Config::from_text(yaml, "report.yaml");
  const ReportSpec spec = read_report(c);
  c.check_unknown_keys();
  return make_report(spec, inputs, out.string());
}

// summary.runs.<run>.<key> as a number (NaN when it is not one); throws when it is absent.
inline double figure(const ReportResult& r, const std::string& run, const std::string& key) {
  const Json* runs = r.summary.find("runs");
  if (!runs || !runs->find(run) || !runs->find(run)->find(key)) throw std::runtime_error("no " + run + "." + key);
  const Json* v = runs->find(run)->find(key);
  return v->is_number() ? v->number() : std::nan("");
}

}  // namespace sfrc::post::test
