#include "prehend/behaviors/grasp_frames.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <span>

#include "prehend/behaviors/box_faces.h"
#include "prehend/engine/anthropometry.h"
#include "prehend/engine/hand_sensors.h"

namespace prehend {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Distance from the primitive's centre to its surface in direction d (unit,
// primitive frame): the support function, which is where the palm rests.
double support_distance(const Primitive& p, const Eigen::Vector3d& d) {
  switch (p.kind) {
    case PrimitiveKind::Box: return d.cwiseAbs().dot(p.half_extents);
    case PrimitiveKind::Sphere: return p.radius;
    case PrimitiveKind::Cylinder:
    case PrimitiveKind::Capsule: {
      const double radial = std::hypot(d.x(), d.z());
      return p.radius * radial + p.half_height * std::abs(d.y());
    }
  }
  return 0.0;
}

// Sorted by cost, equal costs in the order they were made. The order is
// found on indices: a GraspTarget is a few hundred bytes, and moving
// thousands of them through a merge sort was a tenth of a reach's planning.
std::vector<GraspTarget> most_natural_first(std::vector<GraspTarget> targets) {
  std::vector<std::uint32_t> order(targets.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return targets[a].cost < targets[b].cost; });
  std::vector<GraspTarget> sorted;
  sorted.reserve(targets.size());
  for (std::uint32_t i : order) sorted.push_back(std::move(targets[i]));
  return sorted;
}

}  // namespace

std::string GraspTarget::describe() const {
  char buf[200];
  const Eigen::Vector3d& a = approach;
  if (pinch)
    std::snprintf(buf, sizeof buf, "pinch across (%.2f, %.2f, %.2f), approaching along (%.2f, %.2f, %.2f) at %+.0f%%",
                  across.x(), across.y(), across.z(), a.x(), a.y(), a.z(), 100 * along);
  else
    std::snprintf(buf, sizeof buf,
                  "palm facing (%.2f, %.2f, %.2f) at %+.0f%% of the half length, thumb %s the axis, tilted %+.0f deg", a.x(),
                  a.y(), a.z(), 100 * along, thumb_along_axis ? "along" : "against", tilt);
  std::string d = buf;
  if (standoff > 0) d += ", standing off " + std::to_string(static_cast<int>(std::lround(standoff * 1000))) + " mm";
  return d;
}

namespace {
// The part's extent along the vertical (m).
double part_height(const SceneObject& object, const GraspPart& part) {
  const Eigen::Matrix3d part_from_world = (object.world_from_object * part.object_from_part).linear().transpose();
  return 2.0 * support_distance(part.primitive, part_from_world * Eigen::Vector3d::UnitY());
}
}  // namespace

bool lower_than_fingertips(const Body& body, char side, const SceneObject& object, const GraspPart& part) {
  return part_height(object, part) < 2.0 * hand_sensor_layout(body, side)[3].radius;  // the thumb's tip
}

bool fingertips_slide(const Body& body, char side, const SceneObject& object, const GraspPart& part, const GraspType& type) {
  return type.opposition == "pad" && part_height(object, part) < 4.0 * hand_sensor_layout(body, side)[3].radius;
}

Eigen::Isometry3d palm_frame(const Body& body, char side) {
  const SensorDef palm = hand_sensor_layout(body, side).back();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = palm.joint_point + palm.radius * palm_normal(side);
  return t;
}

namespace {

// A pinch or press frame (paper 001 §4.3): x across the part (thumb to
// index), y the way the hand moves in, z = x × y; `origin` where it sits.
Eigen::Isometry3d pinch_frame(const Eigen::Vector3d& across, const Eigen::Vector3d& approach,
                              const Eigen::Vector3d& origin) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = across;
  t.linear().col(1) = approach;
  t.linear().col(2) = across.cross(approach);
  t.translation() = origin;
  return t;
}

