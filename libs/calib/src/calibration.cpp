#include "sfrc/calib/calibration.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "sfrc/core/elasticity.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/materials.hpp"
#include "sfrc/dem/scenes/tensile.hpp"
#include "sfrc/io/h5.hpp"
#include "sfrc/io/schema.hpp"

namespace sfrc::calib {
namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

CalibrationSettings read_calibration_settings(const Config& c) {
  CalibrationSettings s;
  if (c.has("r_mu")) {
    s.r_mu = c.quantities("r_mu", dim::none, Range::open_closed(0.0, 1.0));
    if (s.r_mu.size() < 3) c.fail("r_mu", "too few grid points for the fits", "3 or more values in (0, 1]");
  } else {
    c.mark_used("r_mu");
  }
  std::sort(s.r_mu.begin(), s.r_mu.end());
  // The fits need distinct grid points: a repeated r_mu adds a point that says nothing new.
  if (std::adjacent_find(s.r_mu.begin(), s.r_mu.end()) != s.r_mu.end())
    c.fail("r_mu", "a value is given twice: the fits need distinct grid points", "3 or more distinct values in (0, 1]");
  if (c.has("volumetric")) {
    s.volumetric = c.quantities("volumetric", dim::none, Range::closed(dem::kVolumetricMin, dem::kVolumetricMax));
    s.volumetric.push_back(0.0);
    std::sort(s.volumetric.begin(), s.volumetric.end());
    s.volumetric.erase(std::unique(s.volumetric.begin(), s.volumetric.end()), s.volumetric.end());  // [0]: the paper's
  }
  s.nu_mu = c.number("nu_mu", 0.3, Range::open(-1.0, 0.5));
  s.E_mu = c.quantity("E_mu", "1 GPa", dim::pressure, Range::positive());
  s.axes.clear();
  for (const auto& a : c.strings("axes", {"x", "y", "z"})) {
    if (a != "x" && a != "y" && a != "z") c.fail("axes", "unknown axis '" + a + "'", "x, y, z");
    s.axes.push_back(axis_index(a));
  }
  s.strain = c.number("strain", 1e-4, Range::open_closed(0.0, 0.01));
  s.clamped = c.choice("faces", "sliding", {"sliding", "clamped"}) == "clamped";
  s.depth = c.number("depth", 1.0, Range::open_closed(0.0, 20.0));
  s.gauge = c.number("gauge", 0.5, Range::open_closed(0.0, 1.0));
  if (const auto d = c.optional_section("degree")) {
    s.degree_P = static_cast<int>(d->integer("P", 3, Range::closed(1, 8)));
    s.degree_S = static_cast<int>(d->integer("S", 3, Range::closed(0, 8)));
    s.degree_r = static_cast<int>(d->integer("r", 3, Range::closed(1, 8)));
    s.degree_b = static_cast<int>(d->integer("b", 3, Range::closed(1, 8)));
  }
  s.degree_b = std::min(s.degree_b, static_cast<int>(s.volumetric.size()) - 1);
  const int points = static_cast<int>(s.r_mu.size());
  if (s.degree_P >= points || s.degree_S >= points || (s.volumetric.size() > 1 && s.degree_r >= points))
    c.fail("degree", fmt::format("a degree of {} needs more than {} grid points",
                       std::max({s.degree_P, s.degree_S, s.volumetric.size() > 1 ? s.degree_r : 0}), points),
           "degrees below the number of r_mu values");
  s.check = c.boolean("check", true);
  if (const auto l = c.optional_section("linear")) {
    const std::string m = l->choice("solver", "auto", {"auto", "direct", "amg", "jacobi"});
    s.linear.method = m == "direct" ? dem::LinearSettings::Method::direct
                      : m == "amg" ? dem::LinearSettings::Method::amg
                      : m == "jacobi" ? dem::LinearSettings::Method::jacobi
                                      : dem::LinearSettings::Method::automatic;
    s.linear.tolerance = l->number("tolerance", 1e-8, Range::open(0.0, 1.0));
    s.linear.balance_tolerance = l->number("balance_tolerance", 1e-6, Range::open(0.0, 1.0));
    s.linear.max_iterations = static_cast<int>(l->integer("max_iterations", 1000, Range::closed(1, 1e7)));
  }
  if (const auto t = c.optional_section("targets"))
    for (const auto& name : t->keys()) {
      const Material m = read_material(*t, name);
      s.targets.push_back({name, m.elastic.E, m.elastic.nu});
    }
  return s;
}

TensileValues tensile_values(const dem::Specimen& sp, const dem::BeamLaw& law, int axis, const CalibrationSettings& s) {
  dem::Model model = dem::build_model(sp, {law, law, law}, {1000, 1000});
  dem::TensileSpec t;
  t.axis = axis;
  t.strain = s.strain;
  t.clamped = s.clamped;
  t.depth = s.depth;
  t.gauge = s.gauge;
  const dem::TensileResult r = dem::solve_tensile_linear(model, dem::tensile_scene(t, s.linear));
  return {r.E / law.E, r.nu};
}

std::vector<double> fit_polynomial(const std::vector<double>& x, const std::vector<double>& y, int degree) {
  const std::size_t n = x.size();
  Eigen::MatrixXd V(static_cast<Eigen::Index>(n), degree + 1);
  Eigen::VectorXd b(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    double p = 1;
    for (int k = 0; k <= degree; ++k) {
      V(static_cast<Eigen::Index>(i), k) = p;
      p *= x[i];
    }
    b(static_cast<Eigen::Index>(i)) = y[i];
  }
  const Eigen::VectorXd c = V.colPivHouseholderQr().solve(b);
  return std::vector<double>(c.data(), c.data() + c.size());
}

std::vector<double> fit_polynomial_2d(const std::vector<double>& x, const std::vector<double>& y,
                                      const std::vector<double>& z, int dx, int dy) {
  const std::size_t n = x.size();
  const int columns = (dx + 1) * (dy + 1);
  Eigen::MatrixXd V(static_cast<Eigen::Index>(n), columns);
  Eigen::VectorXd b(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    for (int p = 0; p <= dx; ++p)
      for (int q = 0; q <= dy; ++q)
        V(static_cast<Eigen::Index>(i), p * (dy + 1) + q) = std::pow(x[i], p) * std::pow(y[i], q);
    b(static_cast<Eigen::Index>(i)) = z[i];
  }
  const Eigen::VectorXd c = V.colPivHouseholderQr().solve(b);
  return std::vector<double>(c.data(), c.data() + c.size());
}

namespace {
// The tensile tests of one law over the settings' axes.
GridPoint grid_point(const dem::Specimen& sp, double r, double b, const CalibrationSettings& s) {
  const auto tp = std::chrono::steady_clock::now();
  GridPoint p;
  p.r = r;
  p.b = b;
  dem::BeamLaw law{s.E_mu, r, s.nu_mu};
  law.volumetric = b;
  for (int a : s.axes) {
    const TensileValues v = tensile_values(sp, law, a, s);
    p.nu.push_back(v.nu);
    p.E_over_E_mu.push_back(v.E_over_E_mu);
  }
  for (std::size_t k = 0; k < p.nu.size(); ++k) {
    p.nu_mean += p.nu[k] / static_cast<double>(p.nu.size());
    p.E_mean += p.E_over_E_mu[k] / static_cast<double>(p.nu.size());
  }
  p.seconds = seconds_since(tp);
  return p;
}
}  // namespace

CalibrationResult calibrate(const dem::Specimen& sp, const CalibrationSettings& s,
                            const std::function<void(const GridPoint&)>& on_point) {
  const auto t0 = std::chrono::steady_clock::now();
  CalibrationResult res;
  res.particles = sp.radius.size();
  res.bonds = sp.pairs.size() / 2;
  res.coordination = res.particles ? 2.0 * static_cast<double>(res.bonds) / static_cast<double>(res.particles) : 0.0;
  res.compacity = sp.box.compacity;
  dem::CalibrationTable& t = res.table;
  t.nu_mu = s.nu_mu;
  const bool over_b = s.volumetric.size() > 1;
  dem::CalibrationTable::VolumetricGrid grid;
  grid.b = s.volumetric;
  for (double r : s.r_mu)
    for (double b : s.volumetric) {
      const GridPoint p = grid_point(sp, r, b, s);
      res.points.push_back(p);
      if (b == 0.0) {
        t.r_mu.push_back(r);
        t.nu_M.push_back(p.nu_mean);
        t.E_M_over_E_mu.push_back(p.E_mean);
      }
      grid.nu_M.push_back(p.nu_mean);
      grid.E_M_over_E_mu.push_back(p.E_mean);
      if (on_point) on_point(p);
    }
  if (over_b) {
    std::vector<double> rr, bb, ratio;
    for (const auto& p : res.points) {
      rr.push_back(p.r);
      bb.push_back(p.b);
      ratio.push_back(p.E_mean / (p.r * p.r));
    }
    grid.degree_r = s.degree_r;
    grid.degree_b = s.degree_b;
    grid.N = fit_polynomial_2d(rr, bb, grid.nu_M, s.degree_r, s.degree_b);
    grid.T = fit_polynomial_2d(rr, bb, ratio, s.degree_r, s.degree_b);
    for (std::size_t k = 0; k < rr.size(); ++k) {
      grid.fit_error_nu = std::max(grid.fit_error_nu, std::fabs(grid.nu_at(rr[k], bb[k]) - grid.nu_M[k]));
      grid.fit_error_E = std::max(grid.fit_error_E, std::fabs(grid.stiffness_ratio(rr[k], bb[k]) - grid.E_M_over_E_mu[k]) /
                                                        grid.E_M_over_E_mu[k]);
    }
    grid.nu_min = *std::min_element(grid.nu_M.begin(), grid.nu_M.end());
    grid.nu_max = *std::max_element(grid.nu_M.begin(), grid.nu_M.end());
    t.volumetric = std::move(grid);
  }
  // eq. 5: r = P(nu); eq. 6 through E_M / E_mu = r^2 S(r) (E_M ~ r^2 as r -> 0: axial beams).
  t.P = fit_polynomial(t.nu_M, t.r_mu, s.degree_P);
  std::vector<double> y(t.r_mu.size());
  for (std::size_t k = 0; k < y.size(); ++k) y[k] = t.E_M_over_E_mu[k] / (t.r_mu[k] * t.r_mu[k]);
  t.S = fit_polynomial(t.r_mu, y, s.degree_S);
  t.nu_min = *std::min_element(t.nu_M.begin(), t.nu_M.end());
  t.nu_max = *std::max_element(t.nu_M.begin(), t.nu_M.end());
  t.r_min = t.r_mu.front();
  t.r_max = t.r_mu.back();
  for (std::size_t k = 0; k < t.r_mu.size(); ++k) {
    t.fit_error_r = std::max(t.fit_error_r, std::fabs(t.r_of_nu(t.nu_M[k]) - t.r_mu[k]));
    t.fit_error_E = std::max(t.fit_error_E, std::fabs(t.stiffness_ratio(t.r_mu[k]) - t.E_M_over_E_mu[k]) / t.E_M_over_E_mu[k]);
  }
  for (const auto& target : s.targets) {
    dem::PhaseSpec spec;
    spec.name = target.name;
    spec.field = "targets." + target.name;
    spec.E = target.E;
    spec.nu = target.nu;
    const dem::ResolvedPhase r = dem::resolve_phase(spec, &t, "");
    TargetResult tr;
    tr.target = target;
    tr.nu_used = r.nu_used;
    tr.r_mu = r.law.r;
    tr.E_mu = r.law.E;
    tr.volumetric = r.law.volumetric;
    tr.note = r.note;
    if (s.check) {
      double E = 0, nu = 0;
      for (int a : s.axes) {
        const TensileValues v = tensile_values(sp, r.law, a, s);
        E += v.E_over_E_mu * r.law.E / static_cast<double>(s.axes.size());
        nu += v.nu / static_cast<double>(s.axes.size());
        tr.nu_check_axes.push_back(v.nu);
      }
      tr.E_check = E;
      tr.nu_check = nu;
    }
    res.targets.push_back(tr);
  }
  res.seconds = seconds_since(t0);
  return res;
}

void write_calibration(const std::string& path, const CalibrationResult& r, const std::string& tool,
                       const std::string& command_line, const std::string& config_yaml, const std::string& source) {
  io::OutputFile out(path);
  io::File& f = out.file();
  io::write_header(f, "calibration", {tool, command_line, config_yaml, ""});
  const dem::CalibrationTable& t = r.table;
  io::Group g = f.create_group("calibration");
  const std::size_t k = t.r_mu.size();
  g.write("r_mu", t.r_mu, {k}, "1");
  g.write("nu_M", t.nu_M, {k}, "1");
  g.write("E_M_over_E_mu", t.E_M_over_E_mu, {k}, "1");
  g.write("P", t.P, {t.P.size()}, "1");
  g.write("S", t.S, {t.S.size()}, "1");
  g.set_attribute("nu_mu", t.nu_mu);
  g.set_attribute("nu_min", t.nu_min);
  g.set_attribute("nu_max", t.nu_max);
  g.set_attribute("r_min", t.r_min);
  g.set_attribute("r_max", t.r_max);
  g.set_attribute("fit_error_r", t.fit_error_r);
  g.set_attribute("fit_error_E", t.fit_error_E);
  g.set_attribute("P_meaning", "r_mu = sum_k P[k] nu_M^k (eq. 5)");
  g.set_attribute("S_meaning", "E_M / E_mu = r_mu^2 sum_k S[k] r_mu^k; E_mu = Q(r_mu) E_M with Q = 1 / (r^2 S) (eq. 6)");
  const std::size_t axes = r.points.empty() ? 0 : r.points[0].nu.size();
  // The grid points' per-axis values in grid order, [points][axes]: those of b = 0 or all.
  auto per_axis = [&](bool b_zero_only, std::vector<double> GridPoint::*values) {
    std::vector<double> out;
    for (const auto& p : r.points)
      if (!b_zero_only || p.b == 0.0) out.insert(out.end(), (p.*values).begin(), (p.*values).end());
    return out;
  };
  g.write("nu_M_per_axis", per_axis(true, &GridPoint::nu), {k, axes}, "1");
  g.write("E_M_over_E_mu_per_axis", per_axis(true, &GridPoint::E_over_E_mu), {k, axes}, "1");
  if (t.volumetric) {
    const auto& v = *t.volumetric;
    const std::size_t nb = v.b.size();
    io::Group vg = g.create_group("volumetric");
    vg.write("b", v.b, {nb}, "1");
    vg.write("nu_M", v.nu_M, {k, nb}, "1");
    vg.write("E_M_over_E_mu", v.E_M_over_E_mu, {k, nb}, "1");
    const std::size_t rows = static_cast<std::size_t>(v.degree_r + 1), cols = static_cast<std::size_t>(v.degree_b + 1);
    vg.write("N", v.N, {rows, cols}, "1");
    vg.write("T", v.T, {rows, cols}, "1");
    vg.write("nu_M_per_axis", per_axis(false, &GridPoint::nu), {k, nb, axes}, "1");
    vg.write("E_M_over_E_mu_per_axis", per_axis(false, &GridPoint::E_over_E_mu), {k, nb, axes}, "1");
    vg.set_attribute("degree_r", static_cast<std::int64_t>(v.degree_r));
    vg.set_attribute("degree_b", static_cast<std::int64_t>(v.degree_b));
    vg.set_attribute("fit_error_nu", v.fit_error_nu);
    vg.set_attribute("fit_error_E", v.fit_error_E);
    vg.set_attribute("nu_min", v.nu_min);
    vg.set_attribute("nu_max", v.nu_max);
    vg.set_attribute("N_meaning", "nu_M = sum_pq N[p][q] r_mu^p b^q");
    vg.set_attribute("T_meaning", "E_M / E_mu = r_mu^2 sum_pq T[p][q] r_mu^p b^q");
  }
  f.set_attribute("source", source);
  f.set_attribute("particle_count", static_cast<std::int64_t>(r.particles));
  f.set_attribute("bond_count", static_cast<std::int64_t>(r.bonds));
  f.set_attribute("coordination", r.coordination);
  f.set_attribute("compacity", r.compacity);
  f.set_attribute("seconds", r.seconds);
  for (const auto& tr : r.targets) {
    io::Group tg = f.create_group("targets/" + tr.target.name);
    tg.set_attribute("E", tr.target.E);
    tg.set_attribute("nu", tr.target.nu);
    tg.set_attribute("nu_used", tr.nu_used);
    tg.set_attribute("reachable", tr.note.empty() ? std::int64_t{1} : std::int64_t{0});
    tg.set_attribute("r_mu", tr.r_mu);
    tg.set_attribute("E_mu", tr.E_mu);
    tg.set_attribute("volumetric", tr.volumetric);
    tg.set_attribute("note", tr.note);
    if (tr.E_check > 0) {
      tg.set_attribute("E_check", tr.E_check);
      tg.set_attribute("nu_check", tr.nu_check);
      tg.set_attribute("nu_check_per_axis", tr.nu_check_axes);
    }
  }
  out.commit();
}

CostEstimate calibration_cost(const Config& config, const InputSizes& inputs) {
  const double n = inputs.particles;
  const double solves =
      static_cast<double>(std::max<std::size_t>(1, config.has("r_mu") ? config.strings("r_mu").size() : 10)) *
      static_cast<double>(std::max<std::size_t>(1, config.has("axes") ? config.strings("axes").size() : 3)) *
      static_cast<double>(config.has("volumetric") ? config.strings("volumetric").size() + 1 : 1);
  return {solves * 6.5e-5 * n, 14.5e3 * n};
}

}  // namespace sfrc::calib
