// DEM solver benchmarks: explicit step throughput, linear-static solves of blocks and
// slender cantilevers, scaling with N. Prints Markdown tables (results in docs/benchmarks.md).
//   bench_dem explicit [n ...]     ns per bond-step on 1 and 2 threads (random packings, z 8.2),
//                                  with and without the volumetric term
//   bench_dem explicit-dcb [n ...] the same on the DCB's beam, with and without its interface links
//   bench_dem explicit-loop n s [beta]  the plain step (or with energies and damping beta) for s seconds (for perf)
//   bench_dem volumetric-bound [n] smallest eigenvalue of the free stiffness against b of the
//                                  volumetric term (dense, n particles: where positive definiteness ends)
//   bench_dem linear [n ...]       linear-static tensile solve of a cube: AMG-CG (and CHOLMOD up to 30k)
//   bench_dem cantilever [n ...]   slender cantilever (length / thickness 20) under a tip load
//   bench_dem beams                the analytical beam checks (values)
//   bench_dem timestep             eq. 9 against Lanczos; eq. 10 against Belytschko
#include <omp.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/core/progress.hpp"
#include "sfrc/core/config.hpp"
#include "sfrc/dem/bonds/physics.hpp"
#include "sfrc/dem/model/build.hpp"
#include "sfrc/dem/solvers/explicit.hpp"
#include "sfrc/dem/linalg/petsc_gamg.hpp"
#include "sfrc/dem/solvers/linear_static.hpp"
#include "sfrc/dem/scenes/tensile.hpp"
#include "sfrc/pack/packing.hpp"

using namespace sfrc;
using namespace sfrc::dem;

