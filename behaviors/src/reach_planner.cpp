// Planning a reach (paper 001 §4.3: a collision-free grasp position, found
// by search): candidate hand poses on the part, tried with the trunk upright
// and leaning, each checked for the arm reaching it, the hand clear of the
// scene there and at the pre-grasp pose, and a clear way there (sampled as it
// will run: the lean, the fingers and the IK follow the hand's progress).

#include "reach_planner.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <tuple>

#include "hand_support.h"
#include "motion_planner.h"
#include "prehend/behaviors/behaviors.h"
#include "prehend/engine/arm_ik.h"
#include "prehend/motor/finger_closing.h"

namespace prehend::detail {

namespace {

constexpr double kMaxStandoff = 0.03;  // m: farther, the fingers no longer reach round the part
constexpr double kMaxRise = 0.03;      // m a grasp pose may rise off a support it sinks into
constexpr double kPalmStandoff = 0.005;  // m a palm grasp stands off at most in the first round
constexpr int kStraightClosingSteps = 12;  // steps of the straight one


// Checks postures of the hand against the scene without moving anything:
// clear when no sensor is deeper than the tolerance in anything and none
// touches an object other than the target or a support (fingers may rest on
// the table), paper 001 §4.3: a collision-free grasp position.
class ClearanceCheck {
 public:
  ClearanceCheck(BehaviorContext& ctx, const BodyState& from, const Hand& hand, ObjectId target)
      : ctx_(ctx), hand_(hand), target_(target), scratch_(from), sensors_(ctx.actor.sensors(hand)),
        fingers_(detail::finger_dofs(hand)) {}

  /// `resting`: the hand may touch a support within the tolerance (at the
  /// grasp itself); on the way there it may not.
  bool clear(const Eigen::VectorXd& q, const std::vector<double>& finger_values, bool resting = true) {
    return blocker(q, finger_values, resting) == Blocker::None;
  }

  enum class Blocker { None, Target, Support, Other };
  /// What keeps the hand from being clear: nothing, only the target (the
  /// hand is too close to it), only a support it sinks into (the fingers
  /// below a glass's middle meet the table: support_depth() says how deep),
  /// or something else.
  Blocker blocker(const Eigen::VectorXd& q, const std::vector<double>& finger_values, bool resting = true) {
    pose(q, finger_values);
    return blocker_as_posed(resting);
  }
  /// How far the hand's sensors may move from this posture and stay clear
  /// (m, from CollisionWorld::clearance; 0 when it is clear but near
  /// something), or -1 when it is not clear (SegmentCheck::clearance).
  double free_distance(const Eigen::VectorXd& q, const std::vector<double>& finger_values, bool resting) {
    pose(q, finger_values);
    if (const double free = ctx_.world.clearance(sensors_, scratch_); free > 0.0) return free;
    return blocker_as_posed(resting) == Blocker::None ? 0.0 : -1.0;
  }
  /// The hand's sensors' centres at posture (q, finger_values), for
  /// SegmentCheck::points; sensor_groups() says which finger moves each.
  void sensor_points(const Eigen::VectorXd& q, const std::vector<double>& finger_values, std::vector<Eigen::Vector3d>& out) {
    pose(q, finger_values);
    out.clear();
    ctx_.world.sensor_positions(sensors_, scratch_, out);
  }
  /// Per sensor: its finger, -1 for the palm (sensor_fingers).
  std::vector<int> sensor_groups() const { return detail::sensor_fingers(hand_, sensors_); }
  /// How far the hand was in a support at the last blocker() (m).
  double support_depth() const { return support_depth_; }

  /// Poses the scratch body: the arm's subtree alone when nothing outside
  /// it changed since the last call (most checks of a path), else all.
  void pose(const Eigen::VectorXd& q, const std::vector<double>& finger_values) {
    const Body& body = *ctx_.actor.body;
    const JointId root = hand_.arm->joints.front();
    // The subtree's joints are consecutive, and so are their DOFs.
    const Eigen::Index begin = body.first_dof(root);
    const Eigen::Index end = body.subtree_end(root) < body.joint_count() ? body.first_dof(body.subtree_end(root))
                                                                         : body.dof_count();
    const bool outside_same = last_q_.size() == q.size() && last_q_.head(begin) == q.head(begin) &&
                              last_q_.tail(q.size() - end) == q.tail(q.size() - end);
    last_q_ = q;
    scratch_.q = q;
    for (std::size_t k = 0; k < fingers_.size(); ++k) scratch_.q[fingers_[k]] = finger_values[k];
    body.constrain(scratch_.q);
    if (outside_same) update_subtree(body, root, scratch_);
    else forward_kinematics(body, scratch_);
  }

  /// Closes each of the type's active fingers alone from `preshape` towards
  /// `closed` (finger_reaches): true when they meet the target before
  /// anything else stops them (the table under a handle lying on it, a
  /// finger touching a neighbour). A pinch needs the thumb and its active
  /// fingers; a wrap every active finger, opposed by the thumb or the palm
  /// (stricter than what the grasp calls held: a wrap on two fingers holds,
  /// but is not the grasp to plan for).
  bool closes_on_target(const Eigen::VectorXd& q, const std::vector<double>& preshape,
                        const std::vector<double>& closed, const GraspType& type) {
    last_q_.resize(0);  // the scratch body is posed anew here
    scratch_.q = q;
    for (std::size_t k = 0; k < fingers_.size(); ++k) scratch_.q[fingers_[k]] = preshape[k];
    forward_kinematics(*ctx_.actor.body, scratch_);
    const bool thumb_active = std::find(type.active_fingers.begin(), type.active_fingers.end(), 1) != type.active_fingers.end();
    const bool pinch = type.reference == GraspReference::Pinch && thumb_active;
    bool palm = false;
    if (type.palm && !pinch) {
      const SensorId palm_id = detail::palm_sensor(hand_);
      ctx_.world.query(std::span<const SensorId>(&palm_id, 1), scratch_, contacts_);
      for (const SensorContact& c : contacts_) palm = palm || c.object == target_;
    }
    const int other_fingers = static_cast<int>(type.active_fingers.size()) - (thumb_active ? 1 : 0);
    // How many of the other fingers must reach, and whether the thumb must:
    // a pinch, the thumb and every active finger (relaxed: one of them);
    // without the thumb (a hook, a press, a push), every active finger and,
    // if the type has it, the palm; a wrap, every finger opposed by the
    // thumb or the palm (relaxed, when no pose closes every finger on the
    // part: a wrap round a handle lying on the bench, whose fingertips stop
    // on the bench beside it, holds with the thumb or palm opposing two or
    // more fingers).
    const int needed = pinch       ? (relaxed_ ? std::min(1, other_fingers) : other_fingers)
                       : !thumb_active ? other_fingers
                       : relaxed_      ? std::min(2, other_fingers)
                                       : other_fingers;
    const bool thumb_needed = pinch || (thumb_active && !palm);
    if (!thumb_active && type.palm && !palm && other_fingers == 0) return false;
    // Each finger closed alone; done as soon as the answer is known (most
    // candidates fail on their first fingers).
    int reached_fingers = 0, missed_fingers = 0;
    for (int f : type.active_fingers) {
      const bool reached = finger_reaches(f, preshape, closed);
      if (f == 1) {
        if (!reached && thumb_needed) return false;
      } else if (reached) {
        ++reached_fingers;
      } else if (other_fingers - ++missed_fingers < needed) {
        return false;
      }
    }
    return reached_fingers >= needed;
  }

