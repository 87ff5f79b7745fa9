#include "studies/plot_scripts.h"

#include <cstdlib>

#include "causact/version.h"

namespace causact {

namespace fs = std::filesystem;

fs::path findPlotScript(const std::string& name) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "causact" / name;
    if (fs::exists(installed, ec)) return installed;
  }
  return fs::path(kPlotScriptDir) / name;
}

namespace {

/// `text` in single quotes for sh, with its own single quotes escaped.
std::string quoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string runPlotScript(const std::string& name, const std::vector<std::string>& args) {
  const fs::path script = findPlotScript(name);
  if (!fs::exists(script)) return "plot script " + script.string() + " not found";
  std::string cmd = "/usr/bin/python3 " + quoted(script.string());
  for (const std::string& a : args) cmd += " " + quoted(a);
  cmd += " 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) return "the plot script exited with status " + std::to_string(rc);
  return "";
}

void drawFigureAtomically(const std::string& name, std::vector<std::string> inputs,
                          const fs::path& png) {
  const fs::path dir = png.has_parent_path() ? png.parent_path() : fs::path(".");
  const fs::path partial = dir / (png.stem().string() + ".partial.png");
  inputs.push_back(partial.string());
  const std::string problem = runPlotScript(name, inputs);
  if (!problem.empty() || !fs::exists(partial)) {
    std::error_code ignored;
    fs::remove(partial, ignored);
    throw std::runtime_error(name + ": " + (problem.empty() ? "no figure written" : problem));
  }
  fs::rename(partial, png);
}

}  // namespace causact
