#pragma once
// Calibration of the microscopic beam parameters (paper sec. 3.3, eqs. 5-6): linear-static
// tensile tests on one packing over a grid of r_mu (E_mu is a scale: E_M is linear in it), the
// fits r_mu = P(nu_M) and E_M / E_mu = r^2 S(r) (so E_mu = Q(r_mu) E_M with Q = 1 / (r^2 S)),
// their errors, the reachable nu_M range, and the inversion for target (E_M, nu_M): a target
// nu outside the range is replaced by the nearest reachable value, and the result says so.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sfrc/core/cost.hpp"
#include "sfrc/core/config.hpp"
#include "sfrc/dem/model/build.hpp"
#include "sfrc/dem/model/phase_laws.hpp"
#include "sfrc/dem/scenes/scene.hpp"

namespace sfrc::calib {

struct Target {
  std::string name;  // "matrix"
  double E = 0, nu = 0;
};

struct CalibrationSettings {
  std::vector<double> r_mu{0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  // b of the volumetric beam term (beam.hpp): {0} is the paper's calibration; more values make
  // the grid (r_mu, b), its fits nu_M(r, b) and E_M / E_mu (r, b), and let targets past the
  // beams' Poisson limit be reached. 0 is always among them.
  std::vector<double> volumetric{0.0};
  int degree_r = 3, degree_b = 3;    // of the fits over (r, b) (degree_b at most the b values - 1)
  double nu_mu = 0.3;
  double E_mu = 1e9;                 // reference beam modulus (E_M scales with it)
  std::vector<int> axes{0, 1, 2};    // tensile directions averaged
  double strain = 1e-4;
  bool clamped = false;
  double depth = 1.0, gauge = 0.5;
  int degree_P = 3, degree_S = 3;
  bool check = true;                 // run the tensile test again at each target's parameters
  dem::LinearSettings linear;
  std::vector<Target> targets;
};
// Keys: r_mu (list), volumetric (list of b), nu_mu, E_mu, axes ([x, y, z]), strain, faces,
// depth, gauge, degree {P, S, r, b}, check, linear {...} (as sfrc-dem), targets {name: material
// or {E, nu}}.
CalibrationSettings read_calibration_settings(const Config& c);

struct GridPoint {
  double r = 0;
  double b = 0;  // of the volumetric term
  std::vector<double> nu, E_over_E_mu;  // per axis
  double nu_mean = 0, E_mean = 0;       // E_M / E_mu
  double seconds = 0;
};

struct TargetResult {
  Target target;
  double nu_used = 0;
  double r_mu = 0, E_mu = 0;
  double volumetric = 0;                // b (0: the beams alone)
  std::string note;                     // out of reach: what was done
  std::vector<double> nu_check_axes;    // the check per tensile axis
  double E_check = 0, nu_check = 0;     // the tensile test at (E_mu, r_mu), when checked
};

struct CalibrationResult {
  dem::CalibrationTable table;
  std::vector<GridPoint> points;
  std::vector<TargetResult> targets;
  std::size_t particles = 0, bonds = 0;
  double coordination = 0, compacity = 0;
  double seconds = 0;
};

// E_M / E_mu and nu_M of a specimen in tension along `axis` at beam radius ratio r (linear static).
struct TensileValues {
  double E_over_E_mu = 0, nu = 0;
};
TensileValues tensile_values(const dem::Specimen& specimen, const dem::BeamLaw& law, int axis,
                             const CalibrationSettings& settings);

CalibrationResult calibrate(const dem::Specimen& specimen, const CalibrationSettings& settings,
                            const std::function<void(const GridPoint&)>& on_point = {});

// Least-squares polynomial (ascending coefficients) of degree d through (x, y).
std::vector<double> fit_polynomial(const std::vector<double>& x, const std::vector<double>& y, int degree);
// Least-squares tensor-product polynomial z = sum_pq c[p][q] x^p y^q, p <= dx, q <= dy
// (c row-major, (dx + 1) x (dy + 1)).
std::vector<double> fit_polynomial_2d(const std::vector<double>& x, const std::vector<double>& y,
                                      const std::vector<double>& z, int dx, int dy);

// Writes a file of kind `calibration` (docs/file-formats.md).
void write_calibration(const std::string& path, const CalibrationResult& result, const std::string& tool,
                       const std::string& command_line, const std::string& config_yaml, const std::string& source);

// sfrc-calibrate's cost: one linear-static tensile solve per r_mu and axis, ~1.3 s and
// 14.5 kB per particle at 20,000 particles (docs/benchmarks.md).
CostEstimate calibration_cost(const Config& config, const InputSizes& inputs);

}  // namespace sfrc::calib
