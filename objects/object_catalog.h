// The catalog of target objects, by command-line name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "objects/object_description.h"
#include "objects/scene_object.h"

namespace causact {

/// The valid object names: {"cylinder", "lever", "door", "plates"}.
std::vector<std::string> objectNames();

/// A new object with default parameters, not yet added to a system.
/// @throws std::invalid_argument naming the unknown object and the valid names.
std::unique_ptr<SceneObject> makeObject(const std::string& name);

/// The documented parameters of the default object called `name`.
/// @throws std::invalid_argument as makeObject.
ObjectDescription describeObject(const std::string& name);

}  // namespace causact
