// Grasp posture generation from point pairs (paper 002 §4, steps in the
// header). Contact states are the world's: CONTACT within the tolerance t,
// COLLIDE deeper (paper 002 §4.2).

#include "prehend/behaviors/posture_generation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "prehend/behaviors/dichotomy.h"
#include "prehend/behaviors/grasp_frames.h"
#include "prehend/behaviors/grasp_types.h"
#include "prehend/engine/anthropometry.h"
#include "prehend/engine/error.h"
#include "prehend/engine/finger_ik.h"

namespace prehend {

const char* to_string(GeneratedPosture::Outcome o) {
  switch (o) {
    case GeneratedPosture::Outcome::Success: return "success";
    case GeneratedPosture::Outcome::CannotReach: return "cannot reach";
    case GeneratedPosture::Outcome::Collides: return "collides";
  }
  return "?";
}

namespace {

// The hand of one side, posed freely: the body is carried so that the wrist
// is where the hand must be; fingers move along the type's paths.
class FreeHand {
 public:
  FreeHand(const Body& body, const BodyState& start, CollisionWorld& world, const Scene& scene, SensorId first_sensor,
           ObjectId object, char side)
      : body_(body), state_(start), world_(world), scene_(scene), object_(object), side_(side) {
    for (const std::string& n : finger_chain_names(side)) chains_.push_back(&body.chain(n));
    wrist_ = body.chain(std::string(1, side) + "_arm").tip;
    for (SensorId s = first_sensor; s < first_sensor + 21; ++s) sensors_.push_back(s);
    BodyState at_origin = start;
    at_origin.world_from_body = Eigen::Isometry3d::Identity();
    forward_kinematics(body, at_origin);
    body_from_wrist_ = at_origin.world_from_joint[wrist_];
  }

  const Chain& finger(int f) const { return *chains_[f - 1]; }
  BodyState& state() { return state_; }
  std::span<const SensorId> finger_sensors(int f) const { return std::span<const SensorId>(sensors_).subspan(4 * (f - 1), 4); }
  std::span<const SensorId> all_sensors() const { return sensors_; }

  void place(const Eigen::Isometry3d& world_from_wrist) {
    world_from_wrist_ = world_from_wrist;
    state_.world_from_body = world_from_wrist * body_from_wrist_.inverse();
    forward_kinematics(body_, state_);
  }
  const Eigen::Isometry3d& world_from_wrist() const { return world_from_wrist_; }

  /// Finger f at fraction t of its path from `from` to `to` (the hand's DOF
  /// order of hand_postures, thumb first).
  void set_finger(int f, double t, const std::vector<double>& from, const std::vector<double>& to) {
    std::size_t first = 0;
    for (int g = 1; g < f; ++g) first += chains_[g - 1]->dofs.size();
    const Chain& c = *chains_[f - 1];
    for (std::size_t i = 0; i < c.dofs.size(); ++i)
      state_.q[c.dofs[i]] = from[first + i] + t * (to[first + i] - from[first + i]);
    body_.constrain(state_.q);
    update_subtree(body_, c.joints.front(), state_);
  }

  struct Touch {
    int contacts = 0;       // sensors on the product within the tolerance
    int collisions = 0;     // sensors deeper than the tolerance in anything, or touching what is neither the product nor a support
    double deepest = 0.0;
  };
  // The product, as paper 002 has it, and the rest of the scene, which it
  // does not: a hand that goes through the table is no posture.
  Touch touch(std::span<const SensorId> ids) {
    world_.query(ids, state_, scratch_);
    Touch t;
    for (const SensorContact& c : scratch_) {
      const bool product = c.object == object_;
      if (c.state == ContactState::Collide || (!product && !scene_.objects[c.object].support)) {
        ++t.collisions;
        t.deepest = std::max(t.deepest, c.depth);
      } else if (product) {
        ++t.contacts;
      }
    }
    return t;
  }
  std::vector<SensorContact> contacts(std::span<const SensorId> ids) {
    world_.query(ids, state_, scratch_);
    std::vector<SensorContact> out;
    for (const SensorContact& c : scratch_)
      if (c.object == object_) out.push_back(c);
    return out;
  }

