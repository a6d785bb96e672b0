#pragma once
// Shared helpers for the tests: random poses within limits (fixed seeds).

#include <Eigen/Core>

#include <random>
#include <span>

#include "prehend/engine/body.h"

namespace prehend::test {

/// Sets the DOFs in `dofs` to uniform values within their limits, shrunk by
/// `margin` (rad) at both ends, then applies the body's couplings.
inline void randomize(const Body& body, std::span<const DofId> dofs, std::mt19937_64& rng, Eigen::VectorXd& q,
                      double margin = 0.0) {
  for (DofId d : dofs) {
    const double lo = body.dof_min(d) + margin, hi = body.dof_max(d) - margin;
    q[d] = lo < hi ? std::uniform_real_distribution<double>(lo, hi)(rng) : 0.5 * (lo + hi);
  }
  body.constrain(q);
}

constexpr double kDeg = 3.14159265358979323846 / 180.0;

}  // namespace prehend::test
