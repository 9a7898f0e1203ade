// sfrc-dem: runs a scene (tensile test, or a custom one) on a packing or a phase model with the
// cohesive-beam DEM (paper secs. 3.2-3.4, 4.1): explicit, linear-static or quasi-static solver.
// Writes a file of kind `run` (time series, snapshots, final state; XDMF for ParaView) or, for
// the tensile scene with output.kind: effective, a file of kind `effective` (model "dem").
// Under mpirun with several processes, every process runs the same model and only PETSc's
// multigrid (linear.solver: petsc) is distributed; process 0 writes the output, the others
// write theirs into a private temporary folder that is removed. --resume on several processes:
// the others start from a copy of process 0's work folder (its checkpoint and snapshots; every
// process holds the same state).
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

#include "sfrc/app/tool.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/dem/run/run.hpp"
#include "sfrc/dem/scenes/scene.hpp"
#include "sfrc/parallel/processes.hpp"

using namespace sfrc;
namespace fs = std::filesystem;

namespace {

// The replicated run of a process other than 0: its output in a folder of its own, removed after.
class PrivateOutput {
 public:
  explicit PrivateOutput(const std::string& output, int rank)
      : folder_(fs::temp_directory_path() /
                ("sfrc-dem-rank" + std::to_string(rank) + "-" + std::to_string(static_cast<long>(getpid())))) {
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    path_ = (folder_ / fs::path(output).filename()).string();
  }
  ~PrivateOutput() {
    std::error_code ec;
    fs::remove_all(folder_, ec);
  }
  const std::string& path() const { return path_; }
  // Process 0's work folder (checkpoint, snapshots) copied into this one's, for --resume. Read
  // before this process's first collective step, so process 0 cannot have changed it yet.
  void take_work_folder_of(const std::string& output) const {
    const fs::path from = dem::work_folder(output);
    if (fs::exists(from)) fs::copy(from, dem::work_folder(path_), fs::copy_options::recursive);
  }

 private:
  fs::path folder_;
  std::string path_;
};

}  // namespace

int main(int argc, char** argv) {
  app::ToolInfo info;
  info.name = "sfrc-dem";
  info.estimate = dem::run_cost;
  info.size_keys = "solver, the specimen input's particles";
  info.summary =
      "Cohesive-beam DEM: scenes (tensile, delamination: DCB, ELS, MMB; custom) with interface links and explicit, "
      "linear-static or quasi-static solvers";
  info.inputs_help = "PACKING.h5 or MODEL.h5 (kind packing or model), optionally CALIBRATION.h5 (kind calibration)";
  info.min_inputs = 1;
  info.max_inputs = 2;
  info.flags = {{"resume", "continue an interrupted run from its last checkpoint (same configuration and inputs)"}};
  return app::run_distributed_tool(argc, argv, info, [](app::Invocation& inv, const parallel::MpiSession& mpi) {
    const dem::Scene scene = dem::read_scene(inv.config);
    if (mpi.active()) {
      // Every process holds the whole model: only a distributed solve gains from them.
      const bool distributed_solves = scene.solver != dem::SolverKind::explicit_dynamics &&
                                      scene.linear.method == dem::LinearSettings::Method::petsc;
      if (!distributed_solves)
        throw Error(ErrorContext{inv.config.source(), "linear.solver", dem::method_name(scene.linear.method),
                                 "petsc, with solver linear-static or quasi-static, under mpirun"},
                    "on " + std::to_string(mpi.size()) +
                        " processes sfrc-dem distributes only PETSc's solves (the explicit solver is shared-memory): "
                        "run one process, or set linear.solver: petsc");
    }
    inv.config_complete();
    std::unique_ptr<PrivateOutput> private_output;
    if (mpi.rank() != 0) {
      private_output = std::make_unique<PrivateOutput>(inv.output, mpi.rank());
      if (inv.has_flag("resume")) private_output->take_work_folder_of(inv.output);
    }
    dem::RunOptions o;
    o.inputs = inv.inputs;
    o.output = private_output ? private_output->path() : inv.output;
    o.resume = inv.has_flag("resume");
    o.command_line = inv.command_line;
    o.config_yaml = inv.config.dump();
    // Testing aid: stop as on Ctrl-C after so many steps (checkpoint written, exit status 1).
    if (const char* s = std::getenv("SFRC_DEM_INTERRUPT_AFTER_STEPS")) o.interrupt_after = std::strtoull(s, nullptr, 10);
    Json summary = dem::run_scene(scene, o);
    spdlog::info("wrote {}", inv.output);
    return summary;
  });
}
