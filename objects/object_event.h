// Events the action-recognition module perceives (paper §2.3.3).
#pragma once

#include <optional>
#include <string>

namespace causact {

/// An independent event an articulated object can undergo.
enum class ObjectEvent { Bend, Open, Squash };

/// "bend", "open", "squash".
std::string toString(ObjectEvent e);
/// Parses "bend" / "open" / "squash"; nullopt otherwise.
std::optional<ObjectEvent> parseObjectEvent(const std::string& s);

}  // namespace causact
