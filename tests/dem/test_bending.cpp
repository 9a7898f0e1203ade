// The three-point bending scene (paper sec. 5): its supports carry the load, its elastic slope
// against beam theory of the same beam, the half beam on its symmetry plane against the whole
// beam, and a single fibre debonding along its interface end to end (interface links on the
// fibre's surface, the energy balance, the energy spent per debonded area).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dem_run_util.hpp"
#include "sfrc/dem/scenes/bending.hpp"
#include "sfrc/io/h5.hpp"
#include "sfrc/micro/fibres.hpp"
#include "sfrc/pack/phases.hpp"

using namespace sfrc;
using namespace sfrc::dem;
using namespace sfrc::dem::test;

namespace {

constexpr double kBeamLength = 5e-3, kSection = 1e-3;

// A beam of square section 1 x 1 mm packed along x.
std::string packed_beam(const std::string& name, std::size_t particles, double length) {
  return packed_box(name, {length, kSection, kSection}, particles, 0.59, 7);
}

std::string beam_packing() { return packed_beam("bending_beam", 4000, kBeamLength); }

// The whole beam of which beam_packing() is half, packed at the same density. (Mirroring the
// half would not do: the two wall layers facing at the seam make a soft joint at mid-span.)
std::string whole_beam() { return packed_beam("bending_whole_beam", 8000, 2 * kBeamLength); }

const char* kBeams = "material: {E_mu: 10 GPa, r_mu: 0.3, density: 1000 kg/m^3}\n";

struct BendingRun {
  std::vector<double> deflection, below, force, support, broken, damaged, broken_area, dissipated, work, balance;
  double span = 0;
};

BendingRun read_bending(const std::string& path) {
  const io::File f = io::File::open_read(path);
  const io::Group s = f.group("series");
  BendingRun r;
  r.deflection = s.read<double>("deflection");
  r.below = s.read<double>("deflection_below");
  r.force = s.read<double>("force");
  r.support = s.read<double>("support_force");
  r.broken = s.read<double>("broken_ratio");
  r.damaged = s.read<double>("damaged_ratio");
  r.broken_area = s.read<double>("broken_area");
  r.dissipated = s.read<double>("dissipated");
  r.work = s.read<double>("external_work");
  r.balance = s.read<double>("energy_balance_error");
  r.span = f.group("bending").attribute_number("span");
  return r;
}

double slope(const BendingRun& r) { return r.force.back() / r.deflection.back(); }

}  // namespace

TEST(Bending, BeamTheorySlopesFollowTheirFormulas) {
  // Euler-Bernoulli: P / delta = 48 EI / S^3; Timoshenko adds S / (4 kappa GA); the half beam carries P / 2.
  const double S = 0.01, EI = 5e-5, GA = 250.0;
  EXPECT_NEAR(bending_slope(S, EI, 0.0, false), 48 * EI / (S * S * S), 1e-9 * 48 * EI / (S * S * S));
  const double timoshenko = 1 / (S * S * S / (48 * EI) + S / (4 * (5.0 / 6.0) * GA));
  EXPECT_NEAR(bending_slope(S, EI, GA, false), timoshenko, 1e-12 * timoshenko);
  EXPECT_NEAR(bending_slope(S, EI, GA, true), 0.5 * timoshenko, 1e-12 * timoshenko);
}

TEST(Bending, SectionSharesItsStiffnessAmongThePhasesAsTheParticlesDo) {
  // Homogeneous: E b h^3 / 12 and G b h. The glass particles of a layer |z - z_mid| < h / 6
  // (a third of the area, 1/27 of the second moment: sum of their weights) raise EI by
  // (E_f - E_m) times their share.
  pack::Packing packed = pack::read_packing(beam_packing());
  Particles p;
  p.resize(packed.size());
  for (std::size_t i = 0; i < packed.size(); ++i) {
    for (int a = 0; a < 3; ++a) p.x0[3 * i + a] = p.x[3 * i + a] = packed.position[3 * i + a];
    p.radius[i] = packed.radius[i];
    p.phase[i] = 0;
  }
  BendingGeometry g;
  const double E = 2e9, G = 0.8e9;
  bending_section(p, {E, E}, {G, G}, g);
  const Extent ext = extent(p);
  const double b = ext.hi[1] - ext.lo[1], h = ext.hi[2] - ext.lo[2];
  const double I = b * h * h * h / 12;
  EXPECT_NEAR(g.EI, E * I, 1e-12 * E * I);
  EXPECT_NEAR(g.GA, G * b * h, 1e-12 * G * b * h);
  const double z_mid = 0.5 * (ext.lo[2] + ext.hi[2]);
  std::size_t glass = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.phase[i] = std::fabs(p.x0[3 * i + 2] - z_mid) < h / 6;
    glass += p.phase[i];
  }
  ASSERT_GT(glass, p.size() / 5);
  bending_section(p, {E, 10 * E}, {G, 10 * G}, g);
  // The outer layer's centres lie a radius inside the faces: the matrix's share is underweighted
  // by a few %, the glass layer's increment overweighted (1.40 E I here against 1.33).
  EXPECT_NEAR(g.EI, E * I * (1 + 9.0 / 27), 0.25 * 9.0 / 27 * E * I);
  EXPECT_NEAR(g.GA, G * b * h * (1 + 9.0 / 3), 0.1 * 9.0 / 3 * G * b * h);
}

