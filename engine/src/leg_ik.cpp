#include "prehend/engine/leg_ik.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "prehend/engine/error.h"

namespace prehend {

LegIk::LegIk(const Body& body, char side)
    : side_(side),
      hip_(body.joint(std::string(1, side) + "_hip")),
      knee_(body.joint(std::string(1, side) + "_knee")),
      ankle_(body.joint(std::string(1, side) + "_talocrural")),
      hip_flexion_(body.dof(std::string(1, side) + "_hip.flexion")),
      hip_abduction_(body.dof(std::string(1, side) + "_hip.abduction")),
      hip_rotation_(body.dof(std::string(1, side) + "_hip.rotation")),
      knee_flexion_(body.dof(std::string(1, side) + "_knee.flexion")),
      ankle_flexion_(body.dof(std::string(1, side) + "_talocrural.flexion")) {
  if (body.parent(knee_) != hip_ || body.parent(ankle_) != knee_ || body.parent(hip_) == kNoParent)
    throw InputError(std::string("the ") + side + " leg's hip, knee and ankle are not one chain below the pelvis");
  pelvis_ = body.parent(hip_);
  hip_in_pelvis_ = body.offset(hip_);
  thigh_ = body.offset(knee_).norm();
  shank_ = body.offset(ankle_).norm();
  flexion_range_ = {body.dof_min(hip_flexion_), body.dof_max(hip_flexion_)};
  abduction_range_ = {body.dof_min(hip_abduction_), body.dof_max(hip_abduction_)};
  knee_range_ = {body.dof_min(knee_flexion_), body.dof_max(knee_flexion_)};
  ankle_range_ = {body.dof_min(ankle_flexion_), body.dof_max(ankle_flexion_)};
}

double LegIk::solve(BodyState& state, const Eigen::Vector3d& world_ankle) const {
  const Eigen::Isometry3d& world_from_pelvis = state.world_from_joint[pelvis_];
  // The ankle from the hip centre, in the pelvis's frame, mirrored for the
  // left leg: its axes are the right's mirrored (anthropometry.cpp), so the
  // same angles move it the same way.
  Eigen::Vector3d p = world_from_pelvis.inverse() * world_ankle - hip_in_pelvis_;
  if (side_ == 'l') p.x() = -p.x();
  const double distance = p.norm();
  const double straight = thigh_ + shank_;
  double excess = 0.0;
  if (distance > straight) {
    excess = distance - straight;
    p *= straight / distance;
  }
  // Knee: |hip-ankle|^2 = thigh^2 + shank^2 + 2 thigh shank cos(knee).
  const double c = (p.squaredNorm() - thigh_ * thigh_ - shank_ * shank_) / (2.0 * thigh_ * shank_);
  const double knee = std::clamp(std::acos(std::clamp(c, -1.0, 1.0)), knee_range_.min, knee_range_.max);
  // The leg in the hip's frame before it turns: thigh down -Y, the shank
  // bent back by the knee (+X flexion turns -Y towards -Z).
  const Eigen::Vector3d leg(0.0, -thigh_ - shank_ * std::cos(knee), -shank_ * std::sin(knee));
  // Abduction (about -Z) takes the leg's -Y outwards to -X: p.x = leg.y sin(a).
  const double abduction = std::clamp(std::asin(std::clamp(p.x() / leg.y(), -1.0, 1.0)), abduction_range_.min, abduction_range_.max);
  // Flexion (about -X) then turns the leg in the sagittal plane onto p.
  const double y1 = leg.y() * std::cos(abduction), z1 = leg.z();
  double turn = std::atan2(p.z(), p.y()) - std::atan2(z1, y1);  // about +X
  if (turn > std::numbers::pi) turn -= 2.0 * std::numbers::pi;
  if (turn < -std::numbers::pi) turn += 2.0 * std::numbers::pi;
  const double flexion = std::clamp(-turn, flexion_range_.min, flexion_range_.max);
  // The sole level: the pelvis's pitch (the hip hinge) and the hip's and
  // knee's flexions summed about X, the ankle's (about -X) taking them out.
  const Eigen::Matrix3d pelvis_in_body = state.world_from_body.linear().transpose() * world_from_pelvis.linear();
  const double pelvis_pitch = std::atan2(pelvis_in_body(2, 1), pelvis_in_body(1, 1));
  const double ankle = std::clamp(pelvis_pitch - flexion + knee, ankle_range_.min, ankle_range_.max);

  Eigen::VectorXd& q = state.q;
  q[hip_flexion_] = flexion;
  q[hip_abduction_] = abduction;
  q[hip_rotation_] = 0.0;
  q[knee_flexion_] = knee;
  q[ankle_flexion_] = ankle;
  return excess;
}

}  // namespace prehend
