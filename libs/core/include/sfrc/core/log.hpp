#pragma once
// Logging: human messages go to stderr through spdlog; stdout is reserved for --json output.
#include <spdlog/spdlog.h>

namespace sfrc::log {

// verbosity: -1 quiet (warnings and errors), 0 normal (info), 1 verbose (debug), 2 trace.
void init(int verbosity);
int verbosity();

// The process's resident memory now and its peak so far (bytes; 0 where unknown).
double resident_bytes();
double peak_resident_bytes();
// Logs both at debug level, with the stage reached ("memory: 1403 MiB resident, 1512 MiB peak,
// after the model"): where a large run's memory goes, with -v.
void memory(const char* stage);

}  // namespace sfrc::log
