// Box face choice (paper 001 §4.3, Block Reference): the 24 block frames,
// the heuristics (thumb on a visible face, palm not towards the body's
// exterior side, not from below) and the ordering by translation and rotation
// from the hand's current pose.

#include "prehend/behaviors/box_faces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <utility>

#include "prehend/behaviors/grasp_frames.h"
#include "prehend/engine/anthropometry.h"

namespace prehend {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitY();

// A human at the origin facing +Z (its left is +X), eyes at 1.63 m.
BoxViewpoint viewpoint(char side) {
  BoxViewpoint v;
  v.eye = Eigen::Vector3d(0.0, 1.63, 0.09);
  v.side = side;
  // The hand hanging by the thigh, palm towards the midline, thumb tip above
  // the index tip: x (thumb to index) down, z (back of the hand) outwards.
  const double s = side == 'l' ? 1.0 : -1.0;
  Eigen::Matrix3d r;
  r.col(0) = -kUp;
  r.col(2) = Eigen::Vector3d(s, 0, 0);
  r.col(1) = r.col(2).cross(r.col(0));
  v.world_from_hand.linear() = r;
  v.world_from_hand.translation() = Eigen::Vector3d(s * 0.2, 0.75, 0.05);
  return v;
}

Eigen::Isometry3d placed(const Eigen::Vector3d& at, const Eigen::Matrix3d& r = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = at;
  return t;
}

// An object that is one primitive, its only part "whole", placed at `pose`.
SceneObject one_part_object(const std::string& name, const Primitive& shape, const Eigen::Isometry3d& pose) {
  SceneObject object;
  object.name = name;
  object.shape = shape;
  object.world_from_object = pose;
  GraspPart part;
  part.name = "whole";
  part.primitive = shape;
  object.parts.push_back(part);
  return object;
}

Eigen::Vector3d face_normal(int face) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  n[face / 2] = face % 2 == 0 ? 1.0 : -1.0;
  return n;
}

struct BoxCase {
  const char* name;
  Eigen::Vector3d size;  // m
  Eigen::Isometry3d world_from_box;
  char side;
};

std::vector<BoxCase> cases() {
  const Eigen::Vector3d table_right(-0.2, 0.92, 0.35);
  const Eigen::Vector3d size(0.06, 0.04, 0.05);
  auto about = [](double deg, const Eigen::Vector3d& axis) {
    return Eigen::AngleAxisd(deg * kDeg, axis.normalized()).toRotationMatrix();
  };
  return {
      {"axis-aligned on the table in front of the right shoulder", size, placed(table_right), 'r'},
      {"turned 30 deg about the vertical", size, placed(table_right, about(30, kUp)), 'r'},
      {"turned 90 deg about the vertical", size, placed(table_right, about(90, kUp)), 'r'},
      {"tilted 20 deg about the body's left-right axis", size, placed(table_right, about(20, Eigen::Vector3d::UnitX())), 'r'},
      {"tilted 20 deg about a diagonal horizontal axis", size, placed(table_right, about(20, Eigen::Vector3d(1, 0, 1))),
       'r'},
      {"to the left of the body, left hand", size, placed(Eigen::Vector3d(0.2, 0.92, 0.35), about(-15, kUp)), 'l'},
      {"above eye height", size, placed(Eigen::Vector3d(-0.2, 1.85, 0.4), about(10, kUp)), 'r'},
  };
}

