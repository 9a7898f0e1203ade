#include "sfrc/post/plot.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace sfrc::post {

std::string python_interpreter() {
  if (const char* p = std::getenv("SFRC_PYTHON"); p && *p) return p;
  return "/usr/bin/python3";
}

bool run_plot_script(const std::string& folder, const std::string& script, std::string& why) {
  namespace fs = std::filesystem;
  const fs::path path = fs::path(folder) / "plot.py";
  std::ofstream(path) << script;
  const std::string python = python_interpreter();
  if (!fs::exists(python)) {
    why = python + " not found (install python3-matplotlib)";
    return false;
  }
  const std::string log = fs::absolute(fs::path(folder) / "plot.log").string();  // the command runs in `folder`
  const std::string cmd = "cd '" + folder + "' && MPLBACKEND=Agg '" + python + "' plot.py >'" + log + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::ifstream in(log);
    std::string first;
    std::getline(in, first);
    why = "the plot script failed (" + (first.empty() ? std::string("see plot.log") : first) + ")";
    return false;
  }
  return true;
}

}  // namespace sfrc::post
