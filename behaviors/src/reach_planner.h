#pragma once
// Planning a reach: which hand pose on the part, with which trunk lean and
// thumb placement, along which way (internal to behaviors/).

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

#include "prehend/behaviors/behavior.h"
#include "prehend/behaviors/grasp_frames.h"
#include "prehend/behaviors/grasp_types.h"
#include "prehend/motor/joint_path.h"

namespace prehend::detail {

struct ReachPlan {
  std::vector<Eigen::Isometry3d> path;  ///< empty: no plan; else the pre-grasp and grasp poses
  /// The reach in joint space over `dofs` (the arm's, the trunk's, the
  /// fingers'), from the posture now; checked at every posture it passes.
  JointPath trajectory;
  std::vector<DofId> dofs;
  bool planned = false;  ///< the transport went round something (the motion planner), not straight
  GraspTarget target;
  double lean = 0.0;   ///< trunk flexion (deg), split between vl1 and vt6
  double twist = 0.0;  ///< trunk twist (deg, + to the left), split between vl1 and vt6
  int thumb_variant = 0;
  double opening = 0.0;  ///< how far the pre-shape is opened towards the wide posture (0..1)
  std::string failure;  ///< why there is no plan
  bool unreached = false;  ///< no plan because the arm reached no candidate pose at all

  bool found() const { return !path.empty(); }
  std::string describe() const;
};

/// Which trunk leans a plan may use: the spine's (and, for a part across
/// the body, turned towards it), then bending from the hips.
enum class TrunkUse { SpineAndTwist, HipHinge, All };

/// A trunk posture a reach plans with (deg): the lean, and the turn (+ to
/// the left).
struct TrunkLean {
  double lean = 0.0, twist = 0.0;
};

/// From posture `from` (the actor's now, or where a step would put it).
/// `only_trunk`: plan with that trunk lean and turn alone (the other hand's
/// reach, started in the same tick, chose them). `may_turn`: false for the
/// first reach of a two-handed take (turning towards one hand's side takes
/// the trunk from the other hand).
ReachPlan plan_reach(BehaviorContext& ctx, const BodyState& from, const Hand& hand, const SceneObject& object,
                     const GraspPart& part, const GraspType& type, double approach_distance,
                     std::optional<TrunkLean> only_trunk = std::nullopt, TrunkUse trunk = TrunkUse::All,
                     bool may_turn = true);

}  // namespace prehend::detail
