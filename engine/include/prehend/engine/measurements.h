#pragma once

namespace prehend {

/// The few measurements a virtual human is built from (m). A zero hand
/// measurement means "derive it from the stature" (anthropometry.h).
struct Measurements {
  double stature = 1.75;      ///< standing height, floor to top of head
  double hand_length = 0.0;   ///< wrist crease to the tip of the middle finger
  double hand_breadth = 0.0;  ///< across the metacarpal heads (index to little)
};

}  // namespace prehend
