#include "studies/plot_scripts.h"

#include <cstdlib>
#include <fstream>

#include "studies/shell_quote.h"

namespace causact {

namespace fs = std::filesystem;

fs::path findInstalledPlotScript(const std::string& name) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const fs::path installed = exe.parent_path().parent_path() / "share" / "causact" / name;
  return fs::exists(installed, ec) ? installed : fs::path();
}

namespace {

/// A private folder under the temporary directory, removed with everything in it on scope exit.
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern = (fs::temp_directory_path() / "causact-plot-XXXXXX").string();
    if (mkdtemp(pattern.data())) path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    if (!path_.empty()) fs::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace

std::string runPlotScript(const std::string& name, const std::vector<std::string>& args) {
  fs::path script = findInstalledPlotScript(name);
  ScratchFolder scratch;
  if (script.empty()) {
    const EmbeddedPlotScript* embedded = nullptr;
    for (const EmbeddedPlotScript& e : embeddedPlotScripts())
      if (name == e.name) embedded = &e;
    if (!embedded) return "no plot script " + name + " in this binary";
    if (scratch.path().empty()) return "cannot create a temporary folder for " + name;
    script = scratch.path() / name;
    std::ofstream file(script);
    file << embedded->text;
    file.close();
    if (!file) return "cannot write " + script.string();
  }
  std::string cmd = "/usr/bin/python3 " + shellQuote(script.string());
  for (const std::string& a : args) cmd += " " + shellQuote(a);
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