// Every case: the 24 frames exist, the survivors obey the heuristics, come
// sorted, and their frames are the block frames the paper defines.
TEST(BoxFaces, HeuristicsAndFramesInEveryOrientation) {
  for (const BoxCase& c : cases()) {
    SCOPED_TRACE(c.name);
    const Primitive box = Primitive::box(c.size);
    const BoxViewpoint who = viewpoint(c.side);
    const std::vector<BoxGraspFrame> all = box_grasp_frames(box, c.world_from_box, who, true);
    const std::vector<BoxGraspFrame> kept = box_grasp_frames(box, c.world_from_box, who);

    // 24 distinct hand poses: 6 goal faces x 4 thumb faces off the goal axis.
    ASSERT_EQ(all.size(), 24u);
    std::set<std::pair<int, int>> distinct;
    int visible = 0;
    for (const BoxGraspFrame& f : all) {
      EXPECT_NE(f.goal_face / 2, f.thumb_face / 2);
      distinct.insert({f.goal_face, f.thumb_face});
      visible += f.thumb_visible;
    }
    EXPECT_EQ(distinct.size(), 24u);
    // A generic view sees three faces: heuristic 1 alone leaves 12.
    EXPECT_EQ(visible, 12);

    ASSERT_FALSE(kept.empty());
    EXPECT_LE(kept.size(), 12u);
    // Without the eliminated ones, the same frames in the same order.
    ASSERT_LE(kept.size(), all.size());
    for (std::size_t i = 0; i < kept.size(); ++i) {
      EXPECT_EQ(kept[i].goal_face, all[i].goal_face);
      EXPECT_EQ(kept[i].thumb_face, all[i].thumb_face);
    }
    for (std::size_t i = kept.size(); i < all.size(); ++i) EXPECT_TRUE(all[i].eliminated());

    const Eigen::Vector3d outward(c.side == 'l' ? 1.0 : -1.0, 0, 0);
    const Eigen::Vector3d centre = c.world_from_box.translation();
    const Eigen::Matrix3d& world_from_box = c.world_from_box.linear();
    for (std::size_t i = 0; i < kept.size(); ++i) {
      const BoxGraspFrame& f = kept[i];
      SCOPED_TRACE(f.describe());
      const Eigen::Matrix3d r = f.world_from_frame.linear();
      const Eigen::Vector3d x = r.col(0), y = r.col(1), z = r.col(2);
      // Right-handed and orthonormal, y = z × x, at the box's centre.
      EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-12);
      EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
      EXPECT_LT((y - z.cross(x)).norm(), 1e-12);
      EXPECT_LT((f.world_from_frame.translation() - centre).norm(), 1e-12);
      // z leaves through the goal face, x points from the thumb's face into
      // the box.
      EXPECT_LT((z - world_from_box * face_normal(f.goal_face)).norm(), 1e-12);
      EXPECT_LT((x + world_from_box * face_normal(f.thumb_face)).norm(), 1e-12);
      // The contact width is the box's extent along x (its support both ways).
      const Eigen::Vector3d x_in_box = world_from_box.transpose() * x;
      EXPECT_NEAR(f.width, 2.0 * x_in_box.cwiseAbs().dot(0.5 * c.size), 1e-12);
      EXPECT_NEAR(f.depth, 2.0 * (world_from_box.transpose() * z).cwiseAbs().dot(0.5 * c.size), 1e-12);
      // Heuristic 1: the eye sees the thumb's face.
      const Eigen::Vector3d thumb_centre = centre - 0.5 * f.width * x;
      EXPECT_GT((-x).dot(who.eye - thumb_centre), 0.0);
      EXPECT_TRUE(f.thumb_visible);
      // Heuristic 2, and not from below: the palm faces -z.
      EXPECT_LE((-z).dot(outward), kPalmOutwardCos);
      EXPECT_LE((-z).dot(kUp), kPalmFromBelowCos);
      EXPECT_FALSE(f.palm_outward);
      EXPECT_FALSE(f.from_below);
      if (i > 0) {
        EXPECT_LE(kept[i - 1].cost, f.cost);
      }
    }
  }
}

