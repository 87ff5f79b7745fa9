// The model as data: what `causact describe` prints and every run saves.
#pragma once

#include <nlohmann/json.hpp>

#include "biomech/retina/camera.h"
#include "biomech/workspace.h"
#include "control/world.h"

namespace causact {

/// Arm, hand (taxels per region), objects with their events, eye and workspace.
nlohmann::json describeModel(const WorldParameters& world, const Camera& eye,
                             const TableWorkspace& workspace);

/// A human-readable summary of describeModel()'s content.
std::string formatModel(const nlohmann::json& model);

}  // namespace causact