TEST(Bending, SupportsCarryTheLoadAndTheSlopeMeetsTimoshenkoBeamTheory) {
  const std::string out = temp_path("bending_linear.h5");
  run(std::string("scene: bending\nsolver: linear-static\n") + kBeams + "bending: {displacement: 0.01 mm}\n",
      {beam_packing()}, out);
  const BendingRun r = read_bending(out);
  ASSERT_EQ(r.force.size(), 2u);
  // Static balance: the supports carry what the loading line pushes.
  EXPECT_NEAR(r.support.back(), r.force.back(), 1e-8 * r.force.back());
  EXPECT_NEAR(r.deflection.back(), 1e-5, 1e-15);
  EXPECT_GT(r.span, 1.9 * kBeamLength);
  // The same beams' modulus and Poisson ratio from a tensile test of the same block.
  const Json t = run(std::string("scene: tensile\nsolver: linear-static\n") + kBeams + "tensile: {axis: x, strain: 1e-4}\n",
                     {beam_packing()}, temp_path("bending_tensile.h5"));
  const double E = number(t, "tensile", "E"), nu = number(t, "tensile", "nu");
  const double EI = E * kSection * kSection * kSection * kSection / 12, GA = E / (2 * (1 + nu)) * kSection * kSection;
  const double theory = bending_slope(r.span, EI, GA, true);
  // About 9 particles across the section: the surface layers, bonded on one side only, are
  // softer than the bulk the tensile test measures, and they carry most of the bending
  // (docs/validation.md, "Bending").
  EXPECT_NEAR(slope(r), theory, 0.2 * theory) << "E " << E << " nu " << nu;
}

TEST(Bending, HalfBeamOnItsSymmetryPlaneMatchesTheWholeBeam) {
  const std::string half = temp_path("bending_half.h5"), whole = temp_path("bending_whole.h5");
  // The whole beam is solved by multigrid: its reactions balance the load to the balance
  // tolerance asked for, tighter than the check below.
  const std::string scene =
      std::string("scene: bending\nsolver: linear-static\nlinear: {balance_tolerance: 1e-10}\n") + kBeams;
  run(scene + "bending: {displacement: 0.01 mm}\n", {beam_packing()}, half);
  run(scene + "bending: {displacement: 0.01 mm, symmetry: false}\n", {whole_beam()}, whole);
  const BendingRun h = read_bending(half), w = read_bending(whole);
  EXPECT_NEAR(w.span, h.span, 1e-3 * h.span);
  // The whole beam carries twice the half's load at the same deflection, up to the two packings'
  // disorder (4 % here).
  EXPECT_NEAR(slope(w), 2 * slope(h), 0.08 * slope(w));
  EXPECT_NEAR(w.support.back(), w.force.back(), 1e-8 * w.force.back());
}

