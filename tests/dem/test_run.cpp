// Scenes run end to end: the three solvers agree on E and nu of the same block, the explicit
// error follows the first-order law in the loading rate, --resume gives the same bits as an
// uninterrupted run, the energy balance closes, symmetry planes, group selection, extremes,
// and the errors a user can cause.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "dem_run_util.hpp"
#include "dem_test_util.hpp"
#include "sfrc/io/h5.hpp"
#include "sfrc/io/schema.hpp"

using namespace sfrc;
using namespace sfrc::dem;
using namespace sfrc::dem::test;

namespace {
const char* kTensile = R"(
scene: tensile
material: {E_mu: 10 GPa, r_mu: 0.5, density: 1000 kg/m^3}
tensile: {axis: x, strain: 1e-4}
)";

// kTensile with the volumetric beam term (beam.hpp).
const char* kVolumetricTensile = R"(
scene: tensile
material: {E_mu: 10 GPa, r_mu: 0.5, density: 1000 kg/m^3, volumetric: -0.5}
tensile: {axis: x, strain: 1e-4}
)";

std::string with(const std::string& base, const std::string& extra) { return base + extra; }
}  // namespace

TEST(RunTensile, LinearSolversAgree) {
  const std::string pk = packing_file(1500, 1);
  const Json d = run(with(kTensile, "solver: linear-static\nlinear: {solver: direct}\n"), {pk}, temp_path("lin_d.h5"));
  const Json a = run(with(kTensile, "solver: linear-static\nlinear: {solver: amg, tolerance: 1e-10}\n"), {pk}, temp_path("lin_a.h5"));
  const Json j = run(with(kTensile, "solver: linear-static\nlinear: {solver: jacobi, tolerance: 1e-10}\n"), {pk}, temp_path("lin_j.h5"));
  const double E = number(d, "tensile", "E"), nu = number(d, "tensile", "nu");
  // The calibration table at r_mu = 0.5 (docs/validation.md, "Calibration": 20 000 particles,
  // compacity 0.62, three axes): E_M / E_mu = 0.2057, nu_M = 0.2096. Packings of 1500 particles
  // at 0.58 (seeds 1 and 2, each axis) lie within 5.5 % and 0.016 of it, hence 8 % and 0.02.
  // Catches a beam section or a strain measure off by a factor (E from the faces' displacement
  // is 11 % higher) or a wrong Poisson ratio.
  EXPECT_NEAR(E / 10e9, 0.2057, 0.08 * 0.2057);
  EXPECT_NEAR(nu, 0.2096, 0.02);
  for (const Json* r : {&a, &j}) {
    EXPECT_NEAR(number(*r, "tensile", "E"), E, 1e-6 * E);
    EXPECT_NEAR(number(*r, "tensile", "nu"), nu, 1e-6);
  }
  // Equilibrium: the two faces carry opposite forces.
  EXPECT_NEAR(number(d, "tensile", "force_top"), -number(d, "tensile", "force_bottom"), 1e-9 * number(d, "tensile", "force_top"));
  // The AMG iteration count is small.
  EXPECT_LT(number(a, "solver_report", "iterations"), 30);
}

TEST(RunTensile, ExplicitAndQuasiStaticAgreeWithLinearStatic) {
  const std::string pk = packing_file(1500, 1);
  const Json lin = run(with(kTensile, "solver: linear-static\n"), {pk}, temp_path("agree_l.h5"));
  const Json qs = run(with(kTensile, "solver: quasi-static\nquasi_static: {increments: 3}\n"), {pk}, temp_path("agree_q.h5"));
  const Json ex = run(with(kTensile, "solver: explicit\nloading: {periods: 10}\n"), {pk}, temp_path("agree_e.h5"));
  const double E = number(lin, "tensile", "E"), nu = number(lin, "tensile", "nu");
  // Quasi-static: the nonlinear (co-rotational) solution at a strain of 1e-4 differs from the
  // linear one by O(strain).
  EXPECT_NEAR(number(qs, "tensile", "E"), E, 1e-3 * E);
  EXPECT_NEAR(number(qs, "tensile", "nu"), nu, 1e-3);
  // Explicit, smooth loading over 10 fundamental periods: within 1 %.
  EXPECT_NEAR(number(ex, "tensile", "E"), E, 0.01 * E);
  EXPECT_NEAR(number(ex, "tensile", "nu"), nu, 0.01);
  EXPECT_NEAR(number(ex, "solver_report", "loading_periods"), 10.0, 1e-9);
}

