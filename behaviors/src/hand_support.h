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

}  // namespace prehend::detail
