// Finding and running the plotting scripts (notebooks_data/*.py, with /usr/bin/python3): in
// share/causact/ beside the binary's bin/ once installed (cmake --install), else in the source
// tree the binary was built from.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace causact {

/// The path of plot script `name` (e.g. "figure7.py").
std::filesystem::path findPlotScript(const std::string& name);

/// Runs `/usr/bin/python3 SCRIPT ARGS...`; "" on success, else why not (the script missing,
/// or its exit status).
std::string runPlotScript(const std::string& name, const std::vector<std::string>& args);

}  // namespace causact
