#include "prehend/behaviors/outcome.h"

namespace prehend {

const char* to_string(OutcomeKind kind) {
  switch (kind) {
    case OutcomeKind::Success: return "success";
    case OutcomeKind::CannotReach: return "cannot reach";
    case OutcomeKind::Collides: return "collides";
    case OutcomeKind::ClosedOnNothing: return "closed on nothing";
    case OutcomeKind::CannotHold: return "cannot hold";
    case OutcomeKind::ObjectNotHeld: return "object not held";
    case OutcomeKind::Stopped: return "stopped";
  }
  return "?";
}

std::string Outcome::describe() const {
  std::string s = to_string(kind);
  if (!reason.empty()) s += ": " + reason;
  return s;
}

}  // namespace prehend
