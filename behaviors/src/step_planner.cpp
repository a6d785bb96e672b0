#include "step_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <vector>

#include "hand_support.h"
#include "prehend/engine/arm_ik.h"

namespace prehend::detail {

namespace {

// Step lengths, as shares of the stature. A walking step is about 0.41 to
// 0.45 of it (the usual rule of gait texts and pedometers); a step that
// closes up (the other foot set beside the first) is shorter: this model
// takes a quarter forward or back, a fifth sideways (docs/motion-planning.md).
constexpr double kForwardStep = 0.25;
constexpr double kSidewaysStep = 0.20;
constexpr int kMaxSteps = 2;  // "a step or two" (docs/motion-planning.md)
constexpr double kStepTime = 0.6;  // s per step, both feet
// Half the body's depth at the hips (about 0.15 m at 1.75 m): no object may
// come nearer the pelvis's vertical line than this, unless it was nearer at
// the start (a person standing against the table).
constexpr double kFootprint = 0.085;
// A step aims to bring the part this share of the arm's reach from the
// shoulder: comfortably inside it, so that the hand poses round the part
// are reachable.
constexpr double kComfort = 0.85;
constexpr int kMaxPlanned = 3;  // stances a reach is planned from
// What leaning costs, in metres of stepping: nothing up to 20 deg (a
// person leans that far over a counter rather than step), then a
// centimetre a degree; a twist half that; and a step itself 10 cm.
constexpr double kFreeLean = 20.0;
constexpr double kLeanCost = 0.01;
constexpr double kTwistCost = 0.005;
constexpr double kStepCost = 0.10;

struct Nearest {
  double distance = 1e9;  // m, horizontal
  ObjectId object = -1;
};

// The object nearest the body's vertical line at `root` (world): among those
// that stand on the floor up to the shoulders (not a shelf above the head,
// not what a hand holds).
Nearest nearest_object(const CollisionWorld& world, const Eigen::Vector3d& root, double shoulder_height) {
  Nearest n;
  for (ObjectId o = 0; o < world.object_count(); ++o) {
    if (world.is_attached(o)) continue;
    const Eigen::AlignedBox3d box = world.object_bounds(o);
    if (box.min().y() > shoulder_height || box.max().y() < 0.05) continue;
    const double dx = std::max({box.min().x() - root.x(), 0.0, root.x() - box.max().x()});
    const double dz = std::max({box.min().z() - root.z(), 0.0, root.z() - box.max().z()});
    const double d = std::hypot(dx, dz);
    if (d < n.distance) n = {d, o};
  }
  return n;
}

double longest_step(double stature, const Eigen::Vector3d& direction, const Eigen::Isometry3d& world_from_body) {
  const Eigen::Vector3d forward = world_from_body.linear() * Eigen::Vector3d::UnitZ();
  const double along = std::abs(direction.normalized().dot(forward));
  return stature * (kSidewaysStep + (kForwardStep - kSidewaysStep) * along);
}

int step_count(double stature, const Eigen::Vector3d& displacement, const Eigen::Isometry3d& world_from_body) {
  const double length = longest_step(stature, displacement, world_from_body);
  return std::max(1, static_cast<int>(std::ceil(displacement.norm() / length - 1e-9)));
}

/// Where a step or two (each at most a quarter of the stature forward, a
/// fifth sideways) could take the actor so that some trunk lean brings the
/// shoulder within easy reach of the part, the body's footprint staying
/// clear of everything on the floor on the way: per direction the stance
/// whose steps and lean cost least, cheapest first. None, and no failure,
/// when some lean brings it within reach from where the actor stands.
struct StepStances {
  struct Stance {
    double cost;                   ///< m of stepping, the lean counted as stepping
    Eigen::Vector3d displacement;  ///< world, horizontal
  };
  std::vector<Stance> stances;
  std::string failure;   ///< why there is no stance
};

}  // namespace

std::string steps_blocked(BehaviorContext& ctx, StepProgram& steps) {
  const Body& body = *ctx.actor.body;
  const BodyState& now = *ctx.actor.state;
  steps.start(ctx.motor());
  std::vector<SensorId> sensors = ctx.actor.sensors(ctx.actor.right);
  for (SensorId s : ctx.actor.sensors(ctx.actor.left)) sensors.push_back(s);
  std::vector<ObjectId> held;
  for (const Hand* h : {&ctx.actor.right, &ctx.actor.left})
    if (h->held) held.push_back(*h->held);
  const double allowed = 0.5 * ctx.world.tolerance();
  // The deepest a sensor (or held object) touches each object at the start.
  std::map<std::pair<int, ObjectId>, double> at_start;
  std::vector<SensorContact> contacts;
  std::vector<ObjectContact> held_contacts;
  auto touches = [&](const BodyState& s, bool start) -> std::string {
    ctx.world.query(sensors, s, contacts);
    for (const SensorContact& c : contacts) {
      if (std::find(held.begin(), held.end(), c.object) != held.end()) continue;  // what a hand holds moves with it
      double& most = at_start.try_emplace({c.sensor, c.object}, 0.0).first->second;
      if (start) most = std::max(most, c.depth);
      else if (c.depth > std::max(allowed, most + 1e-4))
        return "the " + ctx.world.sensor(c.sensor).name + " sensor into '" + ctx.world.object_name(c.object) + "'";
    }
    for (ObjectId h : held) {
      ctx.world.query_held(h, s, held_contacts);
      for (const ObjectContact& c : held_contacts) {
        double& most = at_start.try_emplace({-1 - h, c.other}, 0.0).first->second;
        if (start) most = std::max(most, c.depth);
        else if (c.depth > std::max(allowed, most + 1e-4))
          return "held '" + ctx.world.object_name(h) + "' into '" + ctx.world.object_name(c.other) + "'";
      }
    }
    return {};
  };
  touches(now, true);
  const double travel = (steps.at(steps.duration()).world_from_body.translation() - now.world_from_body.translation()).norm();
  const int samples = std::max(2, static_cast<int>(std::ceil(travel / 0.01)) + 1);
  BodyState s = now;
  for (int k = 1; k <= samples; ++k) {
    s.world_from_body = steps.at(steps.duration() * k / samples).world_from_body;
    forward_kinematics(body, s);
    if (std::string what = touches(s, false); !what.empty()) return what;
  }
  return {};
}

std::string StepPlan::describe(const Eigen::Isometry3d& world_from_body) const {
  const Eigen::Vector3d d = world_from_body.linear().transpose() * displacement;  // +X left, +Z forward
  std::string where;
  auto add = [&](const char* w) { where += (where.empty() ? "" : " and ") + std::string(w); };
  if (std::abs(d.z()) > 0.3 * displacement.norm()) add(d.z() > 0 ? "forward" : "back");
  if (std::abs(d.x()) > 0.3 * displacement.norm()) add(d.x() > 0 ? "to the left" : "to the right");
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s (%.2f m) %s", steps == 1 ? "a step" : (std::to_string(steps) + " steps").c_str(),
                displacement.norm(), where.c_str());
  return buf;
}

