// The quasi-static solver's run: increments of the prescribed motions (displacement control) or
// of the load factor under path following (crack-tip or dissipation control) until it reaches 1,
// each recorded, with checkpoints between increments.
#include <limits>
#include <algorithm>

#include <fmt/format.h>

#include "run_parts.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"

namespace sfrc::dem::run_parts {
namespace {

// One increment's line of the report and the log.
Json increment_json(const IncrementReport& ir, bool path_following, int k, int increments) {
  Json j = Json::object();
  j["iterations"] = ir.iterations;
  j["linear_iterations"] = ir.linear_iterations;
  j["residual"] = ir.residual;
  j["reaction_balance"] = ir.balance;
  if (path_following) {
    const char* control = !ir.constrained ? "load-factor" : ir.dissipation_control ? "dissipation" : "crack-tip";
    j["load_factor"] = ir.load_factor;
    j["control"] = control;
    j["tip_opening_m"] = ir.tip_opening;
    j["cutbacks"] = ir.cutbacks;
    j["tangent_matrices"] = ir.tangent_matrices;
    j["secant_matrices"] = ir.secant_matrices;
    j["line_searches"] = ir.line_searches;
    spdlog::info("increment {} ({}): load factor {:.4f}, {} Newton iterations ({} linear), out-of-balance {:.2e}, "
                 "reaction balance {:.2e}{}",
                 k, !ir.constrained ? "load factor" : ir.dissipation_control ? "dissipation" : "crack tip", ir.load_factor,
                 ir.iterations, ir.linear_iterations, ir.residual, ir.balance,
                 ir.cutbacks ? fmt::format(", step halved {} times", ir.cutbacks) : "");
  } else {
    if (ir.damage_events > 0) {
      j["damage_events"] = ir.damage_events;
      j["event_rounds"] = ir.event_rounds;
    }
    spdlog::info("increment {}/{}: {} Newton iterations ({} linear), out-of-balance {:.2e}, reaction balance {:.2e}{}", k,
                 increments, ir.iterations, ir.linear_iterations, ir.residual, ir.balance,
                 ir.damage_events ? fmt::format(", damage of {} links advanced in {} re-balances", ir.damage_events, ir.event_rounds)
                                   : "");
  }
  return j;
}

}  // namespace

SolveResult run_quasi_static(RunContext& c) {
  const Scene& scene = c.scene;
  const QuasiStaticSettings& qss = scene.quasi_static;
  const bool path_following = qss.control != QuasiStaticSettings::Control::displacement;
  if (path_following)
    // Path following scales the motions by the load factor: u = lambda u(end). A linear profile
    // makes the sensors' u(t) at t = lambda end the same (the lever's force).
    for (auto& mo : c.rs.boundary.motions) mo.profile = Motion::Profile::linear;
  const double duration = c.loading.duration;
  SolveResult result;
  std::optional<io::File> resume_from = c.options.resume ? checkpoint_to_resume(c) : std::nullopt;
  start_static(c, resume_from.has_value(), result);

  QuasiStaticSolver qs(c.model, c.rs.boundary, qss, scene.linear);
  Json increments = Json::array();
  int newton = 0, constrained = 0, k = 0;
  auto load_factor = [&] { return path_following ? qs.load_factor() : static_cast<double>(k) / qss.increments; };
  if (resume_from) {
    qs.load(resume_from->group("checkpoint"));
    c.rec.load(resume_from->group("series"));
    increments = Json::parse(resume_from->attribute_string("increments"));
    k = static_cast<int>(resume_from->attribute_integer("increment", 0, std::numeric_limits<int>::max()));
    newton = static_cast<int>(resume_from->attribute_integer("newton_iterations", 0, std::numeric_limits<int>::max()));
    constrained = static_cast<int>(resume_from->attribute_integer("constrained_increments", 0, std::numeric_limits<int>::max()));
    resume_from.reset();
    spdlog::info("resumed from {} at increment {} (load factor {:.4g})", c.checkpoint, k, load_factor());
  }
  const int resumed_after = k;
  double reached = 0;
  UnitLoop loop;
  loop.label = "quasi-static";
  loop.total = 1.0;
  loop.start = static_cast<std::uint64_t>(k);
  // Displacement control: `increments` equal steps in time. Path following: increments of the
  // load factor until it reaches 1 (the final displacement).
  loop.finished = [&] { return path_following ? qs.load_factor() >= 1.0 - 1e-12 : k >= qss.increments; };
  loop.advance = [&]() -> std::uint64_t {
    ++k;
    if (path_following && k > qss.max_increments)
      throw Error(ErrorContext{scene.source, "quasi_static.max_increments", std::to_string(qss.max_increments),
                               "more increments or a larger quasi_static.tip_step"},
                  fmt::format("crack-tip control reached load factor {:.4g} of 1 in {} increments", qs.load_factor(),
                              qss.max_increments));
    const IncrementReport ir = path_following ? qs.follow(duration) : qs.advance_to(duration * k / qss.increments);
    newton += ir.iterations;
    constrained += ir.constrained;
    Energies e = qs.energies();
    c.rec.record(ir.time, static_cast<std::uint64_t>(k), c.model, qs.reactions(), &e);
    increments.push_back(increment_json(ir, path_following, k, qss.increments));
    reached = std::max(reached, load_factor());
    return static_cast<std::uint64_t>(k);
  };
  loop.save = [&](io::File& f) {
    f.set_attribute("increment", static_cast<std::int64_t>(k));
    f.set_attribute("newton_iterations", static_cast<std::int64_t>(newton));
    f.set_attribute("constrained_increments", static_cast<std::int64_t>(constrained));
    f.set_attribute("increments", increments.dump());
    io::Group g = f.create_group("checkpoint");
    qs.save(g);
  };
  loop.stopped_at = [&](std::uint64_t) { return fmt::format("interrupted after increment {} (load factor {:.6g})", k, load_factor()); };
  loop.clock_due = [](std::uint64_t) { return true; };
  loop.progress_due = [](std::uint64_t) { return true; };
  loop.progress = [&](std::uint64_t) { return reached; };
  loop.status = [&](std::uint64_t) { return fmt::format("increment {}", k); };
  run_units(c, loop);

  result.reactions = qs.reactions();
  Json& report = result.report;
  report["resumed_after_increment"] = resumed_after;
  report["increments"] = increments;
  report["newton_iterations"] = newton;
  if (path_following) {
    report["constrained_increments"] = constrained;
    report["factorisations"] = qs.factorisations();
    report["column_solves"] = qs.column_solves();
    spdlog::info("path following: {} increments, {} Newton iterations, {} factorisations, {} solves for updates",
                 increments.items().size(), newton, qs.factorisations(), qs.column_solves());
  }
  report["method"] = qs.last_linear().method;
  finish_static(c, result);
  return result;
}

}  // namespace sfrc::dem::run_parts
