#pragma once
// The folder sfrc-post writes (-o DIR): built under a temporary name beside it and renamed when
// complete, so that a folder under the final name is whole. It replaces only an empty folder or
// an earlier report of sfrc-post (which holds the marker file kReportMarker), never a file,
// a device, the working folder, a folder that holds anything else, or one that holds an input.
#include <string>
#include <vector>

namespace sfrc::post {

inline constexpr const char* kReportMarker = ".sfrc-post-report";

// Throws an sfrc::Error naming the output and why when the report may not be written there.
void check_report_folder(const std::string& output, const std::vector<std::string>& inputs);

// Puts the complete report `temp` (a folder beside `output`) in place of `output`: marks it,
// moves an earlier report aside, renames, then removes the earlier one.
void commit_report_folder(const std::string& temp, const std::string& output);

}  // namespace sfrc::post