namespace {

const BeamLaw kLaw{10e9, 0.5, 0.3};

Specimen specimen(std::size_t n, std::array<double, 3> box, double compacity = 0.62) {
  pack::PackSettings s;
  s.particles = n;
  s.compacity = compacity;
  const std::uint64_t seed = 1;
  s.box.size = box;
  s.seed = seed;
  s.threads = 2;
  const pack::Packing p = pack::pack(s);
  Specimen sp;
  sp.box.size = p.box.size;
  sp.box.compacity = p.compacity();
  sp.position = p.position;
  sp.radius = p.radius;
  sp.phase.assign(p.size(), 0);
  sp.pairs = p.pairs;
  sp.kind.assign(p.bonds(), 0);
  return sp;
}

// The tensile boundary of the scene reader (sliding faces along x).
Boundary tensile_boundary(const Model& m, double strain, double duration) {
  TensileSpec t;
  t.strain = strain;
  return resolve_scene(tensile_scene(t), m, duration).boundary;
}

// One timed explicit run: seconds per step over `steps` after a warm-up, and the bond force pass
// alone for as many steps.
struct StepTiming {
  double step = 0, force_pass = 0;
};
StepTiming time_steps(Model& m, const ExplicitSettings& s, int steps) {
  ExplicitSolver solver(m, tensile_boundary(m, 1e-4, 1e-6), s);
  solver.run(20);  // warm up
  const double t0 = bench::now();
  solver.run(static_cast<std::uint64_t>(steps));
  const double t1 = bench::now();
  std::vector<double> f(3 * m.size()), mm(3 * m.size());
  const double t2 = bench::now();
  for (int k = 0; k < steps; ++k) m.forces(f.data(), mm.data(), nullptr);
  const double t3 = bench::now();
  return {(t1 - t0) / steps, (t3 - t2) / steps};
}

// The plain step, with the energies, with the paper's stiffness-proportional damping (from the
// force rate, the default with these elastic beams, and by the stiffness product), on 1 and 2
// threads (the bits do not depend on it), and for the DCB's specimen the same with the interface
// links of the delamination scene on its mid-plane ("DCB mix"): ns per bond-step counts beams and
// links alike.
void bench_explicit(const std::vector<std::size_t>& sizes, bool dcb) {
  std::printf("| N | beams | links | variant | threads | steps | s/step | ns/bond-step | vs plain | force pass share | state B/particle |\n"
              "|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (std::size_t n : sizes) {
    const double edge = 1e-3 * std::cbrt(static_cast<double>(n) / 1e5);
    // The DCB pipeline's 45 x 6 x 3 mm beam at compacity 0.59, or a cube.
    const Specimen sp = dcb ? specimen(n, {45e-3, 6e-3, 3e-3}, 0.59) : specimen(n, {edge, edge, edge});
    const int steps = n >= 300000 ? 100 : n >= 100000 ? 200 : 1000;
    const char* names[7] = {"plain",
                            "energies tracked",
                            "energies + stiffness damping (beta 2)",
                            "DCB mix, energies tracked",
                            "volumetric term (b -0.4)",
                            "volumetric term, energies + stiffness damping",
                            "energies + stiffness damping by the product"};
    BeamLaw volumetric_law = kLaw;
    volumetric_law.volumetric = -0.4;
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      double plain = 0;
      for (int variant = 0; variant < 7; ++variant) {
        if (dcb ? (variant != 0 && variant != 3) : variant == 3) continue;
        BuildReport br;
        BuildOptions o;
        Model m;
        std::size_t links = 0;
        if (variant == 3) {
          // The delamination scene's physics as dcb.yaml configures it (strength scaled as there).
          const Config c = Config::from_text(
              "physics: [beams, interface_links]\n"
              "interface_links: {axis: z, normal_strength: 170 MPa, shear_strength: 170 MPa, G_Ic: 0.56 N/mm,\n"
              "                  G_IIc: 0.56 N/mm, precrack: {axis: x, length: 13.5 mm}, contact: false}\n",
              "bench");
          const PhysicsList physics = read_physics(c);
          for (const auto& ph : physics.physics) ph->configure_build(sp, o);
          m = build_model(sp, {kLaw, kLaw, kLaw}, {1000, 1000}, o, &br);
          for (const auto& ph : physics.physics) ph->add_bonds(PhysicsBuild{sp, {kLaw, kLaw, kLaw}, br, "bench"}, m);
          links = m.bond_count() - m.beams()->size();
        } else if (variant == 4 || variant == 5) {
          m = build_model(sp, {volumetric_law, volumetric_law, volumetric_law}, {1000, 1000}, o, &br);
        } else {
          m = build_model(sp, {kLaw, kLaw, kLaw}, {1000, 1000}, o, &br);
        }
        ExplicitSettings s;
        s.mass_scaling = 0.05;
        s.track_energy = variant >= 1 && variant != 4;
        s.beta = variant == 2 || variant == 5 || variant == 6 ? 2.0 : 0.0;
        if (variant == 6) s.stiffness_damping = StiffnessDamping::product;
        s.lanczos_iterations = 50;
        const StepTiming t = time_steps(m, s, steps);
        const double bonds = static_cast<double>(m.bond_count());
        const double ns = 1e9 * t.step / bonds;
        if (variant == 0) plain = ns;
        std::printf("| %zu | %zu | %zu | %s | %d | %d | %.3e | %.1f | %.2f | %.0f %% | %.0f |\n", n, m.beams()->size(), links,
                    names[variant], threads, steps, t.step, ns, ns / plain, 100.0 * t.force_pass / t.step,
                    static_cast<double>(br.bytes + 12 * 8 * n) / static_cast<double>(n));
        std::fflush(stdout);
      }
    }
  }
}

// The plain step alone, for `seconds` after the set-up (which "stepping" on stderr marks): for a
// profiler attached to the process then (perf stat -p).
void bench_explicit_loop(std::size_t n, double seconds, double beta) {
  const double edge = 1e-3 * std::cbrt(static_cast<double>(n) / 1e5);
  const Specimen sp = specimen(n, {edge, edge, edge});
  BuildReport br;
  Model m = build_model(sp, {kLaw, kLaw, kLaw}, {1000, 1000}, {}, &br);
  ExplicitSettings s;
  s.mass_scaling = 0.05;
  s.track_energy = beta > 0;
  s.beta = beta;
  s.lanczos_iterations = 50;
  ExplicitSolver solver(m, tensile_boundary(m, 1e-4, 1e-6), s);
  solver.run(20);
  std::fprintf(stderr, "stepping\n");
  std::fflush(stderr);
  std::uint64_t steps = 0;
  const double t0 = bench::now();
  while (bench::now() - t0 < seconds) {
    solver.run(10);
    steps += 10;
  }
  const double t = bench::now() - t0;
  std::printf("%zu particles, %zu bonds: %llu steps in %.2f s, %.1f ns per bond-step\n", n, m.bond_count(),
              static_cast<unsigned long long>(steps), t, 1e9 * t / (static_cast<double>(steps) * static_cast<double>(m.bond_count())));
}

