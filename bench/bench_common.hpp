#pragma once
// Small helpers shared by the benchmark programs: wall time, peak memory, a header line.
#include <sys/resource.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <string>

namespace sfrc::bench {

inline double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Peak resident memory of this process so far, MiB.
inline double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

// Starts a new peak of resident memory (Linux: /proc/self/clear_refs, value 5) and reads it
// back (VmHWM, MiB): the peak of one phase of a benchmark, the memory still held included.
inline void reset_peak_rss() {
  std::ofstream("/proc/self/clear_refs") << "5";
}
inline double phase_peak_rss_mib() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  return 0;
}

inline std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

inline void print_header(const char* what, int argc, char** argv) {
  std::time_t t = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&t));
  std::string cmd;
  for (int i = 0; i < argc; ++i) cmd += (i ? " " : "") + std::string(argv[i]);
  std::printf("## %s\n\ncommand: `%s`; date: %s; machine: %s, %ld cores\n\n", what, cmd.c_str(), date,
              cpu_model().c_str(), sysconf(_SC_NPROCESSORS_ONLN));
}

}  // namespace sfrc::bench