// The hand's reference frame (palm_frame's axes) with the palm facing n
// (unit, world), the thumb along `thumb` (unit, across n) and the palm
// surface point at `at`: x the palm normal as the wrist has it (+X for the
// right hand, -X for the left), y against the fingers, z the thumb.
Eigen::Isometry3d palm_pose(char side, const Eigen::Vector3d& n, const Eigen::Vector3d& thumb, const Eigen::Vector3d& at) {
  const Eigen::Vector3d fingers = side == 'l' ? Eigen::Vector3d(thumb.cross(n)) : Eigen::Vector3d(n.cross(thumb));
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = side == 'l' ? Eigen::Vector3d(-n) : n;
  t.linear().col(1) = -fingers;
  t.linear().col(2) = thumb;
  t.translation() = at;
  return t;
}

// Where a type's digits close onto, in the palm frame (palm_frame's axes),
// across the palm (the component along the palm normal dropped): midway
// between the thumb's tip and the other fingertips' centre in the closed
// posture, the two virtual fingers that oppose each other on the part.
Eigen::Vector3d fingertip_centre(const Body& body, char side, const GraspType& type) {
  const BodyState s = hand_in_posture(body, side, hand_postures(body, side, type).closed);
  const Eigen::Isometry3d tool_from_world =
      (s.world_from_joint[body.joint(std::string(1, side) + "_radiocarpal")] * palm_frame(body, side)).inverse();
  static const char* const kChains[] = {"thumb", "index", "middle", "ring", "little"};
  auto tip = [&](int f) {
    const Chain& c = body.chain(std::string(1, side) + "_" + kChains[f - 1]);
    return Eigen::Vector3d(tool_from_world * (s.world_from_joint[c.tip] * c.tip_point));
  };
  Eigen::Vector3d fingers = Eigen::Vector3d::Zero();
  int count = 0;
  for (int f : type.active_fingers)
    if (f > 1) {
      fingers += tip(f);
      ++count;
    }
  Eigen::Vector3d centre = count == 0 ? tip(1) : Eigen::Vector3d(0.5 * (tip(1) + fingers / count));
  centre.x() = 0.0;
  return centre;
}

