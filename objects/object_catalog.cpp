#include "objects/object_catalog.h"

#include <stdexcept>

#include "objects/cylinder.h"
#include "objects/door.h"
#include "objects/lever.h"
#include "objects/squash_plates.h"

namespace causact {
namespace {

[[noreturn]] void throwUnknown(const std::string& name) {
  std::string valid;
  for (const std::string& n : objectNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown object '" + name + "' (valid: " + valid + ")");
}

}  // namespace

std::vector<std::string> objectNames() { return {"cylinder", "lever", "door", "plates"}; }

std::unique_ptr<SceneObject> makeObject(const std::string& name) {
  if (name == "cylinder") return std::make_unique<Cylinder>();
  if (name == "lever") return std::make_unique<Lever>();
  if (name == "door") return std::make_unique<Door>();
  if (name == "plates") return std::make_unique<SquashPlates>();
  throwUnknown(name);
}

ObjectDescription describeObject(const std::string& name) {
  if (name == "cylinder") return Cylinder().describe();
  if (name == "lever") return Lever().describe();
  if (name == "door") return Door().describe();
  if (name == "plates") return SquashPlates().describe();
  throwUnknown(name);
}

}  // namespace causact
