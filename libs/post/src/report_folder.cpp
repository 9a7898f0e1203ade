#include "sfrc/post/report_folder.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "sfrc/core/error.hpp"

namespace fs = std::filesystem;

namespace sfrc::post {
namespace {

const char* const kAllowed = "a new folder, an empty one, or an earlier sfrc-post report folder";

[[noreturn]] void refuse(const std::string& output, const std::string& problem) {
  throw Error(ErrorContext{"(command line)", "-o", output, kAllowed}, problem);
}

// Whether `path` lies inside `folder` (both resolved; `folder` itself counts).
bool inside(const fs::path& path, const fs::path& folder) {
  const fs::path p = fs::weakly_canonical(path), f = fs::weakly_canonical(folder);
  auto pi = p.begin();
  for (auto fi = f.begin(); fi != f.end(); ++fi, ++pi)
    if (pi == p.end() || *pi != *fi) return false;
  return true;
}

}  // namespace

void check_report_folder(const std::string& output, const std::vector<std::string>& inputs) {
  if (output.empty()) refuse(output, "no output folder given");
  const fs::path out(output);
  if (inside(fs::current_path(), out)) refuse(output, "the output folder is the working folder or holds it");
  for (const auto& in : inputs)
    if (inside(in, out)) refuse(output, "the output folder holds the input " + in);
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(out, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st)) refuse(output, "it exists and is not a folder: nothing is overwritten");
  if (fs::exists(out / kReportMarker) || fs::is_empty(out)) return;
  refuse(output, "the folder holds files that are not an sfrc-post report: nothing is overwritten");
}

void commit_report_folder(const std::string& temp, const std::string& output) {
  std::ofstream(fs::path(temp) / kReportMarker) << "sfrc-post report\n";
  const fs::path out(output);
  const fs::path earlier = out.parent_path() / ("." + out.filename().string() + ".old." + std::to_string(getpid()));
  const bool replace = fs::exists(out);
  if (replace) fs::rename(out, earlier);
  fs::rename(temp, out);
  if (replace) fs::remove_all(earlier);
}

}  // namespace sfrc::post
