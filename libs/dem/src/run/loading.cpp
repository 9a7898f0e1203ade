#include <cmath>
#include <numbers>

#include "run_parts.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"

namespace sfrc::dem::run_parts {
namespace {

// The lever's compliance C (load-point displacement per newton) from the linear response `st`
// to its unit loads; an error when the lever's groups do not move.
double lever_compliance(const Lever& l, const Model& model, const LinearSolution& st, const Scene& scene) {
  std::vector<double> x = model.particles.x0;
  for (std::size_t k = 0; k < x.size(); ++k) x[k] += st.u[k];
  const double C = l.displacement(x, model.particles.x0);
  if (!(C > 0))
    throw Error(ErrorContext{scene.source, "delamination", "", "a lever with a positive compliance"},
                "the lever's groups do not move under its load");
  return C;
}

}  // namespace

// Inverse iteration for the fundamental period: its Rayleigh quotient to 2e-3 (the period to
// 1e-3), at most this many solves.
constexpr int kPeriodIterations = 40;
constexpr double kPeriodTolerance = 2e-3;

// Static solvers use a pseudo-time of 1; the explicit one the scene's loading time, the time its
// kind imposes (a tensile velocity), or a number of fundamental periods.
Loading find_loading(const Scene& scene, const Model& model) {
  Loading loading;
  double& duration = loading.duration;
  double& T1 = loading.T1;
  std::vector<double>& static_shape = loading.static_shape;
  double& lever_stiffness = loading.lever_stiffness;
  const bool dynamic = scene.solver == SolverKind::explicit_dynamics;
  if (dynamic) {
    const ResolvedScene probe = resolve_scene(scene, model, 1.0);
    if (scene.loading.duration > 0) {
      duration = scene.loading.duration;
    } else if (probe.setup->loading_time() > 0) {
      duration = probe.setup->loading_time();
    }
    // The fundamental period: in closed form when the scene kind knows it from a static solve
    // (tensile: the bar's first longitudinal mode), otherwise the lowest mode excited by the
    // loading (inverse iteration from the static response, to a period within ~1e-3).
    Boundary b = probe.boundary;
    std::vector<double> prescribed = b.displacements(1.0);  // velocities: the scene's stand-in (SceneSetup)
    for (std::size_t k = 0; k < prescribed.size(); ++k) {
      const Motion& mo = b.motions[b.constraints[k].motion];
      if (mo.kind == Motion::Kind::velocity) prescribed[k] = probe.setup->probe_displacement(mo);
    }
    // A lever enters the static probe as its loads for F = 1 N: the response per newton gives its
    // compliance C (load-point displacement per newton), the penalty stiffness 20 / C and the
    // static shape per unit of its motion.
    std::vector<double> loads = b.load_vector(1.0, model.size());
    const std::vector<Lever> levers = b.levers;
    b.levers.clear();
    for (const Lever& l : levers) l.add_unit_loads(loads);
    try {
      const LinearSolution st = solve_linear(model, b, prescribed, loads, scene.linear);
      double shape_scale = 1.0;
      if (!levers.empty()) {
        const double C = lever_compliance(levers[0], model, st, scene);
        lever_stiffness = 20.0 / C;
        shape_scale = b.motions[levers[0].motion].value / C;
        spdlog::info("lever: compliance {:.4g} m/N at a0, penalty stiffness {:.4g} N/m (20x the specimen's)", C,
                     lever_stiffness);
      }
      static_shape = interleave_dofs(st.u, st.theta, shape_scale);
      T1 = probe.setup->fundamental_period(model, probe, st.reactions);
      if (!(T1 > 0)) {
        const FrequencyEstimate f = fundamental_frequency(model, b, scene.linear, interleave_dofs(st.u, st.theta),
                                                          kPeriodIterations, kPeriodTolerance);
        T1 = 2 * std::numbers::pi / f.omega;
        spdlog::info("fundamental period by inverse iteration: {} steps{}", f.iterations,
                     f.converged ? "" : fmt::format(" (not converged to {:g}: the period is a lower bound)", kPeriodTolerance));
      }
    } catch (const Error& e) {
      if (scene.loading.duration <= 0 && !(probe.setup->loading_time() > 0)) throw;
      spdlog::warn("no fundamental period ({}): the loading rate is not reported in periods", e.what());
    }
    if (duration == 1.0 && scene.loading.duration <= 0 && !(probe.setup->loading_time() > 0)) {
      if (!(T1 > 0))
        throw Error(ErrorContext{scene.source, "loading.duration", "0 s", "(0, inf) s"},
                    "give the loading time: the fundamental period could not be found");
      duration = scene.loading.periods * T1;
    }
    spdlog::info("fundamental period T1 = {:.4g} s; loading over {:.4g} s = {:.3g} T1", T1, duration,
                 T1 > 0 ? duration / T1 : 0.0);
  }
  loading.total = duration * (1.0 + (dynamic ? scene.loading.hold : 0.0));
  return loading;
}

void set_lever_stiffness(const Scene& scene, const Model& model, Loading& loading, ResolvedScene& rs) {
  const bool dynamic = scene.solver == SolverKind::explicit_dynamics;
  double& lever_stiffness = loading.lever_stiffness;
  if (!dynamic && !rs.boundary.levers.empty()) {
    // The quasi-static lever: the same penalty as the explicit one's, from its linear compliance.
    Boundary b = rs.boundary;
    b.levers.clear();
    std::vector<double> loads(6 * model.size(), 0.0);
    rs.boundary.levers[0].add_unit_loads(loads);
    const LinearSolution st = solve_linear(model, b, std::vector<double>(b.constraints.size(), 0.0), loads, scene.linear);
    lever_stiffness = 20.0 / lever_compliance(rs.boundary.levers[0], model, st, scene);
    spdlog::info("lever: penalty stiffness {:.4g} N/m (20x the specimen's at a0)", lever_stiffness);
  }
  for (auto& l : rs.boundary.levers) {
    if (!(lever_stiffness > 0))
      throw Error(ErrorContext{scene.source, "delamination.lever", "true", "a lever whose compliance is known"},
                  "no static response to size the lever's stiffness");
    l.stiffness = lever_stiffness;
  }
}

}  // namespace sfrc::dem::run_parts
