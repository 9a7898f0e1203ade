#pragma once
// sfrc-post's reports. Each writes into a folder: the data as CSV (and Markdown for tables), a
// plot.py and its PNG where a plot makes sense.
//  - effective-table: effective properties side by side in the layout of the paper's Table 2
//    (DEM, FFT, experiment, Tandon-Weng, Mori-Tanaka) with relative differences; a model found
//    in several files (e.g. FFT over seeds) is shown as mean ± standard deviation;
//  - convergence: quantities (E11, nu12, ...) of `effective` files against a swept parameter,
//    mean and standard deviation over the other parameters (seeds), grouped by another one,
//    with reference lines from other files and from a reference table (paper Figure 8);
//  - series: datasets of HDF5 files (e.g. /series/force:2 of `run` files) against each other;
//  - delamination: DEM runs of the DCB, ELS and MMB scenes against the LEFM beam-theory reference,
//    curves side by side and error figures (sfrc/post/delamination_report.hpp);
//  - bending: DEM runs of the three-point bending scene with fibre/matrix debonding (paper sec. 5):
//    curves, elastic slope against beam theory of the section and of the homogenised moduli of
//    `effective` inputs, damage onset, energy per broken area, debonding maps
//    (sfrc/post/bending_report.hpp).
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "sfrc/core/config.hpp"
#include "sfrc/core/json.hpp"

namespace sfrc::io {
class File;
}

namespace sfrc::post {

struct ReportSpec {
  std::string kind;                 // effective-table, convergence, series, delamination, bending
  std::string reference;            // reference table (data/reference/) or ""
  std::vector<std::string> models;  // effective-table: which models (all when empty)
  // convergence
  std::string x, group_by, model, title;
  std::vector<std::string> quantities;
  std::vector<std::string> reference_rows;   // rows of the reference table drawn as lines
  std::vector<std::string> reference_steps;  // inputs from these steps are drawn as lines
  std::vector<std::string> reference_models; // of those, only these models (all when empty)
  // series
  std::string series_x;
  std::vector<std::string> series_y;
  // delamination (read by read_delamination_keys)
  std::string correction = "isotropic";  // crack-length correction of DCB and MMB: none, isotropic
  bool displacement_controlled = true;   // reference under displacement control (jumps, no snap-back)
  double onset_growth = 0;               // crack growth that marks onset, m; 0: from the run (see there)
  int reference_points = 400;            // points on the reference's propagation branch
  // bending (read by read_bending_keys)
  std::string reference_row;  // the row of `reference` shown beside the runs ("": none)
  int cut_axis = -1;          // debonding map on the plane x[cut_axis] = cut_at; -1: no map
  double cut_at = 0;          // m
  // one per input, from sfrc-run gathers: step and parameter values
  std::vector<std::map<std::string, std::string>> members;
  std::string base_dir;  // for relative reference paths
};

// Keys: report, reference, models, x, group_by, model, quantities, reference_rows,
// reference_steps, title, series_x, series_y, members; delamination: correction,
// displacement_controlled, onset_growth, reference_points, title; bending: reference,
// reference_row, cut: {axis, at}, title.
ReportSpec read_report(const Config& config);

struct ReportResult {
  std::vector<std::string> files;  // written, relative to the folder
  std::string text;                // a table to show on the terminal
  std::vector<std::string> warnings;
  Json summary = Json::object();
};

// Helpers of the reports' implementations: a file written into the folder and listed in r.files;
// the plot script `script` (data/scripts/) run with `arguments` into `png` (listed, with plot.py
// and plot.json), or a warning saying why there is no plot.
void write_report_file(const std::string& folder, const std::string& name, const std::string& text, ReportResult& r);
void add_plot(const std::string& folder, const std::string& script, const Json& arguments, const std::string& png,
              ReportResult& r);
// One file-name-safe name per input: "<step>-<parameter>-<value>..." from the gather's members,
// else the file's stem; a repeated name gets "-2", "-3", ...
std::vector<std::string> run_names(const ReportSpec& spec, const std::vector<std::string>& inputs);
// The series /series/<name> of a run file `path` into `into` (one per name, each in its units),
// all as long as the first; a missing one is refused naming every series a `what` run needs.
void read_run_series(const io::File& file, const std::string& path,
                     const std::vector<std::pair<std::string, std::string>>& names_and_units,
                     const std::vector<std::vector<double>*>& into, const std::string& what);

// Writes the report into `folder` (which must exist).
ReportResult make_report(const ReportSpec& spec, const std::vector<std::string>& inputs, const std::string& folder);

}  // namespace sfrc::post
