#pragma once
// Where the hand goes to grasp a part (paper 001 §4.3): the hand's reference
// frame (on the palm surface: palm normal, thumb direction) is put on the
// part's primitive, facing it from one of a few directions around the
// primitive's axis. Candidates come ordered by how natural they are for this
// hand (from the shoulder's side, palm towards the body's midline, from above
// for lying parts); the reach behaviour takes the first the arm can reach.

#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "prehend/behaviors/behavior.h"
#include "prehend/behaviors/grasp_types.h"

namespace prehend {

struct GraspTarget {
  Eigen::Isometry3d wrist_from_tool;   ///< the hand's reference frame on the wrist segment
  Eigen::Isometry3d world_from_tool;   ///< where it goes
  Eigen::Vector3d approach;            ///< unit, world: the direction the palm moves in
  double cost = 0.0;                   ///< how unnatural (rad-like units); candidates come sorted by it

  // What the candidate is, for describe(): kept as numbers, since thousands
  // of candidates are made and few are ever shown.
  bool pinch = false;
  Eigen::Vector3d across = Eigen::Vector3d::Zero();  ///< pinch: thumb-to-index direction
  double along = 0.0;                                ///< place along the part's axis, fraction of its half length
  double tilt = 0.0;                                 ///< wrap: thumb tilt about the palm normal (deg)
  bool thumb_along_axis = true;                      ///< wrap: thumb along (or against) the axis
  double standoff = 0.0;  ///< m the palm was moved back along the approach (world_from_tool includes it)

  /// "palm facing (0.82, 0.00, 0.57) at +45% of the half length, thumb along the axis, tilted +10 deg"
  std::string describe() const;
};

/// The hand's reference frame on its wrist segment: the palm surface point
/// under the palm sensor, axes as the wrist's (at rest: fingers -Y, palm +X
/// for the right hand and -X for the left, thumb +Z).
Eigen::Isometry3d palm_frame(const Body& body, char side);
/// The way the palm faces, in the wrist's frame: +X for the right hand, -X for the left.
inline Eigen::Vector3d palm_normal(char side) { return Eigen::Vector3d(side == 'l' ? -1.0 : 1.0, 0.0, 0.0); }

/// Whether a part standing or lying on a support is lower than the hand's
/// fingertips are thick (a coin, a key, a card): it is pinched by its edges
/// from above.
bool lower_than_fingertips(const Body& body, char side, const SceneObject& object, const GraspPart& part);
/// Whether the closing fingertips of `type` slide along the support onto
/// the part: a pad grasp (a pinch, a precision disk) of a part lower than
/// two fingertips are thick (a coin, a card, a jar lid): the fingertips
/// come down beside it onto the table and draw in along it.
bool fingertips_slide(const Body& body, char side, const SceneObject& object, const GraspPart& part, const GraspType& type);

/// Candidate grasp poses for a part, most natural first.
std::vector<GraspTarget> grasp_candidates(const Body& body, const BodyState& state, char side,
                                          const SceneObject& object, const GraspPart& part, const GraspType& type);

}  // namespace prehend