namespace {

// The paper's single-fibre specimen (sec. 5.1) at 1,500 particles: one fibre of diameter
// l / 11 along the 5 mm half beam, phases from it (sfrc-phases' assign_phases), on disk.
std::string single_fibre_model() {
  const std::string path = temp_path("bending_single_fibre_model.h5");
  if (std::filesystem::exists(path)) std::filesystem::remove(path);
  micro::FibreSet f;
  f.box_size = {kBeamLength, kSection, kSection};
  f.periodic = {false, false, false};
  f.axis = 0;
  f.centre = {0.5 * kBeamLength, 0.5 * kSection, 0.5 * kSection};
  f.length = {kBeamLength};
  f.radius = {0.5 * kBeamLength / 11};
  const pack::Packing packing = pack::read_packing(packed_beam("bending_fibre_beam", 1500, kBeamLength));
  pack::write_model(path, pack::assign_phases(packing, f), {"test", "", ""});
  return path;
}

// The single fibre's physics: PA6-like matrix and glass beams, links on the fibre's surface at
// 10 MPa, as stiff as the beams they replace, with fracture energy G_c (J/m^2) in both modes.
std::string single_fibre_physics(double G_c) {
  return fmt::format(
      "physics: [beams, interface_links]\n"
      "matrix: {{E_mu: 10 GPa, r_mu: 0.3, density: 1140 kg/m^3}}\nfibre: {{E_mu: 250 GPa, r_mu: 0.3, density: 2540 kg/m^3}}\n"
      "interface_links: {{surface: fibres, normal_strength: 10 MPa, shear_strength: 10 MPa, G_Ic: {0:g} J/m^2, "
      "G_IIc: {0:g} J/m^2, area: beam, stiffness: beam}}\n",
      G_c);
}

// The intact elastic model's linear-static run to 0.3 mm, written to temp_path(file): its report
// has the onset, the deflection at which the first link reaches eq. 24.
Json elastic_run(const std::string& model, const std::string& material, const std::string& file) {
  return run("scene: bending\nsolver: linear-static\n" + material + "bending: {displacement: 0.3 mm}\n", {model},
             temp_path(file));
}

}  // namespace

TEST(Bending, SingleFibreDebondsAlongItsInterfaceAndBalancesItsEnergy) {
  // Links on the fibre's surface only, as stiff as the beams they replace, with a fracture
  // energy small enough for links to break within the run (the pipelines run the paper's).
  const double G_c = 5.0;  // J/m^2
  const std::string out = temp_path("bending_single_fibre.h5");
  const std::string model = single_fibre_model();
  const Json j = run(
      "scene: bending\nsolver: explicit\n" + single_fibre_physics(G_c) +
          "bending: {displacement: 0.3 mm}\nexplicit: {Ct: 0.9}\nloading: {periods: 2, damping_ratio: 1, profile: linear}\n"
      "output: {frames: 0, series: 100}\n",
      {model}, out);
  const pack::Model phases = pack::read_model(model);
  std::size_t interface_bonds = 0;
  for (auto k : phases.kind) interface_bonds += k == 2;
  const double links = number(j, "interface_links", "links"), area = number(j, "interface_links", "area");
  EXPECT_EQ(links, static_cast<double>(interface_bonds));  // every fibre/matrix bond, nothing else
  const BendingRun r = read_bending(out);
  ASSERT_GT(r.force.size(), 50u);
  // Debonding grows: links break, damage spreads ahead of the broken ones, nothing heals.
  EXPECT_GT(r.broken.back(), 0.03);
  EXPECT_GT(r.damaged.back(), 2 * r.broken.back());
  for (std::size_t k = 1; k < r.force.size(); ++k) {
    EXPECT_GE(r.broken[k], r.broken[k - 1]);
    EXPECT_GE(r.dissipated[k], r.dissipated[k - 1]);
  }
  // The links that broke spent A G_c each; the damaged ones at most that.
  const double spent_by_broken = r.broken_area.back() * G_c, most = r.damaged.back() * links * area * G_c;
  EXPECT_GE(r.dissipated.back(), spent_by_broken * (1 - 1e-9));
  EXPECT_LE(r.dissipated.back(), most * (1 + 1e-9));
  // Work = elastic + kinetic + damped + dissipated.
  EXPECT_LT(std::fabs(r.balance.back()), 1e-3 * r.work.back());
}

TEST(Bending, LinearOnsetPredictsWhereTheQuasiStaticRunFirstDamagesALink) {
  // The intact elastic model's onset (a linear-static solve: the load factor at which the first
  // link reaches eq. 24) against the quasi-static path: no damage one increment before, some at it.
  const std::string model = single_fibre_model();
  const std::string material = single_fibre_physics(5) + "output: {frames: 0}\n";
  const Json linear = elastic_run(model, material, "bending_onset_linear.h5");
  const double onset = number(linear, "bending", "onset_deflection");
  ASSERT_GT(onset, 0.0);
  ASSERT_LT(onset, 3e-4);
  // Its stored energy is that of the linear solution (1/2 F d), not of the finite rotations of
  // the 0.3 mm state (3.1 times the work there).
  const BendingRun elastic = read_bending(temp_path("bending_onset_linear.h5"));
  EXPECT_LT(std::fabs(elastic.balance.back()), 1e-6 * elastic.work.back());
  const std::string out = temp_path("bending_onset_quasi_static.h5");
  run("scene: bending\nsolver: quasi-static\nlinear: {solver: direct}\nquasi_static: {increments: 10, tolerance: 1e-5}\n"
      "loading: {profile: linear}\n" +
          material + fmt::format("bending: {{displacement: {:.17g} m}}\n", 1.02 * onset),
      {model}, out);
  const BendingRun r = read_bending(out);
  ASSERT_EQ(r.deflection.size(), 11u);
  EXPECT_NEAR(r.deflection[9], 0.9 * 1.02 * onset, 1e-6 * onset);
  EXPECT_EQ(r.damaged[9], 0.0);
  EXPECT_GT(r.damaged[10], 0.0);
}