// The assembled AMG is run for comparison up to this size (its matrix alone is 2.7 kB per particle).
constexpr std::size_t assembled_limit = 1000000;

void bench_linear(const std::vector<std::size_t>& sizes, bool cantilever) {
  std::printf("| N | shape | bonds | method | iterations | residual | reaction balance | assemble s | setup s | solve s | total s "
              "| levels | matrix MiB | solver MiB | peak RSS MiB (B/particle) | result |\n"
              "|---:|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---|\n");
  for (std::size_t n : sizes) {
    // Cube, or a 20 x 1 x 1 arm of the same particle size.
    const double d = 1e-3 * std::cbrt(1.0 / 1e5);  // edge of a cube of 1e5 particles is 1 mm
    const double a = cantilever ? d * std::cbrt(static_cast<double>(n) / 20.0) : d * std::cbrt(static_cast<double>(n));
    const std::array<double, 3> box = cantilever ? std::array<double, 3>{20 * a, a, a} : std::array<double, 3>{a, a, a};
    const Specimen sp = specimen(n, box, cantilever ? 0.58 : 0.62);  // walls cost compacity in a thin arm
    BuildReport br;
    Model m = build_model(sp, {kLaw, kLaw, kLaw}, {1000, 1000}, {}, &br);
    Boundary b;
    std::vector<double> loads(6 * m.size(), 0.0);
    std::size_t model_bytes = Particles::bytes_per_particle() * m.size();
    for (const auto& set : m.bonds) model_bytes += set->bytes();
    if (cantilever) {
      // Clamped at x = 0, a tip load along z spread over the far end's layer.
      Scene s;
      s.groups.push_back({"root", {}});
      s.groups.back().second.kind = Selector::Kind::plane;
      s.groups.back().second.at = Selector::At::min;
      s.groups.push_back({"tip", {}});
      s.groups.back().second.kind = Selector::Kind::plane;
      s.groups.back().second.at = Selector::At::max;
      BoundarySpec fix;
      fix.group = "root";
      fix.dofs.fill(true);
      s.boundary.push_back(fix);
      const ResolvedScene r = resolve_scene(s, m, 1.0);
      b = r.boundary;
      const auto& tip = r.groups.at("tip");
      for (auto i : tip) loads[6 * i + 2] = 1e-3 / static_cast<double>(tip.size());
    } else {
      b = tensile_boundary(m, 1e-4, 1.0);
    }
    b.finalise();
    const std::vector<double> pres = b.displacements(1.0);
    // AMG matrix-free (stored and implicit finest prolongator), AMG assembled, PETSc's GAMG
    // (assembled), CHOLMOD, Jacobi.
    enum Variant { free_stored, free_implicit, assembled, petsc, direct, jacobi };
    for (int variant = free_stored; variant <= jacobi; ++variant) {
      if ((variant == assembled || variant == petsc) && n > assembled_limit) continue;
      if (variant == petsc && !petsc_built()) continue;
      if (variant == direct && n > 30000) continue;  // CHOLMOD with the reference BLAS: minutes and GBs beyond
      if (variant == jacobi && n > 100000) continue;
      LinearSettings s;
      s.method = variant <= assembled ? LinearSettings::Method::amg
                 : variant == petsc   ? LinearSettings::Method::petsc
                 : variant == direct  ? LinearSettings::Method::direct
                                      : LinearSettings::Method::jacobi;
      s.stiffness = variant <= free_implicit ? LinearSettings::Operator::matrix_free : LinearSettings::Operator::assembled;
      s.amg.implicit_prolongator = variant == free_implicit;
      bench::reset_peak_rss();
      s.max_iterations = 20000;
      const double t0 = bench::now();
      const LinearSolution sol = solve_linear(m, b, pres, loads, s);
      const double t1 = bench::now();
      const LinearReport& r = sol.report;
      std::string levels;
      for (const auto& l : r.levels) levels += (levels.empty() ? "" : "/") + std::to_string(l.rows);
      const double per = 1.0 / static_cast<double>(n);
      std::fprintf(stderr,
                   "bytes per particle: model %.0f, system %.0f, matrix %.0f, prolongators %.0f, coarse operators %.0f, "
                   "smoothers %.0f, level vectors %.0f, coarsest factor %.0f; blocks per row by level:",
                   static_cast<double>(model_bytes) * per, static_cast<double>(r.system_bytes) * per,
                   static_cast<double>(r.matrix_bytes) * per, static_cast<double>(r.amg_bytes.prolongators) * per,
                   static_cast<double>(r.amg_bytes.coarse_operators) * per, static_cast<double>(r.amg_bytes.smoothers) * per,
                   static_cast<double>(r.amg_bytes.vectors) * per, static_cast<double>(r.amg_bytes.coarsest_factor) * per);
      for (const auto& l : r.levels)
        std::fprintf(stderr, " A %.1f P %.1f", double(l.blocks) / double(l.rows), double(l.prolongator_blocks) / double(l.rows));
      std::fprintf(stderr, "\n");
      double result = 0;
      if (cantilever) {
        for (std::size_t i = 0; i < m.size(); ++i) result = std::max(result, sol.u[3 * i + 2]);
      } else {
        for (std::size_t k = 0; k < b.constraints.size(); ++k)
          if (b.motions[b.constraints[k].motion].kind == Motion::Kind::displacement) result += sol.reactions[k];
      }
      const double peak = bench::phase_peak_rss_mib();
      std::printf("| %zu | %s | %zu | %s | %d | %.1e | %.1e | %.2f | %.2f | %.2f | %.2f | %s | %.0f | %.0f | %.0f (%.0f) | %s %.6e |\n",
                  n, cantilever ? "arm 20:1:1" : "cube", br.bonds, (r.method + (variant <= assembled ? " " + r.stiffness : "") + (variant == free_implicit ? ", implicit P" : "")).c_str(), r.iterations, r.residual, r.balance,
                  r.seconds_assemble, r.seconds_setup, r.seconds_solve, t1 - t0, levels.c_str(),
                  static_cast<double>(r.matrix_bytes) / 1048576.0, static_cast<double>(r.solver_bytes) / 1048576.0,
                  peak, peak * 1048576.0 / static_cast<double>(n), cantilever ? "tip deflection m" : "force N", result);
      std::fflush(stdout);
    }
  }
}

