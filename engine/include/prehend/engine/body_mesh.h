#pragma once
// A generated, skinned triangle mesh of the virtual human, made from the
// body's own measurements (any stature, any hand), for rendering and export.
//
// Shape: an implicit surface, the smooth union (polynomial smooth minimum) of
// elliptical sweeps placed on the bind-pose skeleton: a torso lofted from
// the crotch to the shoulders (wider than deep, buttocks back, chest
// forward), trapezius, neck and head; each arm and each leg one sweep from
// the shoulder or hip (limbs are straight at the bind pose, so elbows and
// knees have no rings), with a deltoid, a calf muscle and a foot flat on the
// floor; palm (carpus, four metacarpals, hypothenar), thenar and thumb, and
// each finger one sweep whose joints are a little thicker than the shafts
// (knuckles), ending in a rounded tip. A limb blends into the trunk, and a
// finger into the palm, only near the joint it hangs from (its blend radius
// fades with the distance from that joint) and only with its parent part,
// so the arms do not web to the chest and fingers stay apart.
//
// Polygonisation: marching cubes without a case table. Each cube face with
// four sign changes is resolved by the sign of its bilinear saddle (the same
// answer for both cubes sharing it), the faces' segments close into loops
// that are triangulated, so the surface is closed, 2-manifold and oriented
// by construction; short edges are then collapsed under the link condition
// (no slivers, no flipped triangles). Normals are the field's gradient.
// The body is polygonised on one grid (body_cell) and each hand on a finer
// one (hand_cell): three closed surfaces. Each forearm is cut at a plane a
// centimetre before the wrist crease and capped there; the hand's piece of
// forearm (its cuff) carries on under it, 2 mm inside (deeper than the
// body's facets sag), and closes off a finger's breadth further back. So
// the skin changes from body to hand at a clean, planar ring, a 2 mm step
// like a wrist crease, and the two overlap only out of sight. Both are
// skinned by the same weights there, so they move together in every pose.
// With `join_wrists` the forearm and the cuff are instead cut where both
// fields are the same arm sweep and joined by a strip of triangles (on the
// hand's copies of the body's loop vertices, listed in `welds`): welding
// those pairs gives ONE closed 2-manifold with no seam at all.
//
// Skinning weights: every sweep belongs to a bone, or ramps through several
// along its axis (torso: pelvis, lumbar, thoracic; arm: shoulder, elbow,
// the twist helpers; finger: its three phalanges, over a band at each
// joint), and every smooth union blends the weights of its two operands by
// the same share it blends their distances, over a band that may be wider
// than the fillet. This is the scheme of paper 002 §3.2: STEP 1 (the link a
// vertex belongs to) is the sweep that makes its skin; STEP 3 (full
// influence inside an inner ellipsoid, none outside an outer one,
// interpolated between) is the band about each joint. A limb's weights count
// only where that limb is the surface, so no vertex is influenced across the
// midline or by another finger. At most four influences are kept.
//
// Forearm pronation ("<side>_radiocarpal.twist", about +-80 deg) would
// collapse a linearly blended forearm (the candy wrapper). Three twist
// helper bones per side, "<side>_forearm_twist_1..3" at 1/3, 2/3 and 3/3 of
// the forearm, turn with 1/3, 2/3 and all of the twist about the forearm
// axis but ignore wrist flexion and deviation; the forearm's skin ramps
// elbow -> helpers, the hand takes over at the wrist, so neighbouring
// influences differ by at most 27 deg of twist and every cross-section keeps
// more than 90 % of its area (at least cos(13 deg) of its radius).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <string>
#include <vector>

#include "prehend/engine/body.h"
#include "prehend/engine/kinematics.h"