std::unique_ptr<StepProgram> steps_by(const Actor& actor, const Eigen::Vector3d& displacement, char lead,
                                      std::string name) {
  const Body& body = *actor.body;
  const Eigen::Isometry3d& world_from_body = actor.state->world_from_body;
  const int steps = step_count(body.measurements().stature, displacement, world_from_body);
  // Sideways the foot on that side leads, so the feet never cross.
  const Eigen::Vector3d d = world_from_body.linear().transpose() * displacement;
  if (std::abs(d.x()) > 0.5 * std::abs(d.z())) lead = d.x() > 0 ? 'l' : 'r';
  return std::make_unique<StepProgram>(std::move(name), body, displacement, steps, kStepTime, lead);
}

namespace {

StepStances step_stances(BehaviorContext& ctx, const Hand& hand, const SceneObject& object, const GraspPart& part) {
  StepStances out;
  const Body& body = *ctx.actor.body;
  const BodyState& now = *ctx.actor.state;
  const double stature = body.measurements().stature;
  const Eigen::Vector3d target = (object.world_from_object * part.object_from_part).translation();
  const JointId shoulder_joint = hand.arm->joints.front();
  // The arm's reach to the middle of the palm, where a grasp holds.
  const double reach = kComfort * (ArmIk(body, *hand.arm).reach() + 0.5 * body.measurements().hand_length);
  // Where the shoulder is, in the body's frame, with each trunk lean the
  // reach planner tries (turned towards the part's side too), and what the
  // lean costs: a person steps rather than bends far.
  struct Shoulder {
    Eigen::Vector3d in_body;
    double cost;  // m
  };
  std::vector<Shoulder> shoulders;
  const std::vector<DofId> trunk = trunk_flexion_dofs(body, true);
  const std::array<DofId, 2> twist_dofs = trunk_twist_dofs(body);
  // Bending from the hips only reaches down: for a part below the hips.
  const bool low = target.y() < now.world_from_joint[0].translation().y();  // joint 0: the root, at the hips
  for (double lean : {0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 95.0, 110.0})
    for (double twist : {0.0, 20.0, -20.0, 40.0, -40.0}) {
      if (lean > kSpineLean && (twist != 0.0 || !low)) continue;  // as the reach planner: no twist bending from the hips
      BodyState leaned = now;
      leaned.world_from_body = Eigen::Isometry3d::Identity();
      const std::vector<double> shares = lean_shares(trunk, lean);
      for (std::size_t k = 0; k < trunk.size(); ++k) leaned.q[trunk[k]] = now.q[trunk[k]] + shares[k];
      const std::array<double, 2> turn = twist_shares(twist);
      for (std::size_t k = 0; k < twist_dofs.size(); ++k) leaned.q[twist_dofs[k]] = turn[k];
      body.constrain(leaned.q);
      forward_kinematics(body, leaned);
      shoulders.push_back({leaned.world_from_joint[shoulder_joint].translation(), kLeanCost * std::max(0.0, lean - kFreeLean) + kTwistCost * std::abs(twist)});
    }
  // The cheapest lean that gets the shoulder within `reach` of the part
  // from a stance, or a negative cost when none does.
  auto lean_cost = [&](const Eigen::Isometry3d& stance) {
    double best = -1.0;
    for (const Shoulder& s : shoulders)
      if ((stance * s.in_body - target).norm() <= reach && (best < 0.0 || s.cost < best)) best = s.cost;
    return best;
  };

  // Reached from here with some lean: not a step is missing (bending from
  // the hips over a low table is, reach.cpp).
  if (lean_cost(now.world_from_body) >= 0.0) return out;

  const Eigen::Vector3d root = now.world_from_body.translation();
  const double shoulder_height = now.world_from_joint[shoulder_joint].translation().y();
  const Nearest start = nearest_object(ctx.world, root, shoulder_height);
  const double footprint = std::min(kFootprint * stature, start.distance);
  Eigen::Vector3d away = target - root;
  away.y() = 0.0;

  // Stances along directions round the straight one, every 5 cm out to two
  // steps, as long as the body's way there stays clear: per direction the
  // one whose steps and lean cost least.
  std::vector<StepStances::Stance>& stances = out.stances;
  Nearest blocked;
  constexpr double kStride = 0.05;  // m between the stances tried along a direction
  for (double turn : {0.0, 15.0, -15.0, 30.0, -30.0, 45.0, -45.0, 60.0, -60.0, 75.0, -75.0, 90.0, -90.0}) {
    const Eigen::Vector3d u = Eigen::AngleAxisd(turn * kDeg, Eigen::Vector3d::UnitY()) * away.normalized();
    const double longest = kMaxSteps * longest_step(stature, u, now.world_from_body);
    std::optional<StepStances::Stance> best;
    for (double length = kStride; length <= longest + 1e-9; length += kStride) {
      const Nearest n = nearest_object(ctx.world, root + length * u, shoulder_height);
      if (n.distance < footprint) {
        if (turn == 0.0) blocked = n;  // the straight way
        break;
      }
      Eigen::Isometry3d stance = now.world_from_body;
      stance.translation() += length * u;
      const double lean = lean_cost(stance);
      if (lean < 0.0) continue;
      const double cost = length + lean + 0.002 * std::abs(turn);
      if (!best || cost < best->cost) best = StepStances::Stance{cost + kStepCost, length * u};
    }
    if (best) stances.push_back(*best);
  }
  std::stable_sort(stances.begin(), stances.end(), [](const auto& a, const auto& b) { return a.cost < b.cost; });
  char buf[240];
  if (stances.empty()) {
    if (blocked.object >= 0)
      std::snprintf(buf, sizeof buf, "and no step or two brings it within reach (a step towards it is blocked by '%s')",
                    ctx.world.object_name(blocked.object).c_str());
    else
      std::snprintf(buf, sizeof buf, "and no step or two brings it within reach (%d steps go %.2f m at most)",
                    kMaxSteps, kMaxSteps * kForwardStep * stature);
    out.failure = buf;
  }
  return out;
}

}  // namespace

