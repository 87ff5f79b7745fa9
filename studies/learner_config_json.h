// The learner's configuration as JSON: read a file over a named preset, write
// the resolved values beside every run.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "learning/learner_config.h"

namespace causact {

/// Every tunable value of the three stages (trials, network sizes, replay,
/// noise and threshold schedules, code levels, perturbation ranges), keyed as
/// in learner_config.h in snake_case.
nlohmann::json learnerConfigJson(const learning::LearnerConfig& config);

/// `preset` ("default" or "smoke") with the values of `overrides` applied.
/// Only keys that learnerConfigJson() writes are accepted.
/// @throws BadInput naming the first unknown key or ill-typed value.
learning::LearnerConfig applyLearnerConfigJson(learning::LearnerConfig preset,
                                               const nlohmann::json& overrides);

/// `--config NAME|FILE`: a preset name, or a JSON file {"preset": NAME, ...overrides}.
/// @throws BadInput for an unknown name, unreadable file or bad JSON.
learning::LearnerConfig resolveLearnerConfig(const std::string& nameOrFile);

}  // namespace causact
