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

/// Runs plot script `name` with `inputs` and the path of `png`'s partial file
/// (<stem>.partial.png beside it), then renames that to `png`: the figure appears only when
/// complete, and a failed script leaves nothing behind.
/// @throws std::runtime_error naming the script and why it failed.
void drawFigureAtomically(const std::string& name, std::vector<std::string> inputs,
                          const std::filesystem::path& png);

}  // namespace causact