// The analytical beam checks on a chain of 21 particles (the tests assert them; this prints them).
void bench_beams() {
  const std::size_t n = 21;
  const double R = 0.5e-3;
  std::printf("| check | formula | computed | analytical | relative error |\n|---|---|---:|---:|---:|\n");
  for (double r : {0.05, 0.5, 0.99}) {
    const BeamLaw law{10e9, r, 0.3};
    Model m;
    for (std::size_t k = 0; k < n; ++k) {
      const double mass = 1000 * 4.0 / 3.0 * 3.141592653589793 * R * R * R;
      m.particles.add(2 * R * static_cast<double>(k), 0, 0, R, mass, 0.4 * mass * R * R);
    }
    std::vector<std::uint32_t> pairs;
    for (std::uint32_t k = 0; k + 1 < n; ++k) pairs.insert(pairs.end(), {k, k + 1});
    m.bonds.push_back(std::make_unique<BeamBonds>(m.particles, pairs, std::vector<std::uint8_t>{}, std::vector<BeamLaw>{law}));
    Boundary b;
    const auto fixed = b.add_motion({});
    for (int d = 0; d < 6; ++d) b.constrain(0, d, fixed, 0.0);
    b.finalise();
    const double L = 2 * R * (n - 1), a = r * R, A = 3.141592653589793 * a * a, I = A * a * a / 4, J = 2 * I;
    const double E = law.E, G = E / 2.6;
    struct Case {
      const char* name;
      const char* formula;
      int dof, out;
      double load, want;
    };
    const double P = 1e-3, M = 1e-6;
    const Case cases[] = {{"axial", "F L / (E A)", ux, ux, P, P * L / (E * A)},
                          {"cantilever tip deflection", "P L^3 / (3 E I)", uy, uy, P, P * L * L * L / (3 * E * I)},
                          {"cantilever end rotation", "P L^2 / (2 E I)", uy, rz, P, P * L * L / (2 * E * I)},
                          {"pure bending, end rotation", "M L / (E I)", rz, rz, M, M * L / (E * I)},
                          {"pure bending, deflection", "M L^2 / (2 E I)", rz, uy, M, M * L * L / (2 * E * I)},
                          {"torsion", "M L / (G J)", rx, rx, M, M * L / (G * J)}};
    for (const Case& c : cases) {
      std::vector<double> loads(6 * n, 0.0);
      loads[6 * (n - 1) + c.dof] = c.load;
      LinearSettings s;
      s.method = LinearSettings::Method::direct;
      const LinearSolution sol = solve_linear(m, b, std::vector<double>(b.constraints.size(), 0.0), loads, s);
      const double got = c.out < 3 ? sol.u[3 * (n - 1) + c.out] : sol.theta[3 * (n - 1) + c.out - 3];
      std::printf("| %s, r_mu %.2f | %s | %.6e | %.6e | %.1e |\n", c.name, r, c.formula, got, c.want,
                  std::fabs(got - c.want) / std::fabs(c.want));
    }
  }
}