std::vector<GraspTarget> palm_candidates(const Body& body, const BodyState& state, char side,
                                         const SceneObject& object, const GraspPart& part, const GraspType& type) {
  const Eigen::Isometry3d world_from_part = object.world_from_object * part.object_from_part;
  const Eigen::Vector3d centre = world_from_part.translation();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  // The primitive's axis; a sphere's is the vertical.
  Eigen::Vector3d axis = part.primitive.kind == PrimitiveKind::Sphere ? up : Eigen::Vector3d(world_from_part.linear().col(1));
  if (part.primitive.kind == PrimitiveKind::Box) {
    // A box: its axis nearest the vertical, so the palm comes from the side or above.
    int best = 0;
    for (int k = 1; k < 3; ++k)
      if (std::abs(world_from_part.linear().col(k).dot(up)) > std::abs(world_from_part.linear().col(best).dot(up))) best = k;
    axis = world_from_part.linear().col(best);
  }
  if (axis.dot(up) < 0) axis = -axis;

  const JointId shoulder = body.joint(std::string(1, side) + "_shoulder");
  const Eigen::Vector3d from_shoulder = centre - state.world_from_joint[shoulder].translation();
  const Eigen::Vector3d medial = state.world_from_body.linear() * Eigen::Vector3d(side == 'l' ? -1.0 : 1.0, 0, 0);
  Eigen::Vector3d horizontal = from_shoulder - from_shoulder.dot(up) * up;
  if (horizontal.norm() > 1e-9) horizontal.normalize();
  // A sphere has no axis of its own: take the horizontal one across the
  // approach, so the palm can come from the side or from above.
  if (part.primitive.kind == PrimitiveKind::Sphere && horizontal.norm() > 0.5) axis = up.cross(horizontal).normalized();
  const bool lying = std::abs(axis.dot(up)) < 0.5;
  // A lying part's axis points away from the shoulder, so that "along" < 0
  // is the end nearer the body, whichever way the part was modelled.
  if (lying && axis.dot(horizontal) < 0) axis = -axis;
  // The palm should face away from the shoulder, towards the body's midline,
  // and down onto a part lying on a support.
  Eigen::Vector3d preferred = 0.6 * horizontal + 0.8 * medial + (lying ? -1.5 : 0.0) * up;
  preferred -= preferred.dot(axis) * axis;
  preferred = preferred.norm() > 1e-9 ? Eigen::Vector3d(preferred.normalized()) : Eigen::Vector3d(axis.unitOrthogonal());

  std::vector<GraspTarget> out;
  const Eigen::Isometry3d wrist_from_tool = palm_frame(body, side);
  const Eigen::Matrix3d part_from_world = world_from_part.linear().transpose();
  // A disk grasp (a jar lid lying on the table) takes the disk by its rim,
  // the palm over its face (Cutkosky's power and precision disk): the palm
  // faces down the axis, turned about it every 15 deg, the fingers most
  // naturally pointing away from the body.
  if (type.shape == "circular" && part.primitive.kind == PrimitiveKind::Cylinder && !lying) {
    const Eigen::Vector3d n = -axis;
    const double distance = support_distance(part.primitive, part_from_world * (-n)) + type.palm_clearance;
    const Eigen::Vector3d u = horizontal.norm() > 0.5 ? horizontal : Eigen::Vector3d(axis.unitOrthogonal());
    // The pre-shape's fingertips spread round a circle whose centre is
    // under the fingers, not under the palm: the palm sits back from the
    // disk's centre by that much (the fingertips' centre across the palm),
    // and a little nearer or further; up to 4.5 cm higher, for the digits
    // that point down at the disk (the thumb of a precision disk).
    const Eigen::Vector3d tips_across = fingertip_centre(body, side, type);
    for (double back : {0.0, -0.015, 0.015})
    for (double higher : {0.0, 0.015, 0.03, 0.045})
    for (int k = 0; k < 24; ++k) {
      const Eigen::Vector3d fingers = Eigen::AngleAxisd(k * 15.0 * kDeg, n) * u;
      // The thumb that makes palm_pose's fingers these.
      const Eigen::Vector3d thumb = side == 'l' ? Eigen::Vector3d(n.cross(fingers)) : Eigen::Vector3d(fingers.cross(n));
      GraspTarget t;
      t.wrist_from_tool = wrist_from_tool;
      t.world_from_tool = palm_pose(side, n, thumb, Eigen::Vector3d::Zero());
      const Eigen::Vector3d tips = t.world_from_tool.linear() * tips_across;
      t.world_from_tool.translation() = centre - (distance + higher) * n - tips + back * fingers;
      t.approach = n;
      t.cost = std::acos(std::clamp(fingers.dot(u), -1.0, 1.0)) + 10.0 * (std::abs(back) + higher);
      out.push_back(std::move(t));
    }
    return most_natural_first(std::move(out));
  }

  // Palm normals around the axis, every 15 deg, never from below.
  const Eigen::Vector3d u = preferred, v = axis.cross(u);
  for (int k = 0; k < 24; ++k) {
    const double theta = k * 15.0 * kDeg;
    const Eigen::Vector3d n = std::cos(theta) * u + std::sin(theta) * v;
    if (n.dot(up) > 0.3) continue;  // palm facing up from under the part
    if (n.dot(horizontal) < -0.2 && !lying) continue;  // reaching round to the far side
    const double distance = support_distance(part.primitive, part_from_world * (-n)) + type.palm_clearance;
    // Along the axis: the middle, then higher and lower (a hand low on a
    // standing glass meets the table with its little finger).
    const double half = support_distance(part.primitive, part_from_world * axis);
    // A lying part may be held anywhere along it (a handle over a bench's
    // edge only near its end).
    static constexpr double kStanding[] = {0.0, 0.15, -0.15, 0.3, 0.45, -0.6, -0.8};
    static constexpr double kLying[] = {0.0, 0.15, -0.15, 0.3, -0.3, 0.45, -0.45, 0.6, -0.6, 0.7, -0.7, 0.8, -0.8};
    for (double along : lying ? std::span<const double>(kLying) : std::span<const double>(kStanding)) {
    const Eigen::Vector3d palm = centre + along * half * axis - distance * n;
    for (double tilt : {0.0, -10.0, 10.0, -20.0, 20.0, -30.0, 30.0, -40.0, 40.0}) {
      for (double sign : {1.0, -1.0}) {
        Eigen::Vector3d thumb = Eigen::AngleAxisd(tilt * kDeg, n) * (sign * axis);
        // Prefer the thumb up or away from the body.
        const double thumb_cost = 1.0 - thumb.dot(lying ? Eigen::Vector3d(horizontal) : up);
        GraspTarget t;
        t.wrist_from_tool = wrist_from_tool;
        t.world_from_tool = palm_pose(side, n, thumb, palm);
        t.approach = n;
        t.along = along;
        t.tilt = tilt;
        t.thumb_along_axis = sign > 0;
        const double cost = std::acos(std::clamp(n.dot(preferred), -1.0, 1.0)) + 0.5 * thumb_cost +
                            0.004 * std::abs(tilt) + 0.3 * std::abs(along);
        t.cost = cost;
        out.push_back(std::move(t));
      }
    }
    }
  }
  return most_natural_first(std::move(out));
}

