#include "prehend/engine/ik_result.h"

#include <cstdio>
#include <numbers>

namespace prehend {

const char* to_string(IkStatus status) {
  switch (status) {
    case IkStatus::Converged: return "converged";
    case IkStatus::IterationLimit: return "iteration limit";
    case IkStatus::Unreachable: return "unreachable";
  }
  return "?";
}

std::string IkResult::describe() const {
  char buf[160];
  if (status == IkStatus::Converged)
    std::snprintf(buf, sizeof buf, "converged in %d iterations (residual %.3f mm, %.3f deg)", iterations,
                  position_error * 1e3, orientation_error * (180.0 / std::numbers::pi));
  else
    std::snprintf(buf, sizeof buf, "%s after %d iterations in %d attempts (residual %.3f m, %.2f deg)",
                  to_string(status), iterations, attempts, position_error, orientation_error * (180.0 / std::numbers::pi));
  return buf;
}

}  // namespace prehend
