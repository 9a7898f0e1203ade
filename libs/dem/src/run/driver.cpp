#include <csignal>
#include <filesystem>

#include <fmt/format.h>

#include "run_parts.hpp"
#include "sfrc/core/error.hpp"
#include "sfrc/core/log.hpp"
#include "sfrc/core/progress.hpp"

namespace fs = std::filesystem;

namespace sfrc::dem::run_parts {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_signal(int) { g_interrupted = 1; }

struct SignalGuard {
  void (*previous_int)(int);
  void (*previous_term)(int);
  SignalGuard() {
    g_interrupted = 0;
    previous_int = std::signal(SIGINT, on_signal);
    previous_term = std::signal(SIGTERM, on_signal);
  }
  ~SignalGuard() {
    std::signal(SIGINT, previous_int);
    std::signal(SIGTERM, previous_term);
  }
};

}  // namespace

std::optional<io::File> checkpoint_to_resume(const RunContext& c) {
  if (!fs::exists(c.checkpoint)) {
    spdlog::warn("no checkpoint in {}: starting from the beginning", c.work);
    return std::nullopt;
  }
  io::File cf = io::File::open_read(c.checkpoint);
  if (cf.attribute_string("state_hash") != c.hash)
    throw Error(ErrorContext{c.checkpoint, "@state_hash", "", "the configuration and inputs of the interrupted run"},
                "the checkpoint belongs to another configuration or other inputs: run without --resume");
  return cf;
}

void write_checkpoint(const RunContext& c, const std::function<void(io::File&)>& save) {
  fs::create_directories(c.work);
  io::OutputFile cf(c.checkpoint);
  cf.file().set_attribute("state_hash", c.hash);
  save(cf.file());
  io::Group series = cf.file().create_group("series");
  c.rec.save(series);
  cf.commit();
}

void run_units(const RunContext& c, const UnitLoop& loop) {
  const OutputSpec& out = c.scene.output;
  SignalGuard guard;
  Progress progress(loop.label, loop.total);
  double last_checkpoint = now();
  while (!loop.finished()) {
    const std::uint64_t unit = loop.advance();
    const bool interrupted = g_interrupted || (c.options.interrupt_after && unit - loop.start >= c.options.interrupt_after);
    const bool by_units = out.checkpoint_steps && unit % out.checkpoint_steps == 0;
    const bool by_time = loop.clock_due(unit) && now() - last_checkpoint > out.checkpoint_seconds;
    if ((interrupted || by_units || by_time) && !loop.finished()) {
      write_checkpoint(c, loop.save);
      last_checkpoint = now();
      if (interrupted)
        throw Error(ErrorContext{c.options.output, "", "", ""},
                    fmt::format("{}; checkpoint written to {}: continue with --resume", loop.stopped_at(unit), c.checkpoint));
    }
    if (loop.progress_due(unit)) {
      std::string status = loop.status(unit);
      if (c.rec.points()) status += c.rs.setup->status(c.rec);
      progress.update(loop.progress(unit), status);
    }
  }
  progress.finish();
}

}  // namespace sfrc::dem::run_parts