StepPlan plan_step(BehaviorContext& ctx, const Hand& hand, const SceneObject& object, const GraspPart& part,
                   const GraspType& type, double approach_distance, bool may_turn) {
  const StepStances stances = step_stances(ctx, hand, object, part);
  StepPlan plan;
  plan.failure = stances.failure;
  const Body& body = *ctx.actor.body;
  const BodyState& now = *ctx.actor.state;
  const double stature = body.measurements().stature;
  for (std::size_t s = 0; s < stances.stances.size() && s < static_cast<std::size_t>(kMaxPlanned); ++s) {
    const Eigen::Vector3d& displacement = stances.stances[s].displacement;
    const std::unique_ptr<StepProgram> steps = steps_by(ctx.actor, displacement, hand.side, "");
    if (const std::string what = steps_blocked(ctx, *steps); !what.empty()) {
      const StepPlan tried{displacement, step_count(stature, displacement, now.world_from_body), {}, {}};
      plan.failure = "and " + tried.describe(now.world_from_body) + " would take " + what;
      continue;
    }
    BodyState stepped = now;
    stepped.world_from_body.translation() += displacement;
    forward_kinematics(body, stepped);
    ReachPlan reach_plan =
        plan_reach(ctx, stepped, hand, object, part, type, approach_distance, std::nullopt, TrunkUse::All, may_turn);
    if (!reach_plan.found()) {
      const StepPlan tried{displacement, step_count(stature, displacement, now.world_from_body), {}, {}};
      plan.failure = "and after " + tried.describe(now.world_from_body) + ": " + reach_plan.failure;
      continue;
    }
    plan.reach = std::move(reach_plan);
    plan.displacement = displacement;
    plan.steps = step_count(stature, plan.displacement, now.world_from_body);
    return plan;
  }
  return plan;
}

}  // namespace prehend::detail
