// The explicit solver's run: time steps to the end of the loading (and its hold), a series point
// every so many steps, frames at equal intervals, checkpoints and resume to the same bits.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>

#include "run_parts.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"

namespace fs = std::filesystem;

namespace sfrc::dem::run_parts {

SolveResult run_explicit(RunContext& c) {
  const Scene& scene = c.scene;
  const ResolvedScene& rs = c.rs;
  Model& model = c.model;
  const double T1 = c.loading.T1, total = c.loading.total;
  const std::size_t frames = c.frames;
  ExplicitSettings es = scene.explicit_settings;
  es.track_energy = rs.needs_energy;
  if (scene.loading.damping_ratio > 0) {
    if (!(T1 > 0))
      throw Error(ErrorContext{scene.source, "loading.damping_ratio", std::to_string(scene.loading.damping_ratio),
                               "explicit.alpha instead"},
                  "no fundamental period to scale the damping by");
    es.alpha = 2 * scene.loading.damping_ratio * 2 * std::numbers::pi / T1;
    // Damp the velocity relative to the quasi-static one (the static shape moved at the rate of
    // the prescribed motions), when every prescribed motion is a displacement on one profile.
    const Motion* rate = nullptr;
    bool one_profile = true;
    for (const auto& mo : rs.boundary.motions)
      if (mo.kind == Motion::Kind::displacement && mo.value != 0) {
        if (!rate) rate = &mo;
        one_profile = one_profile && mo.duration == rate->duration && mo.profile == rate->profile;
      } else if (mo.kind == Motion::Kind::velocity) {
        one_profile = false;
      }
    if (rate && one_profile && c.loading.static_shape.size() == 6 * model.size()) {
      es.reference_rate = *rate;
      es.reference_shape = c.loading.static_shape;
    }
    spdlog::info("damping: alpha = {:.4g} 1/s ({} of critical at T1){}", es.alpha, scene.loading.damping_ratio,
                 es.reference_shape.empty() ? "" : ", on the velocity relative to the quasi-static one");
  }
  ExplicitSolver solver(model, rs.boundary, es);
  const auto steps_total = static_cast<std::uint64_t>(std::ceil(total / solver.stability().dt - 1e-9));
  solver.set_time_step(total / static_cast<double>(steps_total));  // the last step lands on the end
  const Stability& st = solver.stability();
  spdlog::info("explicit: dt = {:.4g} s (eq. 9 dt_crit {:.4g} s x Ct {}{}; stability limit {:.4g} s, omega_max {:.4g} "
               "rad/s by {} Lanczos steps), {} steps over {:.4g} s",
               st.dt, st.dt_critical, es.Ct, es.beta > 1 ? fmt::format(" / beta {}", es.beta) : "", st.dt_limit,
               st.omega_max, st.lanczos_iterations, steps_total, total);
  if (st.beta_K > 0)
    spdlog::info("stiffness-proportional damping (eq. 10): beta_K = {:.4g} s, {}", st.beta_K,
                 st.force_rate_damping ? "from the rate of the bond forces (elastic bonds)" : "by the stiffness product");
  if (st.scaled_particles)
    spdlog::info("selective mass scaling: {} particles ({:.1f} %) heavier, {:.3f} % mass added (explicit.mass_scaling {})",
                 st.scaled_particles, 100.0 * static_cast<double>(st.scaled_particles) / static_cast<double>(model.size()),
                 100 * st.added_mass, es.mass_scaling);
  const std::uint64_t every = std::max<std::uint64_t>(1, steps_total / std::max<std::size_t>(1, scene.output.series - 1));
  auto frame_due = [&](std::uint64_t s) {
    if (!frames) return false;
    if (s == 0 || s == steps_total) return true;
    for (std::size_t j = 1; j < frames; ++j)
      if (s == steps_total * j / frames) return true;
    return false;
  };
  auto write_frame_file = [&](std::uint64_t s) {
    io::File ff = io::File::create(frame_file(c.work, s));
    write_frame(ff, model, solver.time(), s, true);
  };
  auto energies = [&]() -> std::optional<Energies> {
    if (!rs.needs_energy) return std::nullopt;
    return solver.energies();
  };
  std::optional<io::File> resume_from = c.options.resume ? checkpoint_to_resume(c) : std::nullopt;
  if (resume_from) {
    solver.load(resume_from->group("checkpoint"));
    c.rec.load(resume_from->group("series"));
    resume_from.reset();  // closed before the next checkpoint replaces it
    // Snapshots after the checkpoint will be written again.
    for (const auto& e : fs::directory_iterator(c.work)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("frame_", 0) == 0 && std::stoull(name.substr(6, 12)) > solver.steps()) fs::remove(e.path());
    }
    spdlog::info("resumed from {} at step {} (t = {:.4g} s)", c.checkpoint, solver.steps(), solver.time());
    fs::create_directories(c.work);
  } else {
    fs::remove_all(c.work);
    fs::create_directories(c.work);
    const auto e = energies();
    c.rec.record(0.0, 0, model, solver.reactions(), e ? &*e : nullptr);
    if (frame_due(0)) write_frame_file(0);
  }