TEST(Bending, QuasiStaticRunGoesPastBrittleBreaksAndBalancesItsEnergy) {
  // At G_c = 0.2 J/m^2 the links are brittle in mode II (their onset energy above A G_c) and
  // soften steeply in mode I. Under displacement control the quasi-static solver holds their
  // damage in Newton and advances it between balances (quasi_static.damage: staggered), and goes
  // past the first breaks to 4.5 times the elastic onset; with the law's damage inside Newton
  // (damage: newton) it stops there.
  const double G_c = 0.2;  // J/m^2
  const std::string model = single_fibre_model();
  const std::string material = single_fibre_physics(G_c) + "output: {frames: 0}\n";
  const Json linear = elastic_run(model, material, "bending_events_linear.h5");
  const double onset = number(linear, "bending", "onset_deflection");
  ASSERT_GT(onset, 0.0);
  const double links = number(linear, "interface_links", "links");
  EXPECT_EQ(number(linear, "interface_links", "brittle_mode_II"), links);
  const double end = 4.5 * onset;
  const std::string scene = "scene: bending\nsolver: quasi-static\nlinear: {solver: direct}\nloading: {profile: linear}\n" +
                            material + fmt::format("bending: {{displacement: {:.17g} m}}\n", end);
  const std::string out = temp_path("bending_staggered_quasi_static.h5");
  const Json j = run(scene + "quasi_static: {increments: 15, tolerance: 1e-6}\n", {model}, out);
  const BendingRun r = read_bending(out);
  ASSERT_EQ(r.deflection.size(), 16u);
  EXPECT_NEAR(r.deflection.back(), end, 1e-6 * onset);
  EXPECT_GT(r.broken.back(), 0.02);
  std::size_t drops = 0;
  for (std::size_t k = 1; k < r.force.size(); ++k) {
    EXPECT_GE(r.broken[k], r.broken[k - 1]);
    EXPECT_GE(r.dissipated[k], r.dissipated[k - 1]);
    drops += r.broken[k] > r.broken[k - 1] && r.force[k] < r.force[k - 1] * r.deflection[k] / r.deflection[k - 1];
  }
  EXPECT_GT(drops, 0u);  // the secant stiffness falls where links break
  // A broken link dissipated at least A G_c (its onset energy where brittle); the cascades release
  // elastic energy beyond the links' (reported as damped) and never take it in; the work is the
  // elastic energy plus both, to the trapezoid rule of the work over the increments.
  const io::File f = io::File::open_read(out);
  const std::vector<double> damped = f.group("series").read<double>("energy_damped");
  EXPECT_GE(r.dissipated.back(), r.broken_area.back() * G_c);
  EXPECT_GT(damped.back(), 0.0);
  for (std::size_t k = 1; k < damped.size(); ++k) EXPECT_GE(damped[k], damped[k - 1] - 1e-12 * r.work.back());
  EXPECT_LT(std::fabs(r.balance.back()), 1e-3 * r.work.back());
  double advanced = 0;
  for (const Json& inc : j.find("solver_report")->find("increments")->items())
    if (const Json* e = inc.find("damage_events")) advanced += e->number();
  EXPECT_GE(advanced, std::round(r.broken.back() * links));
  EXPECT_THROW(run(scene + "quasi_static: {increments: 15, tolerance: 1e-6, damage: newton}\n", {model},
                   temp_path("bending_newton_quasi_static.h5")),
               Error);
}