  /// Whether the contacts the grasp would make from the hand posture (q,
  /// shape) hold the target up: the palm's where it is, and each active
  /// finger's closed alone from there as the grasp closes it, to its end.
  /// The weight alone (the push is the grasp's own check): a pose whose
  /// contacts all push the part one way (fingers round the near half of a
  /// jar, the thumb over its top) is not one to plan for.
  bool predicted_to_hold(const Eigen::VectorXd& q, const std::vector<double>& shape,
                         const std::vector<double>& closed, const GraspType& type) {
    const SceneObject& object = ctx_.scene.objects[target_];
    pose(q, shape);
    std::vector<WrenchContact> contacts;
    DigitLimits limits(ctx_.actor.body->measurements().hand_length);
    const SensorId palm = detail::palm_sensor(hand_);
    ctx_.world.query(std::span<const SensorId>(&palm, 1), scratch_, contacts_);
    for (const SensorContact& c : contacts_)
      if (c.object == target_) {
        limits.add(hand_.side, 0, static_cast<int>(contacts.size()));
        contacts.push_back(pad_contact(ctx_.world, c, object));
      }
    for (int f : type.active_fingers) {
      (void)reaches_as_grasp(f, shape, closed, /*to_the_end=*/true);
      for (const SensorContact& c : contacts_)
        if (c.object == target_) {
          limits.add(hand_.side, f, static_cast<int>(contacts.size()));
          contacts.push_back(pad_contact(ctx_.world, c, object));
        }
      const Chain& chain = *hand_.fingers[f - 1];
      const std::size_t first = detail::finger_first_dof(hand_, f);
      for (std::size_t i = 0; i < chain.dofs.size(); ++i) scratch_.q[fingers_[first + i]] = shape[first + i];
      update_subtree(*ctx_.actor.body, chain.joints.front(), scratch_);
    }
    last_q_.resize(0);
    return holds_weight(contacts, limits.limits(), holding_load(ctx_.world, target_, object));
  }

  /// Accept wraps that close on fewer than all their fingers (see closes_on_target).
  void relax(bool relaxed) { relaxed_ = relaxed; }
  /// The hand starts in the posture (q, finger_values): what it touches
  /// there, other than the target, it may go on touching no deeper than it
  /// does there (1 um more), so that it can move away from it (a hand that
  /// has just let go of a glass, still round it).
  void start_at(const Eigen::VectorXd& q, const std::vector<double>& finger_values) {
    touched_at_start_.clear();
    pose(q, finger_values);
    ctx_.world.query(sensors_, scratch_, contacts_);
    for (const SensorContact& c : contacts_)
      if (c.object != target_) touched_at_start_[c.object] = std::max(touched_at_start_[c.object], c.depth + 1e-6);
  }
  /// Whether the hand touched nothing but the target where it started.
  bool nothing_touched_at_start() const { return touched_at_start_.empty(); }
  /// Closing fingers slide along the supports (GraspBehavior: a pinch of a
  /// part lower than the fingertips).
  void slide_on_supports(bool slides) { slides_ = slides; }

 private:
  // What blocker() says of the scratch body as it is posed now.
  Blocker blocker_as_posed(bool resting) {
    ctx_.world.query(sensors_, scratch_, contacts_);
    bool target = false;
    support_depth_ = 0.0;
    for (const SensorContact& c : contacts_) {
      const bool support = ctx_.scene.objects[c.object].support;
      if (const auto left = touched_at_start_.find(c.object); left != touched_at_start_.end() && c.depth <= left->second)
        continue;  // what the hand touched where it started, no deeper
      if (c.object == target_) {
        target = target || c.state == ContactState::Collide;
      } else if (resting && support) {
        // Resting on it, with half the tolerance left for the arm's tracking.
        if (c.depth > 0.5 * ctx_.world.tolerance()) support_depth_ = std::max(support_depth_, c.depth);
      } else {
        return Blocker::Other;
      }
    }
    if (target) return Blocker::Target;
    return support_depth_ > 0.0 ? Blocker::Support : Blocker::None;
  }

  // Whether finger f, closed alone from the pre-shape with the rest of the
  // scratch body as it is, meets the target before a neighbour or the
  // support stops it: closed as the grasp closes it (FingerClosing, in the
  // grasp's steps) and, unless it slides along the support, also along the
  // straight path in joint space. The grasp closes again after drawing the
  // palm in, which the first alone does not foresee: of the synthesised
  // and scenario tasks, a pose both accept is one the grasp holds.
  bool finger_reaches(int f, const std::vector<double>& preshape, const std::vector<double>& closed) {
    const bool reached = (slides_ || reaches_straight(f, preshape, closed)) && reaches_as_grasp(f, preshape, closed);
    const Chain& chain = *hand_.fingers[f - 1];
    const std::size_t first = detail::finger_first_dof(hand_, f);
    for (std::size_t i = 0; i < chain.dofs.size(); ++i) scratch_.q[fingers_[first + i]] = preshape[first + i];
    update_subtree(*ctx_.actor.body, chain.joints.front(), scratch_);
    return reached;
  }

  // Poses finger f at `values` (its DOFs) and queries its sensors into contacts_.
  void pose_finger(int f, std::span<const double> values) {
    const Body& body = *ctx_.actor.body;
    const Chain& chain = *hand_.fingers[f - 1];
    const std::size_t first = detail::finger_first_dof(hand_, f);
    for (std::size_t i = 0; i < chain.dofs.size(); ++i) scratch_.q[fingers_[first + i]] = values[i];
    body.constrain(scratch_.q);  // the next step sets this finger's values anew
    update_subtree(body, chain.joints.front(), scratch_);  // only this finger moved
    const std::array<SensorId, 4> sensors = detail::finger_sensors(hand_, f);
    ctx_.world.query(sensors, scratch_, contacts_);
  }

  // Along the straight path in joint space, stopped by anything too deep or
  // by touching a neighbour.
  bool reaches_straight(int f, const std::vector<double>& preshape, const std::vector<double>& closed) {
    const std::size_t first = detail::finger_first_dof(hand_, f), count = hand_.fingers[f - 1]->dofs.size();
    std::vector<double> values(count);
    for (int step = 1; step <= kStraightClosingSteps; ++step) {
      const double t = double(step) / kStraightClosingSteps;
      for (std::size_t i = 0; i < count; ++i) values[i] = preshape[first + i] + t * (closed[first + i] - preshape[first + i]);
      pose_finger(f, values);
      bool reached = false;
      for (const SensorContact& c : contacts_) {
        if (c.object == target_) reached = true;
        else if (c.state == ContactState::Collide || !ctx_.scene.objects[c.object].support) return false;
      }
      if (reached) return true;
    }
    return false;
  }

  // As the grasp closes it: FingerClosing, with the depths CloseFingerProgram
  // allows (kRestingShare of the tolerance; along the table it slides on,
  // the tolerance), stopped by touching a neighbour.
  // `to_the_end`: on until every joint has stopped, with contacts_ what the
  // finger touches there.
  bool reaches_as_grasp(int f, const std::vector<double>& preshape, const std::vector<double>& closed,
                        bool to_the_end = false) {
    const Body& body = *ctx_.actor.body;
    const Chain& chain = *hand_.fingers[f - 1];
    const std::size_t first = detail::finger_first_dof(hand_, f), count = chain.dofs.size();
    const std::array<SensorId, 4> sensors = detail::finger_sensors(hand_, f);
    std::vector<int> joint_of;
    for (DofId d : chain.dofs)
      joint_of.push_back(static_cast<int>(std::find(chain.joints.begin(), chain.joints.end(), body.dof_joint(d)) -
                                          chain.joints.begin()));
    FingerClosing closing(std::vector<double>(preshape.begin() + first, preshape.begin() + first + count),
                          std::vector<double>(closed.begin() + first, closed.begin() + first + count),
                          std::move(joint_of), static_cast<int>(chain.joints.size()));
    if (slides_) closing.slide_on_supports();
    auto depth_at = [&](std::span<const double> v) {
      pose_finger(f, v);
      FingerClosing::Depth depth = FingerClosing::Depth::Within;
      for (const SensorContact& c : contacts_) {
        const bool support = c.object != target_ && ctx_.scene.objects[c.object].support;
        if (c.depth <= (support && slides_ ? 1.0 : kRestingShare) * ctx_.world.tolerance()) continue;
        if (!support) return FingerClosing::Depth::TooDeep;
        depth = FingerClosing::Depth::IntoSupport;
      }
      return depth;
    };
    static constexpr int kSensorJoint[] = {0, 1, 2, 2};  // the chain joint each sensor is on (grasp.cpp)
    // In the grasp's own steps: a fingertip sliding onto a 2 mm rim gets
    // there or not by fractions of a millimetre.
    const double step = ctx_.dt / GraspBehavior::Params{}.duration;
    std::vector<double> values(count);
    bool reached = false;
    while ((!reached || to_the_end) && closing.advance(step, depth_at)) {
      closing.values(values);
      pose_finger(f, values);
      for (const SensorContact& c : contacts_) {
        if (c.object == target_) {
          reached = true;
          closing.stop_through(kSensorJoint[std::find(sensors.begin(), sensors.end(), c.sensor) - sensors.begin()]);
        } else if (!ctx_.scene.objects[c.object].support) {
          return false;  // a finger touching a neighbour would drag over it
        }
      }
    }
    if (to_the_end) {
      closing.values(values);
      pose_finger(f, values);
    }
    return reached;
  }

