#include "objects/object_event.h"

namespace causact {

std::string toString(ObjectEvent e) {
  switch (e) {
    case ObjectEvent::Bend:
      return "bend";
    case ObjectEvent::Open:
      return "open";
    case ObjectEvent::Squash:
      return "squash";
  }
  return "unknown";
}

std::optional<ObjectEvent> parseObjectEvent(const std::string& s) {
  if (s == "bend") return ObjectEvent::Bend;
  if (s == "open") return ObjectEvent::Open;
  if (s == "squash") return ObjectEvent::Squash;
  return std::nullopt;
}

}  // namespace causact
