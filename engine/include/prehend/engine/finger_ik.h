#pragma once
// Finger inverse kinematics by cyclic coordinate descent (paper 002 §4.4): put
// a point of a finger (by default its tip) on a target point. Each sweep goes
// from the distal joint to the proximal one and turns every free DOF by the
// angle that brings the point closest to the target about that DOF's axis,
// within the joint limits; couplings (DIP = 2/3 PIP, abduction narrowing) are
// applied after every change, so the result is always a valid pose.

#include <Eigen/Core>

#include "prehend/engine/body.h"
#include "prehend/engine/ik_result.h"
#include "prehend/engine/kinematics.h"

namespace prehend {

struct FingerIkOptions {
  double tolerance = 5e-4;  ///< m
  int max_sweeps = 64;       ///< per attempt
  int max_attempts = 6;      ///< the given posture, mid-range, then fixed ones
};

/// Moves the DOFs of `chain` in state.q and updates the chain's world
/// transforms. `tip_point` is in the frame of the chain's last joint
/// (default: the chain's tip point). The rest of the body must be up to date.
IkResult solve_finger_ccd(const Body& body, const Chain& chain, BodyState& state, const Eigen::Vector3d& world_target,
                          const FingerIkOptions& options = {});
IkResult solve_finger_ccd(const Body& body, const Chain& chain, BodyState& state, const Eigen::Vector3d& world_target,
                          const Eigen::Vector3d& tip_point, const FingerIkOptions& options = {});

}  // namespace prehend
