#pragma once
// The parts of a run (run.cpp puts them together), private to src/run/: the inputs and
// materials, the loading (time, fundamental period, lever), the solvers' runs, the one loop that
// checkpoints, resumes and stops on a signal, and the frames and files.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sfrc/core/json.hpp"
#include "sfrc/dem/measure/sensors.hpp"
#include "sfrc/dem/run/run.hpp"
#include "sfrc/io/h5.hpp"

namespace sfrc::dem::run_parts {

double now();  // s, monotonic

// --- inputs and materials (inputs.cpp)
struct Inputs {
  Specimen specimen;
  std::optional<CalibrationTable> calibration;
  std::vector<std::string> files;
};
Inputs read_inputs(const Scene& scene, const RunOptions& options);

struct Materials {
  std::vector<BeamLaw> laws;
  std::array<double, 2> densities{0, 0};
  std::vector<ResolvedPhase> phases;
};
Materials resolve_materials(const Scene& scene, const Inputs& inputs);

// The hash of the configuration and the inputs' bytes that a checkpoint must match.
std::string state_hash(const RunOptions& options, const std::vector<std::string>& files);

// --- loading (loading.cpp)
struct Loading {
  double duration = 1.0;  // s: motions reach their value then (static solvers: 1)
  double T1 = 0;          // fundamental period, s (explicit; 0 when unknown)
  double total = 1.0;     // s: duration and the hold after it
  std::vector<double> static_shape;  // [n][6] static response to the prescribed motions (damping reference)
  double lever_stiffness = 0;        // N/m, the MMB lever's penalty
};
// The loading time and, for the explicit solver, the fundamental period and the static response
// (one static probe); the lever's penalty stiffness from its compliance.
Loading find_loading(const Scene& scene, const Model& model);
// Sets the lever's stiffness in the resolved scene (from the probe, or a static solve of its own).
void set_lever_stiffness(const Scene& scene, const Model& model, Loading& loading, ResolvedScene& rs);

// --- what every solver's run shares (driver.cpp)
struct RunContext {
  const Scene& scene;
  const RunOptions& options;
  Model& model;
  ResolvedScene& rs;
  Recorder& rec;
  const Loading& loading;
  std::string work, checkpoint, hash;  // the work folder, its checkpoint, the state hash
  std::size_t frames = 0;              // snapshots asked for
};

struct SolveResult {
  std::vector<double> reactions;
  std::vector<std::string> frame_files;
  std::vector<double> frame_times;
  Json report = Json::object();
};

// The checkpoint to resume from (--resume), checked against this run's configuration and inputs;
// none, with a warning, when the work folder has none.
std::optional<io::File> checkpoint_to_resume(const RunContext& c);
// Writes the checkpoint (complete or not at all): the state hash, the solver's attributes and
// state (`save`), and the series recorded so far.
void write_checkpoint(const RunContext& c, const std::function<void(io::File&)>& save);

// One loop for the solvers that advance in units (explicit steps, quasi-static increments):
// advance, then checkpoint when stopped by a signal or --interrupt (and stop with an error naming
// --resume), every output.checkpoint_steps units, or after output.checkpoint_interval of wall
// time; and show progress.
struct UnitLoop {
  std::string label;      // of the progress line
  double total = 1;       // progress scale
  std::uint64_t start = 0;  // units done before this run (a resumed run)
  std::function<bool()> finished;
  std::function<std::uint64_t()> advance;                 // one unit; returns the units done so far
  std::function<void(io::File&)> save;                    // the solver's checkpoint
  std::function<std::string(std::uint64_t)> stopped_at;   // "interrupted at step ... of ..."
  std::function<bool(std::uint64_t)> clock_due;           // look at the wall clock after this unit
  std::function<bool(std::uint64_t)> progress_due;
  std::function<double(std::uint64_t)> progress;          // on the scale of total
  std::function<std::string(std::uint64_t)> status;
};
void run_units(const RunContext& c, const UnitLoop& loop);

// Static solvers: the reference state (a series point at t = 0 and frame 0) unless resumed; the
// loaded state's frame at the end.
void start_static(RunContext& c, bool resumed, SolveResult& result);
void finish_static(RunContext& c, SolveResult& result);

// The solvers' runs (linear_static_run.cpp, quasi_static_run.cpp, explicit_run.cpp).
SolveResult run_linear_static(RunContext& c);
SolveResult run_quasi_static(RunContext& c);
SolveResult run_explicit(RunContext& c);

// --- frames and files (frames.cpp)
std::string frame_file(const std::string& work, std::uint64_t step);
void write_frame(io::Group& g, const Model& model, double t, std::uint64_t step, bool dynamic);
void copy_frame(const io::Group& from, io::Group& to);
// ParaView: particles (Polyvertex) and bonds (Polyline) as two temporal collections.
void write_xdmf_series(const std::string& xdmf, const std::string& h5, const Model& model,
                       const std::vector<double>& times, bool dynamic);
void write_model_info(io::File& f, const Model& model, const Specimen& specimen);

}  // namespace sfrc::dem::run_parts
