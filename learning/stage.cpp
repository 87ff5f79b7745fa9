#include "learning/stage.h"

namespace causact::learning {

const char* toString(Stage s) {
  switch (s) {
    case Stage::Reach: return "reach";
    case Stage::Simple: return "simple";
    case Stage::Causative: return "causative";
  }
  return "?";
}

std::optional<Stage> parseStage(const std::string& s) {
  for (Stage stage : kStages)
    if (s == toString(stage)) return stage;
  return std::nullopt;
}

}  // namespace causact::learning
