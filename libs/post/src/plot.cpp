#include "sfrc/post/plot.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "sfrc/core/paths.hpp"

namespace sfrc::post {

std::string python_interpreter() {
  if (const char* p = std::getenv("SFRC_PYTHON"); p && *p) return p;
  return "/usr/bin/python3";
}

bool run_plot_script(const std::string& folder, const std::string& script, const Json& arguments, std::string& why) {
  namespace fs = std::filesystem;
  const std::string source = find_data_file(script, "scripts", "", ".py");
  if (source.empty()) {
    why = "scripts/" + script + ".py not found in the data directories";
    return false;
  }
  fs::copy_file(source, fs::path(folder) / "plot.py", fs::copy_options::overwrite_existing);
  std::ofstream(fs::path(folder) / "plot.json") << arguments.dump(2) << "\n";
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
