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
  if (p_.to_hold)
    if (const std::string why = detail::cannot_hold(ctx.actor, *object, *part, p_.bimanual); !why.empty())
      return fail(ctx, OutcomeKind::CannotHold, why);
  Hand& hand = ctx.actor.hand(p_.side);
  const bool paired = ctx.actor.reach_lean.time == ctx.time;
  const detail::ReachPlan plan =
      detail::plan_reach(ctx, hand, *object, *part, type, p_.approach_distance,
                         paired ? std::optional<double>(ctx.actor.reach_lean.lean) : std::nullopt);
  if (!plan.found())
    return fail(ctx, OutcomeKind::CannotReach,
                plan.failure + (paired ? " (with the trunk leaning as the other hand's reach needs)" : ""));
  if (!paired) ctx.actor.reach_lean = {ctx.time, plan.lean};
  target_ = plan.target;
  set_detail(plan.describe());

  // The arm, the trunk and the fingers along the planned path: the fingers
  // open wider than the part on the way and take the type's pre-shape on
  // the approach (reach_planner.h).
  reach_ = run(ctx, std::make_unique<JointPathProgram>("reach " + p_.object, plan.dofs, plan.trajectory, p_.duration,
                                                       priority::kMove));
  hand.thumb_variant = plan.thumb_variant;
  hand.palm_gap = type.palm_clearance + target_.standoff;
}

void ReachBehavior::on_update(BehaviorContext& ctx) { end_with(ctx, reach_, OutcomeKind::CannotReach); }

void WaitBehavior::on_update(BehaviorContext& ctx) {
  if (ctx.time + ctx.dt >= start_time() + duration_ - 1e-9) succeed(ctx);
}

}  // namespace prehend
