// `causact train reach|simple`: developmental stages 1 and 2 (Algorithms 1–2).
#pragma once

#include <cstdint>
#include <string>

namespace causact {

/// What to train and where to write it.
struct TrainRequest {
  std::string stage;          ///< "reach" or "simple"
  std::string out;            ///< directory to create (must not hold files)
  std::string models;         ///< for "simple": directory holding the reach model
  std::string config = "default";  ///< "default", "smoke", or a JSON file (learner_config_json.h)
  std::string locations;      ///< locations CSV; built-in locations if empty
  std::uint64_t seed = 1;
};

/// Trains the stage and writes `out`/model.causact (self-contained: the reach
/// network it was given is included), `out`/learning_<stage>.csv,
/// `out`/locations.csv, `out`/config.json (the resolved learner configuration) and `out`/run.json (stage, seed, config, version,
/// trial and failure counts, wall time).
/// @throws BadInput for a bad request (nothing is written then).
void runTrain(const TrainRequest& request);

}  // namespace causact