  const double t0 = now();
  const std::uint64_t first = solver.steps();
  UnitLoop loop;
  loop.label = "explicit";
  loop.total = static_cast<double>(steps_total);
  loop.start = first;
  loop.finished = [&] { return solver.steps() >= steps_total; };
  loop.advance = [&]() -> std::uint64_t {
    solver.step();
    const std::uint64_t s = solver.steps();
    if (s % every == 0 || s == steps_total) {
      const auto e = energies();
      c.rec.record(solver.time(), s, model, solver.reactions(), e ? &*e : nullptr);
    }
    if (frame_due(s)) write_frame_file(s);
    return s;
  };
  loop.save = [&](io::File& f) {
    f.set_attribute("step", static_cast<std::int64_t>(solver.steps()));
    io::Group g = f.create_group("checkpoint");
    solver.save(g);
  };
  loop.stopped_at = [&](std::uint64_t s) {
    return fmt::format("interrupted at step {} of {} (t = {:.6g} s)", s, steps_total, solver.time());
  };
  // The clock and the progress line are looked at every 256 and 1,024 steps (a step costs microseconds).
  loop.clock_due = [](std::uint64_t s) { return (s & 255) == 0; };
  loop.progress_due = [](std::uint64_t s) { return (s & 1023) == 0; };
  loop.progress = [](std::uint64_t s) { return static_cast<double>(s); };
  loop.status = [&](std::uint64_t) { return fmt::format("t = {:.4g} s", solver.time()); };
  run_units(c, loop);
  const double seconds = now() - t0;

  SolveResult result;
  for (const auto& e : fs::directory_iterator(c.work)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("frame_", 0) == 0) result.frame_files.push_back(e.path().string());
  }
  std::sort(result.frame_files.begin(), result.frame_files.end());
  for (const auto& f : result.frame_files) result.frame_times.push_back(io::File::open_read(f).attribute_number("time"));
  result.reactions = solver.reactions();
  Json& report = result.report;
  report["time_step"] = st.dt;
  report["dt_critical"] = st.dt_critical;
  report["dt_limit"] = st.dt_limit;
  report["omega_max"] = st.omega_max;
  report["omega_bound"] = st.omega_bound;
  report["beta_K"] = st.beta_K;
  if (st.beta_K > 0) report["stiffness_damping"] = st.force_rate_damping ? "rate" : "product";
  report["xi_max"] = st.xi_max;
  report["added_mass"] = st.added_mass;
  report["mass_scaled_particles"] = static_cast<std::uint64_t>(st.scaled_particles);
  report["steps"] = static_cast<std::uint64_t>(steps_total);
  report["steps_this_run"] = static_cast<std::uint64_t>(steps_total - first);
  report["particle_steps_per_second"] =
      seconds > 0 ? static_cast<double>(model.size()) * static_cast<double>(steps_total - first) / seconds : 0.0;
  if (rs.needs_energy) {
    const Energies e = solver.energies();
    report["energy_balance_error"] = e.external > 0 ? e.balance_error() / e.external : e.balance_error();
  }
  report["seconds"] = seconds;
  return result;
}

}  // namespace sfrc::dem::run_parts