// By hand, for a box square to the body in front of the right shoulder: the
// eyes see its top, front (-z) and medial (+x) faces; the palm may not face
// the body's right (goal +x) nor come from below (goal -y).
TEST(BoxFaces, SurvivorsOfAnAxisAlignedBox) {
  const Primitive box = Primitive::box(Eigen::Vector3d(0.06, 0.04, 0.05));
  std::set<std::pair<int, int>> got;
  for (const BoxGraspFrame& f : box_grasp_frames(box, placed(Eigen::Vector3d(-0.2, 0.92, 0.35)), viewpoint('r')))
    got.insert({f.goal_face, f.thumb_face});
  const std::set<std::pair<int, int>> expected{
      {kBoxPlusY, kBoxPlusX},  {kBoxPlusY, kBoxMinusZ},  // from above
      {kBoxMinusZ, kBoxPlusX}, {kBoxMinusZ, kBoxPlusY},  // palm on the near face
      {kBoxMinusX, kBoxPlusY}, {kBoxMinusX, kBoxMinusZ},  // palm on the outer face, towards the midline
      {kBoxPlusZ, kBoxPlusX},  {kBoxPlusZ, kBoxPlusY},   // palm on the far face
  };
  EXPECT_EQ(got, expected);

  // The left hand on the mirror image: +x and -x swap.
  std::set<std::pair<int, int>> left;
  for (const BoxGraspFrame& f : box_grasp_frames(box, placed(Eigen::Vector3d(0.2, 0.92, 0.35)), viewpoint('l')))
    left.insert({f.goal_face, f.thumb_face});
  auto mirror = [](int face) { return face / 2 == 0 ? 1 - face : face; };
  std::set<std::pair<int, int>> mirrored;
  for (const auto& [goal, thumb] : expected) mirrored.insert({mirror(goal), mirror(thumb)});
  EXPECT_EQ(left, mirrored);
}

// A hand held 10 cm above a flat box, thumb tip nearer the body than the
// index tip, palm down: no turning and the shortest way, so the top is the
// goal face, the thumb on the near (-z) face.
TEST(BoxFaces, HandAboveAFlatBoxTakesItFromTheTop) {
  const Primitive box = Primitive::box(Eigen::Vector3d(0.10, 0.02, 0.06));
  const Eigen::Vector3d centre(-0.2, 0.91, 0.35);
  BoxViewpoint who = viewpoint('r');
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d::UnitZ();  // thumb to index: away from the body
  r.col(2) = kUp;                       // the back of the hand up
  r.col(1) = r.col(2).cross(r.col(0));
  who.world_from_hand = placed(centre + Eigen::Vector3d(0, 0.10, 0), r);
  const std::vector<BoxGraspFrame> frames = box_grasp_frames(box, placed(centre), who);
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(frames[0].goal_face, kBoxPlusY);
  EXPECT_EQ(frames[0].thumb_face, kBoxMinusZ);
  EXPECT_NEAR(frames[0].cost, kBoxTranslationWeight * 0.09, 1e-9);  // from 10 cm above the centre to the top face
  EXPECT_NEAR(frames[0].width, 0.06, 1e-12);
  EXPECT_EQ(frames[0].describe(), "goal face +y, thumb on -z (visible), width 60 mm, cost 0.45");
  // The other thumb face from the top, turned a quarter turn about the
  // vertical, comes next.
  ASSERT_GE(frames.size(), 2u);
  EXPECT_EQ(frames[1].goal_face, kBoxPlusY);
  EXPECT_EQ(frames[1].thumb_face, kBoxPlusX);
  EXPECT_NEAR(frames[1].cost, kBoxTranslationWeight * 0.09 + kBoxRotationWeight * 90 * kDeg, 1e-9);
}