  BehaviorContext& ctx_;
  const Hand& hand_;
  ObjectId target_;
  BodyState scratch_;
  std::vector<SensorId> sensors_;
  std::vector<DofId> fingers_;
  std::vector<SensorContact> contacts_;
  std::map<ObjectId, double> touched_at_start_;  // object: the deepest the hand may be in it (m)
  double support_depth_ = 0.0;
  Eigen::VectorXd last_q_;  // what pose() was last given
  bool relaxed_ = false;
  bool slides_ = false;
};

Eigen::Isometry3d lerp(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double u) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = (1.0 - u) * a.translation() + u * b.translation();
  out.linear() = Eigen::Quaterniond(a.linear()).slerp(u, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  return out;
}

// What plan_way needs: the check, the body now and leaned, the arm's IK,
// the DOFs of the trunk and fingers, the finger postures, and the arm's
// pre-grasp posture with the two poses of the approach.
struct WayQuery {
  ClearanceCheck& check;
  const Body& body;
  const BodyState& now;
  const BodyState& leaned;
  const ArmIk& ik;
  const std::vector<DofId>& spine;
  const std::vector<DofId>& fingers;
  const std::vector<double>& current, &wide, &preshape;
  const Eigen::VectorXd& q_pre;
  const Eigen::Isometry3d& pre, &grasp;
  const Eigen::VectorXd& levers;  ///< per DOF of the path: how far a hand sensor may be from its axis (m)
  const std::vector<int>& groups;  ///< per DOF of the path: -1 arm and trunk, else its finger (SegmentCheck)
  double max_step;                ///< m a sensor may move between two checked postures
  std::uint32_t seed;
  bool use_planner = false;  ///< whether the motion planner may be asked when the cheap ways are blocked
  bool planned = false;      ///< out: the transport needed the motion planner
};

constexpr int kApproachSamples = 8;
// The pieces the reach's progress is shared out over: about this much of
// the hand's travel, or of the largest joint turn.
constexpr double kPieceLength = 0.02;  // m
constexpr double kPieceTurn = 2.0 * kDeg;

// What leaning the trunk by `lean` degrees costs a candidate (in the units of
// GraspTarget::cost, radians of palm direction): little for the first tens
// of degrees, as people lean over a counter, then steeply more.
double lean_cost(double lean) { return 0.006 * lean + 0.0002 * lean * lean; }
constexpr std::size_t kPlannerCandidates = 6;  // candidates the motion planner is tried on

// The reach as one path in joint space over the arm's DOFs, the trunk's and
// the fingers' (in that order): from the posture now to the pre-grasp
// posture, the fingers opening to wide by three quarters of the way, then in
// along the approach, the fingers going to the pre-shape. Every posture the
// path passes is checked as the program will take it; none when it is not
// clear.
std::optional<JointPath> plan_way(WayQuery& w) {
  const std::vector<DofId>& arm = w.ik.chain().dofs;
  const std::size_t na = arm.size(), ns = w.spine.size(), nf = w.fingers.size();
  const Eigen::Index n = static_cast<Eigen::Index>(na + ns + nf);
  auto full = [&](const Eigen::VectorXd& q, const std::vector<double>& fingers) {
    Eigen::VectorXd x(n);
    for (std::size_t k = 0; k < na; ++k) x[k] = q[arm[k]];
    for (std::size_t k = 0; k < ns; ++k) x[na + k] = q[w.spine[k]];
    for (std::size_t k = 0; k < nf; ++k) x[na + ns + k] = fingers[k];
    return x;
  };
  Eigen::VectorXd body_q = w.now.q;
  std::vector<double> finger_values(nf);
  auto posed = [&](const Eigen::VectorXd& x) -> const Eigen::VectorXd& {
    for (std::size_t k = 0; k < na; ++k) body_q[arm[k]] = x[k];
    for (std::size_t k = 0; k < ns; ++k) body_q[w.spine[k]] = x[na + k];
    for (std::size_t k = 0; k < nf; ++k) finger_values[k] = x[na + ns + k];
    return body_q;
  };
  // On the way nothing is touched; at the end of the approach the hand may
  // rest on the support.
  // A check of segments whose postures are clear as ClearanceCheck says
  // (`resting`: on the support within half the tolerance), skipping ahead
  // by the hand's free distance.
  auto segment_check = [&](bool resting) {
    std::function<double(const Eigen::VectorXd&)> free = [&, resting](const Eigen::VectorXd& x) {
      return w.check.free_distance(posed(x), finger_values, resting);
    };
    SegmentCheck c{[free](const Eigen::VectorXd& x) { return free(x) >= 0.0; }, w.levers, w.groups, w.max_step, free};
    c.points = [&](const Eigen::VectorXd& x, std::vector<Eigen::Vector3d>& out) {
      w.check.sensor_points(posed(x), finger_values, out);
    };
    c.point_groups = w.check.sensor_groups();
    return c;
  };
  const SegmentCheck on_way = segment_check(false);

  // The approach from a pre-grasp posture: IK along the straight line,
  // tracked from it, the fingers going from wide to the pre-shape; empty
  // when the arm cannot follow it or it is not clear.
  // The hand may come to rest on the support over the second half of the
  // approach, within half the tolerance (ClearanceCheck::blocker): a hand
  // coming in along the counter to a mug's handle slides its little finger
  // on it, as a person's does.
  const SegmentCheck resting = segment_check(true);
  auto approach_from = [&](const Eigen::VectorXd& q_pre) {
    std::vector<Eigen::VectorXd> approach{full(q_pre, w.wide)};
    IkOptions track;
    track.max_attempts = 1;
    Eigen::VectorXd q = q_pre;
    std::vector<double> fingers(nf);
    for (int k = 1; k <= kApproachSamples; ++k) {
      const double u = double(k) / kApproachSamples;
      if (!w.ik.solve(w.leaned, lerp(w.pre, w.grasp, u), q, track).converged()) return std::vector<Eigen::VectorXd>{};
      for (std::size_t i = 0; i < nf; ++i) fingers[i] = w.wide[i] + u * (w.preshape[i] - w.wide[i]);
      approach.push_back(full(q, fingers));
    }
    for (std::size_t k = 0; k + 1 < approach.size(); ++k) {
      const bool second_half = 2 * (k + 1) >= approach.size();
      if (!(second_half ? resting : on_way).clear(approach[k], approach[k + 1])) return std::vector<Eigen::VectorXd>{};
    }
    return approach;
  };
  const std::vector<Eigen::VectorXd> approach = approach_from(w.q_pre);
  if (approach.empty()) return std::nullopt;

  // The whole path over a transport (waypoints over the arm and trunk):
  // the fingers open to wide by three quarters of it, the approach follows.
  // The progress shared out by the wrist's own travel: each segment cut
  // into pieces of about kPieceLength of the hand's travel or kPieceTurn of
  // joint turn (the same straight segments, so the same checked postures),
  // each piece as long as the wrist moves in the world with the trunk as it
  // is there, or 3 cm per radian of the largest joint turn where that is
  // more (the arm settling its swivel moves the joints, not the wrist: it
  // still takes time; more makes the hand pause mid-reach, a second speed
  // peak). The wrist's speed then follows the program's profile, its peak
  // where the profile puts it (along a segment straight in joint space the
  // hand moves unevenly).
  BodyState timing_state = w.now;
  const JointId wrist = w.ik.chain().joints.back();
  auto wrist_at = [&](const Eigen::VectorXd& x) {
    timing_state.q = posed(x);
    update_ancestors(w.body, wrist, timing_state);
    return Eigen::Vector3d(timing_state.world_from_joint[wrist].translation());
  };
  auto piece_length = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::Vector3d& wrist_a,
                          const Eigen::Vector3d& wrist_b) {
    return std::max((wrist_b - wrist_a).norm(), 0.03 * (b.head(na + ns) - a.head(na + ns)).cwiseAbs().maxCoeff());
  };
  // `approach_begin`: the waypoint where the approach begins, then the piece.
  auto time_by_hand_travel = [&](std::vector<Eigen::VectorXd>& waypoints, std::vector<double>& lengths,
                                 std::size_t& approach_begin) {
    std::vector<Eigen::VectorXd> fine{waypoints.front()};
    std::vector<double> fine_lengths;
    Eigen::Vector3d last = wrist_at(waypoints.front());
    std::size_t fine_begin = 0;
    for (std::size_t k = 0; k + 1 < waypoints.size(); ++k) {
      if (k == approach_begin) fine_begin = fine.size() - 1;
      const double segment_turn = (waypoints[k + 1].head(na + ns) - waypoints[k].head(na + ns)).cwiseAbs().maxCoeff();
      const int pieces = std::clamp(
          static_cast<int>(std::ceil(std::max(lengths[k] / kPieceLength, segment_turn / kPieceTurn))), 1, 32);
      for (int i = 1; i <= pieces; ++i) {
        Eigen::VectorXd x = waypoints[k] + (double(i) / pieces) * (waypoints[k + 1] - waypoints[k]);
        const Eigen::Vector3d at = wrist_at(x);
        fine_lengths.push_back(piece_length(fine.back(), x, last, at));
        fine.push_back(std::move(x));
        last = at;
      }
    }
    waypoints = std::move(fine);
    lengths = std::move(fine_lengths);
    approach_begin = fine_begin;
  };
  // The path's corners rounded: where the transport turns at a via point or
  // into the approach, and where a tracked arm settled its swivel quickly
  // (Flash & Hogan 1985: a reach round something is a smooth curve, its
  // speed one bell). Every interior posture is its neighbours' average
  // under a Gaussian of four of the ~2 cm pieces, the start and the
  // approach's second half held; kept when every segment is clear as the
  // path's were, else the path as it was. The pieces' lengths follow the
  // wrist again.
  auto round_corners = [&](std::vector<Eigen::VectorXd>& waypoints, std::vector<double>& lengths,
                           std::size_t approach_begin) {
    constexpr Eigen::Index kSmoothing = 4;  // pieces: the Gaussian's sigma, about 8 cm of the hand's travel
    // The approach's second half, where the hand closes in on the part and
    // may rest on the support, is straight already: it is held as it was
    // checked, and only what moved is checked again.
    const std::size_t held_from = (approach_begin + waypoints.size()) / 2;
    // Columns are postures; outside the held ends the path is continued by
    // its point reflection through them, so that they stay where they are.
    const Eigen::Index end_at = static_cast<Eigen::Index>(held_from), dims = waypoints.front().size();
    const Eigen::Index radius = std::min<Eigen::Index>(3 * kSmoothing, end_at);
    Eigen::MatrixXd extended(dims, end_at + 1 + 2 * radius);
    for (Eigen::Index i = -radius; i <= end_at + radius; ++i) {
      const auto at = [&](Eigen::Index k) -> const Eigen::VectorXd& { return waypoints[static_cast<std::size_t>(k)]; };
      extended.col(i + radius) = i < 0 ? Eigen::VectorXd(2.0 * at(0) - at(-i))
                                 : i > end_at ? Eigen::VectorXd(2.0 * at(end_at) - at(2 * end_at - i))
                                            : at(i);
    }
    Eigen::VectorXd kernel(2 * radius + 1);
    for (Eigen::Index j = -radius; j <= radius; ++j)
      kernel[j + radius] = std::exp(-0.5 * double(j * j) / double(kSmoothing * kSmoothing));
    kernel /= kernel.sum();
    std::vector<Eigen::VectorXd> smooth = waypoints;
    for (Eigen::Index k = 1; k < end_at; ++k) smooth[static_cast<std::size_t>(k)] = extended.middleCols(k, 2 * radius + 1) * kernel;
    for (std::size_t k = 0; k < held_from; ++k)
      if (!on_way.clear(smooth[k], smooth[k + 1])) return;
    std::vector<double> smooth_lengths;
    Eigen::Vector3d last = wrist_at(smooth.front());
    for (std::size_t k = 1; k < smooth.size(); ++k) {
      const Eigen::Vector3d at = wrist_at(smooth[k]);
      smooth_lengths.push_back(piece_length(smooth[k - 1], smooth[k], last, at));
      last = at;
    }
    waypoints = std::move(smooth);
    lengths = std::move(smooth_lengths);
  };
  // Each segment's length is the hand's travel (and 3 cm per radian of
  // turn), so that the progress moves the hand with a bell-shaped speed.
  const Eigen::Index nt = static_cast<Eigen::Index>(na + ns);
  // The transport is checked before the approach is made (of a via
  // point's tries, most fail on the transport: the approach's IK and checks
  // would be lost); `approach_of` makes it, empty when it is not clear.
  auto assemble = [&](std::vector<Eigen::VectorXd> transport, const auto& approach_of,
                      std::vector<Eigen::VectorXd>& waypoints, std::vector<double>& lengths) {
    if (transport.size() == 2)  // a waypoint at three quarters, where the fingers are wide
      transport.insert(transport.begin() + 1, transport[0] + 0.75 * (transport[1] - transport[0]));
    std::vector<Eigen::Isometry3d> hand;
    Eigen::VectorXd x(n);
    for (std::size_t i = 0; i < nf; ++i) x[na + ns + i] = w.wide[i];
    for (const Eigen::VectorXd& t : transport) {
      x.head(nt) = t;
      hand.push_back(w.ik.tool_pose(w.leaned, posed(x)));
    }
    // (The poses are for the leaned trunk: close enough for sharing out the time.)
    // A segment where the joints turn much and the hand little (the arm
    // settling its swivel) still takes time: 3 cm per radian of the largest
    // joint turn, so no joint jumps in a tick.
    lengths.clear();
    auto add_length = [&](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, const Eigen::VectorXd& qa,
                          const Eigen::VectorXd& qb) {
      const PoseError e = pose_error(a, b);
      lengths.push_back(std::max(e.position + 0.01 * e.orientation, 0.03 * (qb - qa).cwiseAbs().maxCoeff()));
    };
    for (std::size_t k = 1; k < transport.size(); ++k) add_length(hand[k - 1], hand[k], transport[k - 1], transport[k]);
    double total = 0.0, travelled = 0.0;
    for (double length : lengths) total += length;
    waypoints.clear();
    for (std::size_t k = 0; k < transport.size(); ++k) {
      if (k > 0) travelled += lengths[k - 1];
      const double b = total > 0.0 ? std::min(1.0, travelled / (0.75 * total)) : 1.0;
      x.head(nt) = transport[k];
      for (std::size_t i = 0; i < nf; ++i) x[na + ns + i] = w.current[i] + b * (w.wide[i] - w.current[i]);
      waypoints.push_back(x);
    }
    for (std::size_t k = 0; k + 1 < waypoints.size(); ++k)
      if (!on_way.clear(waypoints[k], waypoints[k + 1])) return false;
    const std::vector<Eigen::VectorXd>& approach = approach_of();
    if (approach.empty()) return false;
    Eigen::VectorXd last_q = transport.back();
    std::size_t approach_begin = waypoints.size() - 1;
    for (std::size_t k = 1; k < approach.size(); ++k) {
      hand.push_back(w.ik.tool_pose(w.leaned, posed(approach[k])));
      add_length(hand[hand.size() - 2], hand.back(), last_q, approach[k].head(nt));
      last_q = approach[k].head(nt);
      waypoints.push_back(approach[k]);
    }
    time_by_hand_travel(waypoints, lengths, approach_begin);
    round_corners(waypoints, lengths, approach_begin);
    return true;
  };