// eq. 9 against the Lanczos highest frequency, on random packings.
void bench_time_step() {
  std::printf("| r_mu | particles | dt_crit (eq. 9 bound) s | 2 / omega_max (Lanczos) s | ratio | Lanczos steps |\n"
              "|---:|---:|---:|---:|---:|---:|\n");
  const Specimen sp = specimen(5000, {0.37e-3, 0.37e-3, 0.37e-3}, 0.6);
  for (double r : {0.05, 0.2, 0.5, 0.8, 1.0}) {
    const BeamLaw law{10e9, r, 0.3};
    Model m = build_model(sp, {law, law, law}, {1000, 1000});
    ExplicitSettings s;
    ExplicitSolver solver(m, Boundary{}, s);
    const Stability& st = solver.stability();
    std::printf("| %.2f | %zu | %.4e | %.4e | %.3f | %d |\n", r, m.size(), st.dt_critical, 2 / st.omega_max,
                st.dt_critical * st.omega_max / 2, st.lanczos_iterations);
  }
  std::printf("\n| beta (eq. 10) | dt / dt_crit by eq. 10 | Belytschko bound / dt_crit, xi = beta / 2 | eq. 10 / bound | with Ct = 0.3 |\n"
              "|---:|---:|---:|---:|---:|\n");
  for (double beta : {0.5, 1.0, 1.5, 2.0, 3.0, 5.0, 10.0, 15.0, 50.0}) {
    const double eq10 = 1.0 / std::max(beta, 1.0), bound = damped_stability_limit(2.0, beta / 2);
    std::printf("| %.1f | %.4f | %.4f | %.3f | %.3f |\n", beta, eq10, bound, eq10 / bound, 0.3 * eq10 / bound);
  }
}

}  // namespace