// A box pinched (paper 001 §4.3, Block Reference): the block frames that
// survive the heuristics (box_faces.h), cheapest first, the thumb on the
// frame's thumb face and the index on the opposite one, the palm coming onto
// the goal face. The pinch reference (x thumb tip to index tip, y the
// approach, z = x × y) is the block frame with x kept, y = the frame's -z
// (the approach) and z = the frame's y. Frames wider than the open pinch, or
// with a contact face against another part of the object (a mug handle's
// inner face), are left out. Each frame is also tried with the reference
// moved towards the goal face (the paper's search from the centre towards
// the border, in steps the planner's clearance check picks from), along the
// contact faces, with the approach tilted about the pinch axis by up to 40°
// (the fingertips stay on the same faces) and twisted about it by 20°
// (within the friction cone of μ ≥ 0.4, the pads still press on the same
// faces), each step a little more costly.
std::vector<GraspTarget> box_pinch_candidates(const Body& body, const BodyState& state, char side,
                                              const SceneObject& object, const GraspPart& part,
                                              const Eigen::Isometry3d& wrist_from_tool, double aperture) {
  const Eigen::Isometry3d world_from_part = object.world_from_object * part.object_from_part;
  const Primitive& box = part.primitive;
  const Eigen::Matrix3d pinch_from_frame = pinch_from_block_frame();
  const JointId wrist = body.chain(std::string(1, side) + "_arm").tip;
  Eigen::Isometry3d world_from_hand = state.world_from_joint[wrist] * wrist_from_tool;
  world_from_hand.linear() = world_from_hand.linear() * pinch_from_frame;
  const std::vector<BoxGraspFrame> frames =
      box_grasp_frames(box, world_from_part, box_viewpoint(body, state, side, world_from_hand));

  // A face whose centre is inside (or within 2 mm of) another part of the
  // object has no room for a fingertip.
  auto covered = [&](const Eigen::Vector3d& world_point) {
    for (const GraspPart& other : object.parts) {
      if (&other == &part || other.name == part.name) continue;
      const Eigen::Isometry3d part_from_world = (object.world_from_object * other.object_from_part).inverse();
      if (other.primitive.signed_distance(part_from_world * world_point) < 0.002) return true;
    }
    return false;
  };

  const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  std::vector<GraspTarget> out;
  for (const BoxGraspFrame& f : frames) {
    if (f.width > aperture) continue;
    const Eigen::Matrix3d& r = f.world_from_frame.linear();
    const Eigen::Vector3d centre = f.world_from_frame.translation(), x = r.col(0), y = r.col(1), z = r.col(2);
    if (covered(centre - 0.5 * f.width * x) || covered(centre + 0.5 * f.width * x)) continue;
    const double half_depth = 0.5 * f.depth, half_length = 0.5 * f.length;
    // A little on the hand's side of the centre, so that closing fingertips
    // do not run into a table the box lies on (as for the other primitives),
    // then further towards the goal face.
    const double base = std::min(0.6 * half_depth, 0.006);
    std::vector<double> towards_goal{base};
    for (double fraction : {0.35, 0.7})
      if (fraction * half_depth > towards_goal.back() + 1e-4) towards_goal.push_back(fraction * half_depth);
    for (double shift : towards_goal) {
      for (double along : {0.0, 0.3, -0.3}) {
        for (double twist : {0.0, 20.0, -20.0}) {
          for (double tilt : {0.0, 20.0, -20.0, 40.0, -40.0}) {
            const Eigen::Matrix3d turned = r * Eigen::AngleAxisd(twist * kDeg, Eigen::Vector3d::UnitZ()) *
                                           Eigen::AngleAxisd(tilt * kDeg, Eigen::Vector3d::UnitX());
            const Eigen::Vector3d approach = -turned.col(2);
            if (approach.dot(up) > kPalmFromBelowCos) continue;  // tilted into coming from below
            GraspTarget t;
            t.wrist_from_tool = wrist_from_tool;
            t.world_from_tool = Eigen::Isometry3d::Identity();
            t.world_from_tool.linear() = turned * pinch_from_frame.transpose();
            t.world_from_tool.translation() = centre + shift * z + along * half_length * y;
            t.approach = approach;
            t.cost = f.cost + 0.3 * (half_depth > 0 ? (shift - base) / half_depth : 0.0) + 0.3 * std::abs(along) +
                     0.005 * (std::abs(tilt) + std::abs(twist));
            t.pinch = true;
            t.across = turned.col(0);
            t.along = along;
            out.push_back(std::move(t));
          }
        }
      }
    }
  }
  return most_natural_first(std::move(out));
}

