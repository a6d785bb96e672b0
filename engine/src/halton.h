#pragma once
// Deterministic low-discrepancy numbers for solver restarts (internal).

namespace prehend::detail {

/// Element `index` of the Halton sequence in `base`, in [0, 1).
inline double halton(int index, int base) {
  double f = 1.0, r = 0.0;
  for (int i = index; i > 0; i /= base) {
    f /= base;
    r += f * (i % base);
  }
  return r;
}

/// The first primes, one Halton base per DOF of a chain.
inline constexpr int kHaltonBases[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};

/// Start value of restart `attempt` for a DOF with range [lo, hi]: the
/// central 80% of the range, covered by the Halton sequence of its base.
inline double restart_value(int attempt, int dof_index, double lo, double hi) {
  return lo + (0.1 + 0.8 * halton(attempt, kHaltonBases[dof_index])) * (hi - lo);
}

}  // namespace prehend::detail