TEST(BoxFaces, DescribesEliminatedFramesAndRejectsOtherPrimitives) {
  const Primitive box = Primitive::box(Eigen::Vector3d(0.06, 0.04, 0.05));
  const std::vector<BoxGraspFrame> all =
      box_grasp_frames(box, placed(Eigen::Vector3d(-0.2, 0.92, 0.35)), viewpoint('r'), true);
  const auto below = std::find_if(all.begin(), all.end(), [](const BoxGraspFrame& f) {
    return f.goal_face == kBoxMinusY && f.thumb_face == kBoxMinusX;
  });
  ASSERT_NE(below, all.end());
  EXPECT_EQ(below->describe().substr(0, 50), "goal face -y, thumb on -x (hidden), width 60 mm, c");
  EXPECT_NE(below->describe().find(", from below"), std::string::npos);
  const auto outward = std::find_if(all.begin(), all.end(), [](const BoxGraspFrame& f) { return f.goal_face == kBoxPlusX; });
  ASSERT_NE(outward, all.end());
  EXPECT_TRUE(outward->palm_outward);
  EXPECT_NE(outward->describe().find(", palm outward"), std::string::npos);
  EXPECT_THROW(box_grasp_frames(Primitive::sphere(0.03), Eigen::Isometry3d::Identity(), viewpoint('r')),
               std::invalid_argument);
}

// With a body: the eyes sit above and in front of the skullbase, and a box
// pinch's candidates are the survivors' frames, most natural first.
TEST(BoxFaces, PinchCandidatesOfABoxFollowItsFrames) {
  const Body body = make_body();
  BodyState state(body);
  forward_kinematics(body, state);
  const Eigen::Vector3d eye = eye_position(body, state);
  const Eigen::Vector3d skullbase = state.world_from_joint[body.joint("skullbase")].translation();
  EXPECT_LT((eye - skullbase - Eigen::Vector3d(0, 0.07, 0.09)).norm(), 1e-12);

  const SceneObject object = one_part_object("block", Primitive::box(Eigen::Vector3d(0.04, 0.03, 0.05)),
                                             placed(Eigen::Vector3d(-0.2, 0.92, 0.35),
                                                    Eigen::AngleAxisd(30 * kDeg, kUp).toRotationMatrix()));
  const GraspPart& part = object.parts.front();
  const GraspType& pinch = find_grasp_type("pinch");
  const std::vector<GraspTarget> targets = grasp_candidates(body, state, 'r', object, part, pinch);
  ASSERT_FALSE(targets.empty());

  // The block frames for this hand as it is now.
  Eigen::Isometry3d world_from_hand = state.world_from_joint[body.chain("r_arm").tip] * targets[0].wrist_from_tool;
  world_from_hand.linear() = world_from_hand.linear() * pinch_from_block_frame();
  const std::vector<BoxGraspFrame> frames =
      box_grasp_frames(part.primitive, object.world_from_object, box_viewpoint(body, state, 'r', world_from_hand));
  ASSERT_FALSE(frames.empty());

  // The first target is the cheapest frame as it is: across its contact
  // faces, the palm coming onto its goal face.
  const Eigen::Matrix3d first = frames[0].world_from_frame.linear();
  EXPECT_TRUE(targets[0].pinch);
  EXPECT_NEAR(targets[0].cost, frames[0].cost, 1e-12);
  EXPECT_LT((targets[0].across - first.col(0)).norm(), 1e-12);
  EXPECT_LT((targets[0].approach + first.col(2)).norm(), 1e-12);
  // Every target pinches across some surviving frame's contact faces (the
  // pinch axis twisted by at most 20 deg, the approach tilted by at most 40
  // deg), never from below, cheapest first.
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const GraspTarget& t = targets[i];
    const bool on_a_frame = std::any_of(frames.begin(), frames.end(), [&](const BoxGraspFrame& f) {
      const Eigen::Matrix3d& r = f.world_from_frame.linear();
      return t.across.dot(r.col(0)) > std::cos(20 * kDeg) - 1e-9 && t.approach.dot(-r.col(2)) > std::cos(40 * kDeg) - 1e-9;
    });
    EXPECT_TRUE(on_a_frame) << t.describe();
    EXPECT_LE(t.approach.dot(kUp), kPalmFromBelowCos) << t.describe();
    EXPECT_LT((t.world_from_tool.linear().col(0) - t.across).norm(), 1e-12);
    EXPECT_LT((t.world_from_tool.linear().col(1) - t.approach).norm(), 1e-12);
    if (i > 0) {
      EXPECT_LE(targets[i - 1].cost, t.cost);
    }
  }
}

