// The learner's configuration as JSON: read a file over a named preset, write
// the resolved values beside every run.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "learning/learner_config.h"

namespace causact {

/// Every tunable value of the three stages (trials, network sizes, replay,
/// noise and threshold schedules, code levels, perturbation ranges), keyed as
/// in learner_config.h in snake_case.
nlohmann::json learnerConfigJson(const learning::LearnerConfig& config);

/// The presets' names, for messages and help.
inline constexpr const char* kLearnerPresetNames = "default, smoke, paper";

/// The preset of that name (learner_config.h: default, smoke, paper), or nothing.
std::optional<learning::LearnerConfig> findLearnerPreset(const std::string& name);

/// `preset` (a preset's configuration) with the values of `overrides` applied.
/// Only keys that learnerConfigJson() writes are accepted; every value is checked
/// against its bounds (whole numbers must be JSON integers).
///
/// Trial-count rule: where `overrides` sets a stage's `trials` but not its
/// `replay.noise.anneal_steps` (or `replay.threshold.rise_trials`), that length keeps
/// the preset's fraction of the trials: round(preset length × trials / preset trials).
/// With the default preset the noise then reaches zero, and the threshold its final
/// value, at the last trial; a length the file sets is taken as it is.
/// @throws BadInput naming the full JSON path of the first unknown key, ill-typed or
///         out-of-bounds value.
learning::LearnerConfig applyLearnerConfigJson(learning::LearnerConfig preset,
                                               const nlohmann::json& overrides);

/// A configuration file's JSON {"preset": NAME, ...overrides}; `where` names it in messages.
/// @throws BadInput naming the key at fault.
learning::LearnerConfig resolveLearnerConfigJson(nlohmann::json j, const std::string& where);

/// `--config NAME|FILE`: a preset name, or a JSON file {"preset": NAME, ...overrides}.
/// @throws BadInput for an unknown name, unreadable file or bad JSON.
learning::LearnerConfig resolveLearnerConfig(const std::string& nameOrFile);

}  // namespace causact
