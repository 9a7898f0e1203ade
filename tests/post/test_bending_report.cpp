// sfrc-post `report: bending` on hand-built run files of the bending scene: the elastic slope
// of a series with a known slope and a ringing start, the damage onset and its elastic
// prediction from a linear-static input, the energy spent per broken area against G_c, the
// debonding map's slab on a cut plane, the paper's values, and the files it refuses; the beam
// theory of effective inputs' homogenised moduli beside each run.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include "sfrc/core/config.hpp"
#include "sfrc/core/elasticity.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/json.hpp"
#include "sfrc/io/effective.hpp"
#include "sfrc/io/h5.hpp"
#include "sfrc/io/schema.hpp"
#include "sfrc/post/bending_report.hpp"
#include "sfrc/post/reference.hpp"
#include "sfrc/post/reports.hpp"
#include "report_test_util.hpp"

using namespace sfrc;
using namespace sfrc::post;
using namespace sfrc::post::test;
namespace fs = std::filesystem;

namespace {

fs::path fresh(const std::string& name) {
  const auto d = fs::path(testing::TempDir()) / ("sfrc_bending_report_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// What the bending scene writes, built by hand.
struct RunFile {
  std::string solver = "explicit";
  double particle_count = 1500;
  bool bending = true;  // write /bending
  double length = 5e-3, width = 1e-3, thickness = 1e-3;
  std::string length_axis = "x", load_axis = "z";
  bool symmetry = true;
  double slope_timoshenko = 0, slope_euler_bernoulli = 0;
  std::vector<std::pair<std::string, double>> attributes;  // more /bending attributes (G_Ic, onset_deflection, ...)
  std::vector<double> d, F, broken, damaged, broken_area, dissipated, work, balance;
  std::string omit_series;
  // /model/particles and the interface links' state (written when x is not empty)
  std::vector<std::array<double, 3>> x;
  std::vector<double> radius;
  std::vector<std::array<std::uint32_t, 2>> links, beams;
  std::vector<double> damage;
};

// Records 0..n-1 at d = i * step, force k d, nothing damaged, no energy.
RunFile linear_run(std::size_t n, double step, double k) {
  RunFile r;
  for (std::size_t i = 0; i < n; ++i) {
    r.d.push_back(static_cast<double>(i) * step);
    r.F.push_back(k * r.d.back());
    for (auto* v : {&r.broken, &r.damaged, &r.broken_area, &r.dissipated, &r.balance}) v->push_back(0);
    r.work.push_back(0.5 * r.F.back() * r.d.back());
  }
  return r;
}

std::string write(const fs::path& dir, const std::string& name, const RunFile& r) {
  const std::string path = (dir / name).string();
  io::OutputFile out(path);
  io::File& f = out.file();
  io::write_header(f, "run", {"test", "", "", ""});
  f.set_attribute("solver", r.solver);
  f.set_attribute("particle_count", r.particle_count);
  if (r.bending) {
    io::Group g = f.create_group("bending");
    g.set_attribute("length_axis", r.length_axis);
    g.set_attribute("load_axis", r.load_axis);
    g.set_attribute("symmetry", r.symmetry ? 1.0 : 0.0);
    g.set_attribute("length", r.length);
    g.set_attribute("width", r.width);
    g.set_attribute("thickness", r.thickness);
    g.set_attribute("span", r.symmetry ? 2 * r.length : r.length);
    g.set_attribute("displacement", r.d.back());
    g.set_attribute("EI", 0.0);
    g.set_attribute("GA", 0.0);
    g.set_attribute("slope_euler_bernoulli", r.slope_euler_bernoulli);
    g.set_attribute("slope_timoshenko", r.slope_timoshenko);
    for (const auto& [k, v] : r.attributes) g.set_attribute(k, v);
  }
  std::vector<double> t;
  for (std::size_t i = 0; i < r.d.size(); ++i) t.push_back(static_cast<double>(i));
  const std::vector<std::pair<std::string, std::pair<const std::vector<double>*, std::string>>> series{
      {"time", {&t, "s"}},
      {"deflection", {&r.d, "m"}},
      {"force", {&r.F, "N"}},
      {"broken_ratio", {&r.broken, "1"}},
      {"damaged_ratio", {&r.damaged, "1"}},
      {"broken_area", {&r.broken_area, "m^2"}},
      {"dissipated", {&r.dissipated, "J"}},
      {"external_work", {&r.work, "J"}},
      {"energy_balance_error", {&r.balance, "J"}}};
  for (const auto& [key, data] : series)
    if (key != r.omit_series) f.write<double>("series/" + key, *data.first, {data.first->size()}, data.second);
  if (!r.x.empty()) {
    std::vector<double> xs;
    for (const auto& p : r.x) xs.insert(xs.end(), p.begin(), p.end());
    f.write<double>("model/particles/reference_position", xs, {r.x.size(), 3}, "m");
    f.write<double>("model/particles/radius", r.radius, {r.radius.size()}, "m");
    auto set = [&](const std::string& k, const std::string& law,
                   const std::vector<std::array<std::uint32_t, 2>>& pairs) {
      io::Group g = f.create_group("state/bond_sets/" + k);
      g.set_attribute("law", law);
      std::vector<std::uint32_t> flat;
      for (const auto& p : pairs) flat.insert(flat.end(), p.begin(), p.end());
      g.write<std::uint32_t>("pairs", flat, {pairs.size(), 2}, "1");
    };
    set("0", "beam", r.beams);
    set("1", "interface", r.links);
    f.write<double>("state/bond_sets/1/damage", r.damage, {r.damage.size()}, "1");
  }
  out.commit();
  return path;
}

// An effective file as sfrc-meanfield writes it: one stiffness per model, the fibre axis as a
// root attribute ("" : none, as sfrc-fft).
std::string write_effective_file(const fs::path& dir, const std::string& name,
                                 const std::vector<std::pair<std::string, Mat6>>& models, const std::string& axis = "") {
  const std::string path = (dir / name).string();
  io::OutputFile out(path);
  io::write_header(out.file(), "effective", {"test", "", "", ""});
  if (!axis.empty()) out.file().set_attribute("axis", axis);
  for (const auto& [model, C] : models) io::write_effective(out.file(), {model, C, {}});
  out.commit();
  return path;
}

std::string text(const ReportResult& r, const std::string& run, const std::string& key) {
  return r.summary.find("runs")->find(run)->find(key)->string();
}

std::string message(const std::string& yaml, const std::vector<std::string>& inputs, const fs::path& out) {
  try {
    report(yaml, inputs, out);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

}  // namespace

TEST(BendingReport, ElasticSlopeIsTheLineBeforeDamageWithoutTheRingingStart) {
  // F = a + k d, records 1..11 (the first 20 % of the undamaged range 0..59) ringing far off the
  // line, softening from record 60 on where the links are damaged.
  const double k = 2000, a = 0.05, step = 1e-6;
  RunFile r = linear_run(101, step, k);
  for (std::size_t i = 0; i < r.d.size(); ++i) {
    r.F[i] += a;
    if (i >= 1 && i <= 11) r.F[i] += 0.3 * std::exp(-static_cast<double>(i) / 3);
    if (i >= 60) {
      r.damaged[i] = 0.01 * static_cast<double>(i - 59);
      r.F[i] -= 0.5 * k * (r.d[i] - r.d[59]);
    }
  }
  BendingSeries s;
  s.deflection = r.d;
  s.force = r.F;
  s.damaged_ratio = r.damaged;
  const ElasticFit fit = elastic_slope(s);
  EXPECT_NEAR(fit.slope, k, 1e-9 * k);
  EXPECT_NEAR(fit.intercept, a, 1e-12);
  EXPECT_EQ(fit.points, 48);  // records 12..59: d >= 0.2 * 59 step
  // The ringing and the damaged records each pull the line off.
  EXPECT_GT(std::abs(elastic_slope(s, 0.0).slope / k - 1), 0.05);
  BendingSeries all = s;
  std::fill(all.damaged_ratio.begin(), all.damaged_ratio.end(), 0.0);
  EXPECT_GT(std::abs(elastic_slope(all).slope / k - 1), 0.05);
  // Through the report, against the section's beam theory.
  r.slope_timoshenko = 0.8 * k;
  r.slope_euler_bernoulli = 1.25 * k;
  const ReportResult rep = report("report: bending\n", {write(fresh("slope"), "ringing.h5", r)}, fresh("slope_out"));
  EXPECT_NEAR(figure(rep, "ringing", "slope_N_per_m"), k, 1e-9 * k);
  EXPECT_NEAR(figure(rep, "ringing", "slope_timoshenko_error"), 0.25, 1e-9);
  EXPECT_NEAR(figure(rep, "ringing", "slope_euler_bernoulli_error"), -0.2, 1e-9);
  // A two-record static run: F / d.
  BendingSeries two;
  two.deflection = {0, 2e-5};
  two.force = {0, 0.04};
  two.damaged_ratio = {0, 0};
  EXPECT_NEAR(elastic_slope(two).slope, 2000, 1e-9);
  EXPECT_EQ(elastic_slope(two).points, 1);
  // Damaged from the first loaded record on (an explicit run's start): no slope.
  two.damaged_ratio = {0, 0.1};
  EXPECT_TRUE(std::isnan(elastic_slope(two).slope));
}

TEST(BendingReport, OnsetIsTheFirstDamagedRecordAndALinearStaticRunPredictsIt) {
  const auto dir = fresh("onset");
  RunFile dynamic = linear_run(80, 1e-6, 1500);
  for (std::size_t i = 37; i < dynamic.d.size(); ++i) dynamic.damaged[i] = 0.002 * static_cast<double>(i - 36);
  dynamic.attributes = {{"G_Ic", 5.0}, {"G_IIc", 5.0}};
  RunFile linear = linear_run(2, 8e-5, 1600);
  linear.solver = "linear-static";
  linear.attributes = {{"onset_deflection", 3e-5}, {"onset_force", 0.048}};
  RunFile other = linear;  // another specimen: not used
  other.length = 6e-3;
  other.attributes = {{"onset_deflection", 1e-5}, {"onset_force", 0.016}};
  const std::vector<std::string> files{write(dir, "other.h5", other), write(dir, "dynamic.h5", dynamic),
                                       write(dir, "linear.h5", linear)};
  const auto out = fresh("onset_out");
  const ReportResult r = report("report: bending\n", files, out);
  EXPECT_DOUBLE_EQ(figure(r, "dynamic", "onset_deflection_m"), dynamic.d[37]);
  EXPECT_DOUBLE_EQ(figure(r, "dynamic", "onset_force_N"), dynamic.F[37]);
  EXPECT_DOUBLE_EQ(figure(r, "dynamic", "predicted_onset_deflection_m"), 3e-5);
  EXPECT_DOUBLE_EQ(figure(r, "dynamic", "predicted_onset_force_N"), 0.048);
  EXPECT_EQ(text(r, "dynamic", "predicted_onset_from"), "linear");
  EXPECT_NEAR(figure(r, "dynamic", "onset_deflection_error"), 37e-6 / 3e-5 - 1, 1e-12);
  // The linear run predicts its own onset and records none (nothing damaged).
  EXPECT_EQ(text(r, "linear", "predicted_onset_from"), "linear");
  EXPECT_TRUE(std::isnan(figure(r, "linear", "onset_deflection_m")));
  EXPECT_DOUBLE_EQ(figure(r, "other", "predicted_onset_deflection_m"), 1e-5);
  // The table shows the prediction and where it comes from.
  const std::string md = slurp(out / "bending.md");
  EXPECT_NE(md.find("| dynamic | explicit |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.0300 | 0.048 | linear |"), std::string::npos) << md;
  EXPECT_EQ(slurp(out / "dynamic-curve.csv")
                .rfind("deflection_m,force_N,broken_ratio,damaged_ratio,dissipated_J\n0,0,0,0,0\n", 0),
            0u);
  EXPECT_NE(slurp(out / "bending.csv").find("predicted_onset_from"), std::string::npos);
}

TEST(BendingReport, EnergyPerBrokenAreaIsComparedWithTheSmallerFractureEnergy) {
  RunFile r = linear_run(10, 1e-5, 1000);
  const double area = 2e-9, G_c = 2.0;  // G_Ic = 4, G_IIc = 2 J/m^2
  r.attributes = {{"G_Ic", 4.0}, {"G_IIc", G_c}};
  for (std::size_t i = 5; i < r.d.size(); ++i) {
    r.damaged[i] = 0.2;
    r.broken[i] = 0.1;
    r.broken_area[i] = area * static_cast<double>(i - 4) / 5;
    r.dissipated[i] = 3 * G_c * r.broken_area[i];
  }
  r.balance.back() = -1e-3 * r.work.back();
  const ReportResult rep = report("report: bending\n", {write(fresh("energy"), "energy.h5", r)}, fresh("energy_out"));
  EXPECT_NEAR(figure(rep, "energy", "energy_per_broken_area_J_per_m2"), 3 * G_c, 1e-12);
  EXPECT_DOUBLE_EQ(figure(rep, "energy", "G_c_J_per_m2"), G_c);
  EXPECT_NEAR(figure(rep, "energy", "energy_ratio"), 3.0, 1e-12);
  EXPECT_NEAR(figure(rep, "energy", "energy_balance"), 1e-3, 1e-12);
  EXPECT_DOUBLE_EQ(figure(rep, "energy", "final_broken_ratio"), 0.1);
  EXPECT_DOUBLE_EQ(figure(rep, "energy", "peak_force_N"), r.F.back());
  // Without links (no G_c): no ratio.
  RunFile plain = linear_run(10, 1e-5, 1000);
  const ReportResult p = report("report: bending\n", {write(fresh("plain"), "plain.h5", plain)}, fresh("plain_out"));
  EXPECT_TRUE(std::isnan(figure(p, "plain", "energy_ratio")));
  EXPECT_TRUE(std::isnan(figure(p, "plain", "onset_deflection_m")));
}

TEST(BendingReport, PaperTableHoldsTheValuesOfItsText) {
  // Typed from paper-dem-sfrc-debonding.txt, sec. 5 (lines 879-966), in SI units.
  const std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>> expected{
      {"single",
       {{"length", 5e-3}, {"width", 1e-3}, {"thickness", 1e-3}, {"length_over_fibre_diameter", 11},
        {"volume_fraction", 0.157}, {"particles", 200000}, {"velocity", 5e-3 / 60}, {"tau_max", 2.496e10},
        {"sigma_max", 6.24e9}, {"G_Ic", 500}, {"G_IIc", 500}, {"linear_limit_force", 7.684},
        {"linear_limit_deflection", 0.238e-3}, {"slope_change_force", 8}, {"slope_change_deflection", 0.419e-3},
        {"rise_force", 10.910}, {"damage_onset_deflection", 0.201e-3}, {"final_broken_ratio", 0.58482},
        {"final_deflection", 0.800e-3}, {"cut_x", 0.5e-3}}},
      {"multi",
       {{"rev_size", 1e-3}, {"subvolume_x", 0.1e-3}, {"subvolume_y", 1e-3}, {"subvolume_z", 0.1e-3},
        {"scale_ratio", 3}, {"particles", 400000}, {"tau_max", 4.992e10}, {"sigma_max", 1.248e10}, {"G_Ic", 500},
        {"G_IIc", 500}, {"linear_limit_force", 0.502}, {"linear_limit_deflection", 0.045e-3},
        {"saturation_deflection", 0.055e-3}, {"saturation_force", 0.528}, {"midplane_broken_ratio", 0.4989},
        {"cut_y", 1e-3}}}};
  const ReferenceTable t = load_reference_table("paper-bending");
  ASSERT_EQ(t.rows.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto& [row, values] = expected[i];
    EXPECT_EQ(t.rows[i].first, row);
    EXPECT_EQ(t.rows[i].second.size(), values.size()) << row << ": a value the test does not check";
    for (const auto& [q, v] : values) {
      const ReferenceValue* got = t.find(row, q);
      ASSERT_NE(got, nullptr) << row << "." << q;
      EXPECT_NEAR(got->value, v, 1e-12 * std::abs(v)) << row << "." << q;
    }
  }
}

TEST(BendingReport, PaperRowStandsBesideTheRuns) {
  const auto out = fresh("paper_out");
  const std::string file = write(fresh("paper"), "run.h5", linear_run(10, 1e-5, 1000));
  const ReportResult r = report("report: bending\nreference: paper-bending\nreference_row: single\n", {file}, out);
  const std::string md = slurp(out / "bending.md");
  EXPECT_NE(md.find("| paper:single |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 32.29 |"), std::string::npos) << md;  // 7.684 N / 0.238 mm
  EXPECT_NE(md.find("| 58.48 % |"), std::string::npos) << md;
  EXPECT_DOUBLE_EQ(r.summary.find("reference")->find("values")->find("rise_force")->number(), 10.910);
  // A row the table lacks, or a row without a table, is refused naming the key.
  const std::string bad = message("report: bending\nreference: paper-bending\nreference_row: double\n", {file}, out);
  EXPECT_NE(bad.find("reference_row"), std::string::npos) << bad;
  EXPECT_NE(bad.find("single, multi"), std::string::npos) << bad;
  const std::string none = message("report: bending\nreference: paper-bending\n", {file}, out);
  EXPECT_NE(none.find("reference_row"), std::string::npos) << none;
  const std::string alone = message("report: bending\nreference_row: single\n", {file}, out);
  EXPECT_NE(alone.find("reference_row"), std::string::npos) << alone;
}

TEST(BendingReport, CutPlaneSelectsExactlyTheLinksWithinOneParticleDiameter) {
  // Particles of radius 0.1 mm (mean diameter 0.2 mm) in pairs whose midpoints lie at known
  // distances from the plane x = 2 mm; beams between the same particles are not links.
  RunFile r = linear_run(5, 1e-5, 1000);
  const double at = 2e-3, D = 0.2e-3;
  const std::vector<double> offsets{-0.21e-3, -0.19e-3, 0.0, 0.05e-3, 0.199e-3, 0.201e-3, 1e-3};
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    const double xm = at + offsets[k], y = 0.1e-3 * static_cast<double>(k + 1), z = 0.5e-3;
    r.x.push_back({xm - 0.08e-3, y, z - 0.01e-3});
    r.x.push_back({xm + 0.08e-3, y, z + 0.01e-3});
    r.radius.insert(r.radius.end(), {0.1e-3, 0.1e-3});
    r.links.push_back({static_cast<std::uint32_t>(2 * k), static_cast<std::uint32_t>(2 * k + 1)});
    r.beams.push_back({static_cast<std::uint32_t>(2 * k), static_cast<std::uint32_t>(2 * k + 1)});
    r.damage.push_back(0.1 * static_cast<double>(k));
  }
  r.x.push_back({0.1e-3, 0.5e-3, 0.5e-3});  // the specimen's ends along x
  r.x.push_back({4.9e-3, 0.5e-3, 0.5e-3});
  r.radius.insert(r.radius.end(), {0.1e-3, 0.1e-3});
  const std::string file = write(fresh("cut"), "cut.h5", r);
  const DebondingMap map = debonding_map(file, 0, at);
  EXPECT_NEAR(map.half_width, D, 1e-15);
  EXPECT_EQ(map.links, offsets.size());
  ASSERT_EQ(map.points.size(), 4u);  // offsets -0.19, 0, 0.05 and 0.199 mm
  const std::vector<std::size_t> inside{1, 2, 3, 4};
  for (std::size_t n = 0; n < inside.size(); ++n) {
    const std::size_t k = inside[n];
    EXPECT_NEAR(map.points[n].u, 0.1e-3 * static_cast<double>(k + 1), 1e-15);  // y
    EXPECT_NEAR(map.points[n].v, 0.5e-3, 1e-15);                                // z
    EXPECT_DOUBLE_EQ(map.points[n].damage, 0.1 * static_cast<double>(k));
  }
  EXPECT_NEAR(map.lo, 0.0, 1e-15);
  EXPECT_NEAR(map.hi, 5e-3, 1e-15);
  // Through the report: the map's CSV holds the same links.
  const auto out = fresh("cut_out");
  report("report: bending\ncut: {axis: x, at: 2 mm}\n", {file}, out);
  const std::string csv = slurp(out / "cut-map.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << csv;
  EXPECT_EQ(csv.rfind("u_m,v_m,damage\n0.0002,0.0005,0.1\n", 0), 0u) << csv;
  // A plane outside the specimen is refused, naming cut.at and the range.
  const std::string m = message("report: bending\ncut: {axis: x, at: 6 mm}\n", {file}, out);
  EXPECT_NE(m.find("cut.at"), std::string::npos) << m;
  EXPECT_NE(m.find("[0 m, 0.005 m]"), std::string::npos) << m;
  EXPECT_NE(m.find(file), std::string::npos) << m;
  EXPECT_NE(message("report: bending\ncut: {axis: w, at: 1 mm}\n", {file}, out).find("cut.axis"), std::string::npos);
}

TEST(BendingReport, FileOfAnotherSceneOrWithoutASeriesIsRefusedNamingIt) {
  const auto dir = fresh("refused");
  const auto out = fresh("refused_out");
  RunFile tensile = linear_run(5, 1e-5, 1000);
  tensile.bending = false;
  const std::string a = write(dir, "tensile.h5", tensile);
  const std::string m = message("report: bending\n", {a}, out);
  EXPECT_NE(m.find(a + ": field '/bending'"), std::string::npos) << m;
  EXPECT_NE(m.find("missing group"), std::string::npos) << m;
  RunFile no_damage = linear_run(5, 1e-5, 1000);
  no_damage.omit_series = "damaged_ratio";
  const std::string b = write(dir, "no_damage.h5", no_damage);
  const std::string n = message("report: bending\n", {b}, out);
  EXPECT_NE(n.find(b + ": field '/series/damaged_ratio'"), std::string::npos) << n;
}

namespace {
// Beam theory by hand: Timoshenko on span S, section b x h, F / d halved on the half beam.
double timoshenko(double E, double G, double b, double h, double S, bool half) {
  const double I = b * h * h * h / 12, A = b * h;
  return (half ? 0.5 : 1.0) / (S * S * S / (48 * E * I) + S / (4 * (5.0 / 6.0) * G * A));
}
const Json& effective_of(const ReportResult& r, const std::string& run, const std::string& label) {
  return *r.summary.find("runs")->find(run)->find("effective")->find(label);
}
}  // namespace

TEST(BendingReport, EffectiveInputGivesEachRunTheBeamTheoryOfItsHomogenisedModuli) {
  // A transversely isotropic material with its fibres along x.
  const double E1 = 40e9, E2 = 8e9, nu12 = 0.3, G12 = 3e9, nu23 = 0.45, G23 = E2 / (2 * (1 + nu23));
  const Mat6 C = transversely_isotropic_stiffness(E1, E2, nu12, G12, nu23);
  const auto dir = fresh("effective");
  // Along the fibres: the half beam of length 5 mm, 1 x 1 mm; across them (beam along y, loaded
  // along z): the whole beam of span 4 mm, 2 mm wide and 0.5 mm thick.
  RunFile along = linear_run(20, 1e-6, 2000);
  along.slope_timoshenko = 1500;
  along.attributes = {{"onset_deflection", 1.0}, {"onset_force", 2000.0}};  // far beyond the run
  RunFile across = linear_run(20, 2e-6, 3000);
  across.length_axis = "y";
  across.symmetry = false;
  across.length = 4e-3;
  across.width = 2e-3;
  across.thickness = 0.5e-3;
  const std::string mf = write_effective_file(dir, "mf.h5", {{"mori-tanaka", C}}, "x");
  const std::vector<std::string> files{write(dir, "along.h5", along), mf, write(dir, "across.h5", across)};
  const auto out = fresh("effective_out");
  const ReportResult r =
      report("report: bending\nreference: paper-bending\nreference_row: single\n", files, out);
  const double k_along = timoshenko(E1, G12, 1e-3, 1e-3, 1e-2, true);
  const double k_across = timoshenko(E2, G23, 2e-3, 0.5e-3, 4e-3, false);
  const Json& a = effective_of(r, "along", "mori-tanaka");
  const Json& c = effective_of(r, "across", "mori-tanaka");
  EXPECT_NEAR(a.find("slope_timoshenko_N_per_m")->number(), k_along, 1e-12 * k_along);
  EXPECT_NEAR(c.find("slope_timoshenko_N_per_m")->number(), k_across, 1e-12 * k_across);
  EXPECT_NEAR(a.find("E_L_Pa")->number(), E1, 1e-12 * E1);
  EXPECT_NEAR(a.find("G_LZ_Pa")->number(), G12, 1e-12 * G12);
  EXPECT_NEAR(c.find("E_L_Pa")->number(), E2, 1e-12 * E2);
  EXPECT_NEAR(c.find("G_LZ_Pa")->number(), G23, 1e-12 * G23);
  const double eb = 0.5 * 48 * E1 * 1e-12 / 12 / 1e-6;  // 48 E I / S^3, halved
  EXPECT_NEAR(a.find("slope_euler_bernoulli_N_per_m")->number(), eb, 1e-12 * eb);
  EXPECT_NEAR(a.find("slope_timoshenko_error")->number(), 2000 / k_along - 1, 1e-9);
  EXPECT_NEAR(c.find("slope_timoshenko_error")->number(), 3000 / k_across - 1, 1e-9);
  // The run's own beam theory stays as it was.
  EXPECT_NEAR(figure(r, "along", "slope_timoshenko_error"), 2000.0 / 1500 - 1, 1e-9);
  // One row per run (none for the effective input), the columns named by the model; the paper's
  // row keeps its values.
  ASSERT_EQ(r.summary.find("runs")->members().size(), 2u);
  EXPECT_EQ(r.summary.find("effective")->find("mori-tanaka")->find("file")->string(), mf);
  const std::string md = slurp(out / "bending.md");
  EXPECT_NE(md.find("| k mori-tanaka (N/mm) | k vs mori-tanaka |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| mf |"), std::string::npos) << md;
  EXPECT_NE(md.find("| paper:single |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 32.29 |"), std::string::npos) << md;
  char cell[64];
  std::snprintf(cell, sizeof cell, "| %.4g | %+.1f %% |", 1e-3 * k_along, 100 * (2000 / k_along - 1));
  EXPECT_NE(md.find(cell), std::string::npos) << cell << "\n" << md;
  const std::string csv = slurp(out / "bending.csv");
  EXPECT_NE(csv.find(",slope_timoshenko_mori-tanaka_N_per_m,slope_timoshenko_mori-tanaka_error"), std::string::npos)
      << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << csv;  // header, two runs, the paper
  // The fibres lie along x, the second beam along y: said.
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find(mf), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("across the fibres"), std::string::npos) << r.warnings[0];
  // The plot's lines: the effective ones to the largest deflection, the run's own Timoshenko
  // line no further (its predicted onset lies at 1 m).
  if (fs::exists(out / "plot.json")) {
    const Json plot = Json::parse(slurp(out / "plot.json"));
    const Json& run = plot.find("runs")->items()[0];
    EXPECT_DOUBLE_EQ(run.find("line_end")->number(), along.d.back());
    EXPECT_DOUBLE_EQ(run.find("largest_deflection")->number(), along.d.back());
    ASSERT_EQ(run.find("effective")->items().size(), 1u);
    EXPECT_EQ(run.find("effective")->items()[0].find("label")->string(), "mori-tanaka");
    EXPECT_NEAR(run.find("effective")->items()[0].find("slope")->number(), k_along, 1e-9 * k_along);
  }
}

TEST(BendingReport, ModelOfSeveralEffectiveInputsIsNamedByItsInput) {
  const auto dir = fresh("effective_names");
  const Mat6 C = isotropic_stiffness({3e9, 0.35});
  const std::vector<std::string> files{
      write(dir, "run.h5", linear_run(10, 1e-6, 1000)),
      write_effective_file(dir, "mf.h5", {{"mori-tanaka", C}, {"voigt", add6(C, C)}}),
      write_effective_file(dir, "other.h5", {{"mori-tanaka", C}})};
  const auto out = fresh("effective_names_out");
  const ReportResult r = report("report: bending\n", files, out);
  const double G = 3e9 / 2.7, k = timoshenko(3e9, G, 1e-3, 1e-3, 1e-2, true);
  for (const char* label : {"mf:mori-tanaka", "other:mori-tanaka"})
    EXPECT_NEAR(effective_of(r, "run", label).find("slope_timoshenko_N_per_m")->number(), k, 1e-12 * k) << label;
  const double k2 = timoshenko(6e9, 2 * G, 1e-3, 1e-3, 1e-2, true);
  EXPECT_NEAR(effective_of(r, "run", "voigt").find("slope_timoshenko_N_per_m")->number(), k2, 1e-12 * k2);
  const std::string md = slurp(out / "bending.md");
  for (const char* h : {"| k mf:mori-tanaka (N/mm) |", "| k voigt (N/mm) |", "| k other:mori-tanaka (N/mm) |"})
    EXPECT_NE(md.find(h), std::string::npos) << h << "\n" << md;
  EXPECT_TRUE(r.warnings.empty());  // no @axis: nothing to say
}

TEST(BendingReport, EffectiveInputThatIsNotAStiffnessIsRefusedNamingIt) {
  const auto dir = fresh("effective_refused");
  const auto out = fresh("effective_refused_out");
  const std::string run = write(dir, "run.h5", linear_run(10, 1e-6, 1000));
  Mat6 C = isotropic_stiffness({3e9, 0.35});
  C[3][3] = -C[3][3];  // a negative shear stiffness
  const std::string bad = write_effective_file(dir, "bad.h5", {{"mori-tanaka", C}});
  const std::string m = message("report: bending\n", {run, bad}, out);
  EXPECT_NE(m.find(bad + ": field '/effective/mori-tanaka/C'"), std::string::npos) << m;
  EXPECT_NE(m.find("not positive definite"), std::string::npos) << m;
  // An incomplete stiffness (an FFT solve of the normal load cases) neither.
  Mat6 partial = isotropic_stiffness({3e9, 0.35});
  partial[4][4] = std::nan("");
  const std::string half = write_effective_file(dir, "half.h5", {{"fft", partial}});
  const std::string n = message("report: bending\n", {run, half}, out);
  EXPECT_NE(n.find(half + ": field '/effective/fft/C'"), std::string::npos) << n;
  EXPECT_NE(n.find("incomplete"), std::string::npos) << n;
  // Effective inputs alone: nothing to report on; a file of another kind names both kinds.
  const std::string good = write_effective_file(dir, "good.h5", {{"mori-tanaka", isotropic_stiffness({3e9, 0.35})}});
  EXPECT_NE(message("report: bending\n", {good}, out).find("no bending run"), std::string::npos);
  {
    io::OutputFile f((dir / "fibres.h5").string());
    io::write_header(f.file(), "fibres", {"test", "", "", ""});
    f.commit();
  }
  const std::string k = message("report: bending\n", {run, (dir / "fibres.h5").string()}, out);
  EXPECT_NE(k.find("fibres.h5: field '@kind'"), std::string::npos) << k;
  EXPECT_NE(k.find("'effective'"), std::string::npos) << k;
}