  // Straight there in joint space when that is clear; else the hand along
  // straight lines to the pre-grasp pose, over a via point raised above
  // the way (up from the hanging arm over a table's edge: most reaches),
  // the arm tracking it by IK, the trunk leaning on the same progress...
  const Eigen::VectorXd from = full(w.now.q, w.current).head(nt), to = approach.front().head(nt);
  std::vector<Eigen::VectorXd> waypoints;
  std::vector<double> lengths;
  auto the_approach = [&]() -> const std::vector<Eigen::VectorXd>& { return approach; };
  if (assemble({from, to}, the_approach, waypoints, lengths)) return JointPath(std::move(waypoints), lengths);
  {
    IkOptions track;
    track.max_attempts = 1;
    const Eigen::Isometry3d start_pose = w.ik.tool_pose(w.now, w.now.q);
    // Via points 60% of the way, then early on (up first, for a hand that
    // starts below the table's edge), then straight up from where it is (a
    // hand that has just let go of a glass, still round it).
    static constexpr std::pair<double, double> kVias[] = {{0.0, 0.0},  {0.6, 0.06}, {0.6, 0.12}, {0.6, 0.2},
                                                          {0.25, 0.06}, {0.25, 0.12}, {0.25, 0.2}, {0.0, 0.12},
                                                          {0.0, 0.2}};
    for (const auto& [at, lift] : kVias) {
      std::vector<Eigen::Isometry3d> legs{start_pose};
      if (lift > 0.0) {
        Eigen::Isometry3d via = lerp(start_pose, w.pre, at);
        via.translation().y() = std::max(via.translation().y(), w.pre.translation().y()) + lift;
        legs.push_back(via);
      }
      legs.push_back(w.pre);
      std::vector<double> leg_length;
      double total = 0.0;
      for (std::size_t k = 1; k < legs.size(); ++k) {
        const PoseError e = pose_error(legs[k - 1], legs[k]);
        leg_length.push_back(e.position + 0.01 * e.orientation);
        total += leg_length.back();
      }
      std::vector<Eigen::VectorXd> tracked{from};
      BodyState base = w.now;
      Eigen::VectorXd q = w.now.q;
      double done = 0.0;
      bool followed = true;
      constexpr int kSamplesPerLeg = 24;
      for (std::size_t leg = 1; leg < legs.size() && followed; ++leg) {
        for (int k = 1; k <= kSamplesPerLeg && followed; ++k) {
          const double f = total > 0.0 ? (done + leg_length[leg - 1] * k / kSamplesPerLeg) / total : 1.0;
          for (std::size_t i = 0; i < ns; ++i)
            base.q[w.spine[i]] = w.now.q[w.spine[i]] + f * (w.leaned.q[w.spine[i]] - w.now.q[w.spine[i]]);
          w.ik.pose_base(w.body, base);
          for (DofId d : w.spine) q[d] = base.q[d];
          followed = w.ik.solve(base, lerp(legs[leg - 1], legs[leg], double(k) / kSamplesPerLeg), q, track).converged();
          tracked.push_back(full(q, w.current).head(nt));
          // A sample where the arm flips to another IK branch (a joint
          // turning more than 10 deg between two samples) is no way to
          // follow; but the hanging arm is at a singularity, where the first
          // samples settle its swivel (the time shared out below lets the
          // shoulder turn there without jumping).
          const bool settling = leg == 1 && k <= kSamplesPerLeg / 4;
          followed = followed &&
                     (tracked.back() - tracked[tracked.size() - 2]).cwiseAbs().maxCoeff() < (settling ? 40.0 : 10.0) * kDeg;
        }
        done += leg_length[leg - 1];
      }
      if (!followed) continue;
      // The approach starts where the tracking ended (the arm's swivel may
      // differ from the pre-grasp posture's).
      Eigen::VectorXd q_end = w.q_pre;
      for (Eigen::Index k = 0; k < nt; ++k) {
        const DofId d = k < static_cast<Eigen::Index>(na) ? arm[k] : w.spine[k - na];
        q_end[d] = tracked.back()[k];
      }
      std::vector<Eigen::VectorXd> from_end;
      auto approach_from_end = [&]() -> const std::vector<Eigen::VectorXd>& { return from_end = approach_from(q_end); };
      if (assemble(tracked, approach_from_end, waypoints, lengths)) return JointPath(std::move(waypoints), lengths);
    }
  }

