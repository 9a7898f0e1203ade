#pragma once
// sfrc-post `report: bending`: DEM runs of sfrc-dem's three-point bending scene with fibre/matrix
// interface links (paper sec. 5; run files with /series and /bending, docs/file-formats.md).
// Per input: the force/deflection and broken-ratio curves, the elastic slope against beam
// theory, the damage onset against the elastic prediction of a linear-static run, the peak
// force, the energy spent per broken area against G_c, the energy balance; a debonding map on a
// cut plane; over all inputs one table, with the paper's values beside it when asked. Inputs of
// kind `effective` (sfrc-meanfield, sfrc-fft) are not runs: each model in them gives every run
// the beam theory of its beam with the homogenised moduli (columns beside the run's own).
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "sfrc/core/config.hpp"
#include "sfrc/core/elasticity.hpp"
#include "sfrc/post/reports.hpp"

namespace sfrc::post {

// The attributes of /bending, SI units (NaN where absent; slopes 0 when the scene had no moduli).
struct BendingSpecimen {
  int length_axis = 0, load_axis = 2;
  bool symmetry = true;
  double length = 0, width = 0, thickness = 0, span = 0, displacement = 0;
  double EI = 0, GA = 0, slope_euler_bernoulli = 0, slope_timoshenko = 0;  // N/m of the modelled part
  double G_Ic = std::numeric_limits<double>::quiet_NaN(), G_IIc = std::numeric_limits<double>::quiet_NaN();
  double links = 0;  // interface links (0: none or not recorded)
  double link_area = std::numeric_limits<double>::quiet_NaN();
  // Elastic prediction of the first link's damage onset (linear-static runs with links).
  double onset_deflection = std::numeric_limits<double>::quiet_NaN();
  double onset_force = std::numeric_limits<double>::quiet_NaN();
};

// /series, one value per record.
struct BendingSeries {
  std::vector<double> time, deflection, force, broken_ratio, damaged_ratio, broken_area, dissipated, external_work,
      energy_balance_error;
};

struct BendingRun {
  std::string file;
  std::string solver;          // root attribute (explicit, linear-static, quasi-static)
  double particle_count = 0;   // root attribute, 0 when absent
  BendingSpecimen specimen;
  BendingSeries series;
};

// Reads a run of the bending scene; errors name the file and the missing group or series.
BendingRun read_bending_run(const std::string& path);

// F = intercept + slope d by least squares over the records before the first damaged one
// (damaged_ratio == 0; all records when none is), leaving out those in the first `skip` of that
// range of deflection, where an explicit run rings. One record left: its secant F / d (a
// two-record static run). NaN when nothing is left with d != 0.
struct ElasticFit {
  double slope = std::numeric_limits<double>::quiet_NaN();      // N/m
  double intercept = std::numeric_limits<double>::quiet_NaN();  // N
  int points = 0;
};
ElasticFit elastic_slope(const BendingSeries& series, double skip = 0.2);

// The figures of one run (NaN where they do not apply). Relative errors are signed,
// (DEM - reference) / reference.
struct BendingFigures {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  ElasticFit fit;
  double slope_timoshenko = kNaN, slope_timoshenko_error = kNaN;            // N/m, 1
  double slope_euler_bernoulli = kNaN, slope_euler_bernoulli_error = kNaN;  // N/m, 1
  // The first record with damaged_ratio > 0 (NaN when none is, e.g. without links).
  double onset_deflection = kNaN, onset_force = kNaN;  // m, N
  // The elastic prediction: the run's own /bending@onset_deflection, or another input's.
  double predicted_onset_deflection = kNaN, predicted_onset_force = kNaN, onset_deflection_error = kNaN;
  double peak_force = kNaN, peak_deflection = kNaN;  // N, m
  double final_deflection = kNaN, final_broken_ratio = kNaN, final_damaged_ratio = kNaN;  // m, 1, 1
  // At the last record: D / A_broken against G_c = min(G_Ic, G_IIc).
  double dissipated = kNaN, broken_area = kNaN;               // J, m^2
  double energy_per_broken_area = kNaN, G_c = kNaN, energy_ratio = kNaN;  // J/m^2, J/m^2, 1
  double external_work = kNaN, energy_balance = kNaN;  // J; |energy_balance_error| / external_work
};
BendingFigures bending_figures(const BendingRun& run);
// Sets the predicted onset (and its error) from a linear-static run's elastic prediction.
void set_predicted_onset(BendingFigures& figures, double deflection, double force);

// The figures by name (SI units and ratios), in the order of bending.csv and the JSON summary.
std::vector<std::pair<std::string, double>> figure_fields(const BendingFigures& f);

// The debonding map: the interface links (/state/bond_sets/<k> with law "interface") whose
// reference midpoint lies within `half_width` of the plane x[axis] = at, at the midpoint's two
// other coordinates (in axis order), with their final damage. `half_width` <= 0: one mean
// particle diameter. A plane outside the specimen's extent (particle surfaces) is refused,
// naming cut.at and the range.
struct MapPoint {
  double u = 0, v = 0, damage = 0;
};
struct DebondingMap {
  int axis = 0;
  double at = 0, half_width = 0;
  double lo = 0, hi = 0;  // the specimen's extent along the axis, m
  std::vector<MapPoint> points;
  std::size_t links = 0;  // interface links in the file
};
DebondingMap debonding_map(const std::string& path, int axis, double at, double half_width = 0);

// F / deflection of the modelled part by beam theory of a beam on span S (N/m): Euler-Bernoulli
// 48 EI / S^3 with GA = 0, Timoshenko 1 / (S^3 / (48 EI) + S / (4 (5/6) GA)); halved for the half
// beam on its symmetry plane. The formula of libs/dem/src/scenes/bending.cpp, `bending_slope`.
double beam_slope(double span, double EI, double GA, bool symmetry);

// One model of an `effective` input: the homogenised stiffness of the microstructure.
struct EffectiveModel {
  std::string file, model;
  std::string label;  // the model's name; "<input>:<model>" when several inputs hold that model
  std::string axis;   // the file's root attribute `axis` (sfrc-meanfield's fibre axis), "" when absent
  Mat6 C{};           // Pa, Voigt, in the file's (the microstructure's) axes
};
// The models of an effective file (label = model). A stiffness that is incomplete (NaN: an FFT
// solve with load normal or uniaxial) or not positive definite is refused, naming the file and
// /effective/<model>/C.
std::vector<EffectiveModel> read_effective_models(const std::string& path);

// Beam theory of a run's beam made of a homogeneous material of stiffness C (Voigt, in the run's
// axes): E = E_L = 1 / S_LL along /bending@length_axis, G = G_LZ = 1 / S_kk, k the Voigt shear
// index of the plane of the length and load axes (S = C^-1); I = b h^3 / 12 and A = b h with
// b = @width, h = @thickness; span @span, halved with @symmetry (beam_slope).
struct BeamTheory {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double E = kNaN, G = kNaN;                               // Pa
  double slope_euler_bernoulli = kNaN, slope_timoshenko = kNaN;  // N/m
};
BeamTheory homogeneous_beam(const BendingSpecimen& specimen, const Mat6& C);

// Report keys: reference, reference_row, cut: {axis, at}, title.
void read_bending_keys(const Config& config, ReportSpec& spec);

// Inputs: run files of the bending scene (one row each) and effective files (columns: per model,
// the Timoshenko slope of each run's beam with its moduli and the DEM's difference to it).
ReportResult bending_report(const ReportSpec& spec, const std::vector<std::string>& inputs, const std::string& folder);

}  // namespace sfrc::post
