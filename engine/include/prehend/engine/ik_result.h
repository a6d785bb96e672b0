#pragma once

#include <string>

namespace prehend {

/// Why an IK solver stopped.
enum class IkStatus {
  Converged,       ///< within both tolerances
  IterationLimit,  ///< still improving when the iteration budget ran out
  Unreachable,     ///< the target is out of reach (too far, or no posture within the limits gets closer)
};

const char* to_string(IkStatus status);

struct IkResult {
  IkStatus status = IkStatus::IterationLimit;
  int iterations = 0;              ///< over all attempts
  int attempts = 0;                ///< starting postures tried
  double position_error = 0.0;     ///< at the returned posture (m)
  double orientation_error = 0.0;  ///< at the returned posture (rad)

  bool converged() const { return status == IkStatus::Converged; }
  /// "converged in 9 iterations (residual 0.012 mm, 0.004 deg)", "unreachable (residual 1.262 m, 3.1 deg)", ...
  std::string describe() const;
};

}  // namespace prehend
