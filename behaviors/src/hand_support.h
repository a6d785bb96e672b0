#pragma once
// Small helpers the behaviours share (internal).

#include <numbers>
#include <vector>

#include "prehend/behaviors/behavior.h"

namespace prehend::detail {

constexpr double kDeg = std::numbers::pi / 180.0;

/// All finger DOFs of a hand, thumb first, in chain order.
inline std::vector<DofId> finger_dofs(const Hand& hand) {
  std::vector<DofId> dofs;
  for (const Chain* f : hand.fingers)
    for (DofId d : f->dofs) dofs.push_back(d);
  return dofs;
}

/// A per-finger posture table (degrees) as radians in finger_dofs() order.
inline std::vector<double> posture(const std::array<std::vector<double>, 5>& table) {
  std::vector<double> out;
  for (const auto& finger : table)
    for (double deg : finger) out.push_back(deg * kDeg);
  return out;
}

/// The scene object an id names, or null.
inline const SceneObject* scene_object(const BehaviorContext& ctx, ObjectId id) {
  return id >= 0 && id < static_cast<int>(ctx.scene.objects.size()) ? &ctx.scene.objects[id] : nullptr;
}

}  // namespace prehend::detail
