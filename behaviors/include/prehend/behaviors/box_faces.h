#pragma once
// Which faces of a box the hand takes it by (paper 001 §4.3, "Block
// Reference"). A block is held in pad opposition: the palm faces the GOAL
// face and the thumb and index press on two opposed CONTACT faces. The
// block's reference frame has z leaving the box through the goal face
// (towards the palm), x across the contact faces from the thumb's face to the
// index's (as the pinch reference of the hand: thumb tip to index tip) and
// y = z × x; it sits at the box's centre. Of the 24 frames (6 goal faces × 2
// contact axes × 2 faces for the thumb) the paper keeps those with the thumb
// on a face the eyes see and drops those with the palm towards the body's
// exterior side; we also drop the palm coming up from under the box (it
// rests on something). The rest are ordered by a weighted sum of the
// translation and rotation between the hand's current reference pose and the
// frame ([MaG91]). See docs/box-faces.md.

#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "prehend/engine/kinematics.h"
#include "prehend/engine/shape.h"

namespace prehend {

/// Faces of a box in its own frame: 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z.
enum BoxFace : int { kBoxPlusX = 0, kBoxMinusX, kBoxPlusY, kBoxMinusY, kBoxPlusZ, kBoxMinusZ };
/// "+x", "-y", ...
const char* box_face_name(int face);

/// Who grasps, seen from where.
struct BoxViewpoint {
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();                      ///< world (m)
  Eigen::Isometry3d world_from_body = Eigen::Isometry3d::Identity();  ///< facing its +Z, +Y up, +X its left
  char side = 'r';                                                    ///< the grasping hand
  /// The hand's reference frame now, in the block frame's convention: x from
  /// the thumb tip to the index tip, z out of the back of the hand (against
  /// the direction the palm faces), y = z × x.
  Eigen::Isometry3d world_from_hand = Eigen::Isometry3d::Identity();
};

/// The eyes: skullbase + (0, 0.07, 0.09) m in the head's frame (which at rest
/// is the body's orientation, and follows the head when the trunk leans).
Eigen::Vector3d eye_position(const Body& body, const BodyState& state);
/// The viewpoint of `side`'s hand of a posed body whose hand reference frame
/// is `world_from_hand` (block-frame convention, as in BoxViewpoint).
BoxViewpoint box_viewpoint(const Body& body, const BodyState& state, char side, const Eigen::Isometry3d& world_from_hand);

/// The block frame's axes in the pinch reference frame of grasp_frames.h
/// (x thumb tip to index tip, y the approach, z = x × y): x is shared, the
/// block frame's y is the pinch's z and its z the pinch's -y (the palm comes
/// onto the goal face). world_from_pinch = world_from_frame * this^T.
Eigen::Matrix3d pinch_from_block_frame();

struct BoxGraspFrame {
  Eigen::Isometry3d world_from_frame = Eigen::Isometry3d::Identity();  ///< at the box's centre
  int goal_face = 0;   ///< the face z leaves through, the palm against it (box frame numbering)
  int thumb_face = 0;  ///< the contact face the thumb is on (the frame's -x side); the index's is the opposite one
  double width = 0.0;   ///< m between the contact faces (the box's extent along x)
  double length = 0.0;  ///< m the contact faces extend along y
  double depth = 0.0;   ///< m from the goal face to the opposite face (along z)
  /// kBoxTranslationWeight × the distance (m) from the hand reference's
  /// current position to the goal face's centre (every frame sits at the
  /// box's centre, so that alone would not tell them apart) +
  /// kBoxRotationWeight × the angle (rad) between the hand's current
  /// orientation and the frame's.
  double cost = 0.0;
  bool thumb_visible = false;  ///< heuristic 1: the eyes see the thumb's face
  bool palm_outward = false;   ///< heuristic 2: the palm faces the body's exterior side
  bool from_below = false;     ///< the palm would come up from under the box
  bool eliminated() const { return !thumb_visible || palm_outward || from_below; }
  /// "goal face -z, thumb on +y (visible), width 40 mm, cost 0.84"
  std::string describe() const;
};

/// Weights of the ordering cost: 1 rad of turning the hand weighs as much as
/// 0.2 m of moving it (a reach is a few tenths of a metre, the hand turns up
/// to about half a turn on the way).
inline constexpr double kBoxRotationWeight = 1.0;     // per rad
inline constexpr double kBoxTranslationWeight = 5.0;  // per m
/// Heuristic 2: the palm is outward when the direction it faces (-z of the
/// frame) is within 45° of the body's horizontal exterior direction (-X of
/// the body for the right hand, +X for the left).
inline constexpr double kPalmOutwardCos = 0.70710678118654752;
/// From below: the palm faces within 60° of straight up.
inline constexpr double kPalmFromBelowCos = 0.5;

/// The block frames of `box` (a Box primitive, placed at `world_from_box`)
/// for the hand of `who`: the survivors of the heuristics, cheapest first
/// (ties by goal face, then thumb face). With `keep_eliminated` all 24, the
/// survivors first as without it, then the eliminated ones, each part by cost.
/// Throws std::invalid_argument when `box` is not a box.
std::vector<BoxGraspFrame> box_grasp_frames(const Primitive& box, const Eigen::Isometry3d& world_from_box,
                                            const BoxViewpoint& who, bool keep_eliminated = false);

}  // namespace prehend