  /// The pad of finger f's tip: the tip sensor's surface on the palmar side.
  Eigen::Vector3d pad(int f) const {
    const SensorDef& d = world_.sensor(sensors_[4 * (f - 1) + 3]);
    const Eigen::Isometry3d& t = state_.world_from_joint[d.joint];
    return t * d.joint_point + d.radius * (t.linear() * prehend::palm_normal(side_));
  }
  Eigen::Vector3d palm_point() const { return world_from_wrist_ * palm_frame(body_, side_).translation(); }
  Eigen::Vector3d palm_normal() const {
    return world_from_wrist_.linear() * prehend::palm_normal(side_);
  }

 private:
  const Body& body_;
  BodyState state_;
  CollisionWorld& world_;
  const Scene& scene_;
  ObjectId object_;
  char side_;
  JointId wrist_;
  std::vector<const Chain*> chains_;
  std::vector<SensorId> sensors_;
  std::vector<SensorContact> scratch_;
  Eigen::Isometry3d body_from_wrist_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d world_from_wrist_ = Eigen::Isometry3d::Identity();
};

// A rotation about an axis through a point, applied to a pose.
Eigen::Isometry3d turned(const Eigen::Isometry3d& pose, const Eigen::Vector3d& pivot, const Eigen::Matrix3d& r) {
  Eigen::Isometry3d out = pose;
  out.linear() = r * pose.linear();
  out.translation() = pivot + r * (pose.translation() - pivot);
  return out;
}

}  // namespace

GeneratedPosture generate_grasp_posture(const Body& body, const BodyState& start, CollisionWorld& world,
                                        SensorId first_sensor, const Scene& scene, const PointPairRequest& req) {
  const SceneObject* product = scene.find_object(req.object);
  if (!product) throw InputError("no object '" + req.object + "' in the scene");
  if (req.active_finger < 2 || req.active_finger > 5)
    throw InputError("the active finger is 2 (index) to 5 (little), got " + std::to_string(req.active_finger));
  const GraspType& type = find_grasp_type(req.type);
  const HandPostures paths = hand_postures(body, req.side, type);  // natural grasping motion: wide -> closed
  const double tolerance = scene.tolerance;
  FreeHand hand(body, start, world, scene, first_sensor, world.object_id(req.object), req.side);
  GeneratedPosture out;
  char buf[240];

  // Open hand (every finger at its path's start).
  for (int f = 1; f <= 5; ++f) hand.set_finger(f, 0.0, paths.wide, paths.closed);

  // §4.3.1: the palm point onto its target, the palm facing into the
  // product (towards the centre of its bounds).
  hand.place(start.world_from_joint[body.chain(std::string(1, req.side) + "_arm").tip]);
  const Eigen::Vector3d centre = product->world_from_object * product->local_bounds().center();
  Eigen::Vector3d inward = centre - req.palm_target;
  if (inward.norm() < 1e-9) inward = -Eigen::Vector3d::UnitY();
  inward.normalize();
  {
    Eigen::Isometry3d w = hand.world_from_wrist();
    w.linear() = Eigen::Quaterniond::FromTwoVectors(hand.palm_normal(), inward).toRotationMatrix() * w.linear();
    hand.place(w);
    w.translation() += req.palm_target - hand.palm_point();
    hand.place(w);
  }

  // §4.3.2: along the active finger's natural motion, the step at which its
  // pad can be turned onto its target about the palm point: the distance
  // from the palm point must match. The pad approaches the palm as the
  // finger closes; the best step is refined by halving.
  const Eigen::Vector3d P = req.palm_target, A = req.active_target;
  const double wanted = (A - P).norm();
  const int f = req.active_finger;
  auto gap = [&](double t) {
    hand.set_finger(f, t, paths.wide, paths.closed);
    return (hand.pad(f) - hand.palm_point()).norm() - wanted;
  };
  double best_t = 0.0, best_err = std::abs(gap(0.0));
  constexpr int kSteps = 40;
  double prev = gap(0.0);
  for (int k = 1; k <= kSteps; ++k) {
    const double t = double(k) / kSteps;
    const double g = gap(t);
    if (std::abs(g) < best_err) best_err = std::abs(g), best_t = t;
    if ((prev > 0) != (g > 0)) {  // the match is between the last two steps
      double lo = double(k - 1) / kSteps, hi = t;
      for (int i = 0; i < 30 && hi - lo > 1e-6; ++i) {
        const double mid = 0.5 * (lo + hi);
        ((gap(mid) > 0) == (prev > 0) ? lo : hi) = mid;
      }
      best_t = 0.5 * (lo + hi);
      best_err = std::abs(gap(best_t));
      break;
    }
    prev = g;
  }
  hand.set_finger(f, best_t, paths.wide, paths.closed);
  out.active_residual = best_err;
  // Turn about the palm point so the pad lies on the palm-to-target line.
  hand.place(turned(hand.world_from_wrist(), P,
                    Eigen::Quaterniond::FromTwoVectors(hand.pad(f) - P, A - P).toRotationMatrix()));
  out.active_residual = (hand.pad(f) - A).norm();
  if (out.active_residual > tolerance) {
    out.outcome = GeneratedPosture::Outcome::CannotReach;
    std::snprintf(buf, sizeof buf,
                  "finger %d cannot reach its target: %.1f mm away at the closest point of its natural motion "
                  "(the targets are %.1f mm apart)",
                  f, 1000 * out.active_residual, 1000 * wanted);
    out.reason = buf;
  } else {
    // §4.3.3: the roll about the palm-to-finger axis that touches the
    // product at the most places (collisions count against it).
    const Eigen::Vector3d axis = (A - P).normalized();
    const Eigen::Isometry3d base = hand.world_from_wrist();
    int best_score = -1000000;
    double best_depth = 1e9;
    bool any_reachable = false;
    for (int k = 0; k < 72; ++k) {
      const double roll = (k % 2 ? -1.0 : 1.0) * ((k + 1) / 2) * 5.0 * std::numbers::pi / 180.0;  // 0, +5, -5, ...
      hand.place(turned(base, P, Eigen::AngleAxisd(roll, axis).toRotationMatrix()));
      if (req.reachable && !req.reachable(hand.world_from_wrist())) continue;
      any_reachable = true;
      const FreeHand::Touch t = hand.touch(hand.all_sensors());
      const int score = t.contacts - 10 * t.collisions;
      if (score > best_score || (score == best_score && t.deepest < best_depth - 1e-9)) {
        best_score = score;
        best_depth = t.deepest;
        out.roll = roll;
      }
    }
    hand.place(turned(base, P, Eigen::AngleAxisd(out.roll, axis).toRotationMatrix()));
    if (!any_reachable) {
      out.outcome = GeneratedPosture::Outcome::CannotReach;
      out.reason = "the arm cannot take the hand to the targets at any roll about the palm-to-finger axis";
      out.world_from_wrist = hand.world_from_wrist();
      out.q = hand.state().q;
      out.world_from_body = hand.state().world_from_body;
      return out;
    }

    // §4.3.4: the other fingers and the thumb close along their natural
    // motion until they touch, the last step halved back to the tolerance.
    for (int g = 1; g <= 5; ++g) {
      if (g == f) continue;
      double free = 0.0;
      bool touched = false;
      for (int k = 1; k <= 24 && !touched; ++k) {
        const double t = double(k) / 24;
        hand.set_finger(g, t, paths.wide, paths.closed);
        const FreeHand::Touch th = hand.touch(hand.finger_sensors(g));
        if (th.contacts + th.collisions == 0) {
          free = t;
          continue;
        }
        touched = true;
        if (th.collisions > 0) {  // too deep: halve back towards the last free step
          double lo = free, hi = t;
          for (int i = 0; i < 20 && hi - lo > 1e-4; ++i) {
            const double mid = 0.5 * (lo + hi);
            hand.set_finger(g, mid, paths.wide, paths.closed);
            const FreeHand::Touch tm = hand.touch(hand.finger_sensors(g));
            (tm.collisions > 0 ? hi : lo) = mid;
          }
          hand.set_finger(g, lo, paths.wide, paths.closed);
        }
      }
    }

    // §4.4: an optional correction of one finger's tip to a goal by CCD.
    if (req.correction) {
      const auto& [cf, goal] = *req.correction;
      if (cf < 1 || cf > 5) throw InputError("the corrected finger is 1 (thumb) to 5 (little)");
      FingerIkOptions options;
      options.tolerance = 5e-4;
      (void)solve_finger_ccd(body, hand.finger(cf), hand.state(), goal, options);
    }

    // §4.5: more contacts by small perturbations of each joint (16 steps of
    // 0.06 deg each way), kept only when they add a contact and no collision.
    FreeHand::Touch now = hand.touch(hand.all_sensors());
    out.contacts_before_perturbation = now.contacts;
    if (req.maximise_contacts) {
      BodyState& s = hand.state();
      for (int g = 1; g <= 5; ++g) {
        for (DofId d : hand.finger(g).dofs) {
          if (body.dof_is_dependent(d)) continue;
          const double original = s.q[d];
          double chosen = original;
          for (double sign : {1.0, -1.0})
            for (int k = 1; k <= 16; ++k) {
              s.q[d] = original + sign * k * 0.06 * std::numbers::pi / 180.0;
              body.constrain(s.q);
              update_subtree(body, hand.finger(g).joints.front(), s);
              const FreeHand::Touch t = hand.touch(hand.all_sensors());
              if (t.collisions == 0 && t.contacts > now.contacts) {
                now = t;
                chosen = s.q[d];
              }
            }
          s.q[d] = chosen;
          body.constrain(s.q);
          update_subtree(body, hand.finger(g).joints.front(), s);
        }
      }
    }

    // The targets are on the surface, and so are the pad and the palm point:
    // a segment beside them can end a few millimetres in. The hand backs off
    // from the product by the least that clears it (a dichotomy search, as
    // paper 001 §4.3 does for the reach), up to kMaxBackOff.
    FreeHand::Touch final_touch = hand.touch(hand.all_sensors());
    double back_off = 0.0;
    if (final_touch.collisions > 0) {
      const Eigen::Isometry3d placed = hand.world_from_wrist();
      const Eigen::Vector3d away = (hand.palm_point() - centre).normalized();
      auto clear_at = [&](double d) {
        Eigen::Isometry3d w = placed;
        w.translation() += d * away;
        hand.place(w);
        return hand.touch(hand.all_sensors()).collisions == 0;
      };
      constexpr double kMaxBackOff = 0.005;
      const std::optional<double> d = nearest_clear_offset(clear_at, 0.0, kMaxBackOff, 2e-4);
      back_off = d.value_or(0.0);
      (void)clear_at(back_off);
      final_touch = hand.touch(hand.all_sensors());
      out.active_residual = (hand.pad(f) - A).norm();
    }
    if (final_touch.collisions > 0) {
      out.outcome = GeneratedPosture::Outcome::Collides;
      std::snprintf(buf, sizeof buf, "finger %d reaches its target, but %d sensor(s) go into the product or the scene (%.1f mm deep, tolerance %.1f mm)",
                    f, final_touch.collisions, 1000 * final_touch.deepest, 1000 * tolerance);
    } else {
      out.outcome = GeneratedPosture::Outcome::Success;
      char backed[48] = "";
      if (back_off > 0.0) std::snprintf(backed, sizeof backed, ", backed off %.1f mm", 1000 * back_off);
      std::snprintf(buf, sizeof buf, "finger %d on its target (%.2f mm), %d sensor(s) touching, rolled %+.0f deg%s", f,
                    1000 * out.active_residual, final_touch.contacts, out.roll * 180.0 / std::numbers::pi, backed);
    }
    out.reason = buf;
  }
  out.world_from_wrist = hand.world_from_wrist();
  out.q = hand.state().q;
  out.world_from_body = hand.state().world_from_body;
  out.contacts = hand.contacts(hand.all_sensors());
  return out;
}

}  // namespace prehend
