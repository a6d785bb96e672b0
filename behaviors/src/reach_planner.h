#pragma once
// Planning a reach: which hand pose on the part, with which trunk lean and
// thumb placement, along which way (internal to behaviors/).

#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "prehend/behaviors/behavior.h"
#include "prehend/behaviors/grasp_frames.h"
#include "prehend/behaviors/grasp_types.h"

namespace prehend::detail {

struct ReachPlan {
  std::vector<Eigen::Isometry3d> path;  ///< empty: no plan; else via point (maybe), pre-grasp, grasp pose
  GraspTarget target;
  double lean = 0.0;   ///< trunk flexion (deg), split between vl1 and vt6
  double lift = 0.0;   ///< m the via point is raised above the pre-grasp pose
  int thumb_variant = 0;
  double opening = 0.0;  ///< how far the pre-shape is opened towards the wide posture (0..1)
  std::string failure;  ///< why there is no plan

  bool found() const { return !path.empty(); }
  std::string describe() const;
};

ReachPlan plan_reach(BehaviorContext& ctx, const Hand& hand, const SceneObject& object, const GraspPart& part,
                     const GraspType& type, double approach_distance);

}  // namespace prehend::detail