// The beams' geometric stiffness is in the Newton matrices of every linear solver: the multigrid-
// preconditioned CG (whose solves then stop on their residual: the reactions of a stressed
// structure's geometric stiffness do not balance) follows the direct solver's path past the first
// brittle breaks, in as many Newton iterations.
TEST(Bending, QuasiStaticMultigridRunFollowsTheDirectPath) {
  const double G_c = 0.2;  // J/m^2: brittle in mode II (above)
  const std::string model = single_fibre_model();
  const std::string material = single_fibre_physics(G_c) + "output: {frames: 0}\n";
  const Json linear = elastic_run(model, material, "bending_amg_linear.h5");
  const double onset = number(linear, "bending", "onset_deflection");
  ASSERT_GT(onset, 0.0);
  BendingRun runs[2];
  double newton[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const std::string out = temp_path(k ? "bending_amg_quasi_static.h5" : "bending_direct_quasi_static.h5");
    const Json j = run(fmt::format("scene: bending\nsolver: quasi-static\nlinear: {{solver: {}, tolerance: 1e-10}}\n"
                                   "loading: {{profile: linear}}\nquasi_static: {{increments: 8, tolerance: 1e-6}}\n",
                                   k ? "amg" : "direct") +
                           material + fmt::format("bending: {{displacement: {:.17g} m}}\n", 2.0 * onset),
                       {model}, out);
    runs[k] = read_bending(out);
    for (const Json& inc : j.find("solver_report")->find("increments")->items()) newton[k] += inc.find("iterations")->number();
  }
  ASSERT_EQ(runs[1].force.size(), runs[0].force.size());
  EXPECT_GT(runs[0].broken.back(), 0.0);
  for (std::size_t k = 0; k < runs[0].force.size(); ++k) {
    EXPECT_NEAR(runs[1].force[k], runs[0].force[k], 1e-4 * runs[0].force.back()) << k;
    EXPECT_EQ(runs[1].broken[k], runs[0].broken[k]) << k;
  }
  EXPECT_LE(newton[1], newton[0] + 2);
}

TEST(Bending, GroupsAreTheEdgeLinesAndTheSymmetryFaceTheyAreMeantToBe) {
  // On the half beam: the loading line is the upper edge at the symmetry face (x min, z max),
  // the support the lower edge at the far end (x max, z min), the symmetry group the particles
  // touching the x-min face; each within its width, none of them empty.
  const Scene scene = scene_from(std::string("scene: bending\nsolver: linear-static\n") + kBeams +
                                 "bending: {displacement: 0.01 mm, line_width: 1}\n");
  const Specimen specimen = read_specimen(beam_packing());
  const std::vector<BeamLaw> laws(3, BeamLaw{10e9, 0.3});
  const Model model = build_model(specimen, laws, {1000, 1000});
  const ResolvedScene rs = resolve_scene(scene, model, 1.0);
  const Particles& p = model.particles;
  const Extent ext = extent(p);
  const double w = 2 * ext.mean_radius;
  double x_lo = 1, x_hi = -1, z_lo = 1, z_hi = -1;
  for (std::size_t i = 0; i < p.size(); ++i) {
    x_lo = std::min(x_lo, p.x0[3 * i]);
    x_hi = std::max(x_hi, p.x0[3 * i]);
    z_lo = std::min(z_lo, p.x0[3 * i + 2]);
    z_hi = std::max(z_hi, p.x0[3 * i + 2]);
  }
  const auto& load = rs.groups.at("load");
  const auto& support = rs.groups.at("support");
  const auto& plane = rs.groups.at("symmetry");
  ASSERT_GE(load.size(), 3u);
  ASSERT_GE(support.size(), 3u);
  ASSERT_GE(plane.size(), 20u);
  for (auto i : load) {
    EXPECT_LE(p.x0[3 * i], x_lo + w);
    EXPECT_GE(p.x0[3 * i + 2], z_hi - w);
  }
  for (auto i : support) {
    EXPECT_GE(p.x0[3 * i], x_hi - w);
    EXPECT_LE(p.x0[3 * i + 2], z_lo + w);
  }
  for (auto i : plane) EXPECT_LE(p.x0[3 * i] - p.radius[i], ext.lo[0] + 0.5 * ext.mean_radius + 1e-15);
  // The lines run across the whole width.
  double y_lo = 1, y_hi = -1;
  for (auto i : load) {
    y_lo = std::min(y_lo, p.x0[3 * i + 1]);
    y_hi = std::max(y_hi, p.x0[3 * i + 1]);
  }
  EXPECT_GT(y_hi - y_lo, 0.6 * (ext.hi[1] - ext.lo[1]));
}