// The volumetric beam term (beam.hpp) through every solver: the linear-static operator applies
// its strain averaging beside the assembled elements (direct: conjugate gradients preconditioned
// by the factor), the quasi-static Newton matrix the same, the explicit solver its two passes.
TEST(RunTensile, VolumetricTermGivesTheSameModuliOnEverySolver) {
  const std::string pk = packing_file(1500, 1);
  const std::string base = kVolumetricTensile;
  const Json plain = run(with(kTensile, "solver: linear-static\n"), {pk}, temp_path("vol_plain.h5"));
  const Json d = run(with(base, "solver: linear-static\nlinear: {solver: direct}\n"), {pk}, temp_path("vol_d.h5"));
  const Json a = run(with(base, "solver: linear-static\nlinear: {solver: amg, tolerance: 1e-10}\n"), {pk}, temp_path("vol_a.h5"));
  const Json j = run(with(base, "solver: linear-static\nlinear: {solver: jacobi, tolerance: 1e-10}\n"), {pk}, temp_path("vol_j.h5"));
  const Json qs = run(with(base, "solver: quasi-static\nquasi_static: {increments: 3}\n"), {pk}, temp_path("vol_q.h5"));
  const Json ex = run(with(base, "solver: explicit\nloading: {periods: 10}\n"), {pk}, temp_path("vol_e.h5"));
  const double E = number(d, "tensile", "E"), nu = number(d, "tensile", "nu");
  // b = -0.5 softens the deviatoric response: nu rises (0.21 -> ~0.31 at r_mu 0.5), E falls.
  EXPECT_GT(nu, number(plain, "tensile", "nu") + 0.05);
  EXPECT_LT(E, number(plain, "tensile", "E"));
  for (const Json* r : {&a, &j}) {
    EXPECT_NEAR(number(*r, "tensile", "E"), E, 1e-6 * E);
    EXPECT_NEAR(number(*r, "tensile", "nu"), nu, 1e-6);
  }
  // At a strain of 1e-7 the co-rotational Newton solution is the linear one to 1e-6 (its
  // residual is then at the rounding of L - L0, ~1e-8 of the reactions).
  const std::string tiny = base + "solver: quasi-static\nquasi_static: {increments: 1, tolerance: 1e-7}\n";
  const std::string usual_strain = "strain: 1e-4", tiny_strain = "strain: 1e-7";
  auto replace_strain = [&](std::string text) { return text.replace(text.find(usual_strain), usual_strain.size(), tiny_strain); };
  const Json qs_tiny = run(replace_strain(tiny), {pk}, temp_path("vol_qt.h5"));
  const Json lin_tiny = run(replace_strain(base + "solver: linear-static\nlinear: {solver: direct}\n"), {pk}, temp_path("vol_lt.h5"));
  EXPECT_NEAR(number(qs_tiny, "tensile", "E"), number(lin_tiny, "tensile", "E"), 1e-6 * E);
  EXPECT_NEAR(number(qs_tiny, "tensile", "nu"), number(lin_tiny, "tensile", "nu"), 1e-6);
  EXPECT_NEAR(number(lin_tiny, "tensile", "E"), E, 1e-6 * E);  // linear: the same modulus at any strain
  // As without the term: the co-rotational solution differs by O(strain), the explicit one by
  // its loading rate.
  EXPECT_NEAR(number(qs, "tensile", "E"), E, 1e-3 * E);
  EXPECT_NEAR(number(qs, "tensile", "nu"), nu, 1e-3);
  EXPECT_NEAR(number(ex, "tensile", "E"), E, 0.01 * E);
  EXPECT_NEAR(number(ex, "tensile", "nu"), nu, 0.01);
  // Equilibrium with the coupling in the reactions: the faces carry opposite forces.
  EXPECT_NEAR(number(d, "tensile", "force_top"), -number(d, "tensile", "force_bottom"), 1e-9 * number(d, "tensile", "force_top"));
}

TEST(RunTensile, VolumetricTermKeepsTheUndampedEnergyBalanceAndTheTimeStep) {
  const std::string pk = packing_file(1000, 2);
  const std::string volumetric = kVolumetricTensile;
  const std::string explicit_run = "solver: explicit\nloading: {periods: 3}\nexplicit: {beta: 0}\n";
  const Json plain = run(with(kTensile, explicit_run), {pk}, temp_path("drift_plain.h5"));
  const Json with_term = run(with(volumetric, explicit_run), {pk}, temp_path("drift_vol.h5"));
  const double drift_plain = std::fabs(number(plain, "solver_report", "energy_balance_error"));
  const double drift = std::fabs(number(with_term, "solver_report", "energy_balance_error"));
  EXPECT_LT(drift, 1e-3);
  EXPECT_LT(drift, 2 * drift_plain + 1e-6) << "plain " << drift_plain;
  EXPECT_GE(number(with_term, "solver_report", "dt_limit"), number(plain, "solver_report", "dt_limit"));
}

