#include "prehend/behaviors/grasp_frames.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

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

}  // namespace

Eigen::Isometry3d palm_frame(const Body& body, char side) {
  const SensorDef palm = hand_sensor_layout(body, side).back();
  const double normal = side == 'l' ? -1.0 : 1.0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = palm.joint_point + Eigen::Vector3d(normal * palm.radius, 0, 0);
  return t;
}

std::vector<GraspTarget> grasp_candidates(const Body& body, const BodyState& state, char side,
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
  // The palm should face away from the shoulder, towards the body's midline,
  // and down onto a part lying on a support.
  Eigen::Vector3d preferred = 0.6 * horizontal + 0.8 * medial + (lying ? -1.5 : 0.0) * up;
  preferred -= preferred.dot(axis) * axis;
  preferred = preferred.norm() > 1e-9 ? Eigen::Vector3d(preferred.normalized()) : Eigen::Vector3d(axis.unitOrthogonal());

  // Palm normals around the axis, every 15 deg, never from below.
  const Eigen::Vector3d u = preferred, v = axis.cross(u);
  struct Candidate {
    double cost;
    GraspTarget target;
  };
  std::vector<Candidate> out;
  const Eigen::Isometry3d wrist_from_tool = palm_frame(body, side);
  const Eigen::Matrix3d part_from_world = world_from_part.linear().transpose();
  for (int k = 0; k < 24; ++k) {
    const double theta = k * 15.0 * kDeg;
    const Eigen::Vector3d n = std::cos(theta) * u + std::sin(theta) * v;
    if (n.dot(up) > 0.3) continue;  // palm facing up from under the part
    if (n.dot(horizontal) < -0.2 && !lying) continue;  // reaching round to the far side
    const double distance = support_distance(part.primitive, part_from_world * (-n)) + type.palm_clearance;
    // Along the axis: the middle, then higher and lower (a hand low on a
    // standing glass meets the table with its little finger).
    const double half = support_distance(part.primitive, part_from_world * axis);
    for (double along : {0.0, 0.15, -0.15, 0.3, 0.45}) {
    const Eigen::Vector3d palm = centre + along * half * axis - distance * n;
    for (double tilt : {0.0, -10.0, 10.0, -20.0, 20.0, -30.0, 30.0, -40.0, 40.0}) {
      for (double sign : {1.0, -1.0}) {
        Eigen::Vector3d thumb = Eigen::AngleAxisd(tilt * kDeg, n) * (sign * axis);
        // Prefer the thumb up or away from the body.
        const double thumb_cost = 1.0 - thumb.dot(lying ? Eigen::Vector3d(horizontal) : up);
        const Eigen::Vector3d fingers = side == 'l' ? Eigen::Vector3d(thumb.cross(n)) : Eigen::Vector3d(n.cross(thumb));
        Eigen::Matrix3d r;
        r.col(0) = side == 'l' ? Eigen::Vector3d(-n) : n;
        r.col(1) = -fingers;
        r.col(2) = thumb;
        GraspTarget t;
        t.wrist_from_tool = wrist_from_tool;
        t.world_from_tool = Eigen::Isometry3d::Identity();
        t.world_from_tool.linear() = r;
        t.world_from_tool.translation() = palm;
        t.approach = n;
        char buf[160];
        std::snprintf(buf, sizeof buf, "palm facing (%.2f, %.2f, %.2f) at %+.0f%% of the half length, thumb %s the axis, tilted %+.0f deg",
                      n.x(), n.y(), n.z(), 100 * along, sign > 0 ? "along" : "against", tilt);
        t.description = buf;
        const double cost = std::acos(std::clamp(n.dot(preferred), -1.0, 1.0)) + 0.5 * thumb_cost +
                            0.004 * std::abs(tilt) + 0.3 * std::abs(along);
        t.cost = cost;
        out.push_back({cost, t});
      }
    }
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
  std::vector<GraspTarget> targets;
  for (auto& c : out) targets.push_back(std::move(c.target));
  return targets;
}

}  // namespace prehend
