// sfrc-post `report: delamination` on synthetic run files whose series are sampled from the LEFM
// reference itself (on another grid than the report's): the error figures vanish, a scaled force
// shows as the scale, a snap-back's jump shows as the released excess energy, ELS and MMB get
// their own references, and a file that lacks a series or the specimen says so.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include "paper_delamination.hpp"
#include "sfrc/core/config.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/io/h5.hpp"
#include "sfrc/io/schema.hpp"
#include "sfrc/post/delamination_report.hpp"
#include "sfrc/post/reports.hpp"
#include "report_test_util.hpp"

using namespace sfrc;
using namespace sfrc::post;
using namespace sfrc::post::test;
using namespace sfrc::post::paper;
namespace fs = std::filesystem;

namespace {

using Attributes = std::vector<std::pair<std::string, double>>;

fs::path fresh(const std::string& name) {
  const auto d = fs::path(testing::TempDir()) / ("sfrc_delamination_report_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// /delamination attributes of the paper's specimens (sfrc-dem's contract, SI units).
Attributes dcb_attributes() {
  return {{"width", ref("dcb", "width")}, {"thickness", ref("dcb", "thickness")},
          {"crack_length", ref("dcb", "crack_length")}, {"E", ref("dcb", "E")}, {"nu", ref("dcb", "nu")},
          {"G_Ic", ref("dcb", "G_Ic")}, {"G_IIc", ref("dcb", "G_Ic")}, {"power", 1.0}, {"length", ref("dcb", "length")}};
}
Attributes els_attributes() {
  return {{"width", ref("els", "width")}, {"thickness", ref("els", "thickness")},
          {"crack_length", ref("els", "crack_length")}, {"E", ref("els", "E")}, {"nu", 0.3},
          {"G_Ic", ref("els", "G_IIc")}, {"G_IIc", ref("els", "G_IIc")}, {"power", 1.0},
          {"free_length", ref("els", "free_length")}, {"shear_modulus", ref("els", "G12")}};
}
Attributes mmb_attributes() {
  return {{"width", ref("mmb", "width")}, {"thickness", ref("mmb", "thickness")},
          {"crack_length", ref("mmb", "crack_length")}, {"E", ref("mmb", "E")}, {"nu", ref("mmb", "nu")},
          {"G_Ic", ref("mmb", "G_Ic")}, {"G_IIc", ref("mmb", "G_IIc")}, {"power", ref("mmb", "power")},
          {"half_span", ref("mmb", "half_span")}, {"lever_arm", ref("mmb", "lever_arm")}};
}

struct FileOptions {
  double force_scale = 1;
  std::string omit_series;       // a series left out
  std::string omit_attribute;    // an attribute left out
  bool specimen = true;          // write /delamination
  std::vector<std::pair<std::string, std::string>> text_attributes;  // e.g. law
  double wall_seconds = -1;      // /@wall_seconds and /@particle_count when >= 0
  std::int64_t particles = 0;
};

// A run file whose records are the points of `curve` (what an ideal DEM would record).
std::string run_file(const fs::path& dir, const std::string& name, const std::string& test, const Attributes& attributes,
                     const DelaminationCurve& curve, const FileOptions& o = {}) {
  const std::string path = (dir / name).string();
  io::OutputFile out(path);
  io::write_header(out.file(), "run", {"test", "", "", ""});
  if (o.wall_seconds >= 0) {
    out.file().set_attribute("wall_seconds", o.wall_seconds);
    out.file().set_attribute("particle_count", o.particles);
  }
  if (o.specimen) {
    io::Group g = out.file().create_group("delamination");
    g.set_attribute("test", test);
    for (const auto& [k, v] : attributes)
      if (k != o.omit_attribute) g.set_attribute(k, v);
    for (const auto& [k, v] : o.text_attributes) g.set_attribute(k, v);
  }
  std::vector<double> t, d, F, a, D, W, other;
  for (const auto& p : curve.points) {
    t.push_back(static_cast<double>(t.size()));
    d.push_back(p.displacement);
    F.push_back(o.force_scale * p.force);
    a.push_back(p.crack_length);
    D.push_back(p.dissipated_energy);
    W.push_back(p.stored_energy + p.dissipated_energy + p.excess_energy);  // external work
    other.push_back(-1);
  }
  const std::vector<std::pair<std::string, std::pair<std::vector<double>*, std::string>>> series{
      {"time", {&t, "s"}},         {"displacement", {&d, "m"}}, {"force", {&F, "N"}},
      {"crack_length", {&a, "m"}}, {"dissipated", {&D, "J"}},   {"external_work", {&W, "J"}},
      {"step", {&other, "1"}}};  // another series, ignored
  for (const auto& [key, data] : series)
    if (key != o.omit_series) out.file().write<double>("series/" + key, *data.first, {data.first->size()}, data.second);
  out.commit();
  return path;
}

DcbSpec corrected_dcb() {
  DcbSpec s = paper_dcb();
  s.crack_length_correction = isotropic_crack_length_correction(ref("dcb", "nu"));
  return s;
}

// Sampled on another grid than the report's reference (20 + 400 points).
CurveOptions dem_grid() {
  CurveOptions o;
  o.elastic_points = 33;
  o.propagation_points = 997;
  return o;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

}  // namespace

TEST(DelaminationReport, RunSampledFromTheReferenceHasNoError) {
  const auto dir = fresh("exact");
  const DcbSpec s = corrected_dcb();
  const std::string file = run_file(dir, "dcb.h5", "DCB", dcb_attributes(), displacement_controlled(dcb_model(s), dem_grid()));
  const auto out = fresh("exact_out");
  const ReportResult r = report("report: delamination\n", {file}, out);
  EXPECT_NEAR(figure(r, "dcb", "reference_peak_force_N"), dcb_curve(s).peak.force, 1e-9 * dcb_curve(s).peak.force);
  EXPECT_LT(std::abs(figure(r, "dcb", "peak_force_error")), 1e-3);
  EXPECT_LT(std::abs(figure(r, "dcb", "onset_displacement_error")), 1e-3);
  EXPECT_LT(std::abs(figure(r, "dcb", "growth_onset_error")), 1e-3);
  EXPECT_NEAR(figure(r, "dcb", "onset_growth_m"), ref("dcb", "crack_length") / 100, 1e-15);  // no particles: a0/100
  EXPECT_GT(figure(r, "dcb", "propagation_points"), 300);
  EXPECT_LT(figure(r, "dcb", "force_rms"), 1e-3);
  EXPECT_LT(figure(r, "dcb", "crack_length_rms"), 1e-3);
  // Energies: W = U + D, and D = G_Ic w (l - a0) (the record ends with the arms split).
  EXPECT_LT(std::abs(figure(r, "dcb", "energy_balance_error")), 1e-6);
  EXPECT_LT(std::abs(figure(r, "dcb", "work_error")), 1e-3);
  EXPECT_LT(std::abs(figure(r, "dcb", "fracture_energy_error")), 1e-6);
  EXPECT_NEAR(figure(r, "dcb", "fracture_energy_J"),
              ref("dcb", "G_Ic") * ref("dcb", "width") * (ref("dcb", "length") - ref("dcb", "crack_length")), 1e-9);
  for (const char* f : {"dcb-curve.csv", "dcb-reference.csv", "dcb-errors.csv", "errors.csv", "errors.md", "plot.py"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_EQ(slurp(out / "dcb-reference.csv"), delamination_table(displacement_controlled(dcb_model(s))).csv());
  EXPECT_EQ(slurp(out / "dcb-curve.csv").rfind("time_s,displacement_m,force_N,crack_length_m,dissipated_J,external_work_J\n0,", 0), 0u);
  EXPECT_NE(r.text.find("peak F LEFM"), std::string::npos);
  EXPECT_NE(slurp(out / "errors.md").find("| dcb | DCB |"), std::string::npos);
}

TEST(DelaminationReport, ScaledForceShowsAsTheScale) {
  const auto dir = fresh("scaled");
  const DcbSpec s = corrected_dcb();
  FileOptions o;
  o.force_scale = 1.1;
  const std::string file =
      run_file(dir, "dcb.h5", "DCB", dcb_attributes(), displacement_controlled(dcb_model(s), dem_grid()), o);
  const ReportResult r = report("report: delamination\n", {file}, fresh("scaled_out"));
  EXPECT_NEAR(figure(r, "dcb", "peak_force_error"), 0.10, 1e-3);
  EXPECT_LT(std::abs(figure(r, "dcb", "onset_displacement_error")), 1e-3);
  // 0.1 F_ref(d) / F_peak in RMS over the reference's propagation points.
  const DelaminationCurve c = displacement_controlled(dcb_model(s));
  double sum = 0;
  int n = 0;
  for (const auto& p : c.points)
    if (p.branch == Branch::propagation) {
      sum += (0.1 * p.force / c.peak.force) * (0.1 * p.force / c.peak.force);
      ++n;
    }
  const double rms = figure(r, "dcb", "force_rms");
  EXPECT_GT(rms, 0.05);
  EXPECT_LT(rms, 0.11);
  EXPECT_NEAR(rms, std::sqrt(sum / n), 1e-4);
  EXPECT_LT(figure(r, "dcb", "crack_length_rms"), 1e-3);  // the crack is where it was
}

// The runs' particles and wall times go into the tables, and with two runs or more the plot's
// arguments get the errors against the time (trade.png); a run file without them reports none.
TEST(DelaminationReport, WallTimesGiveTheErrorAgainstTheTime) {
  const auto dir = fresh("trade");
  const DcbSpec s = corrected_dcb();
  const DelaminationCurve exact = displacement_controlled(dcb_model(s), dem_grid());
  FileOptions fast, slow, untimed;
  fast.force_scale = 1.2, fast.wall_seconds = 12.5, fast.particles = 5000;
  slow.force_scale = 1.05, slow.wall_seconds = 800, slow.particles = 40000;
  const std::vector<std::string> files{run_file(dir, "fast.h5", "DCB", dcb_attributes(), exact, fast),
                                       run_file(dir, "slow.h5", "DCB", dcb_attributes(), exact, slow),
                                       run_file(dir, "untimed.h5", "DCB", dcb_attributes(), exact, untimed)};
  const auto out = fresh("trade_out");
  const ReportResult r = report("report: delamination\n", files, out);
  EXPECT_EQ(figure(r, "fast", "wall_seconds"), 12.5);
  EXPECT_EQ(figure(r, "slow", "particles"), 40000.0);
  EXPECT_TRUE(std::isnan(figure(r, "untimed", "wall_seconds")));
  const std::string csv = slurp(out / "errors.csv");
  EXPECT_NE(csv.find("particles,wall_seconds\n"), std::string::npos);
  EXPECT_NE(csv.find(",5000,12.5\n"), std::string::npos);
  const Json args = Json::parse(slurp(out / "plot.json"));
  ASSERT_TRUE(args.find("trade"));
  const auto& points = args.find("trade")->items();
  ASSERT_EQ(points.size(), 2u);  // the untimed run is left out
  EXPECT_NEAR(points[0].find("peak_force_error")->number(), 0.2, 1e-3);
  EXPECT_NEAR(points[1].find("peak_force_error")->number(), 0.05, 1e-3);
  EXPECT_EQ(points[1].find("wall_seconds")->number(), 800.0);
}

TEST(DelaminationReport, MissingSeriesOrSpecimenIsNamed) {
  const auto dir = fresh("bad");
  const DelaminationCurve c = displacement_controlled(dcb_model(corrected_dcb()));
  const auto out = fresh("bad_out");
  auto message = [&](const std::string& file) {
    try {
      report("report: delamination\n", {file}, out);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  FileOptions no_crack;
  no_crack.omit_series = "crack_length";
  const std::string a = run_file(dir, "no_crack.h5", "DCB", dcb_attributes(), c, no_crack);
  const std::string m = message(a);
  EXPECT_NE(m.find("/series/crack_length"), std::string::npos) << m;
  EXPECT_NE(m.find(a), std::string::npos) << m;
  FileOptions no_specimen;
  no_specimen.specimen = false;
  const std::string b = run_file(dir, "no_specimen.h5", "DCB", dcb_attributes(), c, no_specimen);
  EXPECT_NE(message(b).find(b + ": field '/delamination'"), std::string::npos) << message(b);
  FileOptions no_length;
  no_length.omit_attribute = "length";
  const std::string d = run_file(dir, "no_length.h5", "DCB", dcb_attributes(), c, no_length);
  EXPECT_NE(message(d).find(d + ": field '/delamination/@length'"), std::string::npos) << message(d);
  FileOptions no_nu;
  no_nu.omit_attribute = "nu";  // needed by the default isotropic correction only
  const std::string e = run_file(dir, "no_nu.h5", "DCB", dcb_attributes(), c, no_nu);
  EXPECT_NE(message(e).find(e + ": field '/delamination/@nu'"), std::string::npos) << message(e);
  EXPECT_NO_THROW(report("report: delamination\ncorrection: none\n", {e}, out));
  Attributes negative = dcb_attributes();
  negative[3].second = -1;  // E
  const std::string f = run_file(dir, "negative_E.h5", "DCB", negative, c);
  EXPECT_NE(message(f).find(f + ": field 'dcb.E'"), std::string::npos) << message(f);
  EXPECT_THROW(report("report: delamination\ncorrection: corrected\n", {a}, out), Error);
}

TEST(DelaminationReport, ElsAndMmbGetTheirReferences) {
  const auto dir = fresh("els_mmb");
  ElsSpec els = paper_els();
  els.shear_modulus = ref("els", "G12");
  MmbSpec mmb = paper_mmb();
  mmb.crack_length_correction = isotropic_crack_length_correction(ref("mmb", "nu"));
  const std::vector<std::string> files{
      run_file(dir, "els.h5", "ELS", els_attributes(), displacement_controlled(els_model(els), dem_grid())),
      run_file(dir, "mmb.h5", "MMB", mmb_attributes(), displacement_controlled(mmb_model(mmb), dem_grid()))};
  const std::string members = "members:\n  - {step: els, particles: 1000}\n  - {step: mmb, particles: 2000}\n";
  const auto out = fresh("els_mmb_out");
  const ReportResult r = report("report: delamination\n" + members, files, out);
  const double els_peak = els_curve(els).peak.force, mmb_peak = mmb_curve(mmb).peak.force;
  EXPECT_NEAR(figure(r, "els-particles-1000", "reference_peak_force_N"), els_peak, 1e-9 * els_peak);
  EXPECT_NEAR(figure(r, "mmb-particles-2000", "reference_peak_force_N"), mmb_peak, 1e-9 * mmb_peak);
  for (const char* run : {"els-particles-1000", "mmb-particles-2000"}) {
    EXPECT_LT(std::abs(figure(r, run, "peak_force_error")), 1e-3) << run;
    EXPECT_LT(std::abs(figure(r, run, "onset_displacement_error")), 1e-3) << run;
    EXPECT_LT(figure(r, run, "force_rms"), 1e-3) << run;
    EXPECT_LT(figure(r, run, "crack_length_rms"), 1e-3) << run;
    EXPECT_LT(std::abs(figure(r, run, "energy_balance_error")), 1e-6) << run;
    EXPECT_LT(std::abs(figure(r, run, "fracture_energy_error")), 1e-6) << run;
    EXPECT_TRUE(fs::exists(out / (std::string(run) + "-curve.csv"))) << run;
  }
  // Simple beam theory for the MMB: the corrected run is now softer than its reference.
  const ReportResult simple = report("report: delamination\ncorrection: none\n", {files[1]}, fresh("mmb_simple"));
  const double simple_peak = mmb_curve(paper_mmb()).peak.force;
  EXPECT_NEAR(figure(simple, "mmb", "reference_peak_force_N"), simple_peak, 1e-9 * simple_peak);
  EXPECT_NEAR(figure(simple, "mmb", "peak_force_error"), mmb_peak / simple_peak - 1, 1e-9);
}

// A run with the Benzeggagh-Kenane law (/delamination@law, @eta_bk) is compared with the B-K
// reference: sampled from it, no error; its peak differs from the power law's.
TEST(DelaminationReport, MmbWithBenzeggaghKenaneGetsItsReference) {
  const auto dir = fresh("mmb_bk");
  MmbSpec bk = paper_mmb();
  bk.G_IIc = 3 * bk.G_Ic;
  bk.benzeggagh_kenane = true;
  bk.eta = 1;  // G_c = 1.86 G_Ic at the lever's mixity 3/7; the power law (alpha = 1) gives 1.4 G_Ic
  Attributes attributes = mmb_attributes();
  for (auto& [k, v] : attributes)
    if (k == "G_IIc") v = bk.G_IIc;
  attributes.push_back({"eta_bk", bk.eta});
  FileOptions o;
  o.text_attributes = {{"law", "benzeggagh-kenane"}};
  const std::string file = run_file(dir, "mmb.h5", "MMB", attributes, displacement_controlled(mmb_model(bk), dem_grid()), o);
  const ReportResult r = report("report: delamination\ncorrection: none\n", {file}, fresh("mmb_bk_out"));
  const double peak = mmb_curve(bk).peak.force;
  EXPECT_NEAR(figure(r, "mmb", "reference_peak_force_N"), peak, 1e-9 * peak);
  EXPECT_LT(std::abs(figure(r, "mmb", "peak_force_error")), 1e-3);
  EXPECT_LT(figure(r, "mmb", "force_rms"), 1e-3);
  EXPECT_LT(std::abs(figure(r, "mmb", "fracture_energy_error")), 1e-6);
  MmbSpec power = bk;
  power.benzeggagh_kenane = false;
  EXPECT_GT(std::abs(mmb_curve(power).peak.force / peak - 1), 0.05);
  // An unknown law is named.
  o.text_attributes = {{"law", "linear"}};
  const std::string bad = run_file(dir, "bad.h5", "MMB", attributes, displacement_controlled(mmb_model(bk), dem_grid()), o);
  try {
    report("report: delamination\n", {bad}, fresh("mmb_bk_bad"));
    FAIL() << "an unknown law was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("@law"), std::string::npos) << e.what();
  }
}

TEST(DelaminationReport, JumpOfASnapBackShowsAsExcessEnergy) {
  // ELS with a0 = 0.3 L snaps back: under displacement control the crack jumps, and the energy
  // released beyond G_IIc (kinetic, then damped in a DEM run) is missing from U + D.
  const auto dir = fresh("jump");
  ElsSpec els = paper_els();
  els.shear_modulus = ref("els", "G12");
  els.crack_length = 0.3 * els.free_length;
  Attributes attributes = els_attributes();
  for (auto& [k, v] : attributes)
    if (k == "crack_length") v = els.crack_length;
  const DelaminationCurve c = displacement_controlled(els_model(els), dem_grid());
  ASSERT_TRUE(c.snap_back);
  const std::string file = run_file(dir, "short.h5", "ELS", attributes, c);
  const ReportResult r = report("report: delamination\n", {file}, fresh("jump_out"));
  EXPECT_GT(figure(r, "short", "reference_excess_energy_J"), 0);
  EXPECT_NEAR(figure(r, "short", "energy_balance_error"),
              figure(r, "short", "reference_excess_energy_J") / figure(r, "short", "external_work_J"), 1e-6);
  EXPECT_LT(std::abs(figure(r, "short", "fracture_energy_error")), 1e-6);
  EXPECT_LT(std::abs(figure(r, "short", "peak_force_error")), 1e-3);
  EXPECT_LT(figure(r, "short", "force_rms"), 1e-3);
  EXPECT_LT(figure(r, "short", "crack_length_rms"), 1e-3);
}