// The free stiffness K (elements + strain averaging) of a packing, dense, for b down past the
// range the readers accept: its lowest eigenvalue above the six rigid-body modes, relative to
// the highest. Negative: the network is no longer positive definite.
void bench_volumetric_bound(std::size_t n) {
  const Specimen sp = specimen(n, {1e-3, 1e-3, 1e-3}, 0.5);
  std::printf("| particles | z | r_mu | b | lowest eigenvalue / highest (7th of the spectrum) |\n|---:|---:|---:|---:|---:|\n");
  for (double r : {0.05, 0.3, 0.5}) {
    for (double b : {0.0, -0.5, -0.8, -0.9, -0.95, -1.0, -1.05, -1.1, -1.2, -1.4}) {
      BeamLaw law{10e9, r, 0.3};
      law.volumetric = b;
      Model m = build_model(sp, {law, law, law}, {1000, 1000});
      const std::size_t N = 6 * m.size();
      const BlockMatrix K = assemble_stiffness(m);
      const StrainAveraging avg = m.beams()->strain_averaging(m.particles);
      Eigen::MatrixXd D(static_cast<Eigen::Index>(N), static_cast<Eigen::Index>(N));
      std::vector<double> e(N, 0.0), y(N);
      for (std::size_t c = 0; c < N; ++c) {
        e[c] = 1.0;
        std::fill(y.begin(), y.end(), 0.0);
        K.multiply(e.data(), y.data());
        avg.add_product(e.data(), y.data());
        for (std::size_t r2 = 0; r2 < N; ++r2) D(static_cast<Eigen::Index>(r2), static_cast<Eigen::Index>(c)) = y[r2];
        e[c] = 0.0;
      }
      if (D.diagonal().minCoeff() <= 0) {  // indefinite already on the diagonal
        std::printf("| %zu | %.2f | %.2f | %.2f | a diagonal entry <= 0 |\n", m.size(),
                    2.0 * static_cast<double>(m.bond_count()) / static_cast<double>(m.size()), r, b);
        continue;
      }
      // Diagonal scaling (rotations and translations have different units).
      Eigen::VectorXd s = D.diagonal().cwiseSqrt().cwiseInverse();
      const Eigen::MatrixXd A = s.asDiagonal() * D * s.asDiagonal();
      const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (A + A.transpose()), Eigen::EigenvaluesOnly).eigenvalues();
      std::printf("| %zu | %.2f | %.2f | %.2f | %.3e |\n", m.size(), 2.0 * static_cast<double>(m.bond_count()) / static_cast<double>(m.size()),
                  r, b, ev(6) / ev(static_cast<Eigen::Index>(N) - 1));
      std::fflush(stdout);
    }
  }
}

int main(int argc, char** argv) {
  log::init(-1);
  Progress::set_mode(Progress::Mode::silent);
  const std::string what = argc > 1 ? argv[1] : "explicit";
  std::vector<std::size_t> sizes;
  for (int k = 2; k < argc; ++k) sizes.push_back(static_cast<std::size_t>(std::atof(argv[k])));
  if (what == "explicit" || what == "explicit-dcb") {
    if (sizes.empty()) sizes = {10000, 100000};
    bench::print_header(what == "explicit" ? "sfrc-dem explicit step (cube, random packing, compacity 0.62, z 8.2, r_mu 0.5)"
                                           : "sfrc-dem explicit step (the DCB's 45 x 6 x 3 mm beam, compacity 0.59, links on its mid-plane)",
                        argc, argv);
    bench_explicit(sizes, what == "explicit-dcb");
  } else if (what == "explicit-loop") {
    bench_explicit_loop(sizes.empty() ? 100000 : sizes[0], argc > 3 ? std::atof(argv[3]) : 20.0, argc > 4 ? std::atof(argv[4]) : 0.0);
  } else if (what == "linear" || what == "cantilever") {
    if (sizes.empty()) sizes = {10000, 30000, 100000};
    bench::print_header(what == "linear" ? "sfrc-dem linear-static tensile solve of a cube"
                                         : "sfrc-dem linear-static slender cantilever (20:1:1), tip load",
                        argc, argv);
    bench_linear(sizes, what == "cantilever");
  } else if (what == "beams") {
    bench::print_header("Cohesive beams against Euler-Bernoulli (chain of 21 particles, clamped, tip load, CHOLMOD)", argc, argv);
    bench_beams();
  } else if (what == "volumetric-bound") {
    bench::print_header("The volumetric term's b against positive definiteness (dense spectrum of the free stiffness)", argc, argv);
    bench_volumetric_bound(sizes.empty() ? 300 : sizes[0]);
  } else if (what == "timestep") {
    bench::print_header("Time step: eq. 9 against the highest frequency; eq. 10 against Belytschko's bound", argc, argv);
    bench_time_step();
  } else {
    std::fprintf(stderr, "usage: bench_dem explicit|explicit-dcb|linear|cantilever|beams|timestep|volumetric-bound [n ...]\n");
    return 2;
  }
  return 0;
}
