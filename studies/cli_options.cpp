#include "studies/cli_options.h"

#include <cmath>
#include <cstdlib>

#include <CLI/CLI.hpp>

#include "objects/object_catalog.h"

namespace causact {

namespace {

/// Refuses text that is not one finite number (CLI11 itself accepts "nan" and "inf").
const CLI::Validator kFiniteNumber(
    [](std::string& text) -> std::string {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !std::isfinite(v))
        return "'" + text + "' is not a finite number";
      return "";
    },
    "NUMBER");

/// Refuses text that is not a whole number in [0, 2^64) (CLI11 would wrap "-1" and larger
/// numbers around into the same unsigned seeds).
const CLI::Validator kSeed(
    [](std::string& text) -> std::string {
      static const std::string kMax = "18446744073709551615";
      if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos ||
          text.size() > kMax.size() || (text.size() == kMax.size() && text > kMax))
        return "'" + text + "' is not a seed: a whole number from 0 to " + kMax;
      return "";
    },
    "SEED");

std::vector<std::string> names(const decltype(learning::kStages)& stages) {
  std::vector<std::string> out;
  for (learning::Stage s : stages) out.push_back(learning::toString(s));
  return out;
}

}  // namespace

CLI::Option* addNumberList(CLI::App& command, const std::string& name, std::vector<double>& values,
                           int count, const std::string& description) {
  CLI::Option* o = command.add_option(name, values, description)->delimiter(',')->check(kFiniteNumber);
  if (count > 0)
    o->expected(count);
  else
    o->expected(1, CLI::detail::expected_max_vector_size);
  return o;
}

void addResumeOptions(CLI::App& command, std::string& resume, int& checkpointEvery) {
  command.add_option("--resume", resume,
                     "Finish the run that was stopped (DIR or DIR.incomplete), with its seed and "
                     "configuration");
  command.add_option("--checkpoint-every", checkpointEvery,
                     "Exploration trials between a stage's checkpoints")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
}

CLI::Option* addSeedOption(CLI::App& command, std::uint64_t& seed, const std::string& description) {
  return command.add_option("--seed", seed, description)->check(kSeed)->capture_default_str();
}

CLI::Option* addStageList(CLI::App& command, const std::string& name,
                          std::vector<learning::Stage>& stages, const std::string& description) {
  return command
      .add_option_function<std::vector<std::string>>(
          name,
          [&stages](const std::vector<std::string>& given) {
            stages.clear();
            for (const std::string& s : given) stages.push_back(*learning::parseStage(s));
          },
          description)
      ->delimiter(',')
      ->check(CLI::IsMember(names(learning::kStages)));
}

CLI::Option* addObjectChoice(CLI::App& command, const std::string& name, std::string& object) {
  std::vector<std::string> choices = objectNames();
  choices.push_back("none");
  std::string text;
  for (const std::string& c : choices) text += (text.empty() ? "" : ", ") + c;
  return command.add_option(name, object, "Object: " + text)
      ->check(CLI::IsMember(choices))
      ->capture_default_str();
}

}  // namespace causact