// Pinch (paper 001 §4.3: the midpoint of the thumb and index tips at the
// part's width): the reference frame's x axis runs from the thumb tip to the
// index tip, its y axis is the approach (from the wrist towards the
// fingertips' midpoint); the pinch axis goes across the part, the approach
// comes from above for parts lying down. Boxes take the faces their block
// frames choose (box_pinch_candidates).
std::vector<GraspTarget> pinch_candidates(const Body& body, const BodyState& state, char side,
                                          const SceneObject& object, const GraspPart& part, const GraspType& type) {
  const HandPostures postures = hand_postures(body, side, type);
  const BodyState rest = hand_in_posture(body, side, postures.preshape);
  const JointId wrist = body.chain(std::string(1, side) + "_arm").tip;
  const Eigen::Isometry3d wrist_from_body = rest.world_from_joint[wrist].inverse();
  const std::vector<SensorDef> sensors = hand_sensor_layout(body, side);
  auto tip = [&](int finger) {
    const SensorDef& s = sensors[4 * (finger - 1) + 3];
    return Eigen::Vector3d(wrist_from_body * (rest.world_from_joint[s.joint] * s.joint_point));
  };
  const Eigen::Vector3d thumb = tip(1), index = tip(2), mid = postures.pinch_point;
  const Eigen::Vector3d ph = (index - thumb).normalized();
  Eigen::Vector3d ah = mid - ph.dot(mid) * ph;
  ah.normalize();
  const Eigen::Isometry3d wrist_from_tool = pinch_frame(ph, ah, mid);

  if (part.primitive.kind == PrimitiveKind::Box) {
    // The gap between the thumb and index pads at the pre-shape: the widest
    // box this pinch closes on.
    const double aperture = (thumb - index).norm() - sensors[3].radius - sensors[7].radius;
    return box_pinch_candidates(body, state, side, object, part, wrist_from_tool, aperture);
  }
  const Eigen::Isometry3d world_from_part = object.world_from_object * part.object_from_part;
  const Eigen::Vector3d centre = world_from_part.translation(), up = Eigen::Vector3d::UnitY();
  Eigen::Vector3d axis = world_from_part.linear().col(1);
  const JointId shoulder = body.joint(std::string(1, side) + "_shoulder");
  Eigen::Vector3d horizontal = centre - state.world_from_joint[shoulder].translation();
  horizontal -= horizontal.dot(up) * up;
  horizontal = horizontal.norm() > 1e-9 ? Eigen::Vector3d(horizontal.normalized()) : Eigen::Vector3d::UnitZ();
  if (part.primitive.kind == PrimitiveKind::Sphere) axis = up.cross(horizontal).normalized();
  const bool lying = std::abs(axis.dot(up)) < 0.5;
  const Eigen::Vector3d preferred_approach = lying ? Eigen::Vector3d(-up) : horizontal;
  const double half = support_distance(part.primitive, world_from_part.linear().transpose() * axis);

  std::vector<GraspTarget> out;
  // A part lower than a fingertip is thick (a coin, a lid) cannot be
  // pinched from the side without the fingertips meeting the table: it is
  // pinched by its rim from above, the pinch axis level (both fingertips
  // come down beside it), the hand tilted about that axis by up to 60°
  // (most naturally 40°, the back of the hand outwards). The reach raises
  // the pose until the fingertips rest on the table; closing, they slide
  // along it onto the rim.
  if (!lying && lower_than_fingertips(body, side, object, part)) {
    const Eigen::Vector3d medial = state.world_from_body.linear() * Eigen::Vector3d(side == 'l' ? -1.0 : 1.0, 0, 0);
    const Eigen::Vector3d u = horizontal, v = up.cross(horizontal);
    for (int i = 0; i < 24; ++i) {
      const double theta = i * 15.0 * kDeg;
      const Eigen::Vector3d p = std::cos(theta) * u + std::sin(theta) * v;  // thumb -> index, level
      for (double tilt : {40.0, 20.0, 60.0, 0.0}) {
        for (double sign : {1.0, -1.0}) {
          if (tilt == 0.0 && sign < 0) continue;
          const Eigen::Vector3d approach = std::cos(tilt * kDeg) * -up + sign * std::sin(tilt * kDeg) * up.cross(p);
          GraspTarget t;
          t.wrist_from_tool = wrist_from_tool;
          t.world_from_tool = pinch_frame(p, approach, centre);
          t.approach = approach;
          t.cost = 0.005 * std::abs(tilt - 40.0) + 0.3 * (1.0 - p.dot(horizontal)) + (approach.dot(medial) < 0 ? 0.1 : 0.0);
          t.pinch = true;
          t.across = p;
          out.push_back(std::move(t));
        }
      }
    }
    return most_natural_first(std::move(out));
  }
  const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
  for (int i = 0; i < 24; ++i) {
    const double theta = i * 15.0 * kDeg;
    const Eigen::Vector3d p = std::cos(theta) * u + std::sin(theta) * v;  // thumb -> index, across the part
    for (double phi : {0.0, 25.0, -25.0, 50.0, -50.0}) {
      const Eigen::Vector3d a = (std::cos(phi * kDeg) * axis.cross(p) + std::sin(phi * kDeg) * axis).normalized();
      for (double sign : {1.0, -1.0}) {
        const Eigen::Vector3d approach = sign * a;
        if (approach.dot(up) > 0.3) continue;  // from below
        for (double along : {0.0, 0.3, -0.3}) {
          GraspTarget t;
          t.wrist_from_tool = wrist_from_tool;
          // Pinch a little on the hand's side of the axis, so that closing
          // fingertips do not run into a table the part lies on.
          const double lift = 0.6 * support_distance(part.primitive, world_from_part.linear().transpose() * (-approach));
          t.world_from_tool = pinch_frame(p, approach, centre + along * half * axis - std::min(lift, 0.006) * approach);
          t.approach = approach;
          // Thumb nearer the body than the index; approach as preferred.
          const double cost = std::acos(std::clamp(approach.dot(preferred_approach), -1.0, 1.0)) +
                              0.3 * (1.0 - p.dot(horizontal)) + 0.3 * std::abs(along);
          t.cost = cost;
          t.pinch = true;
          t.across = p;
          t.along = along;
          out.push_back(std::move(t));
        }
      }
    }
  }
  return most_natural_first(std::move(out));
}

}  // namespace

