// The three developmental stages of the curriculum (paper §2.3: reach and touch, simple
// actions, causative actions), in the order they are trained.
#pragma once

#include <array>
#include <optional>
#include <string>

namespace causact::learning {

/// A developmental stage; each trains its own network from a richer reward.
enum class Stage { Reach, Simple, Causative };

/// Every stage, in curriculum order.
inline constexpr std::array<Stage, 3> kStages{Stage::Reach, Stage::Simple, Stage::Causative};

/// "reach", "simple", "causative".
const char* toString(Stage s);
/// Inverse of toString; nullopt for any other text.
std::optional<Stage> parseStage(const std::string& s);

/// Whether `s` reads only the reach network of the earlier stages (simple and causative do),
/// so that it can train side by side with another such stage.
inline bool readsOnlyTheReachNetwork(Stage s) { return s != Stage::Reach; }

}  // namespace causact::learning
