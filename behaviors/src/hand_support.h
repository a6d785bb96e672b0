#pragma once
// Small helpers the behaviours share (internal).

#include <algorithm>
#include <array>
#include <numbers>
#include <optional>
#include <span>
#include <vector>

#include "prehend/behaviors/behavior.h"
#include "prehend/behaviors/grasp_types.h"
#include "prehend/engine/anthropometry.h"
#include "prehend/motor/programs.h"

namespace prehend::detail {

constexpr double kDeg = std::numbers::pi / 180.0;

/// All finger DOFs of a hand, thumb first, in chain order.
inline std::vector<DofId> finger_dofs(const Hand& hand) {
  std::vector<DofId> dofs;
  for (const Chain* f : hand.fingers)
    for (DofId d : f->dofs) dofs.push_back(d);
  return dofs;
}

/// Where finger f's DOFs start in finger_dofs(hand) (f: 1 thumb .. 5 little).
inline std::size_t finger_first_dof(const Hand& hand, int f) {
  std::size_t first = 0;
  for (int g = 1; g < f; ++g) first += hand.fingers[g - 1]->dofs.size();
  return first;
}

/// Finger f's sensors, hand_sensors.h order: its three segments, then the tip.
inline std::array<SensorId, 4> finger_sensors(const Hand& hand, int f) {
  const SensorId first = hand.first_sensor + 4 * (f - 1);
  return {first, first + 1, first + 2, first + 3};
}

/// Per sensor of `sensors`: its finger (1 thumb ... 5 little) when it is one
/// of the hand's finger sensors, else -1 (the palm; SegmentCheck::point_groups).
inline std::vector<int> sensor_fingers(const Hand& hand, std::span<const SensorId> sensors) {
  std::vector<int> fingers;
  for (SensorId id : sensors) {
    const SensorId k = id - hand.first_sensor;
    fingers.push_back(k >= 0 && k < 20 ? 1 + k / 4 : -1);
  }
  return fingers;
}

/// The palm's sensor (the hand's last).
inline SensorId palm_sensor(const Hand& hand) { return hand.first_sensor + 20; }
/// Whether a sensor is one of the hand's 21 (hand_sensors.h).
inline bool is_hand_sensor(const Hand& hand, SensorId sensor) {
  return sensor >= hand.first_sensor && sensor <= palm_sensor(hand);
}

/// Whether posture q bends the trunk from the hips (the hip hinge).
inline bool hinge_bent(const Body& body, const Eigen::VectorXd& q) {
  const std::optional<DofId> hinge = body.find_dof("humanoid_root.flexion");
  return hinge && q[*hinge] != 0.0;
}

/// The spine's twist DOFs, vl1's and vt6's (+ turns the trunk to the left).
inline std::array<DofId, 2> trunk_twist_dofs(const Body& body) { return {body.dof("vl1.twist"), body.dof("vt6.twist")}; }

/// A twist of the trunk by `twist` degrees on trunk_twist_dofs, shared as
/// their ranges are (vl1 ±15, vt6 ±30): a third and two thirds.
inline std::array<double, 2> twist_shares(double twist) { return {twist / 3.0 * kDeg, 2.0 * twist / 3.0 * kDeg}; }

/// The trunk's DOFs a path from posture q moves: the spine's flexion, the
/// hip hinge only when q has it bent (a path back moves it), and the
/// spine's twist when q has it twisted. The hinge moves the whole body
/// above the hips, so a check of a path over it poses all of it: paths
/// leave it out unless they move it.
inline std::vector<DofId> trunk_dofs_moved_from(const Body& body, const Eigen::VectorXd& q) {
  std::vector<DofId> dofs = trunk_flexion_dofs(body, hinge_bent(body, q));
  const std::array<DofId, 2> twist = trunk_twist_dofs(body);
  if (q[twist[0]] != 0.0 || q[twist[1]] != 0.0) dofs.insert(dofs.end(), twist.begin(), twist.end());
  return dofs;
}

/// A forward lean of `lean` degrees on trunk_flexion_dofs: the spine takes
/// the first 80 (half at each joint, each within its range: vt6 stops at
/// 35), the hip hinge the rest, as people bend over a low table with the
/// spine first and then from the hips. Values added to the state's.
inline constexpr double kSpineLean = 80.0;  // deg: the most a lean asks of the spine (vl1 and vt6 each half)
inline std::vector<double> lean_shares(const std::vector<DofId>& trunk, double lean) {
  std::vector<double> shares(trunk.size(), 0.0);
  shares[0] = shares[1] = 0.5 * std::min(lean, kSpineLean) * kDeg;
  if (trunk.size() > 2) shares[2] = std::max(0.0, lean - kSpineLean) * kDeg;
  return shares;
}

/// Guards each finger of a move of all of `hand`'s finger DOFs (in
/// finger_dofs order): a finger whose next step would take one of its
/// segments deeper than the tolerance into anything waits where it is
/// (MoveJointsProgram::guard).
inline void guard_fingers(MoveJointsProgram& move, const Hand& hand) {
  for (int f = 1; f <= 5; ++f) {
    const std::array<SensorId, 4> sensors = finger_sensors(hand, f);
    std::vector<std::size_t> dofs(hand.fingers[f - 1]->dofs.size());
    for (std::size_t k = 0; k < dofs.size(); ++k) dofs[k] = finger_first_dof(hand, f) + k;
    move.guard(hand.fingers[f - 1]->joints.front(), std::vector<SensorId>(sensors.begin(), sensors.end()), dofs);
  }
}

/// What the hand touches of the object now, for the report and the grasp's
/// quality (grasp.cpp).
GraspRecord grasp_record(BehaviorContext& ctx, const Hand& hand, ObjectId object, const std::string& part,
                         const GraspType& type, bool bimanual);
/// Whether those contacts hold the object for this type.
bool holds(const GraspRecord& record, const GraspType& type, bool bimanual);
/// Why the actor cannot hold `part` of `object` (empty when it can): too
/// heavy to lift at all (the grasp choice pushes it, 30 kg and more), or,
/// with one hand, what the choice gives to both (wider than the hand
/// spans, 6 kg and more).
std::string cannot_hold(const Actor& actor, const SceneObject& object, const GraspPart& part, bool bimanual);
/// The palm's normal, out of the palm, from its frame (palm_frame) in the world.
inline Eigen::Vector3d palm_normal(const Eigen::Isometry3d& world_from_palm, char side) {
  return (side == 'l' ? -1.0 : 1.0) * world_from_palm.linear().col(0);
}
/// A palm whose normal points down more steeply than this (its cosine with
/// straight down) faces down: on a part from above.
inline constexpr double kFacingDown = 0.7;
/// Whether the hand's palm faces down now.
bool palm_faces_down(const BehaviorContext& ctx, char side);

/// Why the grasp of `record` would let the object slip (empty when it
/// holds, or is not checked: a fixed part or a support, the first hand of a
/// two-handed grasp); the check goes into record.holding (grasp_holding.h).
std::string would_slip(BehaviorContext& ctx, GraspRecord& record, ObjectId object, char side, bool bimanual);
/// Attaches the object to the hand and holds the fingers where they are.
void take_hold(BehaviorContext& ctx, Hand& hand, ObjectId object, const std::string& part, const GraspType& type);

}  // namespace prehend::detail
