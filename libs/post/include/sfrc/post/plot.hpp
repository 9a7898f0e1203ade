#pragma once
// Plots through Debian's /usr/bin/python3 with matplotlib: sfrc writes the data (CSV) and the
// plot's arguments (plot.json) into the report folder, copies the plot's script there as plot.py
// (data/scripts/<name>.py, installed with the tools) and runs it, so that the folder re-plots
// by itself. Without python3 or matplotlib the data stays and a warning says why; the plot is
// never needed for the data outputs.
#include <string>

#include "sfrc/core/json.hpp"

namespace sfrc::post {

// Runs data/scripts/<script>.py in `folder` with `arguments` as plot.json. Returns true when
// the script ran; `why` gets the reason otherwise.
bool run_plot_script(const std::string& folder, const std::string& script, const Json& arguments, std::string& why);

// The interpreter used ($SFRC_PYTHON, else /usr/bin/python3).
std::string python_interpreter();

}  // namespace sfrc::post
