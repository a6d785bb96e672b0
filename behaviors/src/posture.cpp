// The posture behaviour: paper 002 §4's point-pair posture, then the arm
// takes the hand there.

#include <cstdio>

#include "hand_support.h"
#include "prehend/behaviors/behaviors.h"
#include "prehend/behaviors/posture_generation.h"
#include "prehend/engine/arm_ik.h"
#include "prehend/motor/programs.h"

namespace prehend {
namespace {
constexpr double kClosing = 0.4;  // s for the fingers from open into the posture, once the wrist is there
}  // namespace

void PostureBehavior::on_start(BehaviorContext& ctx) {
  if (!ctx.scene.find_object(p_.object)) return fail(ctx, OutcomeKind::CannotReach, "no object '" + p_.object + "' in the scene");
  object_ = ctx.world.object_id(p_.object);
  Hand& hand = ctx.actor.hand(p_.side);
  if (hand.held) return fail(ctx, OutcomeKind::CannotReach, "the hand already holds '" + ctx.world.object_name(*hand.held) + "'");
  PointPairRequest req;
  req.object = p_.object;
  req.side = p_.side;
  req.type = p_.type;
  req.palm_target = p_.palm_target;
  req.active_finger = p_.finger;
  req.active_target = p_.finger_target;
  // Only rolls the arm can take the wrist to, from where it stands.
  const ArmIk ik(*ctx.actor.body, *hand.arm);
  IkOptions quick;
  quick.max_attempts = 3;
  const BodyState& now = *ctx.actor.state;
  req.reachable = [&](const Eigen::Isometry3d& wrist) {
    Eigen::VectorXd q = now.q;
    return ik.solve(now, wrist, q, quick).converged();
  };
  const GeneratedPosture g = generate_grasp_posture(*ctx.actor.body, *ctx.actor.state, ctx.world, hand.first_sensor,
                                                    ctx.scene, req);
  set_detail(std::string(to_string(g.outcome)) + ": " + g.reason);
  if (g.outcome == GeneratedPosture::Outcome::CannotReach) return fail(ctx, OutcomeKind::CannotReach, g.reason);
  if (g.outcome == GeneratedPosture::Outcome::Collides) return fail(ctx, OutcomeKind::Collides, g.reason);

  // The wrist to the generated pose, from 8 cm back along the palm's normal
  // and 2 cm higher; the fingers open on the way (widest at two thirds) and
  // end in the generated posture.
  const Body& body = *ctx.actor.body;
  const Eigen::Vector3d normal = g.world_from_wrist.linear() * palm_normal(p_.side);
  Eigen::Isometry3d pre = g.world_from_wrist;
  pre.translation() += -0.08 * normal + Eigen::Vector3d(0, 0.02, 0);
  reach_ = run(ctx, std::make_unique<ReachProgram>("reach " + p_.object, body, *hand.arm, Eigen::Isometry3d::Identity(),
                                                   std::vector<Eigen::Isometry3d>{pre, g.world_from_wrist}, p_.duration));
  const std::vector<DofId> fingers = detail::finger_dofs(hand);
  const HandPostures paths = hand_postures(body, p_.side, find_grasp_type(p_.type));
  std::vector<double> final_posture;
  for (DofId d : fingers) final_posture.push_back(g.q[d]);
  // Open until the wrist is there, then along the closing paths (the ones
  // the posture was generated on) into the posture: no finger sweeps
  // through the product on the way.
  fingers_ = run(ctx, std::make_unique<MoveJointsProgram>(
                          "posture fingers", fingers,
                          std::vector<MoveJointsProgram::Keyframe>{{p_.duration * 2.0 / 3.0, paths.wide},
                                                                   {p_.duration, paths.wide},
                                                                   {p_.duration + kClosing, final_posture}}));
}

void PostureBehavior::on_update(BehaviorContext& ctx) {
  const MotorProgram* reach = ctx.actor.motor->program(reach_);
  const MotorProgram* fingers = ctx.actor.motor->program(fingers_);
  if (!reach || !fingers) return;
  if (reach->status() == ProgramStatus::Stopped) return fail(ctx, OutcomeKind::CannotReach, "the arm: " + reach->reason());
  if (reach->running() || fingers->running()) return;
  if (reach->status() != ProgramStatus::ReachedGoal) return fail(ctx, OutcomeKind::CannotReach, "the arm: " + reach->reason());
  Hand& hand = ctx.actor.hand(p_.side);
  const GraspType& type = find_grasp_type(p_.type);
  GraspRecord record = detail::grasp_record(ctx, hand, object_, "", type, false);
  if (!detail::holds(record, type, false)) {
    ctx.actor.grasps.push_back(record);
    return fail(ctx, OutcomeKind::ClosedOnNothing,
                "the posture touches '" + p_.object + "' with " + std::to_string(record.touching_fingers.size()) +
                    " finger(s): not enough to hold it");
  }
  if (type.holds) {
    if (const std::string why = detail::would_slip(ctx, record, object_, p_.side, false); !why.empty()) {
      if (ctx.grasps_must_hold) {
        ctx.actor.grasps.push_back(record);
        return fail(ctx, OutcomeKind::CannotHold, why);
      }
      set_detail(why + " (lifted all the same: slip=\"report\")");
    }
    detail::take_hold(ctx, hand, object_, "", type);
  }
  ctx.actor.grasps.push_back(record);
  succeed(ctx);
}

}  // namespace prehend