// A mug's handle: its inner face lies against the mug's body, so no pinch
// puts a fingertip there (only across its thickness or its height).
TEST(BoxFaces, PinchLeavesOutFacesAgainstTheRestOfTheObject) {
  const Body body = make_body();
  BodyState state(body);
  forward_kinematics(body, state);
  SceneObject mug;
  mug.name = "mug";
  mug.world_from_object = placed(Eigen::Vector3d(0.2, 0.9, 0.4));
  GraspPart cup;
  cup.name = "body";
  cup.primitive = Primitive::cylinder(0.041, 0.095);
  cup.object_from_part = placed(Eigen::Vector3d(0, 0.0475, 0));
  GraspPart handle;
  handle.name = "handle";
  handle.primitive = Primitive::box(Eigen::Vector3d(0.041, 0.072, 0.012));
  handle.object_from_part = placed(Eigen::Vector3d(0.0615, 0.05, 0));
  mug.shape = cup.primitive;
  mug.parts = {cup, handle};
  const std::vector<GraspTarget> targets =
      grasp_candidates(body, state, 'l', mug, mug.parts[1], find_grasp_type("pinch"));
  ASSERT_FALSE(targets.empty());
  for (const GraspTarget& t : targets) EXPECT_LT(std::abs(t.across.x()), 0.5) << t.describe();
}

// A jar lid lying on the table, taken as a precision disk: the palm faces
// down its axis, set back from the lid's centre so that the digits close
// round the rim (midway between the closed thumb's tip and the fingers' is
// on the axis), not so that the palm's centre is over it.
TEST(DiskCandidates, PutTheDigitsRoundTheRimNotThePalmOverTheCentre) {
  const Body body = make_body();
  BodyState state(body);
  forward_kinematics(body, state);
  const SceneObject lid = one_part_object("jar_lid", Primitive::cylinder(0.038, 0.012),
                                          placed(Eigen::Vector3d(-0.06, 0.756, 0.52)));
  const GraspPart& part = lid.parts.front();
  const GraspType& disk = find_grasp_type("precision-disk");
  const std::vector<GraspTarget> targets = grasp_candidates(body, state, 'r', lid, part, disk);
  ASSERT_FALSE(targets.empty());
  const HandPostures postures = hand_postures(body, 'r', disk);
  const BodyState closed = hand_in_posture(body, 'r', postures.closed);
  const Eigen::Isometry3d tool_in_closed =
      closed.world_from_joint[body.joint("r_radiocarpal")] * palm_frame(body, 'r');
  auto tip = [&](const char* chain) {
    const Chain& c = body.chain(chain);
    return Eigen::Vector3d(tool_in_closed.inverse() * (closed.world_from_joint[c.tip] * c.tip_point));
  };
  const Eigen::Vector3d fingers = (tip("r_index") + tip("r_middle") + tip("r_ring") + tip("r_little")) / 4.0;
  const Eigen::Vector3d digits = 0.5 * (tip("r_thumb") + fingers);
  const Eigen::Vector3d centre = lid.world_from_object.translation();
  for (const GraspTarget& t : targets) {
    EXPECT_GT(t.world_from_tool.linear().col(0).dot(-kUp), 0.999) << "the palm faces down the lid's axis";
    if (t.cost > targets.front().cost + 1e-9) continue;  // the candidates at the digits' own centre
    Eigen::Vector3d at = t.world_from_tool * Eigen::Vector3d(0, digits.y(), digits.z());
    at.y() = centre.y();
    EXPECT_LT((at - centre).norm(), 1e-9) << "the digits close round the lid's axis";
    Eigen::Vector3d palm = t.world_from_tool.translation();
    palm.y() = centre.y();
    EXPECT_GT((palm - centre).norm(), 0.01) << "the palm sits back from the centre";
  }
}

}  // namespace
}  // namespace prehend