  if (!w.use_planner) return std::nullopt;
  // ... else round what is in the way: the transport over the arm and
  // trunk, each posture checked with the fingers as they are now, half open
  // and wide, since they open on the way.
  JointSpaceQuery transport;
  transport.start = from;
  transport.goal = to;
  std::vector<DofId> transport_dofs = arm;
  transport_dofs.insert(transport_dofs.end(), w.spine.begin(), w.spine.end());
  transport.limits_of(w.body, transport_dofs);
  transport.levers = w.levers.head(nt);
  transport.groups.assign(static_cast<std::size_t>(nt), -1);
  transport.max_step = w.max_step;
  transport.seed = w.seed;
  transport.clearance = [&](const Eigen::VectorXd& t) {
    Eigen::VectorXd x(n);
    x.head(nt) = t;
    double free = std::numeric_limits<double>::infinity();
    for (double b : {0.0, 0.5, 1.0}) {
      for (std::size_t i = 0; i < nf; ++i) x[na + ns + i] = w.current[i] + b * (w.wide[i] - w.current[i]);
      free = std::min(free, w.check.free_distance(posed(x), finger_values, false));
      if (free < 0.0) return -1.0;
    }
    return free;
  };
  transport.valid = [&](const Eigen::VectorXd& t) { return transport.clearance(t) >= 0.0; };
  const JointSpacePath way = plan_joint_path(transport);
  if (!way.found() || !assemble(way.waypoints, the_approach, waypoints, lengths)) return std::nullopt;
  w.planned = true;
  return JointPath(std::move(waypoints), lengths);
}

}  // namespace

std::string ReachPlan::describe() const {
  std::string d = target.describe();
  if (planned) d += ", round what was in the way (motion planner)";
  if (lean > 0) d += ", leaning forward " + std::to_string(static_cast<int>(lean)) + " deg";
  if (twist != 0)
    d += ", the trunk turned " + std::to_string(static_cast<int>(std::abs(twist))) + " deg to the " + (twist > 0 ? "left" : "right");
  if (thumb_variant > 0) d += ", thumb placement " + std::to_string(thumb_variant);
  if (opening > 0) d += ", pre-shape opened " + std::to_string(static_cast<int>(opening * 100)) + "% towards wide";
  return d;
}

