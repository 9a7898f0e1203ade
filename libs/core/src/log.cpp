#include "sfrc/core/log.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>

namespace sfrc::log {
namespace {
int g_verbosity = 0;
}

void init(int verbosity) {
  g_verbosity = verbosity;
  auto logger = spdlog::stderr_color_mt("sfrc");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern(verbosity >= 1 ? "[%H:%M:%S.%e] [%^%l%$] %v" : "%^%v%$");
  spdlog::set_level(verbosity < 0    ? spdlog::level::warn
                    : verbosity == 0 ? spdlog::level::info
                    : verbosity == 1 ? spdlog::level::debug
                                     : spdlog::level::trace);
}

int verbosity() { return g_verbosity; }

double resident_bytes() {
  long pages = 0, resident = 0;
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  const int read = std::fscanf(f, "%ld %ld", &pages, &resident);
  std::fclose(f);
  return read == 2 ? static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) : 0.0;
}

double peak_resident_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) * 1024.0;  // kilobytes on Linux
}

void memory(const char* stage) {
  if (!spdlog::should_log(spdlog::level::debug)) return;
  spdlog::debug("memory: {:.0f} MiB resident, {:.0f} MiB peak, {}", resident_bytes() / 1048576.0,
                peak_resident_bytes() / 1048576.0, stage);
}

}  // namespace sfrc::log
