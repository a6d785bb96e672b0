// Box face choice (paper 001 §4.3, "Block Reference"): the 24 block frames,
// the paper's two heuristics plus "not from below", and the [MaG91] ordering.

#include "prehend/behaviors/box_faces.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace prehend {
namespace {

// A face's outward normal in the box's frame.
Eigen::Vector3d face_normal(int face) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  n[face / 2] = face % 2 == 0 ? 1.0 : -1.0;
  return n;
}

// The eyes relative to the skullbase joint, in the head's frame (m): a little
// above it and in front (sagittal plane).
const Eigen::Vector3d kEyeFromSkullbase(0.0, 0.07, 0.09);

}  // namespace

const char* box_face_name(int face) {
  static constexpr const char* kNames[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  return face >= 0 && face < 6 ? kNames[face] : "?";
}

Eigen::Matrix3d pinch_from_block_frame() {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d::UnitX();
  r.col(1) = Eigen::Vector3d::UnitZ();
  r.col(2) = -Eigen::Vector3d::UnitY();
  return r;
}

std::string BoxGraspFrame::describe() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "goal face %s, thumb on %s (%s), width %.0f mm, cost %.2f", box_face_name(goal_face),
                box_face_name(thumb_face), thumb_visible ? "visible" : "hidden", width * 1000.0, cost);
  std::string d = buf;
  if (palm_outward) d += ", palm outward";
  if (from_below) d += ", from below";
  return d;
}

Eigen::Vector3d eye_position(const Body& body, const BodyState& state) {
  return state.world_from_joint[body.joint("skullbase")] * kEyeFromSkullbase;
}

BoxViewpoint box_viewpoint(const Body& body, const BodyState& state, char side, const Eigen::Isometry3d& world_from_hand) {
  BoxViewpoint v;
  v.eye = eye_position(body, state);
  v.world_from_body = state.world_from_body;
  v.side = side;
  v.world_from_hand = world_from_hand;
  return v;
}

std::vector<BoxGraspFrame> box_grasp_frames(const Primitive& box, const Eigen::Isometry3d& world_from_box,
                                            const BoxViewpoint& who, bool keep_eliminated) {
  if (box.kind != PrimitiveKind::Box) throw std::invalid_argument("box_grasp_frames: the primitive is not a box");
  const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  // The body's exterior side for this hand: its right (-X) for the right hand.
  const Eigen::Vector3d outward =
      who.world_from_body.linear() * Eigen::Vector3d(who.side == 'l' ? 1.0 : -1.0, 0.0, 0.0);
  const Eigen::Vector3d centre = world_from_box.translation();
  const Eigen::Matrix3d& world_from_box_r = world_from_box.linear();
  const Eigen::Quaterniond hand_now(who.world_from_hand.linear());

  std::vector<BoxGraspFrame> frames;
  frames.reserve(24);
  for (int goal = 0; goal < 6; ++goal) {
    const int goal_axis = goal / 2;
    const Eigen::Vector3d z = face_normal(goal);
    for (int thumb = 0; thumb < 6; ++thumb) {
      const int contact_axis = thumb / 2;
      if (contact_axis == goal_axis) continue;
      // x runs from the thumb's face into the box towards the index's face.
      const Eigen::Vector3d x = -face_normal(thumb);
      const Eigen::Vector3d y = z.cross(x);
      const int length_axis = 3 - goal_axis - contact_axis;
      BoxGraspFrame f;
      f.goal_face = goal;
      f.thumb_face = thumb;
      f.width = 2.0 * box.half_extents[contact_axis];
      f.length = 2.0 * box.half_extents[length_axis];
      f.depth = 2.0 * box.half_extents[goal_axis];
      Eigen::Matrix3d box_from_frame;
      box_from_frame << x, y, z;
      f.world_from_frame.linear() = world_from_box_r * box_from_frame;
      f.world_from_frame.translation() = centre;

      const Eigen::Vector3d world_z = f.world_from_frame.linear().col(2);
      // Heuristic 1: the thumb on a face the eyes see (its outward normal
      // towards the eye from the face's centre).
      const Eigen::Vector3d thumb_normal = world_from_box_r * face_normal(thumb);
      const Eigen::Vector3d thumb_centre = centre + box.half_extents[contact_axis] * thumb_normal;
      f.thumb_visible = thumb_normal.dot(who.eye - thumb_centre) > 0.0;
      // Heuristic 2: the palm faces -z (from the palm into the box); towards
      // the body's exterior side it is a very unnatural posture.
      const Eigen::Vector3d palm_faces = -world_z;
      f.palm_outward = palm_faces.dot(outward) > kPalmOutwardCos;
      // The box rests on something: the palm cannot come up from under it.
      f.from_below = palm_faces.dot(up) > kPalmFromBelowCos;

      // [MaG91]: weighted translation and rotation from the hand's current
      // reference pose.
      const Eigen::Vector3d goal_centre = centre + box.half_extents[goal_axis] * world_z;
      const double translation = (goal_centre - who.world_from_hand.translation()).norm();
      const double rotation = hand_now.angularDistance(Eigen::Quaterniond(f.world_from_frame.linear()));
      f.cost = kBoxTranslationWeight * translation + kBoxRotationWeight * rotation;
      frames.push_back(f);
    }
  }

  // Survivors first, each group by cost; ties by the face numbers, so the
  // order never depends on the sort's whims.
  std::stable_sort(frames.begin(), frames.end(), [](const BoxGraspFrame& a, const BoxGraspFrame& b) {
    if (a.eliminated() != b.eliminated()) return !a.eliminated();
    if (a.cost != b.cost) return a.cost < b.cost;
    if (a.goal_face != b.goal_face) return a.goal_face < b.goal_face;
    return a.thumb_face < b.thumb_face;
  });
  if (!keep_eliminated)
    frames.erase(std::find_if(frames.begin(), frames.end(), [](const BoxGraspFrame& f) { return f.eliminated(); }),
                 frames.end());
  return frames;
}

}  // namespace prehend