// A press (the button press: the taxonomy's pinch frame that meets nothing):
// the index fingertip onto the middle of the part's outer face, the finger
// pointing into it along the part's axis, the hand rolled about that axis
// (paper 001 §4.3: the hand reference is the fingertip).
std::vector<GraspTarget> press_candidates(const Body& body, char side, const SceneObject& object,
                                          const GraspPart& part, const GraspType& type) {
  const HandPostures postures = hand_postures(body, side, type);
  const BodyState closed = hand_in_posture(body, side, postures.closed);
  const auto names = finger_chain_names(side);
  const Chain& index = body.chain(names[1]);
  const Eigen::Isometry3d wrist_from_body = closed.world_from_joint[body.chain(std::string(1, side) + "_arm").tip].inverse();
  const Eigen::Vector3d tip = wrist_from_body * world_point(closed, index.tip, index.tip_point);
  const Eigen::Vector3d base = wrist_from_body * closed.world_from_joint[index.joints.front()].translation();
  // The tool frame: y along the distal index (where it presses), x across.
  const Eigen::Vector3d ah = (tip - base).normalized();
  const Eigen::Vector3d ph = (Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ().dot(ah) * ah).normalized();
  const Eigen::Isometry3d wrist_from_tool = pinch_frame(ph, ah, tip);

  // The part's outer face: the end of its axis (a box: its axis nearest the
  // way from the object's centre to the part) that faces away from the object.
  const Eigen::Isometry3d world_from_part = object.world_from_object * part.object_from_part;
  const Eigen::Vector3d centre = world_from_part.translation();
  const Eigen::Vector3d from_object = centre - object.world_from_object * object.local_bounds().center();
  Eigen::Vector3d outward = world_from_part.linear().col(1);
  if (part.primitive.kind == PrimitiveKind::Box) {
    int best = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(world_from_part.linear().col(a).dot(from_object)) > std::abs(world_from_part.linear().col(best).dot(from_object))) best = a;
    outward = world_from_part.linear().col(best);
  }
  if (outward.dot(from_object) < 0) outward = -outward;
  const Eigen::Vector3d face = centre + support_distance(part.primitive, world_from_part.linear().transpose() * outward) * outward;
  const Eigen::Vector3d approach = -outward;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  Eigen::Vector3d ref = up - up.dot(approach) * approach;
  if (ref.norm() < 1e-6) ref = approach.unitOrthogonal();
  ref.normalize();
  std::vector<GraspTarget> out;
  for (int i = 0; i < 12; ++i) {
    const double roll = i * 30.0 * kDeg;
    const Eigen::Vector3d across = Eigen::AngleAxisd(roll, approach) * ref;
    GraspTarget t;
    t.wrist_from_tool = wrist_from_tool;
    t.world_from_tool = pinch_frame(across, approach, face + 0.001 * approach);  // a millimetre in: the press
    t.approach = approach;
    t.pinch = true;
    t.across = across;
    // Thumb side up (the hand's back outwards), then the nearest rolls.
    t.cost = std::acos(std::clamp(across.dot(ref), -1.0, 1.0));
    out.push_back(std::move(t));
  }
  return most_natural_first(std::move(out));
}

std::vector<GraspTarget> grasp_candidates(const Body& body, const BodyState& state, char side,
                                          const SceneObject& object, const GraspPart& part, const GraspType& type) {
  if (type.reference == GraspReference::Pinch && type.meets == PinchMeets::None)
    return press_candidates(body, side, object, part, type);
  return type.reference == GraspReference::Pinch ? pinch_candidates(body, state, side, object, part, type)
                                                 : palm_candidates(body, state, side, object, part, type);
}

}  // namespace prehend
