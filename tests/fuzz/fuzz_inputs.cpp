#include "tests/fuzz/fuzz_inputs.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "biomech/hand_parameters.h"
#include "learning/model_file.h"
#include "studies/cli_errors.h"
#include "studies/learned_trial.h"
#include "studies/learner_config_json.h"
#include "studies/locations.h"
#include "studies/trial_frame.h"

namespace causact::fuzz {

namespace fs = std::filesystem;

namespace {

/// A directory of this process's own for the files an input becomes.
const fs::path& scratch() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("causact_fuzz_" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

}  // namespace

void readConfigInput(const std::string& text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    return;  // not JSON: resolveLearnerConfig refuses it as BadInput
  }
  try {
    resolveLearnerConfigJson(std::move(j), "fuzz");
  } catch (const BadInput&) {
  }
}

void readLocationsInput(const std::string& text) {
  const fs::path file = scratch() / "locations.csv";
  writeFile(file, text);
  try {
    readLocationsCsv(file.string());
  } catch (const BadInput&) {
  }
}

void readModelFileInput(const std::string& text) {
  std::istringstream in(text);
  try {
    learning::readModelFile(in);
  } catch (const std::runtime_error&) {
  }
}

void readTrialDirectoryInput(const std::string& text) {
  const fs::path dir = scratch() / "trial";
  fs::create_directories(dir);
  const std::size_t cut = text.find("\n=====\n");
  writeFile(dir / "trial.json", text.substr(0, cut));
  writeFile(dir / "timeseries.csv", cut == std::string::npos ? "" : text.substr(cut + 7));
  try {
    readLearnedTrial(dir.string());
  } catch (const BadInput&) {
  }
  try {
    readTrialFrame(dir.string(), std::nullopt, HandParameters{});
  } catch (const BadInput&) {
  }
}

}  // namespace causact::fuzz
