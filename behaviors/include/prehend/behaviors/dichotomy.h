#pragma once
// The dichotomy search of paper 001 §4.3 (and §2, after [MaT88]): when the
// hand's grasp posture at the centre of a part meets the part, the nearest
// place where it does not, found by halving an interval.

#include <optional>

namespace prehend {

/// The smallest offset in [near, far] where `clear(offset)` holds, to within
/// `tolerance`, assuming `clear` is false up to some offset and true beyond
/// (blocked at the centre, clear farther out). Returns `near` when it is clear
/// already, nullopt when even `far` is not. Evaluates `clear` at most
/// 2 + log2((far - near) / tolerance) times.
template <typename Clear>
std::optional<double> nearest_clear_offset(Clear&& clear, double near, double far, double tolerance) {
  if (clear(near)) return near;
  if (!clear(far)) return std::nullopt;
  double blocked = near, free = far;  // invariant: blocked is not clear, free is
  while (free - blocked > tolerance) {
    const double mid = 0.5 * (blocked + free);
    (clear(mid) ? free : blocked) = mid;
  }
  return free;
}

}  // namespace prehend