// Crack-tip and dissipation control need interface links, and their settings are range-checked;
// the errors name the field.
TEST(RunTensile, CrackTipControlWithoutInterfaceLinksIsRefused) {
  const std::string pk = packing_file(1500, 1);
  for (const std::string control : {"crack-tip", "dissipation"}) {
    try {
      run(with(kTensile, "solver: quasi-static\nquasi_static: {control: " + control + "}\n"), {pk},
          temp_path("tip_refused.h5"));
      ADD_FAILURE() << control << " control ran without interface links";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("quasi_static.control"), std::string::npos) << e.what();
    }
  }
  for (const std::string setting :
       {"tip_step: 0", "dissipation_step: -1", "dissipation_area: 2 m^2", "dissipation_area: 1 mm", "matrix: cholesky",
        "max_updated_links: 0", "refresh_iterations: 0", "forcing: 1", "line_search: -1", "line_search: 31"}) {
    try {
      scene_from(with(kTensile, "solver: quasi-static\nquasi_static: {control: dissipation, " + setting + "}\n"));
      ADD_FAILURE() << setting << " accepted";
    } catch (const Error& e) {
      const std::string key = setting.substr(0, setting.find(':'));
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

TEST(RunTensile, EnergyBalanceClosesWithDamping) {
  const std::string pk = packing_file(1500, 1);
  const Json ex = run(with(kTensile, "solver: explicit\nloading: {periods: 5, profile: linear}\nexplicit: {beta: 3}\n"), {pk},
                      temp_path("energy.h5"));
  EXPECT_LT(std::fabs(number(ex, "solver_report", "energy_balance_error")), 1e-3);
  const io::File f = io::open_kind(temp_path("energy.h5"), "run");
  const auto external = f.read<double>("series/energy_external");
  const auto damped = f.read<double>("series/energy_damped");
  EXPECT_GT(external.back(), 0);
  EXPECT_GT(damped.back(), 0.01 * external.back());
  EXPECT_EQ(f.units("series/energy_external"), "J");
}

TEST(RunTensile, ResumeGivesTheSameBitsAsAnUninterruptedRun) {
  const std::string pk = packing_file(1000, 2);
  const std::string yaml = with(kTensile, "solver: explicit\nloading: {periods: 3}\nexplicit: {beta: 2}\noutput: {frames: 3}\n");
  // frames: 3 gives snapshots at 0, 1/3, 2/3 and the end.
  const std::string full = temp_path("resume_full.h5"), part = temp_path("resume_part.h5");
  run(yaml, {pk}, full);
  std::filesystem::remove(part);
  try {
    run(yaml, {pk}, part, false, 400);
    FAIL() << "not interrupted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--resume"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(part));
  EXPECT_TRUE(std::filesystem::exists(work_folder(part) + "/checkpoint.h5"));
  try {  // interrupted a second time, later
    run(yaml, {pk}, part, true, 300);
    FAIL() << "not interrupted";
  } catch (const Error&) {
  }
  run(yaml, {pk}, part, true);
  EXPECT_FALSE(std::filesystem::exists(work_folder(part)));
  const io::File a = io::open_kind(full, "run"), b = io::open_kind(part, "run");
  for (const char* name : {"series/time", "series/force_top", "series/displacement_top", "series/energy_external",
                           "series/energy_elastic", "series/energy_damped", "state/particles/position",
                           "state/particles/orientation", "state/particles/velocity", "frames/000002/position"})
    EXPECT_EQ(a.read<double>(name), b.read<double>(name)) << name;
  EXPECT_EQ(a.group("frames").children().size(), 4u);
  EXPECT_EQ(b.group("frames").children().size(), 4u);
}

TEST(RunTensile, ExplicitErrorIsFirstOrderInTheLoadingRate) {
  // Constant-velocity loading (the paper's) with the paper's stiffness-proportional damping: once
  // the start-up transient has decayed the viscous lag remains, and the error on E falls as
  // 1 / (T_load / T1).
  const std::string pk = packing_file(500, 3, 0.56);
  const Json lin = run(with(kTensile, "solver: linear-static\n"), {pk}, temp_path("rate_l.h5"));
  const double E = number(lin, "tensile", "E");
  double error[2];
  const double periods[2] = {6, 12};
  for (int k = 0; k < 2; ++k) {
    const Json ex = run(with(kTensile, "solver: explicit\nloading: {periods: " + std::to_string(periods[k]) +
                                           ", profile: linear}\nexplicit: {beta: 6}\n"),
                        {pk}, temp_path("rate_" + std::to_string(k) + ".h5"));
    EXPECT_NEAR(number(ex, "solver_report", "loading_periods"), periods[k], 1e-9);
    error[k] = (number(ex, "tensile", "E") - E) / E;
  }
  EXPECT_GT(error[0], 0.0) << "the viscous stress adds to the elastic one";
  EXPECT_LT(error[0], 0.05);
  EXPECT_NEAR(error[0] / error[1], 2.0, 0.2) << "errors " << error[0] << " " << error[1];
  // Richardson extrapolation of the first-order law recovers the static modulus.
  EXPECT_LT(std::fabs(2 * error[1] - error[0]), 0.1 * error[0]);
}

TEST(RunScene, TimeStepOnePercentAboveTheLimitIsRefused) {
  const std::string pk = packing_file(1000, 2);
  const Json ok = run(with(kTensile, "solver: explicit\nloading: {periods: 0.2}\n"), {pk}, temp_path("limit_probe.h5"));
  const double limit = number(ok, "solver_report", "dt_limit");
  const auto yaml = [&](double f) {
    return with(kTensile, "solver: explicit\nloading: {periods: 0.2}\nexplicit: {time_step: " + fmt::format("{:.17g}", f * limit) + " s}\n");
  };
  EXPECT_NO_THROW(run(yaml(0.99), {pk}, temp_path("limit_below.h5")));
  std::filesystem::remove(temp_path("limit_above.h5"));
  try {
    run(yaml(1.01), {pk}, temp_path("limit_above.h5"));
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.context().field, "explicit.time_step");
    EXPECT_NE(std::string(e.what()).find("stability limit"), std::string::npos);
  }
  EXPECT_FALSE(std::filesystem::exists(temp_path("limit_above.h5")));
}

TEST(RunScene, SymmetryPlaneHalvesTheModel) {
  // A cubic lattice pulled along z, and its upper half with a symmetry plane through the middle
  // layer (whose in-plane beams carry half their stiffness in the half model): same force.
  const BeamLaw law{10e9, 0.5, 0.3};
  const double R = 0.5e-3;
  const int nz = 7;
  auto write = [&](bool half) {
    Model full = lattice(4, 4, nz, R, law);
    Specimen sp;
    const double zmid = 2 * R * (nz / 2);
    std::vector<std::int64_t> keep(full.size(), -1);
    std::size_t k = 0;
    for (std::size_t i = 0; i < full.size(); ++i) {
      if (half && full.particles.x[3 * i + 2] < zmid - 1e-9) continue;
      keep[i] = static_cast<std::int64_t>(k++);
      for (int d = 0; d < 3; ++d) sp.position.push_back(full.particles.x[3 * i + d]);
      sp.radius.push_back(R);
      sp.phase.push_back(0);
    }
    const auto& pairs = full.beams()->pairs();
    for (std::size_t b = 0; b < pairs.size() / 2; ++b) {
      const auto i = keep[pairs[2 * b]], j = keep[pairs[2 * b + 1]];
      if (i < 0 || j < 0) continue;
      sp.pairs.insert(sp.pairs.end(), {static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
      const bool in_plane = std::fabs(sp.position[3 * i + 2] - zmid) < 1e-9 && std::fabs(sp.position[3 * j + 2] - zmid) < 1e-9;
      sp.kind.push_back(half && in_plane ? 1 : 0);
    }
    BeamLaw weak = law;
    weak.E *= 0.5;
    Model m = build_model(sp, {law, weak, law}, {1000, 1000});
    return m;
  };
  // Solve both with the linear solver directly (custom boundaries).
  auto solve = [&](Model& m, bool half) {
    Boundary b;
    const auto fixed = b.add_motion({});
    Motion pull;
    pull.kind = Motion::Kind::displacement;
    pull.value = half ? 1e-7 : 2e-7;
    const auto up = b.add_motion(pull);
    double zmin = 1e9, zmax = -1e9;
    for (std::size_t i = 0; i < m.size(); ++i) {
      zmin = std::min(zmin, m.particles.x[3 * i + 2]);
      zmax = std::max(zmax, m.particles.x[3 * i + 2]);
    }
    double force = 0;
    for (std::size_t i = 0; i < m.size(); ++i) {
      const double z = m.particles.x[3 * i + 2];
      const auto p = static_cast<std::uint32_t>(i);
      if (z < zmin + 1e-9) {
        if (half) {  // symmetry plane z: no normal displacement, no rotation about x and y
          b.constrain(p, uz, fixed, z);
          b.constrain(p, rx, fixed, 0);
          b.constrain(p, ry, fixed, 0);
        } else {
          b.constrain(p, uz, fixed, z);
        }
      }
      if (z > zmax - 1e-9) b.constrain(p, uz, up, z);
    }
    // Rigid-body motions in the plane: the particle at (0, 0, zmin) held in x and y, the one at
    // (xmax, 0, zmin) in y (both at y = 0: the lateral contraction moves them alike).
    std::uint32_t a = 0, c = 0;
    for (std::size_t i = 0; i < m.size(); ++i) {
      const double* x = &m.particles.x[3 * i];
      if (std::fabs(x[2] - zmin) < 1e-9 && std::fabs(x[1]) < 1e-9) {
        if (std::fabs(x[0]) < 1e-9) a = static_cast<std::uint32_t>(i);
        if (std::fabs(x[0] - 6 * R) < 1e-9) c = static_cast<std::uint32_t>(i);
      }
    }
    b.constrain(a, ux, fixed, m.particles.x[3 * a]);
    b.constrain(a, uy, fixed, m.particles.x[3 * a + 1]);
    b.constrain(c, uy, fixed, m.particles.x[3 * c + 1]);
    b.finalise();
    const std::vector<double> pres = b.displacements(1.0);
    LinearSettings s;
    s.method = LinearSettings::Method::direct;
    const LinearSolution sol = solve_linear(m, b, pres, {}, s);
    for (std::size_t k = 0; k < pres.size(); ++k)
      if (b.constraints[k].motion == up) force += sol.reactions[k];
    return force;
  };
  Model full = write(false), half = write(true);
  const double f_full = solve(full, false), f_half = solve(half, true);
  EXPECT_GT(f_full, 0);
  EXPECT_NEAR(f_half, f_full, 1e-6 * f_full);
}

TEST(RunScene, GroupsSelectByGeometry) {
  const BeamLaw law{10e9, 0.5, 0.3};
  const double R = 0.5e-3;
  Model m = lattice(5, 4, 3, R, law);  // x 0..4 mm, y 0..3 mm, z 0..2 mm (centres)
  const Scene s = scene_from(R"(
material: {E_mu: 10 GPa, r_mu: 0.5}
groups:
  left: {plane: {axis: x, at: min, depth: 0.5 mm}}
  right: {plane: {axis: x, at: max, depth: 0.5 mm}}
  middle: {plane: {axis: x, at: 2 mm, depth: 0.5 mm}}
  upper: {half_space: {point: [0, 0, 1.5 mm], normal: [0, 0, 1]}}
  core: {box: {min: [0.35, 0.35, 0.35], max: [0.65, 0.65, 0.65], relative: true}}
  some: {ids: [0, 7, 59]}
  everything: {all: true}
boundary:
  - {group: left, fix: all}
  - {group: right, displacement: {x: 1 um}}
  - {group: middle, symmetry: y}
sensors:
  - {name: pull, force: right}
  - {energies: true}
)");
  const ResolvedScene r = resolve_scene(s, m, 1.0);
  EXPECT_EQ(r.groups.at("left").size(), 12u);
  EXPECT_EQ(r.groups.at("right").size(), 12u);
  EXPECT_EQ(r.groups.at("middle").size(), 12u);
  EXPECT_EQ(r.groups.at("upper").size(), 20u);
  EXPECT_EQ(r.groups.at("core").size(), 2u);  // x = 2 mm, y = 1 and 2 mm, z = 1 mm
  EXPECT_EQ(r.groups.at("some").size(), 3u);
  EXPECT_EQ(r.groups.at("everything").size(), 60u);
  // left: 12 particles x 6 DOFs, right: 12 x ux, middle: 12 x (uy, rx, rz).
  EXPECT_EQ(r.boundary.constraints.size(), 12u * 6 + 12 + 12 * 3);
  EXPECT_TRUE(r.needs_energy);
}
