#include "hand_support.h"
#include "reach_planner.h"
#include "prehend/behaviors/behaviors.h"
#include "prehend/motor/programs.h"

namespace prehend {

void ReachBehavior::on_start(BehaviorContext& ctx) {
  const SceneObject* object = ctx.scene.find_object(p_.object);
  if (!object) return fail(ctx, OutcomeKind::CannotReach, "no object '" + p_.object + "' in the scene");
  const GraspPart* part = p_.part.empty() ? &object->parts.front() : object->find_part(p_.part);
  if (!part) return fail(ctx, OutcomeKind::CannotReach, "object '" + p_.object + "' has no part '" + p_.part + "'");
  const GraspType& type = find_grasp_type(p_.type);
  Hand& hand = ctx.actor.hand(p_.side);
  const Body& body = *ctx.actor.body;
  const BodyState& now = *ctx.actor.state;
  const detail::ReachPlan plan = detail::plan_reach(ctx, hand, *object, *part, type, p_.approach_distance);
  if (!plan.found()) return fail(ctx, OutcomeKind::CannotReach, plan.failure);
  target_ = plan.target;
  set_detail(plan.describe());

  reach_ = run(ctx, std::make_unique<ReachProgram>("reach " + p_.object, body, *hand.arm, target_.wrist_from_tool,
                                                   plan.path, p_.duration, priority::kMove, plan.lean == 0.0));
  if (plan.lean > 0.0) {
    const std::vector<DofId> spine{body.dof("vl1.flexion"), body.dof("vt6.flexion")};
    std::vector<double> lean_values;
    for (DofId d : spine) lean_values.push_back(now.q[d] + 0.5 * plan.lean * detail::kDeg);
    run(ctx, MoveJointsProgram::to("lean", spine, lean_values, p_.duration, priority::kPosture));
  }
  // Pre-shape: widest at two thirds of the reach, then the type's pre-shape.
  hand.thumb_variant = plan.thumb_variant;
  hand.palm_gap = type.palm_clearance + target_.standoff;
  const HandPostures postures = hand_postures(body, p_.side, type, plan.thumb_variant, plan.opening);
  run(ctx, std::make_unique<MoveJointsProgram>(
               "preshape", detail::finger_dofs(hand),
               std::vector<MoveJointsProgram::Keyframe>{{p_.duration * 2.0 / 3.0, postures.wide},
                                                        {p_.duration, postures.preshape}}));
}

void ReachBehavior::on_update(BehaviorContext& ctx) { end_with(ctx, reach_, OutcomeKind::CannotReach); }

void WaitBehavior::on_update(BehaviorContext& ctx) {
  if (ctx.time + ctx.dt >= start_time() + duration_ - 1e-9) succeed(ctx);
}

}  // namespace prehend
