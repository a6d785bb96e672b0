#pragma once
// How a behaviour ended (paper 002 §4.3 outcomes, extended with the grasp
// and carry failures a plan can meet). Every failure carries its reason.

#include <string>

namespace prehend {

enum class OutcomeKind {
  Success,
  CannotReach,      ///< the hand cannot get to the target (IK residual in the reason)
  Collides,         ///< the hand gets there but goes into the object or the scene
  ClosedOnNothing,  ///< the fingers closed without touching the object
  CannotHold,       ///< one hand cannot hold the object: too large or too heavy for it
  ObjectNotHeld,    ///< lift, move, place or release without a held object
  Stopped,          ///< halted by the plan (time limit, a failed sibling)
};

const char* to_string(OutcomeKind kind);

struct Outcome {
  OutcomeKind kind = OutcomeKind::Success;
  std::string reason;  ///< empty for a plain success

  bool ok() const { return kind == OutcomeKind::Success; }
  /// "success" or "cannot reach: residual 0.21 m".
  std::string describe() const;
};

}  // namespace prehend