namespace {

// plan_reach's search; `foresee_hold`: only poses whose grasp would hold the
// part up (ClearanceCheck::predicted_to_hold) for a part this hand lifts
// alone; `slipping` counts the poses turned down for that alone.
ReachPlan search_reach(BehaviorContext& ctx, const BodyState& from, const Hand& hand, const SceneObject& object,
                       const GraspPart& part, const GraspType& type, double approach_distance,
                       std::optional<TrunkLean> only_trunk, TrunkUse trunk, bool may_turn, bool foresee_hold,
                       int& slipping) {
  ReachPlan plan;
  const Body& body = *ctx.actor.body;
  const char side = hand.side;
  const BodyState& now = from;
  // The type's postures, then its other thumb placements; each also with the
  // pre-shape opened half and all the way to wide, for parts thinner than the
  // pre-shape expects (a hammer's handle), paper 001 §4.3: the hand opens
  // wider than the part.
  struct Variant {
    int thumb;
    double opening;
    HandPostures postures;
  };
  std::vector<Variant> variants;
  for (double opening : {0.0, 0.5, 1.0})
    for (int v = 0; v <= static_cast<int>(type.thumb_variants.size()); ++v) {
      variants.push_back({v, opening, hand_postures(body, side, type, v, opening)});
    }
  std::vector<double> current;
  const std::vector<DofId> finger_dofs = detail::finger_dofs(hand);
  for (DofId d : finger_dofs) current.push_back(now.q[d]);
  ClearanceCheck check(ctx, now, hand, ctx.world.object_id(object.name));
  // A grasp that lifts the part with this hand alone (a two-handed one,
  // whose first reach may not turn, is judged on both hands' contacts).
  const bool lifted_alone = foresee_hold && type.holds && !object.fixed && !object.support && may_turn;
  const bool flat_pinch = type.reference == GraspReference::Pinch && lower_than_fingertips(body, side, object, part);
  check.slide_on_supports(fingertips_slide(body, side, object, part, type));
  check.start_at(now.q, current);
  IkOptions start;
  start.max_attempts = 3;
  // A candidate pose is first tried from the current posture alone: of the
  // example plans' ~1,000 candidate solves, none that failed from there was
  // reached by the restarts, and the failures are most of the planner's
  // time. Only when no candidate works are the failed ones tried again with
  // restarts (the comfortable posture and a fixed one).
  IkOptions first_try = start;
  first_try.max_attempts = 1;
  first_try.stall_iterations = 3;
  std::vector<char> ik_failed;
  IkOptions track;
  track.max_attempts = 1;

  // The first candidate whose grasp and pre-grasp poses the arm reaches with
  // the hand clear of the scene, and a path to them that stays clear;
  // upright first, then leaning forward a little, as people do over a counter.
  // The trunk's DOFs a lean moves (lean_shares), and those a path moves:
  // the hinge only for the hip hinge's leans, or back from one.
  const std::vector<DofId> spine = trunk_flexion_dofs(body, true);
  const std::vector<DofId> spine_moved = detail::trunk_dofs_moved_from(body, now.q);
  const bool bent = detail::hinge_bent(body, now.q);
  const std::array<DofId, 2> twist_dofs = detail::trunk_twist_dofs(body);
  std::vector<DofId> spine_twisted = spine_moved;  // a path that twists the trunk
  for (DofId d : twist_dofs)
    if (std::find(spine_twisted.begin(), spine_twisted.end(), d) == spine_twisted.end()) spine_twisted.push_back(d);
  const HandLevers hand_levers = hand_sensor_levers(body, now, hand, spine_moved, true);
  const HandLevers hinged_levers = hand_sensor_levers(body, now, hand, spine, true);
  const HandLevers twisted_levers = hand_sensor_levers(body, now, hand, spine_twisted, true);
  double best_residual = 1e9;
  std::string best_reason = "no grasp pose found";  // replaced below
  int reachable = 0, blocked_at = 0, blocked_closing = 0, blocked_pre = 0, blocked_path = 0;
  std::vector<Eigen::Isometry3d> path;
  // Candidates of every lean, most natural first; leaning costs a little.
  // Up to 80 deg in the spine (lean_shares), then up to 60 more from the
  // hips: a person leaning over a table's far side, or a tall one down to
  // a low table.
  static constexpr double kAllLeans[] = {0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 95.0, 110.0, 125.0, 140.0};
  std::vector<double> kLeans;
  for (double lean : kAllLeans)
    if (lean <= detail::kSpineLean || spine.size() > 2) kLeans.push_back(lean);  // a body without the hinge stops at 80
  if (only_trunk) kLeans = {only_trunk->lean};
  const int kSpineLeans = static_cast<int>(std::count_if(kLeans.begin(), kLeans.end(), [](double l) { return l <= detail::kSpineLean; }));
  const int kUntwisted = static_cast<int>(kLeans.size());
  // Then, for a part across the body from the hand (a right hand reaching
  // left of the midline), the spine's leans with the trunk turned towards
  // it by 20 or 40 deg, as people turn to reach across: searched where the
  // spine's leans alone get the arm to no pose, before bending from the
  // hips. A two-handed take's second reach takes the first's lean and turn.
  std::vector<double> kTwists(kLeans.size(), 0.0);  // deg, + to the left
  if (only_trunk) kTwists = {only_trunk->twist};
  const double across = (now.world_from_body.inverse() * object.world_from_object.translation()).x();  // + left
  if (!only_trunk && may_turn && (side == 'r' ? across > 0.0 : across < 0.0))
    for (double twist : {20.0, 40.0})
      for (int l = 0; l < kSpineLeans; ++l) {
        kTwists.push_back(side == 'r' ? twist : -twist);
        kLeans.push_back(kLeans[static_cast<std::size_t>(l)]);
      }
  const int kLeanCount = static_cast<int>(kLeans.size());
  std::vector<BodyState> leaned_states;
  // Candidates are (cost, pose, lean) keys, cheapest first, equal costs in
  // lean then pose order. The poses come sorted by cost and a lean adds the
  // same to each, so the lists are merged as they are consumed: of
  // thousands of candidates, a few dozen are ever looked at.
  struct Candidate {
    double cost;
    int pose, lean;
  };
  // The candidate poses depend on the part, not on the lean: made once.
  const std::vector<GraspTarget> poses = grasp_candidates(body, now, side, object, part, type);
  assert(std::is_sorted(poses.begin(), poses.end(), [](const auto& a, const auto& b) { return a.cost < b.cost; }));
  for (int l = 0; l < kLeanCount; ++l) {
    BodyState state = now;
    const std::vector<double> shares = detail::lean_shares(spine, kLeans[l]);
    for (std::size_t k = 0; k < spine.size(); ++k) state.q[spine[k]] = now.q[spine[k]] + shares[k];
    if (kTwists[l] != 0.0) {
      const std::array<double, 2> turn = detail::twist_shares(kTwists[l]);
      for (std::size_t k = 0; k < twist_dofs.size(); ++k) state.q[twist_dofs[k]] = turn[k];
    }
    body.constrain(state.q);
    forward_kinematics(body, state);
    leaned_states.push_back(std::move(state));
  }
  std::vector<std::size_t> cursor(kLeans.size(), 0);
  // The leans a search draws from: the spine's first, the hip hinge's only
  // where none of those gets the hand there (a person bends from the hips
  // for a low table, not for a glass within reach), the twisted ones
  // between (searches, below).
  int first_lean = 0, end_lean = kSpineLeans;
  auto next_candidate = [&](Candidate& out) {
    int best = -1;
    double best_cost = 0.0;
    for (int l = first_lean; l < end_lean; ++l) {
      if (cursor[l] == poses.size()) continue;
      const double cost = poses[cursor[l]].cost + lean_cost(kLeans[l]) + lean_cost(std::abs(kTwists[l]));
      if (best < 0 || cost < best_cost) {
        best = l;
        best_cost = cost;
      }
    }
    if (best < 0) return false;
    out = {best_cost, static_cast<int>(cursor[best]++), best};
    return true;
  };
  std::vector<Candidate> tried;  // in the order the first pass met them
  // A candidate clear at the grasp and pre-grasp poses, and the way to it.
  struct WayTarget {
    GraspTarget c;
    int variant, lean;
    Eigen::VectorXd q_pre;
    Eigen::Isometry3d pre;
    std::uint32_t seed;
  };
  std::size_t planner_tries = 0;
  auto try_way = [&](const WayTarget& d, bool use_planner) {
    const ArmIk ik(body, *hand.arm, d.c.wrist_from_tool);
    const HandPostures& postures = variants[d.variant].postures;
    const bool hinged = kLeans[d.lean] > detail::kSpineLean || bent;
    const bool twisted = kTwists[d.lean] != 0.0;
    const std::vector<DofId>& path_spine = hinged ? spine : twisted ? spine_twisted : spine_moved;
    const HandLevers& levers = hinged ? hinged_levers : twisted ? twisted_levers : hand_levers;
    WayQuery way_query{check, body, now, leaned_states[d.lean], ik, path_spine, finger_dofs, current, postures.wide,
                       postures.preshape, d.q_pre, d.pre, d.c.world_from_tool, levers.levers, levers.groups,
                       ctx.world.tolerance(), d.seed, use_planner};
    std::optional<JointPath> way = plan_way(way_query);
    if (!way) return false;
    path = {d.pre, d.c.world_from_tool};
    plan.trajectory = std::move(*way);
    plan.dofs = hand.arm->dofs;
    plan.dofs.insert(plan.dofs.end(), path_spine.begin(), path_spine.end());
    plan.dofs.insert(plan.dofs.end(), finger_dofs.begin(), finger_dofs.end());
    plan.planned = way_query.planned;
    plan.target = d.c;
    plan.thumb_variant = variants[d.variant].thumb;
    plan.opening = variants[d.variant].opening;
    plan.lean = kLeans[d.lean];
    plan.twist = kTwists[d.lean];
    --blocked_path;
    return true;
  };
  // Two rounds: first every finger on the part; only when no pose has
  // that, poses raised off the support at any stand-off, flatter openings
  // over it, and wraps whose other fingers rest on the support. Both with
  // the spine's leans, then, when the arm reaches no pose with those, both
  // with the trunk turned (a part across the body), then both with the hip
  // hinge's (the reported counts are the last round's that reached a pose).
  enum class Leans { Spine, Hinge, Twisted };
  struct Search {
    Leans leans;
    int round;
  };
  std::vector<Search> searches;
  if (trunk != TrunkUse::HipHinge) {
    searches = {{Leans::Spine, 0}, {Leans::Spine, 1}};
    if (kUntwisted < kLeanCount) searches.insert(searches.end(), {{Leans::Twisted, 0}, {Leans::Twisted, 1}});
  }
  if (trunk != TrunkUse::SpineAndTwist && kSpineLeans < kUntwisted)
    searches.insert(searches.end(), {{Leans::Hinge, 0}, {Leans::Hinge, 1}});
  if (searches.empty()) {
    plan.failure = "no trunk lean to plan with";
    plan.unreached = true;
    return plan;
  }
  std::array<int, 5> reported{};
  // Whether the spine's leans got the arm to any pose: then neither
  // turning nor bending from the hips is what is missing.
  std::optional<bool> spine_reached;
  if (trunk == TrunkUse::HipHinge) spine_reached = false;  // the caller tried them
  if (searches.front().leans == Leans::Hinge) {
    first_lean = kSpineLeans;
    end_lean = kUntwisted;
  }
  for (const Search& search : searches) {
  if (!path.empty()) break;
  const int round = search.round;
  if (&search != &searches.front()) {
    if (search.leans != Leans::Spine && !spine_reached) spine_reached = reachable > 0 || reported[0] > 0;
    if (search.leans != Leans::Spine && *spine_reached) break;
    if (round == 1 && reachable == 0) continue;
    if (reachable > 0) reported = {reachable, blocked_at, blocked_closing, blocked_pre, blocked_path};
    check.relax(round == 1);
    first_lean = search.leans == Leans::Spine ? 0 : search.leans == Leans::Hinge ? kSpineLeans : kUntwisted;
    end_lean = search.leans == Leans::Spine ? kSpineLeans : search.leans == Leans::Hinge ? kUntwisted : kLeanCount;
    reachable = blocked_at = blocked_closing = blocked_pre = blocked_path = 0;
    std::fill(cursor.begin(), cursor.end(), 0);
    tried.clear();
    ik_failed.clear();
    planner_tries = 0;
  }
  for (int pass = 0; pass < 2 && path.empty(); ++pass) {
    for (std::size_t i = 0; path.empty(); ++i) {
      if (pass == 0) {
        Candidate next;
        if (!next_candidate(next)) break;
        tried.push_back(next);
        ik_failed.push_back(0);
      } else {
        if (i == tried.size()) break;
        if (!ik_failed[i]) continue;
      }
      const Candidate& candidate = tried[i];
      GraspTarget c = poses[candidate.pose];
      c.cost = candidate.cost;
      const BodyState& state = leaned_states[candidate.lean];
      const ArmIk ik(body, *hand.arm, c.wrist_from_tool);
      // Beyond the arm's reach from its first joint no posture gets there
      // (in the scenario suite, most candidates of a low or far target):
      // not solved, and not tried again with restarts.
      const double beyond =
          (c.world_from_tool.translation() - state.world_from_joint[hand.arm->joints.front()].translation()).norm() -
          ik.reach();
      if (beyond > start.position_tolerance) {  // as ArmIk::solve's own test
        ik_failed[i] = 0;
        if (beyond < best_residual) {
          best_residual = beyond;
          char buf[200];
          std::snprintf(buf, sizeof buf, "part '%s' of '%s' is out of reach (%.3f m beyond the arm's reach)",
                        part.name.c_str(), object.name.c_str(), beyond);
          best_reason = buf;
        }
        continue;
      }
      Eigen::VectorXd q = state.q;
      const IkResult at = ik.solve(state, c.world_from_tool, q, pass == 0 ? first_try : start);
      ik_failed[i] = !at.converged();
      if (!at.converged()) {
        const double residual = at.position_error + 0.1 * at.orientation_error;
        if (residual < best_residual) {
          best_residual = residual;
          char buf[200];
          std::snprintf(buf, sizeof buf, "part '%s' of '%s' is out of reach (residual %.3f m, %.1f deg)",
                        part.name.c_str(), object.name.c_str(), at.position_error, at.orientation_error / detail::kDeg);
          best_reason = buf;
        }
        continue;
      }
      ++reachable;
      // The first hand posture clear of the scene at the grasp pose whose
      // fingers close on the part; when only the part itself is in the way
      // (the thenar against a thin handle), the palm stands off a little.
      int variant = -1;
      bool clear_somewhere = false;
      const int thumbs = static_cast<int>(type.thumb_variants.size()) + 1;
      const int openings = static_cast<int>(variants.size()) / thumbs;
      // At a stand-off s (m, back along the approach): the first variant
      // clear of the scene whose fingers close on the part; whether the part
      // itself was in the way of any variant.
      struct Attempt {
        int variant = -1;
        bool part_in_way = false, reached = true;
        bool clear = false;          // some variant was clear of the scene (its fingers did not close on the part)
        double support_depth = 0.0;  // the least any variant sank into a support, when that alone blocked it
        double rise = 0.0;           // m the pose was raised off the support
        // The least, over the variants, of how deep each sank into a support
        // (0 when one was clear of them or met something else), and
        // whether every variant was tried: what sinks deeper than a
        // stand-off can lift it out of stays blocked (sunk_beyond).
        double sunk = 0.0;
        int variants_tried = 0;
        Eigen::VectorXd q;
      };
      // At a stand-off s (m, back along the approach) and raised by `rise`:
      // the first variant clear of the scene whose fingers close on the
      // part; whether the part itself was in the way of any variant.
      // Whether the grasp from the pre-grasp posture q_pre (at `pre`) would
      // hold the part up: a palm grasp opens the thumb and draws the palm
      // along the approach onto the part (as far as the hand stays clear:
      // all the way, half or not at all), then the fingers close. (From
      // above they close first and again once the palm is on, ending about
      // where this closing does.)
      auto holds_from = [&](const Eigen::VectorXd& q_pre, const Eigen::Isometry3d& pre, const Variant& v) {
        std::vector<double> shape = v.postures.preshape;
        Eigen::VectorXd q_at = q_pre;
        if (type.palm) {
          const std::size_t thumb = hand.fingers[0]->dofs.size();
          std::copy(v.postures.wide.begin(), v.postures.wide.begin() + thumb, shape.begin());
          const double gap = (c.world_from_tool.translation() - pre.translation()).dot(c.approach) + type.palm_clearance;
          for (double share : {1.0, 0.5}) {
            Eigen::Isometry3d on = pre;
            on.translation() += share * gap * c.approach;
            Eigen::VectorXd q_on = q_pre;
            if (ik.solve(state, on, q_on, start).converged() && check.clear(q_on, shape)) {
              q_at = std::move(q_on);
              break;
            }
          }
        }
        return check.predicted_to_hold(q_at, shape, v.postures.closed, type);
      };
      auto attempt_at = [&](double standoff, double rise) {
        Attempt a;
        a.rise = rise;
        Eigen::Isometry3d away = c.world_from_tool;
        away.translation() += -standoff * c.approach + Eigen::Vector3d(0, rise, 0);
        a.q = q;
        if ((standoff > 0.0 || rise > 0.0) && !ik.solve(state, away, a.q, start).converged()) {
          a.reached = false;
          return a;
        }
        // Each opening with every thumb placement; a wider opening only when
        // the part was in the way of the last one, or, in the second round,
        // the support (a hand over a handle lying on the bench opens flatter).
        for (int o = 0; o < openings && a.variant < 0; ++o) {
          bool in_way_here = false;
          for (int t = 0; t < thumbs && a.variant < 0; ++t) {
            const Variant& v = variants[o * thumbs + t];
            const auto b = check.blocker(a.q, v.postures.preshape);
            const bool sunk_in_support = b == ClearanceCheck::Blocker::Target || b == ClearanceCheck::Blocker::Support;
            a.sunk = a.variants_tried++ == 0 ? (sunk_in_support ? check.support_depth() : 0.0)
                                             : std::min(a.sunk, sunk_in_support ? check.support_depth() : 0.0);
            a.part_in_way = a.part_in_way || b == ClearanceCheck::Blocker::Target;
            in_way_here = in_way_here || b == ClearanceCheck::Blocker::Target ||
                          (round == 1 && b == ClearanceCheck::Blocker::Support);
            if (b == ClearanceCheck::Blocker::Support &&
                (a.support_depth == 0.0 || check.support_depth() < a.support_depth))
              a.support_depth = check.support_depth();
            if (b != ClearanceCheck::Blocker::None) continue;
            clear_somewhere = true;
            a.clear = true;
            if (check.closes_on_target(a.q, v.postures.preshape, v.postures.closed, type)) {
              if (!lifted_alone || holds_from(a.q, away, v)) a.variant = o * thumbs + t;
              else ++slipping;
            }
          }
          if (!in_way_here) break;
        }
        return a;
      };
      // A hand that sinks only into the support (the fingers below a glass's
      // middle meet the table) rises until it rests on it within the
      // tolerance, as a person's little finger slides up the glass; at most
      // kMaxRise, and only as far as the arm follows.
      auto settle = [&](double standoff) {
        Attempt a = attempt_at(standoff, 0.0);
        // (In the first round only while the part itself is not in the way.)
        while (a.reached && a.variant < 0 && a.support_depth > 0.0 && (round == 1 || !a.part_in_way)) {
          const double rise = a.rise + a.support_depth - 0.5 * ctx.world.tolerance() + 2e-4;
          if (rise > kMaxRise) break;
          Attempt higher = attempt_at(standoff, rise);
          if (!higher.reached) break;
          a = std::move(higher);
        }
        // A pinch of a flat part clear, but a finger closing along the
        // support does not get onto it (a fingertip pressed on the table
        // beside a coin): a little higher, the fingertips come down onto its
        // rim as they close.
        for (double more : {0.002, 0.004, 0.006}) {
          if (!flat_pinch || !a.reached || a.variant >= 0 || !a.clear || a.part_in_way) break;
          Attempt higher = attempt_at(standoff, a.rise + more);
          if (higher.reached && higher.variant >= 0) return higher;
        }
        return a;
      };
      // Whether every variant at this pose sank so deep into a support that
      // no stand-off up to `farthest` lifts any of them out: a sensor's
      // depth falls by at most as far as it moves, and the hand moves by
      // the stand-off and the IK's tolerances (the 1 mm). Exact, so the
      // search below is skipped: of the glass's poses by the table, the
      // many that sink the little finger 1-3 cm into it.
      auto sunk_beyond = [&](const Attempt& a, double farthest) {
        return a.variants_tried == static_cast<int>(variants.size()) && check.nothing_touched_at_start() &&
               a.sunk > 0.5 * ctx.world.tolerance() + farthest + 0.001;
      };
      Attempt found = settle(0.0);
      double standoff = 0.0;
      // (The first round's stand-offs do not rise off the support.)
      const double farthest = type.palm ? kPalmStandoff : kMaxStandoff;
      if (found.variant < 0 && found.part_in_way && !(round == 0 && sunk_beyond(found, farthest))) {
        // Paper 001 §4.3: the hand's posture at the centre meets the part, so
        // a dichotomy search finds the nearest stand-off where it does not,
        // to 1 mm: first the centimetre that brackets it (stopping where the
        // arm no longer reaches), then halving within it.
        auto settled = [](const Attempt& a) { return a.reached && (a.variant >= 0 || !a.part_in_way); };
        double blocked = 0.0, clear = -1.0;
        // (Raised off the support at each stand-off only in the second round.)
        const double base_rise = found.rise;
        auto at = [&](double s) { return round == 1 ? settle(s) : attempt_at(s, base_rise); };
        // The palm of a palm grasp is drawn onto the part after the fingers
        // close, as far as they let it: in the first round it stands off 5 mm
        // at most.
        static constexpr double kStandoffs[] = {0.01, 0.02, kMaxStandoff};
        static constexpr double kPalmStandoffs[] = {kPalmStandoff};
        for (double s : type.palm && round == 0 ? std::span<const double>(kPalmStandoffs) : std::span<const double>(kStandoffs)) {
          Attempt a = at(s);
          if (!a.reached) break;
          if (settled(a)) {
            clear = s;
            found = std::move(a);
            break;
          }
          blocked = s;
        }
        while (clear > 0.0 && clear - blocked > 0.001) {
          const double mid = 0.5 * (blocked + clear);
          Attempt a = at(mid);
          if (settled(a)) {
            clear = mid;
            found = std::move(a);
          } else {
            blocked = mid;
          }
        }
        if (clear > 0.0) standoff = clear;
      }
      if (found.variant >= 0) {
        variant = found.variant;
        q = found.q;
        c.standoff = standoff;
        c.world_from_tool.translation() += -standoff * c.approach + Eigen::Vector3d(0, found.rise, 0);
      }
      if (variant < 0) {
        ++(clear_somewhere ? blocked_closing : blocked_at);
        continue;
      }
      const std::vector<double>& wide = variants[variant].postures.wide;
      Eigen::Isometry3d pre = c.world_from_tool;
      pre.translation() += -approach_distance * c.approach + Eigen::Vector3d(0, 0.02, 0);
      Eigen::VectorXd q_pre = q;
      if (!ik.solve(state, pre, q_pre, start).converged() || !check.clear(q_pre, wide)) {
        ++blocked_pre;
        continue;
      }
      ++blocked_path;
      // The way there, in joint space: the transport to the pre-grasp
      // posture (straight, over a raised via posture, or round what is in
      // the way with the motion planner, for the most natural candidates
      // only), then the approach along the straight line to the grasp.
      const WayTarget d{c, variant, candidate.lean, q_pre, pre, static_cast<std::uint32_t>(1 + i)};
      if (try_way(d, planner_tries < kPlannerCandidates)) break;
      ++planner_tries;
    }
  }
  }
  if (path.empty() && reachable == 0 && reported[0] > 0)
    std::tie(reachable, blocked_at, blocked_closing, blocked_pre, blocked_path) =
        std::tuple(reported[0], reported[1], reported[2], reported[3], reported[4]);
  if (path.empty() && reachable > 0) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "no collision-free way to grasp part '%s' of '%s': of %d reachable hand poses, %d touch the scene, "
                  "%d would close on too few fingers, %d have no clear pre-grasp pose, %d no clear path",
                  part.name.c_str(), object.name.c_str(), reachable, blocked_at, blocked_closing, blocked_pre,
                  blocked_path);
    best_reason = buf;
  }

  plan.unreached = path.empty() && reachable == 0;
  plan.path = std::move(path);
  plan.failure = best_reason;
  return plan;
}

}  // namespace

// A pose whose grasp would hold first; where every one the search found
// would let the part slip, the search again without that, so that the
// grasp runs and says how it would slip (a task a hand cannot do is told
// as such, not as a reach that found no way).
ReachPlan plan_reach(BehaviorContext& ctx, const BodyState& from, const Hand& hand, const SceneObject& object,
                     const GraspPart& part, const GraspType& type, double approach_distance,
                     std::optional<TrunkLean> only_trunk, TrunkUse trunk, bool may_turn) {
  int slipping = 0;
  ReachPlan plan = search_reach(ctx, from, hand, object, part, type, approach_distance, only_trunk, trunk, may_turn,
                                /*foresee_hold=*/true, slipping);
  if (plan.found() || slipping == 0) return plan;
  int ignored = 0;
  ReachPlan any = search_reach(ctx, from, hand, object, part, type, approach_distance, only_trunk, trunk, may_turn,
                               /*foresee_hold=*/false, ignored);
  return any.found() ? any : plan;
}

}  // namespace prehend::detail
