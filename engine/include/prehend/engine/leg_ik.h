#pragma once
// Inverse kinematics for a leg: put its ankle on a point with the sole level,
// as a planted or swinging foot needs while the body above it moves (a step).
//
// Closed form: the knee's flexion from the hip-to-ankle distance (law of
// cosines), then the hip's abduction and flexion that point the leg at the
// ankle, with the hip's rotation at 0 (the foot keeps the body's heading);
// the ankle's flexion levels the sole. The hip's parent (the pelvis) may be
// tilted by the hip hinge: the solve is made in its frame.

#include <Eigen/Core>

#include "prehend/engine/body.h"
#include "prehend/engine/kinematics.h"

namespace prehend {

class LegIk {
 public:
  /// The leg of `side` ('r' or 'l'): joints "<side>_hip", "<side>_knee",
  /// "<side>_talocrural" (anthropometry.cpp). Throws InputError when the body
  /// lacks them.
  LegIk(const Body& body, char side);

  /// Sets the leg's DOFs in state.q so the ankle is at `world_ankle`, the
  /// sole level with the body's floor. The pelvis's transform must be up to
  /// date; the leg's own transforms are not updated. Returns how far the
  /// ankle stays from the target (m): 0 within the leg's reach, the excess
  /// when the target is farther than the straight leg.
  double solve(BodyState& state, const Eigen::Vector3d& world_ankle) const;

  /// Where the ankle is in `state` (its transforms up to date).
  Eigen::Vector3d ankle(const BodyState& state) const { return state.world_from_joint[ankle_].translation(); }
  /// Hip centre to ankle with the leg straight (m).
  double length() const { return thigh_ + shank_; }

 private:
  struct Limits {
    double min, max;
  };
  char side_;
  JointId pelvis_, hip_, knee_, ankle_;
  DofId hip_flexion_, hip_abduction_, hip_rotation_, knee_flexion_, ankle_flexion_;
  Eigen::Vector3d hip_in_pelvis_;
  double thigh_ = 0.0, shank_ = 0.0;
  Limits flexion_range_, abduction_range_, knee_range_, ankle_range_;
};

}  // namespace prehend