namespace prehend {

/// A bone the skin follows: a body joint, or a twist helper that follows the
/// parent of `joint` turned by `twist_share` of the DOF `twist` about the
/// segment axis (spreads forearm pronation along the forearm so linear
/// blending does not collapse the wrist).
struct SkinBone {
  std::string name;    ///< H-Anim joint name, or "r_forearm_twist_1" ... "_3" (and l_)
  JointId joint = -1;  ///< the body joint it follows (for a twist helper: the wrist joint whose twist it shares)
  DofId twist = -1;    ///< -1: an ordinary bone
  double twist_share = 0.0;
  Eigen::Vector3d twist_axis = Eigen::Vector3d::Zero();  ///< in the parent joint's frame, unit
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();      ///< in the parent joint's frame (where the helper sits)
};

/// The part of the mesh made on one grid: a contiguous range of vertices and
/// of triangles (the surfaces partition both, in the order body, r_hand,
/// l_hand), a closed surface whose triangles index only its own vertices.
/// With join_wrists, a hand's range ends with its copies of the body's
/// wrist loop and its triangles with the wrist strip, and body and hands are
/// open there (closed once welded).
struct SkinSurface {
  std::string name;  ///< "body", "r_hand", "l_hand"
  unsigned first_vertex = 0, vertex_count = 0;
  unsigned first_triangle = 0, triangle_count = 0;
};

struct SkinnedMesh {
  /// Index = bone id used below. Bone j < body.joint_count() is joint j; the
  /// twist helpers follow.
  std::vector<SkinBone> bones;
  /// Bind pose: q = 0, world_from_body = identity (body frame, metres, Y up).
  std::vector<Eigen::Vector3f> positions, normals;
  std::vector<std::array<unsigned, 3>> triangles;  ///< counter-clockwise seen from outside
  std::vector<std::array<int, 4>> bone_ids;        ///< per vertex, up to 4 influences (unused: bone 0, weight 0)
  std::vector<std::array<float, 4>> weights;       ///< per vertex, >= 0, sum to 1, largest first
  /// Inverse of every bone's world transform at the bind pose (glTF's
  /// inverseBindMatrices): skinning matrix of bone b = bone_transforms(...)[b] * inverse_bind[b].
  std::vector<Eigen::Isometry3d> inverse_bind;
  /// "body", "r_hand", "l_hand", in that order.
  std::vector<SkinSurface> surfaces;
  /// join_wrists only: (body vertex, hand vertex) pairs at the wrists, the
  /// same point, normal and weights; identifying each pair closes the mesh.
  /// (Exporters that join identical vertices, such as assimp's glTF, weld them.)
  std::vector<std::array<unsigned, 2>> welds;
};

struct BodyMeshOptions {
  /// Grid cells of the body and of the hands (m), given for the reference
  /// 1.75 m body with 0.189 m x 0.0875 m hands. With `scale_with_body` they
  /// scale with the stature and with the hand (the smaller of its length and
  /// breadth ratios), so every body gets the same resolution, triangle count
  /// and finger separation; otherwise they are used as given.
  double body_cell = 0.010;
  double hand_cell = 0.0025;
  bool scale_with_body = true;
  /// Join each hand to its forearm with a strip (one closed surface once
  /// `welds` are applied) rather than overlapping them under a capped cut.
  bool join_wrists = false;
};

/// The skinned mesh of `body` (deterministic: the same body and options give
/// a byte-identical mesh). About 33k body and 14k triangles per hand at the
/// defaults, in about 0.4 s.
SkinnedMesh make_body_mesh(const Body& body, const BodyMeshOptions& options = {});

/// World transform of every bone for a posed body (forward kinematics up to date).
std::vector<Eigen::Isometry3d> bone_transforms(const Body& body, const SkinnedMesh& mesh, const BodyState& state);

/// Linear-blend skinning: the mesh posed as `state` (forward kinematics up to
/// date), in world coordinates. Resizes the outputs to the vertex count.
void pose_mesh(const Body& body, const SkinnedMesh& mesh, const BodyState& state,
               std::vector<Eigen::Vector3f>& positions, std::vector<Eigen::Vector3f>& normals);

}  // namespace prehend
