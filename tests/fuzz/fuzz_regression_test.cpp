// Every stored fuzz input (tests/fuzz/corpus/<target>/: the seeds; tests/fuzz/regressions/
// <target>/: inputs that once crashed a reader) is read as its fuzz target reads it, and is
// accepted or refused the way the reader's contract says: nothing else is thrown.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <string>

#include "tests/fuzz/fuzz_inputs.h"

namespace {

namespace fs = std::filesystem;

const std::map<std::string, std::function<void(const std::string&)>>& targets() {
  static const std::map<std::string, std::function<void(const std::string&)>> t{
      {"config", causact::fuzz::readConfigInput},
      {"locations", causact::fuzz::readLocationsInput},
      {"model_file", causact::fuzz::readModelFileInput},
      {"trial_directory", causact::fuzz::readTrialDirectoryInput}};
  return t;
}

TEST(FuzzRegressions, EveryStoredInputIsReadOrRefusedCleanly) {
  int inputs = 0;
  for (const char* kind : {"corpus", "regressions"}) {
    for (const auto& [name, read] : targets()) {
      const fs::path dir = fs::path(CAUSACT_FUZZ_INPUTS) / kind / name;
      if (!fs::is_directory(dir)) continue;
      for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
        std::ifstream in(e.path(), std::ios::binary);
        const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        EXPECT_NO_THROW(read(text)) << e.path();
        ++inputs;
      }
    }
  }
  // every target has its seeds
  for (const auto& [name, read] : targets())
    EXPECT_TRUE(fs::is_directory(fs::path(CAUSACT_FUZZ_INPUTS) / "corpus" / name)) << name;
  EXPECT_GE(inputs, 8);
}

}  // namespace
