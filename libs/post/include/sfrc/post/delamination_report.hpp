#pragma once
// sfrc-post `report: delamination`: DEM runs of the DCB, ELS and MMB scenes (files of kind run
// with /series and /delamination, docs/file-formats.md) against the LEFM beam-theory reference
// of sfrc/post/delamination.hpp. Per input: the DEM curve, the reference curve and the error
// figures (peak force, displacement at onset, RMS differences of force and crack length over the
// propagation, energy balance); over all inputs a table and a plot. The definitions of the
// errors: docs/validation.md, "Comparing DEM runs (sfrc-post report: delamination)".
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "sfrc/core/config.hpp"
#include "sfrc/post/delamination.hpp"
#include "sfrc/post/reports.hpp"

namespace sfrc::post {

// The specimen of a run: the attributes of /delamination, SI units. NaN where absent.
struct DelaminationSpecimen {
  std::string test;  // "DCB", "ELS", "MMB"
  double width = 0, thickness = 0, crack_length = 0, E = 0;  // w, 2h (total), a0, E11
  double nu = std::numeric_limits<double>::quiet_NaN();      // for the isotropic correction
  double G_Ic = std::numeric_limits<double>::quiet_NaN();
  double G_IIc = std::numeric_limits<double>::quiet_NaN();
  double power = 1;                                          // alpha (MMB)
  bool benzeggagh_kenane = false;                            // MMB: the B-K criterion instead
  double eta = 1;                                            // its exponent (@eta_bk)
  double length = std::numeric_limits<double>::quiet_NaN();  // DCB l
  double free_length = std::numeric_limits<double>::quiet_NaN(), shear_modulus = 0;   // ELS
  double half_span = std::numeric_limits<double>::quiet_NaN(), lever_arm = std::numeric_limits<double>::quiet_NaN();  // MMB
};

// The recorded series (/series), one value per record, in the conventions of
// DelaminationModel: reported displacement and force, crack length from the load line.
struct DelaminationSeries {
  std::vector<double> time, displacement, force, crack_length, dissipated, external_work;
};

struct DelaminationRun {
  std::string file;
  DelaminationSpecimen specimen;
  DelaminationSeries series;
  // Mean particle diameter, 2 mean(/model/particles/radius), when the file has it (else NaN).
  double particle_diameter = std::numeric_limits<double>::quiet_NaN();
  // The run's particles and wall time (/@particle_count, /@wall_seconds; NaN when absent).
  double particles = std::numeric_limits<double>::quiet_NaN();
  double wall_seconds = std::numeric_limits<double>::quiet_NaN();
};

// Reads a run file; errors name the file and the missing group, attribute or series.
DelaminationRun read_delamination_run(const std::string& path);

// The reference model: dcb_model / els_model / mmb_model of the specimen, with the isotropic
// crack-length correction chi(nu) for DCB and MMB when `isotropic_correction`.
DelaminationModel delamination_model(const DelaminationSpecimen& specimen, bool isotropic_correction);

// The error figures of one run against its reference (definitions: docs/validation.md).
// Relative errors are signed, (DEM - reference) / reference.
struct DelaminationErrors {
  double peak_force = 0, reference_peak_force = 0, peak_force_error = 0;  // N, N, 1
  // Onset: DEM at its peak force, reference at the end of its elastic branch.
  double onset_displacement = 0, reference_onset_displacement = 0, onset_displacement_error = 0;  // m, m, 1
  // Growth onset: where the crack length first exceeds a0 + onset_growth (both curves alike).
  double onset_growth = 0;  // m
  double growth_onset_displacement = 0, reference_growth_onset_displacement = 0, growth_onset_error = 0;
  // Over the reference's propagation points within the DEM's displacement range.
  int propagation_points = 0;
  double force_rms = 0;         // RMS of F_DEM(d) - F_ref, over the reference peak force
  double crack_length_rms = 0;  // RMS of a_DEM(d) - a_ref, over a0
  // Energies at the last record.
  double external_work = 0;        // W, J (the run's external_work)
  double curve_work = 0;           // work_factor * integral of F dd of the DEM curve, J
  double work_error = 0;           // (W - curve_work) / curve_work
  double stored_energy = 0;        // U = work_factor F d / 2 (secant of the linear specimen), J
  double dissipated = 0;           // D, J
  double energy_balance_error = 0; // (W - U - D) / W
  double final_crack_length = 0;   // a_end, m
  double fracture_energy = 0;      // reference dissipation from a0 to a_end (G_c w (a_end - a0) in a pure mode), J
  double fracture_energy_error = 0;  // (D - fracture_energy) / fracture_energy
  double reference_excess_energy = 0;  // released beyond G_c on the reference's jumps up to a_end, J
};

DelaminationErrors compare_delamination(const DelaminationSeries& dem, const DelaminationModel& model,
                                        const DelaminationCurve& reference, double onset_growth);

// The figures by name, in the order of errors.csv and of the JSON summary.
std::vector<std::pair<std::string, double>> error_fields(const DelaminationErrors& e);

// Report keys: correction (none | isotropic), displacement_controlled, onset_growth, reference_points, title.
void read_delamination_keys(const Config& config, ReportSpec& spec);

ReportResult delamination_report(const ReportSpec& spec, const std::vector<std::string>& inputs,
                                 const std::string& folder);

}  // namespace sfrc::post
