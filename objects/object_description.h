// A printable list of an object's documented parameters (for the CLI's JSON).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "objects/object_event.h"

namespace causact {

/// One documented parameter of an object.
struct ObjectParameter {
  std::string key;   ///< snake_case name, e.g. "stiffness"
  double value;      ///< value in `unit`
  std::string unit;  ///< SI unit, e.g. "N·m/rad"; "" if dimensionless
};

/// An object's name, afforded event and parameters, as a CLI prints them.
struct ObjectDescription {
  std::string name;                      ///< "cylinder", "lever", "door", "plates"
  std::optional<ObjectEvent> event;      ///< afforded event, nullopt for the cylinder
  std::vector<ObjectParameter> parameters;
};

}  // namespace causact
