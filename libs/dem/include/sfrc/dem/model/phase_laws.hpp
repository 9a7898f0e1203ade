#pragma once
// Microscopic parameters per phase and bond kind (paper secs. 3.3-3.4): a phase is given either
// by its beam parameters (E_mu, r_mu) or by its macroscopic (E, nu) and a calibration (kind
// `calibration`, eqs. 5-6: r_mu = P(nu_M), E_mu = Q(r_mu) E_M). Interface bonds take the
// arithmetic means of the two phases (eqs. 7-8) unless given.
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sfrc/core/config.hpp"
#include "sfrc/dem/bonds/beam.hpp"

namespace sfrc::dem {

// A calibration table (file kind `calibration`), from tensile tests on one packing over a grid
// of r_mu: nu_M(r_mu) and E_M / E_mu (r_mu), with the fitted polynomials
//   r_mu = P(nu_M) = sum_k P[k] nu^k                              (eq. 5)
//   E_M / E_mu = r_mu^2 S(r_mu), so E_mu = Q(r_mu) E_M with Q = 1 / (r^2 S(r))   (eq. 6)
struct CalibrationTable {
  std::vector<double> r_mu, nu_M, E_M_over_E_mu;  // the measured grid
  std::vector<double> P, S;                        // polynomial coefficients, ascending powers
  double nu_mu = 0.3;                              // beam Poisson ratio used
  double nu_min = 0, nu_max = 0;                   // reachable nu_M (over the grid)
  double r_min = 0, r_max = 0;
  double fit_error_r = 0;                          // max |r - P(nu)| over the grid
  double fit_error_E = 0;                          // max relative error of r^2 S(r) over the grid
  std::string source;                              // file it was read from

  double r_of_nu(double nu) const;                 // P
  double stiffness_ratio(double r) const;          // E_M / E_mu = r^2 S(r)

  // With the volumetric beam term (sfrc-calibrate `volumetric: [b ...]`): the grid over (r_mu, b)
  // and its least-squares fits, tensor-product polynomials in r and b,
  //   nu_M(r, b) = sum_pq N[p][q] r^p b^q,   E_M / E_mu (r, b) = r^2 sum_pq T[p][q] r^p b^q.
  // The 1-D fields above are then those of its b = 0 column.
  struct VolumetricGrid {
    std::vector<double> b;                 // [nb], ascending, holds 0
    std::vector<double> nu_M, E_M_over_E_mu;  // [nr][nb]
    std::vector<double> N, T;              // [degree_r + 1][degree_b + 1]
    int degree_r = 0, degree_b = 0;
    double fit_error_nu = 0;               // max |nu_M(r, b) - measured| over the grid
    double fit_error_E = 0;                // max relative error of E_M / E_mu (r, b) over the grid
    double nu_min = 0, nu_max = 0;         // the reachable region: nu_M over the whole grid
    double nu_at(double r, double b) const;
    double stiffness_ratio(double r, double b) const;
  };
  std::optional<VolumetricGrid> volumetric;
};

// Reads a file of kind `calibration` (checked).
CalibrationTable read_calibration(const std::string& path);

// One phase as given in the configuration.
struct PhaseSpec {
  std::string name;            // "matrix", or the material's name
  std::optional<double> E_mu, r_mu;
  std::optional<double> E, nu;  // macroscopic targets (with a calibration)
  double nu_mu = 0.3;
  double density = 0;          // kg/m^3 (0: not given)
  double strength = std::numeric_limits<double>::infinity();
  std::optional<double> volumetric;  // b of the volumetric beam term (beam.hpp); with a calibration, chosen
  std::string field;           // configuration key, for errors
};
// Reads `key` of c: a map {E_mu, r_mu, nu_mu, density, strength} or {E, nu, ...}, or the name
// of a material file (E, nu, density).
PhaseSpec read_phase(const Config& c, const std::string& key);

// The parameters a phase resolves to, and how.
struct ResolvedPhase {
  std::string name;
  BeamLaw law;
  double density = 0;
  bool calibrated = false;
  double E_target = 0;                // with a calibration: the macroscopic modulus
  double nu_target = 0, nu_used = 0;  // with a calibration: the target and the reachable value used
  double fit_error_nu = 0;            // with a calibration over b: the fit's error on nu_M at the grid points
  std::string note;                   // e.g. "nu 0.33 out of reach (max 0.276): 0.276 used"
};
// Resolves a phase: direct parameters, or (E, nu) through the calibration (a target nu outside
// the reachable range is replaced by the nearest reachable value, and the note says so). With a
// calibration over (r_mu, b): b = 0 and r_mu from the fit where that reaches nu (the paper's
// beams), else the b that reaches it at the grid's r_mu of the highest (or lowest) nu, or at
// the phase's own r_mu when it gives one; a target outside the calibrated region is an error.
// Throws sfrc::Error naming the field when neither is possible.
ResolvedPhase resolve_phase(const PhaseSpec& spec, const CalibrationTable* calibration, const std::string& config_file);

// The beam law of each bond kind: 0 matrix, 1 fibre, 2 interface (eqs. 7-8: arithmetic means of
// E_mu, r_mu and nu_mu; the smaller strength), unless `interface` is given.
std::vector<BeamLaw> bond_kind_laws(const BeamLaw& matrix, const BeamLaw& fibre,
                                    const std::optional<BeamLaw>& interface = std::nullopt);

}  // namespace sfrc::dem
